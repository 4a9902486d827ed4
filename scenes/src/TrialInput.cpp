#include <handson/scenes/TaskScript.h>
#include <handson/scenes/TrialInput.h>

#include <algorithm>
#include <stdexcept>

namespace handson {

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

FrameCursor::FrameCursor(const TrialInput& input, std::size_t from) : input_(input) {
    if (input_.stream) {
        stream_ = input_.stream();
    } else {
        index_ = std::min(from, input_.frames.size());
    }
}

FrameCursor::~FrameCursor() = default;

bool FrameCursor::fill() {
    if (buffered_) return true;
    if (stream_) {
        buffered_ = stream_->next(frame_, wands_);
    } else if (index_ < input_.frames.size()) {
        frame_ = input_.frames[index_];
        wands_ =
            index_ < input_.controllers.size() ? input_.controllers[index_] : ControllerFrame{};
        buffered_ = true;
    }
    return buffered_;
}

std::optional<double> FrameCursor::nextTime() {
    if (!fill()) return std::nullopt;
    return frame_.timestamp;
}

bool FrameCursor::take(HandFrame& frame, ControllerFrame& wands) {
    if (!fill()) return false;
    frame = frame_;
    wands = wands_;
    buffered_ = false;
    ++index_;
    return true;
}

}  // namespace handson
