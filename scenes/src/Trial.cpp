#include <handson/core/FrameGate.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/Trial.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace handson {

std::string_view methodName(InteractionMethod m) {
    switch (m) {
        case InteractionMethod::Ours:
            return "ours";
        case InteractionMethod::Physics:
            return "physics";
        case InteractionMethod::Gesture:
            return "gesture";
        case InteractionMethod::Controller:
            return "controller";
    }
    return "?";
}

InteractionMethod methodFromName(const std::string& name) {
    for (InteractionMethod m : {InteractionMethod::Ours, InteractionMethod::Physics,
                                InteractionMethod::Gesture, InteractionMethod::Controller}) {
        if (methodName(m) == name) return m;
    }
    throw std::invalid_argument("unknown method '" + name +
                                "' (ours, physics, gesture or controller)");
}

TrialReport runTrial(
    const SceneDescription& scene, const std::string& taskId, const TrialInput& input,
    InteractionMethod method,
    const std::function<void(const SceneInstance&, const TaskRunner&)>& afterFrame) {
    const Task* task = scene.task(taskId);
    if (!task) {
        std::string known;
        for (const Task& t : scene.tasks)
            known += (known.empty() ? "" : ", ") + t.id;
        throw std::invalid_argument("scene " + scene.name + " has no task '" + taskId +
                                    "' (it has: " + (known.empty() ? "none" : known) + ")");
    }
    HandSettings settings;
    settings.method = method;
    SceneInstance instance(scene, settings);
    Simulation& sim = instance.simulation();
    TaskRunner runner(*task, scene.targets, instance.movableParts(), sim);
    FrameGate gate(settings);

    TrialReport r;
    r.scene = scene.name;
    r.task = taskId;
    r.method = std::string(methodName(method));
    r.input = input.description;
    r.stepsTotal = static_cast<int>(task->steps.size());
    for (const TaskStep& step : task->steps)
        r.stepIds.push_back(step.id);
    double firstTime = 0.0;
    std::vector<double> stepMs;
    stepMs.reserve(input.frames.size());
    for (std::size_t i = 0; i < input.frames.size(); ++i) {
        HandFrame f = input.frames[i];
        const auto rejected = gate.admit(f);
        if (!rejected.empty() && f.handCount() == 0 && input.frames[i].handCount() > 0)
            ++r.framesRejected;
        if (f.timestamp <= sim.time()) continue;  // out of order: the gate dropped its hands
        const ControllerFrame controllers =
            (method == InteractionMethod::Controller && i < input.controllers.size())
                ? input.controllers[i]
                : ControllerFrame{};
        if (method == InteractionMethod::Controller) {
            f.left.reset();  // a wand in the hand: no virtual hand
            f.right.reset();
        }
        const auto start = std::chrono::steady_clock::now();
        sim.push(f, controllers);
        if (r.frames == 0) firstTime = sim.time();
        runner.update(sim);
        stepMs.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count());
        ++r.frames;
        if (afterFrame) afterFrame(instance, runner);
        if (runner.outcome() != TaskOutcome::Running) break;
    }
    if (r.frames > 1 && sim.time() > firstTime)
        r.inputRateHz = static_cast<double>(r.frames - 1) / (sim.time() - firstTime);
    r.outcome = runner.outcome();
    r.success = runner.outcome() == TaskOutcome::Succeeded;
    r.completionTime = runner.completionTime();
    r.elapsed = runner.elapsed();
    r.stepsCompleted = runner.stepsDone();
    r.wrongOrder = runner.wrongOrderAttempts();
    r.drops = sim.metrics().drops;
    r.flings = sim.metrics().flings;
    r.maxPenetrationMm =
        1e3 * std::max(sim.metrics().maxParticlePenetration, sim.metrics().maxBonePenetration);
    r.maxSlipMm = 1e3 * sim.metrics().maxSlip;
    r.steps = runner.progress();
    r.events = runner.allEvents();
    if (!stepMs.empty()) {
        std::sort(stepMs.begin(), stepMs.end());
        auto pct = [&](double p) {
            const auto k = static_cast<std::size_t>(
                std::min<double>(static_cast<double>(stepMs.size()) - 1.0,
                                 std::floor(p * static_cast<double>(stepMs.size()))));
            return stepMs[k];
        };
        double sum = 0.0;
        for (double ms : stepMs)
            sum += ms;
        r.stepMsMean = sum / static_cast<double>(stepMs.size());
        r.stepMsP50 = pct(0.5);
        r.stepMsP99 = pct(0.99);
    }
    return r;
}

}  // namespace handson
