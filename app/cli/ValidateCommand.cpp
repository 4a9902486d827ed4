// handson-cli validate FILE...: checks scene and task files (and hand scripts) without running
// anything; stops at the first bad one with its file, line, column and field.

#include <handson/scenes/Scene.h>

#include <cstdio>

#include "Commands.h"

namespace handson::cli {
namespace {

constexpr const char* kValidateUsage =
    "usage: handson-cli validate FILE...\n"
    "\n"
    "Checks scene and task files (docs/scene-format.md): JSON syntax, every field's type and\n"
    "range, shapes and their dimensions, mesh files, ids, and the order of each task's steps.\n"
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
    for (const std::string& file : args) {
        try {
            const SceneDescription s = loadScene(file);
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
