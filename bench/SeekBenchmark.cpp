// Seeks in a stored trial, as the window makes them (TrialKeyframes; TrialController::seek):
// one iteration = one seek, timed, from where the previous position left the run.
//  - trial 0: the longest built-in reference trial, the A320 oil filter cover (about a minute,
//    ours: bolts out, the cover changed, bolts back in their threads).
//  - trial 1: a five-minute trial in the same scene: a trainee takes the bolts out, then keeps
//    carrying one between its rest and the lead's park spot until the task's 300 s run out
//    (the hand at work and parts awake throughout, not an idle scene).
//  - backward: the run is put at a random time (untimed), then seeks to a random earlier time;
//    forward: the run at a random time seeks to a random later one (1 s to the end).
// Each reports p50, p99 and the largest seek (ms), the keyframes kept and what they cost in
// memory (the process's resident memory before and after building them, MiB), and the time
// to build them (one pass over the trial, s). Target (issue 37): p99 under a second.

#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/TrialKeyframes.h>

#include <benchmark/benchmark.h>

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <random>
#include <sstream>

namespace handson {
namespace {

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// the five-minute trainee: bolts out as the reference does, then back and forth
std::string fiveMinuteScript() {
    std::ostringstream s;
    s << R"({"format": "handson-script", "version": 1, "scene": "a320-engine",
  "task": "oil-filter-cover", "hand": "right", "rate_hz": 90, "start": [0.0, 0.25, 0.2],
  "actions": [
    {"do": "wait", "seconds": 0.3},
    {"do": "reach", "part": "bolt-a", "depth_mm": 3.2}, {"do": "grasp"},
    {"do": "carry", "target": "bolt-a-rest"}, {"do": "release"},
    {"do": "reach", "part": "bolt-b", "depth_mm": 3.2}, {"do": "grasp"},
    {"do": "carry", "target": "bolt-b-rest"}, {"do": "release"})";
    for (int i = 0; i < 60; ++i) {
        s << R"(,
    {"do": "reach", "part": "bolt-a", "depth_mm": 3.2}, {"do": "grasp"},
    {"do": "carry", "target": "lead-park"}, {"do": "release"},
    {"do": "reach", "part": "bolt-a", "depth_mm": 3.2}, {"do": "grasp"},
    {"do": "carry", "target": "bolt-a-rest"}, {"do": "release"})";
    }
    s << "\n  ]}\n";
    return s.str();
}

double residentMiB() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0, resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) /
           (1024.0 * 1024.0);
}

struct Trial {
    std::shared_ptr<const TrialInput> input;
    std::unique_ptr<TrialKeyframes> keyframes;
    double seconds = 0.0;  ///< of input the keyframes cover
    double buildSeconds = 0.0;
    double memoryMiB = 0.0;
};

Trial& trial(int which) {
    static std::map<int, Trial> trials;
    auto found = trials.find(which);
    if (found != trials.end()) return found->second;
    static const SceneDescription scene = findScene("a320-engine");
    const std::string task = "oil-filter-cover";
    Trial t;
    const std::string file = referenceScript(scene.name, task);
    const std::string text = which == 0 ? readText(file) : fiveMinuteScript();
    t.input = std::make_shared<const TrialInput>(materialized(scriptTrialInput(
        text, which == 0 ? file : "five-minutes.json", scene, InteractionMethod::Ours, {})));
    const double before = residentMiB();
    const auto start = std::chrono::steady_clock::now();
    t.keyframes = std::make_unique<TrialKeyframes>(t.input, [input = t.input] {
        return std::make_unique<TrialRun>(scene, "oil-filter-cover", InteractionMethod::Ours,
                                          input->description);
    });
    t.keyframes->build();
    t.buildSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    t.memoryMiB = residentMiB() - before;
    t.seconds = t.keyframes->builtUntil();
    return trials.emplace(which, std::move(t)).first->second;
}

void BM_Seek(benchmark::State& state) {
    Trial& t = trial(static_cast<int>(state.range(0)));
    const bool forward = state.range(1) == 1;
    const double first = t.input->frames.front().timestamp;
    // a trial that ended before its input did (the task done): seeks within what it played
    const double last = std::max(first + 2.0, t.seconds);
    std::mt19937 random(static_cast<unsigned>(1000 * state.range(0) + state.range(1)));
    std::uniform_real_distribution<double> anywhere(first, last);
    std::vector<double> ms;
    TrialKeyframes::Position at;
    for (auto _ : state) {
        state.PauseTiming();
        double from = anywhere(random);
        double to = anywhere(random);
        if (forward != (to > from)) std::swap(from, to);
        if (forward) to = std::min(last, std::max(to, from + 1.0));
        at = t.keyframes->seek(from, std::move(at));
        state.ResumeTiming();
        const auto start = std::chrono::steady_clock::now();
        at = t.keyframes->seek(to, std::move(at));
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
        benchmark::DoNotOptimize(at.next);
    }
    std::sort(ms.begin(), ms.end());
    const auto q = [&](double p) {
        return ms[std::min(ms.size() - 1,
                           static_cast<std::size_t>(p * static_cast<double>(ms.size())))];
    };
    state.counters["p50_ms"] = q(0.5);
    state.counters["p99_ms"] = q(0.99);
    state.counters["max_ms"] = ms.back();
    state.counters["trial_s"] = t.seconds - first;
    state.counters["keyframes"] = static_cast<double>(t.keyframes->size());
    state.counters["keyframes_MiB"] = t.memoryMiB;
    state.counters["build_s"] = t.buildSeconds;
}
BENCHMARK(BM_Seek)
    ->ArgNames({"trial", "forward"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Iterations(40)
    ->Unit(benchmark::kMillisecond);

// What a keyframe costs the run that makes it (Bullet's caches renewed: the frame it ends) and
// what keeping one costs (a copy of the run), mid-trial in the A320 scene: the hand on a bolt.
void BM_Keyframe(benchmark::State& state) {
    Trial& t = trial(0);
    const bool copy = state.range(0) == 1;
    TrialKeyframes::Position at = t.keyframes->seek(12.0);
    for (auto _ : state) {
        if (copy) {
            TrialRun kept(*at.run);
            benchmark::DoNotOptimize(kept.frames());
        } else {
            at.run->instance().simulation().keyframe();
        }
    }
    if (copy) {
        // the heap one kept copy holds
        const auto before = mallinfo2().uordblks;
        auto kept = std::make_unique<TrialRun>(*at.run);
        state.counters["copy_KiB"] = static_cast<double>(mallinfo2().uordblks - before) / 1024.0;
    }
}
BENCHMARK(BM_Keyframe)->ArgName("copy")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace handson
