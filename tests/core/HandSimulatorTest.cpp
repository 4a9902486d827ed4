#include <handson/core/HandSimulator.h>
#include <handson/core/Skinning.h>

#include <gtest/gtest.h>

#include <cstring>

#include "../support/TestHands.h"

namespace handson {
namespace {

HandFrame frameAt(double t, const Vec3& palm, double grip, bool left, bool right) {
    HandFrame f;
    f.timestamp = t;
    const auto dims = HandDimensions::defaultAdult();
    const Pose p = test::palmAt(palm, test::palmDown());
    if (right) f.right = poseHand(dims, Side::Right, HandPose::fromGrip(p, grip));
    if (left) {
        const Pose pl = test::palmAt(Vec3(-palm.x(), palm.y(), palm.z()), test::palmDown());
        f.left = poseHand(dims, Side::Left, HandPose::fromGrip(pl, grip));
    }
    return f;
}

std::vector<HandFrame> closingHands(int count, double fps) {
    std::vector<HandFrame> frames;
    for (int i = 0; i < count; ++i) {
        const double t = i / fps;
        frames.push_back(frameAt(t, Vec3(0.1 + 0.2 * t, 0.2, 0.1), std::min(1.0, t), true, true));
    }
    return frames;
}

class HandSimulatorTest : public ::testing::Test {
  protected:
    void SetUp() override {
        for (Side s : kSides)
            sim.setModel(test::defaultModel(s));
    }
    HandSimulator sim;
};

TEST_F(HandSimulatorTest, RunsFixedSubstepsDrivenByFrameTime) {
    const auto frames = closingHands(111, 110.0);  // 1 s at 110 Hz
    int steps = 0;
    for (const auto& f : frames)
        steps += sim.push(f);
    EXPECT_EQ(steps, 240);
    EXPECT_NEAR(sim.time(), 1.0, 1e-9);
    EXPECT_EQ(sim.stats().handSubsteps, 480);  // both hands, every substep
    for (Side s : kSides) {
        const HandState& h = sim.hand(s);
        ASSERT_TRUE(h.active);
        EXPECT_EQ(sim.skin(s).size(), h.model->skin.restVertices.size());
        EXPECT_EQ(h.particles.position.size(), 1088u);
    }
}

TEST_F(HandSimulatorTest, InterpolatesTheSkeletonBetweenTrackerFrames) {
    // two frames 0.1 s apart: 24 substeps, the palm moves linearly between them
    sim.push(frameAt(0.0, Vec3(0.0, 0.2, 0.0), 0.0, false, true));
    HandFrame next = frameAt(0.1, Vec3(0.1, 0.2, 0.0), 0.0, false, true);
    EXPECT_EQ(sim.push(next), 24);
    EXPECT_LT((sim.hand(Side::Right).pose.bones[kPalmBone].position - Vec3(0.1, 0.2, 0.0)).norm(),
              1e-12);
    // 1 m/s: the stiffness of eq. 5 at that speed
    EXPECT_NEAR(sim.hand(Side::Right).palmVelocity.norm(), 1.0, 1e-9);
    EXPECT_NEAR(sim.hand(Side::Right).stiffness, skinStiffness(1.0), 1e-9);
}

TEST_F(HandSimulatorTest, HoldsAHandThatVanishesBrieflyAndDropsItAfterTheHoldTime) {
    sim.push(frameAt(0.0, Vec3(0.1, 0.2, 0.0), 0.5, false, true));
    sim.push(frameAt(0.01, Vec3(0.1, 0.2, 0.0), 0.5, false, true));
    const Vec3 palm = sim.hand(Side::Right).pose.bones[kPalmBone].position;
    // only the left hand for 0.1 s: the right one holds its last pose
    for (double t = 0.02; t < 0.12; t += 0.01)
        sim.push(frameAt(t, Vec3(0.1, 0.2, 0.0), 0.5, true, false));
    EXPECT_TRUE(sim.hand(Side::Right).active);
    EXPECT_LT((sim.hand(Side::Right).pose.bones[kPalmBone].position - palm).norm(), 1e-15);
    for (double t = 0.12; t < 0.3; t += 0.01)
        sim.push(frameAt(t, Vec3(0.1, 0.2, 0.0), 0.5, true, false));
    EXPECT_FALSE(sim.hand(Side::Right).active);
    EXPECT_EQ(sim.stats().activations[sideIndex(Side::Right)], 1);
    // and it comes back where it is now, particles at rest on the skin
    sim.push(frameAt(0.31, Vec3(-0.1, 0.3, 0.0), 0.5, true, true));
    EXPECT_TRUE(sim.hand(Side::Right).active);
    EXPECT_EQ(sim.stats().activations[sideIndex(Side::Right)], 2);
    const HandState& h = sim.hand(Side::Right);
    EXPECT_LT(maxParticleOffset(h.model->particleVertices, h.particleSkin, h.particles), 1e-15);
}

bool sameBits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(HandSimulatorDeterminism, SameFramesGiveBitIdenticalStates) {
    const auto frames = closingHands(200, 90.0);
    HandSimulator a, b;
    for (const auto& f : frames)
        a.push(f);
    for (const auto& f : frames)
        b.push(f);
    for (Side s : kSides) {
        EXPECT_TRUE(sameBits(a.hand(s).particles.position, b.hand(s).particles.position));
        EXPECT_TRUE(sameBits(a.hand(s).particles.velocity, b.hand(s).particles.velocity));
        EXPECT_TRUE(sameBits(a.skin(s), b.skin(s)));
    }
}

TEST(HandSimulatorCalibration, BuildsEachHandFromItsFirstTrackedFrame) {
    auto dims = HandDimensions::defaultAdult();
    for (auto& f : dims.fingers) {
        for (double& l : f.lengths)
            l *= 1.1;  // a larger hand than the default
    }
    HandFrame frame;
    frame.right = poseHand(dims, Side::Right, HandPose{});
    HandSimulator sim;
    sim.push(frame);
    const auto& model = sim.hand(Side::Right).model;
    ASSERT_TRUE(model);
    EXPECT_NEAR(model->dimensions.fingers[2].lengths[0], dims.fingers[2].lengths[0], 1e-12);
    EXPECT_NEAR(model->boneShapes[boneIndex(2, 0)].length, dims.fingers[2].lengths[0], 1e-12);
    EXPECT_FALSE(sim.hand(Side::Left).model);
}

}  // namespace
}  // namespace handson

