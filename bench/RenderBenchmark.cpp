// Frames a second of each built-in scene with the hand moving, drawn offscreen the way the
// workstation draws it: one frame = the next frame of the task's reference hand script
// simulated, the view updated (parts, skin, ghosts) and rendered at 1280x720. Run under the
// same conditions and compare scenes with one another (llvmpipe here: relative figures only).
// Needs an X display; without $DISPLAY an Xvfb is started.

#include <benchmark/benchmark.h>
#include <handson/display/Display.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/trial/TrialRun.h>
#include <handson/view/SceneView.h>

#include <QCoreApplication>

#include <fstream>
#include <sstream>

namespace handson {
namespace {

void BM_SceneFrame(benchmark::State& state, const std::string& sceneName, const std::string& task,
                   const std::string& overlays) {
    const SceneDescription scene = findScene(sceneName);
    const std::string file = referenceScript(scene.name, task);
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    const TrialInput input = materialized(
        scriptTrialInput(text.str(), file, scene, InteractionMethod::Ours, std::nullopt));
    static view::SceneView* view = new view::SceneView;  // one offscreen window a process
    view->setOverlays(view::Overlays::parse(overlays));
    auto run = std::make_unique<TrialRun>(scene, task, InteractionMethod::Ours, "");
    auto cursor = std::make_unique<FrameCursor>(input);
    view->setScene(run->instance(), scene.task(task));
    for (auto _ : state) {
        // one frame a rendered frame, through the loop every program uses
        if (!cursor->nextTime() || run->finished()) {
            state.PauseTiming();
            run = std::make_unique<TrialRun>(scene, task, InteractionMethod::Ours, "");
            cursor = std::make_unique<FrameCursor>(input);
            view->setScene(run->instance(), scene.task(task));
            state.ResumeTiming();
        }
        playFrames(*run, *cursor, *cursor->nextTime());
        view->update(run->instance(), &run->runner());
        view->renderOffscreen(1280, 720);
    }
    state.counters["fps"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_SceneFrame, workbench, std::string("workbench"), std::string("place-all"),
                  std::string("none"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_SceneFrame, a320_engine, std::string("a320-engine"),
                  std::string("oil-filter-cover"), std::string("none"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_SceneFrame, race_car, std::string("race-car"),
                  std::string("front-hubs-and-wing"), std::string("none"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_SceneFrame, workbench_all_overlays, std::string("workbench"),
                  std::string("place-all"), std::string("all"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
}  // namespace handson

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    std::string why;
    if (!handson::ensureDisplay(&why)) {
        std::fprintf(stderr, "render_bench: %s\n", why.c_str());
        return 1;
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
