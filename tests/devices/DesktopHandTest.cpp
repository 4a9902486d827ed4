// The mouse-and-keyboard hand: every binding does what its help text says.

#include <handson/core/FrameGate.h>
#include <handson/devices/DesktopHand.h>

#include <gtest/gtest.h>

#include <set>

namespace handson {
namespace {

void hold(DesktopHand& hand, DesktopKey key, double seconds) {
    hand.setKey(key, true);
    for (int i = 0; i < static_cast<int>(seconds * 100.0 + 0.5); ++i)
        hand.advance(0.01);
    hand.setKey(key, false);
}

void idle(DesktopHand& hand, double seconds) {
    for (int i = 0; i < static_cast<int>(seconds * 100.0 + 0.5); ++i)
        hand.advance(0.01);
}

TEST(DesktopHand, EveryKeyHasExactlyOneBindingWithHelpText) {
    std::set<DesktopKey> seen;
    for (const DesktopBinding& b : desktopHandBindings()) {
        EXPECT_TRUE(seen.insert(b.key).second) << b.action;
        EXPECT_FALSE(b.keys.empty());
        EXPECT_FALSE(b.action.empty());
    }
    EXPECT_EQ(seen.size(), static_cast<std::size_t>(kDesktopKeyCount));
}

TEST(DesktopHand, MoveKeysMouseAndWheelMoveThePalm) {
    DesktopHand hand;
    const Vec3 start = hand.position();
    hold(hand, DesktopKey::Right, 0.4);  // 0.25 m/s
    EXPECT_NEAR(hand.position().x() - start.x(), 0.1, 1e-9);
    hold(hand, DesktopKey::Up, 0.2);
    EXPECT_NEAR(hand.position().y() - start.y(), 0.05, 1e-9);
    hold(hand, DesktopKey::Farther, 0.2);
    EXPECT_NEAR(hand.position().z() - start.z(), -0.05, 1e-9);
    const Vec3 before = hand.position();
    hand.mouseMove(100.0, -50.0);  // right and down on the screen
    EXPECT_NEAR(hand.position().x() - before.x(), 0.06, 1e-9);
    EXPECT_NEAR(hand.position().y() - before.y(), -0.03, 1e-9);
    hand.wheel(2.0);  // two notches away from the user
    EXPECT_NEAR(hand.position().z() - before.z(), -0.02, 1e-9);
    // the palm of the tracked hand is where the desktop hand is
    EXPECT_TRUE(hand.hand().palm.position.isApprox(hand.position(), 1e-12));
    // garbage input is ignored, the hand stays in its box
    hand.mouseMove(std::nan(""), 1.0);
    hand.mouseMove(0.0, -1e9);
    EXPECT_EQ(hand.position().y(), 0.0);
    hand.wheel(std::numeric_limits<double>::infinity());
    EXPECT_TRUE(allFinite(hand.position()));
}

TEST(DesktopHand, GripClosesWhileHeldAndOpensWhenReleasedOrStaysLocked) {
    DesktopHand hand;
    EXPECT_LT(hand.hand().grabStrength, 0.2);
    hold(hand, DesktopKey::Grip, 0.5);
    EXPECT_EQ(hand.grip(), 1.0);
    EXPECT_GT(hand.hand().grabStrength, 0.8);
    idle(hand, 0.5);  // released: opens again
    EXPECT_EQ(hand.grip(), 0.0);
    hand.setKey(DesktopKey::LockGrip, true);
    hand.setKey(DesktopKey::LockGrip, false);
    idle(hand, 0.5);
    EXPECT_EQ(hand.grip(), 1.0) << "locked closed without holding a key";
    hand.setKey(DesktopKey::LockGrip, true);
    hand.setKey(DesktopKey::LockGrip, false);
    idle(hand, 0.5);
    EXPECT_EQ(hand.grip(), 0.0);
    hold(hand, DesktopKey::Pinch, 0.5);
    EXPECT_GT(hand.hand().pinchStrength, 0.8);
}

TEST(DesktopHand, TurnsSwitchesHandsAndResets) {
    DesktopHand hand;
    const Quat start = hand.hand().palm.rotation;
    hold(hand, DesktopKey::YawLeft, 0.5);  // 90 deg/s
    EXPECT_NEAR(hand.yawDeg(), 45.0, 1e-9);
    EXPECT_NEAR(hand.hand().palm.rotation.angularDistance(start), degToRad(45.0), 1e-9);
    hold(hand, DesktopKey::PitchUp, 2.0);
    EXPECT_EQ(hand.pitchDeg(), 80.0) << "tilt is limited";
    hold(hand, DesktopKey::RollRight, 1.0);
    EXPECT_NEAR(hand.rollDeg(), 90.0, 1e-9);

    EXPECT_EQ(hand.side(), Side::Right);
    const double x = hand.position().x();
    hand.setKey(DesktopKey::SwitchHand, true);
    hand.setKey(DesktopKey::SwitchHand, true);  // auto-repeat does not switch back
    hand.setKey(DesktopKey::SwitchHand, false);
    EXPECT_EQ(hand.side(), Side::Left);
    EXPECT_EQ(hand.position().x(), -x);
    EXPECT_TRUE(hand.frame(1.0).left.has_value());
    EXPECT_FALSE(hand.frame(1.0).right.has_value());

    hand.setKey(DesktopKey::Reset, true);
    EXPECT_EQ(hand.yawDeg(), 0.0);
    EXPECT_EQ(hand.grip(), 0.0);
    EXPECT_EQ(hand.side(), Side::Left) << "reset keeps the chosen hand";
}

TEST(DesktopHand, TheTrackerDeliversPlausibleFramesAtItsRate) {
    double clock = 10.0;
    DesktopHandTracker tracker({}, 60.0, [&clock] { return clock; });
    tracker.start();
    tracker.setKey(DesktopKey::Right, true);
    for (int i = 0; i < 100; ++i) {
        clock += 0.01;
        tracker.update();
    }
    const auto frames = tracker.takeFrames();
    EXPECT_NEAR(static_cast<double>(frames.size()), 60.0, 1.0);
    FrameGate gate;
    for (std::size_t i = 0; i < frames.size(); ++i) {
        HandFrame f = frames[i];
        EXPECT_TRUE(gate.admit(f).empty()) << "frame " << i << " passes the gate";
        ASSERT_TRUE(f.right.has_value());
    }
    EXPECT_GT(frames.back().right->palm.position.x(), frames.front().right->palm.position.x());
    EXPECT_EQ(tracker.status().state, TrackerState::Streaming);
    EXPECT_NEAR(tracker.status().frameRate, 60.0, 0.5);
    tracker.stop();
    clock += 1.0;
    tracker.update();
    EXPECT_TRUE(tracker.takeFrames().empty());
    EXPECT_EQ(tracker.recordingHeader().source, "desktop");
}

}  // namespace
}  // namespace handson
