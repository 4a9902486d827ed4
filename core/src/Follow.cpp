#include <handson/core/AssistedGrasp.h>
#include <handson/core/Follow.h>
#include <handson/core/Hold.h>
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

// The share of the velocity change `change` the holders' digits give a part by pushing on it
// (along the inward normal of the digit that faces the change best), at most `most` (m/s).
Vec3 pushedByDigits(const PartState& part, const std::array<bool, 2>& holders, const Vec3& change,
                    double most) {
    Vec3 best = Vec3::Zero();
    double along = 0.0;
    for (std::size_t s = 0; s < 2; ++s) {
        if (!holders[s]) continue;
        for (const BoneContactTotal& digit : digitTotals(part.contacts.bones[s])) {
            const Vec3& n = digit.normal;
            if (n.norm() < 1e-12) continue;
            const Vec3 inward = -n.normalized();
            const double a = change.dot(inward);
            if (a > along) {
                along = a;
                best = inward;
            }
        }
    }
    return std::min(along, most) * best;
}

}  // namespace

void followHolders(StepContext& ctx, const PartModel& model, PartState& part, double dt) {
    // eq. 4, damped: steer the part toward the hand pose composed with the grasp offset
    std::array<Pose, 2> targets;
    int holders = 0;
    for (Side s : kSides) {
        const int i = sideIndex(s);
        if (part.status.heldBy[i])
            targets[holders++] = compose(holdAnchor(ctx, part, s), part.hold.offset[i]);
    }
    if (holders == 0) return;
    // (in the load phase it stays where it stood: the fingers settle on it)
    const Pose target = part.hold.restingAt ? *part.hold.restingAt
                        : holders == 1      ? targets[0]
                                            : interpolate(targets[0], targets[1], 0.5);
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
    {
        // a part pressed against something that does not give (a bolt into a tight hole, the
        // bench, a fixture) must not be driven ever harder: the correction is bounded, so the
        // contact wins calmly (a bound part's too: an error of centimetres closed in one
        // substep is metres a second, faster than the contacts can stop, and the part goes
        // through the bench)
        const double maxDv = ctx.settings.maxFollowCorrection;
        const double maxDw = maxDv / 0.02;  // as at 2 cm from the centre
        if (dv.norm() > maxDv) dv *= maxDv / dv.norm();
        if (dw.norm() > maxDw) dw *= maxDw / dw.norm();
    }
    Vec3 velocity = targetVelocity + dv;
    // (a part bound above gamma moves rigidly with the hand: the paper's answer to fast motion
    // and to a hand that jumps back after a tracking dropout)
    // (the tracked rule grasps only what its grip can carry, and squeezes as hard as the
    // part needs: TrackedContacts)
    if (ctx.settings.method == InteractionMethod::Ours && !rigid &&
        ctx.settings.graspRule == GraspRule::SkinAperture) {
        // the hand moves the part only through the friction of its grip: the impulse that
        // takes the part from where it falls to where the hand wants it is at most that
        // friction times dt (a heavy part lags a fast hand, one held too weakly sags)
        // (a part bound until now moved with the hand: it keeps the hand's motion, not the
        // velocity a hand jumping back from a dropout gave it; kept, a 10 kg plate bound for
        // one frame by a 3 cm jump slid on 24 cm at 2.4 m/s in its holders' grip)
        const Vec3 own = part.hold.unbound ? targetVelocity : ctx.physics.linearVelocity(model.id);
        const Vec3 falling = own + ctx.physics.gravity() * dt;  // no hand
        // (a part that has left the skin for a moment, as after a hand jumps back from a
        // tracking dropout, is brought back by eq. 4 alone: without a grip there is nothing to
        // bound, and the hold ends if the skin does not come back within releaseAfterSeconds)
        const double friction = gripFriction(ctx.settings, part, part.status.heldBy);
        if (friction > 0.0) {
            Vec3 change = velocity - falling;
            const double mass = ctx.physics.mass(model.id);
            // a digit pushes the part along its contact normal with its pressure, not through
            // friction: a pinch carried along its own axis pushes the part with its leading pad
            // (as hard as a hand pushes), and only the rest of the change is friction's
            const Vec3 pushed = pushedByDigits(part, part.status.heldBy, change,
                                               ctx.settings.maxHandForce * dt / mass);
            change -= pushed;
            const double most = friction * dt / mass;
            if (change.norm() > most) change *= most / change.norm();
            velocity = falling + pushed + change;
        }
    }
    part.hold.unbound = false;
    ctx.physics.setVelocity(model.id, velocity, targetSpin + dw);
}

