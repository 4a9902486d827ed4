#include <handson/core/Effectors.h>

#include <gtest/gtest.h>

namespace handson {
namespace {

ControllerFrame wand(const Vec3& at, double trigger) {
    ControllerFrame f;
    ControllerState c;
    c.pose.position = at;
    c.trigger = trigger;
    f.controllers[sideIndex(Side::Right)] = c;
    return f;
}

HandSettings controllerSettings() {
    HandSettings s;
    s.method = InteractionMethod::Controller;
    return s;
}

// Wands come once a frame: between two frames the anchor moves with the substep's time, the
// speed is the frame's distance over its span.
TEST(Effectors, AWandIsInterpolatedBetweenFramesAtTheSubstepsTime) {
    const HandSettings settings = controllerSettings();
    HandSimulator hands(settings);
    Effectors e(settings, hands);
    e.beginFrame(wand(Vec3(0, 0, 0), 0.0), 0.0, 0.0);
    e.beginFrame(wand(Vec3(0.1, 0, 0), 0.0), 1.0, 1.1);
    e.setTime(1.025);
    EXPECT_NEAR(e.anchor(Side::Right).position.x(), 0.025, 1e-12);
    e.setTime(1.1);
    EXPECT_NEAR(e.anchor(Side::Right).position.x(), 0.1, 1e-12);
    e.setTime(2.0);  // never beyond the frame
    EXPECT_NEAR(e.anchor(Side::Right).position.x(), 0.1, 1e-12);
    EXPECT_NEAR(e.speed(Side::Right), 1.0, 1e-9);
    EXPECT_EQ(e.speed(Side::Left), 0.0);  // no wand
    EXPECT_EQ(e.anchor(Side::Left).position, Vec3::Zero());
}

TEST(Effectors, AWandHasOpenedWhenItsTriggerIsBelowRelease) {
    const HandSettings settings = controllerSettings();
    HandSimulator hands(settings);
    Effectors e(settings, hands);
    e.beginFrame(wand(Vec3::Zero(), 1.0), 0.0, 0.01);
    const Grip held = e.grip(Side::Right);
    EXPECT_EQ(held.trigger, 1.0);
    EXPECT_FALSE(e.opened(Side::Right, held));
    e.beginFrame(wand(Vec3::Zero(), settings.triggerRelease - 0.01), 0.01, 0.02);
    EXPECT_TRUE(e.opened(Side::Right, held));
}

// A hand that is not tracked has opened; a hand tracked anew (a new activation) has too.
TEST(Effectors, AHandNotTrackedOrTrackedAnewHasOpened) {
    const HandSettings settings;
    HandSimulator hands(settings);
    Effectors e(settings, hands);
    Grip then;
    then.activation = 1;
    EXPECT_TRUE(e.opened(Side::Right, then));
    EXPECT_EQ(e.speed(Side::Right), 0.0);
}

}  // namespace
}  // namespace handson
