#pragma once
// Scripted trials for the grasp tests: a part on the bench, a hand that reaches, pinches,
// lifts, holds, carries, places and lets go.

#include <handson/core/FrameGate.h>
#include <handson/core/HandScript.h>
#include <handson/core/Simulation.h>

#include <functional>
#include <memory>

namespace handson::test {

struct TrialPart {
    std::string name;
    PartShape shape;
    double mass = 0.2;
    Pose pose;                 ///< resting on the bench
    double width = 0;          ///< across the pinch
    Vec3 grip = Vec3::Zero();  ///< where to pinch it, from its centre (world)
};

inline Pose restingAt(double height, const Quat& rotation = Quat::Identity()) {
    Pose p;
    p.position = Vec3(0.0, height, 0.0);
    p.rotation = rotation;
    return p;
}

inline std::vector<TrialPart> graspParts() {
    const Quat lying(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));  // axis along z
    return {
        {"cube 5 cm", PartShape{BoxShape{Vec3::Constant(0.025)}}, 0.2, restingAt(0.025), 0.05},
        {"sphere 4 cm", PartShape{SphereShape{0.02}}, 0.15, restingAt(0.02), 0.04},
        {"cylinder 3 cm", PartShape{CylinderShape{0.015, 0.04}}, 0.15, restingAt(0.04), 0.03,
         Vec3(0.0, 0.025, 0.0)},
        // pinched at its equator: the finger pads reach down to the bench
        {"bolt M8 x 40", PartShape{CylinderShape{0.004, 0.02}}, 0.1, restingAt(0.004, lying), 0.008,
         Vec3(0.0, -0.002, 0.0)},
    };
}

struct TrialResult {
    SimulationMetrics metrics;
    bool graspedWhileHolding = false;  ///< held (grasped or bound) through the whole hold
    double liftedHeight = 0.0;         ///< part height at the end of the hold
    Vec3 placed = Vec3::Zero();        ///< where it rests at the end
    double finalSpeed = 0.0;
    bool bound = false;     ///< was bound rigidly at some point (fast hand)
    bool everHeld = false;  ///< grasped or bound at some point
    double peakHandSpeed = 0.0;
    std::vector<Vec3> trajectory;     ///< part position every frame
    Vec3 carryTarget = Vec3::Zero();  ///< where the script puts it down
};

struct TrialOptions {
    InteractionMethod method = InteractionMethod::Ours;
    double carrySpeed = 0.5;  ///< m/s, the peak speed of the carry
    double carryDistance = 0.3;
    double holdSeconds = 3.0;
    std::optional<std::pair<double, double>> dropout;  ///< during the hold, relative to its start
    double rate = 110.0;
    /// The pinch goes on closing once it has taken the part, to a full pinch (tips ~18 mm apart)
    /// and held so through the lift, hold and carry: a user squeezing through the part, as a
    /// tracked hand or the desktop hand's held pinch does.
    bool squeezeThrough = false;
    /// Called once the part is in the simulation (to lock it, say).
    std::function<void(Simulation&, PartId)> prepare;
};

/// Pinch the part from above (thumb to index along world x), lift 10 cm, hold, carry along
/// -z at the given speed, put it down, open the hand and withdraw.
inline TrialResult pinchLiftCarryPlace(const TrialPart& part, const TrialOptions& o) {
    HandSettings settings;
    settings.method = o.method;
    Simulation sim(settings);
    BodyDescription d;
    d.name = part.name;
    d.shape = std::make_shared<PartShape>(part.shape);
    d.mass = part.mass;
    d.pose = part.pose;
    const PartId id = sim.addPart(d);
    if (o.prepare) o.prepare(sim, id);

    const HandDimensions dims = HandDimensions::defaultAdult();
    const PinchGrip grip = pinchGripFor(dims, Side::Right, part.width, 0.002);
    const PinchGrip open = pinchGripFor(dims, Side::Right, part.width + 0.03, 0.0);
    const Vec3 centre = part.pose.position + part.grip;
    const Pose palm = palmForGrip(grip, centre, Vec3::UnitX());
    const double held = o.squeezeThrough ? std::max(grip.pinch, 1.0) : grip.pinch;
    auto at = [&](const Vec3& offset) {
        Pose p = palm;
        p.position += offset;
        return p;
    };
    const Vec3 lift(0, 0.1, 0);
    const Vec3 carry(0, 0, -o.carryDistance);
    HandScript script(Side::Right, dims);
    double t = 0.0;
    script.key(t, at(Vec3(0, 0.1, 0)), 0.0, open.pinch);
    script.key(t += 1.0, at(Vec3::Zero()), 0.0, open.pinch);
    script.key(t += 0.4, at(Vec3::Zero()), 0.0, grip.pinch);
    script.key(t += 0.2, at(Vec3::Zero()), 0.0, grip.pinch);
    if (o.squeezeThrough) script.key(t += 0.3, at(Vec3::Zero()), 0.0, held);
    script.key(t += 0.8, at(lift), 0.0, held);
    const double holdStart = t;
    script.key(t += o.holdSeconds, at(lift), 0.0, held);
    const double holdEnd = t;
    // eased: the peak speed is 1.5 times the mean
    script.key(t += 1.5 * o.carryDistance / o.carrySpeed, at(lift + carry), 0.0, held);
    script.key(t += 0.3, at(lift + carry), 0.0, held);
    script.key(t += 0.8, at(carry + Vec3(0, 0.002, 0)), 0.0, held);
    script.key(t += 0.4, at(carry + Vec3(0, 0.002, 0)), 0.0, open.pinch);
    script.key(t += 0.6, at(carry + Vec3(0, 0.12, 0)), 0.0, open.pinch);
    script.key(t += 1.5, at(carry + Vec3(0, 0.12, 0)), 0.0, open.pinch);
    if (o.dropout) script.dropout(holdStart + o.dropout->first, holdStart + o.dropout->second);

    TrialResult r;
    r.carryTarget = part.pose.position + carry;
    r.graspedWhileHolding = true;
    FrameGate gate(settings);
    for (HandFrame f : scriptFrames({&script}, o.rate)) {
        gate.admit(f);
        sim.push(f);
        r.trajectory.push_back(sim.physics().pose(id).position);
        if (sim.status(id).state == GraspState::Bound) r.bound = true;
        if (isHeld(sim.status(id).state)) r.everHeld = true;
        r.peakHandSpeed =
            std::max(r.peakHandSpeed, sim.hands().hand(Side::Right).palmVelocity.norm());
        if (f.timestamp > holdStart + 0.05 && f.timestamp < holdEnd) {
            const GraspState s = sim.status(id).state;
            if (s != GraspState::Grasped && s != GraspState::Bound) r.graspedWhileHolding = false;
            r.liftedHeight = sim.physics().pose(id).position.y();
        }
    }
    r.metrics = sim.metrics();
    r.placed = sim.physics().pose(id).position;
    r.finalSpeed = sim.physics().linearVelocity(id).norm();
    return r;
}

}  // namespace handson::test
