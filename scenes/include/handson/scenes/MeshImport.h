#pragma once
// The user's own parts: STL (binary or ASCII), OBJ and PLY meshes, PCD and PLY point clouds
// (downsampled, normals estimated, a display mesh reconstructed; PCL does the cloud work).
// Coordinates are multiplied by `unit` (CAD is often in mm: 0.001). A STEP or IGES file
// (CadImport.h) is one part of all its solids placed as assembled, in the unit the file
// declares, or in `unit` when that is not 1 (an override). The part is centred on its
// bounds; its collision shape is the convex hull of its points, or for a closed mesh much
// emptier than its hull, convex pieces that follow it (ConvexDecomposition.h).

#include <handson/scenes/PartLibrary.h>

#include <string>

namespace handson {

struct MeshImportInfo {
    std::string format;  ///< "stl", "obj", "ply mesh", "ply cloud", "pcd cloud", "step", "iges"
    std::size_t inputPoints = 0;
    std::size_t inputTriangles = 0;
    bool closed = false;  ///< a closed, consistently wound mesh (its volume is exact)
    /// m: the point of the file (after the unit) that became the part's origin (the centre of
    /// its bounds); the file's own origin lies at -centre in the part's frame
    Vec3 centre = Vec3::Zero();
    /// convex shapes of the collision shape: 1 (its hull), or the pieces of a closed mesh much
    /// emptier than its hull (ConvexDecomposition.h)
    std::size_t convexPieces = 1;
};

/// Throws SceneError naming the file: missing or unreadable, an unknown extension, no
/// geometry, non-manifold edges, or an absurd size (bounds under 1 mm or over 20 m).
PartAsset importMesh(const std::string& path, double unit = 1.0, MeshImportInfo* info = nullptr);

}  // namespace handson
