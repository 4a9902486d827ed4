// STEP and IGES import through OpenCASCADE (scenes CadImport.h, CadScene.h), on the real CAD files
// in ../shared/cad (CAx-IF AS1 and DM1, an M6 screw with a modelled thread, OCCT's screw and
// bearing; never copied into the repository), and on broken files the tests make from them.

#include <handson/core/Simulation.h>
#include <handson/scenes/CadImport.h>
#include <handson/scenes/CadScene.h>
#include <handson/scenes/Json.h>
#include <handson/scenes/MeshImport.h>
#include <handson/scenes/Scene.h>
#include <handson/scenes/SceneInstance.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "../support/TempDir.h"

namespace handson {
namespace {

namespace fs = std::filesystem;

fs::path cadDir() {
    if (const char* env = std::getenv("HANDSON_CAD")) return env;
    return HANDSON_CAD_DIR;
}

// the file, or the test fails saying where it looked
bool have(const std::string& name) {
    if (fs::is_regular_file(cadDir() / name)) return true;
    ADD_FAILURE() << (cadDir() / name)
                  << " does not exist: the tests need ../shared/cad beside "
                     "the checkout, or HANDSON_CAD pointing at it";
    return false;
}

std::string cad(const std::string& name) {
    return (cadDir() / name).string();
}

std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// every edge of the mesh is shared by exactly two triangles, once each way: a closed solid
bool closed(const RenderMesh& m) {
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : m.triangles) {
        for (int k = 0; k < 3; ++k)
            ++edges[{t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]}];
    }
    for (const auto& [e, n] : edges) {
        if (n != 1) return false;
        const auto back = edges.find({e.second, e.first});
        if (back == edges.end() || back->second != 1) return false;
    }
    return true;
}

double totalVolume(const CadAssembly& a) {
    double v = 0.0;
    for (const CadPart& p : a.parts)
        v += p.volume;
    return v;
}

// The AS1 assembly (AP214): its 18 leaf instances, each a closed solid with the name of its
// product, placed apart; its instances of one product share one mesh
TEST(CadImport, TheAs1AssemblyHasEveryInstancePlacedAndNamed) {
    if (!have("as1-oc-214.stp")) return;
    const CadAssembly a = importCad(cad("as1-oc-214.stp"));
    EXPECT_EQ(a.format, "step");
    EXPECT_NE(a.schema.find("AUTOMOTIVE_DESIGN"), std::string::npos) << a.schema;
    EXPECT_EQ(a.fileUnit, "mm");
    EXPECT_DOUBLE_EQ(a.unit, 0.001);
    EXPECT_EQ(a.parts.size(), 18u);
    std::map<std::string, int> byProduct;
    std::set<const RenderMesh*> meshes;
    for (const CadPart& p : a.parts) {
        ++byProduct[p.product];
        meshes.insert(p.mesh.get());
        EXPECT_TRUE(closed(*p.mesh)) << p.path;
        EXPECT_GT(p.volume, 0.0) << p.path;
        // the exact volume and the mesh's agree within the tessellation's tolerance
        EXPECT_NEAR(p.mesh->volume(), p.volume, 0.03 * p.volume) << p.path;
        EXPECT_EQ(p.path.rfind("as1/", 0), 0u) << p.path;
    }
    for (const char* product : {"plate", "l-bracket", "bolt", "nut", "rod"})
        EXPECT_GT(byProduct[product], 0) << product;
    EXPECT_EQ(byProduct["plate"], 1);
    EXPECT_EQ(byProduct["l-bracket"], 2);
    EXPECT_EQ(meshes.size(), a.products);  // one mesh per distinct solid
    EXPECT_LT(meshes.size(), a.parts.size());
    // the two brackets stand apart, not on top of each other
    std::vector<Vec3> brackets;
    for (const CadPart& p : a.parts) {
        if (p.product == "l-bracket") brackets.push_back(p.pose.position);
    }
    ASSERT_EQ(brackets.size(), 2u);
    EXPECT_GT((brackets[0] - brackets[1]).norm(), 0.02);
}

