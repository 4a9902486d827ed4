// handson-cli as a user runs it: a real process, its stdout, stderr and exit status.

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <vector>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "../support/FasteningScene.h"
#include "../support/Recordings.h"
#include "../support/TempDir.h"

namespace handson {
namespace {

struct CliRun {
    int status = -1;
    std::string out;
    std::string err;
};

CliRun cli(const std::string& args, const test::TempDir& dir, const std::string& env = "") {
    const auto errFile = dir.path() / "stderr.txt";
    const std::string command = (env.empty() ? "" : "env " + env + " ") + std::string(HANDSON_CLI) +
                                " " + args + " 2>" + errFile.string();
    CliRun r;
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return r;
    char buffer[4096];
    std::size_t n;
    while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0)
        r.out.append(buffer, n);
    const int raw = pclose(pipe);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    std::ifstream in(errFile);
    std::stringstream ss;
    ss << in.rdbuf();
    r.err = ss.str();
    return r;
}

// grasp-replay on one real grasp (../shared/real-grasps), as a user runs it
TEST(CliGraspReplay, ScoresARealGraspAsJsonAndCsvAndRefusesBadInput) {
    test::TempDir dir;
    const std::string file = std::string(HANDSON_SOURCE_DIR) +
                             "/../shared/real-grasps/003_cracker_box/"
                             "right-subject-01-20200709_142211.json";
    ASSERT_TRUE(std::filesystem::exists(file))
        << file << " is missing: the tests need ../shared/real-grasps beside the checkout";
    const auto csv = dir.path() / "runs.csv";
    const CliRun r =
        cli("grasp-replay " + file + " --method all --json --csv " + csv.string(), dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j["runs"].size(), 3u);  // ours, gesture, physics: no controller in a hand
    EXPECT_EQ(j["errors"], 0);
    for (const auto& run : j["runs"]) {
        for (const char* key : {"held_at_end", "follow_error_median_m", "first_grasp_s", "losses",
                                "particle_penetration_p90_m", "grip_median_n", "frame_ms_p99"})
            EXPECT_TRUE(run.contains(key)) << key;
        EXPECT_EQ(run["half"], "decide");
    }
    EXPECT_TRUE(j["runs"][0]["held_at_end"].get<bool>());  // ours holds the cracker box
    EXPECT_TRUE(j["summary"].contains("ours"));
    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header.rfind("file,object,subject,half,side,method,", 0), 0u) << header;
    // the table, when not --json
    const CliRun table = cli("grasp-replay " + file, dir);
    ASSERT_EQ(table.status, 0) << table.err;
    EXPECT_NE(table.out.find("003_cracker_box"), std::string::npos) << table.out;
    EXPECT_NE(table.out.find("decide (subject 01)"), std::string::npos) << table.out;
    // bad input: a missing file, a file that is not a recording, bad options
    const CliRun missing = cli("grasp-replay " + (dir.path() / "none.json").string(), dir);
    EXPECT_EQ(missing.status, 1);
    EXPECT_NE(missing.err.find("none.json: cannot open the file"), std::string::npos)
        << missing.err;
    const auto bad = dir.path() / "bad.json";
    std::ofstream(bad) << "{\"format\":\"something-else\",\"version\":1}\n";
    const CliRun wrong = cli("grasp-replay " + bad.string(), dir);
    EXPECT_EQ(wrong.status, 1);
    EXPECT_NE(wrong.err.find("bad.json:1: format:"), std::string::npos) << wrong.err;
    EXPECT_EQ(cli("grasp-replay " + file + " --method controller", dir).status, 2);
    EXPECT_EQ(cli("grasp-replay " + file + " --grasp-rule loose", dir).status, 2);
    EXPECT_EQ(cli("grasp-replay", dir).status, 2);
}

// import a real STEP assembly (../shared/cad) into a scene, as a user runs it; the scene it
// writes validates and runs its task headless; bad input is a message and nothing written
TEST(CliImport, AStepAssemblyBecomesASceneWithItsTaskAndBadFilesWriteNothing) {
    test::TempDir dir;
    const std::string file = std::string(HANDSON_SOURCE_DIR) + "/../shared/cad/dm1-oc-214.stp";
    ASSERT_TRUE(std::filesystem::exists(file))
        << file << " is missing: the tests need ../shared/cad beside the checkout";
    const auto out = dir.path() / "dm1";
    const CliRun r = cli("import " + file + " --out " + out.string() + " --density 7850", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("AUTOMOTIVE_DESIGN"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("the task assemble in"), std::string::npos) << r.out;
    const auto scene = out / "dm1-oc-214.json";
    ASSERT_TRUE(std::filesystem::exists(scene));
    const CliRun valid = cli("validate " + scene.string(), dir);
    EXPECT_EQ(valid.status, 0) << valid.out << valid.err;
    // again into the same folder: refused, what is there stays
    const CliRun again = cli("import " + file + " --out " + out.string(), dir);
    EXPECT_EQ(again.status, 1);
    EXPECT_NE(again.err.find("not an empty folder"), std::string::npos) << again.err;
    EXPECT_TRUE(std::filesystem::exists(scene));
    // a truncated file: its name and why, exit 1, no folder
    std::ifstream in(file, std::ios::binary);
    std::stringstream all;
    all << in.rdbuf();
    const auto cut = dir.path() / "cut.stp";
    std::ofstream(cut, std::ios::binary) << all.str().substr(0, all.str().size() / 2);
    const auto none = dir.path() / "none";
    const CliRun bad = cli("import " + cut.string() + " --out " + none.string(), dir);
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.err.find("cut.stp"), std::string::npos) << bad.err;
    EXPECT_NE(bad.err.find("truncated"), std::string::npos) << bad.err;
    EXPECT_FALSE(std::filesystem::exists(none));
    EXPECT_EQ(cli("import " + file, dir).status, 2);
    EXPECT_EQ(cli("import " + file + " --out x --unit furlong", dir).status, 2);
}

