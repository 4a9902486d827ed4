#pragma once
// Forward kinematics of the hand model: joint angles and a palm pose to a TrackedHand. Used for
// the rest skeleton, the synthetic demo motion, scripted hands and the tests.

#include <handson/core/HandDimensions.h>

namespace handson {

struct FingerPose {
    double spread = 0.0;                  ///< rad, extra abduction about the palm's y axis
    std::array<double, 3> flex{0, 0, 0};  ///< rad, flexion of each segment toward flexDirection
};

/// Pinch beyond 1 (tips meeting): the pads pressed into each other, as fingers squeeze a
/// washer or a thin plate. The index bends on past its pinch (the thumb stays).
constexpr double kPressedPinch = 1.1;
/// The fingers' curl in a lateral pinch (HandPose::lateral), as a grip.
constexpr double kLateralCurl = 0.8;

struct HandPose {
    Pose palm;  ///< world pose of the palm frame
    std::array<FingerPose, kFingerCount> fingers{};

    /// A hand closed by `grip` (0 open .. 1 fist) and pinching by `pinch` (0 .. 1: thumb and index
    /// tips meet; up to kPressedPinch: the pads pressed). The two blend: pinch overrides the
    /// thumb and index.
    static HandPose fromGrip(const Pose& palm, double grip, double pinch = 0.0);
    /// A lateral (key) pinch closed by `closing` (0 open .. 1 the thumb's pad on the radial
    /// side of the index's middle phalanx; up to kPressedPinch: pressed): the four fingers
    /// curled (grip kLateralCurl), the thumb swung in from beside the index. What it holds (a
    /// key, a card, a plate's rim) lies between the thumb's pad and the index's side, its faces
    /// across the palm's x axis.
    static HandPose lateral(const Pose& palm, double closing);
};

/// Joint positions of a hand with dimensions `dims` (right-hand coordinates, mirrored for a
/// left hand) in pose `pose`. Grab and pinch strength are estimated from the geometry.
TrackedHand poseHand(const HandDimensions& dims, Side side, const HandPose& pose);

/// Grab strength in [0, 1] from finger curl (0 straight, 1 fist), as Leap Motion reports it.
double estimateGrabStrength(const TrackedHand& hand);
/// Pinch strength in [0, 1] from the distance of the thumb tip to the nearest finger tip.
double estimatePinchStrength(const TrackedHand& hand);

}  // namespace handson
