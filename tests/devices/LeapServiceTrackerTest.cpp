// The Leap tracker against a real WebSocket server on loopback: every real recording streamed
// at its recorded rate, the newer bridge's quirks, garbage between frames, and a service that
// goes away mid-stream and comes back.

#include <handson/devices/LeapServiceTracker.h>
#include <handson/devices/Recording.h>
#include <handson/devices/Sources.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <QElapsedTimer>
#include <QProcess>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <map>

#include "../support/FrameCompare.h"
#include "../support/LeapServer.h"
#include "../support/Recordings.h"

namespace handson {
namespace {

using nlohmann::json;

constexpr double kTolerance = 1e-9;  // m, s: the same text parsed on both sides

struct RecordingData {
    std::vector<std::string> lines;
    std::vector<std::int64_t> timestampsUs;
    std::vector<HandFrame> frames;  ///< what the file gives through the recording reader
};

RecordingData load(const std::string& name) {
    RecordingData d;
    const auto path = test::recordingsDir() / name;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        d.lines.push_back(line);
        d.timestampsUs.push_back(json::parse(line)["timestamp"].get<std::int64_t>());
    }
    auto source = openRecording(path.string());
    d.frames = readAllFrames(*source);
    if (d.frames.size() != d.lines.size()) ADD_FAILURE() << name << ": frames and lines differ";
    return d;
}

LeapServiceOptions optionsFor(const test::LeapServer& server) {
    LeapServiceOptions o;
    o.url = server.url();
    o.firstRetrySeconds = 0.05;
    o.maxRetrySeconds = 0.4;
    return o;
}

// Sends lines [from, to) at the pace of their timestamps.
void streamAtRecordedRate(test::LeapServer& server, const RecordingData& d, std::size_t from,
                          std::size_t to) {
    QElapsedTimer clock;
    clock.start();
    for (std::size_t i = from; i < to; ++i) {
        const double due = static_cast<double>(d.timestampsUs[i] - d.timestampsUs[from]) * 1e-3;
        const auto wait = static_cast<int>(due - static_cast<double>(clock.elapsed()));
        if (wait > 0) test::spin(wait);
        server.send(d.lines[i]);
        QCoreApplication::processEvents();
    }
}

void expectSameFrames(const std::vector<HandFrame>& got, const std::vector<HandFrame>& want) {
    ASSERT_EQ(got.size(), want.size());
    for (std::size_t i = 0; i < want.size(); ++i) {
        ASSERT_EQ(test::frameDifference(got[i], want[i], kTolerance), "") << "frame " << i;
    }
}

class EveryRecording : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryRecording, StreamedAtItsRecordedRateEveryFrameArrivesAsInTheFile) {
    const RecordingData d = load(GetParam());
    ASSERT_FALSE(d.lines.empty());
    test::LeapServer server;
    LeapServiceTracker tracker(optionsFor(server));
    tracker.start();
    ASSERT_TRUE(test::spinUntil([&] { return server.hasClient(); }, 3000));
    server.send(R"({"serviceVersion":"2.0.0+15368","version":6})");
    server.send(R"({"event":{"type":"deviceEvent","state":{"attached":true,"streaming":true,)"
                R"("id":"LP00000000001","type":"peripheral"}}})");
    ASSERT_TRUE(test::spinUntil([&] { return server.received.size() >= 2; }, 2000));
    EXPECT_EQ(server.received[0], R"({"background":true})");
    EXPECT_EQ(server.received[1], R"({"focused":true})");

    streamAtRecordedRate(server, d, 0, d.lines.size());
    ASSERT_TRUE(test::spinUntil(
        [&] { return tracker.status().framesReceived == static_cast<long>(d.lines.size()); },
        3000));
    const TrackerStatus s = tracker.status();
    EXPECT_EQ(s.state, TrackerState::Streaming);
    EXPECT_EQ(s.device, "Leap Motion service 2.0.0+15368");
    EXPECT_EQ(s.messagesRejected, 0);
    // the rate the tracker measures is the recording's (from the frames' own timestamps)
    const double seconds =
        static_cast<double>(d.timestampsUs.back() - d.timestampsUs.front()) * 1e-6;
    EXPECT_NEAR(s.frameRate, static_cast<double>(d.lines.size() - 1) / seconds, 0.35 * s.frameRate);
    expectSameFrames(tracker.takeFrames(), d.frames);
    EXPECT_TRUE(tracker.takeFrames().empty()) << "frames are handed over once";
    tracker.stop();
    EXPECT_EQ(tracker.status().state, TrackerState::Stopped);
}

