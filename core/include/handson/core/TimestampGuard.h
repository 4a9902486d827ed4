#pragma once
// Keeps one stream's timeline sane whatever timestamps arrive. A frame older than the last one
// is out of order; a frame whose time jumps implausibly far (ahead or back, relative to the
// recent cadence) is rejected on its own, so one bad number costs one frame; when the stream
// then goes on consistently from the new time for a few frames (the tracker restarted its
// clock, or really paused), the timeline re-anchors there. Times out of any clock's range are
// refused outright. Accepted times always increase; after a re-anchor they continue the old
// timeline after a marked gap (see TimestampSettings::maxFrameGap) when the new clock lies
// behind it, and keep their real value when it lies ahead.
//
// With a wall clock (live trackers), a jump that matches the wall time that passed is a real
// pause and is accepted at once.

#include <array>
#include <cstddef>
#include <optional>

namespace handson {

struct TimestampSettings {
    /// s; no tracker clock reads more than this (317 years); beyond it a time is garbage
    double maxMagnitude = 1e10;
    /// s; frames farther apart than this are a pause: the hands restart, the gap is not simulated
    /// (sources down to 1 Hz, with jitter, stay below it)
    double maxFrameGap = 2.0;
    /// a step beyond this many times the recent median frame interval (and beyond maxFrameGap)
    /// is a jump
    double cadenceFactor = 20.0;
    /// consistent frames on a new timeline after which the stream re-anchors there
    int reanchorFrames = 3;
    /// s; a live jump within this of the wall time that passed is a real pause
    double wallTolerance = 0.25;
};

enum class TimeVerdict {
    Accepted,    ///< in order, plausible
    AfterGap,    ///< accepted after a pause or a re-anchor: hands restart where they are
    OutOfOrder,  ///< not newer than the last accepted frame
    Jump,        ///< implausibly far from the stream's time, or out of any clock's range
    NonFinite,   ///< NaN or infinite
};

class TimestampGuard {
  public:
    explicit TimestampGuard(const TimestampSettings& settings = {}) : settings_(settings) {}

    /// Judges `time` (s, the stream's clock). On Accepted or AfterGap, `time` is replaced by the
    /// time to use (it differs from the input only after a re-anchor onto an earlier clock).
    /// `wall` (s, a monotonic clock) is given by live sources; `next` (the following frame's
    /// time) by files read ahead: a jump the next frame goes on from is a pause, kept at once.
    TimeVerdict check(double& time, std::optional<double> wall = std::nullopt,
                      std::optional<double> next = std::nullopt);
    /// The next frame may lie any time ahead (playback was sought forward): it is a pause.
    void expectJump() { jumpExpected_ = true; }

    void reset();
    /// The last accepted (output) time, if any.
    std::optional<double> last() const { return last_; }
    const TimestampSettings& settings() const { return settings_; }

  private:
    double jumpLimit() const;
    void accept(double out, std::optional<double> wall);

    TimestampSettings settings_;
    std::optional<double> last_;  ///< output time of the last accepted frame
    std::optional<double> lastWall_;
    double offset_ = 0.0;                ///< output = input + offset (non-zero after a re-anchor)
    std::array<double, 8> intervals_{};  ///< recent accepted frame intervals (s)
    std::size_t intervalCount_ = 0;
    // a new timeline that might be the stream's from now on
    std::optional<double> candidateRaw_;
    int candidateFrames_ = 0;
    bool jumpExpected_ = false;
};

}  // namespace handson
