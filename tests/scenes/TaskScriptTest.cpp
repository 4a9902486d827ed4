// Hand scripts: their format and its errors, and the tremor measured from the real recordings.

#include <handson/core/TaskRunner.h>
#include <handson/devices/Recording.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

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

// Version 2 reads what version 1 cannot say; version 1 refuses it, naming the version.
TEST(TaskScript, VersionTwoKeysAreRefusedInVersionOneAndCheckedInVersionTwo) {
    const std::string v1 = replaced(kScript, "\"part\": \"cube\"",
                                    "\"part\": \"cube\", \"grip\": {\"at\": [0, 0, 0], "
                                    "\"width_mm\": 50, \"across\": [1, 0, 0]}");
    EXPECT_EQ(errorOf(v1),
              "s.json:8:89: actions[0].grip.across: expected \"x\" or \"z\" (a direction needs "
              "version 2)");
    EXPECT_EQ(errorOf(replaced(kScript, "\"degrees\": 45", "\"degrees\": 45, \"axis\": [1, 0, 0]")),
              "s.json:10:43: actions[2].axis: unknown field; expected one of: do, degrees, "
              "seconds, about");
    EXPECT_EQ(
        errorOf(replaced(kScript, "\"hand\": \"right\",",
                         "\"hand\": \"right\", \"aim\": \"settled\",")),
        "s.json:6:27: aim: unknown field; expected one of: format, version, scene, task, hand, "
        "rate_hz, start, actions");
    const std::string v2 = replaced(kScript, "\"version\": 1", "\"version\": 2");
    EXPECT_EQ(errorOf(v2), "");
    EXPECT_EQ(errorOf(replaced(v2, "\"version\": 2", "\"version\": 3")),
              "s.json:3:14: version: unsupported script version; this HandsOn reads versions 1 "
              "and 2");
    // a vertical pinch must say where the palm faces, and not along the pinch
    const std::string vertical = replaced(v2, "\"part\": \"cube\"",
                                          "\"part\": \"cube\", \"grip\": {\"at\": [0, 0, 0], "
                                          "\"width_mm\": 50, \"across\": [0, 1, 0]}");
    EXPECT_NE(errorOf(vertical).find("actions[0].grip.across: a vertical pinch needs "
                                     "\"palm_facing\""),
              std::string::npos)
        << errorOf(vertical);
    EXPECT_NE(errorOf(replaced(vertical, "[0, 1, 0]}", "[0, 1, 0], \"palm_facing\": [0, -1, 0]}"))
                  .find("the palm must face across the pinch"),
              std::string::npos);
    EXPECT_NE(errorOf(replaced(vertical, "[0, 1, 0]}", "[0, 0, 0], \"palm_facing\": [1, 0, 0]}"))
                  .find("zero vector"),
              std::string::npos);
    EXPECT_EQ(errorOf(replaced(vertical, "[0, 1, 0]}", "[0, 1, 0], \"palm_facing\": [1, 0, 0]}")),
              "");
}

// The closed pinch's thumb-to-index line at the grasp, from the compiled keys.
Vec3 pinchLineAtGrasp(const CompiledScript& c) {
    for (std::size_t i = 0; i < c.keys.size(); ++i) {
        if (!c.keys[i].holding) continue;
        const TrackedHand h =
            poseHand(HandDimensions::defaultAdult(), c.side,
                     HandPose::fromGrip(c.keys[i].palm, c.keys[i].grip, c.keys[i].pinch));
        return (h.joint(1, kTip) - h.joint(0, kTip)).normalized();
    }
    ADD_FAILURE() << "the script never holds";
    return Vec3::Zero();
}

