// handson-cli devices: what USB discovery found, and whether each source can be used now.

#include <handson/devices/LeapServiceTracker.h>
#include <handson/devices/OpenXrTracker.h>
#include <handson/devices/UsbDiscovery.h>

#include <QCoreApplication>
#include <QEventLoop>
#include <QTimer>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <mutex>
#include <thread>

#include "Commands.h"

namespace handson::cli {
namespace {

constexpr const char* kDevicesUsage =
    "usage: handson-cli devices [--url URL] [--json] [--watch [--seconds N]]\n"
    "\n"
    "Lists the USB devices that are hand trackers HandsOn knows (Leap Motion, Ultraleap, HTC Vive\n"
    "and Vive Pro, Lighthouse receivers, Valve/Vive dongles, Vive trackers and wands), whether "
    "each\n"
    "source can be used now, and which one to pick.\n"
    "\n"
    "  --url URL   the Leap Motion service to try (default ws://127.0.0.1:6437/v6.json)\n"
    "  --json      print exactly one JSON object\n"
    "  --watch     then keep watching USB and print every tracker plugged in or out, until\n"
    "              Ctrl-C (or N seconds)\n"
    "  --help      this text\n";

struct SourceAvailability {
    std::string name;
    bool available = false;
    std::string detail;
};

// Tries the Leap service for up to a second.
SourceAvailability probeLeap(const std::string& url) {
    int argc = 1;
    char arg0[] = "handson-cli";
    char* argv[] = {arg0, nullptr};
    std::unique_ptr<QCoreApplication> app;
    if (!QCoreApplication::instance()) app = std::make_unique<QCoreApplication>(argc, argv);
    LeapServiceOptions options;
    options.url = url;
    LeapServiceTracker tracker(options);
    tracker.start();
    QEventLoop loop;
    QTimer tick;
    int waited = 0;
    QObject::connect(&tick, &QTimer::timeout, &loop, [&] {
        waited += 20;
        const TrackerState s = tracker.status().state;
        if (s != TrackerState::Connecting || waited >= 1000) loop.quit();
    });
    tick.start(20);
    loop.exec();
    const TrackerStatus s = tracker.status();
    SourceAvailability a{"leap", false, s.detail};
    if (s.state == TrackerState::Searching || s.state == TrackerState::Streaming ||
        s.state == TrackerState::HandsLost) {
        a.available = true;
        a.detail = "the Leap Motion service answers at " + url;
    } else if (s.state == TrackerState::Connecting) {
        a.detail = "no answer from " + url + " within a second";
    }
    return a;
}

std::atomic<bool> gStop{false};
extern "C" void onStop(int) {
    gStop = true;
}

// Prints each change of the attached trackers until Ctrl-C or `seconds`.
void watchUsb(double seconds) {
    std::signal(SIGINT, onStop);
    std::mutex m;
    std::vector<std::string> previous;
    bool first = true;
    UsbWatcher watcher([&](const UsbScan& scan) {
        std::lock_guard<std::mutex> lock(m);
        if (!scan.available) {
            if (first) std::printf("watching: %s\n", scan.unavailableReason.c_str());
            first = false;
            std::fflush(stdout);
            return;
        }
        std::vector<std::string> now;
        for (const RecognisedTracker& t : scan.trackers) {
            now.push_back(usbId(t.device.vendorId, t.device.productId) + " " + t.name + " (bus " +
                          std::to_string(t.device.bus) + ", address " +
                          std::to_string(t.device.address) + ")");
        }
        if (first) std::printf("watching USB (Ctrl-C stops)\n");
        for (const auto& t : now) {
            if (std::find(previous.begin(), previous.end(), t) == previous.end() && !first) {
                std::printf("plugged in: %s\n", t.c_str());
            }
        }
        for (const auto& t : previous) {
            if (std::find(now.begin(), now.end(), t) == now.end()) {
                std::printf("unplugged: %s\n", t.c_str());
            }
        }
        if (!first) std::printf("suggested source: %s\n", scan.suggestedSource.c_str());
        first = false;
        previous = now;
        std::fflush(stdout);
    });
    const auto start = std::chrono::steady_clock::now();
    while (!gStop) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (seconds > 0.0 &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
                seconds) {
            break;
        }
    }
}

}  // namespace

int devicesCommand(const std::vector<std::string>& args) {
    bool json = false;
    bool watch = false;
    double watchSeconds = 0.0;
    std::string url = LeapServiceOptions{}.url;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kDevicesUsage, stdout);
            return kExitOk;
        } else if (a == "--json") {
            json = true;
        } else if (a == "--watch") {
            watch = true;
        } else if (a == "--seconds" && i + 1 < args.size()) {
            watchSeconds = std::atof(args[++i].c_str());
        } else if (a == "--url" && i + 1 < args.size()) {
            url = args[++i];
        } else {
            std::fprintf(stderr, "handson-cli devices: unknown option '%s'\n\n%s", a.c_str(),
                         kDevicesUsage);
            return kExitUsage;
        }
    }
    const UsbScan usb = scanUsb();
    std::vector<SourceAvailability> sources;
    sources.push_back(probeLeap(url));
    bool xr = false;
    const std::string xrDetail = OpenXrTracker::runtimeAvailability(&xr);
    sources.push_back({"openxr", xr, xrDetail});
    sources.push_back({"desktop", true, "the mouse-and-keyboard hand, always available"});
    sources.push_back({"playback", true, "any recording file (handson-cli replay --input FILE)"});
    // a tracker on USB is the best hint; without USB access, a source that answers is
    std::string suggested = usb.suggestedSource;
    if (suggested == "desktop") {
        if (sources[0].available)
            suggested = "leap";
        else if (xr)
            suggested = "openxr";
    }

    if (json) {
        nlohmann::json trackers = nlohmann::json::array();
        for (const RecognisedTracker& t : usb.trackers) {
            trackers.push_back({{"name", t.name},
                                {"id", usbId(t.device.vendorId, t.device.productId)},
                                {"bus", t.device.bus},
                                {"address", t.device.address},
                                {"product", t.device.product},
                                {"source", t.source}});
        }
        nlohmann::json src = nlohmann::json::object();
        for (const auto& s : sources)
            src[s.name] = {{"available", s.available}, {"detail", s.detail}};
        nlohmann::json out{{"usb",
                            {{"available", usb.available},
                             {"reason", usb.unavailableReason},
                             {"devices", usb.devices.size()},
                             {"trackers", trackers}}},
                           {"sources", src},
                           {"suggested_source", suggested}};
        std::cout << out.dump(2) << std::endl;
        return kExitOk;
    }
    if (!usb.available) {
        std::printf("%s\n", usb.unavailableReason.c_str());
    } else {
        std::printf("USB: %zu devices, %zu trackers\n", usb.devices.size(), usb.trackers.size());
        for (const RecognisedTracker& t : usb.trackers) {
            std::printf("  %s  %s%s%s  (bus %d, address %d) -> source %s\n",
                        usbId(t.device.vendorId, t.device.productId).c_str(), t.name.c_str(),
                        t.device.product.empty() ? "" : ": ", t.device.product.c_str(),
                        t.device.bus, t.device.address, t.source.c_str());
        }
    }
    std::printf("sources:\n");
    for (const auto& s : sources) {
        std::printf("  %-9s %-13s %s\n", s.name.c_str(), s.available ? "available" : "unavailable",
                    s.detail.c_str());
    }
    std::printf("suggested source: %s\n", suggested.c_str());
    std::fflush(stdout);
    if (watch) watchUsb(watchSeconds);
    return kExitOk;
}

}  // namespace handson::cli
