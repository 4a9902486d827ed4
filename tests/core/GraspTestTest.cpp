// eq. 3 on its own: which pairs of bone contact sums hold a part.

#include <handson/core/GraspTest.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace handson {
namespace {

constexpr int kRight = 1, kThumb = 0, kIndex = 1, kMiddle = 2;

BoneContactSum at(int side, int finger, const Vec3& point, const Vec3& normal) {
    return {side, finger, point, normal.normalized()};
}

double cosDeg(double deg) {
    return std::cos(deg * 3.14159265358979323846 / 180.0);
}

TEST(GraspTest, ThumbAndIndexOnOppositeFacesHold) {
    // a 2 cm cube between thumb (-x face) and index (+x face): normals point out of the part
    const std::vector<BoneContactSum> sums = {at(kRight, kThumb, Vec3(-0.01, 0, 0), Vec3(-1, 0, 0)),
                                              at(kRight, kIndex, Vec3(0.01, 0, 0), Vec3(1, 0, 0))};
    const GraspTestResult r = graspTest(sums.data(), 2, cosDeg(35));
    EXPECT_TRUE(r.opposing);
    EXPECT_FALSE(r.hands[0]);
    EXPECT_TRUE(r.hands[1]);
    ASSERT_TRUE(r.best.has_value());
    EXPECT_EQ(r.best->pointA, sums[0].point);
    EXPECT_EQ(r.best->normalB, sums[1].normal);
}

TEST(GraspTest, TheFrictionConeDecidesAndAHeldPartKeepsAWiderOne) {
    // the index's normal tilted 40 degrees off the line between the contacts
    const double t = 40.0 * 3.14159265358979323846 / 180.0;
    const std::vector<BoneContactSum> sums = {
        at(kRight, kThumb, Vec3(-0.01, 0, 0), Vec3(-1, 0, 0)),
        at(kRight, kIndex, Vec3(0.01, 0, 0), Vec3(std::cos(t), std::sin(t), 0))};
    EXPECT_FALSE(graspTest(sums.data(), 2, cosDeg(35)).opposing) << "outside 35 degrees";
    EXPECT_TRUE(graspTest(sums.data(), 2, cosDeg(45)).opposing) << "inside the keep angle";
}

TEST(GraspTest, OneFingerAloneNeverHoldsButTwoHandsDo) {
    // two bones of the same finger on opposite faces: no grasp
    const std::vector<BoneContactSum> same = {at(kRight, kIndex, Vec3(-0.01, 0, 0), Vec3(-1, 0, 0)),
                                              at(kRight, kIndex, Vec3(0.01, 0, 0), Vec3(1, 0, 0))};
    EXPECT_FALSE(graspTest(same.data(), 2, cosDeg(35)).opposing);
    // the same finger of each hand: a two-hand hold
    const std::vector<BoneContactSum> hands = {at(0, kIndex, Vec3(-0.2, 0, 0), Vec3(-1, 0, 0)),
                                               at(1, kIndex, Vec3(0.2, 0, 0), Vec3(1, 0, 0))};
    const GraspTestResult r = graspTest(hands.data(), 2, cosDeg(35));
    EXPECT_TRUE(r.opposing);
    EXPECT_TRUE(r.hands[0] && r.hands[1]);
}

TEST(GraspTest, ContactsOnOneSideOrAtOnePointDoNotHold) {
    // both pushing on the same face (a press, not a pinch)
    const std::vector<BoneContactSum> press = {
        at(kRight, kIndex, Vec3(0, 0.01, -0.005), Vec3(0, 1, 0)),
        at(kRight, kMiddle, Vec3(0, 0.01, 0.005), Vec3(0, 1, 0))};
    EXPECT_FALSE(graspTest(press.data(), 2, cosDeg(35)).opposing);
    // closer than a millimetre: no line between them to oppose along
    const std::vector<BoneContactSum> point = {
        at(kRight, kThumb, Vec3(0, 0, 0), Vec3(-1, 0, 0)),
        at(kRight, kIndex, Vec3(0.0005, 0, 0), Vec3(1, 0, 0))};
    EXPECT_FALSE(graspTest(point.data(), 2, cosDeg(35)).opposing);
    EXPECT_FALSE(graspTest(nullptr, 0, cosDeg(35)).opposing);
}

// A power grasp: the palm on top of a 15 mm bar along x, the four fingers wrapped under it. The
// palm's mean contact lies in the middle of the hand, each finger's under the bar at its own x:
// no finger lies across the bar from the palm (the line between them runs along the bar), but
// the fingers summed as one group do.
TEST(GraspTest, FingersWrappedUnderABarHoldItAgainstThePalmAsAGroup) {
    constexpr int kPalm = -1, kRing = 3, kLittle = 4;
    std::vector<BoneContactSum> sums = {at(kRight, kPalm, Vec3(0, 0.0075, 0), Vec3(0, 1, 0))};
    const int fingers[] = {kIndex, kMiddle, kRing, kLittle};
    const double xs[] = {0.03, 0.01, -0.01, -0.03};
    for (int i = 0; i < 4; ++i)
        sums.push_back(at(kRight, fingers[i], Vec3(xs[i], -0.005, 0.0055), Vec3(0, -0.8, 0.6)));
    EXPECT_FALSE(graspTest(sums.data(), static_cast<int>(sums.size()), cosDeg(35)).opposing)
        << "the fingers one by one";
    // the group, as AssistedGrasp adds it: their mean point and normal
    sums.push_back(at(kRight, kFingerGroup, Vec3(0, -0.005, 0.0055), Vec3(0, -0.8, 0.6)));
    const GraspTestResult r = graspTest(sums.data(), static_cast<int>(sums.size()), cosDeg(40));
    EXPECT_TRUE(r.opposing);
    EXPECT_TRUE(r.hands[1]);
}

// The group is not paired with a finger it holds: an index whose two bones touch opposite
// sides is one finger, whether summed per bone or as the group; with the thumb it holds.
TEST(GraspTest, AFingerGroupDoesNotOpposeTheFingersInIt) {
    const std::vector<BoneContactSum> own = {
        at(kRight, kIndex, Vec3(-0.01, 0, 0), Vec3(-1, 0, 0)),
        at(kRight, kFingerGroup, Vec3(0.01, 0, 0), Vec3(1, 0, 0))};
    EXPECT_FALSE(graspTest(own.data(), 2, cosDeg(35)).opposing);
    const std::vector<BoneContactSum> thumb = {
        at(kRight, kThumb, Vec3(-0.01, 0, 0), Vec3(-1, 0, 0)),
        at(kRight, kFingerGroup, Vec3(0.01, 0, 0), Vec3(1, 0, 0))};
    EXPECT_TRUE(graspTest(thumb.data(), 2, cosDeg(35)).opposing);
    // nor is the other hand's group exempt: a finger of the left hand against the right's group
    const std::vector<BoneContactSum> hands = {
        at(0, kIndex, Vec3(-0.01, 0, 0), Vec3(-1, 0, 0)),
        at(1, kFingerGroup, Vec3(0.01, 0, 0), Vec3(1, 0, 0))};
    EXPECT_TRUE(graspTest(hands.data(), 2, cosDeg(35)).opposing);
}

TEST(GraspTest, TheBestPairIsTheOneWhoseWorseAngleIsSmallest) {
    const double t = 20.0 * 3.14159265358979323846 / 180.0;
    const std::vector<BoneContactSum> sums = {
        at(kRight, kThumb, Vec3(-0.01, 0, 0), Vec3(-1, 0, 0)),
        at(kRight, kIndex, Vec3(0.01, 0, 0), Vec3(std::cos(t), std::sin(t), 0)),  // 20 degrees
        at(kRight, kMiddle, Vec3(0.01, -0.002, 0), Vec3(1, 0, 0))};               // straight
    const GraspTestResult r = graspTest(sums.data(), 3, cosDeg(35));
    ASSERT_TRUE(r.best.has_value());
    EXPECT_EQ(r.best->pointB, sums[2].point);
}

// Two pads pressed on a shim's top at its rims: their mean normals lean up and away from each
// other (75 degrees off the line between them) and do not oppose; wrapped round the rims, the
// rims' normals do, and the best pair names them. (Leaning 60 degrees, one wrapped rim already
// opposes the other pad as soft pads about one axis.)
TEST(GraspTest, PadsWrappedRoundTwoRimsOpposeByTheRimsNormals) {
    const double t = 75.0 * 3.14159265358979323846 / 180.0;
    std::vector<BoneContactSum> sums = {
        at(kRight, kThumb, Vec3(0, 0.0004, -0.0095), Vec3(0, std::sin(t), -std::cos(t))),
        at(kRight, kIndex, Vec3(0, 0.0004, 0.0095), Vec3(0, std::sin(t), std::cos(t)))};
    EXPECT_FALSE(graspTest(sums.data(), 2, cosDeg(35), 0.01).opposing);
    sums[0].edgeNormal = Vec3(0, 0, -1);
    EXPECT_FALSE(graspTest(sums.data(), 2, cosDeg(35), 0.01).opposing);  // one rim is not two
    sums[1].edgeNormal = Vec3(0, 0, 1);
    const GraspTestResult r = graspTest(sums.data(), 2, cosDeg(35), 0.01);
    EXPECT_TRUE(r.opposing);
    ASSERT_TRUE(r.best.has_value());
    EXPECT_EQ(r.best->normalA, Vec3(0, 0, -1));
    EXPECT_EQ(r.best->normalB, Vec3(0, 0, 1));
    // an edge normal that faces the other pad's way is no help
    sums[1].edgeNormal = Vec3(0, 0, -1);
    EXPECT_FALSE(graspTest(sums.data(), 2, cosDeg(35), 0.01).opposing);
}

}  // namespace
}  // namespace handson