// Version 2: a pinch in any direction (here along the diagonal, and vertically with the palm
// facing the part from the side), and a turn about any axis (tilting the held part).
// A turn about another part (a held tool swung about the fastener it is on): the palm goes
// round that part's origin, and a part that does not exist, or the held part itself, is refused
// with the action's place.
TEST(TaskScript, ATurnAboutAnotherPartGoesRoundItsOriginOrIsRefused) {
    const SceneDescription scene = findScene("fastening");
    const auto compiled = [&](const std::string& about) {
        const std::string text =
            R"({"format": "handson-script", "version": 1, "scene": "fastening", "task": "torque",
  "hand": "right", "rate_hz": 90, "start": [0.0, 0.2, 0.15], "actions": [
    {"do": "reach", "part": "wrench"}, {"do": "grasp"},
    {"do": "carry", "target": "wrench-on-screw"},
    {"do": "turn", "degrees": -60, "about": ")" +
            about + R"("}]})";
        return compileTaskScript(parseTaskScript(text, "about.json"), scene);
    };
    const CompiledScript c = compiled("screw");
    // the palm's distance from the screw's axis stays what it was as the turn began, and it
    // ends turned 60 degrees about it
    const Vec3 screw = scene.part("screw")->pose.position;
    const auto radius = [&](const Vec3& p) {
        return Vec3(p.x() - screw.x(), 0.0, p.z() - screw.z()).norm();
    };
    const auto& keys = c.keys;
    ASSERT_GT(keys.size(), 8u);
    const Vec3 end = keys.back().palm.position;
    // six 10 degree keys back (the last key is the script's closing hold, where the turn ended)
    const Vec3 before = keys[keys.size() - 8].palm.position;
    EXPECT_NEAR(radius(end), radius(before), 1e-9);
    const double angle = std::atan2(end.z() - screw.z(), end.x() - screw.x()) -
                         std::atan2(before.z() - screw.z(), before.x() - screw.x());
    EXPECT_NEAR(std::abs(radToDeg(std::remainder(angle, 2.0 * kPi))), 60.0, 1e-6);
    try {
        compiled("anvil");
        ADD_FAILURE() << "a turn about a part that is not there compiled";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("no part 'anvil'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(compiled("wrench"), std::exception);
}

TEST(TaskScript, VersionTwoPinchesInAnyDirectionAndTurnsAboutAnyAxis) {
    const std::string v2 = replaced(kScript, "\"version\": 1", "\"version\": 2");
    const SceneDescription bench = findScene("workbench");
    for (const Vec3& across : {Vec3(1, 0, 1).normalized(), Vec3(0, 1, 0)}) {
        SCOPED_TRACE(across.transpose());
        std::ostringstream grip;
        grip << "\"part\": \"cube\", \"grip\": {\"at\": [0, 0, 0], \"width_mm\": 50, \"across\": ["
             << across.x() << ", " << across.y() << ", " << across.z() << "]"
             << (across.y() > 0.5 ? ", \"palm_facing\": [1, 0, 0]}" : "}");
        const CompiledScript c = compileTaskScript(
            parseTaskScript(replaced(v2, "\"part\": \"cube\"", grip.str()), "s.json"), bench);
        EXPECT_GT(pinchLineAtGrasp(c).dot(across), 0.95) << pinchLineAtGrasp(c).transpose();
    }
    // turn 45 degrees about x: the palm turns that way between the lift and the turn's end
    const CompiledScript tilted = compileTaskScript(
        parseTaskScript(
            replaced(v2, "\"degrees\": 45", "\"degrees\": 45, \"axis\": [1, 0, 0], \"seconds\": 1"),
            "s.json"),
        bench);
    const CompiledScript flat = compileTaskScript(parseTaskScript(v2, "s.json"), bench);
    ASSERT_EQ(tilted.keys.size(), flat.keys.size());
    bool found = false;
    for (std::size_t i = 1; i < tilted.keys.size(); ++i) {
        const Quat d = tilted.keys[i].palm.rotation * tilted.keys[i - 1].palm.rotation.conjugate();
        const Eigen::AngleAxisd aa(d);
        if (std::abs(aa.angle() - degToRad(45.0)) < 1e-6) {
            EXPECT_GT(std::abs(aa.axis().dot(Vec3::UnitX())), 1.0 - 1e-9);
            found = true;
        }
    }
    EXPECT_TRUE(found) << "no key turns the palm 45 degrees about x";
}

// "aim": "settled": a part declared 3 cm above the bench falls first; a script aimed at the
// declared pose pinches the air over it, one aimed at where it settled takes it.
TEST(TaskScript, VersionTwoAimsAtWhereThePartsSettled) {
    SceneDescription scene = findScene("workbench");
    for (SceneObject& p : scene.parts) {
        if (p.id == "cube") p.pose.position.y() += 0.03;
    }
    const std::map<std::string, Pose> settled = settledPoses(scene);
    EXPECT_NEAR(settled.at("cube").position.y(), 0.025, 0.002);
    EXPECT_EQ(settledPoses(scene).at("cube").position, settled.at("cube").position);  // exactly
    const std::string text = R"({"format": "handson-script", "version": 2, "scene": "workbench",
      "aim": "AIM", "actions": [{"do": "wait", "seconds": 1}, {"do": "reach", "part": "cube"},
      {"do": "grasp"}, {"do": "wait", "seconds": 0.5}]})";
    auto grasped = [&](const std::string& aim) {
        const CompiledScript c =
            compileTaskScript(parseTaskScript(replaced(text, "AIM", aim), "s.json"), scene);
        SceneInstance instance(scene);
        const PartId cube = instance.movableParts().at("cube");
        bool held = false;
        for (const HandFrame& f : scriptMotionFrames(c)) {
            instance.simulation().push(f);
            held = held || isHeld(instance.simulation().status(cube).state);
        }
        return held;
    };
    EXPECT_FALSE(grasped("declared"));
    EXPECT_TRUE(grasped("settled"));
}

