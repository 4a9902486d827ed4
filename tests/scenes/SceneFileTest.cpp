// Scene and task files: a complete file loads; every kind of mistake is refused whole, with
// its own message naming the file, line, column and field.

#include <handson/core/TaskRunner.h>
#include <handson/scenes/Scene.h>
#include <handson/scenes/SceneInstance.h>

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
         "mass, density, friction, pose, colour, thread, tool"},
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

TEST(SceneFile, AByteOrderMarkIsAcceptedAndBadUtf8IsLocated) {
    const std::string s = kScene;
    EXPECT_EQ(errorOf("\xEF\xBB\xBF" + s), "") << "editors write a BOM: it is accepted";
    EXPECT_EQ(parseScene("\xEF\xBB\xBF" + s, "scene.json").name, "test-bench");
    struct Case {
        const char* what;
        std::string text, expected;
    };
    const std::vector<Case> cases = {
        {"a BOM inside", replaced(s, "\"version\": 1", "\"version\": \xEF\xBB\xBF 1"),
         "scene.json:3:14: a UTF-8 byte-order mark inside the document (only its very start may "
         "have one)"},
        {"a lone continuation byte", replaced(s, "\"Test bench\"", "\"Test \x80 bench\""),
         "scene.json:5:18: invalid UTF-8 in a string (byte \\x80)"},
        {"a character cut short", replaced(s, "\"Test bench\"", "\"Test \xC3 bench\""),
         "scene.json:5:18: invalid UTF-8 in a string (a character cut short)"},
        {"an overlong slash", replaced(s, "\"Test bench\"", "\"Test \xE0\x80\xAF bench\""),
         "scene.json:5:18: invalid UTF-8 in a string (an overlong form or a surrogate)"},
        {"an encoded surrogate", replaced(s, "\"Test bench\"", "\"Test \xED\xA0\x80 bench\""),
         "scene.json:5:18: invalid UTF-8 in a string (an overlong form or a surrogate)"},
        {"a lone surrogate escape", replaced(s, "\"Test bench\"", "\"Test \\uD800 bench\""),
         "scene.json:5:24: a high surrogate \\u escape without its low half"},
        {"a lone low surrogate escape", replaced(s, "\"Test bench\"", "\"Test \\uDC00\""),
         "scene.json:5:24: a \\u escape of a lone low surrogate is not a character"},
        {"a backslash at the very end", "{\"name\": \"abc\\",
         "scene.json:1:15: the file ends inside a string, after a backslash"},
        {"a raw byte where a value belongs", replaced(s, "\"version\": 1", "\"version\": \xFF"),
         "scene.json:3:14: expected a value, found '\\xFF'"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        EXPECT_EQ(errorOf(c.text), c.expected);
    }
    // good UTF-8 (Chinese, an emoji, an escaped pair) is kept as it is
    const SceneDescription ok =
        parseScene(replaced(s, "\"Test bench\"",
                            "\"\xE8\xA3\x85\xE9\x85\x8D \xF0\x9F\x94\xA7 \\uD83D\\uDD27\""),
                   "scene.json");
    EXPECT_EQ(ok.title, "\xE8\xA3\x85\xE9\x85\x8D \xF0\x9F\x94\xA7 \xF0\x9F\x94\xA7");
}

TEST(SceneFile, MillionsOfKeysAreCheckedForDuplicatesInLinearTime) {
    // 3.7 M keys in one object (about 50 MB): the duplicate at the very end is found, located.
    // A quadratic check would take hours here; the test's time limit is what catches it.
    constexpr int kKeys = 3'700'000;
    std::string text =
        "{\"format\": \"handson-scene\", \"version\": 1, \"name\": \"big\",\n"
        "\"description\": \"x\", \"junk\": {";
    text.reserve(52'000'000);
    for (int i = 0; i < kKeys; ++i) {
        text += "\"k";
        text += std::to_string(i);
        text += "\": 1,";
    }
    text += "\n\"k17\": 2}}";
    EXPECT_GT(text.size(), 45'000'000u);
    EXPECT_EQ(errorOf(text), "scene.json:3:1: k17: the key appears twice in this object");
}

TEST(SceneFile, TooManyPartsForThePhysicsAreRefusedWhereTheyAreListed) {
    std::string text =
        "{\"format\": \"handson-scene\", \"version\": 1, \"name\": \"crowd\",\n\"parts\": [";
    for (int i = 0; i < 16400; ++i) {
        text += std::string(i ? "," : "") + "{\"id\": \"p" + std::to_string(i) +
                "\", \"shape\": {\"type\": \"box\"}, \"mass\": 0.1}";
    }
    text += "]}";
    EXPECT_EQ(errorOf(text),
              "scene.json:2:10: parts: a scene holds at most 10000 parts and "
              "fixtures together; this one has 16400");
}

// A fastening scene: a bolt with its thread into a tapped hole of a fixture, a torque wrench,
// the three fastening steps; and what a mistake in them says.
const char* kFastening = R"({
  "format": "handson-scene",
  "version": 1,
  "name": "fastening",
  "parts": [
    {"id": "bolt", "shape": {"type": "hex_bolt", "length": 0.02}, "density": 7850,
     "pose": {"position": [0, 0.06, 0]},
     "thread": {"size": "M8", "length_mm": 12, "into": "hole", "in": "block",
                "running_torque_nm": 0.2, "seat_stiffness_nm_per_deg": 0.5}},
    {"id": "wrench", "shape": {"type": "box", "width": 0.3, "height": 0.02, "depth": 0.03},
     "mass": 0.5, "pose": {"position": [0.3, 0.01, 0]},
     "tool": {"kind": "torque-wrench", "size_mm": 13, "lever_mm": 280, "setting_nm": 25,
              "drive_point_mm": [-140, -10, 0]}}
  ],
  "fixtures": [
    {"id": "block", "shape": {"type": "box", "width": 0.1, "height": 0.04, "depth": 0.1},
     "pose": {"position": [0, 0.02, 0]}}
  ],
  "targets": [
    {"id": "hole", "pose": {"position": [0, 0.04, 0]}, "tolerance_mm": 2}
  ],
  "tasks": [
    {"id": "fit", "title": "Fit the bolt", "time_limit_s": 120,
     "steps": [
       {"id": "in", "instruction": "Thread the bolt in by hand", "part": "bolt", "action": "thread"},
       {"id": "torque", "instruction": "Torque it to 25 N·m", "part": "bolt", "action": "tighten",
        "torque_nm": 25, "tolerance_percent": 4, "tool": "torque-wrench", "after": ["in"]},
       {"id": "out", "instruction": "Take it out again", "part": "bolt", "action": "loosen",
        "after": ["torque"]}
     ]}
  ]
}
)";

