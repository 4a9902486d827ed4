// The physical world with hands in it: pinch, lift, hold, carry, place; push; bind by gesture
// and controller; tracking dropouts; determinism. The hands are scripted (devices/HandScript).

#include <handson/core/HandScript.h>
#include <handson/core/Simulation.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>

#include "../support/GraspScripts.h"

namespace handson {
namespace {

using test::pinchLiftCarryPlace;
using test::TrialOptions;

// Bounds on how deep the skin goes into a part before it gives (documented in
// docs/physics-and-grasp.md): a particle by at most 12 mm, a bone capsule by at most 10 mm.
constexpr double kMaxParticlePenetration = 0.012;
constexpr double kMaxBonePenetration = 0.010;

TEST(AssistedGrasp, PinchLiftHoldCarryAndPlaceWithoutDropFlingOrSlip) {
    for (const test::TrialPart& part : test::graspParts()) {
        for (double speed : {0.2, 0.5, 1.0, 1.5, 2.0}) {
            SCOPED_TRACE(part.name + " carried at " + std::to_string(speed) + " m/s");
            TrialOptions o;
            o.carrySpeed = speed;
            const test::TrialResult r = pinchLiftCarryPlace(part, o);
            const SimulationMetrics& m = r.metrics;
            EXPECT_TRUE(r.graspedWhileHolding) << "let go during the 3 s hold";
            EXPECT_NEAR(r.liftedHeight, part.pose.position.y() + 0.1, 0.01);
            EXPECT_EQ(m.drops, 0);
            EXPECT_EQ(m.flings, 0);
            EXPECT_LT(m.maxSlip, 0.006);
            EXPECT_LT(m.maxExcessSpeed, 0.5 * 0.5);
            EXPECT_LT(m.maxParticlePenetration, kMaxParticlePenetration);
            EXPECT_LT(m.maxBonePenetration, kMaxBonePenetration);
            // fast carries cross gamma and bind; slow ones never do
            EXPECT_EQ(r.bound, r.peakHandSpeed > 1.0) << "peak hand speed " << r.peakHandSpeed;
            // opening the hand released it: it lies on the bench where it was put, at rest
            EXPECT_EQ(m.releases, 1);
            EXPECT_LT((r.placed - r.carryTarget).norm(), 0.02);
            EXPECT_NEAR(r.placed.y(), part.pose.position.y(), 0.002);
            EXPECT_LT(r.finalSpeed, 0.02);
        }
    }
}

// A user who goes on closing the pinch once the part is taken (a tracked hand squeezing, the
// desktop hand's pinch held down) closes the tracked fingers through it: the part stays held,
// is carried and put down where the hand puts it, and stays there when the hand opens (the
// fingers leaving it do not push it away). The skin gives under such a squeeze, so its
// penetration is not bounded here.
TEST(AssistedGrasp, APinchThatClosesOnThroughThePartKeepsHoldingIt) {
    for (const test::TrialPart& part : test::graspParts()) {
        for (double speed : {0.5, 1.5}) {
            SCOPED_TRACE(part.name + " squeezed, carried at " + std::to_string(speed) + " m/s");
            TrialOptions o;
            o.carrySpeed = speed;
            o.squeezeThrough = true;
            const test::TrialResult r = pinchLiftCarryPlace(part, o);
            const SimulationMetrics& m = r.metrics;
            EXPECT_TRUE(r.graspedWhileHolding) << "let go during the 3 s hold";
            EXPECT_NEAR(r.liftedHeight, part.pose.position.y() + 0.1, 0.015);
            EXPECT_EQ(m.drops, 0);
            EXPECT_EQ(m.flings, 0);
            EXPECT_EQ(m.releases, 1);
            EXPECT_LT((r.placed - r.carryTarget).norm(), 0.02);
            EXPECT_NEAR(r.placed.y(), part.pose.position.y(), 0.002);
            EXPECT_LT(r.finalSpeed, 0.02);
        }
    }
}

// A fixture, or a part the task runner has locked into its target, is pinched like any other:
// it is touched, never held, and counts in no grasp, release or drop.
TEST(AssistedGrasp, AStaticOrLockedPartIsNeverGraspable) {
    const test::TrialPart cube = test::graspParts().front();
    for (const InteractionMethod method :
         {InteractionMethod::Ours, InteractionMethod::Physics, InteractionMethod::Gesture}) {
        for (const bool locked : {false, true}) {
            SCOPED_TRACE(std::string(locked ? "locked" : "fixture") + " with method " +
                         std::to_string(static_cast<int>(method)));
            test::TrialPart part = cube;
            TrialOptions o;
            o.method = method;
            if (locked) {
                o.prepare = [&](Simulation& sim, PartId id) { sim.physics().lock(id, part.pose); };
            } else {
                part.mass = 0.0;
            }
            const test::TrialResult r = pinchLiftCarryPlace(part, o);
            EXPECT_FALSE(r.everHeld);
            EXPECT_EQ(r.metrics.grasps, 0);
            EXPECT_EQ(r.metrics.releases, 0);
            EXPECT_EQ(r.metrics.drops, 0);
            EXPECT_LT((r.placed - part.pose.position).norm(), 1e-9) << "it did not move";
        }
    }
}

TEST(AssistedGrasp, WithoutTheAssistPartsAreLostMoreOften) {
    // the paper's claim: the same scripts with the particle skin alone (friction only). A part
    // lost is one that did not arrive where the carry put it down (it slid out of the fingers
    // on the lift, or fell on the way: a drop)
    long ours = 0, physics = 0, oursLost = 0, physicsLost = 0;
    for (const test::TrialPart& part : test::graspParts()) {
        for (double speed : {0.2, 2.0}) {
            TrialOptions o;
            o.carrySpeed = speed;
            o.holdSeconds = 1.0;
            o.method = InteractionMethod::Ours;
            const test::TrialResult r = pinchLiftCarryPlace(part, o);
            ours += r.metrics.drops;
            if ((r.placed - r.carryTarget).norm() > 0.02) ++oursLost;
            o.method = InteractionMethod::Physics;
            const test::TrialResult p = pinchLiftCarryPlace(part, o);
            physics += p.metrics.drops;
            if ((p.placed - p.carryTarget).norm() > 0.02) ++physicsLost;
            EXPECT_EQ(p.metrics.grasps, 0) << "the ablation never grasps";
        }
    }
    std::printf(
        "8 pinch-and-carry trials: ours lost %ld (%ld drops), physics only lost %ld (%ld "
        "drops)\n",
        oursLost, ours, physicsLost, physics);
    EXPECT_EQ(ours, 0);
    EXPECT_EQ(oursLost, 0);
    EXPECT_GE(physicsLost, 4);
}

TEST(AssistedGrasp, ShortTrackingDropoutsDoNotDropAHeldPart) {
    for (const test::TrialPart& part : test::graspParts()) {
        SCOPED_TRACE(part.name);
        TrialOptions o;
        o.dropout = std::make_pair(1.0, 1.12);  // 120 ms without the hand, mid-hold
        const test::TrialResult r = pinchLiftCarryPlace(part, o);
        EXPECT_TRUE(r.graspedWhileHolding);
        EXPECT_EQ(r.metrics.drops, 0);
        EXPECT_LT(r.metrics.maxSlip, 0.005);
    }
}

TEST(AssistedGrasp, SameScriptTwiceGivesBitIdenticalTrajectories) {
    const test::TrialPart part = test::graspParts()[0];
    TrialOptions o;
    o.carrySpeed = 1.5;
    o.holdSeconds = 0.5;
    const auto a = pinchLiftCarryPlace(part, o).trajectory;
    const auto b = pinchLiftCarryPlace(part, o).trajectory;
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)), 0);
}

