#pragma once
// What holds parts, per side: a tracked hand, or for the controller method a wand. Every pass of
// the simulation asks it the same questions (where the holder's anchor is at this substep, how
// it grips, whether it opened, how fast it moves), so they are answered here once.
//
// Hands are interpolated between tracker frames by the HandSimulator; wands come once a frame
// too and are interpolated here, the same way, at the substep's time.

#include <handson/core/ControllerFrame.h>
#include <handson/core/HandSimulator.h>

#include <array>

namespace handson {

/// How a hand (or controller) grips at one moment: compared later to tell whether it opened.
struct Grip {
    double aperture = 0.0;  ///< m, thumb tip to index tip
    double grab = 0.0;      ///< grab strength
    double trigger = 0.0;   ///< controller trigger
    long activation = -1;   ///< which tracking of the hand (HandState::activation) it was
};

class Effectors {
  public:
    Effectors(const HandSettings& settings, const HandSimulator& hands);
    /// `other`'s state, for `settings` and `hands` (a copy of the simulation's).
    Effectors(const Effectors& other, const HandSettings& settings, const HandSimulator& hands);
    Effectors(const Effectors&) = delete;
    Effectors& operator=(const Effectors&) = delete;

    /// A new frame's wands, valid from `start` to `end` (s): the previous frame's become the
    /// interpolation's start, and each wand's speed is measured over the span.
    void beginFrame(const ControllerFrame& controllers, double start, double end);
    /// The substep's time (s), for the wands' interpolation.
    void setTime(double time) { time_ = time; }

    /// The frame a holder's grasp offset is kept in: the palm bone, or the wand (interpolated).
    Pose anchor(Side side) const;
    Grip grip(Side side) const;
    /// Whether the grip of `side` has opened since it was `then` (a hand tracked anew, or gone,
    /// has opened).
    bool opened(Side side, const Grip& then) const;
    /// Whether the pinch of `side` has opened as wide as this hand opens (within 1 mm of its
    /// model's open hand, thumb tip to index tip) and at least HandSettings::fullOpenMargin
    /// wider than `then`: a pinch on a part nearly as wide as the hand opens (a mug pinched
    /// across its 82 mm body) has less than openAperture left to open. false for wands and
    /// where fullOpenMargin is not positive.
    bool openedFully(Side side, const Grip& then) const;
    /// m/s: the palm's speed, or the wand's over the last frame.
    double speed(Side side) const;
    /// m/s: the palm's velocity over the last ~40 ms, or the wand's over the last frame: what a
    /// part let go by this holder leaves with.
    Vec3 releaseVelocity(Side side) const;

    const ControllerFrame& controllers() const { return controllers_; }
    const ControllerFrame& previousControllers() const { return previous_; }

  private:
    const HandSettings& settings_;
    const HandSimulator& hands_;
    ControllerFrame controllers_;
    ControllerFrame previous_;
    std::array<double, 2> controllerSpeed_{};
    double start_ = 0.0;
    double end_ = 0.0;
    double time_ = 0.0;
    /// m: the thumb-to-index span of each side's model open (pinch and grip 0), and the model
    /// it was measured on
    mutable std::array<const HandModel*, 2> openModel_{};
    mutable std::array<double, 2> openSpan_{};
};

}  // namespace handson
