// Every recording format HandsOn reads: leapjs-playback .json.lz (plain and packed), Leap v6
// .jsonl and HandsOn's own recordings; record then play back gives identical frames.

#include <handson/devices/DemoMotion.h>
#include <handson/devices/LeapPlayback.h>
#include <handson/devices/LzString.h>
#include <handson/devices/PlaybackTracker.h>
#include <handson/devices/Recording.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <sstream>

#include "../support/FrameCompare.h"
#include "../support/Recordings.h"
#include "../support/TempDir.h"

namespace handson {
namespace {

using nlohmann::json;

std::filesystem::path compressedOf(const std::filesystem::path& jsonl) {
    return jsonl.parent_path() / "raw" / (jsonl.stem().string() + ".json.lz");
}

std::vector<std::string> lines(const std::filesystem::path& p) {
    std::ifstream in(p);
    std::vector<std::string> out;
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty()) out.push_back(line);
    }
    return out;
}

TEST(LzString, RejectsWhatIsNotLzStringBase64) {
    EXPECT_EQ(lzStringDecompressFromBase64(""), std::string());
    EXPECT_FALSE(lzStringDecompressFromBase64("N4Ig...").has_value());  // '.' is not base64
    EXPECT_FALSE(lzStringDecompressFromBase64("{\"frames\":[]}").has_value());
    // valid characters, but the stream never reaches its end marker
    EXPECT_FALSE(lzStringDecompressFromBase64("AAAAAAAA").has_value());
}

TEST(LeapPlayback, EveryCompressedFileImportsToExactlyTheFramesOfItsJsonl) {
    const auto files = test::recordingFiles();
    ASSERT_GE(files.size(), 6u);
    bool sawPacked = false;
    for (const auto& jsonl : files) {
        SCOPED_TRACE(jsonl.filename().string());
        const LeapPlaybackDocument doc = readLeapPlayback(compressedOf(jsonl).string());
        sawPacked = sawPacked || doc.formatVersion >= 2.0;
        const auto expected = lines(jsonl);
        ASSERT_EQ(doc.frames.size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            ASSERT_EQ(json::parse(doc.frames[i]), json::parse(expected[i])) << "frame " << i;
        }
        // and the mapped HandFrames are the same, bit for bit
        auto fromLz = openRecording(compressedOf(jsonl).string());
        auto fromJsonl = openRecording(jsonl.string());
        long n = 0;
        while (auto a = fromJsonl->next()) {
            auto b = fromLz->next();
            ASSERT_TRUE(b.has_value());
            ASSERT_EQ(a->isFrame, b->isFrame);
            ASSERT_EQ(test::frameDifference(a->frame, b->frame), "") << "frame " << n;
            ++n;
        }
        EXPECT_FALSE(fromLz->next().has_value());
        EXPECT_EQ(n, static_cast<long>(expected.size()));
    }
    EXPECT_TRUE(sawPacked) << "pinch-57fps is the packed (formatVersion 2) recording";
}