namespace {

// The thumb's and the index's tips in the palm frame.
std::pair<Vec3, Vec3> padsInPalm(const HandState& h) {
    const Pose palm = inverse(h.pose.bones[kPalmBone]);
    auto tip = [&](int finger) {
        const int b = boneIndex(finger, 2);
        const Pose& bone = h.pose.bones[b];
        return compose(palm, bone).toTransform() * Vec3(0.0, 0.0, h.model->boneShapes[b].length);
    };
    return {tip(0), tip(1)};
}

// A part pinched between the thumb and the index rolls when one pad slides along it past the
// other (rolling without slipping between two pads): the thumb moving by d across the pinch
// axis u, relative to the index, turns the part by (d x u) / w, w the pads' distance. Turns
// the grasp offset that way: what the fingers did to the part, not a spin the follow undoes.
void rollBetweenPads(StepContext& ctx, const PartModel& model, PartState& part, Side s) {
    const int i = sideIndex(s);
    const PartContacts& c = part.contacts;
    const HandState& h = ctx.hands.hand(s);
    const auto pads = padsInPalm(h);
    std::optional<std::pair<Vec3, Vec3>>& previous = part.hold.previousPads[i];
    const bool pinched =
        c.bones[i][boneIndex(0, 2)].weight > 0.0 && c.bones[i][boneIndex(1, 2)].weight > 0.0;
    if (pinched && previous) {
        const Vec3 across = pads.second - pads.first;  // thumb to index
        const double w = across.norm();
        if (w > 1e-3) {
            const Vec3 u = across / w;
            Vec3 d = (pads.first - previous->first) - (pads.second - previous->second);
            d -= d.dot(u) * u;  // squeezing harder turns nothing
            const Vec3 turn = d.cross(u) / w;
            const double angle = turn.norm();
            // a part rolls between the pads only where it is round across them: one much wider
            // along the pads' motion than across the pinch (a plate pinched on its faces)
            // slides between them instead (its extents from its bounds, in the palm frame,
            // where the pads are)
            const auto rolls = [&]() {
                const Mat3 r = (h.pose.bones[kPalmBone].rotation.conjugate() *
                                ctx.physics.pose(model.id).rotation)
                                   .toRotationMatrix();
                const Vec3 size = model.localBounds.sizes();
                const auto extent = [&](const Vec3& dir) {
                    return (r.transpose() * dir).cwiseAbs().dot(size);
                };
                return extent(d.normalized()) <= 2.0 * extent(u);
            };
            if (angle > 1e-12 && rolls()) {
                Pose& offset = part.hold.offset[i];
                offset.rotation =
                    (Quat(Eigen::AngleAxisd(angle, turn / angle)) * offset.rotation).normalized();
            }
        }
    }
    previous = pinched ? std::optional<std::pair<Vec3, Vec3>>(pads) : std::nullopt;
}

// A held part that rests on something (the bench, another part), pressed down into it, cannot
// go there: the fingers slide down the part instead (a hand that closes on a bottle standing on
// the table and goes on down by 2 cm has not pushed the bottle 2 cm into the table, and lifts
// it from where its fingers are now). The offset takes the part's place along gravity,
// whatever it is beyond kPress below where it stands. (The scripted matrix's put-downs, which
// pressed parts into the bench to let go, lost three cells by it: docs/real-grasps.md.)
void slipOnSupport(StepContext& ctx, const PartModel& model, PartState& part, Side s,
                   const Pose& current) {
    constexpr double kPress = 0.001;  // m: pressed this far into what it rests on, it stays
    const Vec3 g = ctx.physics.gravity();
    if (g.squaredNorm() <= 0.0 || !ctx.physics.supported(model.id)) return;
    const Vec3 down = g.normalized();
    const Pose anchor = holdAnchor(ctx, part, s);
    Pose& offset = part.hold.offset[static_cast<std::size_t>(sideIndex(s))];
    Pose target = compose(anchor, offset);
    const double below = (target.position - current.position).dot(down) - kPress;
    if (below <= 0.0) return;
    target.position -= below * down;
    offset = compose(inverse(anchor), target);
}

}  // namespace

