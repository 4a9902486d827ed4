#pragma once
// OpenXR as a Tracker: hand tracking through XR_EXT_hand_tracking (26 joints per hand, mapped by
// core's mapOpenXrHand) and the Vive controllers' grip pose, trigger and grip button through
// OpenXR actions (for the controller interaction method), using the system's OpenXR loader.
//
// On a machine without an OpenXR runtime, or with a runtime but no headset, start() leaves the
// tracker in the Error state with a message that names what is missing; nothing crashes.
// The session runs headless (XR_MND_headless): runtimes that insist on a graphics binding are
// reported as such (the GUI's OpenXR rendering is not part of this source).
//
// Frame timing: the predicted display time of xrWaitFrame when it advances; when it is 0 or
// stands still (headless sessions), the current time through XR_KHR_convert_timespec_time, the
// loop paced at OpenXrOptions::rateHz. A runtime that refuses xrBeginFrame in a headless
// session is no error: the frame calls are left out from then on. The loop never spins.
// Controllers: suggested bindings for the Vive wand, the Index controller, the Touch
// controller and the simple controller; the runtime picks what it has.

#include <handson/devices/Tracker.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <thread>

namespace handson {

struct OpenXrOptions {
    /// stage space to the world: a technician standing at the bench, the stage's floor 0.9 m
    /// under the bench top and the bench's centre 0.45 m ahead (-z) of the stage's origin
    MountTransform mount = MountTransform::openXr(Transform(Eigen::Translation3d(0.0, -0.9, 0.45)));
    double holdSeconds = kDropoutHoldSeconds;  ///< short-dropout hold
    bool handTracking = true;                  ///< locate hand joints (when the runtime offers it)
    bool controllers = true;                   ///< read the controllers' pose, trigger and grip
    /// Hz; the loop's pace when the runtime gives none (a headless session's xrWaitFrame may
    /// return at once with a predicted time of 0); a runtime that paces is followed up to
    /// kMaxRateHz
    double rateHz = 90.0;
    static constexpr double kMaxRateHz = 500.0;
};

class OpenXrTracker : public TrackerBase {
  public:
    explicit OpenXrTracker(OpenXrOptions options = {});
    ~OpenXrTracker() override;
    OpenXrTracker(const OpenXrTracker&) = delete;
    OpenXrTracker& operator=(const OpenXrTracker&) = delete;

    std::string kind() const override { return "openxr"; }
    void start() override;
    void stop() override;
    RecordingHeader recordingHeader() const override;
    ControllerFrame latestControllers() const override;

    /// Whether an OpenXR runtime answers at all, and if not why (for `handson-cli devices`).
    static std::string runtimeAvailability(bool* available);

  private:
    struct Session;
    void run();
    static void endFrame(Session& s, std::int64_t displayTime);
    void noteChanges(Session& s, const HandFrame& frame);
    /// s; hands and wands repeated bit for bit this long: the source stopped (hands lost)
    static constexpr double kFrozenSeconds = 1.0;
    static void pace(std::chrono::steady_clock::time_point since, double rateHz);
    OpenXrOptions options_;
    std::unique_ptr<Session> session_;
    std::atomic<bool> stop_{false};
    std::thread thread_;
    mutable std::mutex controllerMutex_;
    ControllerFrame controllers_;
};

}  // namespace handson