INSTANTIATE_TEST_SUITE_P(LeapServiceTracker, EveryRecording,
                         ::testing::Values("pinch-57fps.jsonl", "grab.jsonl",
                                           "HandSplay-110fps.jsonl", "rollAndPitchCropped.jsonl",
                                           "wave.jsonl", "confidence-74fps.jsonl"),
                         [](const auto& p) {
                             std::string n = p.param.substr(0, p.param.find('.'));
                             for (char& c : n)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return n;
                         });

TEST(LeapServiceTracker, SurvivesTheNewerBridgesGreetingAndQuirks) {
    RecordingData d = load("confidence-74fps.jsonl");  // left and right hands
    test::LeapServer server;
    LeapServiceTracker tracker(optionsFor(server));
    tracker.start();
    ASSERT_TRUE(test::spinUntil([&] { return server.hasClient(); }, 3000));
    server.send(R"({"version":6})");  // no serviceVersion
    for (std::size_t i = 0; i < d.lines.size(); ++i) {
        json f = json::parse(d.lines[i]);
        f.erase("interactionBox");  // the newer bridge omits these
        for (auto& h : f["hands"]) {
            h.erase("stabilizedPalmPosition");
            h["timeVisible"] = "undefined";
            h["newBridgeField"] = {{"x", 1}};  // unknown keys
        }
        for (auto& p : f["pointables"]) {
            p.erase("stabilizedTipPosition");
            p["length"] = -1;  // unreliable
        }
        server.send(f.dump());
        if (i % 100 == 50) server.send("undefined");  // what it sends with more than two hands
        if (i % 20 == 0) QCoreApplication::processEvents();
    }
    ASSERT_TRUE(test::spinUntil(
        [&] { return tracker.status().framesReceived == static_cast<long>(d.lines.size()); },
        5000));
    const TrackerStatus s = tracker.status();
    EXPECT_EQ(s.device, "Leap Motion service (protocol v6)");
    const long undefinedSent = static_cast<long>((d.lines.size() + 49) / 100);
    EXPECT_EQ(s.rejectedByReason.at("malformed_json"), undefinedSent);
    EXPECT_EQ(s.messagesRejected, undefinedSent);
    expectSameFrames(tracker.takeFrames(), d.frames);
}

TEST(LeapServiceTracker, SkipsAndCountsGarbageBetweenFramesAndTheStreamGoesOn) {
    const RecordingData d = load("grab.jsonl");
    test::LeapServer server;
    LeapServiceTracker tracker(optionsFor(server));
    tracker.start();
    ASSERT_TRUE(test::spinUntil([&] { return server.hasClient(); }, 3000));
    server.send(R"({"serviceVersion":"2.0.0+15368","version":6})");
    long garbage = 0;
    for (std::size_t i = 0; i < d.lines.size(); ++i) {
        server.send(d.lines[i]);
        switch (i % 7) {
            case 1:
                server.send("undefined");
                break;
            case 2:
                server.send(d.lines[i].substr(0, d.lines[i].size() / 2));
                break;  // truncated
            case 3:
                server.sendBinary(std::string("\x00\x01\xff binary", 10));
                break;
            case 4:
                server.send(i > 0 ? d.lines[i - 1] : d.lines[i]);
                break;  // out of order
            case 5:
                server.send(R"({"hello":"world"})");
                break;  // not a frame
            default:
                continue;
        }
        ++garbage;
        if (i % 10 == 0) QCoreApplication::processEvents();
    }
    ASSERT_TRUE(test::spinUntil(
        [&] { return tracker.status().framesReceived == static_cast<long>(d.lines.size()); },
        5000));
    test::spin(50);
    const TrackerStatus s = tracker.status();
    EXPECT_EQ(s.framesReceived, static_cast<long>(d.lines.size()));
    EXPECT_EQ(s.messagesRejected, garbage);
    for (const char* reason : {"malformed_json", "binary_message", "out_of_order", "not_a_frame"}) {
        EXPECT_GT(s.rejectedByReason.count(reason), 0u) << reason;
    }
    EXPECT_EQ(s.rejectedByReason.at("binary_message"), static_cast<long>((d.lines.size() + 3) / 7));
    expectSameFrames(tracker.takeFrames(), d.frames);
}

