// A recording played at its own speed: play, pause, seek, speed, loop.

#include <handson/devices/DemoMotion.h>
#include <handson/devices/PlaybackTracker.h>

#include <gtest/gtest.h>

#include "../support/FrameCompare.h"
#include "../support/Recordings.h"

namespace handson {
namespace {

struct Fixture {
    double clock = 50.0;
    std::vector<HandFrame> frames = demoMotion();  // 110 Hz, 6 s
    PlaybackTracker tracker{frames, RecordingHeader{}, [this] { return clock; }};
};

TEST(PlaybackTracker, PlaysAtTheRecordedSpeedAndPausesAndResumes) {
    Fixture f;
    f.tracker.start();
    f.clock += 1.0;
    auto got = f.tracker.takeFrames();
    ASSERT_EQ(got.size(), 111u);  // t = 0 .. 1.0 s at 110 Hz
    for (std::size_t i = 0; i < got.size(); ++i)
        ASSERT_EQ(test::frameDifference(got[i], f.frames[i]), "");
    f.tracker.pause();
    f.clock += 2.0;
    EXPECT_TRUE(f.tracker.takeFrames().empty());
    EXPECT_TRUE(f.tracker.paused());
    EXPECT_NEAR(f.tracker.position(), 1.0, 1e-9);
    f.tracker.resume();
    f.clock += 0.5;
    got = f.tracker.takeFrames();
    EXPECT_EQ(got.size(), 55u);
    EXPECT_EQ(test::frameDifference(got.front(), f.frames[111]), "");
}

TEST(PlaybackTracker, SpeedAndSeekChangeWhatComesNext) {
    Fixture f;
    f.tracker.setSpeed(2.0);
    f.tracker.start();
    f.clock += 1.0;
    EXPECT_EQ(f.tracker.takeFrames().size(), 221u);  // two seconds of frames
    f.tracker.seek(0.5);                             // back
    EXPECT_EQ(f.tracker.seekCount(), 1);
    f.clock += 0.25;  // half a second of recording at speed 2
    auto got = f.tracker.takeFrames();
    ASSERT_FALSE(got.empty());
    EXPECT_NEAR(got.front().timestamp, 0.5, 1.0 / 110.0);
    EXPECT_NEAR(got.back().timestamp, 1.0, 1.0 / 110.0);
    f.tracker.seek(5.0);  // forward: the timeline goes on
    EXPECT_EQ(f.tracker.seekCount(), 1);
    f.tracker.setSpeed(-3.0);  // refused
    f.clock += 10.0;
    got = f.tracker.takeFrames();
    EXPECT_NEAR(got.front().timestamp, 5.0, 1.0 / 110.0);
    EXPECT_EQ(got.back().timestamp, f.frames.back().timestamp);
    EXPECT_TRUE(f.tracker.finished());
    EXPECT_EQ(f.tracker.status().state, TrackerState::HandsLost);
}

TEST(PlaybackTracker, LoopsWhenAsked) {
    Fixture f;
    f.tracker.setLoop(true);
    f.tracker.start();
    f.clock += 6.5;
    const auto got = f.tracker.takeFrames();
    EXPECT_GT(got.size(), f.frames.size());
    EXPECT_FALSE(f.tracker.finished());
    EXPECT_GE(f.tracker.seekCount(), 1);
}

TEST(PlaybackTracker, OpensEveryRecordingFormat) {
    const auto dir = test::recordingsDir();
    for (const auto& path : {dir / "wave.jsonl", dir / "raw" / "wave.json.lz"}) {
        double clock = 0.0;
        auto tracker = PlaybackTracker::open(path.string(), [&clock] { return clock; });
        EXPECT_NEAR(tracker->duration(), 0.954, 0.001);
        tracker->start();
        clock += 1.0;
        EXPECT_EQ(tracker->takeFrames().size(), 111u);
    }
    EXPECT_THROW(PlaybackTracker::open((dir / "nope.jsonl").string()), RecordingError);
}

}  // namespace
}  // namespace handson
