// Scene and task files: a complete file loads; every kind of mistake is refused whole, with
// its own message naming the file, line, column and field.

#include <handson/scenes/Scene.h>

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "../support/TempDir.h"

namespace handson {
namespace {

// A small but complete scene: every kind of field, each on a line of its own.
const char* kScene = R"({
  "format": "handson-scene",
  "version": 1,
  "name": "test-bench",
  "title": "Test bench",
  "camera": {"eye": [0, 0.5, 0.7], "target": [0, 0.05, 0]},
  "parts": [
    {"id": "cube", "name": "Cube", "shape": {"type": "box", "width": 0.05, "height": 0.05, "depth": 0.05},
     "mass": 0.1, "friction": 0.6, "pose": {"position": [0.1, 0.025, 0]}, "colour": "#c04040"},
    {"id": "bolt", "shape": {"type": "hex_bolt"}, "density": 7850,
     "pose": {"position": [-0.1, 0.02, 0], "rotation_deg": [90, 0, 0]}, "colour": [0.6, 0.6, 0.6]}
  ],
  "fixtures": [
    {"id": "tray", "shape": {"type": "box", "width": 0.2, "height": 0.01, "depth": 0.1},
     "pose": {"position": [0, 0.005, -0.2]}}
  ],
  "targets": [
    {"id": "cube-spot", "pose": {"position": [0, 0.035, -0.2]}, "tolerance_mm": 15,
     "angle_tolerance_deg": 20, "snap": true},
    {"id": "bolt-hole", "pose": {"position": [0.05, 0.03, -0.2]}, "tolerance_mm": 5,
     "insertion_axis": [0, -1, 0]}
  ],
  "tasks": [
    {"id": "tidy", "title": "Tidy up", "time_limit_s": 60,
     "steps": [
       {"id": "cube", "instruction": "Put the cube on the tray", "part": "cube", "target": "cube-spot"},
       {"id": "bolt", "instruction": "Put the bolt in its hole", "part": "bolt", "target": "bolt-hole",
        "after": ["cube"]}
     ]}
  ]
}
)";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    if (at == std::string::npos) {
        ADD_FAILURE() << "the test scene has no '" << from << "'";
        return text;
    }
    return text.replace(at, from.size(), to);
}

