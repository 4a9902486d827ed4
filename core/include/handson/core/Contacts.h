#pragma once
// The contact pass: the skin's particles and the bone capsules of one hand against every part
// whose bounds overlap the hand. A particle's contact comes from the nearest surface sample
// within reach (FLANN radius queries in the part's frame): point, normal, depth. Each contact
// pushes the part with a bounded penalty force (stiffness bounded by what the substep can carry
// for the part's mass, the whole hand by a strong real hand's force) and friction up to the
// Coulomb bound; the particle goes back out of the part. Bone capsules push with a bounded force
// too, never an infinite-mass shove. Contacts are summed per bone for the grasp test (eq. 3).
// The skin rests on the bench top too (its particles are put back on it, as on a fixture); the
// bone capsules, driven by the tracker, are not: they cannot be pushed.

#include <handson/core/HandSimulator.h>
#include <handson/core/PhysicsWorld.h>

#include <utility>
#include <vector>

namespace handson {

struct StepContext;

/// One contact between the skin (or a bone) and a part.
struct Contact {
    PartId part = -1;
    Side side = Side::Right;
    int particle = -1;           ///< -1 for a bone contact
    int bone = 0;                ///< the particle's bone, or the colliding bone
    Vec3 point = Vec3::Zero();   ///< world, on the part's surface
    Vec3 normal = Vec3::Zero();  ///< world, out of the part
    double depth = 0.0;          ///< m, how far the particle (or bone) was inside
};

class ContactPass {
  public:
    /// Clears the contact totals of the parts touched in the last substep (idle parts cost
    /// nothing) and `contacts`.
    void begin(StepContext& ctx, std::vector<Contact>& contacts);
    /// Contacts of `side`'s hand with every part near it: forces into the parts, particles
    /// pushed out (through `hands`), totals per bone and the grip force into each part's
    /// PartContacts, and each contact appended to `contacts`.
    void touch(StepContext& ctx, HandSimulator& hands, Side side, std::vector<Contact>& contacts);
    /// After the step: a touched part that is not held moves no faster than the hand touching
    /// it by more than maxTouchSlip (closing fingers never fling a light part); a part just
    /// let go, no faster than the hand that let it go (not its opening fingers).
    static void boundTouchedSpeeds(StepContext& ctx);

  private:
    struct Candidate {
        int particle;
        int sample;
        double depth;
        Vec3 normal;  // part frame: the sample's, or toward the particle past a face's edge
    };
    // scratch, kept between calls
    std::vector<Candidate> candidates_;
    std::vector<std::pair<int, double>> storedNext_;
    std::vector<std::pair<Vec3, Vec3>> forces_;  // force, world point
    std::vector<int> near_;
};

}  // namespace handson