TEST(SceneFile, FastenersToolsAndFasteningStepsAreRead) {
    const SceneDescription s = parseScene(kFastening, "fastening.json");
    const SceneObject& bolt = s.parts[0];
    ASSERT_TRUE(bolt.thread.has_value());
    EXPECT_DOUBLE_EQ(bolt.thread->thread.pitch, 0.00125);
    EXPECT_DOUBLE_EQ(bolt.thread->threadLength, 0.012);
    EXPECT_DOUBLE_EQ(bolt.thread->driveSize, 0.013) << "an M8 hex head, from ISO 272";
    EXPECT_NEAR(bolt.thread->seatStiffness, 0.5 * 180.0 / 3.14159265358979323846, 1e-9);
    EXPECT_EQ(bolt.threadInto, "hole");
    EXPECT_EQ(bolt.threadIn, "block");
    ASSERT_TRUE(s.parts[1].tool.has_value());
    EXPECT_EQ(s.parts[1].tool->kind, ToolKind::TorqueWrench);
    EXPECT_DOUBLE_EQ(s.parts[1].tool->setting, 25.0);
    EXPECT_DOUBLE_EQ(s.parts[1].tool->lever, 0.28);
    const Task& t = s.tasks[0];
    EXPECT_EQ(t.steps[0].action, StepAction::Thread);
    EXPECT_EQ(t.steps[1].action, StepAction::Tighten);
    EXPECT_DOUBLE_EQ(t.steps[1].torque, 25.0);
    EXPECT_DOUBLE_EQ(t.steps[1].torqueTolerance, 0.04);
    EXPECT_EQ(t.steps[1].tool, ToolKind::TorqueWrench);
    EXPECT_EQ(t.steps[2].action, StepAction::Loosen);
}

