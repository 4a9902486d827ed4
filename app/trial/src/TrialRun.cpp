#include <handson/core/FrameGate.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/trial/TrialRun.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace handson {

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
    bool atKeyframe = false;
    double lastKeyframe = 0.0;  ///< s, the simulation's time at the last keyframe
};

TrialRun::TrialRun(const SceneDescription& scene, const std::string& taskId,
                   InteractionMethod method, const std::string& inputDescription,
                   const HandSettings& base)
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
    HandSettings settings = base;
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
    // the first keyframe: the scene as it settled, before the first frame
    sim.keyframe();
    m.atKeyframe = true;
}

TrialRun::TrialRun(const TrialRun& other) : impl_(std::make_unique<Impl>()) {
    const Impl& o = *other.impl_;
    Impl& m = *impl_;
    m.scene = o.scene;
    m.task = m.scene.task(o.task->id);
    m.method = o.method;
    m.instance = std::make_unique<SceneInstance>(*o.instance);
    m.runner = std::make_unique<TaskRunner>(*o.runner);
    m.gate = std::make_unique<FrameGate>(*o.gate);
    m.report = o.report;
    m.firstTime = o.firstTime;
    m.stepMs = o.stepMs;
    m.atKeyframe = o.atKeyframe;
    m.lastKeyframe = o.lastKeyframe;
}

TrialRun::~TrialRun() = default;

bool TrialRun::atKeyframe() const {
    return impl_->atKeyframe;
}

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
    m.atKeyframe = false;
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
    if (m.report.frames == 0) m.firstTime = m.lastKeyframe = sim.time();
    m.runner->update(sim);
    if (sim.time() - m.lastKeyframe >= kKeyframeSeconds && !finished()) {
        sim.keyframe();
        m.atKeyframe = true;
        m.lastKeyframe = sim.time();
    }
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

long playFrames(TrialRun& run, FrameCursor& cursor, double until, const std::function<bool()>& stop,
                const AfterTrialFrame& afterFrame) {
    long pushed = 0;
    HandFrame frame;
    ControllerFrame wands;
    while (!run.finished()) {
        const std::optional<double> next = cursor.nextTime();
        if (!next || *next > until) break;
        if (stop && stop()) break;
        cursor.take(frame, wands);
        const long before = run.frames();
        run.push(frame, wands);
        ++pushed;
        if (afterFrame && run.frames() > before) afterFrame(run.instance(), run.runner());
    }
    return pushed;
}

TrialReport runTrial(const SceneDescription& scene, const std::string& taskId,
                     const TrialInput& input, InteractionMethod method,
                     const AfterTrialFrame& afterFrame, const HandSettings& settings) {
    TrialRun run(scene, taskId, method, input.description, settings);
    // frames made one at a time when the input streams: a long script never sits in memory
    FrameCursor cursor(input);
    playFrames(run, cursor, std::numeric_limits<double>::infinity(), {}, afterFrame);
    return run.report();
}

const std::vector<Ablation>& ablations() {
    static const std::vector<Ablation> all = {
        {"no-bind", "no hard bind above gamma: a grasped part is never bound rigidly",
         [](HandSettings& s) { s.bindSpeed = std::numeric_limits<double>::infinity(); }},
        {"block-fast-grasps",
         "no new grasp while the hand moves faster than 0.5 m/s (Masurovsky et al. 2020)",
         [](HandSettings& s) { s.blockGraspSpeed = 0.5; }},
        {"eq2-undamped", "eq. 2 as printed: the skin particles' undamped spring",
         [](HandSettings& s) { s.particleUpdate = ParticleUpdate::PaperLiteral; }},
        {"constant-stiffness", "skin stiffness held at beta = 0.5 instead of eq. 5's",
         [](HandSettings& s) { s.stiffnessGain = 0.0; }},
        {"no-pad-wrap",
         "a pad over an edge presses only along its contacts' mean normal (no edge wrap)",
         [](HandSettings& s) { s.padWrap = 0.0; }},
    };
    return all;
}

std::string MethodVariant::name() const {
    const std::string m(methodName(method));
    return ablation.empty() ? m : m + "+" + ablation;
}

HandSettings MethodVariant::settings() const {
    HandSettings s;
    s.method = method;
    for (const Ablation& a : ablations()) {
        if (a.name == ablation) a.apply(s);
    }
    return s;
}

MethodVariant methodVariantFromName(const std::string& name) {
    MethodVariant v;
    const auto plus = name.find('+');
    v.method = methodFromName(name.substr(0, plus));
    if (plus == std::string::npos) return v;
    v.ablation = name.substr(plus + 1);
    std::string known;
    for (const Ablation& a : ablations()) {
        if (a.name == v.ablation) return v;
        known += (known.empty() ? "" : ", ") + a.name;
    }
    throw std::invalid_argument("no ablation '" + v.ablation + "' (there are: " + known + ")");
}

}  // namespace handson
