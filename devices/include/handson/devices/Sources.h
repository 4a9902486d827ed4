#pragma once
// Choosing a hand source by name: what the GUI's input panel and the command line select.

#include <handson/devices/Tracker.h>

#include <memory>
#include <string>
#include <vector>

namespace handson {

struct SourceChoice {
    std::string kind = "desktop";                     ///< "leap", "openxr", "desktop" or "playback"
    std::string url = "ws://127.0.0.1:6437/v6.json";  ///< leap: the service
    std::string mount = "desk";                       ///< leap: "desk" or "headset"
    std::string recording;                            ///< playback: the file
};

/// The names makeTracker() knows, in the order a menu lists them.
const std::vector<std::string>& sourceKinds();

/// A tracker for `choice`, not started. Throws std::invalid_argument for an unknown kind or
/// mount, RecordingError for a recording that cannot be played. The Leap tracker needs a
/// QCoreApplication in the process.
std::unique_ptr<Tracker> makeTracker(const SourceChoice& choice);

}  // namespace handson
