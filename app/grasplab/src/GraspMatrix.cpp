#include <handson/grasplab/GraspMatrix.h>

#include <handson/core/HandScript.h>
#include <handson/core/ParallelFor.h>
#include <handson/core/Simulation.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

#include "Specimens.h"

namespace handson::grasplab {

namespace {

constexpr double kRate = 90.0;          // Hz, as the reference scripts
constexpr double kSettleSeconds = 1.0;  // the part settles alone before the hand comes
constexpr double kLift = 0.1;           // m
constexpr double kCarry = 0.3;          // m, along -z
constexpr double kTolerance = 0.03;     // m, of the carry and the placement

std::string format(const char* f, double v) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, f, v);
    return buffer;
}

// How hard the fingers close past the surface (m per side): a technician grips a heavier part
// harder.
double squeezeFor(double mass) {
    return std::min(0.002 + 0.001 * mass, 0.006);
}

// Where a grip puts the palm, and how open and closed the hand is there.
struct GripPlan {
    Side side = Side::Right;
    Pose palm;      // closed on the part
    Pose approach;  // where it comes from
    double openGrip = 0.0, openPinch = 0.0;
    double closedGrip = 0.0, closedPinch = 0.0;
    // open, the thumb is held out flat in the palm's plane (a hand coming down on a bar or
    // leaving it; relaxed, the thumb hangs 5 cm below the palm, under the bar)
    // closed, it comes from there only this share of the way to where the grip would take it:
    // a hand wrapped round a bar presses the thumb on the bar, it does not drive it past it
    // (and, opening, sweep the bar up through the palm)
    bool thumbOut = false;
    double thumbShare = 1.0;
    // a tripod: the middle finger flexes with the index
    bool tripod = false;
    // a lateral pinch: the hand posed by HandPose::lateral, the pinch its closing; it comes in
    // this far below where it closes (the index's side slides in under the part's rim, clear
    // of its edge) and rises into place
    bool lateral = false;
    Vec3 under = Vec3::Zero();
    Vec3 retreat = Vec3::Zero();  // how it leaves (world)
    // a pinch closing: the palm and the pinch from open (first) to closed (last); the palm
    // moves as the fingers close so that the tips' midpoint stays on the grip point (as a
    // person aims a pinch at a small part; about a fixed palm the tips sweep 12-16 mm along
    // the fingers and push a 5 mm part out of the pinch)
    struct Key {
        Pose palm;
        double pinch = 0.0;
    };
    std::vector<Key> closing;
};

// m: the palm of a hook stands this far off the bar (it carries nothing)
constexpr double kHookClearance = 0.008;

