#include <handson/devices/LeapRecording.h>
#include <handson/devices/Recording.h>
#include <handson/devices/Replay.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

#include "../support/Recordings.h"
#include "../support/TempDir.h"

namespace handson {
namespace {

using nlohmann::json;

std::string errorOf(const std::string& path) {
    try {
        LeapJsonlRecording r(path);
    } catch (const RecordingError& e) {
        return e.what();
    }
    return "";
}

TEST(LeapRecording, FilesThatAreNotRecordingsAreRefusedWithTheirNameAndWhy) {
    test::TempDir dir;
    const std::string missing = (dir.path() / "nope.jsonl").string();
    EXPECT_EQ(errorOf(missing), missing + ": no such file");
    EXPECT_NE(errorOf(dir.path().string()).find("is a directory"), std::string::npos);
    const auto empty = dir.file("empty.jsonl", {});
    EXPECT_EQ(errorOf(empty.string()), empty.string() + ": empty file, not a recording");
    const auto notFrames =
        dir.file("scene.jsonl", {R"({"parts":[]})", R"({"version":6})", "hello"});
    const std::string e = errorOf(notFrames.string());
    EXPECT_NE(e.find(notFrames.string()), std::string::npos) << e;
    EXPECT_NE(e.find("not a Leap Motion v6 recording"), std::string::npos) << e;
    EXPECT_NE(e.find("not_a_frame"), std::string::npos) << e;
}

// The first frame of a real recording, as JSON to mutate.
json firstRealFrame() {
    const auto files = test::recordingFiles();
    for (const auto& f : files) {
        if (f.filename() == "grab.jsonl") {
            std::ifstream in(f);
            std::string line;
            std::getline(in, line);
            return json::parse(line);
        }
    }
    ADD_FAILURE() << "grab.jsonl not found in " << test::recordingsDir();
    return json::object();
}

json shifted(json frame, long dtUs, double dxMm = 0.0) {
    frame["timestamp"] = frame["timestamp"].get<long>() + dtUs;
    if (!frame["hands"].empty()) {
        json& x = frame["hands"][0]["palmPosition"][0];
        x = x.get<double>() + dxMm;
    }
    return frame;
}

TEST(LeapRecording, GarbageLinesAreCountedByReasonAndTheStreamGoesOn) {
    const json good = firstRealFrame();
    ASSERT_TRUE(good.contains("hands"));
    std::vector<std::string> lines;
    long t = 0;
    auto next = [&](json f) {
        t += 9000;
        return shifted(std::move(f), t).dump();
    };
    lines.push_back(next(good));
    lines.push_back(next(good));
    {
        std::string nan = next(good);
        nan.replace(nan.find("\"palmNormal\":[") + 14, 1, "NaN,");  // NaN token
        lines.push_back(nan);
    }
    lines.push_back(next(good).substr(0, 300));  // truncated
    lines.push_back("");                         // blank lines are skipped, not frames
    {
        json f = good;
        f["pointables"] = json::array();
        lines.push_back(next(f));  // a hand with no fingers
    }
    {
        json f = good;
        f["hands"][0]["direction"] = {0, 0, 0};
        lines.push_back(next(f));  // zero-length direction
    }
    {
        json f = good;
        f["hands"] = json::array();
        lines.push_back(next(f));  // no hands
    }
    lines.push_back(shifted(good, t + 9000, 400.0).dump());  // 0.4 m in 9 ms
    t += 9000;
    lines.push_back(shifted(good, t - 50000).dump());  // out of order
    lines.push_back(R"({"event":{"type":"deviceEvent","state":{"attached":false}}})");
    lines.push_back(next(good));

    test::TempDir dir;
    const auto path = dir.file("garbage.jsonl", lines);
    LeapJsonlRecording recording(path.string());
    HandSimulator sim;
    const ReplayReport r = replay(recording, sim);
    EXPECT_EQ(r.framesRead, 11);
    EXPECT_EQ(r.framesUsed, 3);
    EXPECT_EQ(r.framesRejected, 8);
    EXPECT_EQ(r.frameRejections[RejectReason::NonFiniteValue], 1);
    EXPECT_EQ(r.frameRejections[RejectReason::MalformedJson], 1);
    EXPECT_EQ(r.frameRejections[RejectReason::NoFingers], 1);
    EXPECT_EQ(r.frameRejections[RejectReason::ZeroDirection], 1);
    EXPECT_EQ(r.frameRejections[RejectReason::NoHands], 1);
    EXPECT_EQ(r.frameRejections[RejectReason::PalmJump], 1);
    EXPECT_EQ(r.frameRejections[RejectReason::TimestampNotIncreasing], 1);
    EXPECT_EQ(r.frameRejections[RejectReason::NotAFrame], 1);
    EXPECT_EQ(r.firstRejection, "line 3: non_finite_value (hand 12, field palmNormal)");
    EXPECT_TRUE(r.handsSeen[sideIndex(Side::Right)]);
    EXPECT_TRUE(sim.hand(Side::Right).active);
}

// A real recording's lines.
std::vector<std::string> realLines(const std::string& name) {
    std::ifstream in(test::recordingsDir() / name);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) {
        if (!l.empty()) lines.push_back(l);
    }
    return lines;
}

TEST(LeapRecording, GarbageLinesBeforeTheFramesAreSkippedAndCountedNotAReasonToLoseThem) {
    std::vector<std::string> lines = {
        "garbage", "\x01\x02\xff binary", "{\"half\": ", R"({"version":6})", "[1,2,3]", "", "NaN",
        "{}"};
    const std::vector<std::string> real = realLines("confidence-74fps.jsonl");
    lines.insert(lines.end(), real.begin(), real.end());
    lines.push_back("a trailing line of text");
    test::TempDir dir;
    const auto path = dir.file("late.jsonl", lines);
    LeapJsonlRecording recording(path.string());
    HandSimulator sim;
    const ReplayReport r = replay(recording, sim);
    EXPECT_EQ(r.framesUsed + r.frameRejections[RejectReason::NoHands],
              static_cast<long>(real.size()))
        << "every real frame is read";
    EXPECT_EQ(r.framesRead, static_cast<long>(lines.size()) - 1);  // the empty line is no item
    EXPECT_EQ(r.framesRejected - r.frameRejections[RejectReason::NoHands], 8);
    EXPECT_EQ(r.firstRejection.rfind("line 1: ", 0), 0u) << r.firstRejection;
    ASSERT_FALSE(r.rejectedFrames.empty());
    EXPECT_EQ(r.rejectedFrames.front().line, 1);
    EXPECT_EQ(r.rejectedFrames.back().line, static_cast<long>(lines.size()));
    // only a file without any frame is refused
    const auto none = dir.file("none.jsonl", std::vector<std::string>(200, "{\"no\":1}"));
    const std::string e = errorOf(none.string());
    EXPECT_NE(e.find("none of its 200 lines is a frame"), std::string::npos) << e;
}

TEST(LeapRecording, ExtremeTimestampsLoseOnlyTheirFramesAndTheReplayFinishes) {
    const std::vector<std::string> real = realLines("pinch-57fps.jsonl");
    std::vector<std::string> lines = real;
    auto at = [&](std::size_t i, double us) {
        json j = json::parse(real[i]);
        j["timestamp"] = us;
        lines[i] = j.dump();
    };
    const double first = json::parse(real[0])["timestamp"].get<double>();
    at(20, first + 3600e6);   // +1 h
    at(40, first + 86400e6);  // +1 day
    at(60, first + 3.15e13);  // +1 year
    at(80, 9e18);             // beyond any clock
    at(100, -9e18);
    test::TempDir dir;
    const auto path = dir.file("jumps.jsonl", lines);
    LeapJsonlRecording recording(path.string());
    HandSimulator sim;
    const ReplayReport r = replay(recording, sim);
    EXPECT_EQ(r.frameRejections[RejectReason::TimestampJump], 5);
    EXPECT_EQ(r.framesRejected, 5);
    EXPECT_EQ(r.framesUsed, static_cast<long>(real.size()) - 5);
    EXPECT_EQ(r.gaps, 0);
    // the substeps cover the recording's real length, nothing more
    EXPECT_LT(r.substeps, static_cast<long>(r.durationSeconds * 240.0) + 2);
    std::vector<long> where;
    for (const RejectedFrame& f : r.rejectedFrames)
        where.push_back(f.line);
    EXPECT_EQ(where, (std::vector<long>{21, 41, 61, 81, 101}));
}

TEST(LeapRecording, AFirstFrameADayAheadCostsOnlyItself) {
    std::vector<std::string> lines = realLines("pinch-57fps.jsonl");
    json j = json::parse(lines[0]);
    j["timestamp"] = j["timestamp"].get<double>() + 86400e6;
    lines.insert(lines.begin(), j.dump());
    test::TempDir dir;
    const auto path = dir.file("first.jsonl", lines);
    LeapJsonlRecording recording(path.string());
    HandSimulator sim;
    const ReplayReport r = replay(recording, sim);
    // the first frame anchors the file's clock; the next frames, a day "earlier", re-anchor at
    // once (read ahead): what is lost is the first frame's hand time, not the recording
    EXPECT_GE(r.framesUsed, static_cast<long>(lines.size()) - 1);
    EXPECT_EQ(r.gaps, 1);
    EXPECT_LT(r.substeps, 240L * 10);
}

}  // namespace
}  // namespace handson
