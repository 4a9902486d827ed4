// Recognising trackers from USB descriptors, and discovery where USB cannot be reached.

#include <handson/devices/UsbDiscovery.h>

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <mutex>

namespace handson {
namespace {

UsbDeviceInfo device(std::uint16_t vendor, std::uint16_t product, int address) {
    UsbDeviceInfo d;
    d.vendorId = vendor;
    d.productId = product;
    d.bus = 1;
    d.address = address;
    return d;
}

TEST(UsbDiscovery, RecognisesEveryKnownTrackerFromItsDescriptor) {
    struct Case {
        std::uint16_t vendor, product;
        const char* source;
    };
    const Case known[] = {
        {0xf182, 0x0003, "leap"},   {0x2936, 0x1202, "leap"},   {0x2936, 0x0001, "leap"},
        {0x0bb4, 0x2c87, "openxr"}, {0x28de, 0x2000, "openxr"}, {0x0bb4, 0x0309, "openxr"},
        {0x0bb4, 0x030e, "openxr"}, {0x28de, 0x2300, "openxr"}, {0x28de, 0x2101, "openxr"},
        {0x28de, 0x2102, "openxr"}, {0x28de, 0x2012, "openxr"}, {0x28de, 0x2022, "openxr"},
    };
    for (const Case& c : known) {
        SCOPED_TRACE(usbId(c.vendor, c.product));
        const auto t = recogniseTracker(device(c.vendor, c.product, 2));
        ASSERT_TRUE(t.has_value());
        EXPECT_EQ(t->source, c.source);
        EXPECT_FALSE(t->name.empty());
    }
    // neighbours of known ids, and ordinary devices, are not trackers
    for (auto [v, p] :
         std::initializer_list<std::pair<std::uint16_t, std::uint16_t>>{{0xf182, 0x0004},
                                                                        {0x0bb4, 0x0c02},
                                                                        {0x28de, 0x1142},
                                                                        {0x046d, 0xc52b},
                                                                        {0x1d6b, 0x0002}}) {
        EXPECT_FALSE(recogniseTracker(device(v, p, 3)).has_value()) << usbId(v, p);
    }
    EXPECT_EQ(usbId(0xf182, 0x0003), "f182:0003");
}

TEST(UsbDiscovery, SuggestsTheLeapFirstThenOpenXrElseTheDesktopHand) {
    const UsbDeviceInfo mouse = device(0x046d, 0xc52b, 2);
    const UsbDeviceInfo hub = device(0x1d6b, 0x0002, 1);
    const UsbDeviceInfo leap = device(0xf182, 0x0003, 5);
    const UsbDeviceInfo lighthouse = device(0x28de, 0x2000, 4);

    UsbScan s = classify({mouse, hub});
    EXPECT_TRUE(s.trackers.empty());
    EXPECT_EQ(s.suggestedSource, "desktop");
    s = classify({lighthouse, mouse});
    EXPECT_EQ(s.suggestedSource, "openxr");
    s = classify({lighthouse, mouse, leap, hub});
    EXPECT_EQ(s.suggestedSource, "leap");
    ASSERT_EQ(s.trackers.size(), 2u);
    // devices come in bus order
    EXPECT_EQ(s.devices.front().address, 1);
    EXPECT_EQ(s.trackers[0].name, "HTC Vive Lighthouse receiver");
    EXPECT_EQ(s.trackers[1].name, "Leap Motion Controller");
}

bool machineHasUsb() {
    return std::filesystem::exists("/dev/bus/usb") ||
           std::filesystem::exists("/sys/bus/usb/devices");
}

TEST(UsbDiscovery, AScanNeverFailsAndSaysWhyWhenUsbIsOutOfReach) {
    const UsbScan s = scanUsb();
    if (!machineHasUsb()) {
        EXPECT_FALSE(s.available);
        EXPECT_NE(s.unavailableReason.find("USB unavailable"), std::string::npos)
            << s.unavailableReason;
        EXPECT_TRUE(s.devices.empty());
        EXPECT_EQ(s.suggestedSource, "desktop");
    } else if (s.available) {
        EXPECT_TRUE(s.unavailableReason.empty());
        EXPECT_EQ(s.suggestedSource, suggestSource(s.trackers));
    } else {
        EXPECT_FALSE(s.unavailableReason.empty());  // e.g. no permission
    }
}

TEST(UsbDiscovery, TheWatcherReportsTheFirstScanAndStopsCleanly) {
    std::mutex m;
    std::condition_variable cv;
    std::vector<UsbScan> reports;
    {
        UsbWatcher watcher(
            [&](const UsbScan& s) {
                std::lock_guard<std::mutex> lock(m);
                reports.push_back(s);
                cv.notify_all();
            },
            0.2);
        std::unique_lock<std::mutex> lock(m);
        ASSERT_TRUE(cv.wait_for(lock, std::chrono::seconds(10), [&] { return !reports.empty(); }));
    }  // destroyed: the thread stops
    ASSERT_GE(reports.size(), 1u);
    EXPECT_EQ(reports.front().available, scanUsb().available);
    if (!reports.front().available) {
        EXPECT_EQ(reports.size(), 1u) << "said once";
    }
}

}  // namespace
}  // namespace handson
