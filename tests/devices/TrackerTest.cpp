// The parts every tracker shares: the short-dropout hold, the frame queue, state and rates.

#include <handson/devices/DemoMotion.h>
#include <handson/devices/Tracker.h>

#include <gtest/gtest.h>

#include "../support/FrameCompare.h"

namespace handson {
namespace {

// A tracker the test feeds by hand, on a clock the test sets.
class ManualTracker : public TrackerBase {
  public:
    explicit ManualTracker(double* clock) : TrackerBase(0.15, [clock] { return *clock; }) {}
    std::string kind() const override { return "manual"; }
    void start() override { setState(TrackerState::Searching); }
    void stop() override { setState(TrackerState::Stopped); }
    RecordingHeader recordingHeader() const override { return {}; }
    using TrackerBase::deliver;
};

// Two-hand frames at 100 Hz with both hands missing between `gapFrom` and `gapTo` (s).
std::vector<HandFrame> framesWithGap(double gapFrom, double gapTo) {
    std::vector<HandFrame> frames = demoMotion();
    for (HandFrame& f : frames) {
        if (f.timestamp > gapFrom && f.timestamp < gapTo) {
            f.left.reset();
            f.right.reset();
        }
    }
    return frames;
}

TEST(DropoutHold, AHundredMillisecondGapKeepsTheHandFiveHundredRemoveIt) {
    for (const double gap : {0.1, 0.5}) {
        SCOPED_TRACE(gap);
        DropoutHold hold(0.15);
        const auto frames = framesWithGap(2.0, 2.0 + gap);
        bool everLost = false;
        for (const HandFrame& f : frames) {
            const HandFrame out = hold.apply(f);
            if (f.handCount() == 2) {
                ASSERT_EQ(test::frameDifference(out, f), "") << "tracked frames pass unchanged";
            } else {
                const bool kept = out.handCount() == 2;
                if (!kept) everLost = true;
                if (gap == 0.1) {
                    ASSERT_TRUE(kept) << "at " << f.timestamp;
                }
                if (kept) {
                    EXPECT_LT(f.timestamp - 2.0, 0.15 + 1e-9);
                }
            }
        }
        EXPECT_EQ(everLost, gap == 0.5);
    }
}

TEST(DropoutHold, AHeldHandIsTheLastTrackedPose) {
    DropoutHold hold(0.15);
    const auto frames = framesWithGap(2.0, 2.1);
    HandFrame lastTracked;
    for (const HandFrame& f : frames) {
        const HandFrame out = hold.apply(f);
        if (f.handCount() == 2) {
            lastTracked = f;
        } else {
            ASSERT_TRUE(out.right.has_value());
            EXPECT_EQ(out.right->palm.position, lastTracked.right->palm.position);
        }
    }
}

TEST(TrackerBase, HandsThatStopComingAreHeldThenAbsentAndTheStateSaysSo) {
    double clock = 100.0;
    ManualTracker tracker(&clock);
    tracker.start();
    EXPECT_EQ(tracker.status().state, TrackerState::Searching);
    EXPECT_FALSE(tracker.latest().has_value());
    const auto frames = demoMotion();
    for (std::size_t i = 0; i < 200; ++i) {
        clock = 100.0 + frames[i].timestamp;
        ASSERT_TRUE(tracker.deliver(frames[i]));
    }
    EXPECT_EQ(tracker.status().state, TrackerState::Streaming);
    EXPECT_NEAR(tracker.status().frameRate, 110.0, 1.0);
    EXPECT_NEAR(tracker.status().confidence, 1.0, 1e-12);
    const double last = clock;
    // the stream goes silent: 100 ms later the hands are still there ...
    clock = last + 0.1;
    ASSERT_EQ(tracker.latest()->handCount(), 2);
    EXPECT_EQ(tracker.status().state, TrackerState::Streaming);
    // ... 500 ms later they are gone
    clock = last + 0.5;
    EXPECT_EQ(tracker.latest()->handCount(), 0);
    EXPECT_EQ(tracker.status().state, TrackerState::HandsLost);

    // every frame is handed over once, in order
    const auto taken = tracker.takeFrames();
    ASSERT_EQ(taken.size(), 200u);
    for (std::size_t i = 0; i < taken.size(); ++i)
        ASSERT_EQ(test::frameDifference(taken[i], frames[i]), "");
    EXPECT_TRUE(tracker.takeFrames().empty());
}

TEST(TrackerBase, FramesNotNewerThanTheLastAreRejectedAsOutOfOrder) {
    double clock = 0.0;
    ManualTracker tracker(&clock);
    const auto frames = demoMotion();
    EXPECT_TRUE(tracker.deliver(frames[5]));
    EXPECT_FALSE(tracker.deliver(frames[5]));
    EXPECT_FALSE(tracker.deliver(frames[3]));
    EXPECT_TRUE(tracker.deliver(frames[6]));
    const TrackerStatus s = tracker.status();
    EXPECT_EQ(s.framesReceived, 2);
    EXPECT_EQ(s.messagesRejected, 2);
    EXPECT_EQ(s.rejectedByReason.at("out_of_order"), 2);
}

TEST(TrackerBase, AQueueNobodyEmptiesIsBoundedAndCountsWhatItDropped) {
    double clock = 0.0;
    ManualTracker tracker(&clock);
    HandFrame f = demoMotion().front();
    const std::size_t n = TrackerBase::kMaxQueuedFrames + 10;
    for (std::size_t i = 0; i < n; ++i) {
        f.timestamp = static_cast<double>(i) * 0.01;
        tracker.deliver(f);
    }
    EXPECT_EQ(tracker.takeFrames().size(), TrackerBase::kMaxQueuedFrames);
    EXPECT_EQ(tracker.status().rejectedByReason.at("queue_overflow"), 10);
}

TEST(TrackerState, EveryStateHasAName) {
    EXPECT_EQ(trackerStateName(TrackerState::Stopped), "stopped");
    EXPECT_EQ(trackerStateName(TrackerState::HandsLost), "hands lost");
    EXPECT_EQ(trackerStateName(TrackerState::Error), "error");
}

}  // namespace
}  // namespace handson