TEST(LeapServiceTracker, ReconnectsWhenTheServiceComesBackAndMissesNoFrameAfterIt) {
    const RecordingData d = load("HandSplay-110fps.jsonl");
    const std::size_t half = d.lines.size() / 2;
    test::LeapServer server;
    const quint16 port = server.port();
    LeapServiceTracker tracker(optionsFor(server));
    tracker.start();
    ASSERT_TRUE(test::spinUntil([&] { return server.hasClient(); }, 3000));
    server.send(R"({"serviceVersion":"2.0.0+15368","version":6})");
    streamAtRecordedRate(server, d, 0, half);
    ASSERT_TRUE(test::spinUntil(
        [&] { return tracker.status().framesReceived == static_cast<long>(half); }, 3000));

    server.close();  // the service goes away mid-stream
    ASSERT_TRUE(test::spinUntil(
        [&] { return tracker.status().state == TrackerState::Disconnected; }, 3000));
    EXPECT_NE(tracker.status().detail.find("retrying in"), std::string::npos)
        << tracker.status().detail;
    test::spin(600);  // a few failed retries while it is down
    EXPECT_EQ(tracker.status().state, TrackerState::Disconnected);
    EXPECT_NE(tracker.status().detail.find("no Leap service"), std::string::npos)
        << tracker.status().detail;
    // the held hand is let go once the hold is over
    ASSERT_TRUE(tracker.latest().has_value());
    EXPECT_EQ(tracker.latest()->handCount(), 0);

    ASSERT_TRUE(server.listen(port));  // and comes back on the same port
    ASSERT_TRUE(test::spinUntil([&] { return server.hasClient(); }, 3000));
    ASSERT_TRUE(test::spinUntil([&] { return tracker.status().reconnects == 1; }, 3000));
    server.send(R"({"serviceVersion":"2.0.0+15368","version":6})");
    streamAtRecordedRate(server, d, half, d.lines.size());
    ASSERT_TRUE(test::spinUntil(
        [&] { return tracker.status().framesReceived == static_cast<long>(d.lines.size()); },
        3000));
    test::spin(50);
    const TrackerStatus s = tracker.status();
    EXPECT_EQ(s.framesReceived, static_cast<long>(d.lines.size()));
    EXPECT_EQ(s.reconnects, 1);
    EXPECT_EQ(s.state, TrackerState::Streaming);
    expectSameFrames(tracker.takeFrames(), d.frames);
}

// A line of `d` with its timestamp replaced.
std::string withTimestamp(const std::string& line, std::int64_t us) {
    json j = json::parse(line);
    j["timestamp"] = us;
    return j.dump();
}

TEST(LeapServiceTracker, OneFrameADayAheadLosesThatFrameOnly) {
    RecordingData d = load("pinch-57fps.jsonl");
    const std::size_t bad = d.lines.size() / 2;
    d.lines[bad] = withTimestamp(d.lines[bad], d.timestampsUs[bad] + 86400LL * 1000000LL);
    test::LeapServer server;
    LeapServiceTracker tracker(optionsFor(server));
    tracker.start();
    ASSERT_TRUE(test::spinUntil([&] { return server.hasClient(); }, 3000));
    server.send(R"({"serviceVersion":"2.0.0+15368","version":6})");
    streamAtRecordedRate(server, d, 0, d.lines.size());
    ASSERT_TRUE(test::spinUntil(
        [&] { return tracker.status().framesReceived == static_cast<long>(d.lines.size() - 1); },
        3000));
    test::spin(50);
    const TrackerStatus s = tracker.status();
    EXPECT_EQ(s.framesReceived, static_cast<long>(d.lines.size() - 1));
    EXPECT_EQ(s.rejectedByReason.at("timestamp_jump"), 1);
    EXPECT_EQ(s.rejectedByReason.count("out_of_order"), 0u) << "the stream is not dead after it";
    std::vector<HandFrame> want = d.frames;
    want.erase(want.begin() + static_cast<std::ptrdiff_t>(bad));
    expectSameFrames(tracker.takeFrames(), want);
}

