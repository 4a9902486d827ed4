// HACD's header stays in this file.
#include <handson/scenes/ConvexDecomposition.h>

#include <algorithm>

#include <HACD/hacdHACD.h>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace handson {

namespace {

// A coarser copy of `mesh` for HACD, whose cost grows with the square of the triangles (an M6
// screw from STEP, 7,330 triangles: 47 s): vertices merged on a grid, ever coarser, until at most
// `most` triangles remain. The mesh itself when it has no more than that (every YCB object of
// the real-grasp set: 654-1,572).
RenderMesh coarser(const RenderMesh& mesh, std::size_t most) {
    if (mesh.triangles.size() <= most) return mesh;
    const Eigen::AlignedBox3d box = mesh.bounds();
    const double across = box.sizes().maxCoeff();
    RenderMesh out;
    for (int cells = 96; cells >= 6; cells = cells * 3 / 4) {
        const double h = across / cells;
        std::map<std::array<long, 3>, int> cellOf;
        std::vector<Vec3> sum;
        std::vector<int> count;
        std::vector<int> remap(mesh.vertices.size());
        for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
            const Vec3 q = (mesh.vertices[i] - box.min()) / h;
            const std::array<long, 3> key{std::lround(std::floor(q.x())),
                                          std::lround(std::floor(q.y())),
                                          std::lround(std::floor(q.z()))};
            const auto [it, fresh] = cellOf.emplace(key, static_cast<int>(sum.size()));
            if (fresh) {
                sum.push_back(Vec3::Zero());
                count.push_back(0);
            }
            sum[static_cast<std::size_t>(it->second)] += mesh.vertices[i];
            ++count[static_cast<std::size_t>(it->second)];
            remap[i] = it->second;
        }
        out = RenderMesh{};
        for (std::size_t c = 0; c < sum.size(); ++c)
            out.vertices.push_back(sum[c] / count[c]);
        std::set<std::array<int, 3>> seen;
        for (const auto& t : mesh.triangles) {
            const std::array<int, 3> m{remap[static_cast<std::size_t>(t[0])],
                                       remap[static_cast<std::size_t>(t[1])],
                                       remap[static_cast<std::size_t>(t[2])]};
            if (m[0] == m[1] || m[1] == m[2] || m[0] == m[2]) continue;
            std::array<int, 3> key = m;
            std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
            if (seen.insert(key).second) out.triangles.push_back(m);
        }
        if (out.triangles.size() <= most) break;
    }
    return out;
}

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
    const double across = mesh.bounds().sizes().maxCoeff();
    double concavity = across > 0.0
                           ? std::max(settings.concavity, 1000.0 * settings.minConcavity / across)
                           : settings.concavity;
    const RenderMesh input = coarser(mesh, settings.maxTriangles);
    std::vector<ConvexHullShape> found;
    for (int attempt = 0; attempt < 4; ++attempt, concavity *= 2.0) {
        found = decompose(input, concavity, settings.maxVerticesPerPiece);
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
