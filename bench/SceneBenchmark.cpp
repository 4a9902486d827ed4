// Real scenes, frame by frame: what a user feels. One iteration = one input frame (90 Hz)
// simulated, all its substeps; each run reports the frame's step time p50 and p99 (ms), the
// awake bodies and the hand's contacts (means over the frames), besides Google Benchmark's mean.
//  - BM_ReferenceTrial: every built-in task's reference hand script, trial after trial.
//  - BM_Bench: a generated bench of 0, 30, 100 or 300 small library parts on a grid (boxes,
//    pins, lying bolts, nuts, washers, gears, brackets and tubes: primitives, hulls and hull
//    compounds), settled, then `hand` 0: the hand held still above the bench's front edge (the
//    parts rest; 0 parts is the empty scene the idle cost is compared with), 1: the hand takes
//    three parts out of the middle of the grid, one after the other, and puts them down in front
//    (the reference-script machinery; the trial starts again when it ends).
//  - BM_BenchBulletOnly: the same settled benches with Bullet alone stepping them (no hand, no
//    contact pass, no grasp): the baseline, in the same process.
//  - BM_ThreadedBench: 20 M8 bolts standing in the mouths of their tapped holes in a plate, the
//    hand running two of them in (a third of a turn a grasp, three grasps each); `threads` 1:
//    every bolt has its thread (the fastening pass turns and holds them), 0: the same bolts and
//    motion without threads (the baseline). Target (issue 36): the threads cost the frame little
//    (compare p99 within one run), and the hand among 100 parts still holds.
// Targets (issue 15): 300 idle parts at most 2x the empty scene; a hand working among 100 parts
// p99 <= 2 ms a frame. Compare ratios measured in one run, never absolute times across runs.

#include <handson/core/HandPoser.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/TrialRun.h>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>

namespace handson {
namespace {

constexpr double kFrame = 1.0 / 90.0;
constexpr double kSettle = 4.0;  // s the generated benches settle before they are timed

// Per-frame figures a run reports besides Google Benchmark's own mean.
class FrameStats {
  public:
    void add(double ms, int awake, int contacts) {
        ms_.push_back(ms);
        awake_ += awake;
        contacts_ += contacts;
    }
    void report(benchmark::State& state) {
        if (ms_.empty()) return;
        std::sort(ms_.begin(), ms_.end());
        const double n = static_cast<double>(ms_.size());
        auto at = [&](double q) {
            return ms_[std::min(ms_.size() - 1, static_cast<std::size_t>(q * n))];
        };
        state.counters["p50_ms"] = at(0.5);
        state.counters["p99_ms"] = at(0.99);
        state.counters["awake"] = static_cast<double>(awake_) / n;
        state.counters["contacts"] = static_cast<double>(contacts_) / n;
    }

