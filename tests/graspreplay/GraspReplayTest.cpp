// Real recorded human grasps (../shared/real-grasps, DexYCB): the reader refuses bad files with
// their line and field, the 21 joints map onto a proper palm frame, and the whole folder played
// with the tracked-contacts rule holds at least what it held when this test was written (a
// floor against regressions, not the target: docs/real-grasps.md has the tables).

#include <handson/core/HandPoser.h>
#include <handson/devices/HandObjectRecording.h>
#include <handson/devices/Recording.h>
#include <handson/graspreplay/GraspReplay.h>
#include <handson/scenes/Scene.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace handson {
namespace {

std::filesystem::path realGrasps() {
    if (const char* env = std::getenv("HANDSON_REAL_GRASPS")) return env;
    return HANDSON_REAL_GRASPS_DIR;
}

// the folder, or the test fails saying where it looked
bool haveRealGrasps() {
    if (std::filesystem::is_directory(realGrasps())) return true;
    ADD_FAILURE() << "the real grasps folder " << realGrasps()
                  << " does not exist: the tests need ../shared/real-grasps beside the checkout, "
                     "or HANDSON_REAL_GRASPS pointing at it";
    return false;
}

std::string firstRecording() {
    return (realGrasps() / "003_cracker_box" / "right-subject-01-20200709_142211.json").string();
}

std::string readText(const std::string& path) {
    std::ifstream in(path);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string writeTemp(const std::string& name, const std::string& text) {
    const auto dir = std::filesystem::temp_directory_path() / "handson-grasp-replay-test";
    std::filesystem::create_directories(dir);
    const auto path = dir / name;
    std::ofstream(path) << text;
    return path.string();
}

// the error message of reading `text` (empty when it reads)
std::string readError(const std::string& text) {
    try {
        readHandObjectRecording(writeTemp("bad.json", text));
    } catch (const RecordingError& e) {
        return e.what();
    }
    return "";
}

TEST(HandObjectRecording, ReadsARealSequence) {
    if (!haveRealGrasps()) return;
    const HandObjectRecording rec = readHandObjectRecording(firstRecording());
    EXPECT_EQ(rec.objectName, "003_cracker_box");
    EXPECT_EQ(rec.side, Side::Right);
    EXPECT_EQ(rec.subject, "20200709-subject-01");
    EXPECT_DOUBLE_EQ(rec.rateHz, 25.0);
    EXPECT_NEAR(rec.massKg, 0.411, 1e-9);
    ASSERT_GT(rec.frames.size(), 20u);
    EXPECT_DOUBLE_EQ(rec.frames[1].time, 0.04);
    EXPECT_TRUE(std::filesystem::exists(rec.meshPath)) << rec.meshPath;
    EXPECT_NEAR(rec.frames[0].object.rotation.norm(), 1.0, 1e-12);
}

TEST(HandObjectRecording, RefusesBadFilesNamingTheLineAndField) {
    if (!haveRealGrasps()) return;
    const std::string good = readText(firstRecording());
    ASSERT_FALSE(good.empty());
    EXPECT_EQ(readError(good), "");
    const auto edited = [&](const std::string& from, const std::string& to) {
        std::string s = good;
        const std::size_t at = s.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos) s.replace(at, from.size(), to);
        return readError(s);
    };
    // each message names the file, the line and the field
    const std::string version = edited("\"version\":1", "\"version\":2");
    EXPECT_NE(version.find("bad.json:1: version:"), std::string::npos) << version;
    const std::string format = edited("hand-object-recording", "hand-recording");
    EXPECT_NE(format.find(":1: format:"), std::string::npos) << format;
    const std::string mass = edited("\"mass_kg\":0.411", "\"mass_kg\":-1");
    EXPECT_NE(mass.find(":6: object.mass_kg: must be above 0"), std::string::npos) << mass;
    const std::string side = edited("\"side\":\"right\",\"joints\"", "\"side\":\"up\",\"joints\"");
    EXPECT_NE(side.find(":5: hand.side:"), std::string::npos) << side;
    // frame 1 is on line 9: a NaN written as a string, a time that goes back, a missing joint
    const std::string nan =
        edited("{\"t\":0.04,\"joints\":[[0.3286", "{\"t\":0.04,\"joints\":[[\"NaN\"");
    EXPECT_NE(nan.find(":9: frames[1].joints[0][0]: not a number"), std::string::npos) << nan;
    const std::string back = edited("{\"t\":0.04,", "{\"t\":0.0,");
    EXPECT_NE(back.find(":9: frames[1].t: does not increase"), std::string::npos) << back;
    const std::string joints =
        edited("{\"t\":0.04,\"joints\":[[0.3286,0.0943,0.375],", "{\"t\":0.04,\"joints\":[");
    EXPECT_NE(joints.find(":9: frames[1].joints: must hold 21 points (has 20)"), std::string::npos)
        << joints;
    // truncated mid-frame: not JSON, with the line where it stops
    const std::string truncated = readError(good.substr(0, good.size() / 2));
    EXPECT_NE(truncated.find("(json): not valid JSON"), std::string::npos) << truncated;
    EXPECT_NE(readError("").find("empty"), std::string::npos);
    EXPECT_NE(readError("[1,2,3]").find("not a JSON object"), std::string::npos);
}

TEST(JointHand, BuildsAPalmFrameFromTheKnucklesForEitherHand) {
    if (!haveRealGrasps()) return;
    const HandObjectRecording rec = readHandObjectRecording(firstRecording());
    const Joints21& j = rec.frames[0].joints;
    for (Side side : kSides) {
        const JointHandResult r = mapJointHand(side, j);
        ASSERT_TRUE(r.hand);
        const Mat3 m = r.hand->palm.rotation.toRotationMatrix();
        EXPECT_NEAR((m.transpose() * m - Mat3::Identity()).norm(), 0.0, 1e-9);
        EXPECT_NEAR(m.determinant(), 1.0, 1e-9);
        // +z toward the middle finger's knuckle; x toward the thumb on a right hand
        EXPECT_GT(m.col(2).dot((j[9] - j[0]).normalized()), 0.99);
        const double towardThumb = m.col(0).dot(j[5] - j[17]);
        EXPECT_TRUE(side == Side::Right ? towardThumb > 0.0 : towardThumb < 0.0);
        EXPECT_EQ(r.hand->joint(1, kTip), j[8]);
        EXPECT_EQ(r.hand->joint(0, kCarp), j[1]);
    }
    Joints21 broken = j;
    broken[7].x() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(mapJointHand(Side::Right, broken).reason, RejectReason::NonFiniteValue);
    Joints21 flat = j;
    flat[5] = flat[17] = flat[9];
    EXPECT_EQ(mapJointHand(Side::Right, flat).reason, RejectReason::ZeroDirection);
}

TEST(GraspReplay, ASequencePlaysTheSameTwice) {
    if (!haveRealGrasps()) return;
    const HandObjectRecording rec = readHandObjectRecording(firstRecording());
    const graspreplay::ObjectPart part = graspreplay::loadObjectPart(rec.meshPath);
    graspreplay::ReplayOptions options;
    options.settings.graspRule = GraspRule::TrackedContacts;
    const auto a = graspreplay::replay(rec, part, InteractionMethod::Ours, options);
    const auto b = graspreplay::replay(rec, part, InteractionMethod::Ours, options);
    EXPECT_TRUE(a.personLifted);
    EXPECT_EQ(a.heldAtEnd, b.heldAtEnd);
    EXPECT_EQ(a.endError, b.endError);  // bit for bit
    EXPECT_EQ(a.followMedian, b.followMedian);
    EXPECT_EQ(a.firstGrasp, b.firstGrasp);
}

// What the workstation opens: the recording as a scene (its object where the person's stood, on a
// bench the size of its table) and its hand as a recording input, both in the bench's frame that
// grasp-replay plays in.
TEST(GraspReplay, ARecordingIsASceneAndAnInputForTheWorkstation) {
    if (!haveRealGrasps()) return;
    const HandObjectRecording rec = readHandObjectRecording(firstRecording());
    const SceneDescription scene = graspreplay::sceneOf(firstRecording());
    ASSERT_EQ(scene.parts.size(), 1u);
    const SceneObject& object = scene.parts[0];
    EXPECT_EQ(object.name, rec.objectName);
    EXPECT_EQ(object.geometry.type, "mesh");
    EXPECT_EQ(*object.mass, rec.massKg);
    EXPECT_DOUBLE_EQ(scene.benchSize.x(), rec.tableSizeX);
    EXPECT_DOUBLE_EQ(scene.benchSize.z(), rec.tableSizeZ);
    // on the bench (the table's centre moved to the origin), standing where it stood
    EXPECT_LT(std::abs(object.pose.position.x()), 0.5 * rec.tableSizeX);
    EXPECT_GT(object.pose.position.y(), 0.0);
    ASSERT_EQ(scene.tasks.size(), 1u);
    ASSERT_EQ(scene.tasks[0].steps.size(), 1u);
    EXPECT_EQ(scene.tasks[0].steps[0].part, "object");
    EXPECT_GT(scene.tasks[0].timeLimit, rec.frames.back().time);

    auto source = openRecording(firstRecording());
    const std::vector<HandFrame> frames = readAllFrames(*source);
    ASSERT_EQ(frames.size(), rec.frames.size());
    EXPECT_NE(source->description().find(rec.objectName), std::string::npos);
    const Vec3 shift = benchShift(rec);
    for (std::size_t k = 0; k < frames.size(); k += 10) {
        EXPECT_EQ(frames[k].timestamp, rec.frames[k].time);
        ASSERT_TRUE(frames[k].hand(rec.side).has_value());
        const JointHandResult mapped = rec.hand(k);
        ASSERT_TRUE(mapped.hand.has_value());
        EXPECT_LT(
            (frames[k].hand(rec.side)->palm.position - mapped.hand->palm.position - shift).norm(),
            1e-12);
    }
}

// A start the object does not keep on a flat bench alone (it leaned on what the recording does
// not hold) is propped where it stood until the method holds it, and only there: the prop does
// not lift it with the person's hand.
TEST(GraspReplay, AStartThatLeansOnWhatTheRecordingLacksIsPropped) {
    if (!haveRealGrasps()) return;
    const HandObjectRecording leaning = readHandObjectRecording(
        (realGrasps() / "052_extra_large_clamp" / "left-subject-01-20200709_153011.json").string());
    const graspreplay::ObjectPart clamp = graspreplay::loadObjectPart(leaning.meshPath);
    graspreplay::ReplayOptions options;
    options.settings.graspRule = GraspRule::TrackedContacts;
    const auto physics = graspreplay::replay(leaning, clamp, InteractionMethod::Physics, options);
    EXPECT_TRUE(physics.proppedStart);
    EXPECT_GT(physics.startDrift, 0.03);  // it topples on its own
    EXPECT_TRUE(physics.personLifted);
    EXPECT_FALSE(physics.lifted);
    EXPECT_GT(physics.endError, 0.1);  // still where it stood, not where the person took it
    const HandObjectRecording standing = readHandObjectRecording(firstRecording());
    const auto box = graspreplay::replay(standing, graspreplay::loadObjectPart(standing.meshPath),
                                         InteractionMethod::Ours, options);
    EXPECT_FALSE(box.proppedStart);
    EXPECT_LT(box.startDrift, 0.01);
    EXPECT_TRUE(box.heldAtEnd);
}

// The whole folder, every method the recordings can drive. The floors are a little under what
// the rules held when this was written (tracked-contacts 134 of 159 lifts, the gesture grab
// classifier 35; the skin-aperture rule 96): a change that loses grasps fails here. The
// issue's target (95 %) is not reached yet (docs/real-grasps.md).
// The rule of the last rounds, on the same folder: what the tracked rule is compared with.
TEST(GraspReplay, TheSkinApertureRuleHoldsWhatItHeld) {
    if (!haveRealGrasps()) return;
    const std::vector<std::string> files = graspreplay::findRecordings({realGrasps().string()});
    graspreplay::ReplayOptions options;
    options.settings.graspRule = GraspRule::SkinAperture;
    const auto results = graspreplay::replayAll(files, {InteractionMethod::Ours}, options, 0);
    const graspreplay::Tally t = graspreplay::tally(results, InteractionMethod::Ours);
    EXPECT_GE(t.heldAtEnd, 80);
    EXPECT_LE(t.heldAtEnd, 100);  // well below the tracked rule: the comparison holds
}

// The force balance (ContactWrench.h) is what grasps the bowls and hooks that no pair of bones
// opposes across: without it (the ablation) the tracked rule holds fewer, and no bowl that it
// holds is held by pairs alone.
TEST(GraspReplay, TheForceBalanceHoldsWhatPairsAloneDoNot) {
    if (!haveRealGrasps()) return;
    std::vector<std::string> bowls;
    for (const auto& f : graspreplay::findRecordings({(realGrasps() / "024_bowl").string()}))
        bowls.push_back(f);
    ASSERT_GE(bowls.size(), 9u);
    graspreplay::ReplayOptions options;
    options.settings.graspRule = GraspRule::TrackedContacts;
    const auto with = graspreplay::replayAll(bowls, {InteractionMethod::Ours}, options, 0);
    options.settings.forceBalance = false;
    const auto without = graspreplay::replayAll(bowls, {InteractionMethod::Ours}, options, 0);
    const long a = graspreplay::tally(with, InteractionMethod::Ours).heldAtEnd;
    const long b = graspreplay::tally(without, InteractionMethod::Ours).heldAtEnd;
    std::printf("bowls held: with the force balance %ld, pairs alone %ld of %zu\n", a, b,
                bowls.size());
    EXPECT_GE(a, b + 3);
}

// The load phase (HandSettings::liftOnsetSpeed): a part grasped where it stands stays there
// while the fingers settle, and the carry starts from where they ended up. Without it (the
// ablation) the hold taken as the pads first touched carries the part further from where the
// person had it, in both halves, and holds no more.
TEST(GraspReplay, TheLoadPhaseCarriesThePartWhereThePersonHadIt) {
    if (!haveRealGrasps()) return;
    const std::vector<std::string> files = graspreplay::findRecordings({realGrasps().string()});
    graspreplay::ReplayOptions options;
    options.settings.graspRule = GraspRule::TrackedContacts;
    const auto with = graspreplay::replayAll(files, {InteractionMethod::Ours}, options, 0);
    options.settings.liftOnsetSpeed = 0.0;
    const auto without = graspreplay::replayAll(files, {InteractionMethod::Ours}, options, 0);
    for (const char* half : {"decide", "report"}) {
        const graspreplay::Tally a = graspreplay::tally(with, InteractionMethod::Ours, "", half);
        const graspreplay::Tally b = graspreplay::tally(without, InteractionMethod::Ours, "", half);
        std::printf(
            "%s half: follow error %.1f mm with the load phase, %.1f without; held %ld, "
            "%ld\n",
            half, 1000.0 * a.followMedian, 1000.0 * b.followMedian, a.heldAtEnd, b.heldAtEnd);
        EXPECT_LT(a.followMedian, b.followMedian - 0.001) << half;
        EXPECT_GE(a.heldAtEnd, b.heldAtEnd) << half;
    }
}

// The finger stop (HandSettings::heldFingerDepth): the fingers the recordings put inside the
// object they hold touch it, are skinned and are drawn at its surface, and the grasp, decided
// from where the tracker puts them, holds no fewer. Without it (the ablation) the skin and the
// bones touch it from up to a centimetre inside. The cans and boxes: 40 sequences.
TEST(GraspReplay, TheFingerStopKeepsTheHeldHandOutOfThePart) {
    if (!haveRealGrasps()) return;
    std::vector<std::string> files;
    for (const char* object :
         {"002_master_chef_can", "004_sugar_box", "005_tomato_soup_can", "009_gelatin_box"}) {
        const auto some = graspreplay::findRecordings({(realGrasps() / object).string()});
        files.insert(files.end(), some.begin(), some.end());
    }
    ASSERT_EQ(files.size(), 40u);
    graspreplay::ReplayOptions options;
    options.settings.graspRule = GraspRule::TrackedContacts;
    const auto with = graspreplay::replayAll(files, {InteractionMethod::Ours}, options, 0);
    options.settings.heldFingerDepth = -1.0;
    const auto without = graspreplay::replayAll(files, {InteractionMethod::Ours}, options, 0);
    const graspreplay::Tally a = graspreplay::tally(with, InteractionMethod::Ours);
    const graspreplay::Tally b = graspreplay::tally(without, InteractionMethod::Ours);
    std::printf(
        "held %ld with the finger stop, %ld without; penetration p90 (median of runs): skin "
        "%.1f / %.1f mm, bones %.1f / %.1f mm, tracked bones %.1f / %.1f mm\n",
        a.heldAtEnd, b.heldAtEnd, 1000.0 * a.particlePenetrationP90,
        1000.0 * b.particlePenetrationP90, 1000.0 * a.bonePenetrationP90,
        1000.0 * b.bonePenetrationP90, 1000.0 * a.trackedPenetrationP90,
        1000.0 * b.trackedPenetrationP90);
    EXPECT_GE(a.heldAtEnd, b.heldAtEnd);
    EXPECT_LE(a.particlePenetrationP90, 0.005);
    EXPECT_LE(a.bonePenetrationP90, 0.002);
    EXPECT_GT(b.particlePenetrationP90, 0.005);
    EXPECT_GT(b.bonePenetrationP90, 0.005);
    // the tracked fingers are where the recording put them, deep inside, either way
    EXPECT_GT(a.trackedPenetrationP90, 0.006);
    EXPECT_GT(b.trackedPenetrationP90, 0.006);
}

TEST(GraspReplay, TheRealGraspsFolderHoldsAtLeastWhatItDid) {
    if (!haveRealGrasps()) return;
    const std::vector<std::string> files = graspreplay::findRecordings({realGrasps().string()});
    ASSERT_EQ(files.size(), 160u);
    graspreplay::ReplayOptions options;
    options.settings.graspRule = GraspRule::TrackedContacts;
    options.settings.gestureRule = GestureRule::GrabClassifier;
    const auto results = graspreplay::replayAll(
        files, {InteractionMethod::Ours, InteractionMethod::Gesture, InteractionMethod::Physics},
        options, 0);
    for (const auto& r : results)
        EXPECT_EQ(r.error, "") << r.file;
    const graspreplay::Tally ours = graspreplay::tally(results, InteractionMethod::Ours);
    const graspreplay::Tally gesture = graspreplay::tally(results, InteractionMethod::Gesture);
    const graspreplay::Tally physics = graspreplay::tally(results, InteractionMethod::Physics);
    EXPECT_EQ(ours.personLifted, 159);  // one bowl sequence stops before the lift
    EXPECT_GE(ours.heldAtEnd, 132);
    EXPECT_GE(gesture.heldAtEnd, 30);
    // the held hand touches from outside the part (issue 34: at most 5 mm at the 90th
    // percentile), though the recordings put the fingers inside it
    EXPECT_LE(ours.particlePenetrationP90, 0.005);
    EXPECT_LE(ours.bonePenetrationP90, 0.005);
    EXPECT_GT(ours.trackedPenetrationP90, ours.bonePenetrationP90);
    // one light bowl is flipped by a fingertip on its rim before any grasp (not fixed yet)
    EXPECT_LE(ours.flings, 1);
    // the frames' cost is the benchmark's (bench/GraspReplayBenchmark.cpp), not a timed test
    EXPECT_GT(ours.heldAtEnd, gesture.heldAtEnd);
    EXPECT_GT(ours.heldAtEnd, physics.heldAtEnd);
    // the halves: subject 01 (decided on) and subject 02 (kept apart) within 10 points
    const double decide =
        graspreplay::tally(results, InteractionMethod::Ours, "", "decide").heldRate();
    const double report =
        graspreplay::tally(results, InteractionMethod::Ours, "", "report").heldRate();
    EXPECT_NEAR(decide, report, 0.08);
    // the table names every object, and the JSON carries every run
    const std::string table = graspreplay::resultsTable(results);
    EXPECT_NE(table.find("052_extra_large_clamp"), std::string::npos);
    EXPECT_NE(table.find("report (subject 02)"), std::string::npos);
    const std::string csv = graspreplay::resultsCsv(results);
    EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 3 * 160);
}

}  // namespace
}  // namespace handson
