#pragma once
// Where the built-in scenes and their reference scripts live: $HANDSON_RESOURCES, else the
// source tree's resources/ (a build), else ../share/handson beside the installed binary.

#include <handson/scenes/Scene.h>

#include <string>
#include <vector>

namespace handson {

std::string resourcesDir();
/// The names of the built-in scenes (resources/scenes/NAME.json), sorted.
std::vector<std::string> builtInScenes();
/// A scene by built-in name or by file path. Throws SceneError.
SceneDescription findScene(const std::string& nameOrFile);
/// The reference script of a built-in task (resources/scripts/SCENE-TASK.json), or "".
std::string referenceScript(const std::string& scene, const std::string& task);

}  // namespace handson
