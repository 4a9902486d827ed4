#include <handson/core/FrameGate.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>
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

struct TrialRun::Impl {
    SceneDescription scene;
    const Task* task = nullptr;
    InteractionMethod method;
    std::unique_ptr<SceneInstance> instance;
    std::unique_ptr<TaskRunner> runner;
    std::unique_ptr<FrameGate> gate;
    TrialReport report;
    double firstTime = 0.0;
    std::vector<double> stepMs;
};

TrialRun::TrialRun(const SceneDescription& scene, const std::string& taskId,
                   InteractionMethod method, const std::string& inputDescription)
    : impl_(std::make_unique<Impl>()) {
    Impl& m = *impl_;
    m.scene = scene;
    m.task = m.scene.task(taskId);
    if (!m.task) {
        std::string known;
        for (const Task& t : scene.tasks)
            known += (known.empty() ? "" : ", ") + t.id;
        throw std::invalid_argument("scene " + scene.name + " has no task '" + taskId +
                                    "' (it has: " + (known.empty() ? "none" : known) + ")");
    }
    m.method = method;
    HandSettings settings;
    settings.method = method;
    m.instance = std::make_unique<SceneInstance>(m.scene, settings);
    Simulation& sim = m.instance->simulation();
    m.runner =
        std::make_unique<TaskRunner>(*m.task, m.scene.targets, m.instance->movableParts(), sim);
    m.gate = std::make_unique<FrameGate>(settings);
    TrialReport& r = m.report;
    r.scene = m.scene.name;
    r.task = taskId;
    r.method = std::string(methodName(method));
    r.input = inputDescription;
    r.stepsTotal = static_cast<int>(m.task->steps.size());
    for (const TaskStep& step : m.task->steps)
        r.stepIds.push_back(step.id);
}

TrialRun::~TrialRun() = default;

SceneInstance& TrialRun::instance() {
    return *impl_->instance;
}
const SceneInstance& TrialRun::instance() const {
    return *impl_->instance;
}
const TaskRunner& TrialRun::runner() const {
    return *impl_->runner;
}
bool TrialRun::finished() const {
    return impl_->runner->outcome() != TaskOutcome::Running;
}
double TrialRun::time() const {
    return impl_->instance->simulation().time();
}

bool TrialRun::push(const HandFrame& input, const ControllerFrame& controllers) {
    Impl& m = *impl_;
    if (finished()) return false;
    Simulation& sim = m.instance->simulation();
    HandFrame f = input;
    const auto rejected = m.gate->admit(f);
    // a time out of order, a jump or garbage: the frame is dropped whole, hands and wands
    if (!m.gate->timeUsable()) {
        ++m.report.framesRejected;
        return true;
    }
    if (!rejected.empty() && f.handCount() == 0 && input.handCount() > 0) ++m.report.framesRejected;
    if (f.timestamp <= sim.time()) return true;
    const ControllerFrame wands =
        m.method == InteractionMethod::Controller ? controllers : ControllerFrame{};
    if (m.method == InteractionMethod::Controller) {
        f.left.reset();  // a wand in the hand: no virtual hand
        f.right.reset();
    }
    const auto start = std::chrono::steady_clock::now();
    sim.push(f, wands);
    if (m.report.frames == 0) m.firstTime = sim.time();
    m.runner->update(sim);
    m.stepMs.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
            .count());
    ++m.report.frames;
    return !finished();
}

long TrialRun::frames() const {
    return impl_->report.frames;
}

double TrialRun::lastStepMs() const {
    return impl_->stepMs.empty() ? 0.0 : impl_->stepMs.back();
}

