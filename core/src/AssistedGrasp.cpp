#include <handson/core/AssistedGrasp.h>
#include <handson/core/Hold.h>
#include <handson/core/StepContext.h>

#include <algorithm>
#include <cmath>

namespace handson {

void AssistedGrasp::update(StepContext& ctx, double time) {
    for (std::size_t i = 0; i < ctx.parts.size(); ++i)
        updatePart(ctx, ctx.models[i], ctx.parts[i], time);
}

void AssistedGrasp::updatePart(StepContext& ctx, const PartModel& model, PartState& part,
                               double time) const {
    const HandSettings& settings = ctx.settings;
    PartStatus& st = part.status;
    GraspTiming& t = part.timing;
    const bool contact = st.contacts > 0;
    if (contact) t.lastContact = time;

    // eq. 3 on contacts summed per bone: two bones of different fingers (or a finger and the
    // palm, or two hands) whose normals oppose along the line between them
    t.opposing = false;
    t.opposingHands = {};
    st.opposition.reset();
    if (graspTest_ && contact) {
        std::array<BoneContactSum, 2 * kBoneCount> sums{};
        int count = 0;
        for (int s = 0; s < 2; ++s) {
            for (int b = 0; b < kBoneCount; ++b) {
                const BoneContactTotal& c = part.contacts.bones[s][b];
                if (c.weight <= 0.0) continue;
                sums[count++] = {s, boneFinger(b), c.point / c.weight, c.normal.normalized()};
            }
        }
        // hysteresis: a held part keeps its grasp over a wider cone than it takes to grasp it
        const double cosPhi =
            std::cos(degToRad(isHeld(st.state) ? settings.keepAngleDeg : settings.graspAngleDeg));
        const GraspTestResult test = graspTest(sums.data(), count, cosPhi);
        t.opposing = test.opposing;
        t.opposingHands = test.hands;
        st.opposition = test.best;
    }

    switch (st.state) {
        case GraspState::Free:
            if (contact) {
                st.state = GraspState::Touched;
                t.stateSince = time;
            }
            break;
        case GraspState::Released:
            if (time - t.stateSince >= settings.touchReleaseSeconds) {
                st.state = contact ? GraspState::Touched : GraspState::Free;
                t.stateSince = time;
            }
            break;
        case GraspState::Touched:
            // a fixture, or a part locked into its target, is touched but never held
            if (t.opposing && holdable(ctx, model)) {
                if (!t.oppositionSince) t.oppositionSince = time;
                if (time - *t.oppositionSince >= settings.graspOnSeconds - 1e-12) {
                    beginGrasp(ctx, model, part, t.opposingHands);
                    t.lastOpposition = time;
                }
            } else {
                t.oppositionSince.reset();
            }
            if (!contact && time - t.lastContact > settings.touchReleaseSeconds) {
                st.state = GraspState::Free;
                t.stateSince = time;
            }
            break;
        case GraspState::Grasped:
        case GraspState::Bound: {
            if (!holdable(ctx, model)) {
                endHold(ctx, model, part, time);  // it became static while held
                break;
            }
            if (t.opposing) {
                t.lastOpposition = time;
                // a second hand that now opposes too holds the part as well
                for (Side s : kSides) {
                    const int i = sideIndex(s);
                    if (t.opposingHands[i] && !st.heldBy[i]) addHolder(ctx, model, part, s);
                }
            }
            double speed = 0.0;
            for (Side s : kSides) {
                const int i = sideIndex(s);
                if (!st.heldBy[i]) continue;
                if (!ctx.hands.hand(s).active) {
                    st.heldBy[i] = false;  // that hand is gone (beyond the tracking hold)
                    continue;
                }
                if (ctx.effectors.opened(s, part.hold.gripAtGrasp[i])) {
                    st.heldBy[i] = false;  // that hand opened
                    continue;
                }
                speed = std::max(speed, ctx.effectors.speed(s));
            }
            if (!st.heldBy[0] && !st.heldBy[1]) {
                endHold(ctx, model, part, time);
                break;
            }
            if (time - t.lastOpposition > settings.releaseAfterSeconds) {
                endHold(ctx, model, part, time);
                break;
            }
            if (st.state == GraspState::Grasped && speed > settings.bindSpeed) {
                st.state = GraspState::Bound;
            } else if (st.state == GraspState::Bound && speed < settings.unbindSpeed) {
                st.state = GraspState::Grasped;
            }
            break;
        }
    }
}

}  // namespace handson
