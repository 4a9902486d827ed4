#include <handson/core/Hold.h>
#include <handson/core/Measures.h>
#include <handson/core/StepContext.h>

#include <algorithm>
#include <cmath>

namespace handson {

namespace {

constexpr double kDropWindow = 0.5;    // s after leaving the hand in which a fall is a drop
constexpr double kFallingSpeed = 0.3;  // m/s downward: falling, not set down
// s: a part that two digits merely knock along with the hand (an approach bumping a light
// handle) was not carried, and it falls from nothing held; carried this long, or held, it was
constexpr double kLeastCarry = 0.2;

// A held part drifts from where its holders took it: the slip, after the step, when the part
// and the hand are at the same instant.
void measureSlip(StepContext& ctx, const PartModel& model, const PartState& part) {
    if (!isHeld(part.status.state)) return;
    const Pose current = ctx.physics.pose(model.id);
    for (Side s : kSides) {
        const int i = sideIndex(s);
        if (!part.status.heldBy[i]) continue;
        const Pose relative = compose(inverse(holdAnchor(ctx, part, s)), current);
        ctx.metrics.maxSlip =
            std::max(ctx.metrics.maxSlip, (relative.position - part.hold.slipReference[i]).norm());
    }
}

}  // namespace

void measurePart(StepContext& ctx, const PartModel& model, PartState& part, double time) {
    measureSlip(ctx, model, part);
    const PartStatus& st = part.status;
    PartWatch& w = part.watch;
    const Effectors& effectors = ctx.effectors;
    // carried: bound or grasped, or gripped by two fingers (or a finger and the palm) of one
    // hand and moving with it
    int gripping = -1;
    const Vec3 partVelocity = st.contacts > 0 ? ctx.physics.linearVelocity(model.id) : Vec3::Zero();
    for (int s = 0; s < 2 && st.contacts > 0; ++s) {
        std::array<bool, kFingerCount + 1> fingers{};
        for (int b = 0; b < kBoneCount; ++b) {
            if (part.contacts.bones[s][b].weight > 0.0) fingers[boneFinger(b) + 1] = true;
        }
        // and moving with the hand (two fingers brushing a resting part hold nothing)
        const bool moving =
            partVelocity.norm() > 0.05 &&
            (partVelocity - ctx.hands.hand(kSides[static_cast<std::size_t>(s)]).palmVelocity)
                    .norm() < 0.15;
        if (moving && std::count(fingers.begin(), fingers.end(), true) >= 2) gripping = s;
    }
    if (st.heldBy[0]) gripping = 0;
    if (st.heldBy[1]) gripping = 1;
    if (w.leftClosedHand) {
        // it left a closed hand: a drop if it falls (not if it was set down and the hand slid
        // away, or two palms let go of it on the bench)
        if (gripping >= 0 || time - *w.leftClosedHand > kDropWindow) {
            w.leftClosedHand.reset();
        } else if (ctx.physics.linearVelocity(model.id).y() < -kFallingSpeed) {
            ++ctx.metrics.drops;
            w.leftClosedHand.reset();
        }
    }
    if (gripping >= 0) {
        const Grip now = effectors.grip(kSides[static_cast<std::size_t>(gripping)]);
        if (!w.carried || w.carrierSide != gripping) {
            w.carried = true;
            w.carrierSide = gripping;
            w.carrierGrip = now;
            w.carriedSince = time;
            w.carriedHeld = false;
        }
        w.carriedHeld = w.carriedHeld || st.heldBy[0] || st.heldBy[1];
        // remember the grip at its tightest while carrying
        w.carrierGrip.aperture = std::min(w.carrierGrip.aperture, now.aperture);
        w.carrierGrip.grab = std::max(w.carrierGrip.grab, now.grab);
        w.carrierGrip.trigger = std::max(w.carrierGrip.trigger, now.trigger);
        w.lastCarried = time;
    } else if (w.carried && time - w.lastCarried > 0.1) {
        w.carried = false;
        // the part left a hand that stays as closed as it was: an accidental drop, if it falls
        // (if it was carried: held, or moving with the hand for a while)
        const bool wasCarried = w.carriedHeld || w.lastCarried - w.carriedSince >= kLeastCarry;
        if (wasCarried &&
            !effectors.opened(kSides[static_cast<std::size_t>(w.carrierSide)], w.carrierGrip))
            w.leftClosedHand = time;
    }

    const bool inContact = st.contacts > 0 || st.heldBy[0] || st.heldBy[1];
    if (inContact) {
        double speed = 0.0;
        for (Side s : kSides) {
            if (part.contacts.bySide[sideIndex(s)] > 0 || st.heldBy[sideIndex(s)]) {
                speed = std::max(speed, effectors.speed(s));
            }
        }
        if (!w.wasInContact) w.handSpeedInContact = 0.0;
        w.handSpeedInContact = std::max(w.handSpeedInContact, speed);
        w.wasInContact = true;
        w.contactEnded = time;
        w.flingCounted = false;
    } else if (w.wasInContact) {
        if (time - w.contactEnded <= 0.15) {
            // falling is not flying off: count what goes sideways or up
            const Vec3 v = ctx.physics.linearVelocity(model.id);
            const double s =
                std::sqrt(v.x() * v.x() + v.z() * v.z() + std::pow(std::max(v.y(), 0.0), 2));
            const double excess = s - w.handSpeedInContact;
            ctx.metrics.maxExcessSpeed = std::max(ctx.metrics.maxExcessSpeed, excess);
            if (excess > ctx.settings.flingMargin && !w.flingCounted) {
                ++ctx.metrics.flings;
                w.flingCounted = true;
            }
        } else {
            w.wasInContact = false;
        }
    }
}

}  // namespace handson