GripPlan plan(const HandGrip& g, const Pose& partPose, double squeeze, InteractionMethod method) {
    const HandDimensions dims = HandDimensions::defaultAdult();
    const bool gesture = method == InteractionMethod::Gesture;
    GripPlan p;
    p.side = g.side;
    const Vec3 centre = partPose.toTransform() * g.centre;
    const Vec3 axis = partPose.rotation * g.axis;
    const Vec3 approach = partPose.rotation * g.approach;
    switch (g.kind) {
        case HandGrip::Kind::Pinch: {
            p.tripod = g.tripod;
            const PinchGrip closed = pinchGripFor(dims, g.side, g.width, squeeze);
            const PinchGrip open = pinchGripFor(dims, g.side, g.width + 0.03, 0.0);
            const Vec3 facing = partPose.rotation * g.palmFacing;
            p.palm = palmForGrip(closed, centre, axis, facing);
            p.openPinch = open.pinch;
            p.closedPinch = gesture ? 1.0 : closed.pinch;
            // a pinch across a small width (a small part, or a thin one at its rim) is aimed:
            // the tips close about the grip point; a wider one closes about the palm, the way a
            // hand closes on a part it can see it will not push away. A hand holding a wand
            // keeps it still as it pulls the trigger
            constexpr int kCloseKeys = 6;
            const bool aimed =
                g.width <= kAimedPinchWidth && method != InteractionMethod::Controller;
            if (aimed) {
                // the palm keeps its turn and only moves (turned as well, it swung a part
                // already held by its rim up by centimetres); gesture binding closes its fist
                // on the same path
                const std::vector<Pose> palms = aimedClosing(
                    dims, g.side, p.palm, open.pinch, closed.pinch, g.closeAbout, kCloseKeys);
                for (int k = 0; k <= kCloseKeys; ++k) {
                    const double f = static_cast<double>(k) / kCloseKeys;
                    p.closing.push_back({palms[static_cast<std::size_t>(k)],
                                         open.pinch + f * (p.closedPinch - open.pinch)});
                }
            }
            p.retreat = 0.1 * approach;
            break;
        }
        case HandGrip::Kind::Power: {
            // the palm on the bar, facing down, the bar across the hand below the knuckles
            PowerGrip power = powerGripFor(dims, g.side, centre, axis, g.width, squeeze);
            if (gesture) power = closedToFist(dims, g.side, power, squeeze);
            p.palm = power.palm;
            p.openGrip = 0.0;
            p.closedGrip = power.grip;
            p.thumbOut = true;
            p.thumbShare = power.thumbShare;
            p.retreat = Vec3(0, 0.1, 0);
            break;
        }
        case HandGrip::Kind::Hook: {
            // the power grasp turned a quarter about the bar: the palm beside the bar on its
            // far side, facing the user, clear of it by kHookClearance; the fingers hang past
            // the bar and curl under it toward the user; the thumb out flat, off the bar. Open,
            // the fingers are half curled (straight, they would reach the handle's base)
            PowerGrip power = powerGripFor(dims, g.side, centre, axis, g.width, squeeze);
            const Quat quarter(Eigen::AngleAxisd(-kPi / 2, axis.normalized()));
            Pose palm;
            palm.rotation = (quarter * power.palm.rotation).normalized();
            palm.position = centre + quarter * (power.palm.position - centre);
            // the palm to face the user (+z): the quarter turn the other way if it does not
            const Vec3 facing = palm.rotation * -Vec3::UnitY();
            if (facing.z() < 0.0) {
                const Quat back(Eigen::AngleAxisd(kPi / 2, axis.normalized()));
                palm.rotation = (back * power.palm.rotation).normalized();
                palm.position = centre + back * (power.palm.position - centre);
            }
            palm.position -= kHookClearance * (palm.rotation * -Vec3::UnitY());
            p.palm = palm;
            p.openGrip = 0.4;
            p.closedGrip = gesture ? 1.0 : power.grip;
            p.thumbOut = true;
            p.thumbShare = 0.0;
            p.retreat = palm.rotation * Vec3::UnitY() * 0.06;  // back out the way it came
            break;
        }
        case HandGrip::Kind::Lateral: {
            // the thumb up across the part's faces (the palm's x along the grip's axis), the
            // hand beside the rim (the part runs off away from it, against the approach), where
            // the thumb's pad meets the index's middle phalanx at the grip point: the part's
            // face on the index's side
            p.palm = lateralPalm(dims, g.side, centre, axis, -approach, g.width);
            p.lateral = true;
            p.openGrip = p.closedGrip = kLateralCurl;
            p.openPinch = 0.3;
            p.closedPinch = kPressedPinch;
            p.under = -0.005 * axis;
            p.retreat = 0.06 * approach;  // back out past the rim
            break;
        }
        case HandGrip::Kind::Press: {
            // the palm flat on the face, fingers pointing away from the user, back of the hand out
            const Vec3 n = axis;
            Mat3 r;
            r.col(1) = n;
            r.col(2) = -Vec3::UnitZ();
            r.col(0) = r.col(1).cross(r.col(2));
            p.palm.rotation = Quat(r).normalized();
            p.palm.position = centre + n * (0.5 * dims.palmThickness - squeeze);
            p.openGrip = 0.1;
            p.closedGrip = gesture ? 1.0 : 0.1;
            p.retreat = 0.05 * n;
            break;
        }
    }
    p.approach = p.closing.empty() ? p.palm : p.closing.front().palm;
    p.approach.position += (g.kind == HandGrip::Kind::Press ? 0.05 : 0.08) * approach;
    return p;
}

