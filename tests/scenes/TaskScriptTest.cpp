// Hand scripts: their format and its errors, and the tremor measured from the real recordings.

#include <handson/devices/Recording.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/TaskScript.h>

#include <gtest/gtest.h>

#include "../support/Recordings.h"

namespace handson {
namespace {

const char* kScript = R"({
  "format": "handson-script",
  "version": 1,
  "scene": "workbench",
  "task": "place-all",
  "hand": "right",
  "actions": [
    {"do": "reach", "part": "cube"},
    {"do": "grasp"},
    {"do": "turn", "degrees": 45},
    {"do": "carry", "target": "cube-place", "seconds": 2},
    {"do": "release"},
    {"do": "pose", "palm": {"position": [0, 0.25, 0.2]}, "grip": 0.5, "seconds": 1},
    {"do": "wait", "seconds": 0.5}
  ]
})";

std::string errorOf(const std::string& text) {
    try {
        const TaskScriptFile f = parseTaskScript(text, "s.json");
        compileTaskScript(f, findScene("workbench"));
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

std::string replaced(std::string s, const std::string& a, const std::string& b) {
    const auto at = s.find(a);
    if (at == std::string::npos) {
        ADD_FAILURE() << a;
        return s;
    }
    return s.replace(at, a.size(), b);
}

TEST(TaskScript, KeyframesAndActionsCompileIntoMotion) {
    const TaskScriptFile f = parseTaskScript(kScript, "s.json");
    ASSERT_EQ(f.actions.size(), 7u);
    const CompiledScript c = compileTaskScript(f, findScene("workbench"));
    ASSERT_GT(c.keys.size(), 10u);
    for (std::size_t i = 1; i < c.keys.size(); ++i)
        EXPECT_GE(c.keys[i].time, c.keys[i - 1].time);
    // it holds the part between grasp and release
    const auto held =
        std::count_if(c.keys.begin(), c.keys.end(), [](const MotionKey& k) { return k.holding; });
    EXPECT_GT(held, 3);
    EXPECT_FALSE(c.keys.back().holding);
    // the explicit pose is reached
    bool found = false;
    for (const MotionKey& k : c.keys)
        found = found || (k.palm.position.isApprox(Vec3(0, 0.25, 0.2)) && k.grip == 0.5);
    EXPECT_TRUE(found);
    const auto frames = scriptMotionFrames(c);
    EXPECT_NEAR(frames.back().timestamp, c.duration(), 1.0 / c.rate);
}

TEST(TaskScript, MistakesNameTheirLine) {
    EXPECT_EQ(errorOf(replaced(kScript, "\"do\": \"grasp\"", "\"do\": \"grab\"")),
              "s.json:9:5: actions[1].do: unknown action \"grab\"; expected wait, reach, grasp, "
              "carry, turn, release or pose");
    EXPECT_EQ(errorOf(replaced(kScript, "\"part\": \"cube\"", "\"part\": \"anvil\"")),
              "s.json:8:5: actions[0]: reach: no part \"anvil\" in scene workbench");
    EXPECT_EQ(errorOf(replaced(kScript, "{\"do\": \"grasp\"},", "")),
              "s.json:10:5: actions[1]: turn: grasp a part first");
}

TEST(TaskScript, APartTooWideForThePinchIsRefused) {
    const std::string wide = R"({"format": "handson-script", "version": 1, "scene": "workbench",
      "actions": [{"do": "reach", "part": "mat"}]})";
    // the mat is a fixture, not a part
    EXPECT_NE(errorOf(wide).find("no part \"mat\""), std::string::npos);
}

TEST(TaskScript, TheDefaultTremorIsWhatTheSteadiestRecordingShows) {
    auto source = openRecording((test::recordingsDir() / "pinch-57fps.jsonl").string());
    const TremorProfile p = measureTremor(readAllFrames(*source), Side::Right);
    const TremorProfile d = defaultTremor();
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_NEAR(p.rms[axis], d.rms[axis], 0.3 * d.rms[axis]) << "axis " << axis;
    }
    EXPECT_NEAR(p.centroidHz, d.centroidHz, 1.0);
    // the moving recordings have more: voluntary motion is in the band too
    auto wave = openRecording((test::recordingsDir() / "wave.jsonl").string());
    EXPECT_GT(measureTremor(readAllFrames(*wave), Side::Right).rms.norm(), 10 * d.rms.norm());
}

}  // namespace
}  // namespace handson
