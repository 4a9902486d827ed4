#include <handson/core/HandScript.h>

#include <gtest/gtest.h>

namespace handson {
namespace {

Pose at(double x) {
    Pose p;
    p.position = Vec3(x, 0.2, 0.0);
    return p;
}

TEST(HandScript, KeysEaseInAndOutAndDropoutsRemoveTheHand) {
    HandScript s(Side::Left);
    s.key(0.0, at(0.0), 0.0);
    s.key(1.0, at(0.3), 1.0);
    s.dropout(0.4, 0.5);
    EXPECT_DOUBLE_EQ(s.duration(), 1.0);
    EXPECT_FALSE(s.poseAt(0.5 - 1e-9).has_value());
    EXPECT_TRUE(s.poseAt(0.5).has_value());
    // smoothstep: halfway in time is halfway in space, a quarter in time is 15.6 %
    EXPECT_NEAR(s.poseAt(0.5)->palm.position.x(), 0.15, 1e-12);
    EXPECT_NEAR(s.poseAt(0.25)->palm.position.x(), 0.3 * 0.15625, 1e-12);
    // clamped outside the script
    EXPECT_NEAR(s.poseAt(-1.0)->palm.position.x(), 0.0, 1e-15);
    EXPECT_NEAR(s.poseAt(9.0)->palm.position.x(), 0.3, 1e-15);
    // grip 1 at the end: a fist, as the poser makes it
    EXPECT_GT(s.handAt(1.0)->grabStrength, 0.95);
    EXPECT_EQ(s.handAt(1.0)->side, Side::Left);
    EXPECT_THROW(s.key(0.5, at(0.0), 0.0), std::invalid_argument);
}

TEST(HandScript, FramesCarryEveryScriptedHand) {
    HandScript left(Side::Left), right(Side::Right);
    left.key(0.0, at(-0.1), 0.0).holdUntil(0.5);
    right.key(0.0, at(0.1), 0.0).holdUntil(1.0);
    right.dropout(0.2, 0.3);
    const std::vector<HandFrame> frames = scriptFrames({&left, &right}, 100.0);
    ASSERT_EQ(frames.size(), 101u);
    EXPECT_TRUE(frames[10].left && frames[10].right);
    EXPECT_TRUE(frames[25].left && !frames[25].right);
    EXPECT_NEAR(frames[100].timestamp, 1.0, 1e-12);
    EXPECT_TRUE(frames[100].left.has_value());  // held at its last key
}

TEST(PinchGrip, PutsThePadsAcrossThePart) {
    const HandDimensions dims = HandDimensions::defaultAdult();
    for (double width : {0.008, 0.03, 0.05}) {
        const PinchGrip g = pinchGripFor(dims, Side::Right, width, 0.0);
        ASSERT_TRUE(g.fits);
        const TrackedHand h = poseHand(dims, Side::Right, HandPose::fromGrip(Pose{}, 0.0, g.pinch));
        const double pads = (h.joint(1, kTip) - h.joint(0, kTip)).norm() -
                            dims.capsuleRadius(0, 2) - dims.capsuleRadius(1, 2);
        EXPECT_NEAR(pads, width, 1e-6) << width;
        // placed by palmForGrip, the grip centre lands on the target with the axis as asked
        const Pose palm = palmForGrip(g, Vec3(0.1, 0.05, -0.2), Vec3::UnitX());
        const TrackedHand placed =
            poseHand(dims, Side::Right, HandPose::fromGrip(palm, 0.0, g.pinch));
        const Vec3 centre = 0.5 * (placed.joint(0, kTip) + placed.joint(1, kTip));
        EXPECT_LT((centre - Vec3(0.1, 0.05, -0.2)).norm(), 1e-9);
        EXPECT_GT((placed.joint(1, kTip) - placed.joint(0, kTip)).normalized().x(), 0.999);
    }
    EXPECT_FALSE(pinchGripFor(dims, Side::Right, 0.3).fits);
}

}  // namespace
}  // namespace handson