namespace handson {
namespace {

TEST(HandSimulatorGaps, APauseIsNotSimulatedTheHandsRestartWhereTheyAre) {
    HandSimulator sim;
    for (Side s : kSides)
        sim.setModel(test::defaultModel(s));
    const auto frames = closingHands(20, 90.0);
    for (const HandFrame& f : frames)
        sim.push(f);
    const long before = sim.stats().substeps;
    const long activations = sim.stats().activations[sideIndex(Side::Right)];
    // an hour later (the tracker was paused), somewhere else
    HandFrame later =
        frameAt(frames.back().timestamp + 3600.0, Vec3(-0.2, 0.3, 0.0), 0.0, true, true);
    EXPECT_EQ(sim.push(later), 0) << "nothing is walked through the pause";
    EXPECT_EQ(sim.stats().substeps, before);
    EXPECT_EQ(sim.stats().gaps, 1);
    EXPECT_EQ(sim.stats().activations[sideIndex(Side::Right)], activations + 1);
    EXPECT_TRUE(sim.hand(Side::Right).active);
    EXPECT_LT(
        (sim.hand(Side::Right).pose.bones[kPalmBone].position - later.right->palm.position).norm(),
        1e-9)
        << "the hand restarts where the frame puts it";
    // and goes on at its normal cadence
    HandFrame next = later;
    next.timestamp += 1.0 / 90.0;
    EXPECT_GT(sim.push(next), 0);
    EXPECT_LE(sim.push(next), 0);
}

TEST(HandSimulatorGaps, NoSpanMakesMoreThanAPausesWorthOfSubsteps) {
    HandSimulator sim;
    sim.setModel(test::defaultModel(Side::Right));
    const HandSettings& s = sim.settings();
    const int most = static_cast<int>(std::ceil(s.timing.maxFrameGap / s.substep)) + 1;
    double t = 0.0;
    for (const double step : {0.01, s.timing.maxFrameGap, 1e6, 1e9, 0.01}) {
        t += step;
        const int n = sim.push(frameAt(t, Vec3(0.1, 0.2, 0.1), 0.0, false, true));
        EXPECT_LE(n, most) << step;
    }
}

// A substep skins only the particles' vertices; the whole skin, when asked for, is what skinning
// every vertex gives, and agrees with the particles' vertices bit for bit.
TEST_F(HandSimulatorTest, TheSubstepSkinsOnlyWhatPhysicsReadsTheWholeSkinWhenAsked) {
    for (const auto& f : closingHands(40, 110.0))
        sim.push(f);
    for (Side s : kSides) {
        const HandState& h = sim.hand(s);
        ASSERT_TRUE(h.active);
        std::vector<Vec3> all;
        skinVertices(h.model->skin, h.skinMatrices, all);
        const std::vector<Vec3>& whole = sim.skin(s);
        ASSERT_EQ(whole.size(), all.size());
        EXPECT_EQ(std::memcmp(whole.data(), all.data(), all.size() * sizeof(Vec3)), 0);
        for (int v : h.model->particleVertices) {
            const auto i = static_cast<std::size_t>(v);
            EXPECT_EQ(std::memcmp(&h.particleSkin[i], &all[i], sizeof(Vec3)), 0) << v;
        }
        // the rest of particleSkin is not skinned each substep: some vertex is stale
        std::size_t stale = 0;
        for (std::size_t i = 0; i < all.size(); ++i)
            stale += (h.particleSkin[i] - all[i]).norm() > 1e-6 ? 1 : 0;
        EXPECT_GT(stale, 0u);
        // asking again without a substep between gives the same vector, not a new skinning
        EXPECT_EQ(&sim.skin(s), &whole);
    }
}

// Contacts push a particle out along the normal and take away only its inward velocity.
TEST_F(HandSimulatorTest, PushOutMovesAParticleOutAndStopsItMovingInward) {
    for (const auto& f : closingHands(3, 110.0))
        sim.push(f);
    const Vec3 n = Vec3::UnitY();
    const Vec3 before = sim.hand(Side::Right).particles.position[7];
    const Vec3 v = sim.hand(Side::Right).particles.velocity[7];
    sim.pushOut(Side::Right, 7, 0.002, n);
    const ParticleState& p = sim.hand(Side::Right).particles;
    EXPECT_LT((p.position[7] - (before + 0.002 * n)).norm(), 1e-15);
    if (v.dot(n) < 0.0) {
        EXPECT_NEAR(p.velocity[7].dot(n), 0.0, 1e-15);
    } else {
        EXPECT_EQ(p.velocity[7], v);
    }
    EXPECT_NEAR((p.velocity[7] - p.velocity[7].dot(n) * n - (v - v.dot(n) * n)).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace handson
