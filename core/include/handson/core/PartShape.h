#pragma once
// The collision geometry of a part, in the part's own frame (metres), and the surface samples
// the hand's particles touch it by.

#include <handson/core/Math.h>

#include <array>
#include <memory>
#include <variant>
#include <vector>

namespace handson {

struct BoxShape {
    Vec3 halfExtents = Vec3::Constant(0.025);
};
struct SphereShape {
    double radius = 0.02;
};
/// Axis along the part's y.
struct CylinderShape {
    double radius = 0.02;
    double halfHeight = 0.04;
};
/// Axis along the part's y; halfHeight is of the straight section.
struct CapsuleShape {
    double radius = 0.01;
    double halfHeight = 0.02;
};
/// A convex hull: its vertices and outward-wound triangles. Make one with fromPoints().
struct ConvexHullShape {
    std::vector<Vec3> points;
    std::vector<std::array<int, 3>> triangles;
    /// One plane per face (a face of several triangles counts once): a point on it and its
    /// outward unit normal. The distance needs each plane once, not each triangle.
    std::vector<std::pair<Vec3, Vec3>> faces;
    /// The mean of its points: a compound asks its nearest hull first (signedDistance).
    Vec3 centre = Vec3::Zero();

    /// The hull of any point cloud. Throws std::invalid_argument when the points span no volume.
    static ConvexHullShape fromPoints(const std::vector<Vec3>& cloud);
};

struct PartShape;
/// Children placed by their pose in the part's frame.
struct CompoundShape {
    std::vector<std::pair<Pose, std::shared_ptr<const PartShape>>> children;
};

struct PartShape {
    std::variant<BoxShape, SphereShape, CylinderShape, CapsuleShape, ConvexHullShape, CompoundShape>
        geometry;

    /// Volume (m^3); compounds add their children (overlaps are counted twice).
    double volume() const;
    /// Axis-aligned bounds in the part's frame.
    Eigen::AlignedBox3d bounds() const;
    /// Signed distance (m) from `p` (part frame) to the surface, negative inside. Exact for the
    /// primitives; for hulls the distance to the nearest face plane (exact inside, a lower bound
    /// outside); for compounds the minimum over the children.
    double signedDistance(const Vec3& p) const;
    /// The same where it is below `above`; otherwise some value of at least `above` (a hull
    /// stops at the first face plane that far out). A compound's children are asked this way,
    /// its nearest hull first, each below the least distance so far: the minimum is the same,
    /// bit for bit, at a fraction of the planes.
    double signedDistanceBelow(const Vec3& p, double above) const;
    /// The support function: the farthest the shape reaches along `direction` (part frame, unit),
    /// max over its points of p . direction. A part's width along d is support(d) + support(-d).
    double support(const Vec3& direction) const;
};

/// Points on a part's surface with outward unit normals, in the part's frame.
struct SurfaceSamples {
    std::vector<Vec3> points;
    std::vector<Vec3> normals;
    double spacing = 0.0;  ///< m, typical distance between neighbouring samples
    std::size_t size() const { return points.size(); }
};

/// Samples the surface of `shape` with about `spacing` between neighbours (area-weighted: a
/// regular pattern on each face, ring or cap). Deterministic. Throws std::invalid_argument for a
/// spacing that is not positive or would give more than `maxSamples` points.
SurfaceSamples sampleSurface(const PartShape& shape, double spacing,
                             std::size_t maxSamples = 2'000'000);

}  // namespace handson