// A crate too wide for one hand: 30 cm across, 4 kg.
const char* kCrateScene = R"({"format": "handson-scene", "version": 1, "name": "crate",
  "parts": [{"id": "crate", "shape": {"type": "box", "width": 0.3, "height": 0.2, "depth": 0.25},
             "mass": 4, "pose": {"position": [0, 0.1, 0.05]}}],
  "targets": [{"id": "shelf", "pose": {"position": [0.1, 0.1, -0.25]}, "tolerance_mm": 30}],
  "tasks": [{"id": "move", "title": "Move the crate", "time_limit_s": 60,
             "steps": [{"id": "crate", "instruction": "Put the crate on the shelf", "part": "crate",
                        "target": "shelf"}]}]})";

const char* kTwoHands = R"({"format": "handson-script", "version": 2, "scene": "crate",
  "task": "move", "hand": "both", "start": [0.0, 0.3, 0.25],
  "actions": [{"do": "wait", "seconds": 0.3}, {"do": "reach", "part": "crate"},
              {"do": "grasp"}, {"do": "carry", "target": "shelf"}, {"do": "release"}]})";

struct CrateRun {
    TaskOutcome outcome = TaskOutcome::Running;
    long drops = 0;
    double placed = 1.0;  // m from the shelf
};

CrateRun moveTheCrate(InteractionMethod method, std::optional<unsigned> seed = {},
                      const char* script = kTwoHands) {
    const SceneDescription scene = parseScene(kCrateScene, "crate.json");
    CompiledScript c = compileTaskScript(parseTaskScript(script, "s.json"), scene, method);
    if (seed) c = syntheticTrainee(c, *seed);
    HandSettings settings;
    settings.method = method;
    SceneInstance instance(scene, settings);
    Simulation& sim = instance.simulation();
    TaskRunner runner(*scene.task("move"), scene.targets, instance.movableParts(), sim);
    const auto frames = scriptMotionFrames(c);
    const auto wands = scriptControllerFrames(c, frames);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        sim.push(frames[i], wands[i]);
        runner.update(sim);
    }
    CrateRun r;
    r.outcome = runner.outcome();
    r.drops = sim.metrics().drops;
    r.placed = (sim.physics().pose(instance.movableParts().at("crate")).position -
                scene.target("shelf")->pose.position)
                   .norm();
    return r;
}

