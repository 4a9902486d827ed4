#pragma once
// The simulation's measures, per part after every substep: drops (a carried part that left a
// hand still closed), flings (a part that left a contact faster than the hand, by the margin)
// and the slip of held parts. Penetration depths are taken where they arise, in the contact
// pass (Contacts.h).

namespace handson {

struct PartModel;
struct PartState;
struct StepContext;

struct SimulationMetrics {
    long grasps = 0;
    long releases = 0;
    long drops = 0;        ///< a held part fell while the grip stayed closed
    long flings = 0;       ///< a part left a contact faster than the hand, by the margin
    double maxSlip = 0.0;  ///< m, drift of a held part relative to its hand
    double maxParticlePenetration = 0.0;  ///< m, deepest particle before it was pushed out
    double maxBonePenetration = 0.0;      ///< m, deepest a bone capsule went into a part
    /// m, deepest a particle went under the bench top (radius included) before it was put back
    double maxBenchPenetration = 0.0;
    long benchContacts = 0;       ///< particle contacts with the bench, summed over substeps
    double maxExcessSpeed = 0.0;  ///< m/s, part speed over the hand's after a contact
};

/// Updates `part`'s measures after the substep at `time` (s) was stepped.
void measurePart(StepContext& ctx, const PartModel& model, PartState& part, double time);

}  // namespace handson
