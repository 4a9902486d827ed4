#pragma once
// A hold begins and ends here, whichever method makes it: the holders and the offset each holds
// the part at (in its anchor's frame), gravity off while held (the follow carries the part's
// weight) and back on when let go. The interaction methods decide when; the follow (Follow.h)
// moves the part while it lasts.

#include <handson/core/PartState.h>

#include <array>

namespace handson {

struct PartModel;
struct StepContext;

/// `holders` grasp the part (eq. 3 found them opposing): it follows them (eq. 4).
void beginGrasp(StepContext& ctx, const PartModel& model, PartState& part,
                const std::array<bool, 2>& holders);
/// `side` holds the part too, at the offset it has now (a second hand that opposes).
void addHolder(StepContext& ctx, const PartModel& model, PartState& part, Side side);
/// Whether every holder of the part is still in the load phase (HandSettings::liftOnsetSpeed):
/// the follow keeps the part where it stood (HoldOffsets::restingAt).
bool loading(const PartState& part);
/// The load phase is over: the hold carries the part from here.
void endLoading(PartState& part);
/// The frame hand `side` holds `part` in: the effector's anchor (the palm bone, a wand), or for
/// the tracked rule the rigid motion that best carries the hand's bones from where they were as
/// the hold began to where they are now (Horn's closed form), the bones that took hold
/// (HoldOffsets::anchorBones) weighing ten times the others: the part moves as the fingers on
/// it do, not as the palm's centre does (on DexYCB's recorded holds, the object's pose from
/// the palm drifts by a median 15 mm over a lift, from this fit by 9 mm).
Pose holdAnchor(const StepContext& ctx, const PartState& part, Side side);
/// `side` alone holds the part in `state` (Bound: rigidly), at its offset from `anchor`.
void beginBind(StepContext& ctx, const PartModel& model, PartState& part, Side side,
               const Pose& anchor, GraspState state);
/// The part is let go at `time` (s) by the hands `leaving` (left, right): Released, gravity
/// back, and it leaves with their release velocity (Effectors::releaseVelocity, their mean).
/// `reason` is kept in PartStatus::releaseReason.
void endHold(StepContext& ctx, const PartModel& model, PartState& part, double time,
             const std::array<bool, 2>& leaving, ReleaseReason reason = ReleaseReason::Opened);
/// The same, let go by the hands holding it now.
void endHold(StepContext& ctx, const PartModel& model, PartState& part, double time,
             ReleaseReason reason = ReleaseReason::Opened);

/// Whether a hold may begin on the part: movable and not locked into a target.
bool holdable(const StepContext& ctx, const PartModel& model);
/// The holdable part, not already bound, whose surface is nearest `point` and within `reach`
/// (m); -1 when none is. What gesture and controller binding reach for.
int nearestBindable(const StepContext& ctx, const Vec3& point, double reach);

}  // namespace handson