TEST(LeapServiceTracker, AServiceThatRestartsItsClockLeavesTheOutageVisible) {
    const RecordingData d = load("pinch-57fps.jsonl");
    const std::size_t half = d.lines.size() / 2;
    test::LeapServer server;
    const quint16 port = server.port();
    LeapServiceTracker tracker(optionsFor(server));
    tracker.start();
    ASSERT_TRUE(test::spinUntil([&] { return server.hasClient(); }, 3000));
    streamAtRecordedRate(server, d, 0, half);
    ASSERT_TRUE(test::spinUntil(
        [&] { return tracker.status().framesReceived == static_cast<long>(half); }, 3000));
    server.close();
    QElapsedTimer outage;
    outage.start();
    test::spin(700);
    ASSERT_TRUE(server.listen(port));
    ASSERT_TRUE(test::spinUntil([&] { return tracker.status().reconnects == 1; }, 3000));
    // the restarted service counts from a small number again
    RecordingData again = d;
    for (std::size_t i = half; i < again.lines.size(); ++i) {
        again.timestampsUs[i] = 1000 + (d.timestampsUs[i] - d.timestampsUs[half]);
        again.lines[i] = withTimestamp(d.lines[i], again.timestampsUs[i]);
    }
    streamAtRecordedRate(server, again, half, again.lines.size());
    ASSERT_TRUE(test::spinUntil(
        [&] { return tracker.status().framesReceived == static_cast<long>(d.lines.size()); },
        3000));
    const double outageSeconds = static_cast<double>(outage.elapsed()) * 1e-3;
    const std::vector<HandFrame> got = tracker.takeFrames();
    ASSERT_EQ(got.size(), d.lines.size());
    const double step = got[half].timestamp - got[half - 1].timestamp;
    EXPECT_GT(step, 0.6) << "the outage shows in the times, not hidden as +1 ms";
    EXPECT_LT(step, outageSeconds + 0.5);
    for (std::size_t i = 1; i < got.size(); ++i)
        ASSERT_GT(got[i].timestamp, got[i - 1].timestamp) << i;
}

TEST(LeapServiceTracker, AHostileGreetingIsShownEscapedAndShort) {
    test::LeapServer server;
    LeapServiceTracker tracker(optionsFor(server));
    tracker.start();
    ASSERT_TRUE(test::spinUntil([&] { return server.hasClient(); }, 3000));
    // a terminal escape that clears the screen and turns the text red, then a flood
    json greeting{{"version", 6},
                  {"serviceVersion", "\x1b[2J\x1b[31mEVIL\a" + std::string(5000, 'A')}};
    server.send(greeting.dump());
    ASSERT_TRUE(test::spinUntil([&] { return !tracker.status().device.empty(); }, 3000));
    const std::string device = tracker.status().device;
    EXPECT_EQ(device.find('\x1b'), std::string::npos) << device;
    EXPECT_EQ(device.find('\a'), std::string::npos) << device;
    EXPECT_NE(device.find("\\x1B[2J"), std::string::npos) << device;
    EXPECT_LT(device.size(), 120u);
}

TEST(LeapServiceTracker, NoServiceIsAStateWithItsReasonNotACrash) {
    quint16 freePort = 0;
    {
        test::LeapServer probe;  // a port that nothing listens on once this closes
        freePort = probe.port();
    }
    LeapServiceOptions o;
    o.url = "ws://127.0.0.1:" + std::to_string(freePort) + "/v6.json";
    o.firstRetrySeconds = 0.05;
    LeapServiceTracker tracker(o);
    tracker.start();
    ASSERT_TRUE(test::spinUntil(
        [&] { return tracker.status().state == TrackerState::Disconnected; }, 3000));
    EXPECT_NE(tracker.status().detail.find("no Leap service at " + o.url), std::string::npos)
        << tracker.status().detail;
    EXPECT_FALSE(tracker.latest().has_value());
    EXPECT_TRUE(tracker.takeFrames().empty());
    tracker.stop();
    EXPECT_EQ(tracker.status().state, TrackerState::Stopped);

    LeapServiceOptions bad;
    bad.url = "http://localhost:6437";
    LeapServiceTracker wrong(bad);
    wrong.start();
    EXPECT_EQ(wrong.status().state, TrackerState::Error);
    EXPECT_NE(wrong.status().detail.find("not a WebSocket URL"), std::string::npos);
}

TEST(LeapServiceTracker, StartingStoppingAndSwitchingManyTimesWhileStreamingIsSafe) {
    const RecordingData d = load("wave.jsonl");
    test::LeapServer server;
    long delivered = 0;
    for (int round = 0; round < 30; ++round) {
        const int before = server.connections;
        auto tracker = std::make_unique<LeapServiceTracker>(optionsFor(server));
        tracker->start();
        if (round % 3 == 0) tracker->start();  // starting twice opens no second connection
        ASSERT_TRUE(test::spinUntil([&] { return server.connections > before; }, 3000));
        for (std::size_t i = 0; i < d.lines.size(); i += 10)
            server.send(d.lines[i]);
        QCoreApplication::processEvents();
        if (round % 5 == 0) {
            tracker->stop();
            tracker->start();  // restarted after a stop
            ASSERT_TRUE(test::spinUntil([&] { return server.connections > before + 1; }, 3000));
        }
        test::spin(5);
        delivered += tracker->status().framesReceived;
        if (round % 2 == 0) tracker->stop();
        tracker.reset();  // destroyed while the server still talks to it
        QCoreApplication::processEvents();
    }
    EXPECT_EQ(server.connections, 30 + 6);
    EXPECT_GT(delivered, 0);
}

