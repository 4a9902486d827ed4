#include <handson/core/DropoutHold.h>
#include <handson/core/HandSimulator.h>

#include <algorithm>
#include <chrono>

namespace handson {

namespace {
constexpr double kReleaseWindow = 0.04;  // s
}  // namespace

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
    h.contactPose = h.pose;
    h.fromPose = h.pose;
    h.targetPose = h.pose;
    h.palmVelocity = Vec3::Zero();
    h.releaseVelocity = Vec3::Zero();
    h.previousPalm = h.pose.bones[kPalmBone].position;
    h.stiffness = skinStiffness(0.0, settings_.stiffnessGain);
    skinningMatrices(*h.model, h.pose, h.skinMatrices);
    skinVertices(h.model->skin, h.skinMatrices, h.model->particleVertices, h.particleSkin);
    resetParticles(h.model->particleVertices, h.particleSkin, h.particles);
    ++h.poseVersion;
    ++stats_.activations[sideIndex(tracked.side)];
}

void HandSimulator::step(HandState& h) {
    const auto start = std::chrono::steady_clock::now();
    const double dt = settings_.substep;
    const Vec3& palm = h.pose.bones[kPalmBone].position;
    h.palmVelocity = (palm - h.previousPalm) / dt;
    h.previousPalm = palm;
    // a moving average over ~40 ms (first order): a throw leaves with the hand's motion, not
    // with one substep's jerk
    h.releaseVelocity += (h.palmVelocity - h.releaseVelocity) * (dt / (kReleaseWindow + dt));
    h.stiffness = skinStiffness(h.palmVelocity.norm(), settings_.stiffnessGain);
    skinningMatrices(*h.model, h.contactPose, h.skinMatrices);
    // physics reads only the particles' vertices: the rest are skinned when drawn (skin())
    skinVertices(h.model->skin, h.skinMatrices, h.model->particleVertices, h.particleSkin);
    ++h.poseVersion;
    stepParticles(settings_.particleUpdate, h.stiffness, dt, h.model->particleVertices,
                  h.particleSkin, h.particles);
    const double offset = maxParticleOffset(h.model->particleVertices, h.particleSkin, h.particles);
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

int HandSimulator::push(const HandFrame& frame) {
    if (!beginFrame(frame)) return 0;
    while (substepDue())
        substep();
    const int steps = frameSteps_;
    endFrame();
    return steps;
}

bool HandSimulator::beginFrame(const HandFrame& frame) {
    ++stats_.frames;
    inFrame_ = false;
    const double t1 = frame.timestamp;
    if (!started_) {
        started_ = true;
        restartAt(frame);
        return false;
    }
    if (!(t1 > frameTime_)) return false;
    if (t1 - frameTime_ > settings_.timing.maxFrameGap) {
        // a pause, not motion: nothing is simulated across it, the hands restart where this
        // frame puts them (and whatever they held is let go)
        for (HandState& h : hands_)
            h.active = false;
        restartAt(frame);
        ++stats_.gaps;
        return false;
    }

    // which hands move toward a new pose, which hold their last one, which are gone
    appearing_ = {};
    for (Side s : kSides) {
        HandState& h = hands_[sideIndex(s)];
        const auto& tracked = frame.hand(s);
        if (tracked) {
            // continuing, or back within the hold time: interpolate from where it was;
            // back after longer: it re-appears where it now is
            if (h.active && withinDropoutHold(t1 - h.lastSeen, settings_.handLostHoldSeconds)) {
                h.targetPose = skeletonFromHand(*tracked);
                h.tracked = *tracked;
                h.lastSeen = t1;
            } else {
                h.active = false;
                appearing_[sideIndex(s)] = *tracked;
            }
        } else if (h.active) {
            if (withinDropoutHold(t1 - h.lastSeen, settings_.handLostHoldSeconds)) {
                h.targetPose = h.fromPose;  // hold the last pose for a moment
            } else {
                h.active = false;
            }
        }
    }
    inFrame_ = true;
    targetTime_ = t1;
    frameSteps_ = 0;
    return true;
}

bool HandSimulator::substepDue() const {
    const double dt = settings_.substep;
    // a step is due when its time is at or before the frame's (with a tolerance far below dt)
    return inFrame_ && simTime_ + dt <= targetTime_ + 1e-9 * dt;
}

double HandSimulator::substep(const ContactAdjust& adjust) {
    simTime_ += settings_.substep;
    const double span = targetTime_ - frameTime_;
    const double s = std::min(1.0, (simTime_ - frameTime_) / span);
    for (Side side : kSides) {
        HandState& h = hands_[sideIndex(side)];
        if (!h.active) continue;
        h.pose = interpolate(h.fromPose, h.targetPose, s);
        h.contactPose = h.pose;
        if (adjust) adjust(side, h.contactPose);
        step(h);
    }
    ++frameSteps_;
    return simTime_;
}

void HandSimulator::endFrame() {
    if (!inFrame_) return;
    inFrame_ = false;
    for (HandState& h : hands_) {
        if (h.active) h.fromPose = h.targetPose;
    }
    for (Side s : kSides) {
        auto& tracked = appearing_[sideIndex(s)];
        if (tracked) activate(hands_[sideIndex(s)], *tracked, targetTime_);
        tracked.reset();
    }
    frameTime_ = targetTime_;
    stats_.substeps += frameSteps_;
}

void HandSimulator::pushOut(Side side, int particle, double depth, const Vec3& normal) {
    ParticleState& p = hands_[sideIndex(side)].particles;
    const auto i = static_cast<std::size_t>(particle);
    p.position[i] += depth * normal;
    Vec3& v = p.velocity[i];
    const double inward = v.dot(normal);
    if (inward < 0.0) v -= inward * normal;
}

const std::vector<Vec3>& HandSimulator::skin(Side s) const {
    const HandState& h = hands_[sideIndex(s)];
    FullSkin& full = fullSkin_[sideIndex(s)];
    if (h.model && full.version != h.poseVersion) {
        skinVertices(h.model->skin, h.skinMatrices, full.vertices);
        full.version = h.poseVersion;
    }
    return full.vertices;
}

}  // namespace handson
