#pragma once
// A hand given as 21 joint centres and fingertips (the MediaPipe / OpenPose / MANO order that
// hand-pose datasets such as DexYCB use), mapped onto a TrackedHand the way a tracker's joints
// are: the palm frame built from the wrist and the knuckles, the fingers' metacarpal bases
// estimated (the set has none), grab and pinch strength estimated from the geometry.

#include <handson/core/FrameRejection.h>
#include <handson/core/HandFrame.h>

#include <array>
#include <optional>

namespace handson {

/// The 21 points, in order: wrist; thumb cmc, mcp, ip, tip; then index, middle, ring and
/// little finger, each mcp, pip, dip, tip.
constexpr int kJoint21Count = 21;
using Joints21 = std::array<Vec3, kJoint21Count>;

struct JointHandResult {
    std::optional<TrackedHand> hand;
    RejectReason reason = RejectReason::MissingJoints;  ///< why, when `hand` is empty
};

/// Maps 21 world-frame points (metres) of a `side` hand onto a TrackedHand. The palm frame: +z
/// from the wrist toward the middle finger's knuckle, x across the knuckles toward the thumb
/// (right hand) or the little finger (left), +y out of the back; its centre 60 % of the way from
/// the wrist to the knuckles. A finger's metacarpal base lies 16 % of the way from the wrist to
/// its knuckle (the default hand's proportions, HandDimensions). The thumb's cmc is its carp and
/// mcp (Leap's convention: a zero-length metacarpal). Rejects non-finite points
/// (NonFiniteValue) and a degenerate palm (ZeroDirection: wrist and knuckles in a line).
JointHandResult mapJointHand(Side side, const Joints21& joints);

}  // namespace handson
