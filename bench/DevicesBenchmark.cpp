// What a tracker costs per frame: parsing and mapping one real Leap v6 message (what the
// WebSocket client does for every frame), writing and reading one HandsOn recording line, and
// importing a whole leapjs-playback .json.lz file. The tracker must keep far ahead of 120 Hz.

#include <handson/core/LeapFrame.h>
#include <handson/devices/LeapJson.h>
#include <handson/devices/LeapPlayback.h>
#include <handson/devices/Recording.h>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace handson {
namespace {

std::filesystem::path recordings() {
    if (const char* env = std::getenv("HANDSON_LEAP_RECORDINGS")) return env;
    return HANDSON_LEAP_RECORDINGS_DIR;
}

std::vector<std::string> lines(const std::string& name) {
    std::ifstream in(recordings() / name);
    std::vector<std::string> out;
    std::string line;
    while (std::getline(in, line))
        if (!line.empty()) out.push_back(line);
    return out;
}

// One message of the two-hand recording, parsed and mapped: the live client's work per frame.
void BM_LeapMessageParseAndMap(benchmark::State& state) {
    static const std::vector<std::string> messages = lines("confidence-74fps.jsonl");
    if (messages.empty()) {
        state.SkipWithError("no recordings folder");
        return;
    }
    const MountTransform mount = MountTransform::leapOnDesk();
    std::size_t i = 0;
    for (auto _ : state) {
        const LeapParseResult r = parseLeapFrame(messages[i]);
        MappedFrame m = mapLeapFrame(*r.frame, mount, 0.0);
        benchmark::DoNotOptimize(m);
        i = (i + 1) % messages.size();
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LeapMessageParseAndMap);

// One HandFrame to a recording line and back (what record and playback cost per frame).
void BM_RecordingLineRoundTrip(benchmark::State& state) {
    static const std::vector<std::string> messages = lines("confidence-74fps.jsonl");
    if (messages.empty()) {
        state.SkipWithError("no recordings folder");
        return;
    }
    const LeapParseResult r = parseLeapFrame(messages[100]);
    const HandFrame frame = mapLeapFrame(*r.frame, MountTransform::leapOnDesk(), 1.0).frame;
    for (auto _ : state) {
        const std::string line = handFrameToJson(frame);
        HandFrame back = handFrameFromJson(line, "bench");
        benchmark::DoNotOptimize(back);
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RecordingLineRoundTrip);

// A whole .json.lz file: LZString, JSON, unpacking (pinch is packed, grab is not).
void BM_ImportJsonLz(benchmark::State& state, const char* name) {
    const std::string path = (recordings() / "raw" / name).string();
    if (!std::filesystem::exists(path)) {
        state.SkipWithError("no recordings folder");
        return;
    }
    std::size_t frames = 0;
    for (auto _ : state) {
        LeapPlaybackDocument doc = readLeapPlayback(path);
        frames = doc.frames.size();
        benchmark::DoNotOptimize(doc);
    }
    state.counters["frames"] = static_cast<double>(frames);
    state.SetItemsProcessed(state.iterations() * static_cast<long>(frames));
}
BENCHMARK_CAPTURE(BM_ImportJsonLz, pinch_packed, "pinch-57fps.json.lz")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ImportJsonLz, grab, "grab.json.lz")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace handson
