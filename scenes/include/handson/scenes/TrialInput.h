#pragma once
// What drives a trial: hand frames (a recording, or a compiled hand script made one at a time)
// and, for the controller method, wand states. A FrameCursor reads any of them frame by frame,
// looking one frame ahead; TrialRun (handson/trial) plays them.

#include <handson/core/ControllerFrame.h>
#include <handson/core/HandFrame.h>
#include <handson/core/HandSettings.h>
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

/// `input`'s frames one at a time, from frame `from` (a streamed input starts at its first),
/// with a look at the next frame's time before it is taken.
class FrameCursor {
  public:
    explicit FrameCursor(const TrialInput& input, std::size_t from = 0);
    ~FrameCursor();
    FrameCursor(const FrameCursor&) = delete;
    FrameCursor& operator=(const FrameCursor&) = delete;

    /// The next frame's time (s); nothing after the last.
    std::optional<double> nextTime();
    /// Takes the next frame and its wands; false after the last.
    bool take(HandFrame& frame, ControllerFrame& wands);
    /// The index the next frame has in the input.
    std::size_t index() const { return index_; }

  private:
    bool fill();
    const TrialInput& input_;
    std::unique_ptr<TrialFrameSource> stream_;
    std::size_t index_ = 0;
    bool buffered_ = false;
    HandFrame frame_;
    ControllerFrame wands_;
};

/// A hand script's frames (and, for the controller method, its wand states) for `scene`:
/// compiled, and varied as synthetic trainee `seed` when given. Throws SceneError.
TrialInput scriptTrialInput(const std::string& scriptText, const std::string& file,
                            const SceneDescription& scene, InteractionMethod method,
                            std::optional<unsigned> seed, const std::string& taskId = "");

}  // namespace handson
