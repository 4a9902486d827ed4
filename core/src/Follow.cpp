#include <handson/core/Follow.h>
#include <handson/core/StepContext.h>

namespace handson {

namespace {

// Rotation vector taking `from` to `to` (shortest way).
Vec3 rotationBetween(const Quat& from, const Quat& to) {
    Quat d = (to * from.conjugate()).normalized();
    if (d.w() < 0.0) d.coeffs() = -d.coeffs();
    const Eigen::AngleAxisd aa(d);
    return aa.angle() * aa.axis();
}

}  // namespace

void followHolders(StepContext& ctx, const PartModel& model, PartState& part, double dt) {
    // eq. 4, damped: steer the part toward the hand pose composed with the grasp offset
    std::array<Pose, 2> targets;
    int holders = 0;
    for (Side s : kSides) {
        const int i = sideIndex(s);
        if (part.status.heldBy[i])
            targets[holders++] = compose(ctx.effectors.anchor(s), part.hold.offset[i]);
    }
    if (holders == 0) return;
    const Pose target = holders == 1 ? targets[0] : interpolate(targets[0], targets[1], 0.5);
    // The step that follows takes the part from the previous instant (where it is now) to this
    // one: move with the target, and close `gain` of the error the two had at that instant.
    const Pose previous = part.hold.previousTarget ? *part.hold.previousTarget : target;
    const Vec3 targetVelocity = (target.position - previous.position) / dt;
    const Vec3 targetSpin = rotationBetween(previous.rotation, target.rotation) / dt;
    part.hold.previousTarget = target;
    const Pose current = ctx.physics.pose(model.id);
    const bool rigid = part.status.state == GraspState::Bound;
    const double gain = rigid ? 1.0 : ctx.settings.followGain;
    Vec3 dv = gain * (previous.position - current.position) / dt;
    Vec3 dw = gain * rotationBetween(current.rotation, previous.rotation) / dt;
    if (!rigid) {
        // a part pressed against something that does not give (a bolt into a tight hole) must
        // not be driven ever harder: the correction is bounded, so the contact wins calmly
        const double maxDv = ctx.settings.maxFollowCorrection;
        const double maxDw = ctx.settings.maxFollowCorrection / 0.02;  // as at 2 cm from the centre
        if (dv.norm() > maxDv) dv *= maxDv / dv.norm();
        if (dw.norm() > maxDw) dw *= maxDw / dw.norm();
    }
    ctx.physics.setVelocity(model.id, targetVelocity + dv, targetSpin + dw);
}

void adaptOffsets(StepContext& ctx, const PartModel& model, PartState& part, double dt) {
    // after the step the part and the hand are at the same instant: compare them
    const bool rigid = part.status.state == GraspState::Bound;
    if (rigid || ctx.settings.method != InteractionMethod::Ours) return;
    const Pose current = ctx.physics.pose(model.id);
    for (Side s : kSides) {
        const int i = sideIndex(s);
        if (!part.status.heldBy[i]) continue;
        const Pose relative = compose(inverse(ctx.effectors.anchor(s)), current);
        // the offset follows what the fingers did to the part (rolled, turned it): it is not
        // simply parented to the hand
        Pose& offset = part.hold.offset[i];
        Pose adapted = interpolate(offset, relative, ctx.settings.offsetAdaptRate * dt);
        // the grip may turn a part, but slowly: an offset that followed any spin would let
        // contact torques spin a small part up without limit
        const double turned = offset.rotation.angularDistance(adapted.rotation);
        const double allowed = ctx.settings.maxOffsetTurnRate * dt;
        if (turned > allowed)
            adapted.rotation = offset.rotation.slerp(allowed / turned, adapted.rotation);
        offset = adapted;
    }
}

}  // namespace handson
