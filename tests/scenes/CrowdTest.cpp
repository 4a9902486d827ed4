// A crowded bench (issue 14's "Crowds"): 30 small library parts on a 55 mm grid, three of them
// taken out of the middle in order, each by a script that names only the part (the compiler
// picks the grip). No neighbour may move more than 3 mm. A scene and a script nobody tuned:
// written here as a new user would write them.
//
// Met by three changes (it was disabled, 2 of 3 steps done, a neighbour pushed 9-26 mm): the
// washer is pinched by its rim now that a particle past a face's edge touches the edge, and the
// compiler places a pinch where the whole hand has room (turned about the vertical, pitched
// fingers-down, opened less; docs/scene-format.md). The furthest neighbour moves 0.1 mm.

#include <handson/core/HandPoser.h>
#include <handson/scenes/Scene.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/TrialRun.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <sstream>

namespace handson {
namespace {

constexpr double kPitch = 0.055;
constexpr int kColumns = 6, kRows = 5;

// One of five small library parts by grid cell, lying as it rests on the bench.
std::string partJson(int column, int row) {
    const double x = (column - 0.5 * (kColumns - 1)) * kPitch;
    const double z = (row - 0.5 * (kRows - 1)) * kPitch;
    std::ostringstream s;
    s << "{\"id\": \"p" << column << row << "\", \"density\": 7850, \"friction\": 0.6, ";
    switch ((column + 2 * row) % 5) {
        case 0:  // a bolt lying on its side
            s << "\"shape\": {\"type\": \"hex_bolt\", \"diameter\": 0.008, \"length\": 0.025, "
                 "\"head_width\": 0.013, \"head_height\": 0.0053}, "
              << "\"pose\": {\"position\": [" << x << ", 0.0068, " << z
              << "], \"rotation_deg\": [0, 0, 90]}}";
            break;
        case 1:
            s << "\"shape\": {\"type\": \"hex_nut\", \"diameter\": 0.008, \"width\": 0.013, "
                 "\"height\": 0.0065}, \"pose\": {\"position\": ["
              << x << ", 0.00325, " << z << "]}}";
            break;
        case 2:
            s << "\"shape\": {\"type\": \"washer\", \"outer_radius\": 0.008, \"inner_radius\": "
                 "0.0043, \"thickness\": 0.0016}, \"pose\": {\"position\": ["
              << x << ", 0.0008, " << z << "]}}";
            break;
        case 3:  // a 20 mm cube
            s << "\"shape\": {\"type\": \"box\", \"width\": 0.02, \"height\": 0.02, \"depth\": "
                 "0.02}, \"pose\": {\"position\": ["
              << x << ", 0.01, " << z << "]}}";
            break;
        default:  // a standing pin
            s << "\"shape\": {\"type\": \"cylinder\", \"radius\": 0.004, \"height\": 0.03}, "
                 "\"pose\": {\"position\": ["
              << x << ", 0.015, " << z << "]}}";
            break;
    }
    return s.str();
}

// The three parts taken, from the grid's inside (each has neighbours on four sides), in order.
const char* const kTaken[] = {"p22", "p32", "p31"};

SceneDescription crowdScene() {
    std::ostringstream s;
    s << "{\"format\": \"handson-scene\", \"version\": 1, \"name\": \"crowd\", "
         "\"bench\": {\"size\": [1.2, 0.04, 0.8]}, \"parts\": [";
    for (int c = 0; c < kColumns; ++c) {
        for (int r = 0; r < kRows; ++r)
            s << (c + r ? ", " : "") << partJson(c, r);
    }
    s << "], \"targets\": [";
    // off the grid, toward the user (+z): each a little above where its part rests
    for (int k = 0; k < 3; ++k) {
        s << (k ? ", " : "") << "{\"id\": \"t" << k << "\", \"pose\": {\"position\": ["
          << (k - 1) * 0.08 << ", 0.02, 0.26]}, \"tolerance_mm\": 40, "
          << "\"angle_tolerance_deg\": 180}";
    }
    s << "], \"tasks\": [{\"id\": \"three\", \"title\": \"Take three parts out\", "
         "\"time_limit_s\": 120, \"steps\": [";
    for (int k = 0; k < 3; ++k) {
        s << (k ? ", " : "") << "{\"id\": \"s" << k << "\", \"instruction\": \"Take " << kTaken[k]
          << " out\", \"part\": \"" << kTaken[k] << "\", \"target\": \"t" << k << "\"}";
    }
    s << "]}]}";
    return parseScene(s.str(), "crowd.json");
}

TaskScriptFile crowdScript() {
    std::ostringstream s;
    s << "{\"format\": \"handson-script\", \"version\": 1, \"scene\": \"crowd\", \"task\": "
         "\"three\", \"hand\": \"right\", \"rate_hz\": 90, \"start\": [0.0, 0.22, 0.3], "
         "\"actions\": [{\"do\": \"wait\", \"seconds\": 0.3}";
    for (int k = 0; k < 3; ++k) {
        s << ", {\"do\": \"reach\", \"part\": \"" << kTaken[k] << "\"}, {\"do\": \"grasp\"}, "
          << "{\"do\": \"carry\", \"target\": \"t" << k << "\"}, {\"do\": \"release\"}";
    }
    s << "]}";
    return parseTaskScript(s.str(), "crowd-script.json");
}

TEST(Crowd, ThreePartsTakenOutOfA55MillimetreGridLeaveTheirNeighboursWhereTheyLie) {
    const SceneDescription scene = crowdScene();
    ASSERT_EQ(scene.parts.size(), 30u);
    const CompiledScript c = compileTaskScript(crowdScript(), scene, InteractionMethod::Ours);
    TrialInput input;
    input.frames = scriptMotionFrames(c);
    // where every part lies once settled (0.3 s, the script's first wait), and the furthest it
    // went from there
    std::map<std::string, Vec3> start;
    std::map<std::string, double> moved;
    std::map<std::string, double> movedAt;  // when it first went 1 mm from where it lay
    const TrialReport r =
        runTrial(scene, "three", input, InteractionMethod::Ours,
                 [&](const SceneInstance& instance, const TaskRunner&) {
                     for (const ScenePart& p : instance.parts()) {
                         if (p.fixture) continue;
                         const Vec3 at = instance.simulation().physics().pose(p.simId).position;
                         if (instance.simulation().time() <= 0.3) {
                             start[p.id] = at;
                             continue;
                         }
                         const double m = (at - start[p.id]).norm();
                         if (m > 0.001 && !movedAt.count(p.id))
                             movedAt[p.id] = instance.simulation().time();
                         moved[p.id] = std::max(moved[p.id], m);
                     }
                 });
    EXPECT_TRUE(r.success) << r.stepsCompleted << " of " << r.stepsTotal << " steps";
    EXPECT_EQ(r.drops, 0);
    EXPECT_EQ(r.flings, 0);
    double worst = 0.0;
    std::string worstId;
    for (const auto& [id, m] : moved) {
        if (m > 0.001)
            std::printf("  %s moved %.2f mm (1 mm by %.2f s)\n", id.c_str(), m * 1000, movedAt[id]);
        if (id == kTaken[0] || id == kTaken[1] || id == kTaken[2]) continue;
        if (m > worst) worst = m, worstId = id;
    }
    std::printf("crowd: furthest neighbour %s moved %.2f mm\n", worstId.c_str(), worst * 1000);
    EXPECT_LE(worst, 0.003) << worstId;
}

// The compiler puts the thumb where there is room: a bolt lying along x, pinched across z, with
// a block 55 mm away on the thumb's usual side (-z) is pinched the other way round (fingers
// pointing the other way), and the block stays put; with the block on the other side, the
// pinch is left as it was. The bolt is carried to its target both times.
TEST(Crowd, APinchPutsItsThumbOnTheSideWithRoom) {
    for (const double blockZ : {-0.055, 0.055}) {
        SCOPED_TRACE(blockZ);
        std::ostringstream s;
        s << "{\"format\": \"handson-scene\", \"version\": 1, \"name\": \"pair\", "
             "\"parts\": [{\"id\": \"bolt\", \"density\": 7850, \"friction\": 0.6, "
             "\"shape\": {\"type\": \"hex_bolt\", \"diameter\": 0.008, \"length\": 0.025, "
             "\"head_width\": 0.013, \"head_height\": 0.0053}, \"pose\": {\"position\": [0, "
             "0.0068, 0], \"rotation_deg\": [0, 0, 90]}}, {\"id\": \"block\", \"density\": "
             "2700, \"friction\": 0.6, \"shape\": {\"type\": \"box\", \"width\": 0.02, "
             "\"height\": 0.02, \"depth\": 0.02}, \"pose\": {\"position\": [0, 0.01, "
          << blockZ
          << "]}}], \"targets\": [{\"id\": \"t\", \"pose\": {\"position\": [0.2, 0.02, "
             "0.1]}, \"tolerance_mm\": 40, \"angle_tolerance_deg\": 180}], \"tasks\": [{\"id\": "
             "\"take\", \"title\": \"Take the bolt\", \"time_limit_s\": 60, \"steps\": [{\"id\": "
             "\"s\", "
             "\"instruction\": \"Take the bolt\", \"part\": \"bolt\", \"target\": \"t\"}]}]}";
        const SceneDescription scene = parseScene(s.str(), "pair.json");
        const TaskScriptFile script = parseTaskScript(
            "{\"format\": \"handson-script\", \"version\": 1, \"scene\": \"pair\", "
            "\"task\": \"take\", \"hand\": \"right\", \"rate_hz\": 90, \"start\": [0.0, "
            "0.22, 0.3], \"actions\": [{\"do\": \"wait\", \"seconds\": 0.3}, {\"do\": "
            "\"reach\", \"part\": \"bolt\"}, {\"do\": \"grasp\"}, {\"do\": \"carry\", "
            "\"target\": \"t\"}, {\"do\": \"release\"}]}",
            "pair-script.json");
        const CompiledScript c = compileTaskScript(script, scene, InteractionMethod::Ours);
        // the first key that holds: the closed pinch on the bolt; its thumb tip's side
        std::optional<HandPose> closed;
        for (const MotionKey& k : c.keys) {
            if (k.holding) {
                closed = HandPose::fromGrip(k.palm, k.grip, k.pinch);
                break;
            }
        }
        ASSERT_TRUE(closed);
        const TrackedHand hand = poseHand(HandDimensions::defaultAdult(), Side::Right, *closed);
        const double thumbSide = hand.joint(0, kMcp + 1).z();  // the thumb's proximal joint
        EXPECT_LT(thumbSide * blockZ, 0.0) << "the thumb's bone stands out on the block's side";
        TrialInput input;
        input.frames = scriptMotionFrames(c);
        Vec3 blockStart = Vec3::Zero();
        double blockMoved = 0.0;
        const TrialReport r =
            runTrial(scene, "take", input, InteractionMethod::Ours,
                     [&](const SceneInstance& instance, const TaskRunner&) {
                         PartId id = -1;
                         for (const ScenePart& p : instance.parts())
                             if (p.id == "block") id = p.simId;
                         const Vec3 at = instance.simulation().physics().pose(id).position;
                         if (instance.simulation().time() <= 0.3) {
                             blockStart = at;
                         } else {
                             blockMoved = std::max(blockMoved, (at - blockStart).norm());
                         }
                     });
        EXPECT_TRUE(r.success);
        EXPECT_LT(blockMoved, 0.003);
    }
}

// A 16 mm washer 1.6 mm thick (M8, DIN 125) lying flat on the bench, taken by a script that
// names only the part: the index and thumb pads meet its rim (its top edge), not its top face.
// Before a particle past a face's edge touched the edge, the index's pad was taken as pressing on
// the top face (contact normals straight up) and the washer was never grasped.
TEST(Crowd, AThinWasherLyingFlatIsPinchedByItsRim) {
    const SceneDescription scene = parseScene(
        "{\"format\": \"handson-scene\", \"version\": 1, \"name\": \"washer\", \"parts\": "
        "[{\"id\": \"w\", \"density\": 7850, \"friction\": 0.6, \"shape\": {\"type\": "
        "\"washer\", \"outer_radius\": 0.008, \"inner_radius\": 0.0043, \"thickness\": "
        "0.0016}, \"pose\": {\"position\": [0, 0.0008, 0]}}], \"targets\": [{\"id\": \"t\", "
        "\"pose\": {\"position\": [0, 0.02, 0.26]}, \"tolerance_mm\": 40, "
        "\"angle_tolerance_deg\": 180}], \"tasks\": [{\"id\": \"take\", \"title\": \"Take "
        "it\", \"time_limit_s\": 60, \"steps\": [{\"id\": \"s\", \"instruction\": \"Take "
        "it\", \"part\": \"w\", \"target\": \"t\"}]}]}",
        "washer.json");
    const TaskScriptFile script = parseTaskScript(
        "{\"format\": \"handson-script\", \"version\": 1, \"scene\": \"washer\", \"task\": "
        "\"take\", \"hand\": \"right\", \"rate_hz\": 90, \"start\": [0.0, 0.22, 0.3], "
        "\"actions\": [{\"do\": \"wait\", \"seconds\": 0.3}, {\"do\": \"reach\", \"part\": "
        "\"w\"}, {\"do\": \"grasp\"}, {\"do\": \"carry\", \"target\": \"t\"}, {\"do\": "
        "\"release\"}]}",
        "washer-script.json");
    TrialInput input;
    input.frames = scriptMotionFrames(compileTaskScript(script, scene, InteractionMethod::Ours));
    // the index's distal contacts (bone 6) when the washer is first held: their mean normal
    std::optional<Vec3> indexNormal;
    const TrialReport r = runTrial(scene, "take", input, InteractionMethod::Ours,
                                   [&](const SceneInstance& instance, const TaskRunner&) {
                                       const Simulation& sim = instance.simulation();
                                       const PartId id = instance.parts().front().simId;
                                       if (indexNormal || !isHeld(sim.status(id).state)) return;
                                       Vec3 n = Vec3::Zero();
                                       for (const Contact& c : sim.contacts())
                                           if (c.part == id && c.bone == 6) n += c.normal;
                                       if (n.norm() > 0.0) indexNormal = n.normalized();
                                   });
    EXPECT_TRUE(r.success) << r.stepsCompleted << " of " << r.stepsTotal;
    EXPECT_EQ(r.drops, 0);
    EXPECT_EQ(r.flings, 0);
    ASSERT_TRUE(indexNormal) << "the index's pad touched the held washer";
    // on the rim's top edge: tilted 30 degrees or more from the vertical toward the pinch
    // (measured 36 degrees; straight up, 0, before)
    EXPECT_LT(std::abs(indexNormal->y()), 0.866)
        << "the index pad is on the rim, not the top face: " << indexNormal->transpose();
}

}  // namespace
}  // namespace handson
