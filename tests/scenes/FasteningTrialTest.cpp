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

#include "../support/FasteningScene.h"

namespace handson {
namespace {

TEST(FasteningTrial, OursAndGestureRunABoltInWithTheWristAndRegrips) {
    const SceneDescription scene = parseScene(test::kTappedBlockScene, "tapped-block.json");
    for (InteractionMethod method : {InteractionMethod::Ours, InteractionMethod::Gesture}) {
        SCOPED_TRACE(std::string(methodName(method)));
        const CompiledScript c =
            compileTaskScript(parseTaskScript(test::runInScript(14), "run-in.json"), scene, method);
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
