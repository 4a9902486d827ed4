// The force balance the tracked grasp rule asks of the bones on a part (ContactWrench.h):
// checked against what statics says for the grips whose answer is known by hand.

#include <handson/core/ContactWrench.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace handson {
namespace {

constexpr double kMu = 0.9;
constexpr double kPatch = 0.01;
const Vec3 kWeight(0.0, 0.5 * 9.81, 0.0);  // a 0.5 kg part: what the pads must give it

CarryResult carry(const std::vector<PadContact>& pads, const Vec3& centre = Vec3::Zero(),
                  const Vec3& load = kWeight, double patch = kPatch) {
    return carryForces(pads.data(), static_cast<int>(pads.size()), centre, load, kMu, patch);
}

// A can pinched across its middle: friction carries the weight, each side pressing with at
// least weight / (2 mu) (the cone's six edges make it up to 1 / cos 30 degrees more)
TEST(ContactWrench, APinchAcrossTheCentreCarriesWithTheLeastSqueezeStaticsGives) {
    const CarryResult r =
        carry({{Vec3(0.033, 0, 0), Vec3::UnitX(), 1}, {Vec3(-0.033, 0, 0), -Vec3::UnitX(), 1}});
    ASSERT_TRUE(r.carries);
    const double least = kWeight.norm() / kMu;  // both sides together
    EXPECT_GE(r.normalSum, least * (1.0 - 1e-9));
    EXPECT_LE(r.normalSum, least / std::cos(kPi / 6.0) * (1.0 + 1e-9));
    EXPECT_FALSE(r.hands[0]);
    EXPECT_TRUE(r.hands[1]);
}

// Pads that all press from one side, or only from above, cannot lift it, however many
TEST(ContactWrench, PadsOnOneSideOrOnTopDoNotCarry) {
    std::vector<PadContact> side, top;
    for (int k = 0; k < 5; ++k) {
        side.push_back({Vec3(0.03, -0.02 + 0.01 * k, 0.0), Vec3::UnitX(), 1});
        top.push_back({Vec3(-0.02 + 0.01 * k, 0.05, 0.0), Vec3::UnitY(), 1});
    }
    EXPECT_FALSE(carry(side).carries);
    EXPECT_FALSE(carry(top).carries);
    EXPECT_FALSE(carry({}).carries);
}

// A part resting on the open palm below its centre of mass is carried by the palm's push
// alone, with exactly its weight; with the centre of mass far beside the pad it tips off
TEST(ContactWrench, APalmUnderTheCentreOfMassCarriesItAndBesideItDoesNot) {
    const CarryResult under = carry({{Vec3(0.0, -0.03, 0.0), -Vec3::UnitY(), 0}});
    ASSERT_TRUE(under.carries);
    EXPECT_NEAR(under.normalSum, kWeight.norm(), 1e-9);
    EXPECT_TRUE(under.hands[0]);
    EXPECT_FALSE(carry({{Vec3(0.08, -0.03, 0.0), -Vec3::UnitY(), 0}}).carries);
}

// Fingers hooked through a handle press up on the bar's inner face (its normal points down,
// into the hole): they carry a pitcher hanging below them; a hook needs no thumb
TEST(ContactWrench, FingersHookedUnderAHandleCarryWhatHangsBelowThem) {
    std::vector<PadContact> hook;
    for (int k = 0; k < 3; ++k)
        hook.push_back({Vec3(0.06, 0.02, -0.01 + 0.01 * k), -Vec3::UnitY(), 1});
    const Vec3 centre(0.06, -0.05, 0.0);  // below the hook
    EXPECT_TRUE(carry(hook, centre).carries);
    // the same fingers with the centre of mass 10 cm to the side: the moment tips it out
    EXPECT_FALSE(carry(hook, Vec3(-0.04, -0.05, 0.0)).carries);
}

// A heavy disc pinched at its rim: the weight's moment about the pinch must be resisted by the
// pads' twist (mu r N each), so the squeeze it needs grows with the lever, far beyond the
// weight / mu of a pinch across the centre
TEST(ContactWrench, ARimPinchNeedsASqueezeThatGrowsWithTheLever) {
    const std::vector<PadContact> pinch = {{Vec3(0.0, 0.0, 0.005), Vec3::UnitZ(), 1},
                                           {Vec3(0.0, 0.0, -0.005), -Vec3::UnitZ(), 1}};
    const CarryResult near = carry(pinch, Vec3(0.02, 0.0, 0.0));
    const CarryResult far = carry(pinch, Vec3(0.12, 0.0, 0.0));
    ASSERT_TRUE(near.carries);
    ASSERT_TRUE(far.carries);
    EXPECT_GT(far.normalSum, 4.0 * near.normalSum);
    // the twist the pads can give: lever x weight = 2 x (mu r N / 2) at best
    EXPECT_GE(far.normalSum, 0.12 * kWeight.norm() / (kMu * kPatch) * (1.0 - 1e-9));
    // point pads (no patch) cannot resist that moment at all
    EXPECT_FALSE(carry(pinch, Vec3(0.12, 0.0, 0.0), kWeight, 0.0).carries);
}

// A bowl's wall pinched between a thumb outside and fingers inside, the wall tilted: the
// friction cones overlap across it, so it is carried; the carry's acceleration adds to the load
TEST(ContactWrench, AWallPinchCarriesAndAnAcceleratedCarryNeedsMore) {
    const Vec3 out = Vec3(1.0, 0.3, 0.0).normalized();
    const std::vector<PadContact> wall = {{Vec3(0.08, 0.03, 0.0), out, 1},
                                          {Vec3(0.075, 0.03, 0.01), -out, 1},
                                          {Vec3(0.075, 0.03, -0.01), -out, 1}};
    const Vec3 centre(0.0, 0.02, 0.0);
    const CarryResult still = carry(wall, centre);
    ASSERT_TRUE(still.carries);
    const CarryResult shaken = carry(wall, centre, kWeight + 0.5 * Vec3(0.0, 10.0, 0.0));
    ASSERT_TRUE(shaken.carries);
    EXPECT_GT(shaken.normalSum, 1.5 * still.normalSum);
}

// The same pads give the same answer, bit for bit, whatever their order's history
TEST(ContactWrench, TheAnswerIsDeterministic) {
    std::vector<PadContact> pads;
    for (int k = 0; k < 16; ++k) {
        const double a = 0.4 * k;
        const Vec3 n(std::cos(a), 0.2 * std::sin(3.0 * a), std::sin(a));
        pads.push_back({0.04 * n.normalized(), n.normalized(), k % 2});
    }
    const CarryResult a = carry(pads), b = carry(pads);
    ASSERT_TRUE(a.carries);
    EXPECT_EQ(a.normalSum, b.normalSum);
    EXPECT_EQ(a.hands, b.hands);
}

}  // namespace
}  // namespace handson
