// Parts and scripts written after the grasp code, as a new user would write them (issue 34):
// tests/scenes/untuned/everyday.json and its scripts, each the plainest script for its part
// (reach, grasp, carry, release; the disc by its hat and the mug by its handle, grips a person
// would choose; the mug by its body too). Nothing in the hand was tuned on them; the pad wrap
// (HandSettings::padWrap) was written after the shim and the sheet failed here, the full open
// (HandSettings::fullOpenMargin) after the mug pinched by its body was never let go.

#include <handson/scenes/MeshImport.h>
#include <handson/scenes/Scene.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/TrialRun.h>

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace handson {
namespace {

const std::string kDir = std::string(HANDSON_SOURCE_DIR) + "/tests/scenes/untuned/";

// `script`: everyday-SCRIPT.json, by default the task's own
TrialReport everyday(const std::string& task, InteractionMethod method,
                     const HandSettings& settings = {}, const std::string& script = {}) {
    const SceneDescription scene = loadScene(kDir + "everyday.json");
    const CompiledScript c = compileTaskScript(
        loadTaskScript(kDir + "everyday-" + (script.empty() ? task : script) + ".json"), scene,
        method);
    TrialInput input;
    input.frames = scriptMotionFrames(c);
    input.controllers = scriptControllerFrames(c, input.frames);
    return runTrial(scene, task, input, method, {}, settings);
}

// The mug (parts/make-mug.py) is a closed mesh whose hull is four times its volume: it collides
// as convex pieces, hollow, and its handle keeps its hole. (Written first with its handle's
// end caps wound the wrong way, it was not closed and collided as its hull: the cup solid and
// the handle's loop filled, and a pinch on the handle pushed the mug away.)
TEST(EverydayParts, TheMugIsHollowAndItsHandleKeepsItsHole) {
    MeshImportInfo info;
    const PartAsset mug = importMesh(kDir + "parts/mug.obj", 0.001, &info);
    EXPECT_TRUE(info.closed);
    EXPECT_GT(info.convexPieces, 8u);
    const PartShape& c = *mug.collision;
    // the file's origin is the cup's base centre; the part's frame is its bounds' centre
    const Vec3 origin = -info.centre;
    EXPECT_GT(c.signedDistance(origin + Vec3(0.0, 0.05, 0.0)), 0.02);       // in the cup
    EXPECT_LT(c.signedDistance(origin + Vec3(0.039, 0.05, 0.0)), 0.0);      // in its wall
    EXPECT_GT(c.signedDistance(origin + Vec3(0.054, 0.0525, 0.0)), 0.002);  // the handle's hole
    EXPECT_LT(c.signedDistance(origin + Vec3(0.073, 0.0525, 0.0)), 0.0);    // the handle's bar
}

// Every part a person takes this way: ours puts each on its mat, as gesture binding does,
// without a drop or a fling, and the hand that holds it stays out of it within a pad's give.
TEST(EverydayParts, OursPutsEachOnItsMatAsOftenAsGestureBinding) {
    int ours = 0, gesture = 0;
    const std::vector<std::pair<std::string, std::string>> runs = {
        {"washer", "washer"}, {"shim", "shim"}, {"sheet", "sheet"}, {"bottle", "bottle"},
        {"can", "can"},       {"disc", "disc"}, {"mug", "mug"},     {"mug", "mug-handle"}};
    for (const auto& [task, script] : runs) {
        SCOPED_TRACE(script);
        const TrialReport o = everyday(task, InteractionMethod::Ours, {}, script);
        const TrialReport g = everyday(task, InteractionMethod::Gesture, {}, script);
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

// A mug pinched across its 82 mm body: the open hand is only 11 mm wider than the pinch, less
// than the 15 mm that opens a grip, and the fingers curled over its rim still oppose the thumb.
// A pinch opened as wide as the hand opens lets go; without that the mug rises with the hand.
TEST(EverydayParts, APinchOpenedAsWideAsTheHandOpensLetsGo) {
    const TrialReport o = everyday("mug", InteractionMethod::Ours);
    EXPECT_TRUE(o.success);
    HandSettings noFullOpen;
    noFullOpen.fullOpenMargin = 0.0;
    const TrialReport ablated = everyday("mug", InteractionMethod::Ours, noFullOpen);
    EXPECT_FALSE(ablated.success);
    EXPECT_EQ(ablated.stepsCompleted, 0);
}

}  // namespace
}  // namespace handson
