#include <handson/core/FrameGate.h>

namespace handson {

std::optional<RejectReason> checkHand(const TrackedHand& hand, const HandSettings& settings) {
    const Quat& q = hand.palm.rotation;
    if (!allFinite(hand.palm.position) || !allFinite(hand.wrist) || !std::isfinite(q.w()) ||
        !allFinite(q.vec()) || !std::isfinite(hand.grabStrength) ||
        !std::isfinite(hand.pinchStrength) || !std::isfinite(hand.confidence)) {
        return RejectReason::NonFiniteValue;
    }
    if (std::abs(q.norm() - 1.0) > 1e-6) return RejectReason::ZeroDirection;
    for (const FingerJoints& f : hand.fingers) {
        for (const Vec3& j : f.joints) {
            if (!allFinite(j)) return RejectReason::NonFiniteValue;
        }
    }
    const double far = settings.maxHandDistance;
    if (hand.palm.position.norm() > far || hand.wrist.norm() > far) {
        return RejectReason::PositionOutOfRange;
    }
    for (const FingerJoints& f : hand.fingers) {
        for (const Vec3& j : f.joints) {
            if (j.norm() > far) return RejectReason::PositionOutOfRange;
        }
    }
    for (int f = 0; f < kFingerCount; ++f) {
        for (int j = kMcp; j < kTip; ++j) {
            const double length = (hand.joint(f, j + 1) - hand.joint(f, j)).norm();
            if (length < settings.minBoneLength || length > settings.maxBoneLength) {
                return RejectReason::ImplausibleBoneLength;
            }
        }
    }
    return std::nullopt;
}

std::vector<RejectReason> FrameGate::admit(HandFrame& frame, std::optional<double> nextTimestamp) {
    std::vector<RejectReason> rejected;
    const TimeVerdict verdict = time_.check(frame.timestamp, std::nullopt, nextTimestamp);
    timeUsable_ = verdict == TimeVerdict::Accepted || verdict == TimeVerdict::AfterGap;
    if (!timeUsable_) {
        const RejectReason why = verdict == TimeVerdict::NonFinite ? RejectReason::NonFiniteValue
                                 : verdict == TimeVerdict::Jump
                                     ? RejectReason::TimestampJump
                                     : RejectReason::TimestampNotIncreasing;
        for (Side s : kSides) {
            if (frame.hand(s)) rejected.push_back(why);
            frame.hand(s).reset();
        }
        if (rejected.empty()) rejected.push_back(why);
        return rejected;
    }
    // after a pause the palms start afresh: nothing to compare their positions with
    if (verdict == TimeVerdict::AfterGap) last_ = {};
    for (Side s : kSides) {
        std::optional<TrackedHand>& hand = frame.hand(s);
        if (!hand) continue;
        if (const auto problem = checkHand(*hand, settings_)) {
            rejected.push_back(*problem);
            hand.reset();
            continue;
        }
        std::optional<LastAccepted>& last = last_[sideIndex(s)];
        if (last) {
            const double dt = frame.timestamp - last->time;
            const double moved = (hand->palm.position - last->palm).norm();
            if (dt < settings_.reacquireAfterSeconds &&
                moved > settings_.maxPalmSpeed * dt + settings_.palmJumpSlack) {
                rejected.push_back(RejectReason::PalmJump);
                hand.reset();
                continue;
            }
        }
        last = LastAccepted{hand->palm.position, frame.timestamp};
    }
    return rejected;
}

void FrameGate::reset() {
    time_.reset();
    timeUsable_ = false;
    last_ = {};
}

}  // namespace handson