// A flat hand, palm facing +x, fingers away from the user, sweeping a box along the bench.
struct PushResult {
    double maxBoxSpeed = 0.0;
    double travel = 0.0;
    bool grasped = false;
    SimulationMetrics metrics;
};

// A 6 cm cube of `mass` (kg) resting on the bench at the origin.
PartId addCubeOnTheBench(Simulation& sim, double mass) {
    BodyDescription box;
    box.name = "box";
    box.shape = std::make_shared<PartShape>(PartShape{BoxShape{Vec3::Constant(0.03)}});
    box.mass = mass;
    box.pose.position = Vec3(0.0, 0.03, 0.0);
    return sim.addPart(box);
}

PushResult push(double peakSpeed, const HandSettings& settings = {}) {
    Simulation sim(settings);
    const PartId id = addCubeOnTheBench(sim, 0.3);
    Mat3 r;
    r.col(1) = -Vec3::UnitX();  // back of the hand away from the box
    r.col(2) = -Vec3::UnitZ();  // fingers
    r.col(0) = r.col(1).cross(r.col(2));
    auto palmAt = [&](double x) {
        Pose p;
        p.position = Vec3(x, 0.035, 0.045);
        p.rotation = Quat(r);
        return p;
    };
    HandScript script(Side::Right);
    const double from = -0.12, to = 0.02;
    script.key(0.0, palmAt(from), 0.0);
    script.key(0.3, palmAt(from), 0.0);
    script.key(0.3 + 1.5 * (to - from) / peakSpeed, palmAt(to), 0.0);
    script.holdUntil(script.duration() + 1.0);
    PushResult out;
    for (const HandFrame& f : scriptFrames({&script}, 110.0)) {
        sim.push(f);
        out.maxBoxSpeed = std::max(out.maxBoxSpeed, sim.physics().linearVelocity(id).norm());
        const GraspState s = sim.status(id).state;
        if (s == GraspState::Grasped || s == GraspState::Bound) out.grasped = true;
    }
    out.travel = sim.physics().pose(id).position.x();
    out.metrics = sim.metrics();
    return out;
}

