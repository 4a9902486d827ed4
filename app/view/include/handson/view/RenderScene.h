#pragma once
// A scene drawn as the GUI shows it, offscreen: its task's targets, the hand playing the task's
// reference script up to a moment, the overlays, a camera preset. What `handson-cli render`
// writes, what the screenshot baselines are compared with, and what the frame-rate benchmark
// draws.

#include <handson/core/HandSettings.h>
#include <handson/view/SceneView.h>

#include <string>

namespace handson::view {

struct RenderRequest {
    std::string scene;  ///< a built-in scene's name or a scene file
    std::string task;   ///< empty: the scene alone, no hand
    Overlays overlays;
    CameraPreset camera = CameraPreset::Trainee;
    double at = -1.0;  ///< s into the reference script; < 0: 0.3 s after the first grasp
    InteractionMethod method = InteractionMethod::Ours;
    int width = 1280, height = 720;
};

struct RenderResult {
    std::string scene, task;
    double shownAt = 0.0;  ///< s of the script shown
};

/// Builds the scene, plays the script, and writes `file` (PNG) through `view` (reused between
/// calls: one offscreen window a process). Needs an X display. Throws SceneError for a bad
/// scene, std::invalid_argument for an unknown task, std::runtime_error when the PNG cannot be
/// written.
RenderResult renderScene(SceneView& view, const RenderRequest& request, const std::string& file);

}  // namespace handson::view
