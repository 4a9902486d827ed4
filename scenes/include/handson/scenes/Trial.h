#pragma once
// One trial, headless: a scene's task run with an interaction method from hand frames (a
// recording or a compiled hand script) and, for the controller method, wand states. The engine
// of `handson-cli run`, the experiment and the tests.

#include <handson/core/TaskRunner.h>
#include <handson/scenes/Scene.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace handson {

class SceneInstance;

/// Frames made one at a time, each with its wand state: a long hand script is never held whole.
class TrialFrameSource {
  public:
    virtual ~TrialFrameSource() = default;
    /// The next frame and its wands; false after the last.
    virtual bool next(HandFrame& frame, ControllerFrame& wands) = 0;
};

struct TrialInput {
    std::vector<HandFrame> frames;
    std::vector<ControllerFrame> controllers;  ///< empty, or one per frame
    std::string description;
    /// When set, the frames come from a fresh source made by this (and `frames` is empty): what
    /// scriptTrialInput() gives. Each call starts from the first frame.
    std::function<std::unique_ptr<TrialFrameSource>()> stream;
};

/// `input` with every frame in memory (for seeking and replay in the window). Throws
/// std::length_error beyond `maxFrames`.
TrialInput materialized(const TrialInput& input, std::size_t maxFrames = 2'000'000);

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
             const std::string& inputDescription);
    ~TrialRun();
    TrialRun(const TrialRun&) = delete;
    TrialRun& operator=(const TrialRun&) = delete;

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

/// A hand script's frames (and, for the controller method, its wand states) for `scene`:
/// compiled, and varied as synthetic trainee `seed` when given. Throws SceneError.
TrialInput scriptTrialInput(const std::string& scriptText, const std::string& file,
                            const SceneDescription& scene, InteractionMethod method,
                            std::optional<unsigned> seed, const std::string& taskId = "");

/// Runs `taskId` of `scene`. `afterFrame`, when given, sees the instance after every frame.
/// Throws std::invalid_argument for an unknown task.
TrialReport runTrial(
    const SceneDescription& scene, const std::string& taskId, const TrialInput& input,
    InteractionMethod method,
    const std::function<void(const SceneInstance&, const TaskRunner&)>& afterFrame = {});

}  // namespace handson
