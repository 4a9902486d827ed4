#pragma once
// One trial, headless: a scene's task run with an interaction method from hand frames (a
// recording or a compiled hand script) and, for the controller method, wand states. The engine
// of `handson-cli run`, the experiment and the tests.

#include <handson/core/TaskRunner.h>
#include <handson/scenes/Scene.h>

#include <functional>
#include <string>
#include <vector>

namespace handson {

class SceneInstance;

struct TrialInput {
    std::vector<HandFrame> frames;
    std::vector<ControllerFrame> controllers;  ///< empty, or one per frame
    std::string description;
};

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

std::string_view methodName(InteractionMethod m);
/// "ours", "physics", "gesture", "controller"; throws std::invalid_argument otherwise.
InteractionMethod methodFromName(const std::string& name);

/// Runs `taskId` of `scene`. `afterFrame`, when given, sees the instance after every frame.
/// Throws std::invalid_argument for an unknown task.
TrialReport runTrial(
    const SceneDescription& scene, const std::string& taskId, const TrialInput& input,
    InteractionMethod method,
    const std::function<void(const SceneInstance&, const TaskRunner&)>& afterFrame = {});

}  // namespace handson
