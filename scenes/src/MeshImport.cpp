// PCL's headers are slow to compile: they stay in this file.
#include <handson/scenes/CadImport.h>
#include <handson/scenes/ConvexDecomposition.h>
#include <handson/scenes/MeshImport.h>

#include <pcl/PolygonMesh.h>
#include <pcl/common/common.h>
#include <pcl/conversions.h>
#include <pcl/features/normal_3d.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/obj_io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/gp3.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace handson {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw SceneError(path, 0, 0, "", what);
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

// STL, binary or ASCII; vertices are welded by exact position.
RenderMesh readStl(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream buffer;
    buffer << in.rdbuf();
    const std::string data = buffer.str();
    RenderMesh m;
    std::map<std::array<float, 3>, int> index;
    auto vertex = [&](float x, float y, float z) {
        const std::array<float, 3> key{x, y, z};
        const auto it = index.find(key);
        if (it != index.end()) return it->second;
        const int i = static_cast<int>(m.vertices.size());
        m.vertices.emplace_back(x, y, z);
        index.emplace(key, i);
        return i;
    };
    bool binary = false;
    if (data.size() >= 84) {
        std::uint32_t count = 0;
        std::memcpy(&count, data.data() + 80, 4);
        binary = data.size() == 84 + static_cast<std::size_t>(count) * 50;
    }
    if (binary) {
        std::uint32_t count = 0;
        std::memcpy(&count, data.data() + 80, 4);
        for (std::uint32_t t = 0; t < count; ++t) {
            const char* p = data.data() + 84 + static_cast<std::size_t>(t) * 50 + 12;
            std::array<int, 3> tri{};
            for (int k = 0; k < 3; ++k) {
                float v[3];
                std::memcpy(v, p + 12 * k, 12);
                tri[static_cast<std::size_t>(k)] = vertex(v[0], v[1], v[2]);
            }
            m.triangles.push_back(tri);
        }
        return m;
    }
    if (data.compare(0, 5, "solid") != 0) fail(path, "not an STL file (neither binary nor ASCII)");
    std::istringstream text(data);
    std::string word;
    std::vector<int> facet;
    while (text >> word) {
        if (word == "vertex") {
            float x, y, z;
            if (!(text >> x >> y >> z)) fail(path, "a vertex without three numbers");
            facet.push_back(vertex(x, y, z));
        } else if (word == "endfacet") {
            if (facet.size() != 3) fail(path, "a facet that is not a triangle");
            m.triangles.push_back({facet[0], facet[1], facet[2]});
            facet.clear();
        }
    }
    return m;
}

RenderMesh fromPolygonMesh(const pcl::PolygonMesh& pm) {
    pcl::PointCloud<pcl::PointXYZ> cloud;
    pcl::fromPCLPointCloud2(pm.cloud, cloud);
    RenderMesh m;
    for (const auto& p : cloud.points)
        m.vertices.emplace_back(p.x, p.y, p.z);
    for (const pcl::Vertices& poly : pm.polygons) {
        // fans for polygons with more than three corners
        for (std::size_t k = 2; k < poly.vertices.size(); ++k) {
            m.triangles.push_back({static_cast<int>(poly.vertices[0]),
                                   static_cast<int>(poly.vertices[k - 1]),
                                   static_cast<int>(poly.vertices[k])});
        }
    }
    return m;
}

