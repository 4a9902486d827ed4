#pragma once
// The Leap Motion tracking service's WebSocket (protocol v6, ws://127.0.0.1:6437/v6.json) as a
// Tracker. Reads what real services send (the newer bridge's greeting and quirks, "undefined",
// NaN, truncated JSON, unknown keys, binary messages, frames out of order): a bad message is
// counted by reason and skipped. When the service goes away it reconnects with backoff and
// resumes; frame times continue across reconnections.
//
// Needs a QCoreApplication (or QApplication) and runs in the event loop of the thread that
// created it. Qt stays out of this header.

#include <handson/devices/Tracker.h>

#include <memory>

namespace handson {

struct LeapServiceOptions {
    std::string url = "ws://127.0.0.1:6437/v6.json";
    MountTransform mount = MountTransform::leapOnDesk();
    std::string mountName = "leap-on-desk";    ///< for the recording header
    double holdSeconds = kDropoutHoldSeconds;  ///< short-dropout hold
    double firstRetrySeconds = 0.25;           ///< reconnect backoff: first wait ...
    double maxRetrySeconds = 5.0;              ///< ... doubling up to this
    /// Ask for frames while the window is in the background; optimizeHMD when on a headset.
    bool background = true;
    bool optimizeHmd = false;
};

class LeapServiceTracker : public TrackerBase {
  public:
    explicit LeapServiceTracker(LeapServiceOptions options = {},
                                Clock clock = TrackerBase::steadySeconds);
    ~LeapServiceTracker() override;
    LeapServiceTracker(const LeapServiceTracker&) = delete;
    LeapServiceTracker& operator=(const LeapServiceTracker&) = delete;

    std::string kind() const override { return "leap"; }
    void start() override;
    void stop() override;
    RecordingHeader recordingHeader() const override;
    const LeapServiceOptions& options() const { return options_; }

  private:
    struct Impl;
    friend struct Impl;
    LeapServiceOptions options_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace handson
