#include <handson/devices/UsbDiscovery.h>

#include <libusb.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <tuple>

namespace handson {
namespace {

struct KnownDevice {
    std::uint16_t vendor;
    std::optional<std::uint16_t> product;  ///< empty: every product of the vendor
    const char* name;
    const char* source;
};

constexpr std::uint16_t kLeapVendor = 0xf182;
constexpr std::uint16_t kUltraleapVendor = 0x2936;
constexpr std::uint16_t kHtcVendor = 0x0bb4;
constexpr std::uint16_t kValveVendor = 0x28de;

const std::array<KnownDevice, 11> kKnown = {{
    {kLeapVendor, 0x0003, "Leap Motion Controller", "leap"},
    {kUltraleapVendor, std::nullopt, "Ultraleap hand tracking camera", "leap"},
    {kHtcVendor, 0x2c87, "HTC Vive headset", "openxr"},
    {kValveVendor, 0x2000, "HTC Vive Lighthouse receiver", "openxr"},
    {kHtcVendor, 0x0309, "HTC Vive Pro headset", "openxr"},
    {kHtcVendor, 0x030e, "HTC Vive Pro headset", "openxr"},
    {kValveVendor, 0x2300, "HTC Vive Pro Lighthouse receiver", "openxr"},
    {kValveVendor, 0x2101, "Valve/Vive wireless dongle", "openxr"},
    {kValveVendor, 0x2102, "Valve/Vive wireless dongle", "openxr"},
    {kValveVendor, 0x2012, "Vive controller (wand)", "openxr"},
    {kValveVendor, 0x2022, "Vive tracker", "openxr"},
}};

std::string libusbError(int code) {
    return std::string(libusb_error_name(code)) + " (" +
           libusb_strerror(static_cast<libusb_error>(code)) + ")";
}

std::string descriptorString(libusb_device_handle* handle, std::uint8_t index) {
    if (index == 0) return "";
    unsigned char text[256] = {};
    const int n = libusb_get_string_descriptor_ascii(handle, index, text, sizeof text);
    return n > 0 ? std::string(reinterpret_cast<const char*>(text), static_cast<std::size_t>(n))
                 : std::string();
}

// The devices on the bus, or why they cannot be listed.
UsbScan scanWith(libusb_context* ctx) {
    libusb_device** list = nullptr;
    const ssize_t count = libusb_get_device_list(ctx, &list);
    if (count < 0) {
        UsbScan scan;
        scan.unavailableReason = "cannot list USB devices: " + libusbError(static_cast<int>(count));
        return scan;
    }
    std::vector<UsbDeviceInfo> devices;
    for (ssize_t i = 0; i < count; ++i) {
        libusb_device* d = list[i];
        libusb_device_descriptor desc{};
        if (libusb_get_device_descriptor(d, &desc) != 0) continue;
        UsbDeviceInfo info;
        info.vendorId = desc.idVendor;
        info.productId = desc.idProduct;
        info.bus = libusb_get_bus_number(d);
        info.address = libusb_get_device_address(d);
        // names only from devices we may open, and only for the trackers (opening is slow)
        if (recogniseTracker(info)) {
            libusb_device_handle* handle = nullptr;
            if (libusb_open(d, &handle) == 0) {
                info.manufacturer = descriptorString(handle, desc.iManufacturer);
                info.product = descriptorString(handle, desc.iProduct);
                libusb_close(handle);
            }
        }
        devices.push_back(std::move(info));
    }
    libusb_free_device_list(list, 1);
    UsbScan scan = classify(std::move(devices));
    scan.available = true;
    return scan;
}

// libusb started, or why not. In a container without /dev/bus/usb it either fails to start or
// lists nothing; both are "unavailable".
struct Context {
    libusb_context* ctx = nullptr;
    std::string error;
    Context() {
        const int r = libusb_init(&ctx);
        if (r != 0) {
            ctx = nullptr;
            error = "USB unavailable: libusb cannot start: " + libusbError(r);
        } else if (!std::filesystem::exists("/dev/bus/usb") &&
                   !std::filesystem::exists("/sys/bus/usb/devices")) {
            error =
                "USB unavailable: no /dev/bus/usb or /sys/bus/usb (a container, or USB not "
                "passed through); trackers cannot be discovered, sources still work";
        }
    }
    ~Context() {
        if (ctx) libusb_exit(ctx);
    }
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;
};

bool sameDevices(const UsbScan& a, const UsbScan& b) {
    auto key = [](const UsbDeviceInfo& d) {
        return std::make_tuple(d.bus, d.address, d.vendorId, d.productId);
    };
    if (a.available != b.available || a.devices.size() != b.devices.size()) return false;
    for (std::size_t i = 0; i < a.devices.size(); ++i) {
        if (key(a.devices[i]) != key(b.devices[i])) return false;
    }
    return true;
}

int hotplugEvent(libusb_context*, libusb_device*, libusb_hotplug_event, void* changed) {
    static_cast<std::atomic<bool>*>(changed)->store(true);
    return 0;  // stay registered
}

}  // namespace

std::string usbId(std::uint16_t vendor, std::uint16_t product) {
    char text[16];
    std::snprintf(text, sizeof text, "%04x:%04x", vendor, product);
    return text;
}

std::optional<RecognisedTracker> recogniseTracker(const UsbDeviceInfo& device) {
    for (const KnownDevice& k : kKnown) {
        if (k.vendor == device.vendorId && (!k.product || *k.product == device.productId)) {
            return RecognisedTracker{device, k.name, k.source};
        }
    }
    return std::nullopt;
}

std::string suggestSource(const std::vector<RecognisedTracker>& trackers) {
    const auto has = [&](const char* source) {
        return std::any_of(trackers.begin(), trackers.end(),
                           [&](const RecognisedTracker& t) { return t.source == source; });
    };
    if (has("leap")) return "leap";
    if (has("openxr")) return "openxr";
    return "desktop";
}

UsbScan classify(std::vector<UsbDeviceInfo> devices) {
    std::sort(devices.begin(), devices.end(), [](const UsbDeviceInfo& a, const UsbDeviceInfo& b) {
        return std::tie(a.bus, a.address) < std::tie(b.bus, b.address);
    });
    UsbScan scan;
    scan.available = true;
    for (const UsbDeviceInfo& d : devices) {
        if (auto t = recogniseTracker(d)) scan.trackers.push_back(std::move(*t));
    }
    scan.devices = std::move(devices);
    scan.suggestedSource = suggestSource(scan.trackers);
    return scan;
}

UsbScan scanUsb() {
    Context c;
    if (!c.error.empty()) {
        UsbScan scan;
        scan.unavailableReason = c.error;
        return scan;
    }
    return scanWith(c.ctx);
}

UsbWatcher::UsbWatcher(Callback callback, double pollSeconds)
    : callback_(std::move(callback)), pollSeconds_(pollSeconds) {
    thread_ = std::thread([this] { run(); });
}

UsbWatcher::~UsbWatcher() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
}