// The same assembly exported by another system (AP203): the same parts, the same material
TEST(CadImport, AnotherSystemsExportOfTheSameAssemblyReadsTheSame) {
    if (!have("as1-oc-214.stp") || !have("as1-tu-203.stp")) return;
    const CadAssembly a = importCad(cad("as1-oc-214.stp"));
    const CadAssembly b = importCad(cad("as1-tu-203.stp"));
    EXPECT_NE(b.schema.find("CONFIG"), std::string::npos) << b.schema;  // AP203
    EXPECT_EQ(b.parts.size(), a.parts.size());
    EXPECT_NEAR(totalVolume(b), totalVolume(a), 0.01 * totalVolume(a));
    Eigen::AlignedBox3d boxA, boxB;
    for (const CadPart& p : a.parts)
        boxA.extend(p.pose.rotation * p.mesh->bounds().center() + p.pose.position);
    for (const CadPart& p : b.parts)
        boxB.extend(p.pose.rotation * p.mesh->bounds().center() + p.pose.position);
    EXPECT_NEAR((boxA.max() - boxA.min()).norm(), (boxB.max() - boxB.min()).norm(), 0.002);
}

// One solid with a modelled thread, a screw, an IGES bearing: each a part of plausible size
TEST(CadImport, SingleSolidsAndIgesRead) {
    if (!have("M6-1x12-countersunk-screw.step") || !have("occt-bearing.iges") ||
        !have("dm1-oc-214.stp"))
        return;
    const CadAssembly screw = importCad(cad("M6-1x12-countersunk-screw.step"));
    ASSERT_EQ(screw.parts.size(), 1u);
    const Vec3 size = screw.parts[0].mesh->bounds().sizes();
    // 12 mm long, 6 mm thread, a 12 mm countersunk head
    EXPECT_NEAR(size.maxCoeff(), 0.012, 0.002);
    EXPECT_GT(size.minCoeff(), 0.005);
    EXPECT_GT(screw.parts[0].volume, 0.2e-6);
    EXPECT_LT(screw.parts[0].volume, 0.6e-6);
    const CadAssembly bearing = importCad(cad("occt-bearing.iges"));
    EXPECT_EQ(bearing.format, "iges");
    EXPECT_GE(bearing.parts.size(), 1u);
    for (const CadPart& p : bearing.parts)
        EXPECT_GT(p.mesh->triangles.size(), 20u) << p.name;
    const CadAssembly dm1 = importCad(cad("dm1-oc-214.stp"));
    EXPECT_GE(dm1.parts.size(), 3u);
    for (const CadPart& p : dm1.parts)
        std::printf("dm1: %s (%s) %.2f cm3\n", p.path.c_str(), p.product.c_str(), p.volume * 1e6);
}

// A coarser tolerance gives fewer triangles; an override of the unit scales what is read
TEST(CadImport, TheTolerancesAndTheUnitOverrideApply) {
    if (!have("occt-screw.step")) return;
    CadImportOptions fine, coarse, inch;
    fine.chordalTolerance = 0.00005;
    coarse.chordalTolerance = 0.002;
    coarse.angularToleranceDeg = 40.0;
    inch.unit = 0.0254;
    const CadAssembly f = importCad(cad("occt-screw.step"), fine);
    const CadAssembly c = importCad(cad("occt-screw.step"), coarse);
    const CadAssembly i = importCad(cad("occt-screw.step"), inch);
    const CadAssembly d = importCad(cad("occt-screw.step"));
    ASSERT_EQ(f.parts.size(), c.parts.size());
    EXPECT_GT(f.parts[0].mesh->triangles.size(), 2 * c.parts[0].mesh->triangles.size());
    EXPECT_NEAR(i.parts[0].mesh->bounds().sizes().norm(),
                25.4 * d.parts[0].mesh->bounds().sizes().norm(),
                1e-3 * i.parts[0].mesh->bounds().sizes().norm());  // (meshed anew at that size)
    EXPECT_NEAR(i.parts[0].volume, std::pow(25.4, 3) * d.parts[0].volume, 1e-6 * i.parts[0].volume);
    EXPECT_DOUBLE_EQ(i.unit, 0.0254);
}

