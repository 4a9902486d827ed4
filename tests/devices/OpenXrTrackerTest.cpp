// OpenXR without a runtime: a clear message that names what is missing, and no crash. (The
// joint mapping itself is tested with synthetic joint sets in core/OpenXrHandTest.cpp.)

#include <handson/devices/OpenXrTracker.h>

#include <gtest/gtest.h>

#include <cstdlib>

#include "../support/TempDir.h"

namespace handson {
namespace {

TEST(OpenXrTracker, WithoutARuntimeSelectingItSaysWhatIsMissing) {
    test::TempDir dir;
    // a runtime manifest that points nowhere: what a half-uninstalled runtime leaves behind
    const auto manifest = dir.file("active_runtime.json",
                                   {R"({"file_format_version":"1.0.0",)",
                                    R"("runtime":{"library_path":"/nonexistent/libruntime.so"}})"});
    for (const char* runtimeJson : {static_cast<const char*>(nullptr), manifest.c_str()}) {
        SCOPED_TRACE(runtimeJson ? runtimeJson : "(no XR_RUNTIME_JSON)");
        if (runtimeJson) {
            ::setenv("XR_RUNTIME_JSON", runtimeJson, 1);
        } else if (std::getenv("XR_RUNTIME_JSON")) {
            GTEST_SKIP() << "XR_RUNTIME_JSON is set on this machine";
        }
        bool available = true;
        const std::string availability = OpenXrTracker::runtimeAvailability(&available);
        if (available && !runtimeJson) {
            GTEST_SKIP() << "this machine has an OpenXR runtime: " << availability;
        }
        EXPECT_FALSE(available);
        EXPECT_NE(availability.find("no OpenXR runtime"), std::string::npos) << availability;
        OpenXrTracker tracker;
        tracker.start();
        const TrackerStatus s = tracker.status();
        EXPECT_EQ(s.state, TrackerState::Error);
        EXPECT_NE(s.detail.find("no OpenXR runtime"), std::string::npos) << s.detail;
        EXPECT_NE(s.detail.find("active_runtime.json"), std::string::npos) << s.detail;
        EXPECT_FALSE(tracker.latest().has_value());
        EXPECT_TRUE(tracker.takeFrames().empty());
        tracker.start();  // again: the same answer, no crash
        EXPECT_EQ(tracker.status().state, TrackerState::Error);
        tracker.stop();
        EXPECT_EQ(tracker.status().state, TrackerState::Stopped);
    }
    ::unsetenv("XR_RUNTIME_JSON");
}

}  // namespace
}  // namespace handson
