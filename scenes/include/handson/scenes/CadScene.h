#pragma once
// An imported CAD assembly (CadImport.h) as a scene file the user can edit: each distinct solid
// a mesh file; the fixtures (by name, or the largest part) where they are assembled; every
// movable part laid out on the bench in front, apart, turned as it goes in; a snap target at
// each part's assembled pose (CAD's Z up turned to the scene's Y up); and the task "assemble",
// its steps in an order taken from the geometry and stated in the file (`after`), for the
// trainer to change. Masses from the exact volumes and a density. `handson-cli import
// FILE.step --out DIR` writes it (docs/cad-import.md).

#include <handson/scenes/CadImport.h>

#include <string>
#include <utility>
#include <vector>

namespace handson {

struct CadSceneOptions {
    std::string name;         ///< the scene's id; empty: the file's stem
    double density = 7850.0;  ///< kg/m^3 (steel) where no pattern below names the part
    /// (glob on the part's name or path, kg/m^3): the first that matches
    std::vector<std::pair<std::string, double>> densities;
    /// globs on the name or path of the parts that are fixtures (static: the bench's furniture);
    /// none given: the largest part by volume, what the others are assembled on
    std::vector<std::string> fixtures;
    bool allMovable = false;  ///< no fixture at all
    bool zUp = true;          ///< the file's Z axis is up (most CAD systems); false: its Y is
};

/// What writeCadScene() wrote.
struct CadSceneWritten {
    std::string sceneFile;
    std::size_t parts = 0, fixtures = 0, meshFiles = 0;
    std::size_t steps = 0;           ///< of the assemble task (one per movable part)
    std::vector<std::string> notes;  ///< what the user should check (an order that is a guess)
    double totalMass = 0.0;          ///< kg, of the movable parts
};

/// Writes `assembly` as a scene into `outDir` (created; it must not exist or be empty):
/// meshes/<product>.stl (binary, metres) and <name>.json. Nothing is left half written: the
/// files go to a temporary folder beside it, renamed into place at the end. Throws SceneError
/// naming the folder and why.
CadSceneWritten writeCadScene(const CadAssembly& assembly, const CadSceneOptions& options,
                              const std::string& outDir);

/// Whether `name` matches the glob `pattern` (*, ?, [..]), case-insensitively.
bool globMatch(const std::string& pattern, const std::string& name);

}  // namespace handson
