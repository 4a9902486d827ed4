#pragma once
// The short-dropout hold, the one rule for a hand the tracker loses for a moment: for up to
// kDropoutHoldSeconds (HandSettings::handLostHoldSeconds) it keeps its last pose, so a held part
// is not dropped; after that it is gone. The simulation holds the pose it interpolates toward
// (HandSimulator); a tracker holds the hands it shows (DropoutHold, for latest()). Both ask
// withinDropoutHold().

#include <handson/core/HandFrame.h>

#include <array>
#include <optional>

namespace handson {

/// s; the default hold (HandSettings::handLostHoldSeconds, the trackers' holdSeconds).
constexpr double kDropoutHoldSeconds = 0.2;

/// Whether a hand last seen `missingFor` seconds ago is still held.
inline bool withinDropoutHold(double missingFor, double holdSeconds) {
    return missingFor <= holdSeconds;
}

/// Keeps a hand that vanished from the frames within the hold (tracker time).
class DropoutHold {
  public:
    explicit DropoutHold(double holdSeconds = kDropoutHoldSeconds) : hold_(holdSeconds) {}
    /// `frame` with every missing hand that was seen within the hold time filled in.
    HandFrame apply(const HandFrame& frame);
    /// The latest held frame as of tracker time `now` (frames may have stopped coming).
    std::optional<HandFrame> at(double now) const;
    void reset();
    double holdSeconds() const { return hold_; }

  private:
    double hold_;
    std::optional<HandFrame> last_;
    std::array<std::optional<TrackedHand>, 2> lastHand_{};
    std::array<double, 2> lastSeen_{};
};

}  // namespace handson