Pose moved(Pose p, const Vec3& by) {
    p.position += by;
    return p;
}

// The digit under a part held this way (the thumb of a rim pinch, the fingers wrapped under a
// bar): the radius of its distal bone, or none for a part held from the sides or above.
std::optional<double> digitUnder(const HandGrip& g, const Pose& partPose) {
    const HandDimensions dims = HandDimensions::defaultAdult();
    if (g.kind == HandGrip::Kind::Pinch && std::abs((partPose.rotation * g.axis).y()) > 0.7)
        return dims.capsuleRadius(0, 2);
    if (g.kind == HandGrip::Kind::Power || g.kind == HandGrip::Kind::Hook)
        return dims.capsuleRadius(1, 2);
    if (g.kind == HandGrip::Kind::Lateral) return dims.capsuleRadius(1, 1);
    return std::nullopt;
}

// Whether a part pinched at its rim off its stand is put down on a stand like it where it is
// carried to: where the thumb under it stays clear of the stand by its thickness, as a
// technician puts a plate held that way on a support that leaves the thumb free. Set flat on
// the bench, the plate lies on the thumb, and the withdrawing thumb drags it by centimetres. A
// part on a stand too small to leave the thumb free (a 30 mm plate) is put down on the bench,
// and so is a bar in a power grasp: it rolls off the fingers under it as they open (and they
// would sweep it off a block).
bool setDownOnStands(const Specimen& sp) {
    if (sp.stands.empty()) return false;
    for (const HandGrip& g : sp.grips) {
        const std::optional<double> radius = digitUnder(g, sp.pose);
        if (!radius || (g.kind != HandGrip::Kind::Pinch && g.kind != HandGrip::Kind::Lateral))
            return false;
        const Vec3 at = sp.pose.toTransform() * g.centre;
        for (const Fixture& f : sp.stands) {
            Eigen::AlignedBox3d box = f.shape.bounds();
            box.translate(f.pose.position);  // the stands are upright
            const Eigen::Vector2d horizontal(
                std::max({box.min().x() - at.x(), at.x() - box.max().x(), 0.0}),
                std::max({box.min().z() - at.z(), at.z() - box.max().z(), 0.0}));
            if (horizontal.norm() < 2.0 * *radius) return false;
        }
    }
    return true;
}

// How far above the bench a part held this way is let go when it is set down: a part held from
// below (a rim pinch, the thumb under the plate; fingers wrapped under a bar) lands on the
// digits under it, which rest on the bench (the skin does not pass through it), and is let go
// there; a part held from the sides or above comes down onto the bench itself.
double heldAbove(const HandGrip& g, const Pose& partPose) {
    return 2.0 * digitUnder(g, partPose).value_or(0.0);
}

// The lowest point of the part's surface samples (world y).
double lowestPoint(const Simulation& sim, PartId id) {
    const Transform t = sim.physics().pose(id).toTransform();
    double lowest = 1e9;
    for (const Vec3& q : sim.model(id).surface->samples().points)
        lowest = std::min(lowest, (t * q).y());
    return lowest;
}

}  // namespace

std::string_view familyName(Family f) {
    switch (f) {
        case Family::Box:
            return "box";
        case Family::Cylinder:
            return "cylinder";
        case Family::Sphere:
            return "sphere";
        case Family::HexBolt:
            return "hex bolt";
        case Family::Washer:
            return "washer";
        case Family::Plate:
            return "thin plate";
        case Family::Shaft:
            return "long shaft";
        case Family::Disc:
            return "disc";
        case Family::Ring:
            return "ring";
        case Family::Handle:
            return "handle";
    }
    return "?";
}

std::optional<Family> familyFromName(std::string_view name) {
    for (Family f : kFamilies) {
        if (familyName(f) == name) return f;
    }
    return std::nullopt;
}

std::string_view graspTypeName(GraspType g) {
    switch (g) {
        case GraspType::Pinch:
            return "pinch";
        case GraspType::Tripod:
            return "tripod";
        case GraspType::Power:
            return "power";
        case GraspType::TwoHand:
            return "two hands";
        case GraspType::Hook:
            return "hook";
        case GraspType::Lateral:
            return "lateral";
    }
    return "?";
}

