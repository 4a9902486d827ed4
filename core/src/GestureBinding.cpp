#include <handson/core/GestureBinding.h>
#include <handson/core/HandModel.h>
#include <handson/core/Hold.h>
#include <handson/core/PartModel.h>
#include <handson/core/StepContext.h>

#include <algorithm>

namespace handson {

namespace {

// contact bookkeeping only: parts are pushed, never grasped, by the skin
void touchBookkeeping(StepContext& ctx, double time) {
    for (PartState& p : ctx.parts) {
        if (p.status.state == GraspState::Bound) continue;
        if (p.status.contacts > 0) {
            p.timing.lastContact = time;
            p.status.state = GraspState::Touched;
        } else if (time - p.timing.lastContact > ctx.settings.touchReleaseSeconds) {
            p.status.state = GraspState::Free;
        }
    }
}

}  // namespace

void GestureBinding::update(StepContext& ctx, double time) {
    if (ctx.settings.gestureRule == GestureRule::GrabClassifier) {
        updateClassifier(ctx, time);
    } else {
        updateStrength(ctx, time);
    }
}

void GestureBinding::updateStrength(StepContext& ctx, double time) {
    const HandSettings& settings = ctx.settings;
    touchBookkeeping(ctx, time);
    for (Side s : kSides) {
        const int i = sideIndex(s);
        const HandState& h = ctx.hands.hand(s);
        int bound = -1;
        for (std::size_t p = 0; p < ctx.parts.size(); ++p) {
            const PartStatus& st = ctx.parts[p].status;
            if (st.state == GraspState::Bound && st.heldBy[i]) bound = static_cast<int>(p);
        }
        // the Interaction Engine's grab: grab or pinch strength over a threshold
        const double c = h.active ? std::max(h.tracked.grabStrength, h.tracked.pinchStrength) : 0.0;
        if (bound >= 0) {
            PartState& part = ctx.parts[static_cast<std::size_t>(bound)];
            if (!h.active || c < settings.gestureRelease ||
                part.hold.gripAtGrasp[i].activation != h.activation) {
                endHold(ctx, ctx.models[static_cast<std::size_t>(bound)], part, time);
            }
            continue;
        }
        if (!h.active || c <= settings.gestureGrab) continue;
        // the grip point: between thumb tip and index tip
        const Vec3 grip = 0.5 * (h.tracked.joint(0, kTip) + h.tracked.joint(1, kTip));
        const int nearest = nearestBindable(ctx, grip, settings.gestureReach);
        if (nearest >= 0) {
            const auto n = static_cast<std::size_t>(nearest);
            beginBind(ctx, ctx.models[n], ctx.parts[n], s, ctx.effectors.anchor(s),
                      GraspState::Bound);
        }
    }
}

namespace {

// Whether the capsule from `a` to `b` (world) of radius `radius` overlaps the part.
bool overlaps(const StepContext& ctx, const PartModel& m, const Vec3& a, const Vec3& b,
              double radius) {
    const Transform toPart = ctx.physics.pose(m.id).toTransform().inverse();
    for (double t : {0.0, 0.25, 0.5, 0.75, 1.0}) {
        const Vec3 p = toPart * (a + t * (b - a));
        if (m.localBounds.exteriorDistance(p) > radius) continue;
        if (m.shape->signedDistanceBelow(p, radius) < radius) return true;
    }
    return false;
}

}  // namespace

void GestureBinding::updateClassifier(StepContext& ctx, double time) {
    const HandSettings& settings = ctx.settings;
    const double dt = settings.substep;
    classifiers_.resize(ctx.parts.size());
    touchBookkeeping(ctx, time);
    for (Side s : kSides) {
        const auto i = static_cast<std::size_t>(sideIndex(s));
        const HandState& h = ctx.hands.hand(s);
        for (std::size_t k = 0; k < ctx.parts.size(); ++k) {
            Classifier& c = classifiers_[k][i];
            PartState& part = ctx.parts[k];
            const PartModel& model = ctx.models[k];
            const bool bound = part.status.state == GraspState::Bound && part.status.heldBy[i];
            c.sinceRelease += dt;
            if (!h.active || !h.model) {
                c = Classifier{};
                if (bound) endHold(ctx, model, part, time, ReleaseReason::HandGone);
                continue;
            }
            if (bound && part.hold.gripAtGrasp[i].activation != h.activation) {
                c = Classifier{};
                endHold(ctx, model, part, time, ReleaseReason::Opened);
                continue;
            }
            // only parts near the hand are classified (the Interaction Engine's hover radius)
            const Vec3 palm = h.pose.bones[kPalmBone].position;
            const Vec3 palmLocal = ctx.physics.pose(model.id).toTransform().inverse() * palm;
            const bool nearHand =
                model.localBounds.exteriorDistance(palmLocal) <= settings.classifierHandReach;
            if (!nearHand && !bound) {
                c.probes = {};
                c.grabbing = false;
                continue;
            }
            const Mat3 palmAxes = h.pose.bones[kPalmBone].rotation.toRotationMatrix();
            const Vec3 handDirection = palmAxes.col(2);
            // toward the thumb's side: our palm frame's x on a right hand, -x on a left one
            const Vec3 thumbSide =
                s == Side::Right ? Vec3(palmAxes.col(0)) : Vec3(-palmAxes.col(0));
            for (int f = 0; f < kFingerCount; ++f) {
                Probe& probe = c.probes[static_cast<std::size_t>(f)];
                const int b = boneIndex(f, 2);
                const Pose& bone = h.pose.bones[b];
                const Vec3 direction = bone.rotation * Vec3::UnitZ();
                const Vec3 tip = bone.position + h.model->boneShapes[b].length * direction;
                const double curl = direction.dot(f == 0 ? thumbSide : handDirection);
                // the Interaction Engine's curl velocity is per 20 ms physics step
                const double curlVelocity = (curl - probe.previousCurl) * (0.02 / dt);
                probe.previousCurl = curl;
                const double radius =
                    f == 0 ? settings.classifierThumbRadius : settings.classifierFingerRadius;
                const Vec3 from = bone.position + 0.4 * (tip - bone.position);
                const double maxVelocity = c.grabbing ? settings.classifierGrabbedMaxCurlVelocity
                                                      : settings.classifierMaxCurlVelocity;
                const bool touching =
                    overlaps(ctx, model, from, tip, radius) && curl < settings.classifierMaxCurl &&
                    curl > settings.classifierMinCurl && curlVelocity < maxVelocity;
                if (!probe.inside) {
                    probe.inside = touching;
                    probe.curl = curl + (f == 0 ? settings.classifierThumbStickiness
                                                : settings.classifierFingerStickiness);
                } else if (curl > probe.curl) {
                    probe.inside = touching;  // uncurled past where it went in
                }
            }
            bool grabbing = c.probes[0].inside && (c.probes[1].inside || c.probes[2].inside ||
                                                   c.probes[3].inside || c.probes[4].inside);
            // within the cool-down of a release: no grab (no spurious regrabs)
            if (c.sinceRelease <= settings.classifierCooldown) grabbing = false;
            c.grabbing = grabbing;
            if (bound && !grabbing) {
                endHold(ctx, model, part, time, ReleaseReason::Opened);
                c.sinceRelease = 0.0;
            } else if (!bound && grabbing && holdable(ctx, model) &&
                       part.status.state != GraspState::Bound) {
                // one part a hand
                bool holding = false;
                for (const PartState& other : ctx.parts)
                    holding = holding ||
                              (other.status.state == GraspState::Bound && other.status.heldBy[i]);
                if (!holding)
                    beginBind(ctx, model, part, s, ctx.effectors.anchor(s), GraspState::Bound);
            }
        }
    }
}

}  // namespace handson
