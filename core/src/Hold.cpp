#include <handson/core/HandModel.h>
#include <handson/core/Hold.h>
#include <handson/core/StepContext.h>

namespace handson {

namespace {

void takeOffset(StepContext& ctx, PartState& part, Side side, const Pose& anchor,
                const Pose& pose) {
    const int i = sideIndex(side);
    part.hold.offset[i] = compose(inverse(anchor), pose);
    part.hold.gripAtGrasp[i] = ctx.effectors.grip(side);
    part.hold.slipReference[i] = part.hold.offset[i].position;
    part.hold.squeezed[i] = part.hold.squeezedNow[i] = part.hold.passThrough[i] = false;
    part.hold.previousPads[i].reset();
    part.hold.boneClosest[static_cast<std::size_t>(i)].fill(kNoGap);
    part.status.heldBy[i] = true;
}

}  // namespace

void beginGrasp(StepContext& ctx, const PartModel& model, PartState& part,
                const std::array<bool, 2>& holders) {
    const Pose pose = ctx.physics.pose(model.id);
    part.status.heldBy = {};
    for (Side s : kSides) {
        if (holders[sideIndex(s)]) takeOffset(ctx, part, s, holdAnchor(ctx, part, s), pose);
    }
    part.status.state = GraspState::Grasped;
    part.hold.previousTarget.reset();
    ctx.physics.setGravityEnabled(model.id, false);  // gravity compensated while held
    ++ctx.metrics.grasps;
}

void addHolder(StepContext& ctx, const PartModel& model, PartState& part, Side side) {
    takeOffset(ctx, part, side, holdAnchor(ctx, part, side), ctx.physics.pose(model.id));
}

void beginBind(StepContext& ctx, const PartModel& model, PartState& part, Side side,
               const Pose& anchor, GraspState state) {
    part.status.heldBy = {};
    takeOffset(ctx, part, side, anchor, ctx.physics.pose(model.id));
    part.status.state = state;
    part.hold.previousTarget.reset();
    ctx.physics.setGravityEnabled(model.id, false);
    ++ctx.metrics.grasps;
}

Pose holdAnchor(const StepContext& ctx, const PartState& part, Side side) {
    const unsigned bones = part.hold.anchorBones[static_cast<std::size_t>(sideIndex(side))];
    const HandState& hand = ctx.hands.hand(side);
    if (bones == 0 || !hand.model) return ctx.effectors.anchor(side);
    Pose anchor = hand.pose.bones[kPalmBone];
    Vec3 sum = Vec3::Zero();
    int n = 0;
    for (int b = 0; b < kBoneCount; ++b) {
        if (!(bones & (1u << b))) continue;
        const Pose& bone = hand.pose.bones[b];
        // a finger bone's middle; the palm's centre
        sum += isCapsuleBone(b) ? Vec3(bone.position + 0.5 * hand.model->boneShapes[b].length *
                                                           (bone.rotation * Vec3::UnitZ()))
                                : bone.position;
        ++n;
    }
    anchor.position = sum / n;
    return anchor;
}

void endHold(StepContext& ctx, const PartModel& model, PartState& part, double time,
             ReleaseReason reason) {
    const std::array<bool, 2> holders = part.status.heldBy;
    endHold(ctx, model, part, time, holders, reason);
}

void endHold(StepContext& ctx, const PartModel& model, PartState& part, double time,
             const std::array<bool, 2>& leaving, ReleaseReason reason) {
    part.status.releaseReason = reason;
    // a part let go leaves with its holders' motion over the last tens of milliseconds (their
    // mean: two hands letting go together do not slingshot it), never faster than they moved
    Vec3 v = Vec3::Zero();
    int holders = 0;
    for (Side s : kSides) {
        if (!leaving[static_cast<std::size_t>(sideIndex(s))]) continue;
        v += ctx.effectors.releaseVelocity(s);
        ++holders;
    }
    if (holders > 0) {
        v /= holders;
        Vec3 w = ctx.physics.angularVelocity(model.id);
        const double maxSpin = 3.0;  // rad/s: a flick of the wrist, not a spun-up part
        if (w.norm() > maxSpin) w *= maxSpin / w.norm();
        ctx.physics.setVelocity(model.id, v, w);
    }
    part.hold.releaseVelocity = v;
    for (std::size_t i = 0; i < 2; ++i) {
        part.hold.passThrough[i] = leaving[i] && part.hold.squeezed[i];
        part.hold.squeezed[i] = part.hold.squeezedNow[i] = false;
    }
    part.hold.unbound = false;
    part.hold.anchorBones = {};
    part.hold.closestGap = {kNoGap, kNoGap};
    for (auto& side : part.hold.boneClosest)
        side.fill(kNoGap);
    part.hold.holderVelocityTime = {-1.0, -1.0};
    part.hold.holderAcceleration = {Vec3::Zero(), Vec3::Zero()};
    part.status.heldBy = {};
    part.status.state = GraspState::Released;
    part.timing.stateSince = time;
    part.timing.oppositionSince.reset();
    part.hold.previousTarget.reset();
    ctx.physics.setGravityEnabled(model.id, true);
    ++ctx.metrics.releases;
}

bool holdable(const StepContext& ctx, const PartModel& model) {
    return !ctx.physics.isStatic(model.id);
}

int nearestBindable(const StepContext& ctx, const Vec3& point, double reach) {
    int nearest = -1;
    double best = reach;
    for (std::size_t i = 0; i < ctx.parts.size(); ++i) {
        const PartModel& m = ctx.models[i];
        if (!holdable(ctx, m) || ctx.parts[i].status.state == GraspState::Bound) continue;
        const double d =
            m.shape->signedDistance(ctx.physics.pose(m.id).toTransform().inverse() * point);
        if (d < best) {
            best = d;
            nearest = static_cast<int>(i);
        }
    }
    return nearest;
}

}  // namespace handson
