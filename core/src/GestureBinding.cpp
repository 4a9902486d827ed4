#include <handson/core/GestureBinding.h>
#include <handson/core/Hold.h>
#include <handson/core/StepContext.h>

#include <algorithm>

namespace handson {

void GestureBinding::update(StepContext& ctx, double time) {
    const HandSettings& settings = ctx.settings;
    for (PartState& p : ctx.parts) {
        // contact bookkeeping only: parts are pushed, never grasped, by the skin
        if (p.status.state == GraspState::Bound) continue;
        if (p.status.contacts > 0) {
            p.timing.lastContact = time;
            p.status.state = GraspState::Touched;
        } else if (time - p.timing.lastContact > settings.touchReleaseSeconds) {
            p.status.state = GraspState::Free;
        }
    }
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

}  // namespace handson
