// Timestamps that jump, clocks that restart, pauses: one bad number costs one frame, never the
// stream.

#include <handson/core/TimestampGuard.h>

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace handson {
namespace {

constexpr double kRate = 90.0;

// Feeds `times` (s) and returns the verdicts; `used` gets the accepted (output) times.
std::vector<TimeVerdict> feed(TimestampGuard& guard, const std::vector<double>& times,
                              std::vector<double>* used = nullptr,
                              const std::vector<double>* walls = nullptr) {
    std::vector<TimeVerdict> out;
    for (std::size_t i = 0; i < times.size(); ++i) {
        double t = times[i];
        const std::optional<double> wall =
            walls ? std::optional<double>((*walls)[i]) : std::nullopt;
        const TimeVerdict v = guard.check(t, wall);
        out.push_back(v);
        if (used && (v == TimeVerdict::Accepted || v == TimeVerdict::AfterGap)) used->push_back(t);
    }
    return out;
}

std::vector<double> stream(int frames, double start = 0.0) {
    std::vector<double> t;
    for (int i = 0; i < frames; ++i)
        t.push_back(start + i / kRate);
    return t;
}

TEST(TimestampGuard, OneFrameFarInTheFutureLosesThatFrameOnly) {
    // +1 h, +1 day, +1 year, and the +-9e18 us of a hostile frame (9e12 s)
    for (const double jump : {3600.0, 86400.0, 3.15e7, 9e12, -9e12}) {
        SCOPED_TRACE(jump);
        TimestampGuard guard;
        std::vector<double> times = stream(200);
        times[100] += jump;
        std::vector<double> used;
        const auto verdicts = feed(guard, times, &used);
        EXPECT_EQ(verdicts[100], TimeVerdict::Jump);
        EXPECT_EQ(used.size(), 199u) << "every other frame is used";
        for (std::size_t i = 0; i < verdicts.size(); ++i) {
            if (i != 100) {
                EXPECT_EQ(verdicts[i], TimeVerdict::Accepted) << i;
            }
        }
    }
}

TEST(TimestampGuard, AClockThatRestartsIsFollowedAfterAFewFramesAndTimeKeepsIncreasing) {
    TimestampGuard guard;
    std::vector<double> times = stream(100, 5000.0);         // a service up for a while ...
    const std::vector<double> restarted = stream(100, 0.0);  // ... restarts its clock
    times.insert(times.end(), restarted.begin(), restarted.end());
    std::vector<double> used;
    const auto verdicts = feed(guard, times, &used);
    const int reanchor = guard.settings().reanchorFrames;
    for (int i = 0; i < reanchor; ++i)
        EXPECT_EQ(verdicts[static_cast<std::size_t>(100 + i)], TimeVerdict::Jump) << i;
    EXPECT_EQ(verdicts[static_cast<std::size_t>(100 + reanchor)], TimeVerdict::AfterGap);
    EXPECT_EQ(used.size(), 200u - static_cast<std::size_t>(reanchor));
    for (std::size_t i = 1; i < used.size(); ++i)
        ASSERT_GT(used[i], used[i - 1]) << "accepted times increase, frame " << i;
    // the new timeline continues after a marked pause, at the new clock's cadence
    EXPECT_GT(used[100] - used[99], guard.settings().maxFrameGap);
    EXPECT_NEAR(used.back() - used[100],
                restarted.back() - restarted[static_cast<std::size_t>(reanchor)], 1e-9);
}

TEST(TimestampGuard, AFileReadAheadKeepsARealPauseAtOnce) {
    TimestampGuard guard;
    const std::vector<double> before = stream(50), after = stream(50, 100.0);
    std::vector<double> times = before;
    times.insert(times.end(), after.begin(), after.end());
    std::vector<TimeVerdict> verdicts;
    for (std::size_t i = 0; i < times.size(); ++i) {
        double t = times[i];
        const std::optional<double> next =
            i + 1 < times.size() ? std::optional<double>(times[i + 1]) : std::nullopt;
        verdicts.push_back(guard.check(t, std::nullopt, next));
        if (i == 50) {
            EXPECT_EQ(t, 100.0) << "a pause ahead keeps its real time";
        }
    }
    EXPECT_EQ(verdicts[50], TimeVerdict::AfterGap);
    for (std::size_t i = 0; i < verdicts.size(); ++i) {
        if (i != 50) {
            EXPECT_EQ(verdicts[i], TimeVerdict::Accepted) << i;
        }
    }
}

TEST(TimestampGuard, ALivePauseThatTheWallClockConfirmsIsAcceptedAtOnce) {
    TimestampGuard guard;
    std::vector<double> times = stream(50), walls = stream(50, 1000.0);
    // the tracker paused for 30 s: its clock and the wall clock agree
    times.push_back(times.back() + 30.0);
    walls.push_back(walls.back() + 30.05);
    // a +1 day frame while only 11 ms of wall time passed: a jump
    times.push_back(times.back() + 86400.0);
    walls.push_back(walls.back() + 1.0 / kRate);
    times.push_back(times[50] + 2.0 / kRate);
    walls.push_back(walls.back() + 1.0 / kRate);
    const auto verdicts = feed(guard, times, nullptr, &walls);
    EXPECT_EQ(verdicts[50], TimeVerdict::AfterGap);
    EXPECT_EQ(verdicts[51], TimeVerdict::Jump);
    EXPECT_EQ(verdicts[52], TimeVerdict::Accepted);
}

TEST(TimestampGuard, OutOfOrderNonFiniteAndOutOfRangeTimes) {
    TimestampGuard guard;
    double t = 10.0;
    EXPECT_EQ(guard.check(t), TimeVerdict::Accepted);
    t = 10.0;
    EXPECT_EQ(guard.check(t), TimeVerdict::OutOfOrder);
    t = 9.99;
    EXPECT_EQ(guard.check(t), TimeVerdict::OutOfOrder);
    t = std::nan("");
    EXPECT_EQ(guard.check(t), TimeVerdict::NonFinite);
    t = 2e10;  // beyond any clock, even as the first time of a stream
    TimestampGuard fresh;
    EXPECT_EQ(fresh.check(t), TimeVerdict::Jump);
    EXPECT_FALSE(fresh.last().has_value());
}

TEST(TimestampGuard, SourcesFromOneToAThousandHertzWithJitterLoseNoFrame) {
    for (const double rate : {1.0, 10.0, 57.0, 90.0, 1000.0}) {
        SCOPED_TRACE(rate);
        TimestampGuard guard;
        std::vector<double> times;
        double t = 0.0;
        for (int i = 0; i < 200; ++i) {
            times.push_back(t);
            t += (1.0 + 0.05 * ((i * 7) % 3 - 1)) / rate;  // +-5 % jitter
        }
        const auto verdicts = feed(guard, times);
        for (std::size_t i = 0; i < verdicts.size(); ++i)
            ASSERT_EQ(verdicts[i], TimeVerdict::Accepted) << i;
    }
}

}  // namespace
}  // namespace handson