TEST(Contacts, AFlatHandPushesABoxWithoutGraspingIt) {
    const PushResult slow = push(0.2);
    const PushResult fast = push(0.8);
    for (const PushResult* p : {&slow, &fast}) {
        EXPECT_FALSE(p->grasped);
        EXPECT_GT(p->travel, 0.02) << "the box was pushed along +x";
        EXPECT_EQ(p->metrics.flings, 0);
        EXPECT_LT(p->metrics.maxParticlePenetration, kMaxParticlePenetration);
        EXPECT_LT(p->metrics.maxBonePenetration, kMaxBonePenetration);
    }
    // a faster push (stiffer skin, eq. 5) transfers more momentum
    EXPECT_GT(fast.maxBoxSpeed, 1.5 * slow.maxBoxSpeed);
    EXPECT_GT(fast.travel, slow.travel);
    std::printf("push: slow %.3f m/s peak box speed, %.1f mm travel; fast %.3f m/s, %.1f mm\n",
                slow.maxBoxSpeed, slow.travel * 1e3, fast.maxBoxSpeed, fast.travel * 1e3);
}

// The tracked rule lets a tracked bone sit a few millimetres inside a part no hand holds without
// pushing it (HandSettings::trackedBoneSlack: real tracking puts fingers there), but the hand
// still pushes: the skin stops at the surface and presses, and a bone deeper than the slack
// pushes with the rest of its depth. The same push as above moves the box as far within a third.
TEST(Contacts, UnderTheTrackedRuleAFlatHandStillPushesABox) {
    HandSettings tracked;
    tracked.graspRule = GraspRule::TrackedContacts;
    const PushResult withSlack = push(0.2, tracked);
    tracked.trackedBoneSlack = 0.0;
    const PushResult withoutSlack = push(0.2, tracked);
    EXPECT_FALSE(withSlack.grasped);
    EXPECT_GT(withSlack.travel, 0.02) << "the box was pushed along +x";
    EXPECT_GT(withSlack.travel, 0.67 * withoutSlack.travel);
    EXPECT_EQ(withSlack.metrics.flings, 0);
    std::printf("tracked rule push: %.1f mm with the bone slack, %.1f mm without\n",
                withSlack.travel * 1e3, withoutSlack.travel * 1e3);
}

// A hand that sweeps over a heavy part at 2 m/s, its palm's skin grazing the part's top by
// 1 mm, does not take it along: the skin's friction on it is far below the bench's. A touched
// part's speed is bound (no faster than the skin by more than maxTouchSlip), not its motion
// relative to the skin: bounding that tethered any part a hand brushed to the hand, and set
// this box moving at metres a second whatever the forces. (Pressed 3 mm in, a 0.3 kg box is dragged
// along by the palm's friction, as a real one would be.)
TEST(Contacts, AHandGrazingAPartAtSpeedDoesNotDragItAlong) {
    HandSettings settings;
    Simulation sim(settings);
    const HandDimensions dims = HandDimensions::defaultAdult();
    const PartId id = addCubeOnTheBench(sim, 3.0);
    Mat3 m;
    m.col(1) = Vec3::UnitY();   // the back of the hand up, the palm down
    m.col(2) = -Vec3::UnitZ();  // fingers away from the user
    m.col(0) = m.col(1).cross(m.col(2));
    const double skin = 0.06 + settings.particleRadius - 0.001;  // the palm's skin 1 mm in
    auto palmAt = [&](double x) {
        Pose p;
        p.rotation = Quat(m);
        p.position = Vec3(x, skin + 0.5 * dims.palmThickness, 0.03);
        return p;
    };
    HandScript script(Side::Right, dims);
    script.key(0.0, palmAt(-0.2), 0.0);
    script.key(0.3, palmAt(-0.2), 0.0);
    script.key(0.5, palmAt(0.2), 0.0);  // 2 m/s
    script.holdUntil(1.5);
    double fastest = 0.0;
    long touched = 0;
    for (const HandFrame& f : scriptFrames({&script}, 110.0)) {
        sim.push(f);
        fastest = std::max(fastest, sim.physics().linearVelocity(id).norm());
        if (sim.status(id).contacts > 0) ++touched;
    }
    std::printf(
        "grazed at 2 m/s: the box's peak speed %.3f m/s, %ld frames touched, moved %.1f mm\n",
        fastest, touched, 1e3 * sim.physics().pose(id).position.x());
    EXPECT_GT(touched, 0) << "the hand touched the box";
    // measured 0.30 m/s and 14 mm (the curled fingers catch its edge); bound relative to the
    // skin, the same graze sent it off at 2.9 m/s, 29 cm
    EXPECT_LT(fastest, 0.6);
    EXPECT_LT(std::abs(sim.physics().pose(id).position.x()), 0.03);
    EXPECT_EQ(sim.metrics().flings, 0);
}

