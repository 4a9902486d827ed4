#pragma once
// Why a tracker frame, or one hand in it, was not used. Every reader and validator reports
// these, and counts them by reason; nothing bad is ever passed on to the simulation.

#include <array>
#include <string_view>

namespace handson {

enum class RejectReason {
    MalformedJson,           ///< the line or message is not valid JSON
    NotAFrame,               ///< valid JSON but not a tracker frame (no hands, no timestamp ...)
    NoHands,                 ///< a frame without any hand
    UnknownHandType,         ///< a hand neither left nor right
    DuplicateHand,           ///< a second hand of the same side (the more confident one is kept)
    NoFingers,               ///< a hand without any finger
    MissingFingers,          ///< a hand with some of its five fingers missing
    MissingJoints,           ///< a palm or finger without the positions a skeleton needs
    NonFiniteValue,          ///< NaN, infinite, null or "undefined" where a number belongs
    ZeroDirection,           ///< a zero-length or degenerate direction or palm normal
    ImplausibleBoneLength,   ///< a phalanx shorter or longer than any real hand's
    PalmJump,                ///< the palm moved farther since the last frame than a hand can
    TimestampNotIncreasing,  ///< a frame older than, or as old as, the one before it
    TimestampJump,           ///< a time implausibly far from the stream's, or beyond any clock
    PositionOutOfRange,      ///< a joint farther from the scene than any tracked hand can be
};
constexpr int kRejectReasonCount = 15;

constexpr std::string_view reasonName(RejectReason r) {
    constexpr std::array<std::string_view, kRejectReasonCount> names = {"malformed_json",
                                                                        "not_a_frame",
                                                                        "no_hands",
                                                                        "unknown_hand_type",
                                                                        "duplicate_hand",
                                                                        "no_fingers",
                                                                        "missing_fingers",
                                                                        "missing_joints",
                                                                        "non_finite_value",
                                                                        "zero_direction",
                                                                        "implausible_bone_length",
                                                                        "palm_jump",
                                                                        "timestamp_not_increasing",
                                                                        "timestamp_jump",
                                                                        "position_out_of_range"};
    return names[static_cast<std::size_t>(r)];
}

/// Counts per reason.
struct RejectionCounts {
    std::array<long, kRejectReasonCount> counts{};
    void add(RejectReason r) { ++counts[static_cast<std::size_t>(r)]; }
    long operator[](RejectReason r) const { return counts[static_cast<std::size_t>(r)]; }
    long total() const {
        long t = 0;
        for (long c : counts)
            t += c;
        return t;
    }
};

}  // namespace handson