// What the GUI's input panel does: switch between every kind of source, many times, some
// stopped first and some destroyed while running.
TEST(Sources, SwitchingBetweenEverySourceManyTimesIsSafe) {
    const RecordingData d = load("wave.jsonl");
    test::LeapServer server;
    std::map<std::string, long> frames;
    std::unique_ptr<Tracker> current;
    for (int round = 0; round < 40; ++round) {
        SourceChoice choice;
        choice.kind = sourceKinds()[static_cast<std::size_t>(round) % sourceKinds().size()];
        choice.url = server.url();
        choice.recording = (test::recordingsDir() / "wave.jsonl").string();
        if (round % 3 == 0 && current) current->stop();
        current = makeTracker(choice);  // the previous one goes, running or not
        EXPECT_EQ(current->kind(), choice.kind);
        current->start();
        for (int i = 0; i < 5; ++i) {
            if (choice.kind == "leap" && server.hasClient())
                server.send(d.lines[static_cast<std::size_t>(i)]);
            test::spin(4);
            for (const HandFrame& f : current->takeFrames()) {
                ++frames[choice.kind];
                EXPECT_TRUE(f.left || f.right || choice.kind == "leap");
            }
        }
        const TrackerStatus s = current->status();
        if (choice.kind == "openxr") {
            EXPECT_EQ(s.state, TrackerState::Error) << "no runtime here: " << s.detail;
        }
    }
    current.reset();
    EXPECT_GT(frames["desktop"], 0);
    EXPECT_GT(frames["playback"], 0);
    EXPECT_THROW(makeTracker(SourceChoice{"kinect", "", "desk", ""}), std::invalid_argument);
    EXPECT_THROW(makeTracker(SourceChoice{"leap", "", "ceiling", ""}), std::invalid_argument);
    EXPECT_THROW(makeTracker(SourceChoice{"playback", "", "desk", "/nonexistent.jsonl"}),
                 RecordingError);
}

// `handson-cli record --source leap` against the same server, then the recording read back:
// every frame the service sent, identical to what the tracker maps from the file.
TEST(LeapServiceTracker, TheCliRecordsALiveStreamThatPlaysBackIdentically) {
    const RecordingData d = load("grab.jsonl");
    test::LeapServer server;
    const std::string out = (std::filesystem::temp_directory_path() /
                             ("handson-record-" + std::to_string(::getpid()) + ".jsonl"))
                                .string();
    QProcess cli;
    cli.start(HANDSON_CLI,
              {"record", "--source", "leap", "--url", QString::fromStdString(server.url()), "--out",
               QString::fromStdString(out), "--seconds", "6"});
    ASSERT_TRUE(cli.waitForStarted(5000));
    ASSERT_TRUE(test::spinUntil([&] { return server.hasClient(); }, 5000));
    server.send(R"({"serviceVersion":"2.0.0+15368","version":6})");
    test::spin(100);
    streamAtRecordedRate(server, d, 0, d.lines.size());
    ASSERT_TRUE(test::spinUntil([&] { return cli.state() == QProcess::NotRunning; }, 10000));
    const std::string stdoutText = cli.readAllStandardOutput().toStdString();
    ASSERT_EQ(cli.exitCode(), 0) << cli.readAllStandardError().toStdString();
    EXPECT_NE(stdoutText.find("recorded " + std::to_string(d.lines.size()) + " frames"),
              std::string::npos)
        << stdoutText;
    auto source = openRecording(out);
    auto* own = dynamic_cast<HandsOnRecording*>(source.get());
    ASSERT_NE(own, nullptr);
    EXPECT_EQ(own->header().source, "leap");
    EXPECT_EQ(own->header().mount, "leap-on-desk");
    const std::vector<HandFrame> back = readAllFrames(*source);
    ASSERT_EQ(back.size(), d.frames.size());
    for (std::size_t i = 0; i < back.size(); ++i) {
        ASSERT_EQ(test::frameDifference(back[i], d.frames[i]), "") << "frame " << i;
    }
    std::filesystem::remove(out);
}

}  // namespace
}  // namespace handson