// The skin rests on the bench: an open hand, its back down, tracked 2 cm into the bench top and
// slid along it. Its particles stay on the top (the tracked skin below it), and come back to
// the tracked skin when the hand rises again. Off the bench's edge nothing holds them up.
TEST(Contacts, TheSkinRestsOnTheBenchTopInsteadOfPassingThroughIt) {
    HandSettings settings;
    Simulation sim(settings);
    const double r = settings.particleRadius;
    const HandDimensions dims = HandDimensions::defaultAdult();
    Pose palm;  // fingers away from the user
    {
        Mat3 m;
        m.col(1) = -Vec3::UnitY();  // the palm frame's +y is out of the back: the back down
        m.col(2) = -Vec3::UnitZ();
        m.col(0) = m.col(1).cross(m.col(2));
        palm.rotation = Quat(m);
    }
    auto at = [&](double x, double y) {
        Pose p = palm;
        p.position = Vec3(x, y, 0.1);
        return p;
    };
    const double surface = 0.5 * dims.palmThickness;  // the palm's skin at the bench top
    HandScript script(Side::Right, dims);
    script.key(0.0, at(0.0, surface + 0.05), 0.0);
    script.key(0.5, at(0.0, surface - 0.02), 0.0);  // 2 cm into the bench
    script.key(1.0, at(0.1, surface - 0.02), 0.0);  // slid 10 cm along it
    script.key(1.5, at(0.1, surface + 0.05), 0.0);  // and up again
    script.holdUntil(2.0);
    double lowest = 1.0, lowestTracked = 1.0;
    for (const HandFrame& f : scriptFrames({&script}, 90.0)) {
        sim.push(f);
        const HandState& h = sim.hands().hand(Side::Right);
        if (f.timestamp > 0.55 && f.timestamp < 1.0) {
            for (std::size_t i = 0; i < h.particles.position.size(); ++i) {
                const auto v = static_cast<std::size_t>(h.model->particleVertices[i]);
                lowest = std::min(lowest, h.particles.position[i].y());
                lowestTracked = std::min(lowestTracked, h.particleSkin[v].y());
            }
        }
    }
    EXPECT_LT(lowestTracked, -0.012) << "the tracked skin went into the bench";
    EXPECT_GT(lowest, r - 1e-9) << "a simulated particle went into the bench";
    EXPECT_GT(sim.metrics().benchContacts, 1000);
    EXPECT_GT(sim.metrics().maxBenchPenetration, 0.01);
    // raised again, the skin is back on the tracked hand
    const HandState& h = sim.hands().hand(Side::Right);
    double apart = 0.0;
    for (std::size_t i = 0; i < h.particles.position.size(); ++i) {
        const auto v = static_cast<std::size_t>(h.model->particleVertices[i]);
        apart = std::max(apart, (h.particles.position[i] - h.particleSkin[v]).norm());
    }
    EXPECT_LT(apart, 0.002);

    // over the edge of the bench (it ends at x = 0.8) the same hand goes down freely
    Simulation beyond(settings);
    HandScript off(Side::Right, dims);
    off.key(0.0, at(1.0, surface + 0.05), 0.0);
    off.key(0.5, at(1.0, surface - 0.02), 0.0);
    off.holdUntil(0.8);
    for (const HandFrame& f : scriptFrames({&off}, 90.0))
        beyond.push(f);
    EXPECT_EQ(beyond.metrics().benchContacts, 0);
}

// A 1 cm dowel lying on the bench, pinched, lifted, then the thumb slides along it (its
// metacarpal flexes 8 degrees): how far does the dowel turn relative to the palm?
struct TurnResult {
    double turnDeg = 0.0;
    GraspState state = GraspState::Free;
    double height = 0.0;
    SimulationMetrics metrics;
};

TurnResult turnInTheFingers(InteractionMethod method) {
    HandSettings settings;
    settings.method = method;
    Simulation sim(settings);
    BodyDescription d;
    d.name = "dowel";
    d.mass = 0.05;
    d.shape = std::make_shared<PartShape>(PartShape{CylinderShape{0.005, 0.03}});
    d.pose.position = Vec3(0.0, 0.005, 0.0);
    d.pose.rotation = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));
    const PartId id = sim.addPart(d);
    const HandDimensions dims = HandDimensions::defaultAdult();
    const PinchGrip grip = pinchGripFor(dims, Side::Right, 0.01, 0.002);
    const PinchGrip open = pinchGripFor(dims, Side::Right, 0.04, 0.0);
    const Pose palm = palmForGrip(grip, d.pose.position - Vec3(0.0, 0.001, 0.0), Vec3::UnitX());
    auto at = [&](const Vec3& offset) {
        Pose p = palm;
        p.position += offset;
        return p;
    };
    const Vec3 up(0.0, 0.06, 0.0);
    HandScript script(Side::Right, dims);
    double t = 0.0;
    script.key(t, at(Vec3(0.0, 0.08, 0.0)), 0.0, open.pinch);
    script.key(t += 1.0, at(Vec3::Zero()), 0.0, open.pinch);
    script.key(t += 0.4, at(Vec3::Zero()), 0.0, grip.pinch);
    script.key(t += 0.6, at(up), 0.0, grip.pinch);
    script.key(t += 0.3, at(up), 0.0, grip.pinch);
    const double slideStart = t;
    HandPose slid = HandPose::fromGrip(at(up), 0.0, grip.pinch);
    slid.fingers[0].flex[0] += degToRad(8.0);
    script.key(t += 1.0, slid);
    script.key(t += 0.5, slid);
    std::optional<Quat> start;
    TurnResult r;
    for (const HandFrame& f : scriptFrames({&script}, 110.0)) {
        sim.push(f);
        const Quat relative =
            sim.hands().hand(Side::Right).pose.bones[kPalmBone].rotation.conjugate() *
            sim.physics().pose(id).rotation;
        if (!start && f.timestamp >= slideStart) start = relative;
        if (start) r.turnDeg = radToDeg(start->angularDistance(relative));
    }
    r.state = sim.status(id).state;
    r.height = sim.physics().pose(id).position.y();
    r.metrics = sim.metrics();
    return r;
}

