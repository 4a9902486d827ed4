// A bolt run down into a tapped block by a tracked hand with `ours`, as a person does it: the
// head pinched where the bolt stands, the wrist turned a third of a turn, the hand let go and
// turned back, again and again (the reference script's grasp holds it where it is, its turns
// follow the head down). Gesture binding and the controller do the same by the wrist.

#include <handson/scenes/Scene.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/TrialRun.h>
#include <cstdio>

#include <gtest/gtest.h>

#include <string>

namespace handson {
namespace {

const char* kScene = R"({
  "format": "handson-scene", "version": 1, "name": "tapped-block",
  "parts": [
    {"id": "bolt", "name": "M8 bolt", "shape": {"type": "hex_bolt", "length": 0.005}, "density": 7850,
     "pose": {"position": [0, 0.045, 0]},
     "thread": {"size": "M8", "length_mm": 5, "into": "hole", "in": "block"}}
  ],
  "fixtures": [
    {"id": "block", "shape": {"type": "box", "width": 0.08, "height": 0.04, "depth": 0.08},
     "pose": {"position": [0, 0.02, 0]}}
  ],
  "targets": [{"id": "hole", "pose": {"position": [0, 0.04, 0]}, "tolerance_mm": 2}],
  "tasks": [
    {"id": "run-in", "title": "Run the bolt in finger-tight", "time_limit_s": 200,
     "steps": [{"id": "in", "instruction": "Thread the bolt in by hand", "part": "bolt",
                "action": "thread"}]}
  ]
}
)";

std::string script(int regrips) {
    std::string actions = R"({"do": "wait", "seconds": 0.3})";
    for (int i = 0; i < regrips; ++i) {
        actions += R"(,
    {"do": "reach", "part": "bolt", "depth_mm": 2.6},
    {"do": "grasp", "lift_mm": 0},
    {"do": "turn", "degrees": -120},
    {"do": "release"})";
    }
    return R"({"format": "handson-script", "version": 1, "scene": "tapped-block", "task": "run-in",
  "hand": "right", "rate_hz": 90, "start": [0.0, 0.2, 0.15], "actions": [)" +
           actions + "]}";
}

TEST(FasteningTrial, OursAndGestureRunABoltInWithTheWristAndRegrips) {
    const SceneDescription scene = parseScene(kScene, "tapped-block.json");
    for (InteractionMethod method : {InteractionMethod::Ours, InteractionMethod::Gesture}) {
        SCOPED_TRACE(std::string(methodName(method)));
        const CompiledScript c =
            compileTaskScript(parseTaskScript(script(14), "run-in.json"), scene, method);
        TrialInput input;
        input.frames = scriptMotionFrames(c);
        double lowest = 1.0;  // the bolt's frame: it never goes below its seat
        const TrialReport r = runTrial(
            scene, "run-in", input, method, [&](const SceneInstance& si, const TaskRunner&) {
                lowest = std::min(lowest, si.simulation().physics().pose(0).position.y());
            });
        int started = 0, seated = 0, crossed = 0;
        for (const TaskEvent& e : r.events) {
            started += e.kind == TaskEvent::Kind::ThreadStarted;
            seated += e.kind == TaskEvent::Kind::Seated;
            crossed += e.kind == TaskEvent::Kind::CrossThreaded;
        }
        EXPECT_EQ(started, 1);

        EXPECT_EQ(crossed, 0);
        EXPECT_EQ(seated, 1);
        EXPECT_TRUE(r.success) << r.stepsCompleted << " of " << r.stepsTotal;
        ASSERT_EQ(r.steps.size(), 1u);
        EXPECT_GE(r.steps[0].turns, 4.0 - 1e-9) << "four turns to the seat";
        EXPECT_LE(r.steps[0].torque, 1.2 + 1e-9) << "a hand alone: finger-tight";
        EXPECT_GT(lowest, 0.04 - 1e-5) << "not below its seat (finger-tight: 8 um past snug)";
        EXPECT_EQ(r.drops, 0);
    }
}

}  // namespace
}  // namespace handson