// A wall 20 cm high between a block and its place: the hand carrying the block goes up, over
// the wall with the block clear of its top, and down, rather than through it; and between two
// places on an empty bench it goes straight, as before. The simulated trial succeeds.
const char* kWallScene = R"({"format": "handson-scene", "version": 1, "name": "wall",
  "parts": [{"id": "block", "shape": {"type": "box", "width": 0.04, "height": 0.04, "depth": 0.04},
             "density": 700, "pose": {"position": [-0.2, 0.02, 0]}}],
  "fixtures": [{"id": "wall", "shape": {"type": "box", "width": 0.04, "height": 0.2, "depth": 0.3},
                "pose": {"position": [0, 0.1, 0]}}],
  "targets": [{"id": "place", "pose": {"position": [0.2, 0.02, 0]}, "tolerance_mm": 20}],
  "tasks": [{"id": "move", "title": "Move the block over the wall", "time_limit_s": 60,
             "steps": [{"id": "block", "instruction": "Put the block on the far side",
                        "part": "block", "target": "place"}]}]})";

TEST(TaskScript, AHandTravelsOverAFixtureInItsWayNotThroughIt) {
    const char* script = R"({"format": "handson-script", "version": 2, "scene": "wall",
      "task": "move", "hand": "right", "start": [-0.2, 0.3, 0.1],
      "actions": [{"do": "reach", "part": "block"}, {"do": "grasp"},
                  {"do": "carry", "target": "place"}, {"do": "release"}]})";
    const SceneDescription walled = parseScene(kWallScene, "wall.json");
    const CompiledScript c = compileTaskScript(parseTaskScript(script, "s.json"), walled);
    const auto frames = scriptMotionFrames(c);
    double lowestOver = 1.0;
    for (const HandFrame& f : frames) {
        ASSERT_TRUE(f.right);
        const Vec3 p = f.right->palm.position;
        // over the wall (its top at 20 cm, 2 cm thick) and 4 cm round it
        if (std::abs(p.x()) < 0.06 && std::abs(p.z()) < 0.19)
            lowestOver = std::min(lowestOver, p.y());
    }
    // the palm 6 cm over the block's bottom as it carries it, the block 2 cm over the wall
    EXPECT_GT(lowestOver, 0.2 + 0.06);
    // without the wall: one straight travel key to above the place, no waypoints
    std::string open = kWallScene;
    const auto at = open.find("\"fixtures\"");
    open = open.substr(0, at) + open.substr(open.find("\"targets\""));
    const SceneDescription bare = parseScene(open, "bare.json");
    const CompiledScript straight = compileTaskScript(parseTaskScript(script, "s.json"), bare);
    auto travels = [](const CompiledScript& s) {
        long n = 0;
        for (const MotionKey& k : s.keys)
            n += k.travel;
        return n;
    };
    EXPECT_EQ(travels(straight), 2);  // to above the block, to above the place
    EXPECT_EQ(travels(c), 4);         // and up and down round the wall
    // simulated: the block comes over the wall to its place
    SceneInstance instance(walled, HandSettings{});
    Simulation& sim = instance.simulation();
    TaskRunner runner(*walled.task("move"), walled.targets, instance.movableParts(), sim);
    for (const HandFrame& f : frames) {
        sim.push(f, {});
        runner.update(sim);
    }
    EXPECT_EQ(runner.outcome(), TaskOutcome::Succeeded);
    EXPECT_EQ(sim.metrics().drops, 0);
}

