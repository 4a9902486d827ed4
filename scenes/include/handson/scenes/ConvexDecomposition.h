#pragma once
// A mesh part's collision shape that follows its geometry: its convex hull where the mesh is
// (nearly) convex, else an approximate convex decomposition (HACD, Mamou and Ghorbel 2009, as
// Bullet ships it in libbullet-extras: V-HACD and CoACD are not packaged for Debian 12), so that
// a handle keeps its hole and a bowl is hollow for the hand's contacts and for Bullet alike.

#include <handson/core/PartShape.h>
#include <handson/scenes/PartLibrary.h>

#include <cstddef>
#include <memory>

namespace handson {

struct DecompositionSettings {
    /// hull volume over mesh volume below which the hull is kept (YCB: cans and boxes 1.0-1.2,
    /// the banana 1.55, the drill 2.2, the clamp 5.1, the bowl 25)
    double hullRatio = 1.3;
    /// HACD's largest concavity of a piece, in its normalised units (the mesh scaled to 1000
    /// across): 20 is 2 % of the part's size, 4 mm on a 20 cm clamp
    double concavity = 20.0;
    /// m: and never finer than this: concavities under a millimetre are not worth a piece (a
    /// modelled thread's grooves). Reached only by parts under 5 cm across (2 % of 5 cm).
    double minConcavity = 0.001;
    int maxVerticesPerPiece = 64;  ///< vertices of each piece's hull
    /// HACD decomposes a copy of at most this many triangles (vertices merged on a grid): its
    /// cost grows with their square. No YCB object of the real-grasp set has more.
    std::size_t maxTriangles = 3000;
    int maxPieces = 96;  ///< more than this: the concavity is doubled until it fits
};

/// The collision shape of a closed mesh (part frame): `hull` itself when the mesh fills it
/// (see hullRatio), else a compound of convex pieces. Deterministic. `pieces`, when given, gets
/// the number of convex shapes. Never throws for a closed mesh: it falls back to the hull.
std::shared_ptr<const PartShape> collisionShapeOf(const RenderMesh& mesh,
                                                  std::shared_ptr<const PartShape> hull,
                                                  const DecompositionSettings& settings = {},
                                                  std::size_t* pieces = nullptr);

}  // namespace handson
