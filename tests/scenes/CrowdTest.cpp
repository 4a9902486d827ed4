// A crowded bench (issue 14's "Crowds"): 30 small library parts on a 55 mm grid, three of them
// taken out of the middle in order, each by a script that names only the part (the compiler
// picks the grip). No neighbour may move more than 3 mm. A scene and a script nobody tuned:
// written here as a new user would write them.
//
// Not met yet, so the test is disabled (run it with --gtest_also_run_disabled_tests): at
// 7cde6f6 only 2 of the 3 steps complete. The washer (p32) is never grasped by the pinch the
// compiler picks for it, and the neighbours of the nut and the bolt taken out move 9 and 26 mm
// (p12, p30). Aiming the compiled pinch at the grip point (as the grasp matrix does) made it
// worse: 1 of 3 steps, neighbours 10-13 mm.

#include <handson/scenes/Scene.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/TrialRun.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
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

TEST(Crowd, DISABLED_ThreePartsTakenOutOfA55MillimetreGridLeaveTheirNeighboursWhereTheyLie) {
    const SceneDescription scene = crowdScene();
    ASSERT_EQ(scene.parts.size(), 30u);
    const CompiledScript c = compileTaskScript(crowdScript(), scene, InteractionMethod::Ours);
    TrialInput input;
    input.frames = scriptMotionFrames(c);
    // where every part lies once settled (0.3 s, the script's first wait), and the furthest it
    // went from there
    std::map<std::string, Vec3> start;
    std::map<std::string, double> moved;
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
                         moved[p.id] = std::max(moved[p.id], (at - start[p.id]).norm());
                     }
                 });
    EXPECT_TRUE(r.success) << r.stepsCompleted << " of " << r.stepsTotal << " steps";
    EXPECT_EQ(r.drops, 0);
    EXPECT_EQ(r.flings, 0);
    double worst = 0.0;
    std::string worstId;
    for (const auto& [id, m] : moved) {
        if (m > 0.001) std::printf("  %s moved %.2f mm\n", id.c_str(), m * 1000);
        if (id == kTaken[0] || id == kTaken[1] || id == kTaken[2]) continue;
        if (m > worst) worst = m, worstId = id;
    }
    std::printf("crowd: furthest neighbour %s moved %.2f mm\n", worstId.c_str(), worst * 1000);
    EXPECT_LE(worst, 0.003) << worstId;
}

}  // namespace
}  // namespace handson