TEST(CliReplay, BuiltInMotionPrintsExactlyOneJsonObject) {
    test::TempDir dir;
    const CliRun r = cli("replay --json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);  // throws unless exactly one document
    ASSERT_TRUE(j.is_object());
    for (const char* key : {"frames_read", "frames_used", "frames_rejected", "rejected_by_reason",
                            "hands_seen", "max_particle_offset_mm", "mean_frame_us"}) {
        EXPECT_TRUE(j.contains(key)) << key;
    }
    EXPECT_GT(j["frames_read"].get<long>(), 600);
    EXPECT_EQ(j["frames_used"], j["frames_read"]);
    EXPECT_EQ(j["frames_rejected"].get<long>(), 0);
    EXPECT_TRUE(j["rejected_by_reason"].empty());
    EXPECT_EQ(j["hands_seen"], nlohmann::json::array({"left", "right"}));
    EXPECT_GT(j["max_particle_offset_mm"].get<double>(), 0.0);
    EXPECT_LT(j["max_particle_offset_mm"].get<double>(), 10.0);
    EXPECT_GT(j["mean_frame_us"].get<double>(), 0.0);
}

TEST(CliReplay, RealRecordingIsReadFrameByFrame) {
    test::TempDir dir;
    const auto grab = test::recordingsDir() / "grab.jsonl";
    ASSERT_TRUE(std::filesystem::exists(grab)) << grab;
    const CliRun r = cli("replay --input " + grab.string() + " --json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["frames_read"].get<long>(), 374);
    EXPECT_EQ(j["frames_used"].get<long>(), 374);
    EXPECT_EQ(j["hands_seen"], nlohmann::json::array({"right"}));
    const CliRun text = cli("replay --input " + grab.string(), dir);
    EXPECT_NE(text.out.find("frames read          374"), std::string::npos) << text.out;
}

TEST(CliReplay, GarbageFramesAreCountedInTheJson) {
    test::TempDir dir;
    const auto file = dir.file(
        "bad.jsonl",
        {
            R"({"id":1,"timestamp":1000,"hands":[],"pointables":[]})",
            R"({"id":2,"timestamp":2000,"hands":[{"id":1,"type":"right","palmPosition":[0,200,0],)"
            R"("palmNormal":[0,-1,0],"direction":[0,0,-1]}],"pointables":[]})",
            "{\"id\":3,\"timestamp\":30",
        });
    const CliRun r = cli("replay --json --input " + file.string(), dir);
    EXPECT_EQ(r.status, 1) << "no usable frame is an error";
    const nlohmann::json j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["frames_read"].get<long>(), 3);
    EXPECT_EQ(j["frames_rejected"].get<long>(), 3);
    EXPECT_EQ(j["rejected_by_reason"]["no_hands"].get<long>(), 1);
    EXPECT_EQ(j["rejected_by_reason"]["no_fingers"].get<long>(), 1);
    EXPECT_EQ(j["rejected_by_reason"]["malformed_json"].get<long>(), 1);
    EXPECT_NE(r.err.find("no usable frame"), std::string::npos) << r.err;
}

TEST(CliReplay, MissingOrWrongFilesExitNonZeroNamingTheFile) {
    test::TempDir dir;
    const std::string missing = (dir.path() / "missing.jsonl").string();
    CliRun r = cli("replay --input " + missing, dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(missing + ": no such file"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());

    const auto notRecording = dir.file("notes.txt", {"shopping list", "- bolts"});
    r = cli("replay --json --input " + notRecording.string(), dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(notRecording.string()), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("not a Leap Motion v6 recording"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty());
}

TEST(Cli, UsageErrorsAndHelp) {
    test::TempDir dir;
    EXPECT_EQ(cli("", dir).status, 2);
    EXPECT_EQ(cli("fly", dir).status, 2);
    CliRun r = cli("replay --bogus", dir);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("unknown option '--bogus'"), std::string::npos);
    EXPECT_EQ(cli("replay --input", dir).status, 2);
    r = cli("replay --help", dir);
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("usage: handson-cli replay"), std::string::npos);
    r = cli("--help", dir);
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("replay"), std::string::npos);
}

TEST(CliReplay, ReadsLeapjsPlaybackFilesDirectly) {
    test::TempDir dir;
    const auto lz = test::recordingsDir() / "raw" / "pinch-57fps.json.lz";
    const CliRun r = cli("replay --json --input " + lz.string(), dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["frames_read"].get<long>(), 133);
    EXPECT_EQ(j["frames_used"].get<long>(), 133);
}

