// Parts and scripts written after the grasp code, as a new user would write them (issue 34):
// tests/scenes/untuned/everyday.json and its scripts, each the plainest script for its part
// (reach, grasp, carry, release; the disc and the mug by a grip a person would choose).
// Nothing in the hand was tuned on them; the pad wrap (HandSettings::padWrap) was written
// after the shim and the sheet failed here.

#include <handson/scenes/Scene.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/TrialRun.h>

#include <gtest/gtest.h>

#include <string>

namespace handson {
namespace {

const std::string kDir = std::string(HANDSON_SOURCE_DIR) + "/tests/scenes/untuned/";

TrialReport everyday(const std::string& task, InteractionMethod method,
                     const HandSettings& settings = {}) {
    const SceneDescription scene = loadScene(kDir + "everyday.json");
    const CompiledScript c =
        compileTaskScript(loadTaskScript(kDir + "everyday-" + task + ".json"), scene, method);
    TrialInput input;
    input.frames = scriptMotionFrames(c);
    input.controllers = scriptControllerFrames(c, input.frames);
    return runTrial(scene, task, input, method, {}, settings);
}

// Every part a person takes this way: ours puts each on its mat, as gesture binding does,
// without a drop or a fling, and the hand that holds it stays out of it within a pad's give.
TEST(EverydayParts, OursPutsEachOnItsMatAsOftenAsGestureBinding) {
    int ours = 0, gesture = 0;
    for (const char* task : {"washer", "shim", "sheet", "bottle", "can", "disc"}) {
        SCOPED_TRACE(task);
        const TrialReport o = everyday(task, InteractionMethod::Ours);
        const TrialReport g = everyday(task, InteractionMethod::Gesture);
        EXPECT_TRUE(o.success) << o.stepsCompleted << "/" << o.stepsTotal;
        EXPECT_EQ(o.drops, 0);
        EXPECT_EQ(o.flings, 0);
        EXPECT_LT(o.maxPenetrationMm, 15.0);
        ours += o.success ? 1 : 0;
        gesture += g.success ? 1 : 0;
    }
    EXPECT_GE(ours, gesture);
}

// The shim (0.8 mm) and the sheet (1 mm) lying flat are taken by pads pressed over their rims:
// without the pad wrap the pads' mean normals point up, off the part, and nothing opposes.
TEST(EverydayParts, TheThinPartsAreTakenByPadsWrappedRoundTheirRims) {
    HandSettings noWrap = methodVariantFromName("ours+no-pad-wrap").settings();
    EXPECT_EQ(noWrap.padWrap, 0.0);
    for (const char* task : {"shim", "sheet"}) {
        SCOPED_TRACE(task);
        EXPECT_TRUE(everyday(task, InteractionMethod::Ours).success);
        const TrialReport ablated = everyday(task, InteractionMethod::Ours, noWrap);
        EXPECT_FALSE(ablated.success);
        EXPECT_EQ(ablated.stepsCompleted, 0);
    }
}

}  // namespace
}  // namespace handson