std::string Cell::label() const {
    return std::string(familyName(family)) + " " + format("%g mm", size * 1000.0) + " " +
           format("%g g", mass * 1000.0) + " " + std::string(graspTypeName(grasp)) + " " +
           format("%g m/s", carrySpeed) + " dropout " + format("%g ms", dropout * 1000.0);
}

bool physicallyHoldable(const Cell& c) {
    const Specimen sp = makeSpecimen(c.family, c.size, c.grasp);
    if (sp.grips.empty()) return false;
    switch (c.grasp) {
        case GraspType::Pinch:
        case GraspType::Tripod:
        case GraspType::Lateral: {
            // the pads hold up to ~2 kg; a part pinched at its rim far from its centre twists out
            const double lever = sp.grips[0].centre.norm();
            return c.mass <= 2.0 && c.mass * lever <= 0.03;
        }
        case GraspType::Power:
            return c.mass <= 10.0;
        case GraspType::TwoHand:
            return c.mass <= 10.0;
        case GraspType::Hook:
            return c.mass <= 10.0;  // a case's handle: its weight on the fingers
    }
    return false;
}

Outcome runCell(const Cell& cell, InteractionMethod method, std::FILE* trace,
                const HandSettings& base) {
    const Specimen sp = makeSpecimen(cell.family, cell.size, cell.grasp);
    Outcome out;
    if (sp.grips.empty()) return out;
    HandSettings settings = base;
    settings.method = method;
    Simulation sim(settings);
    const Vec3 lift(0, kLift, 0), carry(0, 0, -kCarry);
    // it is put down on stands like those it was taken from, where they leave the digits under
    // it free, or else on the bench
    const auto addStands = [&](const Vec3& offset) {
        for (const Fixture& f : sp.stands) {
            BodyDescription d;
            d.name = "stand";
            d.shape = std::make_shared<PartShape>(f.shape);
            d.mass = 0.0;
            d.pose = moved(f.pose, offset);
            sim.addPart(d);
        }
    };
    addStands(Vec3::Zero());
    const bool ontoStands = setDownOnStands(sp);
    if (ontoStands) addStands(carry);
    BodyDescription d;
    d.name = cell.label();
    d.shape = std::make_shared<PartShape>(sp.shape);
    d.mass = cell.mass;
    d.pose = sp.pose;
    const PartId id = sim.addPart(d);

    // the part settles alone; the hand then reaches where it lies
    long frame = 0;
    auto timeOf = [](long i) { return static_cast<double>(i) / kRate; };
    std::optional<Vec3> settled;  // where it lies 0.3 s after it was set down
    for (; timeOf(frame) < kSettleSeconds; ++frame) {
        HandFrame f;
        f.timestamp = timeOf(frame);
        sim.push(f);
        if (!settled && f.timestamp >= 0.3) settled = sim.physics().pose(id).position;
        out.benchPenetration = std::max(out.benchPenetration, -lowestPoint(sim, id));
    }
    const Pose rest = sim.physics().pose(id);
    out.restDrift = (rest.position - *settled).norm();
    out.settleDrop = (rest.position - sp.pose.position).norm();
    out.onStand = !sp.stands.empty();

    const double squeeze = squeezeFor(cell.mass);
    std::vector<GripPlan> plans;
    for (const HandGrip& g : sp.grips)
        plans.push_back(plan(g, rest, squeeze, method));

    const double t0 = timeOf(frame);
    // set down on the stands, let go 2 mm above them; or on the bench: lowered by the stand's
    // height, less the digits under it
    const double standHeight = ontoStands ? 0.0 : sp.standHeight;
    double lower = standHeight - 0.002;
    for (const HandGrip& g : sp.grips)
        lower = std::min(lower, std::max(0.0, standHeight - heldAbove(g, rest)));
    const Vec3 down(0, -lower, 0);
    const double carrySeconds = 1.5 * kCarry / cell.carrySpeed;  // eased: peak 1.5x the mean
    double tClosed = 0, tLifted = 0, tCarried = 0, tLowered = 0, tEnd = 0;
    std::vector<HandScript> scripts;
    std::vector<HandScript>
        wandScripts;  // the wands: tracked apart, the hands' dropout is not theirs
    for (std::size_t gi = 0; gi < plans.size(); ++gi) {
        const GripPlan& p = plans[gi];
        // put down on a stand, a digit under the part (the thumb of a rim pinch) drops half its
        // radius as it withdraws: the opened pinch leaves it touching the part's underside, and
        // drawn straight out it dragged a 16.7 g plate 9 cm off its stand (the opened index
        // stays above the part)
        const std::optional<double> under =
            ontoStands ? digitUnder(sp.grips[gi], rest) : std::nullopt;
        const Vec3 drop(0.0, under ? -0.5 * *under : 0.0, 0.0);
        HandScript s(p.side);
        // the hand at `palm`, closed by `grip` and `pinch`, its thumb out when open if the plan
        // says so
        const auto keyAt = [&](double time, const Pose& palm, double grip, double pinch) {
            HandPose pose = p.lateral ? HandPose::lateral(palm, pinch)
                            : p.thumbOut
                                ? powerPose(palm, grip, grip == p.openGrip ? 0.0 : p.thumbShare)
                                : HandPose::fromGrip(palm, grip, pinch);
            if (p.tripod) pose.fingers[2].flex = pose.fingers[1].flex;
            s.key(time, pose);
        };
        double t = t0;
        keyAt(t, moved(p.approach, p.under), p.openGrip, p.openPinch);
        if (p.closing.empty()) {
            if (p.under.squaredNorm() > 0.0) {
                keyAt(t += 0.7, moved(p.palm, p.under), p.openGrip, p.openPinch);
                keyAt(t += 0.3, p.palm, p.openGrip, p.openPinch);
            } else {
                keyAt(t += 0.7, p.palm, p.openGrip, p.openPinch);
            }
            keyAt(t += 0.35, p.palm, p.closedGrip, p.closedPinch);
        } else {
            keyAt(t += 0.7, p.closing.front().palm, p.openGrip, p.openPinch);
            const double step = 0.35 / static_cast<double>(p.closing.size() - 1);
            for (std::size_t k = 1; k < p.closing.size(); ++k)
                keyAt(t += step, p.closing[k].palm, p.openGrip, p.closing[k].pinch);
        }
        tClosed = t;
        keyAt(t += 0.25, p.palm, p.closedGrip, p.closedPinch);
        keyAt(t += 0.5, moved(p.palm, lift), p.closedGrip, p.closedPinch);
        tLifted = t;
        keyAt(t += carrySeconds, moved(p.palm, lift + carry), p.closedGrip, p.closedPinch);
        keyAt(t += 0.3, moved(p.palm, lift + carry), p.closedGrip, p.closedPinch);
        tCarried = t;
        keyAt(t += 0.6, moved(p.palm, carry + down), p.closedGrip, p.closedPinch);
        tLowered = t;
        // it lets go by opening about the palm, as a hand does: the tips draw back from under
        // a part held at its rim (opened the way it closed, the thumb stays under a plate or
        // disc and drags it away as the hand withdraws)
        keyAt(t += 0.35, moved(p.palm, carry + down), p.openGrip, p.openPinch);
        keyAt(t += 0.5, moved(p.palm, carry + down + drop + p.retreat), p.openGrip, p.openPinch);
        s.holdUntil(t += 0.8);
        tEnd = t;
        wandScripts.push_back(s);
        if (cell.dropout > 0.0) {
            const double mid = tLifted + 0.5 * carrySeconds;
            s.dropout(mid - 0.5 * cell.dropout, mid + 0.5 * cell.dropout);
        }
        scripts.push_back(std::move(s));
    }
    // the wand sits in the hand where a pinch's centre is (palm frame, per side); its trigger is
    // held while the hand is
    const HandDimensions dims = HandDimensions::defaultAdult();
    const std::array<Vec3, 2> wandTip = {pinchGripFor(dims, Side::Left, 0.04).centre,
                                         pinchGripFor(dims, Side::Right, 0.04).centre};
    const Vec3 carryTarget = rest.position + lift + carry;
    const Vec3 placeTarget = rest.position + carry + Vec3(0, -standHeight, 0);
    out.heldThrough = true;
    bool sawLifted = false;
    bool wasHeld = false;
    std::optional<Pose> releasedAt;  // where the last hold ended
    for (; timeOf(frame) <= tEnd + 1e-9; ++frame) {
        HandFrame f;
        ControllerFrame wands;
        f.timestamp = timeOf(frame);
        for (std::size_t k = 0; k < scripts.size(); ++k) {
            const HandScript& s = scripts[k];
            f.hand(s.side()) = s.handAt(f.timestamp);
            if (method == InteractionMethod::Controller) {
                // the controller's own tracking: a hand tracker's dropout does not lose the wand
                const TrackedHand h = *wandScripts[k].handAt(f.timestamp);
                ControllerState c;
                c.pose.position =
                    h.palm.position +
                    h.palm.rotation * wandTip[static_cast<std::size_t>(sideIndex(s.side()))];
                c.pose.rotation = h.palm.rotation * Quat(Eigen::AngleAxisd(kPi, Vec3::UnitY()));
                c.trigger = f.timestamp > tClosed - 0.2 && f.timestamp < tLowered + 0.1 ? 1.0 : 0.0;
                wands.controllers[static_cast<std::size_t>(sideIndex(s.side()))] = c;
            }
        }
        sim.push(f, wands);
        const Vec3 at = sim.physics().pose(id).position;
        {
            const bool heldNow = isHeld(sim.status(id).state);
            if (wasHeld && !heldNow) releasedAt = sim.physics().pose(id);
            wasHeld = heldNow;
        }
        if (trace) {
            const PartStatus& st = sim.status(id);
            const HandState& hand = sim.hands().hand(Side::Right);
            const Vec3 palm = hand.pose.bones[kPalmBone].position;
            const Vec3 thumb = hand.tracked.joint(0, kTip), index = hand.tracked.joint(1, kTip);
            // the bones touching it, per hand (0 the palm, then three per finger from the thumb)
            std::array<unsigned, 2> touching{};
            for (const Contact& c : sim.contacts()) {
                if (c.part == id)
                    touching[static_cast<std::size_t>(sideIndex(c.side))] |= 1u << c.bone;
            }
            std::string bones;
            for (int side = 0; side < 2; ++side) {
                bones += side == 0 ? " L" : " R";
                for (int b = 0; b < kBoneCount; ++b) {
                    if (touching[static_cast<std::size_t>(side)] & (1u << b))
                        bones += " " + std::to_string(b);
                }
            }
            std::fprintf(trace,
                         "%.3f %-8s %s held %d%d contacts %3d grip %6.2f N weight %6.2f N part "
                         "%7.4f %7.4f %7.4f palm %7.4f %7.4f %7.4f thumb %7.4f %7.4f %7.4f index "
                         "%7.4f %7.4f %7.4f turned %5.1f deg bones%s\n",
                         f.timestamp, std::string(graspStateName(st.state)).c_str(),
                         st.opposition ? "opp" : "---", st.heldBy[0], st.heldBy[1], st.contacts,
                         st.gripForce, st.weight, at.x(), at.y(), at.z(), palm.x(), palm.y(),
                         palm.z(), thumb.x(), thumb.y(), thumb.z(), index.x(), index.y(), index.z(),
                         radToDeg(sim.physics().pose(id).rotation.angularDistance(rest.rotation)),
                         bones.c_str());
        }
        out.benchPenetration = std::max(out.benchPenetration, -lowestPoint(sim, id));
        if (f.timestamp >= tLifted - 1e-9 && f.timestamp <= tCarried + 1e-9) {
            for (const Contact& c : sim.contacts()) {
                if (c.part != id) continue;
                const int finger = boneFinger(c.bone);
                out.digitsCarrying |= 1u << (finger < 0 ? 5 : finger);
            }
        }
        if (f.timestamp > tClosed + 0.2 && f.timestamp < tLowered - 0.1 &&
            !isHeld(sim.status(id).state))
            out.heldThrough = false;
        if (!sawLifted && f.timestamp >= tCarried - 1e-9) {
            sawLifted = true;
            out.lifted = (at - carryTarget).norm() < kTolerance;
        }
    }
    const SimulationMetrics& m = sim.metrics();
    out.grasps = m.grasps;
    out.drops = m.drops;
    out.flings = m.flings;
    out.maxSlip = m.maxSlip;
    out.maxExcessSpeed = m.maxExcessSpeed;
    out.particlePenetration = m.maxParticlePenetration;
    const Vec3 final = sim.physics().pose(id).position;
    out.placeError = (final - placeTarget).norm();
    if (releasedAt) {
        // along the bench: a part let go a few millimetres above where it lands drops onto it
        const Vec3 moved = final - releasedAt->position;
        out.releaseShift = std::hypot(moved.x(), moved.z());
        out.releaseTurn =
            radToDeg(sim.physics().pose(id).rotation.angularDistance(releasedAt->rotation));
    }
    const bool still = sim.physics().linearVelocity(id).norm() < 0.05;
    out.success = out.lifted && out.placeError < kTolerance && still && out.drops == 0;
    return out;
}