// A STEP file as one part of the user's (a scene's "mesh" shape, the workstation's import): all
// its solids as assembled, in the file's unit, closed, its volume the solids' together
TEST(CadImport, AStepFileIsAPartWhereAMeshIs) {
    if (!have("dm1-oc-214.stp")) return;
    MeshImportInfo info;
    const PartAsset part = importMesh(cad("dm1-oc-214.stp"), 1.0, &info);
    EXPECT_EQ(info.format, "step");
    EXPECT_TRUE(info.closed);
    const CadAssembly a = importCad(cad("dm1-oc-214.stp"));
    EXPECT_NEAR(part.volume, totalVolume(a), 0.03 * totalVolume(a));
    EXPECT_GT(part.mesh.bounds().sizes().maxCoeff(), 0.05);  // a bracket, in metres
    EXPECT_LT(part.mesh.bounds().sizes().maxCoeff(), 0.3);
}

// What every input gets: the file named, what is wrong, nothing half read
TEST(CadImport, BrokenFilesAreRefusedNamingTheFileAndWhy) {
    if (!have("as1-oc-214.stp") || !have("occt-bearing.iges")) return;
    test::TempDir dir;
    const auto refused = [](const fs::path& p, const std::string& why,
                            const CadImportOptions& o = {}) {
        try {
            importCad(p.string(), o);
            ADD_FAILURE() << p << " was read";
        } catch (const SceneError& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find(p.filename().string()), std::string::npos) << m;
            EXPECT_NE(m.find(why), std::string::npos) << m;
        }
    };
    const std::string as1 = readAll(cad("as1-oc-214.stp"));
    const auto write = [&](const std::string& name, const std::string& text) {
        const fs::path p = dir.path() / name;
        std::ofstream(p, std::ios::binary) << text;
        return p;
    };
    refused(write("empty.step", ""), "empty");
    refused(write("half.stp", as1.substr(0, as1.size() / 2)), "truncated");
    std::string binary(4096, '\0');
    for (std::size_t k = 0; k < binary.size(); ++k)
        binary[k] = static_cast<char>((k * 131 + 7) % 256);
    refused(write("binary.stp", binary), "binary");
    refused(write("notes.step", "these are not the parts you are looking for\n"), "ISO-10303-21");
    const std::string iges = readAll(cad("occt-bearing.iges"));
    refused(write("cut.igs", iges.substr(0, iges.size() / 3)), "truncated");
    refused(dir.path() / "missing.step", "no such file");
    refused(write("part.stl", "solid x\nendsolid x\n"), "not a CAD file");
    // the limits a hostile file meets
    CadImportOptions few;
    few.maxInstances = 5;
    refused(cad("as1-oc-214.stp"), "instances", few);
    CadImportOptions small;
    small.maxFileBytes = 1000;
    refused(cad("as1-oc-214.stp"), "MB", small);
}

