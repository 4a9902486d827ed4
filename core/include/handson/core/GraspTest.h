#pragma once
// The paper's grasp test (eq. 3), on contacts summed per bone: two bones of different fingers
// (or a finger and the palm, or two hands) hold a part when their contact normals oppose along
// the line between their contact points, each within the friction cone of half-angle phi. A
// pure function of the contact sums: the simulation calls it every substep for each touched
// part, tests call it directly.

#include <handson/core/Math.h>

#include <array>
#include <optional>

namespace handson {

/// The `finger` of a sum over the four fingers of one hand (not the thumb), taken as one digit:
/// the fingers wrapped round a bar press it together against the palm or the thumb, each at
/// its own place along the bar, where no one finger lies across the bar from the palm's
/// mean contact. It is not paired with a finger it contains.
constexpr int kFingerGroup = 5;

/// One bone's contacts on a part, summed (what eq. 3 looks at).
struct BoneContactSum {
    int side = 0;    ///< 0 left, 1 right
    int finger = 0;  ///< the bone's finger (boneFinger()), the palm its own, or kFingerGroup
    Vec3 point = Vec3::Zero();   ///< m, the contacts' mean point
    Vec3 normal = Vec3::Zero();  ///< unit, the contacts' mean normal (out of the part)
    /// unit, or zero: where the pad lies over an edge of the part, the normal of the face
    /// across that edge. A soft pad pressed over an edge wraps round it and presses on both
    /// faces (a fingertip on a shim's top at its rim pushes on the rim's 0.8 mm side), so
    /// either normal may oppose (HandSettings::padWrap).
    Vec3 edgeNormal = Vec3::Zero();
};

/// The pair that opposes best: its points and normals (for the overlays).
struct Opposition {
    Vec3 pointA = Vec3::Zero(), normalA = Vec3::Zero();
    Vec3 pointB = Vec3::Zero(), normalB = Vec3::Zero();
};

struct GraspTestResult {
    bool opposing = false;           ///< some pair opposes
    std::array<bool, 2> hands{};     ///< the hands (left, right) in an opposing pair
    std::optional<Opposition> best;  ///< the pair whose worse angle is the smallest
};

/// eq. 3 over `count` bone sums: a pair (a, b), not of one finger of one hand (nor a finger and
/// its hand's finger group), at least 1 mm
/// apart, opposes when n_a . u < -cos(phi) and n_b . (-u) < -cos(phi), u the unit vector from a
/// to b. `cosPhi` is cos of the grasp angle (or of the wider keep angle for a held part).
/// Pads are patches, not points (a soft-finger contact): a pair whose normals are within phi of
/// one axis w (from a's side through the part to b's) also opposes when b is not behind a along
/// w and the pads' mean points lie within `patch` (m) of each other across w. This is what holds
/// a thin plate or a washer, whose two contact points lie further apart sideways than through
/// the part. `patch` 0: eq. 3 alone. A sum with an edge normal is tried with either of its
/// normals.
GraspTestResult graspTest(const BoneContactSum* sums, int count, double cosPhi, double patch = 0.0);

}  // namespace handson