// A point cloud: downsampled, normals estimated, a display mesh by greedy projection.
RenderMesh fromCloud(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, const std::string& path) {
    if (cloud->empty()) fail(path, "the point cloud has no points");
    pcl::PointXYZ mn, mx;
    pcl::getMinMax3D(*cloud, mn, mx);
    const float extent = std::max({mx.x - mn.x, mx.y - mn.y, mx.z - mn.z});
    const float leaf = std::max(extent / 40.0f, 1e-6f);  // a scan of millions: thousands left
    pcl::PointCloud<pcl::PointXYZ>::Ptr down(new pcl::PointCloud<pcl::PointXYZ>);
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(cloud);
    grid.setLeafSize(leaf, leaf, leaf);
    grid.filter(*down);
    if (down->size() < 4) fail(path, "the point cloud spans no volume");
    pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
    pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
    pcl::PointCloud<pcl::Normal>::Ptr normals(new pcl::PointCloud<pcl::Normal>);
    ne.setInputCloud(down);
    ne.setSearchMethod(tree);
    ne.setKSearch(std::min<int>(20, static_cast<int>(down->size()) - 1));
    ne.compute(*normals);
    pcl::PointCloud<pcl::PointNormal>::Ptr withNormals(new pcl::PointCloud<pcl::PointNormal>);
    pcl::concatenateFields(*down, *normals, *withNormals);
    pcl::search::KdTree<pcl::PointNormal>::Ptr tree2(new pcl::search::KdTree<pcl::PointNormal>);
    tree2->setInputCloud(withNormals);
    pcl::GreedyProjectionTriangulation<pcl::PointNormal> gp3;
    gp3.setSearchRadius(4.0 * leaf);
    gp3.setMu(2.5);
    gp3.setMaximumNearestNeighbors(100);
    gp3.setMaximumSurfaceAngle(M_PI / 4);
    gp3.setMinimumAngle(M_PI / 18);
    gp3.setMaximumAngle(2 * M_PI / 3);
    gp3.setNormalConsistency(false);
    gp3.setInputCloud(withNormals);
    gp3.setSearchMethod(tree2);
    pcl::PolygonMesh mesh;
    gp3.reconstruct(mesh);
    RenderMesh m;
    for (const auto& p : down->points)
        m.vertices.emplace_back(p.x, p.y, p.z);
    for (const pcl::Vertices& poly : mesh.polygons) {
        if (poly.vertices.size() == 3) {
            m.triangles.push_back({static_cast<int>(poly.vertices[0]),
                                   static_cast<int>(poly.vertices[1]),
                                   static_cast<int>(poly.vertices[2])});
        }
    }
    return m;
}

// 0: closed and consistently wound; otherwise the number of edges used by more than two
// triangles (non-manifold, < 0) or by one (open, > 0).
std::pair<long, long> edgeCheck(const RenderMesh& m) {
    std::map<std::pair<int, int>, int> directed;
    std::map<std::pair<int, int>, int> undirected;
    for (const auto& t : m.triangles) {
        for (int k = 0; k < 3; ++k) {
            const int a = t[static_cast<std::size_t>(k)],
                      b = t[static_cast<std::size_t>((k + 1) % 3)];
            ++directed[{a, b}];
            ++undirected[{std::min(a, b), std::max(a, b)}];
        }
    }
    long nonManifold = 0, open = 0;
    for (const auto& [e, n] : undirected) {
        if (n > 2) ++nonManifold;
        if (n == 1) ++open;
    }
    for (const auto& [e, n] : directed) {
        if (n > 1) ++open;  // two triangles wound the same way along this edge: inconsistent
    }
    return {nonManifold, open};
}

}  // namespace

