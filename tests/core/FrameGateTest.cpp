#include <handson/core/FrameGate.h>

#include <gtest/gtest.h>

#include "../support/TestHands.h"

namespace handson {
namespace {

HandFrame frameAt(double t, const Vec3& palm, bool left = false) {
    HandFrame f;
    f.timestamp = t;
    const TrackedHand hand =
        poseHand(HandDimensions::defaultAdult(), left ? Side::Left : Side::Right,
                 HandPose::fromGrip(test::palmAt(palm, test::palmDown()), 0.3));
    (left ? f.left : f.right) = hand;
    return f;
}

TEST(FrameGate, PassesAGoodStream) {
    FrameGate gate;
    for (int i = 0; i < 100; ++i) {
        HandFrame f = frameAt(i * 0.009, Vec3(0.001 * i, 0.2, 0.1));
        EXPECT_TRUE(gate.admit(f).empty()) << "frame " << i;
        EXPECT_TRUE(f.right.has_value());
    }
}

TEST(FrameGate, RejectsNonFiniteAndImplausibleHands) {
    FrameGate gate;
    HandFrame f = frameAt(0.0, Vec3(0, 0.2, 0));
    f.right->joint(3, kDip).x() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(gate.admit(f), std::vector<RejectReason>{RejectReason::NonFiniteValue});
    EXPECT_FALSE(f.right.has_value());

    f = frameAt(0.01, Vec3(0, 0.2, 0));
    f.right->joint(1, kTip) = f.right->joint(1, kDip) + Vec3(0, 0, 0.3);
    EXPECT_EQ(gate.admit(f), std::vector<RejectReason>{RejectReason::ImplausibleBoneLength});

    f = frameAt(0.02, Vec3(0, 0.2, 0));
    f.right->joint(4, kPip) = f.right->joint(4, kMcp);  // zero-length phalanx
    EXPECT_EQ(gate.admit(f), std::vector<RejectReason>{RejectReason::ImplausibleBoneLength});

    f = frameAt(0.03, Vec3(0, 0.2, 0));
    f.right->palm.rotation.coeffs() *= 3.0;  // not a rotation
    EXPECT_EQ(gate.admit(f), std::vector<RejectReason>{RejectReason::ZeroDirection});
}

TEST(FrameGate, RejectsPalmJumpsAndReacquiresALostHand) {
    HandSettings settings;
    FrameGate gate(settings);
    HandFrame f = frameAt(0.0, Vec3(0, 0.2, 0));
    EXPECT_TRUE(gate.admit(f).empty());
    // 0.5 m in 10 ms: 50 m/s
    f = frameAt(0.01, Vec3(0.5, 0.2, 0));
    EXPECT_EQ(gate.admit(f), std::vector<RejectReason>{RejectReason::PalmJump});
    // the other hand is judged on its own
    f = frameAt(0.02, Vec3(0.4, 0.2, 0), /*left=*/true);
    EXPECT_TRUE(gate.admit(f).empty());
    // a fast but possible move (3 m/s) passes
    f = frameAt(0.03, Vec3(0.09, 0.2, 0));
    EXPECT_TRUE(gate.admit(f).empty());
    // the tracker found the hand elsewhere and keeps seeing it there: after the re-acquire time
    // the new place is believed
    double t = 0.04;
    int rejected = 0;
    for (; t < 0.6; t += 0.01) {
        f = frameAt(t, Vec3(-0.4, 0.3, 0.1));
        if (!gate.admit(f).empty()) ++rejected;
    }
    EXPECT_GT(rejected, 0);
    EXPECT_LE(rejected * 0.01, settings.reacquireAfterSeconds + 0.011);
    EXPECT_TRUE(f.right.has_value());
}

TEST(FrameGate, RejectsFramesOutOfOrder) {
    FrameGate gate;
    HandFrame f = frameAt(1.0, Vec3(0, 0.2, 0));
    EXPECT_TRUE(gate.admit(f).empty());
    f = frameAt(0.99, Vec3(0, 0.2, 0));
    EXPECT_EQ(gate.admit(f), std::vector<RejectReason>{RejectReason::TimestampNotIncreasing});
    f = frameAt(1.0, Vec3(0, 0.2, 0));
    EXPECT_EQ(gate.admit(f), std::vector<RejectReason>{RejectReason::TimestampNotIncreasing});
    f = frameAt(1.01, Vec3(0, 0.2, 0));
    EXPECT_TRUE(gate.admit(f).empty());
}

TEST(FrameGate, AFirstFrameFarAwayIsRejectedAndTheGoodFramesAfterItPass) {
    // a palm at 1e308 mm (1e305 m), and farther than any hand can be from the scene
    for (const double far : {1e305, 1e6, 25.0}) {
        SCOPED_TRACE(far);
        FrameGate gate;
        HandFrame f = frameAt(0.0, Vec3(0, 0.2, 0));
        f.right = transformed(*f.right, Transform(Eigen::Translation3d(far, 0.0, 0.0)));
        EXPECT_EQ(gate.admit(f), std::vector<RejectReason>{RejectReason::PositionOutOfRange});
        EXPECT_FALSE(f.right.has_value());
        for (int i = 1; i <= 28; ++i) {
            HandFrame good = frameAt(i / 90.0, Vec3(0, 0.2, 0));
            EXPECT_TRUE(gate.admit(good).empty()) << "frame " << i;
        }
    }
}

TEST(FrameGate, ATimestampJumpLosesThatFrameOnlyAndSaysWhy) {
    FrameGate gate;
    for (int i = 0; i < 10; ++i) {
        HandFrame f = frameAt(i / 90.0, Vec3(0, 0.2, 0));
        EXPECT_TRUE(gate.admit(f).empty());
    }
    HandFrame jump = frameAt(86400.0, Vec3(0, 0.2, 0));
    EXPECT_EQ(gate.admit(jump), std::vector<RejectReason>{RejectReason::TimestampJump});
    EXPECT_FALSE(gate.timeUsable());
    HandFrame handless;
    handless.timestamp = 9e12;
    EXPECT_EQ(gate.admit(handless), std::vector<RejectReason>{RejectReason::TimestampJump})
        << "a frame without hands says why too";
    HandFrame next = frameAt(10 / 90.0, Vec3(0, 0.2, 0));
    EXPECT_TRUE(gate.admit(next).empty());
    EXPECT_TRUE(gate.timeUsable());
}

}  // namespace
}  // namespace handson
