#pragma once
// The procedural part library: basic shapes, fasteners and the parts of the built-in scenes.
// Each gives a render mesh, a collision shape suited to Bullet (a primitive, a convex hull or a
// compound of them), and its volume; surface samples come from the collision shape
// (core's sampleSurface). Every dimension is in metres; a part's frame is at the centre of its
// bounds, with +y its axis (the up direction when it stands on the bench).

#include <handson/core/PartShape.h>
#include <handson/scenes/Scene.h>

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace handson {

struct ShapeParam {
    std::string name;
    double defaultValue;
    std::string meaning;  ///< with its unit
    bool integer = false;
};

struct ShapeType {
    std::string name;
    std::string description;
    std::vector<ShapeParam> params;
};

/// Every type, in the order the documentation lists them.
const std::vector<ShapeType>& partLibrary();
const ShapeType* findShapeType(const std::string& name);

/// A closed, outward-wound triangle mesh (the render mesh of a part).
struct RenderMesh {
    std::vector<Vec3> vertices;
    std::vector<std::array<int, 3>> triangles;

    void append(const RenderMesh& other, const Transform& where = Transform::Identity());
    /// Enclosed volume (m^3) by the divergence theorem.
    double volume() const;
    /// Surface area (m^2).
    double area() const;
    Eigen::AlignedBox3d bounds() const;
    /// One unit normal per vertex (area-weighted).
    std::vector<Vec3> vertexNormals() const;
};

/// A part's built geometry (what the library or CAD import makes from a PartGeometry): the
/// mesh drawn and the collision shape simulated. Not to be confused with core's PartModel, the
/// simulation's constant model of a part in a running scene (shape, surface samples, bounds).
struct PartAsset {
    RenderMesh mesh;
    std::shared_ptr<const PartShape> collision;
    double volume = 0.0;  ///< m^3, of the render mesh
};

/// The first problem of these parameters (a relation between them, e.g. a tube's bore wider than
/// the tube), naming the parameter; nothing when they are fine. Positivity is the loader's job.
std::optional<std::pair<std::string, std::string>> checkGeometry(const PartGeometry& geometry);

/// Builds a library part. Throws std::invalid_argument for an unknown type or bad parameters.
/// Mesh files are loaded by importMesh (CAD import), not here.
PartAsset buildLibraryPart(const PartGeometry& geometry);

}  // namespace handson