  private:
    std::vector<double> ms_;
    long awake_ = 0, contacts_ = 0;
};

int handContacts(const Simulation& sim) {
    return static_cast<int>(sim.contacts().size());
}

double msSince(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::string readFile(const std::string& path) {
    std::ifstream in(path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// Plays `input` into fresh trials of `task`, one frame an iteration.
void playTrials(benchmark::State& state, const SceneDescription& scene, const std::string& task,
                const TrialInput& input) {
    auto run = std::make_unique<TrialRun>(scene, task, InteractionMethod::Ours, "");
    auto cursor = std::make_unique<FrameCursor>(input);
    FrameStats stats;
    for (auto _ : state) {
        if (!cursor->nextTime() || run->finished()) {
            state.PauseTiming();
            run = std::make_unique<TrialRun>(scene, task, InteractionMethod::Ours, "");
            cursor = std::make_unique<FrameCursor>(input);
            state.ResumeTiming();
        }
        playFrames(*run, *cursor, *cursor->nextTime());
        const Simulation& sim = run->instance().simulation();
        stats.add(run->lastStepMs(), sim.physics().awakeParts(), handContacts(sim));
    }
    stats.report(state);
}

void BM_ReferenceTrial(benchmark::State& state, const std::string& sceneName,
                       const std::string& task) {
    const SceneDescription scene = findScene(sceneName);
    const std::string file = referenceScript(scene.name, task);
    const TrialInput input = materialized(
        scriptTrialInput(readFile(file), file, scene, InteractionMethod::Ours, std::nullopt));
    playTrials(state, scene, task, input);
}
BENCHMARK_CAPTURE(BM_ReferenceTrial, workbench, std::string("workbench"), std::string("place-all"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReferenceTrial, fasteners, std::string("fasteners"), std::string("sort"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReferenceTrial, a320_oil_filter, std::string("a320-engine"),
                  std::string("oil-filter-cover"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReferenceTrial, a320_igniter, std::string("a320-engine"),
                  std::string("igniter-plug"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ReferenceTrial, race_car, std::string("race-car"),
                  std::string("front-hubs-and-wing"))
    ->Unit(benchmark::kMillisecond);

// --- generated benches ---

constexpr double kPitch = 0.06;

// Part k of a generated bench, resting at (x, z): eight kinds in turn.
std::string benchPart(int k, double x, double z) {
    std::ostringstream s;
    s << "{\"id\": \"p" << k << "\", \"density\": 7850, \"friction\": 0.6, \"shape\": ";
    auto at = [&](double y, const char* rotation = nullptr) {
        s << ", \"pose\": {\"position\": [" << x << ", " << y << ", " << z << "]";
        if (rotation) s << ", \"rotation_deg\": " << rotation;
        s << "}}";
    };
    switch (k % 8) {
        case 0:
            s << R"({"type": "box", "width": 0.02, "height": 0.02, "depth": 0.02})";
            at(0.01);
            break;
        case 1:  // a bolt lying on its side
            s << R"({"type": "hex_bolt", "diameter": 0.008, "length": 0.025, "head_width": 0.013,)"
              << R"( "head_height": 0.0053})";
            at(0.0068, "[0, 0, 90]");
            break;
        case 2:
            s << R"({"type": "hex_nut", "diameter": 0.008, "width": 0.013, "height": 0.0065})";
            at(0.00325);
            break;
        case 3:
            s << R"({"type": "washer", "outer_radius": 0.008, "inner_radius": 0.0043,)"
              << R"( "thickness": 0.0016})";
            at(0.0008);
            break;
        case 4:
            s << R"({"type": "gear", "teeth": 16, "module": 0.0025, "thickness": 0.008,)"
              << R"( "bore_radius": 0.004})";
            at(0.004);
            break;
        case 5:
            s << R"({"type": "l_bracket", "length": 0.04, "width": 0.02, "height": 0.03,)"
              << R"( "thickness": 0.004})";
            at(0.015);
            break;
        case 6:
            s << R"({"type": "tube", "outer_radius": 0.012, "inner_radius": 0.008,)"
              << R"( "height": 0.03})";
            at(0.015);
            break;
        default:  // a standing pin
            s << R"({"type": "cylinder", "radius": 0.004, "height": 0.03})";
            at(0.015);
            break;
    }
    return s.str();
}

// `parts` parts on a grid centred on the bench, rows along x; the three to take lie in the
// middle row, and three targets in front. The bench grows to fit.
SceneDescription generatedBench(int parts) {
    const int columns = std::max(6, static_cast<int>(std::ceil(std::sqrt(parts * 1.8))));
    const int rows = std::max(1, (parts + columns - 1) / columns);
    const double width = std::max(1.2, columns * kPitch + 0.2);
    const double depth = std::max(0.8, rows * kPitch + 0.5);
    std::ostringstream s;
    s << R"({"format": "handson-scene", "version": 1, "name": "bench-)" << parts
      << R"(", "bench": {"size": [)" << width << ", 0.04, " << depth << R"(]}, "parts": [)";
    for (int k = 0; k < parts; ++k) {
        const int c = k % columns, r = k / columns;
        const double x = (c - 0.5 * (columns - 1)) * kPitch;
        const double z = (r - 0.5 * (rows - 1)) * kPitch - 0.1;
        s << (k ? ", " : "") << benchPart(k, x, z);
    }
    s << "]";
    if (parts == 0) return parseScene(s.str() + "}", "bench-0.json");  // the empty scene
    s << R"(, "targets": [)";
    const double front = 0.5 * rows * kPitch - 0.1 + 0.12;
    for (int k = 0; k < 3; ++k) {
        s << (k ? ", " : "") << R"({"id": "t)" << k << R"(", "pose": {"position": [)"
          << (k - 1) * 0.08 << ", 0.03, " << front
          << R"(]}, "tolerance_mm": 40, "angle_tolerance_deg": 180})";
    }
    s << R"(], "tasks": [{"id": "three", "title": "Take three parts out", "time_limit_s": 120,)"
      << R"( "steps": [)";
    // the middle row's parts nearest the centre: a box, a nut, a gear where there are enough
    const int middle = (rows / 2) * columns + columns / 2;
    const int taken[3] = {std::min(parts - 1, middle), std::min(parts - 1, middle + 2),
                          std::min(parts - 1, middle + 4)};
    for (int k = 0; k < 3; ++k) {
        s << (k ? ", " : "") << R"({"id": "s)" << k << R"(", "instruction": "Take p)" << taken[k]
          << R"( out", "part": "p)" << taken[k] << R"(", "target": "t)" << k << R"("})";
    }
    s << "]}]}";
    return parseScene(s.str(), "bench-" + std::to_string(parts) + ".json");
}

std::string benchScript(const SceneDescription& scene) {
    const Task* task = scene.task("three");
    std::ostringstream s;
    s << R"({"format": "handson-script", "version": 1, "scene": ")" << scene.name
      << R"(", "task": "three", "hand": "right", "rate_hz": 90, "start": [0.0, 0.22, 0.3],)"
      << R"( "actions": [{"do": "wait", "seconds": 0.3})";
    for (const TaskStep& step : task->steps) {
        s << R"(, {"do": "reach", "part": ")" << step.part << R"("}, {"do": "grasp"}, )"
          << R"({"do": "carry", "target": ")" << step.target << R"("}, {"do": "release"})";
    }
    s << "]}";
    return s.str();
}

// The hand held still, open, palm down above the bench's front edge (where the scripts start).
HandFrame idleHand(double t) {
    Mat3 r;
    r.col(1) = Vec3::UnitY();
    r.col(2) = -Vec3::UnitZ();
    r.col(0) = r.col(1).cross(r.col(2));
    Pose palm;
    palm.position = Vec3(0.0, 0.22, 0.3);
    palm.rotation = Quat(r);
    HandFrame f;
    f.timestamp = t;
    f.right = poseHand(HandDimensions::defaultAdult(), Side::Right, HandPose::fromGrip(palm, 0.0));
    return f;
}

// A generated bench built and settled with the idle hand.
struct Settled {
    std::unique_ptr<SceneInstance> instance;
    double time = 0.0;
};
Settled settledBench(int parts) {
    Settled s;
    s.instance = std::make_unique<SceneInstance>(generatedBench(parts));
    while (s.time < kSettle)
        s.instance->simulation().push(idleHand(s.time += kFrame));
    return s;
}

void BM_Bench(benchmark::State& state) {
    const int parts = static_cast<int>(state.range(0));
    if (state.range(1) == 0) {
        Settled bench = settledBench(parts);
        Simulation& sim = bench.instance->simulation();
        FrameStats stats;
        for (auto _ : state) {
            const auto t0 = std::chrono::steady_clock::now();
            sim.push(idleHand(bench.time += kFrame));
            stats.add(msSince(t0), sim.physics().awakeParts(), handContacts(sim));
        }
        stats.report(state);
        return;
    }
    const SceneDescription scene = generatedBench(parts);
    const TrialInput input = materialized(scriptTrialInput(
        benchScript(scene), "bench-script.json", scene, InteractionMethod::Ours, std::nullopt));
    playTrials(state, scene, "three", input);
}
BENCHMARK(BM_Bench)
    ->ArgNames({"parts", "hand"})
    ->Args({0, 0})
    ->Args({30, 0})
    ->Args({100, 0})
    ->Args({300, 0})
    ->Args({30, 1})
    ->Args({100, 1})
    ->Args({300, 1})
    ->Unit(benchmark::kMillisecond);

// A generated bench loaded: its parts built and settled (SceneInstance), what a user waits
// for when the scene opens and a trial starts; reports the seconds it settled.
void BM_BenchLoad(benchmark::State& state) {
    const SceneDescription scene = generatedBench(static_cast<int>(state.range(0)));
    for (auto _ : state) {
        SceneInstance instance(scene);
        benchmark::DoNotOptimize(instance.simulation().physics().partCount());
        state.counters["awake"] = instance.simulation().physics().awakeParts();
    }
}
BENCHMARK(BM_BenchLoad)
    ->ArgNames({"parts"})
    ->Arg(30)
    ->Arg(100)
    ->Arg(300)
    ->Unit(benchmark::kMillisecond);

void BM_BenchBulletOnly(benchmark::State& state) {
    const int parts = static_cast<int>(state.range(0));
    Settled bench = settledBench(parts);
    PhysicsWorld& world = bench.instance->simulation().physics();
    const double dt = bench.instance->simulation().settings().substep;
    FrameStats stats;
    for (auto _ : state) {
        // the substeps a frame holds, as the simulation counts them
        const auto t0 = std::chrono::steady_clock::now();
        bench.time += kFrame;
        while (world.time() + 0.5 * dt < bench.time)
            world.step(dt);
        stats.add(msSince(t0), bench.instance->simulation().physics().awakeParts(), 0);
    }
    stats.report(state);
}
BENCHMARK(BM_BenchBulletOnly)
    ->ArgNames({"parts"})
    ->Arg(0)
    ->Arg(30)
    ->Arg(100)
    ->Arg(300)
    ->Unit(benchmark::kMillisecond);

// --- threaded fasteners (issue 36) ---

SceneDescription threadedBench(bool threads) {
    std::ostringstream s;
    s << R"({"format": "handson-scene", "version": 1, "name": "threaded-bench", "parts": [)";
    std::ostringstream targets;
    for (int k = 0; k < 20; ++k) {
        const double x = -0.12 + 0.06 * (k % 5), z = -0.09 + 0.06 * (k / 5);
        s << (k ? ",\n" : "\n") << R"({"id": "b)" << k
          << R"(", "shape": {"type": "hex_bolt", "length": 0.008}, "density": 7850, "pose": )"
          << R"({"position": [)" << x << ", " << 0.02 + 0.008 << ", " << z << "]}";
        if (threads)
            s << R"(, "thread": {"size": "M8", "length_mm": 8, "into": "h)" << k
              << R"(", "in": "plate"})";
        s << "}";
        targets << (k ? ", " : "") << R"({"id": "h)" << k << R"(", "pose": {"position": [)" << x
                << ", 0.02, " << z << R"(]}, "tolerance_mm": 2})";
    }
    s << R"(], "fixtures": [{"id": "plate", "shape": {"type": "box", "width": 0.4, "height": 0.02,
        "depth": 0.3}, "pose": {"position": [0, 0.01, 0]}}], "targets": [)"
      << targets.str()
      << R"(], "tasks": [{"id": "turn", "title": "Turn", "time_limit_s": 600, "steps": [{"id":
        "s", "instruction": "Take b19 away", "part": "b19", "action": "remove",
        "remove_distance_mm": 500}]}]})";
    return parseScene(s.str(), "threaded-bench.json");
}

std::string threadedScript() {
    std::string actions = R"({"do": "wait", "seconds": 0.3})";
    for (const char* bolt : {"b7", "b12"}) {
        for (int i = 0; i < 3; ++i) {
            actions += std::string(R"(, {"do": "reach", "part": ")") + bolt +
                       R"(", "depth_mm": 2.6}, {"do": "grasp", "lift_mm": 0},
                          {"do": "turn", "degrees": -120}, {"do": "release"})";
        }
    }
    return R"({"format": "handson-script", "version": 1, "scene": "threaded-bench",
               "task": "turn", "hand": "right", "rate_hz": 90, "start": [0.0, 0.2, 0.15],
               "actions": [)" +
           actions + "]}";
}

void BM_ThreadedBench(benchmark::State& state) {
    const SceneDescription scene = threadedBench(state.range(0) != 0);
    const TrialInput input = materialized(scriptTrialInput(
        threadedScript(), "threaded-script.json", scene, InteractionMethod::Ours, std::nullopt));
    playTrials(state, scene, "turn", input);
}
BENCHMARK(BM_ThreadedBench)->ArgNames({"threads"})->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace handson