TEST(LeapPlayback, BrokenFilesAreRefusedWithTheirNameAndWhy) {
    test::TempDir dir;
    auto errorOf = [](const std::filesystem::path& p) {
        try {
            openRecording(p.string());
        } catch (const RecordingError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const auto junk = dir.file("junk.json.lz", {"N4Ig..."});
    EXPECT_EQ(errorOf(junk),
              junk.string() + ": not a leapjs-playback file: not LZString base64 data");
    // a real file cut in half: the stream has no end
    const auto real = compressedOf(test::recordingsDir() / "wave.jsonl");
    std::ifstream in(real);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string text = buffer.str();
    const auto cut = dir.file("cut.json.lz", {text.substr(0, text.size() / 2)});
    EXPECT_NE(errorOf(cut).find(cut.string()), std::string::npos);
}

RecordingHeader testHeader() {
    RecordingHeader h;
    h.source = "script";
    h.device = "demo motion";
    h.frameRate = 110.0;
    h.mount = "leap-on-desk";
    h.mountTransform = MountTransform::leapOnDesk();
    h.created = "2026-12-13T00:00:00Z";
    return h;
}

TEST(Recording, RecordThenPlayBackGivesIdenticalFrames) {
    test::TempDir dir;
    // the demo motion (two hands, every field set) and a real recording (partial skeletons)
    std::vector<HandFrame> frames = demoMotion();
    auto real = openRecording((test::recordingsDir() / "confidence-74fps.jsonl").string());
    std::vector<HandFrame> realFrames = readAllFrames(*real);
    ASSERT_GT(realFrames.size(), 1000u);
    // one take: the real frames go on after the demo's (a clock that restarts is re-anchored,
    // see RecordingTimeline below)
    const double after = frames.back().timestamp + 0.01;
    for (HandFrame& f : realFrames)
        f.timestamp += after;
    frames.insert(frames.end(), realFrames.begin(), realFrames.end());
    const auto path = (dir.path() / "take.jsonl").string();
    {
        RecordingWriter writer(path, testHeader());
        for (const HandFrame& f : frames)
            writer.write(f);
        writer.close();
        EXPECT_EQ(writer.framesWritten(), static_cast<long>(frames.size()));
    }
    auto source = openRecording(path);
    auto* own = dynamic_cast<HandsOnRecording*>(source.get());
    ASSERT_NE(own, nullptr) << "a HandsOn recording is recognised by its header";
    EXPECT_EQ(own->header().source, "script");
    EXPECT_EQ(own->header().frameRate, 110.0);
    EXPECT_TRUE(own->header().mountTransform.trackerToWorld.isApprox(
        MountTransform::leapOnDesk().trackerToWorld, 0.0));
    long skipped = -1;
    const std::vector<HandFrame> back = readAllFrames(*source, &skipped);
    EXPECT_EQ(skipped, 0);
    ASSERT_EQ(back.size(), frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
        ASSERT_EQ(test::frameDifference(frames[i], back[i]), "") << "frame " << i;
    }
}

TEST(Recording, BadLinesNameTheFileLineAndField) {
    test::TempDir dir;
    const auto path = (dir.path() / "take.jsonl").string();
    {
        RecordingWriter writer(path, testHeader());
        writer.write(demoMotion().at(10));
    }
    std::vector<std::string> content = lines(path);
    json frame = json::parse(content[1]);
    frame["right"]["palm"] = json::array({1, 2, 3});
    content.push_back(frame.dump());
    frame = json::parse(content[1]);
    frame["left"]["grab"] = "strong";
    content.push_back(frame.dump());
    content.push_back("{\"t\": 1.0, \"right\": {\"id\": 3");
    const auto bad = dir.file("bad.jsonl", content);
    auto source = openRecording(bad.string());
    auto first = source->next();
    ASSERT_TRUE(first && first->isFrame);
    auto palm = source->next();
    ASSERT_TRUE(palm && !palm->isFrame);
    EXPECT_EQ(palm->line, 3);
    EXPECT_EQ(palm->detail, bad.string() + ":3: field 'right.palm': expected 7 numbers");
    auto grab = source->next();
    ASSERT_TRUE(grab && !grab->isFrame);
    EXPECT_EQ(grab->detail, bad.string() + ":4: field 'left.grab': expected a number, got string");
    auto truncated = source->next();
    ASSERT_TRUE(truncated && !truncated->isFrame);
    EXPECT_NE(truncated->detail.find(bad.string() + ":5: not JSON"), std::string::npos);
    EXPECT_FALSE(source->next().has_value());

    // a header from a newer HandsOn is refused, naming the field
    json header = json::parse(content[0]);
    header["version"] = 7;
    const auto newer = dir.file("newer.jsonl", {header.dump(), content[1]});
    try {
        openRecording(newer.string());
        ADD_FAILURE() << "a version 7 recording was accepted";
    } catch (const RecordingError& e) {
        EXPECT_EQ(std::string(e.what()),
                  newer.string() +
                      ":1: field 'version': format version 7 is not one this "
                      "HandsOn reads (1 to 1)");
    }
}

TEST(Recording, AFileThatCannotBeCreatedIsAClearError) {
    try {
        RecordingWriter writer("/nonexistent-folder/take.jsonl", testHeader());
        ADD_FAILURE() << "no error";
    } catch (const RecordingError& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/take.jsonl: cannot create"),
                  std::string::npos);
    }
}

TEST(RecordingTimeline, JumpsInAHandsOnRecordingAreSkippedAndARestartedClockIsFollowed) {
    test::TempDir dir;
    std::vector<HandFrame> frames = demoMotion();
    ASSERT_GT(frames.size(), 300u);
    const std::size_t n = frames.size();
    frames[50].timestamp += 86400.0;  // a day ahead
    frames[80].timestamp = 9e12;      // beyond any clock
    frames[81].timestamp = -9e12;
    // and a second take appended whose clock starts at 0 again
    std::vector<HandFrame> second = demoMotion();
    second.resize(100);
    frames.insert(frames.end(), second.begin(), second.end());
    const auto path = (dir.path() / "jumps.jsonl").string();
    {
        RecordingWriter writer(path, testHeader());
        for (const HandFrame& f : frames)
            writer.write(f);
        writer.close();
    }
    auto source = openRecording(path);
    long skipped = -1;
    const std::vector<HandFrame> back = readAllFrames(*source, &skipped);
    EXPECT_EQ(skipped, 3);
    ASSERT_EQ(back.size(), n - 3 + 100);
    for (std::size_t i = 1; i < back.size(); ++i)
        ASSERT_GT(back[i].timestamp, back[i - 1].timestamp) << "frame " << i;
    // the second take follows after a marked pause, at its own cadence
    const double pause = back[n - 3].timestamp - back[n - 4].timestamp;
    EXPECT_GT(pause, TimestampSettings{}.maxFrameGap);
    EXPECT_NEAR(back.back().timestamp - back[n - 3].timestamp,
                second.back().timestamp - second.front().timestamp, 1e-9);
    // and playback of it finishes
    auto playback = PlaybackTracker::open(path);
    EXPECT_NEAR(playback->duration(), back.back().timestamp - back.front().timestamp, 1e-9);
}

}  // namespace
}  // namespace handson
