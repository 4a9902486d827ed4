#include <handson/core/Effectors.h>
#include <handson/core/HandModel.h>
#include <handson/core/HandPoser.h>

#include <algorithm>

namespace handson {

Effectors::Effectors(const HandSettings& settings, const HandSimulator& hands)
    : settings_(settings), hands_(hands) {}

Effectors::Effectors(const Effectors& other, const HandSettings& settings,
                     const HandSimulator& hands)
    : settings_(settings),
      hands_(hands),
      controllers_(other.controllers_),
      previous_(other.previous_),
      controllerSpeed_(other.controllerSpeed_),
      start_(other.start_),
      end_(other.end_),
      time_(other.time_),
      openModel_(other.openModel_),
      openSpan_(other.openSpan_) {}

void Effectors::beginFrame(const ControllerFrame& controllers, double start, double end) {
    previous_ = controllers_;
    controllers_ = controllers;
    start_ = start;
    end_ = end;
    for (int i = 0; i < 2; ++i) {
        const auto& c = controllers_.controllers[i];
        const auto& p = previous_.controllers[i];
        const double span = end_ - start_;
        controllerSpeed_[i] =
            (c && p && span > 0.0) ? (c->pose.position - p->pose.position).norm() / span : 0.0;
    }
}

Grip Effectors::grip(Side side) const {
    Grip g;
    if (settings_.method == InteractionMethod::Controller) {
        const auto& c = controllers_.controllers[sideIndex(side)];
        g.trigger = c ? c->trigger : 0.0;
        return g;
    }
    const HandState& h = hands_.hand(side);
    if (!h.active) return g;
    g.activation = h.activation;
    g.aperture = (h.tracked.joint(0, kTip) - h.tracked.joint(1, kTip)).norm();
    g.grab = h.tracked.grabStrength;
    return g;
}

bool Effectors::opened(Side side, const Grip& then) const {
    if (settings_.method == InteractionMethod::Controller) {
        return grip(side).trigger < settings_.triggerRelease;
    }
    if (!hands_.hand(side).active) return true;
    // a hand tracked anew (after a pause or a long dropout) holds nothing it held before
    if (then.activation != hands_.hand(side).activation) return true;
    const Grip now = grip(side);
    return now.aperture > then.aperture + settings_.openAperture ||
           now.grab < then.grab - settings_.openGrab;
}

bool Effectors::openedFully(Side side, const Grip& then) const {
    if (settings_.method == InteractionMethod::Controller || !(settings_.fullOpenMargin > 0.0))
        return false;
    const HandState& h = hands_.hand(side);
    if (!h.active || !h.model || then.activation != h.activation) return false;
    const auto i = static_cast<std::size_t>(sideIndex(side));
    if (openModel_[i] != h.model.get()) {
        const TrackedHand open =
            poseHand(h.model->dimensions, side, HandPose::fromGrip(Pose{}, 0.0, 0.0));
        openSpan_[i] = (open.joint(0, kTip) - open.joint(1, kTip)).norm();
        openModel_[i] = h.model.get();
    }
    const Grip now = grip(side);
    return now.aperture >= openSpan_[i] - 0.001 &&
           now.aperture >= then.aperture + settings_.fullOpenMargin;
}

Pose Effectors::anchor(Side side) const {
    if (settings_.method == InteractionMethod::Controller) {
        // controllers come once a frame: interpolate between frames like the hands
        const auto& c = controllers_.controllers[sideIndex(side)];
        const auto& p = previous_.controllers[sideIndex(side)];
        if (!c) return Pose{};
        if (!p || !(end_ > start_)) return c->pose;
        const double s = std::clamp((time_ - start_) / (end_ - start_), 0.0, 1.0);
        return interpolate(p->pose, c->pose, s);
    }
    return hands_.hand(side).pose.bones[kPalmBone];
}

Vec3 Effectors::releaseVelocity(Side side) const {
    if (settings_.method == InteractionMethod::Controller) {
        const auto& c = controllers_.controllers[sideIndex(side)];
        const auto& p = previous_.controllers[sideIndex(side)];
        const double span = end_ - start_;
        return (c && p && span > 0.0) ? Vec3((c->pose.position - p->pose.position) / span)
                                      : Vec3::Zero();
    }
    const HandState& h = hands_.hand(side);
    return h.active ? h.releaseVelocity : Vec3::Zero();
}

double Effectors::speed(Side side) const {
    if (settings_.method == InteractionMethod::Controller) {
        return controllerSpeed_[sideIndex(side)];
    }
    const HandState& h = hands_.hand(side);
    return h.active ? h.palmVelocity.norm() : 0.0;
}

}  // namespace handson
