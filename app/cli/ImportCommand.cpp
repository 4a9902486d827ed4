// handson-cli import: a STEP or IGES assembly into a scene file and meshes the user can edit
// (scenes CadImport.h, CadScene.h; docs/cad-import.md).

#include <handson/scenes/CadImport.h>
#include <handson/scenes/CadScene.h>
#include <handson/scenes/Json.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "Commands.h"

namespace handson::cli {

namespace {

constexpr const char* kUsage =
    "usage: handson-cli import FILE.step|FILE.iges --out DIR [--unit U] [--chordal MM]\n"
    "                          [--angular DEG] [--density KG/M3] [--density-of GLOB=KG/M3]...\n"
    "                          [--fixture GLOB]... [--all-movable] [--y-up] [--name ID]\n"
    "\n"
    "Reads a STEP (AP203, AP214, AP242) or IGES assembly through OpenCASCADE: the assembly\n"
    "tree with every instance's placement, the parts' names and colours, the file's length\n"
    "unit. Each leaf solid becomes a part (its mesh in DIR/meshes, its mass from its exact\n"
    "volume and a density), placed as assembled on the bench, in DIR/<name>.json: a scene to\n"
    "edit (add targets and tasks) and open. Nothing is written when the file cannot be read.\n"
    "\n"
    "  --out DIR          the folder to write (new, or empty)\n"
    "  --unit U           the file's numbers are really in U (mm, cm, m, inch, ft), whatever its\n"
    "                     header says (default: the file's own unit)\n"
    "  --chordal MM       the tessellation's greatest distance from the surface (default 0.2)\n"
    "  --angular DEG      between neighbouring facets' normals (default 15)\n"
    "  --density KG/M3    the parts' density (default 7850, steel)\n"
    "  --density-of GLOB=KG/M3  the density of the parts whose name or path matches GLOB\n"
    "  --fixture GLOB     the parts whose name or path matches are fixtures (static); none\n"
    "                     given: the largest part by volume\n"
    "  --all-movable      no fixture\n"
    "  --y-up             the file's Y axis is up (default: its Z axis, as most CAD systems)\n"
    "  --name ID          the scene's id (default: the file's name)\n"
    "\n"
    "exit status: 0 written, 1 the file could not be read or the folder written, 2 bad options\n";

bool positive(const std::string& text, double* out) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !(v > 0.0) || !std::isfinite(v)) return false;
    *out = v;
    return true;
}

}  // namespace

int importCommand(const std::vector<std::string>& args) {
    std::string file, out;
    CadImportOptions read;
    CadSceneOptions scene;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const auto value = [&]() -> const std::string* {
            if (i + 1 >= args.size()) {
                std::fprintf(stderr, "import: %s needs a value\n%s", a.c_str(), kUsage);
                return nullptr;
            }
            return &args[++i];
        };
        const auto number = [&](double* into) {
            const std::string* v = value();
            if (!v) return false;
            if (!positive(*v, into)) {
                std::fprintf(stderr, "import: %s must be a positive number, not '%s'\n", a.c_str(),
                             v->c_str());
                return false;
            }
            return true;
        };
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return kExitOk;
        } else if (a == "--out") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            out = *v;
        } else if (a == "--unit") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            const std::string u = *v;
            const double m = u == "mm"                  ? 0.001
                             : u == "cm"                ? 0.01
                             : u == "m"                 ? 1.0
                             : u == "inch" || u == "in" ? 0.0254
                             : u == "ft"                ? 0.3048
                                                        : 0.0;
            if (m == 0.0) {
                std::fprintf(stderr, "import: --unit must be mm, cm, m, inch or ft, not '%s'\n",
                             u.c_str());
                return kExitUsage;
            }
            read.unit = m;
        } else if (a == "--chordal") {
            double mm = 0.0;
            if (!number(&mm)) return kExitUsage;
            read.chordalTolerance = mm * 0.001;
        } else if (a == "--angular") {
            if (!number(&read.angularToleranceDeg)) return kExitUsage;
        } else if (a == "--density") {
            if (!number(&scene.density)) return kExitUsage;
        } else if (a == "--density-of") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            const std::size_t eq = v->rfind('=');
            double d = 0.0;
            if (eq == std::string::npos || eq == 0 || !positive(v->substr(eq + 1), &d)) {
                std::fprintf(stderr, "import: --density-of takes GLOB=KG/M3, not '%s'\n",
                             v->c_str());
                return kExitUsage;
            }
            scene.densities.emplace_back(v->substr(0, eq), d);
        } else if (a == "--fixture") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            scene.fixtures.push_back(*v);
        } else if (a == "--all-movable") {
            scene.allMovable = true;
        } else if (a == "--y-up") {
            scene.zUp = false;
        } else if (a == "--name") {
            const std::string* v = value();
            if (!v) return kExitUsage;
            scene.name = *v;
        } else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "import: unknown option %s\n%s", a.c_str(), kUsage);
            return kExitUsage;
        } else if (file.empty()) {
            file = a;
        } else {
            std::fprintf(stderr, "import: one file at a time (%s, then %s)\n", file.c_str(),
                         a.c_str());
            return kExitUsage;
        }
    }
    if (file.empty() || out.empty()) {
        std::fprintf(stderr, "import: a file and --out DIR are needed\n%s", kUsage);
        return kExitUsage;
    }
    try {
        const CadAssembly assembly = importCad(file, read);
        const CadSceneWritten w = writeCadScene(assembly, scene, out);
        std::printf("%s: %s%s, unit %s; %zu instances of %zu solids\n", file.c_str(),
                    assembly.format == "step" ? "STEP" : "IGES",
                    assembly.schema.empty() ? "" : (" " + assembly.schema).c_str(),
                    assembly.fileUnit.c_str(), assembly.parts.size(), assembly.products);
        for (const std::string& warning : assembly.warnings)
            std::printf("  note: %s\n", warning.c_str());
        for (const std::string& note : w.notes)
            std::printf("  note: %s\n", note.c_str());
        std::printf(
            "wrote %s: %zu movable parts (%.3f kg), %zu fixture%s, %zu meshes, the task "
            "assemble in %zu steps\n",
            w.sceneFile.c_str(), w.parts, w.totalMass, w.fixtures, w.fixtures == 1 ? "" : "s",
            w.meshFiles, w.steps);
        return kExitOk;
    } catch (const SceneError& e) {
        std::fprintf(stderr, "import: %s\n", e.what());
        return kExitInputError;
    }
}

}  // namespace handson::cli