void UsbWatcher::run() {
    Context c;
    if (!c.error.empty()) {
        UsbScan scan;
        scan.unavailableReason = c.error;
        callback_(scan);  // said once; nothing more to watch
        return;
    }
    UsbScan last = scanWith(c.ctx);
    callback_(last);
    std::atomic<bool> changed{false};
    libusb_hotplug_callback_handle handle = 0;
    if (libusb_has_capability(LIBUSB_CAP_HAS_HOTPLUG) &&
        libusb_hotplug_register_callback(
            c.ctx,
            static_cast<libusb_hotplug_event>(LIBUSB_HOTPLUG_EVENT_DEVICE_ARRIVED |
                                              LIBUSB_HOTPLUG_EVENT_DEVICE_LEFT),
            LIBUSB_HOTPLUG_NO_FLAGS, LIBUSB_HOTPLUG_MATCH_ANY, LIBUSB_HOTPLUG_MATCH_ANY,
            LIBUSB_HOTPLUG_MATCH_ANY, hotplugEvent, &changed, &handle) == LIBUSB_SUCCESS) {
        hotplug_ = true;
    }
    auto lastPoll = std::chrono::steady_clock::now();
    while (!stop_) {
        if (hotplug_) {
            timeval tv{0, 200000};
            libusb_handle_events_timeout_completed(c.ctx, &tv, nullptr);
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            const auto now = std::chrono::steady_clock::now();
            if (std::chrono::duration<double>(now - lastPoll).count() >= pollSeconds_) {
                lastPoll = now;
                changed = true;
            }
        }
        if (changed.exchange(false)) {
            UsbScan scan = scanWith(c.ctx);
            if (!sameDevices(scan, last)) {
                last = scan;
                callback_(scan);
            }
        }
    }
    if (hotplug_) libusb_hotplug_deregister_callback(c.ctx, handle);
}

}  // namespace handson
