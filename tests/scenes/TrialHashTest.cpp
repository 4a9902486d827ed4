// Pinned hashes of whole trials: every built-in task's reference script with each method, and a
// real recording driving a scene. Per frame: every part's pose, grasp state and holders; at the
// end, every event. A change of behaviour anywhere in the simulation shows here; one made on
// purpose updates the constants in its own commit, saying why.
//
// The constants hold for the optimised build of this toolchain (the `default` and `ci`
// presets); sanitizer builds, whose floating point is compiled differently, check only that two
// runs agree.

#include <handson/devices/Recording.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/trial/TrialRun.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "../support/Hash.h"
#include "../support/Recordings.h"

namespace handson {
namespace {

struct Case {
    const char* scene;
    const char* task;
    InteractionMethod method;
    std::uint64_t pinned;
};

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
    std::string n = std::string(info.param.scene) + "_" + info.param.task + "_" +
                    std::string(methodName(info.param.method));
    for (char& c : n)
        if (c == '-') c = '_';
    return n;
}

// Hashes a trial frame by frame.
class TrialHash {
  public:
    void frame(const SceneInstance& instance) {
        const Simulation& sim = instance.simulation();
        for (const auto& [id, part] : instance.movableParts()) {
            const Pose p = sim.physics().pose(part);
            const double pose[7] = {p.position.x(), p.position.y(), p.position.z(), p.rotation.w(),
                                    p.rotation.x(), p.rotation.y(), p.rotation.z()};
            h_ = test::fnv1a(id.data(), id.size(), h_);
            h_ = test::fnv1a(pose, sizeof pose, h_);
            const PartStatus& s = sim.status(part);
            const int state[3] = {static_cast<int>(s.state), s.heldBy[0] ? 1 : 0,
                                  s.heldBy[1] ? 1 : 0};
            h_ = test::fnv1a(state, sizeof state, h_);
        }
        ++frames_;
    }
    void events(const std::vector<TaskEvent>& events) {
        for (const TaskEvent& e : events) {
            std::ostringstream text;
            text.precision(17);
            text << taskEventName(e.kind) << '|' << e.time << '|' << e.step << '|' << e.part << '|'
                 << e.detail << '\n';
            const std::string t = text.str();
            h_ = test::fnv1a(t.data(), t.size(), h_);
        }
    }
    std::uint64_t value() const { return h_; }
    long frames() const { return frames_; }

