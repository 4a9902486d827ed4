// Frames a second of each built-in scene with the hand moving, drawn offscreen the way the
// workstation draws it: one frame = the next frame of the task's reference hand script
// simulated, the view updated (parts, skin, ghosts) and rendered at 1280x720. Run under the
// same conditions and compare scenes with one another (llvmpipe here: relative figures only).
// Needs an X display; without $DISPLAY an Xvfb is started.
// BM_BareVtk is the baseline (issue 15: the workstation at 80 % of it or better): the same
// frames simulated, and the same meshes (parts, bench, both hands' skin updated every frame)
// drawn as plain VTK actors with one light, no ghosts, no overlays, no translucency, no normals
// filter, into the same offscreen window size. Compare ratios within one run.

#include <benchmark/benchmark.h>
#include <handson/display/Display.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/trial/TrialRun.h>
#include <handson/view/SceneView.h>

#include <QCoreApplication>

#include <handson/core/Skeleton.h>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <fstream>
#include <sstream>

namespace handson {
namespace {

// The frames of `task`'s reference hand script, in memory.
TrialInput referenceInput(const SceneDescription& scene, const std::string& task) {
    const std::string file = referenceScript(scene.name, task);
    std::ifstream in(file);
    std::ostringstream text;
    text << in.rdbuf();
    return materialized(
        scriptTrialInput(text.str(), file, scene, InteractionMethod::Ours, std::nullopt));
}

void BM_SceneFrame(benchmark::State& state, const std::string& sceneName, const std::string& task,
                   const std::string& overlays) {
    const SceneDescription scene = findScene(sceneName);
    const TrialInput input = referenceInput(scene, task);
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

template <class T>
using Ptr = vtkSmartPointer<T>;

Ptr<vtkPolyData> plainPoly(const std::vector<Vec3>& vertices,
                           const std::vector<std::array<int, 3>>& triangles) {
    auto points = Ptr<vtkPoints>::New();
    points->SetDataTypeToDouble();
    for (const Vec3& v : vertices)
        points->InsertNextPoint(v.x(), v.y(), v.z());
    auto cells = Ptr<vtkCellArray>::New();
    for (const auto& t : triangles) {
        const vtkIdType ids[3] = {t[0], t[1], t[2]};
        cells->InsertNextCell(3, ids);
    }
    auto poly = Ptr<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(cells);
    return poly;
}

Ptr<vtkActor> plainActor(vtkPolyData* poly) {
    auto mapper = Ptr<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    auto actor = Ptr<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

void place(vtkActor* actor, const Pose& pose) {
    const Transform t = pose.toTransform();
    auto m = Ptr<vtkMatrix4x4>::New();
    for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c)
            m->SetElement(r, c, t.matrix()(r, c));
    }
    actor->SetUserMatrix(m);
}

void BM_BareVtk(benchmark::State& state, const std::string& sceneName, const std::string& task) {
    const SceneDescription scene = findScene(sceneName);
    const TrialInput input = referenceInput(scene, task);
    auto run = std::make_unique<TrialRun>(scene, task, InteractionMethod::Ours, "");
    auto cursor = std::make_unique<FrameCursor>(input);
    // the window and a renderer of plain actors, built for this scene
    static vtkRenderWindow* window = [] {
        vtkRenderWindow* w = vtkRenderWindow::New();
        w->SetOffScreenRendering(1);
        w->SetMultiSamples(0);
        return w;
    }();
    auto renderer = Ptr<vtkRenderer>::New();
    renderer->SetBackground(0.16, 0.18, 0.21);
    window->AddRenderer(renderer);
    std::vector<std::pair<PartId, Ptr<vtkActor>>> parts;
    const auto build = [&] {
        renderer->RemoveAllViewProps();
        parts.clear();
        if (scene.bench) {
            auto cube = Ptr<vtkCubeSource>::New();
            cube->SetBounds(-scene.benchSize.x() / 2, scene.benchSize.x() / 2, -scene.benchSize.y(),
                            0.0, -scene.benchSize.z() / 2, scene.benchSize.z() / 2);
            cube->Update();
            renderer->AddActor(plainActor(cube->GetOutput()));
        }
        for (const ScenePart& p : run->instance().parts()) {
            auto actor = plainActor(plainPoly(p.asset->mesh.vertices, p.asset->mesh.triangles));
            renderer->AddActor(actor);
            parts.emplace_back(p.simId, actor);
        }
    };
    build();
    std::array<Ptr<vtkPolyData>, 2> hands{};
    const auto camera = [&] {
        vtkCamera* c = renderer->GetActiveCamera();
        c->SetPosition(scene.camera.eye.x(), scene.camera.eye.y(), scene.camera.eye.z());
        c->SetFocalPoint(scene.camera.target.x(), scene.camera.target.y(), scene.camera.target.z());
        c->SetViewUp(0.0, 1.0, 0.0);
        c->SetViewAngle(40.0);
    };
    camera();
    for (auto _ : state) {
        if (!cursor->nextTime() || run->finished()) {
            state.PauseTiming();
            run = std::make_unique<TrialRun>(scene, task, InteractionMethod::Ours, "");
            cursor = std::make_unique<FrameCursor>(input);
            build();
            hands = {};
            camera();
            state.ResumeTiming();
        }
        playFrames(*run, *cursor, *cursor->nextTime());
        const Simulation& sim = run->instance().simulation();
        for (auto& [id, actor] : parts)
            place(actor, sim.physics().pose(id));
        for (Side side : kSides) {
            const HandState& h = sim.hands().hand(side);
            if (!h.active || !h.model) continue;
            auto& poly = hands[static_cast<std::size_t>(side)];
            if (!poly) {
                poly = plainPoly(h.model->skin.restVertices, h.model->skin.triangles);
                renderer->AddActor(plainActor(poly));
            }
            const std::vector<Vec3>& skin = sim.hands().skin(side);
            vtkPoints* points = poly->GetPoints();
            for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
                const Vec3& p = skin[static_cast<std::size_t>(i)];
                points->SetPoint(i, p.x(), p.y(), p.z());
            }
            points->Modified();
            poly->Modified();
        }
        window->SetSize(1280, 720);
        renderer->ResetCameraClippingRange();
        window->Render();
    }
    window->RemoveRenderer(renderer);
    state.counters["fps"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK_CAPTURE(BM_BareVtk, workbench, std::string("workbench"), std::string("place-all"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_BareVtk, a320_engine, std::string("a320-engine"),
                  std::string("oil-filter-cover"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_BareVtk, race_car, std::string("race-car"), std::string("front-hubs-and-wing"))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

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
