#include <handson/core/HandModel.h>
#include <handson/core/Hold.h>
#include <handson/core/StepContext.h>

#include <Eigen/Eigenvalues>

namespace handson {

namespace {

/// Where a bone that did not take hold weighs in the tracked rule's anchor, against 1 for one
/// that did: enough to settle the turn the holding bones leave open (two pads turn freely about
/// the line between them), too little to carry the part with fingers that merely move near it.
/// Fitted on the recorded holds of the real-grasp set's decide half (0.03-0.3 gave the same).
constexpr double kBystanderWeight = 0.1;

using AnchorPoints = std::array<Vec3, 2 * kBoneCount>;

// each bone's base and end (the palm: its centre twice), world
AnchorPoints anchorPoints(const HandState& hand) {
    AnchorPoints out;
    for (int b = 0; b < kBoneCount; ++b) {
        const Pose& bone = hand.pose.bones[b];
        const auto k = static_cast<std::size_t>(2 * b);
        out[k] = bone.position;
        out[k + 1] = isCapsuleBone(b) ? Vec3(bone.position + hand.model->boneShapes[b].length *
                                                                 (bone.rotation * Vec3::UnitZ()))
                                      : bone.position;
    }
    return out;
}

// the mean of the bones `bones` (a finger bone's middle, the palm's centre), turned with the palm
Pose meanAnchor(const HandState& hand, unsigned bones) {
    Pose anchor = hand.pose.bones[kPalmBone];
    Vec3 sum = Vec3::Zero();
    int n = 0;
    for (int b = 0; b < kBoneCount; ++b) {
        if (!(bones & (1u << b))) continue;
        const Pose& bone = hand.pose.bones[b];
        sum += isCapsuleBone(b) ? Vec3(bone.position + 0.5 * hand.model->boneShapes[b].length *
                                                           (bone.rotation * Vec3::UnitZ()))
                                : bone.position;
        ++n;
    }
    anchor.position = sum / n;
    return anchor;
}

// The rigid motion that takes `from` (anchor frame) to `to` (world) best in the weighted least
// squares sense (Horn 1987, closed form with unit quaternions)
Pose rigidFit(const AnchorPoints& from, const AnchorPoints& to, unsigned bones) {
    Vec3 cf = Vec3::Zero(), ct = Vec3::Zero();
    double total = 0.0;
    const auto weight = [&](std::size_t k) {
        return (bones & (1u << (k / 2))) ? 1.0 : kBystanderWeight;
    };
    for (std::size_t k = 0; k < from.size(); ++k) {
        cf += weight(k) * from[k];
        ct += weight(k) * to[k];
        total += weight(k);
    }
    cf /= total;
    ct /= total;
    Mat3 s = Mat3::Zero();
    for (std::size_t k = 0; k < from.size(); ++k)
        s += weight(k) * (from[k] - cf) * (to[k] - ct).transpose();
    Eigen::Matrix4d n;
    n << s(0, 0) + s(1, 1) + s(2, 2), s(1, 2) - s(2, 1), s(2, 0) - s(0, 2), s(0, 1) - s(1, 0),
        s(1, 2) - s(2, 1), s(0, 0) - s(1, 1) - s(2, 2), s(0, 1) + s(1, 0), s(2, 0) + s(0, 2),
        s(2, 0) - s(0, 2), s(0, 1) + s(1, 0), -s(0, 0) + s(1, 1) - s(2, 2), s(1, 2) + s(2, 1),
        s(0, 1) - s(1, 0), s(2, 0) + s(0, 2), s(1, 2) + s(2, 1), -s(0, 0) - s(1, 1) + s(2, 2);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(n);
    const Eigen::Vector4d q = eigen.eigenvectors().col(3);  // the largest eigenvalue's
    Pose fit;
    fit.rotation = Quat(q(0), q(1), q(2), q(3)).normalized();
    fit.position = ct - fit.rotation * cf;
    return fit;
}

// the tracked rule's anchor as the hold begins: the holding bones' mean, and where every bone
// then lies in it
void takeAnchor(StepContext& ctx, PartState& part, Side side) {
    const auto i = static_cast<std::size_t>(sideIndex(side));
    const HandState& hand = ctx.hands.hand(side);
    if (part.hold.anchorBones[i] == 0 || !hand.model) return;
    const Transform toAnchor = meanAnchor(hand, part.hold.anchorBones[i]).toTransform().inverse();
    const AnchorPoints now = anchorPoints(hand);
    for (std::size_t k = 0; k < now.size(); ++k)
        part.hold.anchorPoints[i][k] = toAnchor * now[k];
}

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

// whether a hold the tracked rule begins now starts in the load phase (HandSettings.h)
bool startsLoading(const StepContext& ctx, const PartModel& model) {
    const HandSettings& settings = ctx.settings;
    return settings.method == InteractionMethod::Ours &&
           settings.graspRule == GraspRule::TrackedContacts && settings.liftOnsetSpeed > 0.0 &&
           ctx.physics.supported(model.id);
}

}  // namespace

bool loading(const PartState& part) {
    const HoldOffsets& h = part.hold;
    const auto& held = part.status.heldBy;
    return (held[0] || held[1]) && (!held[0] || h.loading[0]) && (!held[1] || h.loading[1]);
}

void beginGrasp(StepContext& ctx, const PartModel& model, PartState& part,
                const std::array<bool, 2>& holders) {
    const Pose pose = ctx.physics.pose(model.id);
    const bool load = startsLoading(ctx, model);
    part.status.heldBy = {};
    for (Side s : kSides) {
        if (!holders[sideIndex(s)]) continue;
        takeAnchor(ctx, part, s);
        takeOffset(ctx, part, s, holdAnchor(ctx, part, s), pose);
        part.hold.loading[static_cast<std::size_t>(sideIndex(s))] = load;
        part.hold.loadWindow[static_cast<std::size_t>(sideIndex(s))] = 0.0;
    }
    part.status.state = GraspState::Grasped;
    part.hold.previousTarget.reset();
    if (load) part.hold.restingAt = pose;
    ctx.physics.setGravityEnabled(model.id, false);  // gravity compensated while held
    ++ctx.metrics.grasps;
}

void addHolder(StepContext& ctx, const PartModel& model, PartState& part, Side side) {
    const bool load = loading(part);
    takeAnchor(ctx, part, side);
    takeOffset(ctx, part, side, holdAnchor(ctx, part, side), ctx.physics.pose(model.id));
    // a second hand joins a part already carried, or one still loading
    part.hold.loading[static_cast<std::size_t>(sideIndex(side))] = load;
    part.hold.loadWindow[static_cast<std::size_t>(sideIndex(side))] = 0.0;
}

void endLoading(PartState& part) {
    part.hold.loading = {};
    part.hold.restingAt.reset();
    part.hold.previousTarget.reset();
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
    const auto i = static_cast<std::size_t>(sideIndex(side));
    const unsigned bones = part.hold.anchorBones[i];
    const HandState& hand = ctx.hands.hand(side);
    if (bones == 0 || !hand.model) return ctx.effectors.anchor(side);
    return rigidFit(part.hold.anchorPoints[i], anchorPoints(hand), bones);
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
    part.hold.loading = {};
    part.hold.restingAt.reset();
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