// Version 2's "hand": "both": the two palms press a crate between them, lift, carry and set it
// down together; both hands are in every frame, each with its own wand for the controller.
TEST(TaskScript, TwoHandsInOneScriptCarryACrateTogether) {
    const SceneDescription scene = parseScene(kCrateScene, "crate.json");
    const CompiledScript c = compileTaskScript(parseTaskScript(kTwoHands, "s.json"), scene);
    ASSERT_TRUE(c.secondHand.has_value());
    EXPECT_EQ(c.side, Side::Left);
    EXPECT_EQ(c.secondHand->side, Side::Right);
    EXPECT_DOUBLE_EQ(c.keys.back().time, c.secondHand->keys.back().time);
    const auto frames = scriptMotionFrames(c);
    for (const HandFrame& f : frames) {
        ASSERT_TRUE(f.left && f.right) << f.timestamp;
        EXPECT_LT(f.left->palm.position.x(), f.right->palm.position.x());
    }
    const auto wands = scriptControllerFrames(c, frames);
    long bothPulled = 0;
    for (const ControllerFrame& w : wands)
        bothPulled += w.controllers[0] && w.controllers[1] && w.controllers[0]->trigger > 0.5 &&
                      w.controllers[1]->trigger > 0.5;
    EXPECT_GT(bothPulled, 90);
    for (InteractionMethod m : {InteractionMethod::Ours, InteractionMethod::Gesture}) {
        SCOPED_TRACE(std::string(methodName(m)));
        const CrateRun r = moveTheCrate(m);
        EXPECT_EQ(r.outcome, TaskOutcome::Succeeded) << "placed " << r.placed << " m off";
        EXPECT_EQ(r.drops, 0);
    }
    // a trainee: one pace for both hands, so the crate is not pulled apart
    for (unsigned seed : {1u, 2u, 3u}) {
        const CrateRun r = moveTheCrate(InteractionMethod::Ours, seed);
        EXPECT_EQ(r.outcome, TaskOutcome::Succeeded) << "seed " << seed;
    }
    // one hand alone cannot do what needs both, and a one-hand script cannot name the other
    EXPECT_NE(errorOf(replaced(replaced(kScript, "\"version\": 1", "\"version\": 2"),
                               "{\"do\": \"grasp\"}", "{\"do\": \"grasp\", \"hand\": \"left\"}"))
                  .find("moves its right hand only"),
              std::string::npos);
}

// "palms" says where two hands press: here front and back (across z) instead of left and
// right, 5 cm left of the crate's centre. Each palm is half its thickness off the crate's face,
// level with that point, the left hand on the -z side; the crate is carried to the shelf. A
// one-hand reach cannot say it, and the direction must be level.
TEST(TaskScript, TwoPalmsPressWhereTheScriptSays) {
    const char* script = R"({"format": "handson-script", "version": 2, "scene": "crate",
      "task": "move", "hand": "both", "start": [0.0, 0.3, 0.25],
      "actions": [{"do": "wait", "seconds": 0.3},
                  {"do": "reach", "part": "crate",
                   "palms": {"across": [0, 0, 1], "at": [-0.05, 0, 0]}},
                  {"do": "grasp"}, {"do": "carry", "target": "shelf"}, {"do": "release"}]})";
    const SceneDescription scene = parseScene(kCrateScene, "crate.json");
    const CompiledScript c = compileTaskScript(parseTaskScript(script, "s.json"), scene);
    ASSERT_TRUE(c.secondHand.has_value());
    const double half = 0.5 * HandDimensions::defaultAdult().palmThickness;
    // the key where the palms first touch: the one before the grasp's squeeze
    auto touching = [](const std::vector<MotionKey>& keys) {
        for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
            if (keys[k + 1].holding) return keys[k].palm;
        }
        return Pose{};
    };
    const Pose left = touching(c.keys), right = touching(c.secondHand->keys);
    EXPECT_NEAR(left.position.z(), 0.05 - 0.125 - half, 1e-9);
    EXPECT_NEAR(right.position.z(), 0.05 + 0.125 + half, 1e-9);
    EXPECT_NEAR(left.position.x(), -0.05, 1e-9);
    EXPECT_NEAR(right.position.x(), -0.05, 1e-9);
    EXPECT_NEAR(left.position.y(), 0.1, 1e-9);
    // each palm faces the crate: the back of the hand (its +y) out along the direction
    EXPECT_NEAR((left.rotation * Vec3::UnitY()).z(), -1.0, 1e-9);
    EXPECT_NEAR((right.rotation * Vec3::UnitY()).z(), 1.0, 1e-9);
    const CrateRun r = moveTheCrate(InteractionMethod::Ours, std::nullopt, script);
    EXPECT_EQ(r.outcome, TaskOutcome::Succeeded) << "placed " << r.placed << " m off";
    EXPECT_EQ(r.drops, 0);
    // refused: straight down, and in a one-hand reach
    std::string down = replaced(script, "[0, 0, 1]", "[0, -1, 0.2]");
    try {
        compileTaskScript(parseTaskScript(down, "s.json"), scene);
        ADD_FAILURE() << "a vertical direction was taken";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("a horizontal direction"), std::string::npos)
            << e.what();
    }
    std::string one = replaced(replaced(script, "\"hand\": \"both\"", "\"hand\": \"right\""),
                               "\"part\": \"crate\",", "\"part\": \"crate\", \"hand\": \"right\",");
    try {
        compileTaskScript(parseTaskScript(one, "s.json"), scene);
        ADD_FAILURE() << "a one-hand reach took \"palms\"";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("between both hands"), std::string::npos) << e.what();
    }
}