std::vector<Cell> standardMatrix() {
    std::vector<Cell> cells;
    for (Family f : kFamilies) {
        for (double size : familySizes(f)) {
            const double steel = makeSpecimen(f, size, GraspType::Pinch).referenceMass;
            // light (plastic), steel, and heavy (a dense or filled part), 2 g to 10 kg
            std::vector<double> masses;
            for (double m : {steel / 6.0, steel, steel * 3.0}) {
                m = std::clamp(m, 0.002, 10.0);
                if (std::find(masses.begin(), masses.end(), m) == masses.end()) masses.push_back(m);
            }
            for (GraspType g : graspTypesFor(f, size)) {
                for (double mass : masses) {
                    for (double speed : {0.2, 1.0, 2.0}) {
                        for (double dropout : {0.0, 0.15}) {
                            cells.push_back({f, size, mass, g, speed, dropout});
                        }
                    }
                }
            }
        }
    }
    return cells;
}

std::vector<Cell> quickMatrix() {
    // every family, size and grasp type once, at the steel mass, at 1 m/s; every fourth with
    // a 150 ms dropout and every third at 2 m/s
    std::vector<Cell> cells;
    int k = 0;
    for (Family f : kFamilies) {
        for (double size : familySizes(f)) {
            const double steel =
                std::clamp(makeSpecimen(f, size, GraspType::Pinch).referenceMass, 0.002, 10.0);
            for (GraspType g : graspTypesFor(f, size)) {
                ++k;
                cells.push_back(
                    {f, size, steel, g, k % 3 == 0 ? 2.0 : 1.0, k % 4 == 0 ? 0.15 : 0.0});
            }
        }
    }
    return cells;
}

