#pragma once
// One trial, headless: a scene's task run with an interaction method from a TrialInput (hand
// frames, and wand states for the controller method), frame by frame through a FrameGate, the
// task evaluated after each. The engine of `handson-cli run`, the experiment, the window, the
// benchmarks and the tests; playFrames() is the one loop they all drive it with.

#include <handson/core/TaskRunner.h>
#include <handson/scenes/Scene.h>
#include <handson/scenes/TrialInput.h>

#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace handson {

class SceneInstance;

struct TrialReport {
    std::string scene, task, method, input;
    TaskOutcome outcome = TaskOutcome::Running;  ///< Running: the input ended first
    bool success = false;
    double completionTime = 0.0;  ///< s (when it succeeded)
    double elapsed = 0.0;         ///< s of the trial
    int stepsCompleted = 0;
    int stepsTotal = 0;
    long drops = 0;
    long flings = 0;
    int wrongOrder = 0;
    double maxPenetrationMm = 0.0;  ///< the deeper of particle and bone penetration
    double maxSlipMm = 0.0;
    double stepMsMean = 0.0;  ///< wall time of one frame's simulation (all its substeps)
    double stepMsP50 = 0.0;
    double stepMsP99 = 0.0;
    double inputRateHz = 0.0;  ///< frames a second the input gave (over the frames simulated)
    long frames = 0;
    long framesRejected = 0;
    std::vector<StepProgress> steps;
    std::vector<std::string> stepIds;  ///< the task's steps, in the order of `steps`
    std::vector<TaskEvent> events;
};

/// One trial in progress, frame by frame: what runTrial() loops over, and what the GUI drives
/// from a live tracker. Frames go through a FrameGate; the controller method takes the wands
/// and no virtual hand.
class TrialRun {
  public:
    /// Throws std::invalid_argument for an unknown task.
    TrialRun(const SceneDescription& scene, const std::string& taskId, InteractionMethod method,
             const std::string& inputDescription, const HandSettings& settings = {});
    ~TrialRun();
    /// The run in `other`'s state (every part of its simulation, task and frame gate: see
    /// Simulation's copy). Taken while other.atKeyframe(), the copy plays the frames that
    /// follow exactly as `other` does, bit for bit; what the window's seeks start from.
    TrialRun(const TrialRun& other);
    TrialRun& operator=(const TrialRun&) = delete;

    /// s of simulation between keyframes: each run makes one (Simulation::keyframe: Bullet's
    /// caches made anew) at the end of the first frame this long after the last, and one when
    /// it is made, so that every run of the same frames has them at the same moments.
    static constexpr double kKeyframeSeconds = 2.0;
    /// Whether the run is at a keyframe now: made, or its last push() ended with one. A copy
    /// taken then steps as this run does.
    bool atKeyframe() const;

    /// Simulates up to the frame's time and evaluates the task. False once the task has ended
    /// (the frame is then ignored).
    bool push(const HandFrame& frame, const ControllerFrame& controllers = {});
    bool finished() const;
    double time() const;        ///< s, the simulation's
    long frames() const;        ///< frames simulated
    double lastStepMs() const;  ///< wall time of the last frame's simulation
    SceneInstance& instance();
    const SceneInstance& instance() const;
    const TaskRunner& runner() const;
    /// The report so far (complete once finished()).
    TrialReport report() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

std::string_view methodName(InteractionMethod m);
/// "ours", "physics", "gesture", "controller"; throws std::invalid_argument otherwise.
InteractionMethod methodFromName(const std::string& name);

/// What playFrames() calls after every frame simulated.
using AfterTrialFrame = std::function<void(const SceneInstance&, const TaskRunner&)>;

/// Plays the frames `cursor` gives into `run`: every frame at or before `until` (s), until the
/// run finishes, the frames end, or `stop` (checked before each frame) says so. Returns the
/// frames pushed. The one loop over a trial's frames: runTrial(), the window's playback and
/// seeks, and the benchmarks use it.
long playFrames(TrialRun& run, FrameCursor& cursor,
                double until = std::numeric_limits<double>::infinity(),
                const std::function<bool()>& stop = {}, const AfterTrialFrame& afterFrame = {});

/// Runs `taskId` of `scene`. `afterFrame`, when given, sees the instance after every frame.
/// `settings`: the hand's (its method is `method`). Throws std::invalid_argument for an unknown
/// task.
TrialReport runTrial(const SceneDescription& scene, const std::string& taskId,
                     const TrialInput& input, InteractionMethod method,
                     const AfterTrialFrame& afterFrame = {}, const HandSettings& settings = {});

/// A setting the experiment crosses with the methods (issue 16's ablations): a change to the
/// hand's settings, named.
struct Ablation {
    std::string name;  ///< "no-bind", ...
    std::string what;  ///< one line for the report
    std::function<void(HandSettings&)> apply;
};
/// no-bind (the hard bind above gamma never happens), block-fast-grasps (no grasp begins while
/// the hand moves faster than 0.5 m/s: Masurovsky et al. 2020), eq2-undamped (eq. 2 as printed),
/// constant-stiffness (beta held at 0.5 instead of eq. 5's speed-adaptive one), no-pad-wrap (a
/// pad over an edge presses only along its contacts' mean normal: HandSettings::padWrap 0).
const std::vector<Ablation>& ablations();

/// A method as the experiment and the records name it: "ours", or a method with an ablation,
/// "ours+no-bind".
struct MethodVariant {
    InteractionMethod method = InteractionMethod::Ours;
    std::string ablation;  ///< empty: none
    std::string name() const;
    HandSettings settings() const;  ///< the method's, with the ablation applied
};
/// Throws std::invalid_argument naming the method or ablation that is unknown, and what there is.
MethodVariant methodVariantFromName(const std::string& name);

}  // namespace handson