std::string errorOf(const std::string& text, const std::string& file = "scene.json") {
    try {
        parseScene(text, file);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

TEST(SceneFile, ACompleteSceneLoadsWithEveryField) {
    const SceneDescription s = parseScene(kScene, "scene.json");
    EXPECT_EQ(s.name, "test-bench");
    ASSERT_EQ(s.parts.size(), 2u);
    ASSERT_EQ(s.fixtures.size(), 1u);
    EXPECT_EQ(s.parts[0].name, "Cube");
    EXPECT_EQ(s.parts[0].geometry.params.at("width"), 0.05);
    EXPECT_EQ(*s.parts[0].mass, 0.1);
    EXPECT_NEAR(s.parts[0].colour[0], 0xc0 / 255.0, 1e-12);
    EXPECT_EQ(*s.parts[1].density, 7850.0);
    EXPECT_EQ(s.parts[1].geometry.params.at("diameter"), 0.008) << "defaults are filled in";
    EXPECT_NEAR(s.parts[1].pose.rotation.angularDistance(Quat::Identity()), degToRad(90.0), 1e-12);
    EXPECT_TRUE(s.fixtures[0].fixture);
    ASSERT_EQ(s.targets.size(), 2u);
    EXPECT_NEAR(s.targets[0].positionTolerance, 0.015, 1e-15);
    EXPECT_NEAR(*s.targets[0].angleTolerance, degToRad(20.0), 1e-15);
    EXPECT_TRUE(s.targets[0].snap);
    EXPECT_FALSE(s.targets[1].angleTolerance.has_value());
    EXPECT_TRUE(s.targets[1].insertionAxis->isApprox(-Vec3::UnitY()));
    ASSERT_EQ(s.tasks.size(), 1u);
    EXPECT_EQ(s.tasks[0].timeLimit, 60.0);
    ASSERT_EQ(s.tasks[0].steps.size(), 2u);
    EXPECT_EQ(s.tasks[0].steps[1].after, std::vector<std::string>{"cube"});
    EXPECT_EQ(s.task("tidy"), &s.tasks[0]);
}

TEST(SceneFile, EveryKindOfMistakeHasItsOwnMessageAndLocation) {
    struct Case {
        const char* what;
        std::string text;
        std::string expected;  // the whole message
    };
    const std::string s = kScene;
    const std::vector<Case> cases = {
        {"truncated JSON", s.substr(0, s.find("\"targets\"")),
         "scene.json:17:3: the file ends early: expected a key in quotes"},
        {"wrong type", replaced(s, "\"mass\": 0.1", "\"mass\": \"heavy\""),
         "scene.json:9:14: parts[0].mass: expected a number (kg), got a string"},
        {"missing field", replaced(s, "\"tolerance_mm\": 15,", ""),
         "scene.json:18:5: targets[0].tolerance_mm: missing (required)"},
        {"unknown shape", replaced(s, "\"type\": \"hex_bolt\"", "\"type\": \"hex_screw\""),
         "scene.json:10:38: parts[1].shape.type: unknown shape \"hex_screw\"; known: box, "
         "sphere, cylinder, capsule, cone, torus, tube, hex_bolt, hex_nut, washer, gear, "
         "l_bracket, wheel, brake_disc, fan_disc, cowl_panel, piston, brake_caliper, "
         "oil_filter_cover, igniter_plug, lug_plate, steering_wheel, rear_wing, mesh"},
        {"negative mass", replaced(s, "\"mass\": 0.1", "\"mass\": -0.1"),
         "scene.json:9:14: parts[0].mass: expected 0.0001 to 10000 kg, got -0.1"},
        {"zero mass", replaced(s, "\"mass\": 0.1", "\"mass\": 0"),
         "scene.json:9:14: parts[0].mass: expected 0.0001 to 10000 kg, got 0"},
        {"NaN", replaced(s, "\"friction\": 0.6", "\"friction\": NaN"),
         "scene.json:9:31: NaN is not a number JSON allows: give a finite number"},
        {"missing mesh file",
         replaced(s, "{\"type\": \"hex_bolt\"}", "{\"type\": \"mesh\", \"file\": \"no/such.stl\"}"),
         "scene.json:10:54: parts[1].shape.file: no such mesh file: no/such.stl"},
        {"duplicate id",
         replaced(s, "{\"id\": \"bolt\", \"shape\"", "{\"id\": \"cube\", \"shape\""),
         "scene.json:10:12: parts[1].id: duplicate id \"cube\" (part and fixture ids are one "
         "namespace)"},
        {"step naming an unknown part",
         replaced(s, "\"part\": \"bolt\", \"target\"", "\"part\": \"nut\", \"target\""),
         "scene.json:27:74: tasks[0].steps[1].part: no part with id \"nut\" in this scene"},
        {"step naming an unknown target",
         replaced(s, "\"target\": \"bolt-hole\"", "\"target\": \"bolt-slot\""),
         "scene.json:27:92: tasks[0].steps[1].target: no target with id \"bolt-slot\""},
        {"cycle in step order",
         replaced(s, "\"target\": \"cube-spot\"}",
                  "\"target\": \"cube-spot\", \"after\": [\"bolt\"]}"),
         "scene.json:28:19: tasks[0].steps[1].after: the step order has a cycle: cube -> bolt -> "
         "cube"},
        {"unsupported version", replaced(s, "\"version\": 1", "\"version\": 2"),
         "scene.json:3:14: version: unsupported format version 2; this HandsOn reads version 1"},
        {"zero tolerance", replaced(s, "\"tolerance_mm\": 15", "\"tolerance_mm\": 0"),
         "scene.json:18:81: targets[0].tolerance_mm: expected a positive number (mm), got 0"},
        {"unknown field", replaced(s, "\"friction\": 0.6", "\"fricton\": 0.6"),
         "scene.json:9:30: parts[0].fricton: unknown field; expected one of: id, name, shape, "
         "mass, density, friction, pose, colour"},
        {"impossible dimensions",
         replaced(s, "{\"type\": \"hex_bolt\"}", "{\"type\": \"hex_bolt\", \"diameter\": 0.02}"),
         "scene.json:10:62: parts[1].shape.diameter: must be less than head_width"},
        {"a fixture as a step's part",
         replaced(s, "\"part\": \"cube\", \"target\"", "\"part\": \"tray\", \"target\""),
         "scene.json:26:74: tasks[0].steps[0].part: \"tray\" is a fixture, which does not move"},
        {"trailing comma",
         replaced(s, "\"colour\": [0.6, 0.6, 0.6]}", "\"colour\": [0.6, 0.6, 0.6],}"),
         "scene.json:11:99: a trailing comma before '}' is not allowed"},
    };
    std::set<std::string> messages;
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        const std::string e = errorOf(c.text);
        EXPECT_EQ(e, c.expected);
        EXPECT_TRUE(messages.insert(e).second) << "each mistake has its own message";
    }
    EXPECT_GE(messages.size(), 12u);
}

TEST(SceneFile, FilesThatCannotBeReadSaySo) {
    test::TempDir dir;
    const std::string missing = (dir.path() / "none.json").string();
    try {
        loadScene(missing);
        ADD_FAILURE();
    } catch (const SceneError& e) {
        EXPECT_EQ(std::string(e.what()), missing + ": no such file");
    }
    const auto empty = dir.file("empty.json", {""});
    EXPECT_THROW(loadScene(empty.string()), SceneError);
    // mesh paths resolve against the scene's folder
    dir.file("part.stl", {"solid x", "endsolid x"});
    const auto scene = dir.file(
        "scene.json", {replaced(kScene, "{\"type\": \"hex_bolt\"}",
                                "{\"type\": \"mesh\", \"file\": \"part.stl\", \"unit\": \"mm\"}")});
    const SceneDescription s = loadScene(scene.string());
    EXPECT_EQ(s.parts[1].geometry.meshFile, (dir.path() / "part.stl").string());
    EXPECT_EQ(s.parts[1].geometry.meshUnit, 0.001);
}

}  // namespace
}  // namespace handson
