#pragma once
// CAD assemblies in: STEP (AP203, AP214, AP242) and IGES files read through OpenCASCADE's XCAF
// (docs/cad-import.md). The assembly tree is walked with every instance's placement; each leaf
// solid becomes a part with its product's name and colour, tessellated with a chordal and an
// angular tolerance, in metres from the file's own length unit (or the one the caller says the
// file is really in). OpenCASCADE's headers stay in CadImport.cpp.

#include <handson/core/Math.h>
#include <handson/scenes/PartLibrary.h>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace handson {

struct CadImportOptions {
    /// metres per file unit, overriding the unit the file declares (an inch file written with
    /// a millimetre header); empty: the file's own
    std::optional<double> unit;
    double chordalTolerance = 0.0002;   ///< m: the tessellation lies this close to the surface
    double angularToleranceDeg = 15.0;  ///< between the normals of neighbouring facets
    /// refused beyond these (a message, not an hour of tessellation or the machine's memory)
    std::uintmax_t maxFileBytes = std::uintmax_t(512) << 20;
    std::size_t maxInstances = 10000;
    std::size_t maxTriangles = 20000000;  ///< over every distinct solid together
};

/// One leaf solid of the assembly, placed.
struct CadPart {
    std::string name;     ///< the instance's name (the product's when the instance has none)
    std::string product;  ///< the product (shape) it is an instance of
    std::string path;     ///< the names from the root down, joined by '/': "as1/rod-assembly/nut"
    Pose pose;            ///< where the mesh's frame lies in the assembly's frame (m)
    /// triangles in the product's frame (m), shared by every instance of one solid
    std::shared_ptr<const RenderMesh> mesh;
    std::optional<std::array<double, 3>> colour;  ///< linear RGB, 0..1, from the file
    double volume = 0.0;                          ///< m^3, from the exact geometry
    std::size_t solidIndex = 0;  ///< which solid of its product (a product may hold several)
};

struct CadAssembly {
    std::string file;
    std::string format;  ///< "step" or "iges"
    std::string
        schema;  ///< STEP: the FILE_SCHEMA ("AUTOMOTIVE_DESIGN ...", "CONFIG_CONTROL_DESIGN")
    std::string fileUnit;  ///< as declared: "mm", "inch", "m", ...
    double unit = 0.001;   ///< metres per file unit used (the declared one, or the override)
    std::vector<CadPart> parts;
    std::size_t instances = 0;  ///< leaf instances in the tree (parts before solids are split)
    std::size_t products = 0;   ///< distinct leaf shapes
    std::vector<std::string> warnings;  ///< what was read but not used (a face that would not mesh)
};

/// Whether `path` is a file importCad reads, by its name (.step, .stp, .p21, .iges, .igs).
bool isCadFile(const std::string& path);

/// Reads the assembly at `path`. Throws SceneError naming the file and what is wrong: missing,
/// empty, too large, not STEP or IGES (a binary file named .stp), truncated (no
/// END-ISO-10303-21; / no IGES terminate section), unreadable by the translator, no solid or
/// surface in it, too many instances or triangles.
CadAssembly importCad(const std::string& path, const CadImportOptions& options = {});

}  // namespace handson
