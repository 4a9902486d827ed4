#include <handson/core/HandSimulator.h>

#include <chrono>

namespace handson {

HandSimulator::HandSimulator(const HandSettings& settings, bool calibrate)
    : settings_(settings), calibrate_(calibrate) {}

void HandSimulator::setModel(std::shared_ptr<const HandModel> model) {
    HandState& h = hands_[sideIndex(model->side)];
    h.model = std::move(model);
    h.active = false;
}

void HandSimulator::activate(HandState& h, const TrackedHand& tracked, double time) {
    if (!h.model) {
        const HandDimensions dims =
            calibrate_ ? HandDimensions::fromTrackedHand(tracked) : HandDimensions::defaultAdult();
        h.model = HandModel::build(settings_, tracked.side, dims);
    }
    h.active = true;
    ++h.activation;
    h.tracked = tracked;
    h.lastSeen = time;
    h.pose = skeletonFromHand(tracked);
    h.fromPose = h.pose;
    h.targetPose = h.pose;
    h.palmVelocity = Vec3::Zero();
    h.previousPalm = h.pose.bones[kPalmBone].position;
    h.stiffness = skinStiffness(0.0, settings_.stiffnessGain);
    skinningMatrices(*h.model, h.pose, h.skinMatrices);
    skinVertices(h.model->skin, h.skinMatrices, h.skin);
    resetParticles(h.model->particleVertices, h.skin, h.particles);
    ++stats_.activations[sideIndex(tracked.side)];
}

void HandSimulator::step(HandState& h) {
    const auto start = std::chrono::steady_clock::now();
    const double dt = settings_.substep;
    const Vec3& palm = h.pose.bones[kPalmBone].position;
    h.palmVelocity = (palm - h.previousPalm) / dt;
    h.previousPalm = palm;
    h.stiffness = skinStiffness(h.palmVelocity.norm(), settings_.stiffnessGain);
    skinningMatrices(*h.model, h.pose, h.skinMatrices);
    skinVertices(h.model->skin, h.skinMatrices, h.skin);
    stepParticles(settings_.particleUpdate, h.stiffness, dt, h.model->particleVertices, h.skin,
                  h.particles);
    const double offset = maxParticleOffset(h.model->particleVertices, h.skin, h.particles);
    stats_.maxParticleOffset = std::max(stats_.maxParticleOffset, offset);
    stats_.skinAndParticleSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ++stats_.handSubsteps;
}

void HandSimulator::restartAt(const HandFrame& frame) {
    simTime_ = frame.timestamp;
    frameTime_ = frame.timestamp;
    for (Side s : kSides) {
        if (frame.hand(s)) activate(hands_[sideIndex(s)], *frame.hand(s), frame.timestamp);
    }
}

int HandSimulator::push(const HandFrame& frame, const SubstepHook& afterSubstep) {
    ++stats_.frames;
    const double t1 = frame.timestamp;
    if (!started_) {
        started_ = true;
        restartAt(frame);
        return 0;
    }
    if (!(t1 > frameTime_)) return 0;
    if (t1 - frameTime_ > settings_.timing.maxFrameGap) {
        // a pause, not motion: nothing is simulated across it, the hands restart where this
        // frame puts them (and whatever they held is let go)
        for (HandState& h : hands_)
            h.active = false;
        restartAt(frame);
        ++stats_.gaps;
        return 0;
    }

    // which hands move toward a new pose, which hold their last one, which are gone
    std::array<bool, 2> appearing{};
    for (Side s : kSides) {
        HandState& h = hands_[sideIndex(s)];
        const auto& tracked = frame.hand(s);
        if (tracked) {
            // continuing, or back within the hold time: interpolate from where it was;
            // back after longer: it re-appears where it now is
            if (h.active && t1 - h.lastSeen <= settings_.handLostHoldSeconds) {
                h.targetPose = skeletonFromHand(*tracked);
                h.tracked = *tracked;
                h.lastSeen = t1;
            } else {
                h.active = false;
                appearing[sideIndex(s)] = true;
            }
        } else if (h.active) {
            if (t1 - h.lastSeen <= settings_.handLostHoldSeconds) {
                h.targetPose = h.fromPose;  // hold the last pose for a moment
            } else {
                h.active = false;
            }
        }
    }

    int steps = 0;
    const double span = t1 - frameTime_;
    const double dt = settings_.substep;
    // a step is due when its time is at or before t1 (with a tolerance far below dt)
    while (simTime_ + dt <= t1 + 1e-9 * dt) {
        simTime_ += dt;
        const double s = std::min(1.0, (simTime_ - frameTime_) / span);
        for (HandState& h : hands_) {
            if (!h.active) continue;
            h.pose = interpolate(h.fromPose, h.targetPose, s);
            step(h);
        }
        ++steps;
        if (afterSubstep) afterSubstep(*this, simTime_);
    }
    for (HandState& h : hands_) {
        if (h.active) h.fromPose = h.targetPose;
    }
    for (Side s : kSides) {
        if (appearing[sideIndex(s)]) activate(hands_[sideIndex(s)], *frame.hand(s), t1);
    }
    frameTime_ = t1;
    stats_.substeps += steps;
    return steps;
}

}  // namespace handson
