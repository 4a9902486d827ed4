// handson-cli validate FILE...: checks scene and task files (and hand scripts) without running
// anything; stops at the first bad one with its file, line, column and field.

#include <handson/core/HandSettings.h>
#include <handson/scenes/MeshImport.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/Scene.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/TrialRun.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "Commands.h"

namespace handson::cli {
namespace {

constexpr const char* kValidateUsage =
    "usage: handson-cli validate FILE...\n"
    "\n"
    "Checks scene files and hand scripts (docs/scene-format.md): JSON syntax, every field's type\n"
    "and range, shapes and their dimensions, mesh files (inside the scene's folder or\n"
    "$HANDSON_MESH_PATH, and real meshes), ids, the order of each task's steps, and that every\n"
    "part can be built as `run` builds it. A hand script is compiled against its scene (a\n"
    "built-in one, one given before it on the command line, or SCENE.json beside it) with every\n"
    "method, and its task must be one of that scene's. A mesh part that is not closed is\n"
    "warned of: it collides as its convex hull.\n"
    "Prints one line per good file; stops at the first bad one with its location.\n"
    "\n"
    "exit status: 0 every file is good, 1 a file is bad, 2 bad options\n";

}  // namespace

int validateCommand(const std::vector<std::string>& args) {
    if (args.empty()) {
        std::fputs(kValidateUsage, stderr);
        return kExitUsage;
    }
    for (const std::string& a : args) {
        if (a == "--help" || a == "-h") {
            std::fputs(kValidateUsage, stdout);
            return kExitOk;
        }
        if (a.rfind("--", 0) == 0) {
            std::fprintf(stderr, "handson-cli validate: unknown option '%s'\n", a.c_str());
            return kExitUsage;
        }
    }
    std::map<std::string, SceneDescription> scenes;  // the scenes validated so far, by name
    for (const std::string& file : args) {
        try {
            const JsonValue root = readJsonFile(file);
            const JsonValue* format = root.isObject() ? root.find("format") : nullptr;
            if (format && format->isString() && format->string == "handson-script") {
                const TaskScriptFile script = loadTaskScript(file);
                SceneDescription scene;
                if (const auto it = scenes.find(script.scene); it != scenes.end()) {
                    scene = it->second;
                } else {
                    const auto beside =
                        std::filesystem::path(file).parent_path() / (script.scene + ".json");
                    std::error_code ec;
                    if (std::filesystem::is_regular_file(beside, ec)) {
                        scene = loadScene(beside.string());
                    } else if (const auto names = builtInScenes();
                               std::find(names.begin(), names.end(), script.scene) != names.end()) {
                        scene = findScene(script.scene);
                    } else {
                        throw SceneError(file, script.sceneAt[0], script.sceneAt[1], "scene",
                                         "no scene \"" + script.scene +
                                             "\": not built in, not given before this script, "
                                             "and no " +
                                             beside.string());
                    }
                }
                if (!script.task.empty() && !scene.task(script.task)) {
                    std::string known;
                    for (const Task& t : scene.tasks)
                        known += (known.empty() ? "" : ", ") + t.id;
                    throw SceneError(file, script.taskAt[0], script.taskAt[1], "task",
                                     "scene " + scene.name + " has no task \"" + script.task +
                                         "\" (it has: " + (known.empty() ? "none" : known) + ")");
                }
                double seconds = 0.0;
                for (InteractionMethod m :
                     {InteractionMethod::Ours, InteractionMethod::Physics,
                      InteractionMethod::Gesture, InteractionMethod::Controller}) {
                    seconds = compileTaskScript(script, scene, m).duration();
                }
                std::printf("%s: ok: hand script for scene \"%s\"%s, %zu actions, %.1f s\n",
                            file.c_str(), scene.name.c_str(),
                            script.task.empty() ? "" : (", task \"" + script.task + "\"").c_str(),
                            script.actions.size(), seconds);
                continue;
            }
            const SceneDescription s = loadScene(file);
            // every part built as `run` builds it: meshes read, surfaces sampled, physics filled
            const SceneInstance instance(s, HandSettings{});
            (void)instance;
            scenes[s.name] = s;
            // a mesh that is not closed collides as its convex hull: say so, it is rarely meant
            // (a cup's inside and a handle's hole filled; a flipped face is enough)
            for (const std::vector<SceneObject>* list : {&s.parts, &s.fixtures}) {
                for (const SceneObject& o : *list) {
                    if (o.geometry.type != "mesh") continue;
                    MeshImportInfo info;
                    importMesh(o.geometry.meshFile, o.geometry.meshUnit, &info);
                    if (!info.closed && info.format.find("cloud") == std::string::npos)
                        std::printf(
                            "%s: warning: %s's mesh %s is not closed (an edge without its "
                            "pair, or faces wound both ways): it collides as its convex "
                            "hull, holes and hollows filled\n",
                            file.c_str(), o.id.c_str(), o.geometry.meshFile.c_str());
                }
            }
            std::size_t steps = 0;
            for (const Task& t : s.tasks)
                steps += t.steps.size();
            std::printf(
                "%s: ok: scene \"%s\", %zu parts, %zu fixtures, %zu targets, %zu tasks (%zu "
                "steps)\n",
                file.c_str(), s.name.c_str(), s.parts.size(), s.fixtures.size(), s.targets.size(),
                s.tasks.size(), steps);
        } catch (const SceneError& e) {
            std::fprintf(stderr, "%s\n", e.what());
            return kExitInputError;
        }
    }
    return kExitOk;
}

}  // namespace handson::cli