TEST(SceneFile, FasteningMistakesAreLocated) {
    const std::string text = kFastening;
    const auto says = [&](const std::string& from, const std::string& to, const std::string& field,
                          const std::string& what) {
        const std::string e = errorOf(replaced(text, from, to), "fastening.json");
        EXPECT_NE(e.find(field), std::string::npos) << e;
        EXPECT_NE(e.find(what), std::string::npos) << e;
        EXPECT_NE(e.find("fastening.json:"), std::string::npos) << e;
    };
    says("\"size\": \"M8\"", "\"size\": \"M7\"", "parts[0].thread.size", "coarse pitch");
    says("\"size\": \"M8\"", "\"size\": \"8\"", "parts[0].thread.size", "starts with M");
    says("\"into\": \"hole\"", "\"into\": \"nowhere\"", "parts[0].thread.into", "no target");
    says("\"in\": \"block\"", "\"in\": \"table\"", "parts[0].thread.in", "no part or fixture");
    says("\"length_mm\": 12", "\"length_mm\": -2", "parts[0].thread.length_mm", "positive");
    says("\"kind\": \"torque-wrench\"", "\"kind\": \"hammer\"", "parts[1].tool.kind",
         "unknown tool");
    says("\"setting_nm\": 25,", "", "parts[1].tool.setting_nm", "missing");
    says("\"tool\": \"torque-wrench\", \"after\"", "\"tool\": \"mallet\", \"after\"",
         "tasks[0].steps[1].tool", "unknown tool");
    says("\"torque_nm\": 25, ", "", "tasks[0].steps[1].torque_nm", "missing");
    says("\"action\": \"thread\"", "\"action\": \"screw\"", "tasks[0].steps[0].action",
         "\"tighten\"");
    // a fastening step on a part without a thread
    says("\"part\": \"bolt\", \"action\": \"thread\"",
         "\"part\": \"wrench\", \"action\": \"thread\"", "tasks[0].steps[0].action",
         "has no \"thread\"");
    // a bolt fitted (in service) must stand in its feature
    says("\"seat_stiffness_nm_per_deg\": 0.5}",
         "\"seat_stiffness_nm_per_deg\": 0.5, \"fitted_nm\": 20}", "parts[0].thread.fitted_nm",
         "20.0 mm and 0.0 degrees from target \"hole\"");
    says("\"seat_stiffness_nm_per_deg\": 0.5}",
         "\"seat_stiffness_nm_per_deg\": 0.5, \"fitted_nm\": -3}", "parts[0].thread.fitted_nm",
         "-3");
    // a fixture has no thread
    says("\"pose\": {\"position\": [0, 0.02, 0]}}",
         "\"pose\": {\"position\": [0, 0.02, 0]}, \"thread\": {}}", "fixtures[0]", "unknown field");
}

TEST(SceneFile, AFasteningSceneBuildsItsJointAndToolAndItsTaskRuns) {
    const SceneDescription d = parseScene(kFastening, "fastening.json");
    SceneInstance scene(d);
    Simulation& sim = scene.simulation();
    ASSERT_EQ(sim.fastening().joints(), 1);
    ASSERT_EQ(sim.fastening().tools(), 1);
    EXPECT_EQ(sim.fastening().fastener(0), scene.part("bolt").simId);
    EXPECT_EQ(sim.fastening().toolPart(0), scene.part("wrench").simId);
    EXPECT_EQ(sim.fastening().thread(0).phase, ThreadPhase::Free);
    {
        // fitted: the same bolt in service, standing in its hole, seated at 20 N·m
        SceneDescription fitted = parseScene(
            replaced(
                replaced(kFastening, "\"position\": [0, 0.06, 0]", "\"position\": [0, 0.04, 0]"),
                "\"seat_stiffness_nm_per_deg\": 0.5}",
                "\"seat_stiffness_nm_per_deg\": 0.5, \"fitted_nm\": 20}"),
            "fastening.json");
        ASSERT_TRUE(fitted.parts[0].threadFitted.has_value());
        EXPECT_DOUBLE_EQ(*fitted.parts[0].threadFitted, 20.0);
        SceneInstance in(fitted);
        EXPECT_EQ(in.simulation().fastening().thread(0).phase, ThreadPhase::Seated);
        EXPECT_DOUBLE_EQ(in.simulation().fastening().thread(0).peakTorque, 20.0);
        EXPECT_NEAR(in.simulation().physics().pose(in.part("bolt").simId).position.y(), 0.04,
                    0.001);
    }
    // the task's fastening steps are accepted by the runner (their part has a thread)
    TaskRunner runner(d.tasks[0], d.targets, scene.movableParts(), sim);
    EXPECT_EQ(runner.currentStep(), 0);
    // a fastening step on a part the runner has no thread for is refused
    Task wrong = d.tasks[0];
    wrong.steps[0].part = "wrench";
    EXPECT_THROW(TaskRunner(wrong, d.targets, scene.movableParts(), sim), std::invalid_argument);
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