// The assembly as a scene: it reads back; the plate (the largest part) is the fixture where it
// is assembled, every other instance a movable part laid out in front, apart, with a snap target
// at its assembled pose; the task assembles them in an order that can be done (the disassembly
// by straight pulls, reversed): each bolt after its bracket and the nut under it, the rod after
// both brackets, the rod's nuts after the rod. Simulated alone for a second, nothing falls
// through the bench or slides away.
TEST(CadScene, TheAs1AssemblyIsATaskInAnOrderThatCanBeDone) {
    if (!have("as1-oc-214.stp")) return;
    test::TempDir dir;
    const CadAssembly a = importCad(cad("as1-oc-214.stp"));
    CadSceneOptions opts;
    opts.density = 2700.0;  // aluminium
    const CadSceneWritten w = writeCadScene(a, opts, (dir.path() / "as1").string());
    EXPECT_EQ(w.parts + w.fixtures, a.parts.size());
    EXPECT_EQ(w.fixtures, 1u);
    EXPECT_EQ(w.meshFiles, a.products);
    EXPECT_EQ(w.steps, w.parts);
    EXPECT_TRUE(w.notes.empty()) << w.notes.front();
    const SceneDescription scene = loadScene(w.sceneFile);
    ASSERT_EQ(scene.fixtures.size(), 1u);
    EXPECT_EQ(scene.fixtures[0].name.rfind("plate", 0), 0u) << scene.fixtures[0].name;
    ASSERT_EQ(scene.targets.size(), scene.parts.size());
    double mass = 0.0;
    for (const SceneObject& p : scene.parts) {
        ASSERT_TRUE(p.mass.has_value()) << p.id;
        mass += *p.mass;
        EXPECT_GT(p.pose.position.y(), 0.0) << p.id;  // on the bench, not in it
    }
    EXPECT_NEAR(mass, w.totalMass, 1e-6 * w.totalMass);
    // each target where the assembly puts its part relative to the plate, turned as it is
    const Quat up(Eigen::AngleAxisd(-0.5 * kPi, Vec3::UnitX()));
    const auto assembled = [&](const CadPart& c) {
        return Vec3(up * (c.pose.rotation * c.mesh->bounds().center() + c.pose.position));
    };
    const CadPart* plate = nullptr;
    for (const CadPart& c : a.parts) {
        if (c.product == "plate") plate = &c;
    }
    ASSERT_NE(plate, nullptr);
    for (std::size_t i = 0, k = 0; i < a.parts.size(); ++i) {
        const CadPart& c = a.parts[i];
        if (&c == plate) continue;
        ASSERT_LT(k, scene.targets.size());
        const Target& t = scene.targets[k++];
        EXPECT_TRUE(t.snap);
        ASSERT_TRUE(t.insertionAxis.has_value());
        EXPECT_LT(
            (t.pose.position - scene.fixtures[0].pose.position - (assembled(c) - assembled(*plate)))
                .norm(),
            1e-6)
            << t.id;
        EXPECT_LT(t.pose.rotation.angularDistance(up * c.pose.rotation), 1e-6) << t.id;
    }
    // the order
    ASSERT_EQ(scene.tasks.size(), 1u);
    const Task& task = scene.tasks[0];
    ASSERT_EQ(task.steps.size(), scene.parts.size());
    std::map<std::string, std::size_t> at;
    for (std::size_t k = 0; k < task.steps.size(); ++k)
        at[task.steps[k].part] = k;
    const auto productOf = [&](const std::string& id) {
        const SceneObject* o = scene.part(id);
        return o ? o->name.substr(0, o->name.find('_')) : std::string();
    };
    std::size_t lastBracket = 0, rod = 0;
    for (const TaskStep& s : task.steps) {
        for (const std::string& before : s.after)
            EXPECT_LT(at[before], at[s.part]) << s.part << " after " << before;
        const std::string product = productOf(s.part);
        if (product == "l-bracket") lastBracket = std::max(lastBracket, at[s.part]);
        if (product == "rod") rod = at[s.part];
        if (product == "bolt") {
            int brackets = 0;
            for (const std::string& before : s.after)
                brackets += productOf(before) == "l-bracket" ? 1 : 0;
            EXPECT_EQ(brackets, 1) << s.part << " goes through one bracket";
        }
    }
    EXPECT_GT(rod, lastBracket);
    for (const TaskStep& s : task.steps) {
        if (productOf(s.part) == "nut" && s.after.size() == 2 &&
            (productOf(s.after[0]) == "rod" || productOf(s.after[1]) == "rod")) {
            EXPECT_GT(at[s.part], rod) << s.part;
        }
    }
    // laid out apart
    SceneInstance instance(scene, HandSettings{});
    std::map<std::string, Vec3> start;
    for (const SceneObject& p : scene.parts)
        start[p.id] = instance.simulation().physics().pose(instance.part(p.id).simId).position;
    for (int k = 1; k <= 90; ++k) {
        HandFrame f;
        f.timestamp = k / 90.0;
        instance.simulation().push(f);
    }
    for (const SceneObject& p : scene.parts) {
        const Vec3 now = instance.simulation().physics().pose(instance.part(p.id).simId).position;
        EXPECT_GT(now.y(), -0.001) << p.id;
        EXPECT_LT((now - start[p.id]).norm(), 0.03) << p.id;
    }
}

// Nothing is written where the import cannot be made, and a folder in use is not overwritten
TEST(CadScene, AFolderInUseIsNotOverwritten) {
    if (!have("dm1-oc-214.stp")) return;
    test::TempDir dir;
    const CadAssembly a = importCad(cad("dm1-oc-214.stp"));
    const fs::path used = dir.path() / "used";
    fs::create_directories(used);
    std::ofstream(used / "keep.txt") << "mine";
    EXPECT_THROW(writeCadScene(a, {}, used.string()), SceneError);
    EXPECT_EQ(readAll((used / "keep.txt").string()), "mine");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace handson
