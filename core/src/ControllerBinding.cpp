#include <handson/core/ControllerBinding.h>
#include <handson/core/Hold.h>
#include <handson/core/StepContext.h>

namespace handson {

void ControllerBinding::update(StepContext& ctx, double time) {
    const HandSettings& settings = ctx.settings;
    for (Side s : kSides) {
        const int i = sideIndex(s);
        const auto& c = ctx.effectors.controllers().controllers[i];
        int bound = -1;
        for (std::size_t p = 0; p < ctx.parts.size(); ++p) {
            const PartStatus& st = ctx.parts[p].status;
            if (st.state == GraspState::Bound && st.heldBy[i]) bound = static_cast<int>(p);
        }
        if (bound >= 0) {
            const auto b = static_cast<std::size_t>(bound);
            // the wand lost tracking, or its trigger let go
            if (!c || c->trigger < settings.triggerRelease)
                endHold(ctx, ctx.models[b], ctx.parts[b], time);
            continue;
        }
        if (!c) continue;
        const auto& before = ctx.effectors.previousControllers().controllers[i];
        const bool pressed = c->trigger > settings.triggerPress &&
                             (!before || before->trigger <= settings.triggerPress);
        if (!pressed) continue;
        const Pose wand = ctx.effectors.anchor(s);
        const Vec3 tip = wand.position;
        int nearest = nearestBindable(ctx, tip, settings.controllerReach);
        if (nearest < 0) {
            // nothing within reach: the ray grabs at a distance
            const Vec3 forward = wand.rotation * -Vec3::UnitZ();
            if (const auto hit =
                    ctx.physics.rayTest(tip, tip + settings.controllerRayLength * forward)) {
                nearest = hit->part;
            }
        }
        if (nearest >= 0) {
            const auto n = static_cast<std::size_t>(nearest);
            beginBind(ctx, ctx.models[n], ctx.parts[n], s, wand, GraspState::Bound);
        }
    }
}

}  // namespace handson
