#pragma once
// Can these contacts carry the part? The force balance the issue asks of the grasp (eq. 3's
// opposition is its two-contact case): each contact is a soft pad pressing on the part's surface
// (Coulomb friction mu, a pad of radius r that resists a moment of up to r times its normal
// force about the surface's tangents and mu r times it about the normal, a linearised
// soft-finger model, Mason and Salisbury 1985; Kao and Cutkosky 1992). The contacts carry the
// part when some non-negative pad forces balance the load (the part's weight and the
// acceleration of the carry) in force and in moment about its centre of mass; of those, the
// least total pressing force is what the grip must give.
//
// Found with a small linear programme (minimise the total normal force subject to the six
// equilibrium equations, each friction cone linearised by six edges), solved by a dense
// two-phase simplex with Bland's rule: deterministic, no allocation beyond the tableau, about
// ten microseconds for the sixteen bones of a hand.

#include <handson/core/Math.h>

#include <array>

namespace handson {

/// A pad on the part: where, and the part's outward unit surface normal there (world).
struct PadContact {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::Zero();
    int side = 0;  ///< the hand: 0 left, 1 right
};

struct CarryResult {
    bool carries = false;         ///< the pads can balance the load
    double normalSum = 0.0;       ///< N: the least total normal force that does
    std::array<bool, 2> hands{};  ///< the hands whose pads press in that balance
};

/// `load`: the force (N, world) the pads must give the part, m (a - g); `centre`: its centre of
/// mass; `mu`: skin friction; `patch`: the pads' radius (m). At most 32 pads are looked at.
CarryResult carryForces(const PadContact* pads, int count, const Vec3& centre, const Vec3& load,
                        double mu, double patch);

}  // namespace handson