TEST(AssistedGrasp, FingersTurnAPinchedPartButAGestureBindingCannot) {
    const TurnResult ours = turnInTheFingers(InteractionMethod::Ours);
    const TurnResult gesture = turnInTheFingers(InteractionMethod::Gesture);
    std::printf("thumb slide: the dowel turns %.1f deg with ours, %.2f deg with gesture\n",
                ours.turnDeg, gesture.turnDeg);
    // ours: the part turns in the fingers and stays held (not parented to the hand)
    EXPECT_GT(ours.turnDeg, 5.0);
    EXPECT_EQ(ours.state, GraspState::Grasped);
    EXPECT_GT(ours.height, 0.05);
    // gesture: bound rigidly, it cannot turn
    EXPECT_EQ(gesture.state, GraspState::Bound);
    EXPECT_LT(gesture.turnDeg, 0.5);
    EXPECT_GT(gesture.height, 0.05);
    for (const TurnResult* r : {&ours, &gesture}) {
        EXPECT_EQ(r->metrics.drops, 0);
        EXPECT_EQ(r->metrics.flings, 0);
        EXPECT_LT(r->metrics.maxParticlePenetration, kMaxParticlePenetration);
        EXPECT_LT(r->metrics.maxBonePenetration, kMaxBonePenetration);
    }
}

TEST(AssistedGrasp, TwoHandsPressingOpposingFacesLiftACrateTogether) {
    Simulation sim;
    BodyDescription d;
    d.name = "crate";
    d.mass = 1.0;
    d.shape = std::make_shared<PartShape>(PartShape{BoxShape{Vec3(0.1, 0.06, 0.08)}});
    d.pose.position = Vec3(0.0, 0.06, 0.0);
    const PartId id = sim.addPart(d);
    // palms facing each other on the crate's x faces, fingers away from the user
    auto palm = [](Side s, double x, double y) {
        Mat3 r;
        r.col(2) = -Vec3::UnitZ();
        r.col(1) = Vec3(s == Side::Right ? 1.0 : -1.0, 0.0, 0.0);  // backs of the hands out
        r.col(0) = r.col(1).cross(r.col(2));
        Pose p;
        p.position = Vec3(s == Side::Right ? x : -x, 0.06 + y, 0.05);
        p.rotation = Quat(r);
        return p;
    };
    const double pressed = 0.1 + 0.013 - 0.003;  // palm skin 3 mm into each face
    HandScript left(Side::Left), right(Side::Right);
    for (HandScript* h : {&left, &right}) {
        const Side s = h->side();
        h->key(0.0, palm(s, pressed + 0.05, 0.0), 0.1);
        h->key(1.0, palm(s, pressed, 0.0), 0.1);
        h->key(1.3, palm(s, pressed, 0.0), 0.1);
        h->key(2.3, palm(s, pressed, 0.15), 0.1);
        h->key(3.3, palm(s, pressed, 0.15), 0.1);
        // hands apart: let go (10 cm: the thumbs reach 4-5 cm in front of the palms)
        h->key(3.8, palm(s, pressed + 0.1, 0.15), 0.1);
        h->holdUntil(5.0);
    }
    bool bothHeld = true;
    double top = 0.0;
    for (const HandFrame& f : scriptFrames({&left, &right}, 110.0)) {
        sim.push(f);
        if (f.timestamp > 1.3 && f.timestamp < 3.3) {
            const PartStatus& st = sim.status(id);
            bothHeld = bothHeld && st.heldBy[0] && st.heldBy[1];
        }
        top = std::max(top, sim.physics().pose(id).position.y());
    }
    EXPECT_TRUE(bothHeld) << "each hand holds the crate through the lift";
    EXPECT_GT(top, 0.06 + 0.14);
    EXPECT_NE(sim.status(id).state, GraspState::Grasped);
    EXPECT_NEAR(sim.physics().pose(id).position.y(), 0.06, 0.003);  // back on the bench
    EXPECT_EQ(sim.metrics().flings, 0);
    EXPECT_LT(sim.metrics().maxBonePenetration, kMaxBonePenetration);
}