std::vector<MatrixResult> runMatrix(const std::vector<Cell>& cells,
                                    const std::vector<InteractionMethod>& methods, int jobs,
                                    void (*progress)(long, long), const HandSettings& base) {
    const long total = static_cast<long>(cells.size() * methods.size());
    std::vector<MatrixResult> results(static_cast<std::size_t>(total));
    parallelFor(
        total, jobs,
        [&](long i) {
            const std::size_t c = static_cast<std::size_t>(i) / methods.size();
            const std::size_t m = static_cast<std::size_t>(i) % methods.size();
            MatrixResult& r = results[static_cast<std::size_t>(i)];
            r.cell = cells[c];
            r.method = methods[m];
            r.outcome = runCell(cells[c], methods[m], nullptr, base);
            r.holdable = physicallyHoldable(cells[c]);
        },
        [&](long done) {
            if (progress) progress(done, total);
        });
    return results;
}

Tally tally(const std::vector<MatrixResult>& results, InteractionMethod method,
            std::optional<Family> family) {
    Tally t;
    for (const MatrixResult& r : results) {
        if (r.method != method || (family && r.cell.family != *family)) continue;
        ++t.cells;
        if (r.outcome.success) ++t.succeeded;
        if (r.holdable) {
            ++t.holdable;
            if (r.outcome.success) ++t.heldHoldable;
        }
        t.drops += r.outcome.drops;
        t.flings += r.outcome.flings;
        t.maxSlip = std::max(t.maxSlip, r.outcome.maxSlip);
        t.maxPenetration = std::max(t.maxPenetration, r.outcome.benchPenetration);
    }
    return t;
}

