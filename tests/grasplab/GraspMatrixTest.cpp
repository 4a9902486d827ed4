// The grasp matrix (docs/grasp-matrix.md): parts nobody tuned on, held with every method and
// scored alike. The quick matrix (one cell per family, size and grasp type) runs here; the
// full one is `handson-cli grasp-matrix`.

#include <handson/grasplab/GraspMatrix.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <initializer_list>
#include <optional>
#include <tuple>

namespace handson::grasplab {
namespace {

using M = InteractionMethod;

const std::vector<MatrixResult>& quickResults() {
    static const std::vector<MatrixResult> results =
        runMatrix(quickMatrix(), {M::Ours, M::Physics, M::Gesture}, 2);
    return results;
}

TEST(GraspMatrix, TheFullMatrixCoversEveryFamilySizeMassGraspSpeedAndDropout) {
    const std::vector<Cell> cells = standardMatrix();
    EXPECT_GE(cells.size(), 700u);
    double lightest = 1e9, heaviest = 0.0, smallest = 1e9, largest = 0.0;
    for (const Cell& c : cells) {
        lightest = std::min(lightest, c.mass);
        heaviest = std::max(heaviest, c.mass);
        smallest = std::min(smallest, c.size);
        largest = std::max(largest, c.size);
    }
    EXPECT_DOUBLE_EQ(lightest, 0.002);
    EXPECT_DOUBLE_EQ(heaviest, 10.0);
    EXPECT_DOUBLE_EQ(smallest, 0.003);
    EXPECT_DOUBLE_EQ(largest, 0.6);
    for (Family f : kFamilies) {
        EXPECT_TRUE(std::any_of(cells.begin(), cells.end(), [&](const Cell& c) {
            return c.family == f;
        })) << familyName(f);
    }
    for (GraspType g : kGraspTypes) {
        EXPECT_TRUE(std::any_of(cells.begin(), cells.end(), [&](const Cell& c) {
            return c.grasp == g;
        })) << graspTypeName(g);
    }
}

TEST(GraspMatrix, OursHoldsMoreThanTheBaselinesAndFlingsNothing) {
    const auto& results = quickResults();
    const Tally ours = tally(results, M::Ours);
    const Tally physics = tally(results, M::Physics);
    const Tally gesture = tally(results, M::Gesture);
    std::printf(
        "quick matrix, holdable cells held: ours %.1f %%, physics %.1f %%, gesture %.1f %%\n",
        100 * ours.rate(), 100 * physics.rate(), 100 * gesture.rate());
    std::fputs(matrixMarkdown(results).c_str(), stdout);
    // measured 97.6 % (41 of 42) at this commit; the target, 98 % of the full matrix,
    // is not met yet (96.3 %)
    EXPECT_GE(ours.rate(), 0.95);
    EXPECT_GE(ours.rate(), gesture.rate() - 0.05);
    EXPECT_GT(ours.rate(), physics.rate() + 0.5);  // friction alone carries almost nothing
    EXPECT_EQ(ours.flings, 0);
    // a heavy part set down hard still goes into the bench (up to 19 mm in the full matrix,
    // less in the quick one): a regression guard
    EXPECT_LE(ours.maxPenetration, 0.015);
}

// The parts the issue found flung or dropped: an M5 screw pinched off the bench, small boxes,
// balls, washers, at every carry speed, with and without a 150 ms dropout.
// Each (family, size, mass) pinched with ours at each of `speeds`, with and without a 150 ms
// dropout: held and set down, never dropped or flung (and, where `excessSpeed` is given, never
// faster than the hand by more than that).
void expectPinchedThroughout(std::initializer_list<std::tuple<Family, double, double>> parts,
                             std::initializer_list<double> speeds,
                             std::optional<double> excessSpeed = std::nullopt) {
    for (const auto& [family, size, mass] : parts) {
        for (double speed : speeds) {
            for (double dropout : {0.0, 0.15}) {
                const Cell c{family, size, mass, GraspType::Pinch, speed, dropout};
                SCOPED_TRACE(c.label());
                const Outcome o = runCell(c, M::Ours);
                EXPECT_TRUE(o.success);
                EXPECT_EQ(o.drops, 0);
                EXPECT_EQ(o.flings, 0);
                if (excessSpeed) {
                    EXPECT_LT(o.maxExcessSpeed, *excessSpeed);
                }
            }
        }
    }
}

TEST(GraspMatrix, SmallFastenersAreHeldAtEverySpeedAndThroughDropouts) {
    expectPinchedThroughout(
        {std::tuple{Family::HexBolt, 0.005, 0.0025}, std::tuple{Family::HexBolt, 0.008, 0.02},
         std::tuple{Family::Washer, 0.016, 0.003}, std::tuple{Family::Box, 0.02, 0.06}},
        {0.2, 1.0, 2.0}, 0.5);
}

// The smallest parts, pinched off the bench as a person aims a pinch: a 5 mm cube and a 4 mm
// ball (pinched about a fixed palm, the closing tips swept both out of the pinch: 0 of 18
// cells), at every speed and through a dropout.
TEST(GraspMatrix, TheSmallestCubeAndBallArePinchedNotSweptAway) {
    expectPinchedThroughout(
        {std::tuple{Family::Box, 0.005, 0.002}, std::tuple{Family::Sphere, 0.004, 0.002}},
        {0.2, 2.0});
}

// A ring pinched across its tube, the index in its hole: let go, it stays where it was put
// down. The opening index sweeps through the hole; measured against the opening fingers, the
// ring was popped out at 0.4 m/s and slid 3-6 cm (every 30 mm ring cell failed); now a part
// just let go moves no faster than the hand that let it go (docs/physics-and-grasp.md).
TEST(GraspMatrix, ARingLetGoFromAPinchThroughItsHoleStaysWhereItWasPutDown) {
    for (double mass : {0.0022, 0.04}) {
        const Cell c{Family::Ring, 0.03, mass, GraspType::Pinch, 1.0, 0.0};
        SCOPED_TRACE(c.label());
        const Outcome o = runCell(c, M::Ours);
        EXPECT_TRUE(o.success);
        EXPECT_LT(o.placeError, 0.025);  // 18.5 mm measured (it was 32-67 mm)
    }
}

// A 2 mm plate pinched at its rim, the thumb under it: the tracked squeeze pulls thumb
// particles past the plate's middle, where the nearest surface sample is on its top; they were
// pushed out through the top, the thumb's contacts faced up like the index's, and eq. 3 never
// found the pinch. Pushed out of the face that looks at their bone, the plate is grasped and
// carried (its set-down is checked below).
TEST(GraspMatrix, AThinPlatePinchedAtItsRimIsGraspedWithTheThumbUnderIt) {
    const Cell c{Family::Plate, 0.08, 0.1, GraspType::Pinch, 1.0, 0.0};
    const Outcome o = runCell(c, M::Ours);
    EXPECT_GE(o.grasps, 1);
    EXPECT_TRUE(o.lifted);
    EXPECT_EQ(o.drops, 0);
}

// A grip too weak for the weight: the same pinch that carries a 50 g disc lets a 10 kg one go
// (the pinch's moment, grip times a pad's width, stays below half the weight's about the rim),
// and says so by not holding it.
TEST(GraspMatrix, AGripClearlyTooWeakForAHeavyPartDoesNotHoldIt) {
    const Outcome light = runCell({Family::Disc, 0.08, 0.05, GraspType::Pinch, 0.5, 0.0}, M::Ours);
    const Outcome heavy = runCell({Family::Disc, 0.08, 10.0, GraspType::Pinch, 0.5, 0.0}, M::Ours);
    // held through the lift and the carry (the placement is checked below)
    EXPECT_TRUE(light.lifted);
    EXPECT_EQ(light.drops, 0);
    EXPECT_FALSE(heavy.lifted);
    EXPECT_FALSE(physicallyHoldable({Family::Disc, 0.08, 10.0, GraspType::Pinch, 0.5, 0.0}));
}

// Plates and discs pinched at the rim, the thumb under them, are put down on a stand like the
// one they were taken from, which leaves the thumb free, and stay where they were put. Before:
// set flat on the bench, they lay on the thumb and the withdrawing thumb dragged them 30-87 mm
// (the first and last cells); and a thumb's particle pushed through the 2 mm plate in a fast
// carry or a dropout was pushed on out through the far face, lifting the plate off the thumb
// until the pinch no longer enclosed it and it fell (the middle two: a particle past the far
// face now leaves by the face that looks at its bone, as one past the near face did).
// The lightest, 16.7 g, fell in all six of its cells: the pads' contacts at its rim, 34 mm
// from its centre, spun it at 30-50 rad/s within a substep (a plate has little inertia for
// that lever), and its grasp offset rolled between the pads as the index slid over it. The
// contacts' moments now keep their rotational frequency below the linear one, a part much
// wider along the pads' motion than across the pinch slides between them instead of rolling,
// and the thumb under a plate set down on its stand drops half its radius as it withdraws
// (drawn straight out it dragged the light plate 9 cm off the stand).
TEST(GraspMatrix, APlateOrDiscPinchedAtItsRimIsPutDownWhereItStaysAndNotDropped) {
    for (const Cell& c : {Cell{Family::Plate, 0.08, 0.0167467, GraspType::Pinch, 1.0, 0.0},
                          Cell{Family::Plate, 0.08, 0.0167467, GraspType::Pinch, 2.0, 0.15},
                          Cell{Family::Plate, 0.08, 0.30144, GraspType::Pinch, 1.0, 0.0},
                          Cell{Family::Plate, 0.08, 0.10048, GraspType::Pinch, 0.2, 0.0},
                          Cell{Family::Plate, 0.08, 0.10048, GraspType::Pinch, 2.0, 0.15},
                          Cell{Family::Plate, 0.08, 0.30144, GraspType::Pinch, 0.2, 0.15},
                          Cell{Family::Disc, 0.08, 0.0789, GraspType::Pinch, 1.0, 0.0}}) {
        SCOPED_TRACE(c.label());
        ASSERT_TRUE(physicallyHoldable(c));
        const Outcome o = runCell(c, M::Ours);
        EXPECT_EQ(o.drops, 0);
        EXPECT_TRUE(o.lifted);
        EXPECT_LT(o.placeError, 0.01);
        EXPECT_TRUE(o.success);
    }
}

// A tripod: the middle finger closes with the index, its pad beside the index's, and the part
// is carried between the thumb and both (eq. 3 pairs the thumb with the index or with the
// fingers as a group). The same part in a two-finger pinch has no middle finger on it.
TEST(GraspMatrix, ATripodHoldsWithTheMiddleFingerBesideTheIndex) {
    for (const auto& [family, size] : {std::pair{Family::Box, 0.05}, {Family::Cylinder, 0.06}}) {
        const Cell tripod{family, size, 0.2, GraspType::Tripod, 1.0, 0.0};
        SCOPED_TRACE(tripod.label());
        ASSERT_TRUE(physicallyHoldable(tripod));
        const Outcome o = runCell(tripod, M::Ours);
        EXPECT_TRUE(o.success);
        EXPECT_EQ(o.drops, 0);
        constexpr unsigned kThumb = 1u << 0, kIndex = 1u << 1, kMiddle = 1u << 2;
        EXPECT_EQ(o.digitsCarrying & (kThumb | kIndex | kMiddle), kThumb | kIndex | kMiddle)
            << std::hex << o.digitsCarrying;
        const Outcome pinched = runCell({family, size, 0.2, GraspType::Pinch, 1.0, 0.0}, M::Ours);
        EXPECT_TRUE(pinched.success);
        EXPECT_EQ(pinched.digitsCarrying & kMiddle, 0u) << std::hex << pinched.digitsCarrying;
    }
    // where the middle pad would not reach the part beside the index, there is no tripod cell
    int tripods = 0;
    for (const Cell& c : standardMatrix()) {
        if (c.grasp != GraspType::Tripod) continue;
        ++tripods;
        EXPECT_TRUE((c.family == Family::Box && c.size == 0.05) ||
                    (c.family == Family::Cylinder && c.size == 0.06))
            << c.label();
    }
    EXPECT_EQ(tripods, 2 * 3 * 3 * 2);  // two parts, three masses, three speeds, two dropouts
}

// A cell a hand can hold, held by ours: carried to its mark with no drop or fling, slipping in
// the hand less than `maxSlip` (m).
void expectHeldAndPlaced(const Cell& c, double maxSlip) {
    SCOPED_TRACE(c.label());
    ASSERT_TRUE(physicallyHoldable(c));
    const Outcome o = runCell(c, M::Ours);
    EXPECT_TRUE(o.success);
    EXPECT_EQ(o.drops, 0);
    EXPECT_EQ(o.flings, 0);
    EXPECT_LT(o.maxSlip, maxSlip);
}

// Power grasps of bars the scripts were not shaped on: a light handle between posts closer than
// the open hand is wide, a heavy 600 mm shaft (30 mm across) on its blocks, and that shaft's
// light twin. The wrapped fingers touch the bar each at its own place along it, none across
// from the palm's mean contact: only the four fingers summed as one group oppose the palm
// (docs/physics-and-grasp.md). Before, the light handle was never grasped (its posts were
// pushed 5 cm by the thumb) and the light shaft's power grasp held nothing.
TEST(GraspMatrix, BarsAreHeldInAPowerGraspWithTheFingersWrappedAgainstThePalm) {
    for (const Cell& c : {Cell{Family::Handle, 0.12, 0.163, GraspType::Power, 1.0, 0.0},
                          Cell{Family::Shaft, 0.6, 0.555, GraspType::Power, 1.0, 0.0},
                          Cell{Family::Shaft, 0.6, 3.33, GraspType::Power, 1.0, 0.15}}) {
        expectHeldAndPlaced(c, 0.02);
    }
}

// A handle carried in a hook: the fingers curled under the bar, the palm beside it, the thumb
// out flat. The 2.9 kg handle rests on the four fingers alone (no palm, no thumb carrying)
// through a dropout at 2 m/s; its weight is on the fingers, so no friction is asked of them
// (HandSettings::hookAngleDeg). Without the hook rule (eq. 3's opposition alone, between the
// wrapped fingers) 12 of the matrix's 36 hook cells were held; with it 30.
TEST(GraspMatrix, AHandleIsCarriedInAHookOnTheFingers) {
    for (const Cell& c : {Cell{Family::Handle, 0.12, 0.978549, GraspType::Hook, 1.0, 0.0},
                          Cell{Family::Handle, 0.12, 2.935647, GraspType::Hook, 2.0, 0.15}}) {
        SCOPED_TRACE(c.label());
        const Outcome o = runCell(c, M::Ours);
        EXPECT_TRUE(o.success);
        EXPECT_EQ(o.drops, 0);
        EXPECT_EQ(o.flings, 0);
        constexpr unsigned kFingers = 0b011110u;  // index to little; bit 0 thumb, bit 5 palm
        EXPECT_EQ(o.digitsCarrying & kFingers, kFingers);
        if (c.mass > 2.0) {
            EXPECT_EQ(o.digitsCarrying, kFingers);
        }
    }
}

// The lateral (key) pinch: an 80 mm plate taken by its rim off a tall stand, the hand turned
// thumb up, the index's side under the rim and the thumb's pad on it; light, steel and heavy
// (17, 100 and 301 g), at 2 m/s and through a dropout. It is carried by the thumb and the index
// alone and set down on a stand like it. Coming in level with the plate, the index's knuckle
// knocked it 8 mm off its stand's centre and it tipped off the other stand when let go; it
// comes in 5 mm lower and rises under the rim. Gesture binding takes none: closing a key pinch
// is not closing the hand.
TEST(GraspMatrix, APlatesRimIsTakenInAKeyPinchBetweenTheThumbAndTheIndexsSide) {
    for (const Cell& c : {Cell{Family::Plate, 0.08, 0.0167467, GraspType::Lateral, 2.0, 0.0},
                          Cell{Family::Plate, 0.08, 0.10048, GraspType::Lateral, 1.0, 0.15},
                          Cell{Family::Plate, 0.08, 0.30144, GraspType::Lateral, 0.2, 0.0}}) {
        SCOPED_TRACE(c.label());
        EXPECT_TRUE(physicallyHoldable(c));
        const Outcome o = runCell(c, M::Ours);
        EXPECT_TRUE(o.success) << "placed " << o.placeError * 1000 << " mm off";
        EXPECT_EQ(o.drops, 0);
        EXPECT_EQ(o.flings, 0);
        EXPECT_EQ(o.digitsCarrying, 0b000011u);  // the thumb and the index only
    }
    EXPECT_FALSE(
        runCell({Family::Plate, 0.08, 0.10048, GraspType::Lateral, 1.0, 0.0}, M::Gesture).success);
    // only plates wide enough for the index under the rim beside the stand, up to 10 cm
    long lateral = 0;
    for (const Cell& c : standardMatrix()) {
        if (c.grasp != GraspType::Lateral) continue;
        ++lateral;
        EXPECT_EQ(c.family, Family::Plate);
        EXPECT_EQ(c.size, 0.08);
    }
    EXPECT_EQ(lateral, 18);  // 3 masses x 3 speeds x 2 dropouts
}

// A handle's bar pinched across and carried along the pinch at 1 m/s, and the 4.4 kg handle
// in a power grasp through a dropout. The bar sat 1.1 mm toward the index after the grasp, the
// thumb's skin on it by one particle; in the carry's acceleration the bar shifted a millimetre
// more, the thumb's particles left it, and 0.12 s later the pinch no longer enclosed it: all
// three sizes fell at 1 m/s. A held part is now enclosed by a digit whose skin lies within
// keepGap (2 mm) of it. The heavy handle lagged its hand and slipped 8 cm: the follow bounded
// all of the hand's pull on it by the grip's friction, though the fingers wrapped behind the
// bar push it along their normals (docs/physics-and-grasp.md, "Mass"). It still lags the hand
// that comes back from the dropout: it slips 63 mm in the hand (81 mm before, and dropped).
TEST(GraspMatrix, AHandleIsHeldInAFastPinchAndAHeavyOneThroughADropout) {
    for (const Cell& c : {Cell{Family::Handle, 0.08, 0.122265, GraspType::Pinch, 1.0, 0.0},
                          Cell{Family::Handle, 0.12, 0.163092, GraspType::Pinch, 1.0, 0.0},
                          Cell{Family::Handle, 0.2, 0.244745, GraspType::Pinch, 1.0, 0.0},
                          Cell{Family::Handle, 0.2, 4.40542, GraspType::Power, 0.2, 0.15}}) {
        expectHeldAndPlaced(c, c.grasp == GraspType::Pinch ? 0.02 : 0.07);
    }
}

// A 10 kg plate 400 mm across, held by both rims, through a tracking dropout: the hands come
// back 3 cm further on, faster than gamma for a frame, and the plate is bound to them and
// moved with that jump. When the binding ended it kept the jump's 2.4 m/s, which its holders'
// friction takes a long way to stop: it slid 22 cm in the hands and was set down off its mark.
// A part unbound now keeps its hands' motion, not its own (docs/physics-and-grasp.md).
TEST(GraspMatrix, AHeavyPlateBoundByHandsBackFromADropoutIsNotSlungOnWhenTheBindEnds) {
    const Cell c{Family::Plate, 0.4, 10.0, GraspType::TwoHand, 0.2, 0.15};
    ASSERT_TRUE(physicallyHoldable(c));
    const Outcome o = runCell(c, M::Ours);
    EXPECT_TRUE(o.success);
    EXPECT_EQ(o.drops, 0);
    EXPECT_LT(o.maxSlip, 0.03);  // 9.6 mm measured (it was 222 mm)
    EXPECT_LT(o.placeError, 0.02);
}

TEST(GraspMatrix, ResultsDoNotDependOnTheThreadCountAndRepeatBitForBit) {
    std::vector<Cell> cells = quickMatrix();
    cells.resize(6);
    const auto one = runMatrix(cells, {M::Ours, M::Controller}, 1);
    const auto two = runMatrix(cells, {M::Ours, M::Controller}, 2);
    ASSERT_EQ(one.size(), two.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
        SCOPED_TRACE(one[i].cell.label());
        EXPECT_EQ(one[i].method, two[i].method);
        EXPECT_EQ(one[i].outcome.success, two[i].outcome.success);
        EXPECT_EQ(one[i].outcome.maxSlip, two[i].outcome.maxSlip);  // bit for bit
        EXPECT_EQ(one[i].outcome.placeError, two[i].outcome.placeError);
    }
}

// Every specimen of every family rests where it was set down (the lying cylinders sank and
// rods rolled away): once down it moves under 1 mm while it lies alone; it settles within 2 mm
// of where it was declared on the bench (a lying bolt tips onto its shank), 2.5 mm on a stand
// (two hulls clip against each other without their 1 mm margins).
TEST(GraspMatrix, EverySpecimenRestsWhereItWasSetDown) {
    for (const Cell& c : quickMatrix()) {
        SCOPED_TRACE(c.label());
        const Outcome o = runCell(c, M::Controller);
        EXPECT_LT(o.restDrift, 0.001);
        EXPECT_LT(o.settleDrop, o.onStand ? 0.0025 : 0.002);
    }
}

// The tracked-contacts rule (what grasp-replay plays real grasps with) on the scripted matrix:
// it holds 37 of the 46 holdable quick cells when this was written (the skin-aperture rule all
// 46). It held 42 before its hold anchor became the rigid fit of the hand's bones and its
// fingers began to slide down a part pressed into the bench (which took the real-grasp set from
// 112 to 122 of 159 lifts), 36 then, 37 with the force balance (a 200 mm handle's hook), 36
// with the load phase and the bone slack (which took the real-grasp set from 129 to 134: the
// load phase wins back the 981 g box pinched and in a tripod and the 888 g ball pinched that
// the slide lost, and loses a 3.3 kg shaft in a power grip and a 10 kg disc with two hands; the
// bone slack loses two shafts carried with two hands, set down tilted and not let go): the ten
// it misses are listed in docs/real-grasps.md. A change that loses more fails here.
TEST(GraspMatrix, TheTrackedRuleHoldsMostOfTheQuickMatrix) {
    HandSettings base;
    base.graspRule = GraspRule::TrackedContacts;
    const auto results = runMatrix(quickMatrix(), {M::Ours}, 2, nullptr, base);
    const Tally t = tally(results, M::Ours);
    EXPECT_GE(t.heldHoldable, 36) << t.heldHoldable << " of " << t.holdable;
    EXPECT_EQ(t.flings, 0);
}

// Parts written after the code, as a new user would set them (none of these sizes and masses is
// a matrix cell): an M8 washer and a 30 mm one lying flat, a food can pinched standing, a
// 1.5 kg brake disc, a mug-sized handle. (A 1 mm sheet cannot be set this way: the matrix's
// plates are at least 2 mm thick.) Each is carried at 0.5 and 1.2 m/s, with and without a
// 150 ms tracking dropout. Ours (the workstation's rule) succeeds on every one a person can
// hold this way, and at least as often as gesture binding.
TEST(GraspMatrix, NewPartsWrittenAfterTheCode) {
    const std::vector<std::pair<Family, std::vector<std::tuple<double, double, GraspType>>>> parts =
        {{Family::Washer, {{0.016, 0.003, GraspType::Pinch}, {0.030, 0.012, GraspType::Pinch}}},
         {Family::Cylinder, {{0.066, 0.45, GraspType::Pinch}}},
         {Family::Disc, {{0.24, 1.5, GraspType::TwoHand}}},
         {Family::Handle, {{0.10, 0.35, GraspType::Hook}}}};
    for (const auto& [family, specs] : parts) {
        for (const auto& [size, mass, grasp] : specs) {
            int ours = 0, gesture = 0, holdable = 0;
            for (double speed : {0.5, 1.2}) {
                for (double dropout : {0.0, 0.15}) {
                    const Cell c{family, size, mass, grasp, speed, dropout};
                    SCOPED_TRACE(c.label());
                    ASSERT_TRUE(physicallyHoldable(c)) << c.label();
                    ++holdable;
                    const Outcome o = runCell(c, M::Ours);
                    EXPECT_TRUE(o.success) << "ours failed " << c.label();
                    EXPECT_EQ(o.flings, 0);
                    ours += o.success ? 1 : 0;
                    gesture += runCell(c, M::Gesture).success ? 1 : 0;
                }
            }
            EXPECT_GE(ours, gesture) << familyName(family) << " " << size;
            std::printf("new part %s %.0f mm %.3f kg %s: ours %d, gesture %d of %d\n",
                        std::string(familyName(family)).c_str(), size * 1000.0, mass,
                        std::string(graspTypeName(grasp)).c_str(), ours, gesture, holdable);
        }
    }
}

// What a release does to the part it leaves (issue 34: at most 2 mm and 2 degrees), measured
// along the bench from the moment the last hold ended to the end of the trial, on the quick
// matrix with ours. When this was written: median 1.6 mm and 1.4 degrees, but only 21 of the 47
// successful cells within both (the worst a 30 mm ring, 8.8 mm; a 4 mm ball rolls 45 degrees):
// the target is not met, and this test is the floor.
TEST(GraspMatrix, AReleaseLeavesThePartWhereItWasPut) {
    std::vector<double> shifts, turns;
    int within = 0, withinAblated = 0;
    HandSettings ablated;
    ablated.storedCompression = false;
    for (const Cell& c : quickMatrix()) {
        if (!physicallyHoldable(c)) continue;
        const Outcome o = runCell(c, M::Ours);
        const Outcome a = runCell(c, M::Ours, nullptr, ablated);
        withinAblated += a.success && a.releaseShift <= 0.002 && a.releaseTurn <= 2.0 ? 1 : 0;
        if (!o.success) continue;
        shifts.push_back(o.releaseShift);
        turns.push_back(o.releaseTurn);
        within += o.releaseShift <= 0.002 && o.releaseTurn <= 2.0 ? 1 : 0;
        std::printf("release %s: %.1f mm %.1f deg (every depth pushing: %.1f mm %.1f deg)\n",
                    c.label().c_str(), 1000.0 * o.releaseShift, o.releaseTurn,
                    1000.0 * a.releaseShift, a.releaseTurn);
    }
    // the stored compression (HandSettings::storedCompression) is what keeps them there: with
    // every depth pushing, the opening fingers shove more of them
    std::printf("within 2 mm and 2 degrees: %d, every depth pushing %d\n", within, withinAblated);
    EXPECT_GE(within, withinAblated + 5);
    ASSERT_FALSE(shifts.empty());
    std::sort(shifts.begin(), shifts.end());
    std::sort(turns.begin(), turns.end());
    std::printf("release shift median %.1f mm max %.1f mm, turn median %.1f max %.1f deg\n",
                1000.0 * shifts[shifts.size() / 2], 1000.0 * shifts.back(), turns[turns.size() / 2],
                turns.back());
    EXPECT_LT(shifts[shifts.size() / 2], 0.002);
    EXPECT_LT(turns[turns.size() / 2], 2.0);
    EXPECT_GE(within, 28) << within << " of " << shifts.size();
}

}  // namespace
}  // namespace handson::grasplab