  private:
    std::uint64_t h_ = test::kFnvOffset;
    long frames_ = 0;
};

std::uint64_t trialHash(const SceneDescription& scene, const std::string& task,
                        const TrialInput& input, InteractionMethod method, long* frames) {
    TrialHash hash;
    const TrialReport r =
        runTrial(scene, task, input, method,
                 [&](const SceneInstance& instance, const TaskRunner&) { hash.frame(instance); });
    hash.events(r.events);
    if (frames) *frames = hash.frames();
    return hash.value();
}

void expectPinned(std::uint64_t got, std::uint64_t again, std::uint64_t pinned, long frames) {
    EXPECT_EQ(got, again) << "the same input gives the same trial, bit for bit";
    EXPECT_GT(frames, 100);
#if !HANDSON_SANITIZED
    EXPECT_EQ(got, pinned) << "trial hash is 0x" << std::hex << got
                           << " (a behaviour change: update the constant on purpose, saying why)";
#else
    (void)pinned;
#endif
}

class ReferenceTrial : public ::testing::TestWithParam<Case> {};

TEST_P(ReferenceTrial, MatchesItsPinnedHash) {
    const Case& c = GetParam();
    const SceneDescription scene = findScene(c.scene);
    const std::string file = referenceScript(c.scene, c.task);
    ASSERT_FALSE(file.empty());
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    const TrialInput input = scriptTrialInput(text.str(), file, scene, c.method, std::nullopt);
    long frames = 0;
    const std::uint64_t h = trialHash(scene, c.task, input, c.method, &frames);
    const std::uint64_t again = trialHash(scene, c.task, input, c.method, nullptr);
    std::printf("[ pinned ] %s/%s %s: 0x%016llxull, %ld frames\n", c.scene, c.task,
                std::string(methodName(c.method)).c_str(), static_cast<unsigned long long>(h),
                frames);
    expectPinned(h, again, c.pinned, frames);
}

using M = InteractionMethod;
INSTANTIATE_TEST_SUITE_P(
    BuiltIn, ReferenceTrial,
    ::testing::Values(Case{"workbench", "place-all", M::Ours, 0x61fa02107f8e608cull},
                      Case{"workbench", "place-all", M::Physics, 0x484cea43ed89430bull},
                      Case{"workbench", "place-all", M::Gesture, 0x0ae72065b3ff044full},
                      Case{"workbench", "place-all", M::Controller, 0x452944a11528f25eull},
                      Case{"a320-engine", "igniter-plug", M::Ours, 0xc41a7c69eec738f4ull},
                      Case{"a320-engine", "igniter-plug", M::Physics, 0xa09aa17ebfeca75bull},
                      Case{"a320-engine", "igniter-plug", M::Gesture, 0xfb8f349feb51b237ull},
                      Case{"a320-engine", "igniter-plug", M::Controller, 0x7e051f4c9c58de34ull},
                      Case{"a320-engine", "oil-filter-cover", M::Ours, 0xbf54b9237509d41dull},
                      Case{"a320-engine", "oil-filter-cover", M::Physics, 0x41b0031f89c12c16ull},
                      Case{"a320-engine", "oil-filter-cover", M::Gesture, 0x7d1585f3bf28fb86ull},
                      Case{"a320-engine", "oil-filter-cover", M::Controller, 0xdc5aed77f57920a0ull},
                      Case{"race-car", "front-hubs-and-wing", M::Ours, 0x7295b6d9741b8785ull},
                      Case{"race-car", "front-hubs-and-wing", M::Physics, 0xaa1b920af122af43ull},
                      Case{"race-car", "front-hubs-and-wing", M::Gesture, 0x4e44f64736b19521ull},
                      Case{"race-car", "front-hubs-and-wing", M::Controller, 0xf036502db2619583ull},
                      Case{"service-bench", "demands", M::Ours, 0x961015bfcf10c98dull},
                      Case{"service-bench", "demands", M::Physics, 0x6794cfc3747c6cbdull},
                      Case{"service-bench", "demands", M::Gesture, 0x555ae31926cd3811ull},
                      Case{"service-bench", "demands", M::Controller, 0x902f2fa298a45c4dull},
                      Case{"fastening", "run-in", M::Ours, 0xbca2da8564cdcce3ull},
                      Case{"fastening", "run-in", M::Physics, 0x2dfe497bedb63afaull},
                      Case{"fastening", "run-in", M::Gesture, 0x15cd4ca2ecbf8cbbull},
                      Case{"fastening", "run-in", M::Controller, 0xc2705935fc8f0934ull},
                      Case{"fastening", "torque", M::Ours, 0x7a81b1a369639839ull},
                      Case{"fastening", "torque", M::Physics, 0x7a590159987fe6f0ull},
                      Case{"fastening", "torque", M::Gesture, 0x0e2338b70fabd192ull},
                      Case{"fastening", "torque", M::Controller, 0x830c9955b92d630full}),
    caseName);

TEST(RecordedTrial, ARealRecordingDrivingTheWorkbenchMatchesItsPinnedHash) {
    const SceneDescription scene = findScene("workbench");
    auto source = openRecording((test::recordingsDir() / "grab.jsonl").string());
    TrialInput input;
    input.frames = readAllFrames(*source);
    input.description = source->description();
    long frames = 0;
    const std::uint64_t h = trialHash(scene, "place-all", input, InteractionMethod::Ours, &frames);
    const std::uint64_t again =
        trialHash(scene, "place-all", input, InteractionMethod::Ours, nullptr);
    std::printf("[ pinned ] grab.jsonl on workbench: 0x%016llxull, %ld frames\n",
                static_cast<unsigned long long>(h), frames);
    expectPinned(h, again, 0x8cac25c99c643f7dull, frames);
}

}  // namespace
}  // namespace handson