// The lateral (key) pinch: a 70 x 25 x 2 mm steel plate (27 g, a key or a card) lies with 25 mm
// of its end over the edge of a stand; the hand, thumb up and fingers curled, has the index's
// side under the plate's end, and the thumb swings in onto its top. The thumb and the index
// oppose across the plate: it is grasped and lifted 8 cm off the stand, held by the thumb and
// the index alone, and set back down when the thumb lets go.
TEST(AssistedGrasp, ALateralPinchHoldsAPlateBetweenTheThumbAndTheSideOfTheIndex) {
    const double plateHalf = 0.001;
    const double top = 0.1;  // the stand's top: the plate's underside
    // the hand turned thumb up (across the plate: world +y), the plate running off along world
    // +x, the thumb's pad meeting the index's side on the plate's mid-plane
    const Vec3 gapWorld(0.0, top + plateHalf, 0.0);
    const Pose palm = lateralPalm(HandDimensions::defaultAdult(), Side::Right, gapWorld,
                                  Vec3::UnitY(), Vec3::UnitX(), 2.0 * plateHalf);

    Simulation sim;
    BodyDescription stand;
    stand.name = "stand";
    stand.mass = 0.0;
    stand.shape = std::make_shared<PartShape>(PartShape{BoxShape{Vec3(0.03, 0.5 * top, 0.03)}});
    stand.pose.position = Vec3(gapWorld.x() + 0.015 + 0.03, 0.5 * top, gapWorld.z());
    sim.addPart(stand);
    BodyDescription plate;
    plate.name = "plate";
    plate.mass = 0.07 * 0.025 * 0.002 * 7850;
    plate.shape = std::make_shared<PartShape>(PartShape{BoxShape{Vec3(0.035, plateHalf, 0.0125)}});
    plate.pose.position = Vec3(gapWorld.x() - 0.01 + 0.035, gapWorld.y(), gapWorld.z());
    const PartId id = sim.addPart(plate);

    HandScript hand(Side::Right);
    auto lifted = [&](double dy) {
        Pose p = palm;
        p.position.y() += dy;
        return p;
    };
    hand.key(0.0, HandPose::lateral(palm, 0.3));
    hand.key(0.8, HandPose::lateral(palm, 0.3));
    hand.key(1.3, HandPose::lateral(palm, kPressedPinch));
    hand.key(1.6, HandPose::lateral(palm, kPressedPinch));
    hand.key(2.6, HandPose::lateral(lifted(0.08), kPressedPinch));
    hand.key(3.4, HandPose::lateral(lifted(0.08), kPressedPinch));
    hand.key(4.4, HandPose::lateral(lifted(0.0), kPressedPinch));
    hand.key(4.9, HandPose::lateral(lifted(0.0), 0.3));
    hand.holdUntil(5.5);
    bool heldUp = true, onlyThumbAndIndex = true;
    double highest = 0.0;
    for (const HandFrame& f : scriptFrames({&hand}, 110.0)) {
        sim.push(f);
        if (f.timestamp > 2.6 && f.timestamp < 3.4) {
            heldUp = heldUp && isHeld(sim.status(id).state);
            for (const Contact& c : sim.contacts()) {
                if (c.part == id && boneFinger(c.bone) > 1) onlyThumbAndIndex = false;
            }
        }
        highest = std::max(highest, sim.physics().pose(id).position.y());
    }
    EXPECT_TRUE(heldUp) << "held through the lift";
    EXPECT_GT(highest, top + 0.07);
    EXPECT_TRUE(onlyThumbAndIndex) << "the middle finger, ring or little finger touched it";
    EXPECT_FALSE(isHeld(sim.status(id).state)) << "the thumb let go";
    EXPECT_NEAR(sim.physics().pose(id).position.y(), top + plateHalf, 0.003);  // back down
    EXPECT_EQ(sim.metrics().drops, 0);
    EXPECT_EQ(sim.metrics().flings, 0);
}

BodyDescription cubeAt(const Vec3& position, const std::string& name = "cube") {
    BodyDescription d;
    d.name = name;
    d.shape = std::make_shared<PartShape>(PartShape{BoxShape{Vec3::Constant(0.025)}});
    d.mass = 0.2;
    d.pose.position = position;
    return d;
}