void adaptOffsets(StepContext& ctx, const PartModel& model, PartState& part, double dt) {
    // after the step the part and the hand are at the same instant: compare them
    const bool rigid = part.status.state == GraspState::Bound;
    if (rigid || ctx.settings.method != InteractionMethod::Ours) return;
    const Pose current = ctx.physics.pose(model.id);
    const bool wasLoading = loading(part);
    for (Side s : kSides) {
        const int i = sideIndex(s);
        if (!part.status.heldBy[i]) continue;
        rollBetweenPads(ctx, model, part, s);
        // the tracked rule's grip holds the part where the hand took it: the tracked fingers
        // sit millimetres off or inside it, so where the skin left it says nothing of what the
        // fingers did (adapting to it drifted held parts 5 cm behind a lifting hand); only the
        // pads' roll turns it
        if (ctx.settings.graspRule == GraspRule::TrackedContacts) {
            const auto k = static_cast<std::size_t>(i);
            if (part.hold.loading[k]) {
                // the load phase: the offset follows where the closing fingers hold the part,
                // retaken every tracked frame (40 ms), until the hand lifts it: where the last
                // offset holds the part rose faster than liftOnsetSpeed over that time (the
                // fingers' fit, not the palm: a hand that drags a jug toward the person lifts it
                // by the fingers while the palm stays level), or the part has left its support
                part.hold.loadWindow[k] += dt;
                if (!ctx.physics.supported(model.id)) {
                    part.hold.loading[k] = false;
                    continue;
                }
                constexpr double kWindow = 0.04;  // s, one tracked frame at 25 Hz
                if (part.hold.loadWindow[k] < kWindow - 1e-9) continue;
                const Pose anchor = holdAnchor(ctx, part, s);
                const Vec3 g = ctx.physics.gravity();
                const double rise =
                    g.squaredNorm() > 0.0
                        ? -(compose(anchor, part.hold.offset[k]).position - current.position)
                               .dot(g.normalized())
                        : 0.0;
                if (rise > ctx.settings.liftOnsetSpeed * part.hold.loadWindow[k]) {
                    part.hold.loading[k] = false;  // carried from the offset of this window
                    continue;
                }
                part.hold.offset[k] = compose(inverse(anchor), current);
                part.hold.loadWindow[k] = 0.0;
                continue;
            }
            slipOnSupport(ctx, model, part, s, current);
            continue;
        }
        const Pose relative = compose(inverse(holdAnchor(ctx, part, s)), current);
        // the offset follows what the fingers did to the part (rolled, turned it): it is not
        // simply parented to the hand
        Pose& offset = part.hold.offset[i];
        Pose adapted = interpolate(offset, relative, ctx.settings.offsetAdaptRate * dt);
        // a pinch squeezed through the part pushes it with the skin that gave, one side
        // harder than the other: the part stays where the fingers took it (they may still
        // turn it)
        if (part.hold.squeezedNow[static_cast<std::size_t>(i)]) adapted.position = offset.position;
        // the grip may turn a part, but slowly: an offset that followed any spin would let
        // contact torques spin a small part up without limit
        const double turned = offset.rotation.angularDistance(adapted.rotation);
        const double allowed = ctx.settings.maxOffsetTurnRate * dt;
        if (turned > allowed)
            adapted.rotation = offset.rotation.slerp(allowed / turned, adapted.rotation);
        offset = adapted;
    }
    // a holder's load phase ended this substep: the carry begins, for every holder
    if (wasLoading && !loading(part)) endLoading(part);
}

}  // namespace handson