PartAsset importMesh(const std::string& path, double unit, MeshImportInfo* info) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) fail(path, "no such mesh file");
    if (!(unit > 0.0)) fail(path, "the unit must be positive");
    const std::string ext = lower(std::filesystem::path(path).extension().string());
    MeshImportInfo meta;
    RenderMesh mesh;
    bool cloud = false;
    if (ext == ".stl") {
        meta.format = "stl";
        mesh = readStl(path);
    } else if (ext == ".obj") {
        meta.format = "obj";
        pcl::PolygonMesh pm;
        if (pcl::io::loadOBJFile(path, pm) != 0) fail(path, "cannot read this OBJ file");
        mesh = fromPolygonMesh(pm);
    } else if (ext == ".ply") {
        pcl::PolygonMesh pm;
        if (pcl::io::loadPLYFile(path, pm) != 0) fail(path, "cannot read this PLY file");
        if (!pm.polygons.empty()) {
            meta.format = "ply mesh";
            mesh = fromPolygonMesh(pm);
        } else {
            meta.format = "ply cloud";
            pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
            pcl::fromPCLPointCloud2(pm.cloud, *c);
            meta.inputPoints = c->size();
            mesh = fromCloud(c, path);
            cloud = true;
        }
    } else if (ext == ".pcd") {
        meta.format = "pcd cloud";
        pcl::PointCloud<pcl::PointXYZ>::Ptr c(new pcl::PointCloud<pcl::PointXYZ>);
        if (pcl::io::loadPCDFile<pcl::PointXYZ>(path, *c) != 0)
            fail(path, "cannot read this PCD file");
        meta.inputPoints = c->size();
        mesh = fromCloud(c, path);
        cloud = true;
    } else if (isCadFile(path)) {
        // a STEP or IGES file: its solids placed as assembled, one part; in the file's declared
        // unit (already metres here) unless `unit` says otherwise
        CadImportOptions options;
        if (unit != 1.0) options.unit = unit;
        const CadAssembly assembly = importCad(path, options);
        meta.format = assembly.format;
        for (const CadPart& p : assembly.parts)
            mesh.append(*p.mesh, p.pose.toTransform());
        unit = 1.0;
    } else {
        fail(path, "unknown mesh format '" + ext +
                       "' (STL, OBJ and PLY meshes, PCD and PLY clouds, STEP and IGES)");
    }
    if (!cloud) {
        meta.inputPoints = mesh.vertices.size();
        meta.inputTriangles = mesh.triangles.size();
        if (mesh.triangles.empty()) fail(path, "the mesh has no triangles");
    }
    for (Vec3& v : mesh.vertices) {
        if (!allFinite(v)) fail(path, "the mesh has a vertex that is not a finite number");
        v *= unit;
    }
    // parts of 1 mm to 20 m: outside that the unit is almost surely wrong
    const Eigen::AlignedBox3d b = mesh.bounds();
    const double extent = b.sizes().maxCoeff();
    if (!(extent >= 0.001) || extent > 20.0) {
        std::ostringstream s;
        s << "absurd size: " << extent << " m across after the unit (" << unit
          << " m per file unit); is the unit right? (\"unit\": \"mm\" for CAD in millimetres)";
        fail(path, s.str());
    }
    if (!cloud) {
        const auto [nonManifold, open] = edgeCheck(mesh);
        if (nonManifold > 0) {
            fail(path, "the mesh is not manifold: " + std::to_string(nonManifold) +
                           " edges are shared by more than two triangles");
        }
        meta.closed = open == 0;
    }
    const Vec3 c = b.center();
    meta.centre = c;
    for (Vec3& v : mesh.vertices)
        v -= c;
    PartAsset model;
    try {
        model.collision = std::make_shared<const PartShape>(
            PartShape{ConvexHullShape::fromPoints(mesh.vertices)});
    } catch (const std::invalid_argument&) {
        fail(path, "the part is flat: its points span no volume");
    }
    if (meta.closed && std::abs(mesh.volume()) > 0.0) {
        if (mesh.volume() < 0.0) {
            for (auto& t : mesh.triangles)
                std::swap(t[1], t[2]);
        }
        model.volume = mesh.volume();
    } else {
        model.volume = model.collision->volume();  // open meshes and clouds: their hull
    }
    // a closed mesh much emptier than its hull (a handle, a bowl, a clamp) collides as convex
    // pieces that follow it
    if (meta.closed)
        model.collision = collisionShapeOf(mesh, model.collision, {}, &meta.convexPieces);
    model.mesh = std::move(mesh);
    if (info) *info = meta;
    return model;
}

}  // namespace handson