TEST(GestureBinding, AGrabNearAPartBindsItRigidlyUntilTheHandOpens) {
    HandSettings settings;
    settings.method = InteractionMethod::Gesture;
    Simulation sim(settings);
    const PartId cube = sim.addPart(cubeAt(Vec3(0.0, 0.025, 0.0)));
    const PartId far = sim.addPart(cubeAt(Vec3(0.4, 0.025, 0.0), "far"));
    const HandDimensions dims = HandDimensions::defaultAdult();
    const PinchGrip grip = pinchGripFor(dims, Side::Right, 0.05, 0.0);
    const Pose palm = palmForGrip(grip, Vec3(0.0, 0.03, 0.0), Vec3::UnitX());
    auto at = [&](const Vec3& offset) {
        Pose p = palm;
        p.position += offset;
        return p;
    };
    HandScript script(Side::Right, dims);
    script.key(0.0, at(Vec3::Zero()), 0.0, grip.pinch);  // open enough: no grab
    script.key(0.5, at(Vec3::Zero()), 0.0, grip.pinch);
    script.key(0.9, at(Vec3::Zero()), 1.0, grip.pinch);  // fist: grab strength ~1
    script.key(1.2, at(Vec3::Zero()), 1.0, grip.pinch);
    script.key(2.0, at(Vec3(0.1, 0.15, -0.1)), 1.0, grip.pinch);
    script.key(2.3, at(Vec3(0.1, 0.15, -0.1)), 1.0, grip.pinch);
    script.key(2.6, at(Vec3(0.1, 0.15, -0.1)), 0.0, 0.0);  // open
    script.holdUntil(4.0);
    std::optional<Pose> boundOffset;
    double maxDrift = 0.0;
    bool boundBeforeGrab = false;
    for (const HandFrame& f : scriptFrames({&script}, 110.0)) {
        sim.push(f);
        const GraspState s = sim.status(cube).state;
        const Pose& hand = sim.hands().hand(Side::Right).pose.bones[kPalmBone];
        const Pose part = sim.physics().pose(cube);
        const Vec3 relative = hand.rotation.conjugate() * (part.position - hand.position);
        if (f.timestamp < 0.5 && s == GraspState::Bound) boundBeforeGrab = true;
        if (s == GraspState::Bound) {
            if (!boundOffset) boundOffset = Pose{relative, Quat::Identity()};
            maxDrift = std::max(maxDrift, (relative - boundOffset->position).norm());
        }
        if (f.timestamp > 1.3 && f.timestamp < 2.3) {
            EXPECT_EQ(s, GraspState::Bound) << f.timestamp;
        }
    }
    EXPECT_FALSE(boundBeforeGrab);
    ASSERT_TRUE(boundOffset.has_value());
    EXPECT_LT(maxDrift, 0.0005) << "a gesture binding is rigid";
    EXPECT_NE(sim.status(cube).state, GraspState::Bound);
    // let go, it fell back onto the bench where the hand opened
    const Pose rest = sim.physics().pose(cube);
    EXPECT_NEAR(rest.position.y(), 0.025, 0.003);
    EXPECT_NEAR(rest.position.x(), 0.1, 0.03);
    EXPECT_EQ(sim.status(far).state, GraspState::Free);
    EXPECT_LT((sim.physics().pose(far).position - Vec3(0.4, 0.025, 0.0)).norm(), 1e-3);
}

HandFrame noHands(double t) {
    HandFrame f;
    f.timestamp = t;
    return f;
}

ControllerFrame wand(const Pose& pose, double trigger) {
    ControllerFrame c;
    c.controllers[sideIndex(Side::Right)] = ControllerState{pose, trigger};
    return c;
}

Pose pointing(const Vec3& from, const Vec3& to) {
    // the wand points along its -z
    Pose p;
    p.position = from;
    p.rotation = Quat::FromTwoVectors(-Vec3::UnitZ(), (to - from).normalized());
    return p;
}

TEST(ControllerBinding, TriggerWithinReachBindsTheNearestPartAndReleasesOnTriggerUp) {
    HandSettings settings;
    settings.method = InteractionMethod::Controller;
    Simulation sim(settings);
    const PartId near = sim.addPart(cubeAt(Vec3(0.0, 0.025, 0.0)));
    const PartId other = sim.addPart(cubeAt(Vec3(0.15, 0.025, 0.0), "other"));
    double t = 0.0;
    const double dt = 1.0 / 90.0;
    // the wand tip 2 cm above the near cube
    Pose pose = pointing(Vec3(0.0, 0.07, 0.0), Vec3(0.0, 0.0, 0.0));
    for (int i = 0; i < 20; ++i)
        sim.push(noHands(t += dt), wand(pose, 0.0));
    EXPECT_EQ(sim.status(near).state, GraspState::Free);
    sim.push(noHands(t += dt), wand(pose, 1.0));
    EXPECT_EQ(sim.status(near).state, GraspState::Bound);
    EXPECT_EQ(sim.status(other).state, GraspState::Free);
    // carry it 20 cm up and over, rigidly, then let go
    std::optional<Vec3> offset;
    for (int i = 1; i <= 60; ++i) {
        Pose moved = pose;
        moved.position += Vec3(-0.2, 0.2, 0.0) * (i / 60.0);
        sim.push(noHands(t += dt), wand(moved, 1.0));
        const Vec3 now = sim.physics().pose(near).position - moved.position;
        if (!offset) offset = now;
        // rigid, up to the part of a substep by which the physics trails the frame's time
        // (the wand moves 3.3 mm a frame here, 1.4 mm a substep)
        EXPECT_LT((now - *offset).norm(), 1.5e-3) << "step " << i;
    }
    EXPECT_NEAR(sim.physics().pose(near).position.y(), 0.225, 0.002);
    Pose up = pose;
    up.position += Vec3(-0.2, 0.2, 0.0);
    sim.push(noHands(t += dt), wand(up, 0.1));
    EXPECT_EQ(sim.status(near).state, GraspState::Released);
    for (int i = 0; i < 180; ++i)
        sim.push(noHands(t += dt), wand(up, 0.0));
    EXPECT_NEAR(sim.physics().pose(near).position.y(), 0.025, 0.003);
    EXPECT_EQ(sim.metrics().drops, 0);
    EXPECT_EQ(sim.metrics().grasps, 1);
}

