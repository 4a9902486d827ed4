// OpenXR against a real runtime: Monado (in-process, headless, its remote driver), built from
// ../shared/openxr-runtime. Both hands at the runtime's rate with increasing times, a moved hand
// and a curled finger seen as they were sent, the controller method's trigger binding a part in
// a trial, a source that stops, and `handson-cli record --source openxr`.

#include <handson/devices/OpenXrTracker.h>
#include <handson/scenes/Scene.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/trial/TrialRun.h>

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "../support/MonadoRuntime.h"
#include "../support/TempDir.h"

namespace handson {
namespace {

using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
}

class OpenXrRuntime : public ::testing::Test {
  protected:
    void SetUp() override {
        ASSERT_TRUE(runtime.available())
            << "Monado is not built at " << MONADO_MANIFEST
            << " (the build's monado_runtime target builds it from ../shared/openxr-runtime)";
    }
    // starts the tracker and connects the remote driver with both hands open at rest
    void start(OpenXrTracker& tracker) {
        tracker.start();
        ASSERT_NE(tracker.status().state, TrackerState::Error) << tracker.status().detail;
        ASSERT_TRUE(remote.connect(runtime.port())) << "port " << runtime.port();
        remote.set(true, {-0.2f, 1.3f, -0.5f}, 0.0f);
        remote.set(false, {0.2f, 1.3f, -0.5f}, 0.0f);
        ASSERT_TRUE(remote.send());
        const auto t0 = Clock::now();
        while (seconds(t0) < 10.0 && !(tracker.latest() && tracker.latest()->handCount() == 2))
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        ASSERT_TRUE(tracker.latest() && tracker.latest()->handCount() == 2)
            << trackerStateName(tracker.status().state) << ": " << tracker.status().detail;
        std::this_thread::sleep_for(std::chrono::milliseconds(200));
        tracker.takeFrames();
    }
    // the latest right palm once it has moved from `from` by more than 1 mm (or after 2 s)
    static std::pair<Vec3, double> waitForPalm(const OpenXrTracker& tracker, const Vec3& from) {
        const auto t0 = Clock::now();
        while (seconds(t0) < 2.0) {
            const auto f = tracker.latest();
            if (f && f->right && (f->right->palm.position - from).norm() > 0.001)
                return {f->right->palm.position, seconds(t0)};
            std::this_thread::sleep_for(std::chrono::milliseconds(1));
        }
        return {from, seconds(t0)};
    }
    // both hands swaying a little, as tracked hands never stand still, until stopSending()
    void startSending() {
        sending_ = true;
        sender_ = std::thread([this] {
            for (int i = 0; sending_; ++i) {
                const float sway = 0.02f * std::sin(0.2f * static_cast<float>(i));
                remote.set(true, {-0.2f + sway, 1.3f, -0.5f}, 0.1f);
                remote.set(false, {0.2f + sway, 1.3f, -0.5f}, 0.1f);
                if (!remote.send()) break;
                std::this_thread::sleep_for(std::chrono::milliseconds(16));
            }
        });
    }
    void stopSending() {
        sending_ = false;
        if (sender_.joinable()) sender_.join();
    }
    void TearDown() override { stopSending(); }
    test::MonadoRuntime runtime;
    test::MonadoRemote remote;
    std::atomic<bool> sending_{false};
    std::thread sender_;
};

TEST_F(OpenXrRuntime, BothHandsArriveAtTheRuntimesRateWithIncreasingTimes) {
    OpenXrTracker tracker;
    start(tracker);
    startSending();
    std::vector<HandFrame> frames;
    const auto t0 = Clock::now();
    while (seconds(t0) < 2.0) {
        for (HandFrame& f : tracker.takeFrames())
            frames.push_back(std::move(f));
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    const double wall = seconds(t0);
    for (HandFrame& f : tracker.takeFrames())
        frames.push_back(std::move(f));
    const double rate = static_cast<double>(frames.size()) / wall;
    std::printf("[ openxr ] %zu frames in %.2f s: %.1f Hz, status %.1f Hz\n", frames.size(), wall,
                rate, tracker.status().frameRate);
    // paced at 90 Hz: neither a handful (no time) nor a busy loop's thousands
    EXPECT_GT(rate, 60.0);
    EXPECT_LT(rate, 100.0);
    EXPECT_GT(tracker.status().frameRate, 60.0);
    EXPECT_LT(tracker.status().frameRate, 100.0);
    EXPECT_EQ(tracker.status().state, TrackerState::Streaming);
    EXPECT_EQ(tracker.status().rejectedByReason.count("out_of_order"), 0u);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        ASSERT_EQ(frames[i].handCount(), 2) << "frame " << i;
        if (i > 0) {
            ASSERT_GT(frames[i].timestamp, frames[i - 1].timestamp) << "frame " << i;
        }
    }
    EXPECT_NEAR(frames.back().timestamp - frames.front().timestamp, wall, 0.1)
        << "the runtime's clock, in seconds";
    stopSending();
    tracker.stop();
}

TEST_F(OpenXrRuntime, AMovedHandMovesHandsOnsHandByTheSameAmount) {
    OpenXrOptions options;
    // a mount that is not the identity: the move arrives turned and shifted as it says
    options.mount = MountTransform::openXr(
        Transform(Eigen::Translation3d(0.1, -1.0, 0.3) * Eigen::AngleAxisd(0.5, Vec3::UnitY())));
    OpenXrTracker tracker(options);
    start(tracker);
    const Vec3 before = tracker.latest()->right->palm.position;
    const Vec3 leftBefore = tracker.latest()->left->palm.position;
    const Vec3 move(0.1f, -0.05f, 0.02f);
    remote.set(false, {0.2f + 0.1f, 1.3f - 0.05f, -0.5f + 0.02f}, 0.0f);
    ASSERT_TRUE(remote.send());
    const auto [moved, latency] = waitForPalm(tracker, before);
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    const Vec3 after = tracker.latest()->right->palm.position;
    std::printf("[ openxr ] a move reached HandsOn's hand in %.1f ms\n", 1e3 * latency);
    EXPECT_LT(latency, 0.1);
    const Vec3 expected = options.mount.trackerToWorld.linear() * move;
    EXPECT_LT((after - before - expected).norm(), 0.002)
        << "moved " << (after - before).transpose() << ", sent " << expected.transpose();
    EXPECT_LT((tracker.latest()->left->palm.position - leftBefore).norm(), 1e-4);
    tracker.stop();
}

TEST_F(OpenXrRuntime, CurlingTheIndexClosesItAndOnlyIt) {
    OpenXrTracker tracker;
    start(tracker);
    auto tipToPalm = [&](int finger) {
        const TrackedHand h = *tracker.latest()->right;
        return (h.joint(finger, kTip) - h.palm.position).norm();
    };
    const double indexOpen = tipToPalm(1), middleOpen = tipToPalm(2);
    remote.set(false, {0.2f, 1.3f, -0.5f}, 0.0f, 0.0f, 1.0f);
    ASSERT_TRUE(remote.send());
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    EXPECT_LT(tipToPalm(1), indexOpen - 0.03) << "the index curled";
    EXPECT_NEAR(tipToPalm(2), middleOpen, 0.005) << "the middle finger did not";
    tracker.stop();
}

TEST_F(OpenXrRuntime, TheTriggerBindsAndReleasesAPartWithTheControllerMethod) {
    const SceneDescription scene = parseScene(R"({
      "format": "handson-scene", "version": 1, "name": "xr",
      "parts": [{"id": "box", "shape": {"type": "box", "width": 0.05, "height": 0.05, "depth": 0.05},
                 "mass": 0.2, "pose": {"position": [0.0, 0.025, -0.3]}}],
      "targets": [{"id": "spot", "pose": {"position": [0.3, 0.025, -0.3]}, "tolerance_mm": 10}],
      "tasks": [{"id": "move", "time_limit_s": 60,
                 "steps": [{"id": "s", "instruction": "move it", "part": "box", "target": "spot"}]}]
    })",
                                              "xr.json");
    OpenXrOptions identity;
    identity.mount = MountTransform::openXr();
    OpenXrTracker tracker(identity);
    start(tracker);
    TrialRun run(scene, "move", InteractionMethod::Controller, "openxr");
    const PartId box = run.instance().part("box").simId;
    const Simulation& sim = run.instance().simulation();
    auto drive = [&](double forSeconds) {
        const auto t0 = Clock::now();
        while (seconds(t0) < forSeconds) {
            for (const HandFrame& f : tracker.takeFrames())
                run.push(f, tracker.latestControllers());
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        }
    };
    // the wand's tip 2 cm above the box (the identity mount: stage space is the world)
    remote.set(false, {0.0f, 0.07f, -0.3f}, 0.0f, 0.0f);
    ASSERT_TRUE(remote.send());
    drive(0.5);
    ASSERT_TRUE(tracker.latestControllers().controllers[1].has_value()) << "no right wand";
    EXPECT_NE(sim.status(box).state, GraspState::Bound);
    remote.set(false, {0.0f, 0.07f, -0.3f}, 0.0f, 1.0f);  // pull the trigger
    ASSERT_TRUE(remote.send());
    drive(0.5);
    EXPECT_EQ(sim.status(box).state, GraspState::Bound);
    remote.set(false, {0.0f, 0.17f, -0.3f}, 0.0f, 1.0f);  // lift 10 cm
    ASSERT_TRUE(remote.send());
    drive(0.5);
    EXPECT_GT(sim.physics().pose(box).position.y(), 0.025 + 0.08) << "the part came along";
    remote.set(false, {0.0f, 0.17f, -0.3f}, 0.0f, 0.0f);  // let go
    ASSERT_TRUE(remote.send());
    drive(0.5);
    EXPECT_NE(sim.status(box).state, GraspState::Bound);
    tracker.stop();
}