namespace {

std::vector<InteractionMethod> methodsIn(const std::vector<MatrixResult>& results) {
    std::vector<InteractionMethod> methods;
    for (const MatrixResult& r : results) {
        if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
            methods.push_back(r.method);
    }
    return methods;
}

nlohmann::json tallyJson(const Tally& t) {
    return {{"cells", t.cells},
            {"holdable", t.holdable},
            {"held", t.heldHoldable},
            {"succeeded", t.succeeded},
            {"rate", t.rate()},
            {"drops", t.drops},
            {"flings", t.flings},
            {"max_slip_m", t.maxSlip},
            {"max_bench_penetration_m", t.maxPenetration}};
}

}  // namespace

std::string matrixJson(const std::vector<MatrixResult>& results) {
    nlohmann::json trials = nlohmann::json::array();
    for (const MatrixResult& r : results) {
        const Outcome& o = r.outcome;
        trials.push_back({{"family", familyName(r.cell.family)},
                          {"size_m", r.cell.size},
                          {"mass_kg", r.cell.mass},
                          {"grasp", graspTypeName(r.cell.grasp)},
                          {"carry_speed_mps", r.cell.carrySpeed},
                          {"dropout_s", r.cell.dropout},
                          {"method", methodName(r.method)},
                          {"holdable", r.holdable},
                          {"success", o.success},
                          {"lifted", o.lifted},
                          {"held_through", o.heldThrough},
                          {"grasps", o.grasps},
                          {"drops", o.drops},
                          {"flings", o.flings},
                          {"max_slip_m", o.maxSlip},
                          {"max_excess_speed_mps", o.maxExcessSpeed},
                          {"bench_penetration_m", o.benchPenetration},
                          {"particle_penetration_m", o.particlePenetration},
                          {"rest_drift_m", o.restDrift},
                          {"settle_drop_m", o.settleDrop},
                          {"place_error_m", o.placeError},
                          {"release_shift_m", o.releaseShift},
                          {"release_turn_deg", o.releaseTurn},
                          {"digits_carrying", o.digitsCarrying}});
    }
    nlohmann::json summary = nlohmann::json::object();
    for (InteractionMethod m : methodsIn(results)) {
        nlohmann::json perFamily = nlohmann::json::object();
        for (Family f : kFamilies)
            perFamily[std::string(familyName(f))] = tallyJson(tally(results, m, f));
        summary[std::string(methodName(m))] = {{"all", tallyJson(tally(results, m))},
                                               {"families", perFamily}};
    }
    return nlohmann::json{{"trials", trials}, {"summary", summary}}.dump(1);
}

std::string matrixMarkdown(const std::vector<MatrixResult>& results) {
    const std::vector<InteractionMethod> methods = methodsIn(results);
    std::string s = "| family | holdable cells |";
    for (InteractionMethod m : methods)
        s += " " + std::string(methodName(m)) + " held (drops, flings) |";
    s += "\n|---|---|";
    for (std::size_t i = 0; i < methods.size(); ++i)
        s += "---|";
    s += "\n";
    auto row = [&](const std::string& name, std::optional<Family> f) {
        const Tally first = tally(results, methods.front(), f);
        s += "| " + name + " | " + std::to_string(first.holdable) + " of " +
             std::to_string(first.cells) + " |";
        for (InteractionMethod m : methods) {
            const Tally t = tally(results, m, f);
            s += " " + format("%.1f %%", 100.0 * t.rate()) + " (" + std::to_string(t.drops) + ", " +
                 std::to_string(t.flings) + ") |";
        }
        s += "\n";
    };
    for (Family f : kFamilies) {
        // a family the run left out (--family) has no row, not an empty one
        if (tally(results, methods.front(), f).cells > 0) row(std::string(familyName(f)), f);
    }
    row("**all**", std::nullopt);
    return s;
}

}  // namespace handson::grasplab
