// Real recorded human grasps of mesh parts (../shared/real-grasps, DexYCB), frame by frame:
// what a trainee's tracked hand closing on a real object costs. One iteration = one whole
// sequence replayed (25 Hz frames, ten 1/240 s substeps each), cycling through every
// sequence; each run reports, over the sequences it played, the median of each sequence's
// 99th-percentile frame and of its median frame (ms), and the slowest frame seen.
//  - BM_RealGraspReplay/0: method ours with the tracked-contacts rule (what grasp-replay runs);
//  - BM_RealGraspReplay/1: ours with the skin-aperture rule (the workstation's default);
//  - BM_RealGraspReplay/2: gesture binding (the grab classifier), the baseline in one run;
//  - BM_RealGraspReplay/3: /0 without the finger stop (HandSettings::heldFingerDepth < 0): what
//    turning the held fingers out of the part costs.
// Target (issue 34): the median of the sequences' p99 frames at most 5 ms on 2 cores. Compare
// ratios measured in one run, never absolute times across runs.

#include <handson/graspreplay/GraspReplay.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace handson {
namespace {

std::string realGrasps() {
    if (const char* env = std::getenv("HANDSON_REAL_GRASPS")) return env;
    return HANDSON_REAL_GRASPS_DIR;
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

void BM_RealGraspReplay(benchmark::State& state) {
    static const std::vector<std::string> files = graspreplay::findRecordings({realGrasps()});
    if (files.empty()) {
        state.SkipWithError("no recordings in ../shared/real-grasps (HANDSON_REAL_GRASPS)");
        return;
    }
    static graspreplay::ObjectCache cache;
    std::vector<HandObjectRecording> recordings;
    for (const std::string& f : files)
        recordings.push_back(readHandObjectRecording(f));
    graspreplay::ReplayOptions options;
    InteractionMethod method = InteractionMethod::Ours;
    options.settings.graspRule =
        state.range(0) == 1 ? GraspRule::SkinAperture : GraspRule::TrackedContacts;
    options.settings.gestureRule = GestureRule::GrabClassifier;
    if (state.range(0) == 2) method = InteractionMethod::Gesture;
    if (state.range(0) == 3) options.settings.heldFingerDepth = -1.0;
    std::vector<double> p99, p50;
    double slowest = 0.0;
    std::size_t next = 0;
    for (auto _ : state) {
        const HandObjectRecording& rec = recordings[next++ % recordings.size()];
        const graspreplay::ReplayResult r =
            graspreplay::replay(rec, *cache.get(rec.meshPath), method, options);
        benchmark::DoNotOptimize(r.endError);
        p99.push_back(r.frameMsP99);
        p50.push_back(r.frameMsP50);
        slowest = std::max(slowest, r.frameMsMax);
    }
    state.counters["p99_median_ms"] = median(p99);
    state.counters["p50_median_ms"] = median(p50);
    state.counters["slowest_ms"] = slowest;
    state.counters["sequences"] = static_cast<double>(p99.size());
}
// every sequence once per run
BENCHMARK(BM_RealGraspReplay)
    ->Arg(0)
    ->Arg(1)
    ->Arg(2)
    ->Arg(3)
    ->Iterations(160)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace handson
