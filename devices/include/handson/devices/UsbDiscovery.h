#pragma once
// USB discovery through libusb: what is attached, which of it is a hand tracker HandsOn knows
// (Leap Motion, Ultraleap, HTC Vive and Vive Pro headsets, Lighthouse receivers, Valve and Vive
// dongles, Vive trackers and wands), and which source to use. Where libusb cannot reach USB (a
// container, no permission) the scan says so and is otherwise empty: nothing fails.

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace handson {

struct UsbDeviceInfo {
    std::uint16_t vendorId = 0;
    std::uint16_t productId = 0;
    int bus = 0;
    int address = 0;
    std::string manufacturer;  ///< from the string descriptors, when the device could be opened
    std::string product;
};

struct RecognisedTracker {
    UsbDeviceInfo device;
    std::string name;    ///< e.g. "Leap Motion Controller", "HTC Vive Lighthouse receiver"
    std::string source;  ///< the source it goes with: "leap" or "openxr"
};

/// The tracker this descriptor belongs to, if HandsOn knows it.
std::optional<RecognisedTracker> recogniseTracker(const UsbDeviceInfo& device);

/// "leap" when a Leap Motion or Ultraleap device is attached, else "openxr" when a Vive part is,
/// else "desktop" (the mouse-and-keyboard hand).
std::string suggestSource(const std::vector<RecognisedTracker>& trackers);

/// "vvvv:pppp" in lower-case hexadecimal.
std::string usbId(std::uint16_t vendor, std::uint16_t product);

struct UsbScan {
    bool available = false;
    std::string unavailableReason;  ///< why USB could not be read, when not available
    std::vector<UsbDeviceInfo> devices;
    std::vector<RecognisedTracker> trackers;
    std::string suggestedSource = "desktop";
};

/// The trackers among `devices`, and the suggestion.
UsbScan classify(std::vector<UsbDeviceInfo> devices);

/// One look at the bus.
UsbScan scanUsb();

/// Watches the bus in a thread of its own and reports every change (and the first scan) to a
/// callback, from that thread. Uses libusb's hot-plug events where the platform has them, and
/// polls every `pollSeconds` where it does not. When USB cannot be read, the callback hears so
/// once, and the watcher stops.
class UsbWatcher {
  public:
    using Callback = std::function<void(const UsbScan&)>;
    explicit UsbWatcher(Callback callback, double pollSeconds = 2.0);
    ~UsbWatcher();
    UsbWatcher(const UsbWatcher&) = delete;
    UsbWatcher& operator=(const UsbWatcher&) = delete;
    bool usesHotplug() const { return hotplug_; }

  private:
    void run();
    Callback callback_;
    double pollSeconds_;
    std::atomic<bool> stop_{false};
    std::atomic<bool> hotplug_{false};
    std::thread thread_;
};

}  // namespace handson
