// The hand as it touches what it holds (FingerStop.h): finger bones tracked inside a part are
// turned out about their start joints to its surface, each with the bones beyond it; what lies
// outside, the palm and a bone that points into the surface are left where they were.

#include <handson/core/FingerStop.h>
#include <handson/core/PartShape.h>
#include <handson/core/SurfaceIndex.h>

#include <gtest/gtest.h>

#include "../support/TestHands.h"

namespace handson {
namespace {

PartModel boxPart(const Vec3& halfExtents) {
    PartModel m;
    m.id = 0;
    auto shape = std::make_shared<PartShape>();
    shape->geometry = BoxShape{halfExtents};
    m.shape = shape;
    m.surface = std::make_shared<const SurfaceIndex>(sampleSurface(*shape, 0.003));
    m.localBounds = shape->bounds();
    m.size = m.localBounds.sizes().norm();
    return m;
}

// m: the deepest a capsule bone of `pose` lies in the part at `at` (at 21 points along it)
double deepestBone(const HandModel& hand, const PartModel& part, const Pose& at,
                   const SkeletonPose& pose, int* which = nullptr) {
    const Transform toLocal = at.toTransform().inverse();
    double deepest = 0.0;
    for (int b = 0; b < kBoneCount; ++b) {
        if (!isCapsuleBone(b)) continue;
        const Pose& bone = pose.bones[static_cast<std::size_t>(b)];
        const BoneShape& shape = hand.boneShapes[static_cast<std::size_t>(b)];
        for (int k = 1; k <= 20; ++k) {
            const Vec3 x =
                bone.position + (0.05 * k * shape.length) * (bone.rotation * Vec3::UnitZ());
            const double depth = shape.radius - part.shape->signedDistance(toLocal * x);
            if (depth > deepest) {
                deepest = depth;
                if (which) *which = b;
            }
        }
    }
    return deepest;
}

// A flat hand, palm down, whose fingers the tracker puts 12 mm into a block beyond the knuckles
struct FlatHandOnABlock {
    std::shared_ptr<const HandModel> hand = test::defaultModel(Side::Right);
    SkeletonPose pose;
    PartModel block = boxPart(Vec3(0.06, 0.02, 0.04));
    Pose at;

    FlatHandOnABlock() {
        const TrackedHand tracked =
            poseHand(HandDimensions::defaultAdult(), Side::Right,
                     HandPose::fromGrip(test::palmAt(Vec3(0, 0.2, 0), test::palmDown()), 0.0));
        pose = skeletonFromHand(tracked);
        // the block's top 4 mm above the middle finger's axis, from 15 mm beyond its knuckle on
        const Pose& knuckle = pose.bones[static_cast<std::size_t>(boneIndex(2, 0))];
        at.position = Vec3(knuckle.position.x(), knuckle.position.y() + 0.004 - 0.02,
                           knuckle.position.z() - 0.015 - 0.04);
    }
};

TEST(FingerStop, FingersTrackedIntoAHeldBlockAreTurnedOutToItsSurface) {
    FlatHandOnABlock s;
    const double before = deepestBone(*s.hand, s.block, s.at, s.pose);
    ASSERT_GT(before, 0.010) << "the fingers start well inside the block";
    SkeletonPose stopped = s.pose;
    const int turns = stopFingersAt(*s.hand, s.block, s.at, 0.0, stopped);
    EXPECT_GT(turns, 0);
    int deepest = -1;
    const double after = deepestBone(*s.hand, s.block, s.at, stopped, &deepest);
    EXPECT_LT(after, 0.001) << "bone " << deepest;
    // the palm stays; every bone keeps its start joint where its parent's turn put it: the
    // fingers' proximal bones still start at their knuckles
    EXPECT_EQ(stopped.bones[kPalmBone].position, s.pose.bones[kPalmBone].position);
    for (int f = 1; f < kFingerCount; ++f) {
        const auto b = static_cast<std::size_t>(boneIndex(f, 0));
        EXPECT_EQ(stopped.bones[b].position, s.pose.bones[b].position) << "finger " << f;
        // the finger's joints stay as far apart as the tracker put them (rigid turns)
        for (int seg = 1; seg < 3; ++seg) {
            const auto c = static_cast<std::size_t>(boneIndex(f, seg));
            EXPECT_NEAR((stopped.bones[c].position - stopped.bones[c - 1].position).norm(),
                        (s.pose.bones[c].position - s.pose.bones[c - 1].position).norm(), 1e-9);
        }
        // turned up, out of the block's top: the tip higher than the tracker put it
        const auto tip = static_cast<std::size_t>(boneIndex(f, 2));
        EXPECT_GT(stopped.bones[tip].position.y(), s.pose.bones[tip].position.y() + 0.005)
            << "finger " << f;
    }
}

TEST(FingerStop, AHandOutsideThePartOrAllowedItsDepthIsLeftAsTracked) {
    FlatHandOnABlock s;
    SkeletonPose pose = s.pose;
    Pose away = s.at;
    away.position.y() -= 0.05;  // the block 5 cm lower: the fingers are above it
    EXPECT_EQ(stopFingersAt(*s.hand, s.block, away, 0.0, pose), 0);
    // a depth allowed beyond the tracked one: nothing to turn
    EXPECT_EQ(stopFingersAt(*s.hand, s.block, s.at, 0.05, pose), 0);
    for (int b = 0; b < kBoneCount; ++b) {
        EXPECT_EQ(pose.bones[static_cast<std::size_t>(b)].position,
                  s.pose.bones[static_cast<std::size_t>(b)].position);
        EXPECT_TRUE(pose.bones[static_cast<std::size_t>(b)].rotation.coeffs() ==
                    s.pose.bones[static_cast<std::size_t>(b)].rotation.coeffs());
    }
}

// A depth allowed: the fingers are turned out only to it (a few millimetres in)
TEST(FingerStop, FingersStopAtTheDepthAllowed) {
    FlatHandOnABlock s;
    SkeletonPose pose = s.pose;
    stopFingersAt(*s.hand, s.block, s.at, 0.004, pose);
    int which = -1;
    const double after = deepestBone(*s.hand, s.block, s.at, pose, &which);
    EXPECT_LT(after, 0.0045);
    EXPECT_GT(after, 0.0015) << "turned out no further than asked";
}

}  // namespace
}  // namespace handson
