#include <handson/view/RenderScene.h>

#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/trial/TrialRun.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace handson::view {

RenderResult renderScene(SceneView& view, const RenderRequest& request, const std::string& file) {
    const SceneDescription scene = findScene(request.scene);
    RenderResult result;
    result.scene = scene.name;
    result.task = request.task;
    view.setOverlays(request.overlays);
    if (request.task.empty()) {
        HandSettings settings;
        settings.method = request.method;
        SceneInstance instance(scene, settings);
        view.setScene(instance, nullptr);
        view.update(instance, nullptr);
        view.setCamera(request.camera, instance, nullptr);
        view.renderToPng(file, request.width, request.height);
        return result;
    }
    TrialRun run(scene, request.task, request.method, "reference script");
    const Task* task = scene.task(request.task);
    view.setScene(run.instance(), task);
    const std::string script = referenceScript(scene.name, request.task);
    if (!script.empty()) {
        std::ifstream in(script, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        const TrialInput input =
            materialized(scriptTrialInput(text.str(), script, scene, request.method, std::nullopt));
        const Simulation& sim = run.instance().simulation();
        double graspAt = -1.0;
        for (std::size_t i = 0; i < input.frames.size(); ++i) {
            const bool more =
                run.push(input.frames[i],
                         i < input.controllers.size() ? input.controllers[i] : ControllerFrame{});
            if (graspAt < 0.0) {
                for (const ScenePart& p : run.instance().parts()) {
                    const GraspState s = sim.status(p.simId).state;
                    if (s == GraspState::Grasped || s == GraspState::Bound) graspAt = sim.time();
                }
            }
            const double stop =
                request.at >= 0.0 ? request.at : (graspAt >= 0.0 ? graspAt + 0.3 : 1e9);
            if (!more || sim.time() >= stop) break;
        }
        result.shownAt = sim.time();
    }
    view.update(run.instance(), &run.runner());
    view.setCamera(request.camera, run.instance(), &run.runner());
    view.renderToPng(file, request.width, request.height);
    return result;
}

}  // namespace handson::view