TEST_F(OpenXrRuntime, ASourceThatStopsIsAStateWithItsReasonNotAHang) {
    OpenXrTracker tracker;
    start(tracker);
    startSending();
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    EXPECT_EQ(tracker.status().state, TrackerState::Streaming) << tracker.status().detail;
    stopSending();
    remote.close();  // the tracking source goes away; the runtime repeats its last state
    const auto t0 = Clock::now();
    while (seconds(t0) < 5.0 && tracker.status().state != TrackerState::HandsLost)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    const TrackerStatus s = tracker.status();
    EXPECT_EQ(s.state, TrackerState::HandsLost);
    EXPECT_NE(s.detail.find("repeated the same hands"), std::string::npos) << s.detail;
    EXPECT_FALSE(tracker.takeFrames().empty()) << "the loop goes on";
    const auto stopping = Clock::now();
    tracker.stop();
    // stopping is no hang: it ends within a few of the runtime's frame waits (1.01 s was
    // measured once on a loaded 2-core machine; a hang never ends)
    EXPECT_LT(seconds(stopping), 3.0);
    EXPECT_EQ(tracker.status().state, TrackerState::Stopped);
}

// handson-cli record against the runtime, the test driving the hands meanwhile
int recordWith(test::MonadoRemote& remote, int port, bool handsActive, const std::string& out,
               const std::string& err) {
    const std::string command =
        std::string(HANDSON_CLI) + " record --source openxr --seconds 2 --out " + out + " 2>" + err;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (!pipe) return -1;
    if (remote.connect(port)) {
        remote.set(true, {-0.2f, 1.3f, -0.5f}, 0.2f);
        remote.set(false, {0.2f, 1.3f, -0.5f}, 0.2f);
        if (!handsActive) remote.deactivate();
        remote.send();
    }
    char buffer[512];
    while (std::fgets(buffer, sizeof buffer, pipe)) {
    }
    const int status = ::pclose(pipe);
    remote.close();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(OpenXrRuntime, RecordTakesBothHandsAndExitsNonZeroWhenThereIsNone) {
    test::TempDir dir;
    const std::string out = (dir.path() / "xr.jsonl").string();
    const std::string err = (dir.path() / "err.txt").string();
    EXPECT_EQ(recordWith(remote, runtime.port(), true, out, err), 0);
    std::ifstream in(out);
    long frames = 0, both = 0;
    for (std::string line; std::getline(in, line);) {
        if (line.find("\"t\"") == std::string::npos) continue;
        ++frames;
        if (line.find("\"left\"") != std::string::npos &&
            line.find("\"right\"") != std::string::npos)
            ++both;
    }
    std::printf("[ openxr ] record: %ld frames in 2 s\n", frames);
    EXPECT_GT(frames, 120);
    EXPECT_LT(frames, 200);
    EXPECT_EQ(both, frames);

    // the hands switched off at the source: frames, but no hand in any of them
    test::MonadoRemote other;
    runtime.newPort();
    EXPECT_EQ(recordWith(other, runtime.port(), false, out, err), 1);
    std::string text;
    std::ifstream e(err);
    for (std::string line; std::getline(e, line);)
        text += line + "\n";
    EXPECT_NE(text.find("no hand"), std::string::npos) << text;
    EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace handson