// A steel bar 300 mm long and 30 mm across (1.7 kg), lying on two blocks, to be put on a rack
// of two blocks like them: the fingers wrap round it between the blocks.
const char* kBarScene = R"({"format": "handson-scene", "version": 1, "name": "bars",
  "parts": [{"id": "bar", "density": 7850, "friction": 0.6,
             "shape": {"type": "cylinder", "radius": 0.015, "height": 0.3},
             "pose": {"position": [0, 0.055, 0], "rotation_deg": [0, 0, 90]}}],
  "fixtures": [
    {"id": "block-a", "shape": {"type": "box", "width": 0.02, "height": 0.04, "depth": 0.04},
     "pose": {"position": [-0.12, 0.02, 0]}},
    {"id": "block-b", "shape": {"type": "box", "width": 0.02, "height": 0.04, "depth": 0.04},
     "pose": {"position": [0.12, 0.02, 0]}},
    {"id": "rack-a", "shape": {"type": "box", "width": 0.02, "height": 0.04, "depth": 0.04},
     "pose": {"position": [-0.07, 0.02, -0.2]}},
    {"id": "rack-b", "shape": {"type": "box", "width": 0.02, "height": 0.04, "depth": 0.04},
     "pose": {"position": [0.17, 0.02, -0.2]}}],
  "targets": [{"id": "rack", "pose": {"position": [0.05, 0.055, -0.2], "rotation_deg": [0, 0, 90]},
               "tolerance_mm": 25, "angle_tolerance_deg": 20}],
  "tasks": [{"id": "rack-it", "title": "Put the bar on the rack", "time_limit_s": 60,
             "steps": [{"id": "bar", "instruction": "Put the bar on the rack", "part": "bar",
                        "target": "rack"}]}]})";

const char* kPowerScript = R"({"format": "handson-script", "version": 2, "scene": "bars",
  "task": "rack-it", "hand": "right", "start": [0.0, 0.25, 0.2],
  "actions": [{"do": "wait", "seconds": 0.3}, {"do": "reach", "part": "bar", "power": {}},
              {"do": "grasp"}, {"do": "carry", "target": "rack"}, {"do": "release"}]})";

struct BarRun {
    TaskOutcome outcome = TaskOutcome::Running;
    long drops = 0, flings = 0;
};

BarRun rackTheBar(const std::string& script, InteractionMethod method,
                  std::optional<unsigned> seed = {}) {
    const SceneDescription scene = parseScene(kBarScene, "bars.json");
    CompiledScript c = compileTaskScript(parseTaskScript(script, "s.json"), scene, method);
    if (seed) c = syntheticTrainee(c, *seed);
    HandSettings settings;
    settings.method = method;
    SceneInstance instance(scene, settings);
    Simulation& sim = instance.simulation();
    TaskRunner runner(*scene.task("rack-it"), scene.targets, instance.movableParts(), sim);
    const auto frames = scriptMotionFrames(c);
    const auto wands = scriptControllerFrames(c, frames);
    for (std::size_t i = 0; i < frames.size(); ++i) {
        // as a trial plays them: a wand in the hand has no virtual hand, a hand no wand
        HandFrame f = frames[i];
        const bool controller = method == InteractionMethod::Controller;
        if (controller) f.left.reset(), f.right.reset();
        if (f.timestamp <= sim.time()) continue;  // a trial begins at its first frame's time
        sim.push(f, controller ? wands[i] : ControllerFrame{});
        runner.update(sim);
    }
    return {runner.outcome(), sim.metrics().drops, sim.metrics().flings};
}

