#pragma once
// One interface for every live hand source: the Leap Motion service, OpenXR, the desktop hand,
// a recording played at its own speed. A tracker is started and stopped, says what state it is
// in (for the GUI), hands over every frame it received (for the simulation and the recorder),
// and the latest hands with the short-dropout hold applied (for display).
//
// Thread safety: status(), takeFrames(), latest() and latestControllers() may be called from
// any thread. start() and stop() belong to the thread that created the tracker (for the Leap
// tracker, the thread whose Qt event loop runs its socket).

#include <handson/core/ControllerFrame.h>
#include <handson/core/DropoutHold.h>
#include <handson/core/HandFrame.h>
#include <handson/core/TimestampGuard.h>
#include <handson/devices/Recording.h>

#include <chrono>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace handson {

enum class TrackerState {
    Stopped,       ///< not started, or stopped
    Connecting,    ///< opening the connection to the service or runtime
    Searching,     ///< connected, waiting for a device or for its first frame
    Streaming,     ///< frames with hands are arriving
    HandsLost,     ///< frames arrive (or the device is there) but no hand for a while
    Disconnected,  ///< the service went away; reconnecting with backoff
    Error,         ///< cannot work; `detail` says why (nothing is retried)
};
std::string_view trackerStateName(TrackerState s);

struct TrackerStatus {
    TrackerState state = TrackerState::Stopped;
    std::string detail;       ///< why, in words: the error, the device, the next retry
    std::string device;       ///< what is streaming, e.g. "Leap Motion service 2.0.0+15368"
    double frameRate = 0.0;   ///< Hz, measured over the last second of frames
    double confidence = 0.0;  ///< mean tracking confidence of the hands in the latest frame
    long framesReceived = 0;  ///< frames accepted and queued
    long messagesRejected = 0;
    std::map<std::string, long> rejectedByReason;  ///< messages and hands skipped, by reason
    int reconnects = 0;                            ///< connections re-established
    int gaps = 0;  ///< pauses in the stream (longer than TimestampSettings::maxFrameGap)
};

class Tracker {
  public:
    virtual ~Tracker() = default;
    /// "leap", "openxr", "desktop", "playback".
    virtual std::string kind() const = 0;
    virtual void start() = 0;
    virtual void stop() = 0;
    virtual TrackerStatus status() const = 0;
    /// Every frame received since the last call, oldest first (timestamps increase).
    virtual std::vector<HandFrame> takeFrames() = 0;
    /// The latest hands; a hand that vanished less than the hold time ago keeps its last pose,
    /// after that it is absent. Nothing before the first frame.
    virtual std::optional<HandFrame> latest() const = 0;
    /// Controller poses and buttons (OpenXR wands); empty for hand-only trackers.
    virtual ControllerFrame latestControllers() const { return {}; }
    /// What a recording of this tracker says about itself in its header.
    virtual RecordingHeader recordingHeader() const = 0;
};

/// What every tracker shares: the frame queue, the hold, state and statistics, a mutex.
/// Subclasses call deliver(), reject() and setState().
class TrackerBase : public Tracker {
  public:
    /// Seconds on a monotonic clock; replaceable for tests.
    using Clock = std::function<double()>;
    static double steadySeconds();

    explicit TrackerBase(double holdSeconds = kDropoutHoldSeconds, Clock clock = steadySeconds);
    TrackerStatus status() const override;
    std::vector<HandFrame> takeFrames() override;
    std::optional<HandFrame> latest() const override;

    /// At most this many frames wait for takeFrames(); older ones are dropped and counted.
    static constexpr std::size_t kMaxQueuedFrames = 4096;

  protected:
    /// Queues a frame (tracker time in its timestamp) through a TimestampGuard on the wall
    /// clock: a frame not newer than the previous is rejected as "out_of_order", one whose time
    /// jumps implausibly as "timestamp_jump" (the stream re-anchors after a few consistent
    /// frames; a jump that matches the wall time is a pause, counted in `gaps`). Returns whether
    /// it was accepted.
    bool deliver(const HandFrame& frame);
    void reject(const std::string& reason);
    void setState(TrackerState state, const std::string& detail = "");
    void setDevice(const std::string& device);
    void countReconnect();
    /// Forgets the previous frame's time (a new stream whose clock starts again).
    void resetTimeline();
    /// The next frame may lie any time ahead (a forward seek): it is taken as a pause.
    void expectTimeJump();
    /// Frames arrive but carry nothing new (`reason`; "" when they move again): while set, a
    /// streaming tracker reports HandsLost with that reason.
    void setStale(const std::string& reason);
    double now() const { return clock_(); }
    /// Tracker time of the last accepted frame (0 before any).
    double lastFrameTime() const;
    /// Tracker time now: the last frame's time plus the wall time since it came (0 before any).
    double trackerTimeNow() const;

  private:
    std::optional<double> trackerTimeNowLocked() const;  ///< mutex_ held
    mutable std::mutex mutex_;
    Clock clock_;
    DropoutHold hold_;
    TrackerStatus status_;
    std::deque<HandFrame> queue_;
    TimestampGuard time_;  ///< the stream's timeline; its last() is the last accepted frame's time
    double lastFrameWall_ = 0.0;           ///< clock time of the latest accepted frame
    double lastHandWall_ = 0.0;            ///< clock time of the latest frame with a hand
    std::deque<double> recentFrameTimes_;  ///< tracker times of the last second's frames
    std::string stale_;                    ///< see setStale()
};

}  // namespace handson
