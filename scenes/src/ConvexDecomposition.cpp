// HACD's header stays in this file.
#include <handson/scenes/ConvexDecomposition.h>

#include <HACD/hacdHACD.h>

#include <cmath>
#include <stdexcept>

namespace handson {

namespace {

// the pieces of one HACD run at `concavity`
std::vector<ConvexHullShape> decompose(const RenderMesh& mesh, double concavity, int maxVertices) {
    std::vector<HACD::Vec3<HACD::Real>> points;
    points.reserve(mesh.vertices.size());
    for (const Vec3& v : mesh.vertices)
        points.emplace_back(v.x(), v.y(), v.z());
    std::vector<HACD::Vec3<long>> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles)
        triangles.emplace_back(t[0], t[1], t[2]);
    HACD::HACD hacd;
    hacd.SetPoints(points.data());
    hacd.SetNPoints(points.size());
    hacd.SetTriangles(triangles.data());
    hacd.SetNTriangles(triangles.size());
    hacd.SetCompacityWeight(0.1);
    hacd.SetVolumeWeight(0.0);
    hacd.SetNClusters(1);
    hacd.SetNVerticesPerCH(static_cast<std::size_t>(maxVertices));
    hacd.SetConcavity(concavity);
    hacd.SetAddExtraDistPoints(true);
    hacd.SetAddNeighboursDistPoints(false);
    hacd.SetAddFacesPoints(true);
    std::vector<ConvexHullShape> pieces;
    if (!hacd.Compute()) return pieces;
    for (std::size_t c = 0; c < hacd.GetNClusters(); ++c) {
        std::vector<HACD::Vec3<HACD::Real>> p(hacd.GetNPointsCH(c));
        std::vector<HACD::Vec3<long>> t(hacd.GetNTrianglesCH(c));
        if (p.size() < 4 || !hacd.GetCH(c, p.data(), t.data())) continue;
        std::vector<Vec3> cloud;
        cloud.reserve(p.size());
        for (const auto& q : p)
            cloud.emplace_back(q.X(), q.Y(), q.Z());
        try {
            pieces.push_back(ConvexHullShape::fromPoints(cloud));
        } catch (const std::invalid_argument&) {
            // a flat sliver: it adds no volume
        }
    }
    return pieces;
}

}  // namespace

std::shared_ptr<const PartShape> collisionShapeOf(const RenderMesh& mesh,
                                                  std::shared_ptr<const PartShape> hull,
                                                  const DecompositionSettings& settings,
                                                  std::size_t* pieces) {
    if (pieces) *pieces = 1;
    const double volume = std::abs(mesh.volume());
    if (!(volume > 0.0) || hull->volume() <= settings.hullRatio * volume) return hull;
    double concavity = settings.concavity;
    std::vector<ConvexHullShape> found;
    for (int attempt = 0; attempt < 4; ++attempt, concavity *= 2.0) {
        found = decompose(mesh, concavity, settings.maxVerticesPerPiece);
        if (static_cast<int>(found.size()) <= settings.maxPieces) break;
    }
    if (found.size() < 2 || static_cast<int>(found.size()) > settings.maxPieces) return hull;
    CompoundShape compound;
    for (ConvexHullShape& piece : found)
        compound.children.emplace_back(
            Pose{}, std::make_shared<const PartShape>(PartShape{std::move(piece)}));
    if (pieces) *pieces = compound.children.size();
    return std::make_shared<const PartShape>(PartShape{std::move(compound)});
}

}  // namespace handson