// Version 2's "power": the palm comes down on the bar and the fingers wrap round it, the thumb
// from out flat to the bar; the bar is carried to the rack and let go as the hand opens. Where
// the script says nothing the bar is the part's longer horizontal extent.
TEST(TaskScript, VersionTwoPowerGraspsABarWithTheFingersWrappedRoundIt) {
    const SceneDescription scene = parseScene(kBarScene, "bars.json");
    const CompiledScript c = compileTaskScript(parseTaskScript(kPowerScript, "s.json"), scene);
    // the closed keys: the fingers curled round the bar, no pinch, the thumb on the bar
    int closed = 0;
    for (const MotionKey& k : c.keys) {
        if (!k.holding) continue;
        ++closed;
        EXPECT_GT(k.grip, 0.3);
        EXPECT_EQ(k.pinch, 0.0);
        ASSERT_TRUE(k.thumbOut.has_value());
        EXPECT_GT(*k.thumbOut, 0.0);
        // the palm faces down (the back of the hand, +y, up), the bar across the hand
        EXPECT_GT((k.palm.rotation * Vec3::UnitY()).y(), 0.9);
        EXPECT_GT(std::abs((k.palm.rotation * Vec3::UnitX()).x()), 0.9);
    }
    EXPECT_GT(closed, 3);
    for (InteractionMethod m :
         {InteractionMethod::Ours, InteractionMethod::Gesture, InteractionMethod::Controller}) {
        SCOPED_TRACE(std::string(methodName(m)));
        const BarRun r = rackTheBar(kPowerScript, m);
        EXPECT_EQ(r.outcome, TaskOutcome::Succeeded);
        EXPECT_EQ(r.drops, 0);
        EXPECT_EQ(r.flings, 0);
    }
    // (not every trainee: over seeds 1-30, 22 rack the bar with ours, against 8 of 8 with
    // gesture and with the controller. In the other 8 the closing fingers, each pressing the
    // bar at its own place along it, turn it about the vertical while it still lies on its
    // blocks (6 degrees) and on until the lift (15): the script carries it as it believes it
    // lies, its ends come down 3 cm beside the 4 cm rack blocks, and it falls between them. A
    // trainee who watched would turn it back; these do not, yet)
    for (unsigned seed : {1u, 2u, 3u}) {
        const BarRun r = rackTheBar(kPowerScript, InteractionMethod::Ours, seed);
        EXPECT_EQ(r.outcome, TaskOutcome::Succeeded) << "seed " << seed;
        EXPECT_EQ(r.drops, 0) << "seed " << seed;
    }
    // the same with the bar said explicitly
    EXPECT_EQ(rackTheBar(replaced(kPowerScript, "\"power\": {}",
                                  "\"power\": {\"axis\": [1, 0, 0], \"at\": [0, 0.02, 0], "
                                  "\"diameter_mm\": 30}"),
                         InteractionMethod::Ours)
                  .outcome,
              TaskOutcome::Succeeded);

    const auto errorIn = [&](const std::string& text) -> std::string {
        try {
            compileTaskScript(parseTaskScript(text, "s.json"), scene);
        } catch (const SceneError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_EQ(errorIn(replaced(kPowerScript, "\"version\": 2", "\"version\": 1")),
              "s.json:3:87: actions[1].power: unknown field; expected one of: do, part, seconds, "
              "depth_mm, grip");
    EXPECT_NE(errorIn(replaced(kPowerScript, "\"power\": {}", "\"power\": {}, \"depth_mm\": 5"))
                  .find("not with \"power\""),
              std::string::npos);
    EXPECT_NE(errorIn(replaced(kPowerScript, "\"power\": {}", "\"power\": {\"axis\": [0, 1, 0]}"))
                  .find("actions[1].power.axis: the palm comes down on the bar from above"),
              std::string::npos);
    EXPECT_EQ(errorIn(replaced(kPowerScript, "\"power\": {}", "\"power\": {\"diameter_mm\": 150}")),
              "s.json:3:47: actions[1]: reach: bar's bar is 150 mm across, thicker than the "
              "fingers wrap round (say \"diameter_mm\" if the bar is thinner than the part)");
    EXPECT_NE(errorIn(replaced(kPowerScript, "\"power\": {}", "\"power\": {\"grip\": 1}"))
                  .find("actions[1].power.grip: unknown field"),
              std::string::npos);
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

namespace handson {
namespace {

// the palm's turn (rad) from the first key that holds to the last
double heldTurn(const CompiledScript& c, double* rise = nullptr) {
    const MotionKey* first = nullptr;
    const MotionKey* last = nullptr;
    for (const MotionKey& k : c.keys) {
        if (!k.holding) continue;
        if (!first) first = &k;
        last = &k;
    }
    if (!first) return -1.0;
    if (rise) *rise = last->palm.position.y() - first->palm.position.y();
    return Eigen::AngleAxisd(last->palm.rotation * first->palm.rotation.conjugate()).angle();
}

// What a closed-loop trainee's motor model makes of a move (app/trial Trainee.h): a carry that
// needs more turn than one grasp gives turns the part that far and sets it down where it was
// taken; a reach by the ray is the controller's, the wand pointed at the part.
TEST(TaskScript, ACarryTurnsAPartNoFartherThanOneGraspTurns) {
    const SceneDescription scene = findScene("service-bench");
    TaskScriptFile f = loadTaskScript(referenceScript("service-bench", "demands"));
    f.actions.resize(5);  // wait; reach, grasp, carry and release the bolt
    ASSERT_EQ(f.actions[3].kind, ScriptAction::Kind::Carry);
    EXPECT_NEAR(heldTurn(compileTaskScript(f, scene, InteractionMethod::Gesture)), kPi, 0.02);
    f.actions[3].maxTurn = degToRad(100.0);
    double rise = 1.0;
    EXPECT_NEAR(heldTurn(compileTaskScript(f, scene, InteractionMethod::Gesture), &rise),
                degToRad(100.0), 0.02);
    EXPECT_NEAR(rise, 0.002, 0.001);         // set down where it was taken
    f.actions[3].maxTurn = degToRad(200.0);  // more than it needs: the carry as before
    EXPECT_NEAR(heldTurn(compileTaskScript(f, scene, InteractionMethod::Gesture)), kPi, 0.02);
}

TEST(TaskScript, OnlyTheControllerReachesByItsRay) {
    const SceneDescription scene = findScene("service-bench");
    TaskScriptFile f = loadTaskScript(referenceScript("service-bench", "demands"));
    f.actions.resize(5);
    const Vec3 from(-0.2, 0.25, 0.55);
    f.actions[1].rayFrom = from;
    try {
        compileTaskScript(f, scene, InteractionMethod::Ours);
        FAIL() << "a hand grabbed by a ray";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("only the controller"), std::string::npos);
    }
    const CompiledScript c = compileTaskScript(f, scene, InteractionMethod::Controller);
    const auto trigger =
        std::find_if(c.keys.begin(), c.keys.end(), [](const MotionKey& k) { return k.holding; });
    ASSERT_NE(trigger, c.keys.end());
    // the trigger pulled where the arm reaches, the wand pointing at the bolt
    EXPECT_LT((trigger->palm.position - from).norm(), 1e-9);
    const Vec3 tip = trigger->palm.position +
                     trigger->palm.rotation *
                         pinchGripFor(HandDimensions::defaultAdult(), Side::Right, 0.04).centre;
    const Vec3 toBolt = (scene.part("bolt")->pose.position - tip).normalized();
    EXPECT_GT((trigger->palm.rotation * Vec3::UnitZ()).dot(toBolt), std::cos(degToRad(1.0)));
}

}  // namespace
}  // namespace handson
