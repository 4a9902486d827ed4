#pragma once
// The follow (eq. 4): a held part is steered toward its holders' anchors composed with the grasp
// offsets, by velocity: it moves with the target and closes followGain of the error each
// substep (the damped form). A Bound part (its holders faster than gamma, or a gesture or
// controller binding) closes the whole error: held rigidly. Either correction is bounded by
// maxFollowCorrection, so that a part pressed against something that does not give (a bolt in
// a tight hole, the bench, a fixture) is not driven ever harder, nor through it.
// After the step, the grasp offset of the assisted grasp follows what the fingers did to the
// part (rolled or turned it), slowly.

namespace handson {

struct PartModel;
struct PartState;
struct StepContext;

/// Before the rigid-body step: the part's velocity toward its target. `dt`: the substep (s).
void followHolders(StepContext& ctx, const PartModel& model, PartState& part, double dt);
/// After the step: the grasp offsets adapt to the part's pose relative to each holder.
void adaptOffsets(StepContext& ctx, const PartModel& model, PartState& part, double dt);

}  // namespace handson