TrialReport TrialRun::report() const {
    const Impl& m = *impl_;
    const Simulation& sim = m.instance->simulation();
    const TaskRunner& runner = *m.runner;
    TrialReport r = m.report;
    if (r.frames > 1 && sim.time() > m.firstTime)
        r.inputRateHz = static_cast<double>(r.frames - 1) / (sim.time() - m.firstTime);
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
    if (!m.stepMs.empty()) {
        std::vector<double> sorted = m.stepMs;
        std::sort(sorted.begin(), sorted.end());
        auto pct = [&](double p) {
            const auto k = static_cast<std::size_t>(
                std::min<double>(static_cast<double>(sorted.size()) - 1.0,
                                 std::floor(p * static_cast<double>(sorted.size()))));
            return sorted[k];
        };
        double sum = 0.0;
        for (double ms : sorted)
            sum += ms;
        r.stepMsMean = sum / static_cast<double>(sorted.size());
        r.stepMsP50 = pct(0.5);
        r.stepMsP99 = pct(0.99);
    }
    return r;
}

TrialReport runTrial(
    const SceneDescription& scene, const std::string& taskId, const TrialInput& input,
    InteractionMethod method,
    const std::function<void(const SceneInstance&, const TaskRunner&)>& afterFrame) {
    TrialRun run(scene, taskId, method, input.description);
    auto push = [&](const HandFrame& frame, const ControllerFrame& controllers) {
        const long before = run.frames();
        const bool more = run.push(frame, controllers);
        if (afterFrame && run.frames() > before) afterFrame(run.instance(), run.runner());
        return more;
    };
    if (input.stream) {
        // frames made one at a time: a long script never sits in memory whole
        const std::unique_ptr<TrialFrameSource> source = input.stream();
        HandFrame frame;
        ControllerFrame controllers;
        while (source->next(frame, controllers)) {
            if (!push(frame, controllers)) break;
        }
        return run.report();
    }
    for (std::size_t i = 0; i < input.frames.size(); ++i) {
        const ControllerFrame controllers =
            i < input.controllers.size() ? input.controllers[i] : ControllerFrame{};
        if (!push(input.frames[i], controllers)) break;
    }
    return run.report();
}

TrialInput materialized(const TrialInput& input, std::size_t maxFrames) {
    if (!input.stream) return input;
    TrialInput out;
    out.description = input.description;
    const std::unique_ptr<TrialFrameSource> source = input.stream();
    HandFrame frame;
    ControllerFrame controllers;
    while (source->next(frame, controllers)) {
        if (out.frames.size() >= maxFrames) {
            throw std::length_error(input.description + ": more than " + std::to_string(maxFrames) +
                                    " frames to hold in memory");
        }
        out.frames.push_back(frame);
        out.controllers.push_back(controllers);
    }
    return out;
}

TrialInput scriptTrialInput(const std::string& scriptText, const std::string& file,
                            const SceneDescription& scene, InteractionMethod method,
                            std::optional<unsigned> seed, const std::string& taskId) {
    const TaskScriptFile script = parseTaskScript(scriptText, file);
    CompiledScript compiled = compileTaskScript(script, scene, method);  // checks the scene first
    if (!taskId.empty() && !script.task.empty() && script.task != taskId) {
        throw SceneError(
            file, script.taskAt[0], script.taskAt[1], "task",
            "the script is written for task \"" + script.task + "\", not for \"" + taskId + "\"");
    }
    if (seed) compiled = syntheticTrainee(compiled, *seed);
    // no trial outlasts its task's time limit: frames past it are never made (the longest
    // limit of the scene's tasks when the script names none)
    const std::string& id = taskId.empty() ? script.task : taskId;
    double limit = 0.0;
    if (const Task* t = scene.task(id)) {
        limit = t->timeLimit;
    } else {
        for (const Task& other : scene.tasks)
            limit = std::max(limit, other.timeLimit);
    }
    const double endTime = limit > 0.0 ? limit + 1.0 : scene_limits::kMaxTimeLimit;
    TrialInput input;
    input.description = "hand script " + file + (seed ? ", trainee " + std::to_string(*seed) : "");
    input.stream = [compiled, endTime]() -> std::unique_ptr<TrialFrameSource> {
        return std::make_unique<ScriptFrameStream>(compiled, endTime);
    };
    return input;
}

}  // namespace handson