TEST(CliDevices, ListsEverySourceAndSuggestsOne) {
    test::TempDir dir;
    CliRun r = cli("devices --json --url ws://127.0.0.1:9/v6.json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    for (const char* s : {"leap", "openxr", "desktop", "playback"}) {
        ASSERT_TRUE(j["sources"].contains(s)) << s;
        EXPECT_FALSE(j["sources"][s]["detail"].get<std::string>().empty()) << s;
    }
    EXPECT_FALSE(j["sources"]["leap"]["available"].get<bool>()) << "nothing listens on port 9";
    EXPECT_TRUE(j["sources"]["desktop"]["available"].get<bool>());
    ASSERT_TRUE(j["usb"].contains("available"));
    if (!j["usb"]["available"].get<bool>()) {
        EXPECT_NE(j["usb"]["reason"].get<std::string>().find("USB unavailable"), std::string::npos);
    }
    EXPECT_FALSE(j["suggested_source"].get<std::string>().empty());
    r = cli("devices --url ws://127.0.0.1:9/v6.json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("sources:"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("suggested source: "), std::string::npos) << r.out;
}

TEST(CliRecord, TheDesktopHandRecordsWhatTheKeysSayAndReplays) {
    test::TempDir dir;
    const auto keys = dir.file("keys.txt", {"dddd"});  // four taps of "move right"
    const auto out = dir.path() / "desk.jsonl";
    const CliRun r = cli(
        "record --source desktop --seconds 1 --out " + out.string() + " < " + keys.string(), dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("recorded "), std::string::npos) << r.out;
    std::ifstream in(out);
    std::string header, line, first, last;
    std::getline(in, header);
    EXPECT_NE(header.find("\"source\":\"desktop\""), std::string::npos) << header;
    long frames = 0;
    while (std::getline(in, line)) {
        if (first.empty()) first = line;
        last = line;
        ++frames;
    }
    EXPECT_NEAR(static_cast<double>(frames), 60.0, 6.0);
    const double x0 = nlohmann::json::parse(first)["right"]["palm"][0].get<double>();
    const double x1 = nlohmann::json::parse(last)["right"]["palm"][0].get<double>();
    EXPECT_NEAR(x1 - x0, 0.1, 0.01) << "4 taps x 0.1 s x 0.25 m/s to the right";
    const CliRun replayed = cli("replay --json --input " + out.string(), dir);
    ASSERT_EQ(replayed.status, 0) << replayed.err;
    EXPECT_EQ(nlohmann::json::parse(replayed.out)["frames_used"].get<long>(), frames);
}

TEST(CliRecord, ASourceThatCannotWorkIsAClearErrorAndLeavesNoFile) {
    test::TempDir dir;
    const auto out = dir.path() / "xr.jsonl";
    CliRun r = cli("record --source openxr --out " + out.string(), dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("openxr: no OpenXR runtime"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    r = cli(
        "record --source leap --url ws://127.0.0.1:9/v6.json --seconds 0.5 --out " + out.string(),
        dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("no frame was recorded"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("no Leap service at ws://127.0.0.1:9/v6.json"), std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
    for (const char* bad : {"record", "record --source kinect --out x.jsonl",
                            "record --source desktop", "record --source leap --out x --seconds -1",
                            "record --source leap --out x --mount ceiling"}) {
        EXPECT_EQ(cli(bad, dir).status, 2) << bad;
    }
    r = cli("record --source desktop --out /nonexistent-dir/x.jsonl --seconds 0.1", dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("/nonexistent-dir/x.jsonl: cannot create"), std::string::npos) << r.err;
}

TEST(CliScenes, ListsTheBuiltInScenesAndTheirTasks) {
    test::TempDir dir;
    const CliRun r = cli("scenes --json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    std::set<std::string> names;
    for (const auto& s : j) {
        names.insert(s["name"].get<std::string>());
        EXPECT_FALSE(s["tasks"].empty());
        for (const auto& t : s["tasks"]) {
            EXPECT_FALSE(t["reference_script"].get<std::string>().empty()) << t["id"];
        }
    }
    EXPECT_EQ(names, (std::set<std::string>{"a320-engine", "fastening", "fasteners", "race-car",
                                            "service-bench", "workbench"}));
    const CliRun text = cli("scenes", dir);
    EXPECT_NE(text.out.find("task place-all"), std::string::npos) << text.out;
}

TEST(CliValidate, GoodFilesPassAndTheFirstBadOneStopsWithItsLocation) {
    test::TempDir dir;
    const std::string scenes = std::string(HANDSON_SOURCE_DIR) + "/resources/scenes/";
    CliRun r = cli("validate " + scenes + "workbench.json " + scenes + "a320-engine.json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("a320-engine.json: ok: scene \"a320-engine\""), std::string::npos)
        << r.out;
    const auto bad = dir.file(
        "bad.json",
        {"{", "  \"format\": \"handson-scene\",", "  \"version\": 1,", "  \"name\": \"x\",",
         "  \"parts\": [{\"id\": \"a\", \"shape\": {\"type\": \"box\"}, \"mass\": -2}]", "}"});
    r = cli("validate " + scenes + "workbench.json " + bad.string(), dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, bad.string() + ":5:59: parts[0].mass: expected 0.0001 to 10000 kg, got -2\n");
    EXPECT_EQ(cli("validate", dir).status, 2);
}

// A mesh part that is not closed collides as its convex hull (a cup's inside, a handle's hole
// filled): validate says so, and says nothing of a closed one (the untuned mug).
TEST(CliValidate, AMeshThatIsNotClosedIsWarnedOf) {
    test::TempDir dir;
    // a 20 mm cube with its top face missing
    dir.file("open.obj", {"v 0 0 0", "v 20 0 0", "v 20 0 20", "v 0 0 20", "v 0 20 0", "v 20 20 0",
                          "v 20 20 20", "v 0 20 20", "f 1 2 3", "f 1 3 4", "f 1 5 6", "f 1 6 2",
                          "f 2 6 7", "f 2 7 3", "f 3 7 8", "f 3 8 4", "f 4 8 5", "f 4 5 1"});
    const auto scene = dir.file(
        "cup.json",
        {"{", "  \"format\": \"handson-scene\",", "  \"version\": 1,", "  \"name\": \"cup\",",
         "  \"parts\": [{\"id\": \"cup\", \"shape\": {\"type\": \"mesh\", \"file\": "
         "\"open.obj\", \"unit\": \"mm\"}, \"mass\": 0.1}]",
         "}"});
    const CliRun open = cli("validate " + scene.string(), dir);
    ASSERT_EQ(open.status, 0) << open.err;
    EXPECT_NE(open.out.find("warning: cup's mesh"), std::string::npos) << open.out;
    EXPECT_NE(open.out.find("is not closed"), std::string::npos) << open.out;
    const CliRun closed = cli(
        "validate " + std::string(HANDSON_SOURCE_DIR) + "/tests/scenes/untuned/everyday.json", dir);
    ASSERT_EQ(closed.status, 0) << closed.err;
    EXPECT_EQ(closed.out.find("warning"), std::string::npos) << closed.out;
}

// --events lists the grasps and releases (with the part) among the steps; without it, steps
// only. The fasteners' reference trial grasps and releases each of its six parts once.
TEST(CliRun, EventsListsEveryGraspAndReleaseOfTheTrial) {
    test::TempDir dir;
    const CliRun plain = cli("run --scene fasteners --task sort --input reference", dir);
    const CliRun all = cli("run --scene fasteners --task sort --input reference --events", dir);
    ASSERT_EQ(all.status, 0) << all.err;
    auto count = [](const std::string& text, const std::string& what) {
        long n = 0;
        for (std::size_t at = text.find(what); at != std::string::npos;
             at = text.find(what, at + 1))
            ++n;
        return n;
    };
    EXPECT_EQ(count(plain.out, " grasp "), 0) << plain.out;
    EXPECT_EQ(count(all.out, " grasp "), 6) << all.out;
    EXPECT_EQ(count(all.out, " release "), 6) << all.out;
    EXPECT_NE(all.out.find("grasp       washer-m8"), std::string::npos) << all.out;
    EXPECT_EQ(count(all.out, "step_done"), 6) << all.out;
}

// --trace PART writes a line per frame on standard error: the washer of the fasteners'
// reference trial goes from free through grasped (held by the right hand, touched by
// the thumb's and index's distal bones) back to free, and the report on standard output is the
// same as without it. An unknown part is a usage error that names the scene.
TEST(CliRun, TraceFollowsOnePartFrameByFrame) {
    test::TempDir dir;
    const std::string run = "run --scene fasteners --task sort --input reference";
    const CliRun plain = cli(run, dir);
    const CliRun traced = cli(run + " --trace washer-m8", dir);
    ASSERT_EQ(traced.status, 0) << traced.err;
    std::istringstream lines(traced.err);
    std::string line;
    long frames = 0, grasped = 0, heldByRight = 0, pinchedByTips = 0;
    while (std::getline(lines, line)) {
        ++frames;
        if (line.find(" grasped ") != std::string::npos) ++grasped;
        if (line.find(" held 01 ") != std::string::npos) ++heldByRight;
        if (line.find(" R 3(") != std::string::npos && line.find(" 6(") != std::string::npos)
            ++pinchedByTips;
        EXPECT_NE(line.find("| R palm"), std::string::npos) << line;
    }
    EXPECT_GT(frames, 1000);  // the trial's frames at 90 Hz
    EXPECT_GT(grasped, 90);   // held for more than a second
    EXPECT_GT(heldByRight, 90);
    EXPECT_GT(pinchedByTips, 90);
    EXPECT_NE(traced.err.rfind(" free "), std::string::npos);
    // the report itself is untouched (its timing lines aside)
    const auto firstLines = [](const std::string& out) {
        return out.substr(0, out.find("  sim step"));
    };
    EXPECT_EQ(firstLines(traced.out), firstLines(plain.out));
    const CliRun unknown = cli(run + " --trace no-such-part", dir);
    EXPECT_EQ(unknown.status, 2);
    EXPECT_NE(unknown.err.find("scene fasteners has no part 'no-such-part'"), std::string::npos)
        << unknown.err;
}

// A trial that does not finish says where each step's part was left: with friction alone
// (the physics ablation) the hand carries nothing to its target.
TEST(CliRun, AStepNotDoneSaysWhereItsPartWasLeft) {
    test::TempDir dir;
    const CliRun j = cli(
        "run --scene workbench --task place-all --input reference --method physics --json", dir);
    ASSERT_EQ(j.status, 0) << j.err;
    const auto out = nlohmann::json::parse(j.out);
    ASSERT_FALSE(out["success"].get<bool>());
    const auto& notDone = out["steps_not_done"];
    ASSERT_EQ(notDone.size(),
              out["steps_total"].get<std::size_t>() - out["steps_completed"].get<std::size_t>());
    for (const auto& s : notDone) {
        EXPECT_FALSE(s["step"].get<std::string>().empty());
        EXPECT_GT(s["off_target_mm"].get<double>(), 10.0) << s.dump();
        EXPECT_GE(s["off_target_deg"].get<double>(), 0.0);
    }
    const CliRun text =
        cli("run --scene workbench --task place-all --input reference --method physics", dir);
    EXPECT_NE(text.out.find("    not done       " + notDone[0]["step"].get<std::string>() +
                            ": its part "),
              std::string::npos)
        << text.out;
}

TEST(CliRun, AFasteningTaskSaysEachFasteningStepsTorqueAndTurns) {
    test::TempDir dir;
    const auto scene = dir.path() / "tapped-block.json";
    const auto script = dir.path() / "run-in.json";
    std::ofstream(scene) << test::kTappedBlockScene;
    std::ofstream(script) << test::runInScript(14);
    const CliRun r = cli(
        "run --scene " + scene.string() + " --task run-in --input " + script.string() + " --json",
        dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_TRUE(j["success"].get<bool>());
    ASSERT_EQ(j["fastening"].size(), 1u);
    EXPECT_EQ(j["fastening"][0]["step"], "in");
    EXPECT_TRUE(j["fastening"][0]["done"].get<bool>());
    EXPECT_GE(j["fastening"][0]["turns"].get<double>(), 4.0 - 1e-9);
    EXPECT_LE(j["fastening"][0]["torque_nm"].get<double>(), 1.2 + 1e-9);
    const CliRun text =
        cli("run --scene " + scene.string() + " --task run-in --input " + script.string(), dir);
    EXPECT_NE(text.out.find("fastening      in: "), std::string::npos) << text.out;
}

TEST(CliRun, AReferenceTrialPrintsExactlyTheKeysOfTheContract) {
    test::TempDir dir;
    const CliRun r = cli("run --scene workbench --task place-all --input reference --json", dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    std::set<std::string> keys;
    for (const auto& [k, v] : j.items())
        keys.insert(k);
    EXPECT_EQ(keys, (std::set<std::string>{"success", "completion_time_s", "steps_completed",
                                           "steps_total", "steps_not_done", "drops", "flings",
                                           "wrong_order", "max_penetration_mm", "sim_step_ms_p50",
                                           "sim_step_ms_p99", "frames"}));
    EXPECT_TRUE(j["success"].get<bool>());
    EXPECT_TRUE(j["steps_not_done"].empty());
    EXPECT_EQ(j["steps_completed"], j["steps_total"]);
    EXPECT_EQ(j["drops"].get<long>(), 0);
    EXPECT_GT(j["completion_time_s"].get<double>(), 10.0);
    EXPECT_GE(j["sim_step_ms_p99"].get<double>(), j["sim_step_ms_p50"].get<double>());
    // the same run twice: the same trial (timings aside)
    const auto again = nlohmann::json::parse(
        cli("run --scene workbench --task place-all --input reference --json", dir).out);
    EXPECT_EQ(again["completion_time_s"], j["completion_time_s"]);
    EXPECT_EQ(again["max_penetration_mm"], j["max_penetration_mm"]);
}

TEST(CliRun, RecordingsRunAndMistakesExitWithTheirReason) {
    test::TempDir dir;
    // a real recording drives the hand (it does no task, but the trial runs to its end)
    const auto rec = test::recordingsDir() / "grab.jsonl";
    CliRun r = cli("run --scene workbench --task place-all --json --input " + rec.string(), dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["success"].get<bool>());
    EXPECT_TRUE(j["completion_time_s"].is_null());
    EXPECT_GT(j["frames"].get<long>(), 300);
    r = cli("run --scene workbench --task nope --input reference", dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("has no task 'nope' (it has: place-all)"), std::string::npos) << r.err;
    r = cli("run --scene nowhere --task x --input reference", dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("no built-in scene of that name"), std::string::npos) << r.err;
    EXPECT_EQ(
        cli("run --scene workbench --task place-all --input reference --method telekinesis", dir)
            .status,
        2);
    EXPECT_EQ(cli("run --scene workbench", dir).status, 2);
}

// A real recording in HandsOn's own format, its times made hostile at a few frames.
std::filesystem::path hostileTimes(const test::TempDir& dir) {
    std::ifstream in(test::recordingsDir() / "pinch-57fps.jsonl");
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) {
        if (l.empty()) continue;
        auto j = nlohmann::json::parse(l);
        const std::size_t i = lines.size();
        if (i == 30) j["timestamp"] = j["timestamp"].get<double>() + 86400e6;
        if (i == 60) j["timestamp"] = 9e18;
        if (i == 90) j["timestamp"] = -9e18;
        lines.push_back(j.dump());
    }
    return dir.file("hostile.jsonl", lines);
}

TEST(CliReplay, ExtremeTimestampsFinishAndTheJsonNamesTheRejectedLines) {
    test::TempDir dir;
    const auto file = hostileTimes(dir);
    const CliRun r = cli("replay --json --input " + file.string(), dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["rejected_by_reason"]["timestamp_jump"], 3);
    std::vector<long> lines;
    for (const auto& f : j["rejected_frames"]) {
        EXPECT_EQ(f["reason"], "timestamp_jump");
        lines.push_back(f["line"].get<long>());
    }
    EXPECT_EQ(lines, (std::vector<long>{31, 61, 91}));
    EXPECT_TRUE(j["rejected_frames_listed_all"].get<bool>());
    EXPECT_EQ(j["first_problem"].get<std::string>().rfind("line 31: timestamp_jump", 0), 0u);
    EXPECT_LT(j["substeps"].get<long>(), 240 * 5);
}

TEST(CliRun, ExtremeTimestampsInARecordingFinishInSeconds) {
    test::TempDir dir;
    const auto file = hostileTimes(dir);
    const auto clean = test::recordingsDir() / "pinch-57fps.jsonl";
    for (const char* method : {"ours", "controller"}) {
        auto frames = [&](const std::string& input) {
            const CliRun r = cli("run --scene workbench --task place-all --json --method " +
                                     std::string(method) + " --input " + input,
                                 dir);
            EXPECT_EQ(r.status, 0) << method << r.err;
            return nlohmann::json::parse(r.out)["frames"].get<long>();
        };
        EXPECT_EQ(frames(file.string()), frames(clean.string()) - 3) << method;
    }
}

TEST(CliRun, AHandScriptOutOfRangeIsALocatedErrorAndALongOneIsBoundedByTheTimeLimit) {
    test::TempDir dir;
    auto script = [&](const std::string& name, const std::string& rate, const std::string& wait,
                      const std::string& scene = "workbench",
                      const std::string& task = "place-all") {
        return dir.file(name,
                        {"{", "\"format\": \"handson-script\", \"version\": 1,",
                         "\"scene\": \"" + scene + "\", \"task\": \"" + task + "\",",
                         "\"rate_hz\": " + rate + ",",
                         "\"actions\": [{\"do\": \"wait\", \"seconds\": " + wait + "}]", "}"});
    };
    CliRun r = cli("run --scene workbench --task place-all --input " +
                       script("wait.json", "90", "1e9").string(),
                   dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("wait.json:5:39: actions[0].seconds: expected at most 3600 s, got 1e+09"),
              std::string::npos)
        << r.err;
    r = cli("run --scene workbench --task place-all --input " +
                script("rate.json", "1e7", "1").string(),
            dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("rate.json:4:12: rate_hz: expected 1 to 1000 Hz, got 1e+07"),
              std::string::npos)
        << r.err;
    // an hour of waiting at 1000 Hz: the trial stops at the task's limit (180 s), and no more
    // frames than that are ever made
    r = cli("run --json --scene workbench --task place-all --input " +
                script("long.json", "1000", "3600").string(),
            dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_FALSE(j["success"].get<bool>());
    EXPECT_LE(j["frames"].get<long>(), 181 * 1000 + 1);
    // a script for another scene, or for another task, is refused
    r = cli("run --scene workbench --task place-all --input " +
                script("other.json", "90", "1", "race-car", "front-hubs-and-wing").string(),
            dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("other.json:3:10: scene: the script is written for scene \"race-car\""),
              std::string::npos)
        << r.err;
    r = cli("run --scene workbench --task place-all --input " +
                script("task.json", "90", "1", "workbench", "sort-parts").string(),
            dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("task.json:3:31: task: the script is written for task \"sort-parts\""),
              std::string::npos)
        << r.err;
}

TEST(CliValidate, HandScriptsAreValidatedAgainstTheirScene) {
    test::TempDir dir;
    const std::string scripts = std::string(HANDSON_SOURCE_DIR) + "/resources/scripts/";
    std::string all;
    for (const auto& e : std::filesystem::directory_iterator(scripts))
        all += " " + e.path().string();
    CliRun r = cli("validate" + all, dir);
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("workbench-place-all.json: ok: hand script for scene \"workbench\", "
                         "task \"place-all\""),
              std::string::npos)
        << r.out;
    const auto unknownTask = dir.file(
        "s.json", {"{\"format\": \"handson-script\", \"version\": 1, \"scene\": \"workbench\",",
                   " \"task\": \"juggle\", \"actions\": [{\"do\": \"wait\", \"seconds\": 1}]}"});
    r = cli("validate " + unknownTask.string(), dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_EQ(r.err, unknownTask.string() +
                         ":2:10: task: scene workbench has no task \"juggle\" (it has: "
                         "place-all)\n");
    const auto unknownPart = dir.file(
        "p.json", {"{\"format\": \"handson-script\", \"version\": 1, \"scene\": \"workbench\",",
                   " \"actions\": [{\"do\": \"reach\", \"part\": \"unicorn\"}]}"});
    r = cli("validate " + unknownPart.string(), dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("reach: no part \"unicorn\""), std::string::npos) << r.err;
}

TEST(CliValidate, MeshPathsStayInsideTheScenesFolderAndMustBeMeshes) {
    test::TempDir dir;
    std::filesystem::create_directories(dir.path() / "scenes");
    auto scene = [&](const std::string& name, const std::string& file) {
        return dir.file("scenes/" + name,
                        {"{\"format\": \"handson-scene\", \"version\": 1, \"name\": \"m\",",
                         "\"parts\": [{\"id\": \"p\", \"mass\": 0.1, \"shape\": {\"type\": "
                         "\"mesh\", \"file\": \"" +
                             file + "\"}}]}"});
    };
    for (const std::string& path : {std::string("../../etc/passwd"), std::string("/etc/passwd"),
                                    std::string("../outside.stl")}) {
        SCOPED_TRACE(path);
        dir.file("outside.stl", {"solid x", "endsolid x"});
        const auto s = scene("escape.json", path);
        const CliRun r = cli("validate " + s.string(), dir);
        EXPECT_EQ(r.status, 1);
        EXPECT_NE(r.err.find(s.string() + ":2:"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("parts[0].shape.file: the mesh file \"" + path +
                             "\" lies outside the scene's folder"),
                  std::string::npos)
            << r.err;
    }
    // a link inside the folder that points outside is outside too
    std::filesystem::create_symlink("/etc/passwd", dir.path() / "scenes" / "link.stl");
    CliRun r = cli("validate " + scene("link.json", "link.stl").string(), dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("lies outside the scene's folder"), std::string::npos) << r.err;
    // a text file named .stl inside the folder: refused where the part is defined
    dir.file("scenes/text.stl", {"this is not a mesh, just text"});
    const auto textScene = scene("text.json", "text.stl");
    r = cli("validate " + textScene.string(), dir);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find(textScene.string() + ":2:11: parts[0]: cannot be built: "),
              std::string::npos)
        << r.err;
    // a library folder named in HANDSON_MESH_PATH may hold meshes
    r = cli("validate " + scene("lib.json", (dir.path() / "outside.stl").string()).string(), dir,
            "HANDSON_MESH_PATH=" + dir.path().string());
    EXPECT_EQ(r.err.find("lies outside"), std::string::npos) << r.err;
}

TEST(CliValidate, NumbersThatValidateMustAlsoRun) {
    test::TempDir dir;
    auto scene = [&](const std::string& name, const std::string& part) {
        return dir.file(name,
                        {"{\"format\": \"handson-scene\", \"version\": 1, \"name\": \"n\",",
                         "\"fixtures\": [" + part + "],",
                         R"("parts": [{"id": "a", "shape": {"type": "box"}, "mass": 0.1}],)",
                         R"("targets": [{"id": "t", "pose": {}, "tolerance_mm": 5}],)",
                         R"("tasks": [{"id": "x", "time_limit_s": 10, "steps": [)",
                         R"({"id": "s", "instruction": "i", "part": "a", "target": "t"}]}]})"});
    };
    struct Case {
        std::string part, expected;
    };
    for (const Case& c : std::vector<Case>{
             {R"({"id": "w", "shape": {"type": "box", "width": 1e308}})",
              "fixtures[0].shape.width: expected at most 10 m"},
             {R"({"id": "w", "shape": {"type": "box"}, "pose": {"position": [1e308, 0, 0]}})",
              "pose.position[0]: expected a number from -50 to 50 (m), got 1e+308"},
             {R"({"id": "w", "shape": {"type": "box"}, "mass": 1e308})",
              "mass: expected 0.0001 to 10000 kg, got 1e+308"},
             // 20 m: a number the loader takes, but no surface sampling can cover it
             {R"({"id": "w", "shape": {"type": "cylinder", "radius": 9.9, "height": 9.9}})",
              "fixtures[0]: cannot be built: "}}) {
        SCOPED_TRACE(c.part);
        const auto s = scene("n.json", c.part);
        const CliRun r = cli("validate " + s.string(), dir);
        EXPECT_EQ(r.status, 1);
        EXPECT_NE(r.err.find(s.string() + ":2:"), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
        // and run says the same
        const CliRun run = cli("run --scene " + s.string() + " --task x --input " +
                                   (test::recordingsDir() / "wave.jsonl").string(),
                               dir);
        EXPECT_EQ(run.status, 1);
        EXPECT_NE(run.err.find(c.expected), std::string::npos) << run.err;
    }
}

TEST(CliRun, AnEmptyOrUntrimmedTraineeNameIsAnError) {
    test::TempDir dir;
    const std::string db = "--db sqlite:" + (dir.path() / "r.sqlite").string();
    // (the shell that runs it is sh: printf makes the control characters)
    for (const std::string& name :
         {std::string("''"), std::string("' Ann'"), std::string("\"$(printf '\\t=1+1')\""),
          std::string("\"$(printf 'Ann\\r')\"")}) {
        SCOPED_TRACE(name);
        const CliRun r = cli(
            "run --scene workbench --task place-all --input reference " + db + " --trainee " + name,
            dir);
        EXPECT_EQ(r.status, 2);
        EXPECT_NE(r.err.find("--trainee: a trainee"), std::string::npos) << r.err;
    }
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "r.sqlite")) << "nothing was saved";
}

TEST(CliRecords, ATrialIsSavedAndOnlyATrainerWithThePasswordExportsIt) {
    test::TempDir dir;
    const std::string db = "--db sqlite:" + (dir.path() / "records.sqlite").string();
    const CliRun run =
        cli("run --scene workbench --task place-all --input reference --trainee "
            "'Ada, \"the first\"' --json " +
                db,
            dir);
    ASSERT_EQ(run.status, 0) << run.err;
    const auto j = nlohmann::json::parse(run.out);
    ASSERT_TRUE(j.contains("saved")) << run.out;
    EXPECT_TRUE(j["success"].get<bool>());

    // the first trainer, by anyone; the password from the environment, never echoed
    const std::string pw = "HANDSON_NEW_PASSWORD='long enough secret'";
    const CliRun added = cli("trainer add 'Ms Li' " + db, dir, pw);
    ASSERT_EQ(added.status, 0) << added.err;
    EXPECT_EQ((added.out + added.err).find("long enough secret"), std::string::npos);
    const CliRun second = cli("trainer add 'Mr Wu' " + db, dir, pw);
    EXPECT_EQ(second.status, 2) << second.err;
    EXPECT_NE(second.err.find("--as"), std::string::npos) << second.err;

    const auto out = dir.path() / "export";
    const CliRun wrong = cli("export --trainer 'Ms Li' --out " + out.string() + " " + db, dir,
                             "HANDSON_TRAINER_PASSWORD='not it at all'");
    EXPECT_EQ(wrong.status, 1);
    EXPECT_NE(wrong.err.find("wrong password"), std::string::npos) << wrong.err;
    EXPECT_FALSE(std::filesystem::exists(out / "trials.csv"));

    const CliRun ok = cli("export --trainer 'Ms Li' --format csv --out " + out.string() + " " + db,
                          dir, "HANDSON_TRAINER_PASSWORD='long enough secret'");
    ASSERT_EQ(ok.status, 0) << ok.err;
    std::ifstream in(out / "trials.csv");
    std::stringstream csv;
    csv << in.rdbuf();
    EXPECT_NE(csv.str().find("\"Ada, \"\"the first\"\"\""), std::string::npos) << csv.str();
    EXPECT_NE(csv.str().find("completion_time_s"), std::string::npos);

    // the password may also come on stdin; a pseudonymised export names nobody
    const auto pseudo = dir.path() / "pseudo";
    const CliRun p =
        cli("export --trainer 'Ms Li' --pseudonymise --format json --out " + pseudo.string() + " " +
                db + " < " + dir.file("pw.txt", {"long enough secret"}).string(),
            dir);
    ASSERT_EQ(p.status, 0) << p.err;
    std::ifstream pj(pseudo / "trials.json");
    std::stringstream pjs;
    pjs << pj.rdbuf();
    EXPECT_EQ(pjs.str().find("Ada"), std::string::npos);
    EXPECT_NE(pjs.str().find("\"p-"), std::string::npos);
}

TEST(CliRecords, ExperimentOptionsAreChecked) {
    test::TempDir dir;
    EXPECT_EQ(cli("experiment --trainees 2", dir).status, 2);  // no --report
    const CliRun task = cli("experiment --tasks no-such-task --report " + dir.path().string(), dir);
    EXPECT_EQ(task.status, 2);
    EXPECT_NE(task.err.find("workbench/place-all"), std::string::npos) << task.err;
    const CliRun method =
        cli("experiment --methods ours,telepathy --report " + dir.path().string(), dir);
    EXPECT_EQ(method.status, 2);
    EXPECT_NE(method.err.find("telepathy"), std::string::npos) << method.err;
    const CliRun db =
        cli("experiment --db mysql://u:hunter2@h/x --report " + dir.path().string(), dir);
    EXPECT_EQ(db.status, 1);
    EXPECT_EQ(db.err.find("hunter2"), std::string::npos) << db.err;
}

}  // namespace
}  // namespace handson

namespace handson {
namespace {

TEST(CliGraspMatrix, OneFamilyAsJsonAndTheTableAndBadOptions) {
    test::TempDir dir;
    const auto file = dir.path() / "matrix.json";
    CliRun r = cli("grasp-matrix --quick --family washer --methods ours,gesture --jobs 2 --json " +
                       file.string(),
                   dir);
    ASSERT_EQ(r.status, 0) << r.err;
    // the table on stdout: a row for the family run (none for those left out) and the total
    EXPECT_NE(r.out.find("| washer | 4 of 4 |"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("| box |"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("**all**"), std::string::npos);
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_EQ(j.at("trials").size(), 8u);  // 4 washers x 2 methods
    for (const auto& t : j.at("trials")) {
        EXPECT_EQ(t.at("family"), "washer");
        for (const char* key : {"success", "drops", "flings", "max_slip_m", "bench_penetration_m",
                                "mass_kg", "size_m", "carry_speed_mps", "dropout_s", "holdable"})
            EXPECT_TRUE(t.contains(key)) << key;
    }
    EXPECT_EQ(j.at("summary").at("ours").at("families").at("washer").at("holdable"), 4);
    // a trace prints one line a frame
    r = cli("grasp-matrix --quick --family 'hex bolt' --size 5 --methods ours --trace", dir);
    EXPECT_EQ(r.status, 0);
    EXPECT_GT(std::count(r.out.begin(), r.out.end(), '\n'), 400);
    EXPECT_NE(r.out.find("grasped"), std::string::npos);
    EXPECT_EQ(cli("grasp-matrix --methods pliers", dir).status, 2);
    EXPECT_EQ(cli("grasp-matrix --family teapot", dir).status, 2);
    EXPECT_EQ(cli("grasp-matrix --jobs 0", dir).status, 2);
    EXPECT_EQ(cli("grasp-matrix --size", dir).status, 2);
    EXPECT_EQ(cli("grasp-matrix --json /nonexistent/dir/x.json --quick --family ring --methods "
                  "controller",
                  dir)
                  .status,
              1);
}

// One cell of the full matrix, picked by its label's values (as --trials prints them), to trace
// it; filters that match nothing, or values that are not numbers, are refused.
TEST(CliGraspMatrix, FiltersPickOneCellOfTheFullMatrix) {
    test::TempDir dir;
    CliRun r =
        cli("grasp-matrix --family handle --size 120 --grasp power --mass 163.092 --speed 1 "
            "--dropout 150 --methods ours --json -",
            dir);
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = nlohmann::json::parse(r.out);
    ASSERT_EQ(j.at("trials").size(), 1u);
    const auto& t = j.at("trials")[0];
    EXPECT_EQ(t.at("family"), "handle");
    EXPECT_EQ(t.at("grasp"), "power");
    EXPECT_NEAR(t.at("mass_kg").get<double>(), 0.163092, 1e-4);
    EXPECT_DOUBLE_EQ(t.at("dropout_s").get<double>(), 0.15);
    EXPECT_EQ(cli("grasp-matrix --family handle --grasp 'two hands'", dir).status, 2)
        << "no handle is held with two hands";
    EXPECT_EQ(cli("grasp-matrix --grasp fist", dir).status, 2);
    EXPECT_EQ(cli("grasp-matrix --mass heavy", dir).status, 2);
    EXPECT_EQ(cli("grasp-matrix --speed -1", dir).status, 2);
    EXPECT_EQ(cli("grasp-matrix --dropout nan", dir).status, 2);
}

}  // namespace
}  // namespace handson
