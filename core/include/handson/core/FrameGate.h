#pragma once
// Checks mapped HandFrames before they reach the simulation: finite values, plausible bones and
// positions, a sane timeline (TimestampGuard: no jumps, no frames out of order), no palm
// teleporting between frames. Bad hands are removed with a
// reason; a hand that keeps "jumping" for longer than reacquireAfterSeconds is re-acquired
// where it now is (the tracker lost and found it), so one bad frame cannot lock a hand out.

#include <handson/core/FrameRejection.h>
#include <handson/core/HandFrame.h>
#include <handson/core/HandSettings.h>

#include <array>
#include <optional>
#include <vector>

namespace handson {

/// The first problem of a single hand taken alone (finite values, bone lengths), if any.
std::optional<RejectReason> checkHand(const TrackedHand& hand, const HandSettings& settings);

class FrameGate {
  public:
    explicit FrameGate(const HandSettings& settings = {}) : settings_(settings) {}

    /// Removes the hands of `frame` that must not be used and returns why, one entry each. A
    /// frame whose time cannot be used (not increasing, a jump, not finite) loses both hands and
    /// gives its reason once per hand, or once when it has none; timeUsable() is then false and
    /// the frame must not advance the simulation. After a re-anchor the frame's timestamp is
    /// replaced by the time to use (see TimestampGuard).
    /// `nextTimestamp`, when the caller has read ahead (a file), lets a pause be told from a
    /// garbage time at once (see TimestampGuard::check).
    std::vector<RejectReason> admit(HandFrame& frame,
                                    std::optional<double> nextTimestamp = std::nullopt);
    /// Whether the last admitted frame's time may advance the simulation.
    bool timeUsable() const { return timeUsable_; }

    void reset();

  private:
    struct LastAccepted {
        Vec3 palm = Vec3::Zero();
        double time = 0.0;
    };
    HandSettings settings_;
    TimestampGuard time_{settings_.timing};
    bool timeUsable_ = false;
    std::array<std::optional<LastAccepted>, 2> last_{};
};

}  // namespace handson
