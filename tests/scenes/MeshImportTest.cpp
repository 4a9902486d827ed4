// CAD import: STL, OBJ and PLY meshes and PCD/PLY point clouds that the test writes, in mm or m.

#include <handson/scenes/MeshImport.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>

#include "../support/TempDir.h"

namespace handson {
namespace {

// A 40 x 20 x 10 box (file units) with one corner at the origin, wound outward.
struct BoxData {
    std::vector<Vec3> v;
    std::vector<std::array<int, 3>> t;
    BoxData() {
        for (int i = 0; i < 8; ++i)
            v.emplace_back((i & 1) ? 40 : 0, (i & 2) ? 20 : 0, (i & 4) ? 10 : 0);
        t = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
             {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    }
};

void writeBinaryStl(const std::filesystem::path& p, const BoxData& b) {
    std::ofstream out(p, std::ios::binary);
    char header[80] = "binary stl written by the HandsOn tests";
    out.write(header, 80);
    const std::uint32_t n = static_cast<std::uint32_t>(b.t.size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& tri : b.t) {
        float normal[3] = {0, 0, 0};
        out.write(reinterpret_cast<const char*>(normal), 12);
        for (int k : tri) {
            const float xyz[3] = {static_cast<float>(b.v[static_cast<std::size_t>(k)].x()),
                                  static_cast<float>(b.v[static_cast<std::size_t>(k)].y()),
                                  static_cast<float>(b.v[static_cast<std::size_t>(k)].z())};
            out.write(reinterpret_cast<const char*>(xyz), 12);
        }
        const std::uint16_t attr = 0;
        out.write(reinterpret_cast<const char*>(&attr), 2);
    }
}

void writeAsciiStl(const std::filesystem::path& p, const BoxData& b) {
    std::ofstream out(p);
    out << "solid box\n";
    for (const auto& tri : b.t) {
        out << " facet normal 0 0 0\n  outer loop\n";
        for (int k : tri) {
            const Vec3& v = b.v[static_cast<std::size_t>(k)];
            out << "   vertex " << v.x() << " " << v.y() << " " << v.z() << "\n";
        }
        out << "  endloop\n endfacet\n";
    }
    out << "endsolid box\n";
}

void writeObj(const std::filesystem::path& p, const BoxData& b) {
    std::ofstream out(p);
    out << "# box\n";
    for (const Vec3& v : b.v)
        out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
    for (const auto& t : b.t)
        out << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
}

void writePly(const std::filesystem::path& p, const BoxData& b, bool faces) {
    std::ofstream out(p);
    out << "ply\nformat ascii 1.0\nelement vertex " << b.v.size()
        << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (faces) out << "element face " << b.t.size() << "\nproperty list uchar int vertex_indices\n";
    out << "end_header\n";
    for (const Vec3& v : b.v)
        out << v.x() << " " << v.y() << " " << v.z() << "\n";
    if (faces) {
        for (const auto& t : b.t)
            out << "3 " << t[0] << " " << t[1] << " " << t[2] << "\n";
    }
}

TEST(MeshImport, StlObjAndPlyMeshesGiveTheRightBoundsVolumeAndMass) {
    test::TempDir dir;
    const BoxData box;
    writeBinaryStl(dir.path() / "box.stl", box);
    writeAsciiStl(dir.path() / "ascii.stl", box);
    writeObj(dir.path() / "box.obj", box);
    writePly(dir.path() / "box.ply", box, true);
    for (const char* name : {"box.stl", "ascii.stl", "box.obj", "box.ply"}) {
        SCOPED_TRACE(name);
        MeshImportInfo info;
        const PartAsset m = importMesh((dir.path() / name).string(), 0.001, &info);  // mm
        EXPECT_TRUE(info.closed);
        EXPECT_EQ(info.inputTriangles, 12u);
        EXPECT_TRUE(m.mesh.bounds().sizes().isApprox(Vec3(0.04, 0.02, 0.01), 1e-6));
        EXPECT_LT(m.mesh.bounds().center().norm(), 1e-9) << "centred";
        EXPECT_NEAR(m.volume, 0.04 * 0.02 * 0.01, 1e-12);
        EXPECT_NEAR(m.volume * 2700.0, 0.0216, 1e-6) << "an aluminium block's mass";
        EXPECT_NEAR(m.collision->volume(), m.volume, 1e-9);
    }
    // the same file in metres would be 40 m across: refused
    try {
        importMesh((dir.path() / "box.stl").string(), 1.0);
        ADD_FAILURE() << "a 40 m part was accepted";
    } catch (const SceneError& e) {
        EXPECT_NE(std::string(e.what()).find("absurd size: 40 m across"), std::string::npos)
            << e.what();
    }
}

TEST(MeshImport, PointCloudsAreDownsampledAndGetADisplayMesh) {
    test::TempDir dir;
    // a sphere of radius 30 mm, 20,000 points on its surface
    std::ofstream pcd(dir.path() / "ball.pcd");
    const int n = 20000;
    pcd << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH "
        << n << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << n << "\nDATA ascii\n";
    for (int i = 0; i < n; ++i) {
        const double z = 1.0 - 2.0 * (i + 0.5) / n, r = std::sqrt(1 - z * z);
        const double a = i * 2.399963229728653;  // golden angle
        pcd << 30 * r * std::cos(a) << " " << 30 * r * std::sin(a) << " " << 30 * z << "\n";
    }
    pcd.close();
    MeshImportInfo info;
    const PartAsset m = importMesh((dir.path() / "ball.pcd").string(), 0.001, &info);
    EXPECT_EQ(info.inputPoints, 20000u);
    EXPECT_LT(m.mesh.vertices.size(), 10000u) << "downsampled";
    EXPECT_GT(m.mesh.triangles.size(), 100u) << "a display mesh";
    EXPECT_NEAR(m.mesh.bounds().sizes().x(), 0.06, 0.003);
    const double sphere = 4.0 / 3.0 * 3.14159265358979 * 0.03 * 0.03 * 0.03;
    EXPECT_NEAR(m.volume, sphere, 0.06 * sphere) << "the hull of a sphere's points";
    // a PLY file without faces is a cloud too
    const BoxData box;
    writePly(dir.path() / "corners.ply", box, false);
    EXPECT_EQ(
        importMesh((dir.path() / "corners.ply").string(), 0.001, &info).mesh.bounds().sizes().x() >
            0.0,
        true);
    EXPECT_EQ(info.format, "ply cloud");
}

TEST(MeshImport, BadFilesAreClearMessages) {
    test::TempDir dir;
    auto errorOf = [](const std::filesystem::path& p, double unit = 0.001) {
        try {
            importMesh(p.string(), unit);
        } catch (const SceneError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_EQ(errorOf(dir.path() / "none.stl"),
              (dir.path() / "none.stl").string() + ": no such mesh file");
    const auto empty = dir.file("empty.stl", {"solid nothing", "endsolid nothing"});
    EXPECT_EQ(errorOf(empty), empty.string() + ": the mesh has no triangles");
    const auto junk = dir.file("junk.stl", {"this is not an stl"});
    EXPECT_NE(errorOf(junk).find("not an STL file"), std::string::npos);
    // a STEP file is read through the CAD import (CadImport.h): this one ends after its head
    const auto step = dir.file("part.step", {"ISO-10303-21;"});
    EXPECT_NE(errorOf(step).find("part.step: truncated"), std::string::npos) << errorOf(step);
    const auto other = dir.file("part.3dm", {"solid"});
    EXPECT_NE(errorOf(other).find("unknown mesh format '.3dm'"), std::string::npos);
    // three triangles on one edge
    const auto fin = dir.file("fin.obj", {"v 0 0 0", "v 10 0 0", "v 0 10 0", "v 0 -10 0",
                                          "v 0 0 10", "f 1 2 3", "f 2 1 4", "f 1 2 5"});
    EXPECT_NE(errorOf(fin).find("not manifold: 1 edges are shared by more than two triangles"),
              std::string::npos)
        << errorOf(fin);
    const BoxData box;
    writeBinaryStl(dir.path() / "tiny.stl", box);
    EXPECT_NE(errorOf(dir.path() / "tiny.stl", 1e-6).find("absurd size"), std::string::npos);
}

}  // namespace
}  // namespace handson