// The world is solid for what a hand holds: a part bound rigidly to a wand (the hardest drive
// there is: the follow closes its whole error each substep) is driven 6 cm into the bench and
// then 6 cm into a fixture wall. It stays on the bench top and on its side of the wall, and
// let go there it rests on the bench, not under it.
TEST(ControllerBinding, ABoundPartDrivenIntoTheBenchAndAFixtureStopsAtThemAndRestsOnTheBench) {
    HandSettings settings;
    settings.method = InteractionMethod::Controller;
    Simulation sim(settings);
    const PartId cube = sim.addPart(cubeAt(Vec3(0.0, 0.025, 0.0)));
    BodyDescription wall;
    wall.name = "wall";
    wall.shape = std::make_shared<PartShape>(PartShape{BoxShape{Vec3(0.01, 0.05, 0.1)}});
    wall.mass = 0.0;
    wall.pose.position = Vec3(0.1, 0.05, 0.0);  // its face at x = 0.09
    sim.addPart(wall);
    double t = 0.0;
    const double dt = 1.0 / 90.0;
    const Pose pose = pointing(Vec3(0.0, 0.07, 0.0), Vec3(0.0, 0.0, 0.0));
    sim.push(noHands(t += dt), wand(pose, 0.0));
    sim.push(noHands(t += dt), wand(pose, 1.0));
    ASSERT_EQ(sim.status(cube).state, GraspState::Bound);
    auto lowest = [&] { return sim.physics().bounds(cube).min().y(); };
    double deepest = 0.0, furthest = -1.0;
    Vec3 at = Vec3::Zero();  // where the wand is, from where it took the cube
    auto drive = [&](const Vec3& to, int frames) {
        const Vec3 from = at;
        for (int i = 1; i <= frames; ++i) {
            at = from + (to - from) * std::min(1.0, i / 30.0);
            Pose moved = pose;
            moved.position += at;
            sim.push(noHands(t += dt), wand(moved, 1.0));
            deepest = std::min(deepest, lowest());
            furthest = std::max(furthest, sim.physics().bounds(cube).max().x());
        }
    };
    drive(Vec3(0.0, -0.06, 0.0), 60);  // 6 cm down, into the bench
    EXPECT_GT(deepest, -0.005) << "the held part went into the bench";
    EXPECT_EQ(sim.status(cube).state, GraspState::Bound);
    drive(Vec3(0.12, -0.06, 0.0), 60);  // and on into the wall (the cube's face would be at 0.145)
    EXPECT_GT(deepest, -0.005) << "the held part went into the bench";
    EXPECT_LT(furthest, 0.09 + 0.003) << "the held part went into the wall";
    Pose end = pose;
    end.position += Vec3(0.12, -0.06, 0.0);
    for (int i = 0; i < 180; ++i)
        sim.push(noHands(t += dt), wand(end, 0.0));
    EXPECT_NE(sim.status(cube).state, GraspState::Bound);
    EXPECT_NEAR(sim.physics().pose(cube).position.y(), 0.025, 0.003) << "it rests on the bench";
    EXPECT_LT(sim.physics().bounds(cube).max().x(), 0.09 + 0.003);
    EXPECT_EQ(sim.metrics().drops, 0);
}

TEST(ControllerBinding, TheRayGrabsAPartAtADistance) {
    HandSettings settings;
    settings.method = InteractionMethod::Controller;
    Simulation sim(settings);
    const PartId target = sim.addPart(cubeAt(Vec3(0.3, 0.025, -0.8)));
    const PartId other = sim.addPart(cubeAt(Vec3(-0.3, 0.025, -0.8), "other"));
    double t = 0.0;
    const double dt = 1.0 / 90.0;
    const Vec3 hand(0.0, 0.4, 0.3);
    // pointing at nothing: the trigger grabs nothing
    Pose away = pointing(hand, hand + Vec3(0.0, 1.0, 0.0));
    sim.push(noHands(t += dt), wand(away, 0.0));
    sim.push(noHands(t += dt), wand(away, 1.0));
    EXPECT_EQ(sim.status(target).state, GraspState::Free);
    sim.push(noHands(t += dt), wand(away, 0.0));
    // pointing at the target, 1.2 m away
    const Pose aim = pointing(hand, Vec3(0.3, 0.025, -0.8));
    sim.push(noHands(t += dt), wand(aim, 0.0));
    sim.push(noHands(t += dt), wand(aim, 1.0));
    ASSERT_EQ(sim.status(target).state, GraspState::Bound);
    EXPECT_EQ(sim.status(other).state, GraspState::Free);
    // swing the wand: the part moves with it at its distance
    for (int i = 1; i <= 45; ++i) {
        Pose swung = aim;
        swung.rotation =
            (Quat(Eigen::AngleAxisd(degToRad(10.0) * i / 45.0, Vec3::UnitY())) * aim.rotation)
                .normalized();
        sim.push(noHands(t += dt), wand(swung, 1.0));
    }
    const Vec3 moved = sim.physics().pose(target).position;
    EXPECT_GT((moved - Vec3(0.3, 0.025, -0.8)).norm(), 0.1);
    EXPECT_NEAR((moved - hand).norm(), (Vec3(0.3, 0.025, -0.8) - hand).norm(), 0.005);
    sim.push(noHands(t += dt), wand(aim, 0.0));
    EXPECT_EQ(sim.status(target).state, GraspState::Released);
}

}  // namespace
}  // namespace handson
