// The procedural part library: every shape builds a closed mesh, a collision shape for Bullet
// and surface samples; volumes agree with the formulas.

#include <handson/scenes/PartLibrary.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>

namespace handson {
namespace {

constexpr double kPi = 3.14159265358979323846;

PartGeometry shape(const std::string& type, std::map<std::string, double> params = {}) {
    PartGeometry g;
    g.type = type;
    g.params = std::move(params);
    return g;
}

// Every edge of a closed mesh is shared by exactly two triangles, once in each direction.
bool closed(const RenderMesh& m) {
    std::map<std::pair<int, int>, int> edges;
    for (const auto& t : m.triangles) {
        for (int k = 0; k < 3; ++k)
            ++edges[{t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)]}];
    }
    for (const auto& [e, n] : edges) {
        const auto back = edges.find({e.second, e.first});
        if (back == edges.end() || back->second != n) return false;
    }
    return true;
}

TEST(PartLibrary, EveryShapeBuildsAClosedMeshACollisionShapeAndSamples) {
    ASSERT_GE(partLibrary().size(), 20u);
    for (const ShapeType& type : partLibrary()) {
        SCOPED_TRACE(type.name);
        const PartAsset m = buildLibraryPart(shape(type.name));
        ASSERT_FALSE(m.mesh.triangles.empty());
        EXPECT_TRUE(closed(m.mesh)) << "the render mesh is closed";
        EXPECT_GT(m.volume, 0.0);
        ASSERT_TRUE(m.collision);
        // the part's frame is the centre of its bounds
        EXPECT_LT(m.mesh.bounds().center().norm(), 1e-9);
        // the collision shape covers the mesh: bounds agree within a few millimetres
        const auto cb = m.collision->bounds();
        const auto mb = m.mesh.bounds();
        EXPECT_LT((cb.min() - mb.min()).cwiseAbs().maxCoeff(), 0.01);
        EXPECT_LT((cb.max() - mb.max()).cwiseAbs().maxCoeff(), 0.01);
        // and its volume is the mesh's within the convex approximations' slack
        EXPECT_GT(m.collision->volume(), 0.75 * m.volume);
        EXPECT_LT(m.collision->volume(), 2.5 * m.volume);
        const SurfaceSamples s = sampleSurface(*m.collision, 0.004);
        EXPECT_GT(s.size(), 10u);
        for (std::size_t i = 0; i < s.size(); i += 97) {
            EXPECT_NEAR(s.normals[i].norm(), 1.0, 1e-9);
        }
        EXPECT_FALSE(type.description.empty());
        // every parameter has a size, but an optional one (0: none of it, a lug plate's
        // tapped bore)
        for (const ShapeParam& p : type.params)
            EXPECT_TRUE(p.defaultValue > 0.0 ||
                        (type.name == "lug_plate" && p.name.rfind("tapped_", 0) == 0))
                << p.name;
    }
}

// A lug plate's tapped bores: at the foot of each hole a ring as deep as asked, its opening
// the tapped radius; a bore given without its depth, or wider than the hole, is refused.
TEST(PartLibrary, ALugPlatesTappedBoresNarrowTheFootOfEachHole) {
    const PartAsset plain = buildLibraryPart(shape("lug_plate", {{"hole_radius", 0.0078}}));
    const PartAsset tapped = buildLibraryPart(
        shape("lug_plate",
              {{"hole_radius", 0.0078}, {"tapped_depth", 0.0045}, {"tapped_radius", 0.0042}}));
    // two holes, each a 15.6 mm square narrowed to 8.4 mm over 4.5 mm
    const double ring = 2.0 * (0.0156 * 0.0156 - 0.0084 * 0.0084) * 0.0045;
    EXPECT_NEAR(tapped.volume - plain.volume, ring, 1e-9);
    EXPECT_NEAR(tapped.collision->volume() - plain.collision->volume(), ring, 1e-9);
    EXPECT_THROW(buildLibraryPart(shape("lug_plate", {{"tapped_radius", 0.0042}})),
                 std::invalid_argument);
    EXPECT_THROW(
        buildLibraryPart(shape("lug_plate", {{"tapped_depth", 0.004}, {"tapped_radius", 0.006}})),
        std::invalid_argument);
}

TEST(PartLibrary, VolumesAgreeWithTheFormulas) {
    struct Case {
        PartGeometry g;
        double volume;
        double tolerance;  // relative: polygons approximate circles
    };
    const double r = 0.03, h = 0.08;
    const std::vector<Case> cases = {
        {shape("box", {{"width", 0.1}, {"height", 0.05}, {"depth", 0.02}}), 1e-4, 1e-9},
        {shape("sphere", {{"radius", r}}), 4.0 / 3 * kPi * r * r * r, 0.015},
        {shape("cylinder", {{"radius", r}, {"height", h}}), kPi * r * r * h, 0.005},
        {shape("cone", {{"radius", r}, {"height", h}}), kPi * r * r * h / 3, 0.005},
        {shape("tube", {{"outer_radius", 0.02}, {"inner_radius", 0.015}, {"height", 0.1}}),
         kPi * (0.02 * 0.02 - 0.015 * 0.015) * 0.1, 0.005},
        {shape("torus", {{"major_radius", 0.04}, {"minor_radius", 0.01}}),
         2 * kPi * kPi * 0.04 * 0.01 * 0.01, 0.03},
        {shape("washer"), kPi * (0.008 * 0.008 - 0.0043 * 0.0043) * 0.0016, 0.005},
        {shape("hex_nut"),
         (3 * std::sqrt(3.0) / 2 * std::pow(0.013 / std::sqrt(3.0), 2) - kPi * 0.004 * 0.004) *
             0.0065,
         0.005},
        {shape("capsule", {{"radius", 0.015}, {"length", 0.08}}),
         kPi * 0.015 * 0.015 * (0.08 - 0.03) + 4.0 / 3 * kPi * std::pow(0.015, 3), 0.01},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.g.type);
        const PartAsset m = buildLibraryPart(c.g);
        EXPECT_NEAR(m.volume, c.volume, c.tolerance * c.volume + 1e-15);
    }
}

TEST(PartLibrary, SizesAreRealWorldAndParametersApply) {
    const PartAsset bolt = buildLibraryPart(shape("hex_bolt"));  // M8 x 40
    const auto b = bolt.mesh.bounds();
    EXPECT_NEAR(b.sizes().y(), 0.04 + 0.0053, 1e-9);
    EXPECT_NEAR(b.sizes().x(), 0.013 / std::sqrt(3.0) * 2 * std::cos(kPi / 6) * 1.0, 0.002);
    const PartAsset gear = buildLibraryPart(shape("gear", {{"teeth", 30}, {"module", 0.003}}));
    EXPECT_NEAR(gear.mesh.bounds().sizes().x(), 2 * (0.003 * 15 + 0.003), 0.001);
    const PartAsset wheel = buildLibraryPart(shape("wheel"));
    EXPECT_NEAR(wheel.mesh.bounds().sizes().x(), 0.6, 1e-6);
    EXPECT_NEAR(wheel.mesh.bounds().sizes().y(), 0.22, 1e-6);
}

// A wheel goes over its hub's spigot: its bore is empty, its tyre and rim are solid, and its
// samples lie on the bore's wall as well as on the tread.
TEST(PartLibrary, AWheelHasACentreBoreThroughIt) {
    const PartAsset wheel = buildLibraryPart(
        shape("wheel",
              {{"radius", 0.14}, {"rim_radius", 0.09}, {"width", 0.08}, {"bore_radius", 0.017}}));
    const PartShape& c = *wheel.collision;
    EXPECT_GT(c.signedDistance(Vec3(0, 0, 0)), 0.015);        // the axis: in the bore
    EXPECT_GT(c.signedDistance(Vec3(0.014, 0.0, 0.0)), 0.0);  // a 14 mm spigot clears it
    // (halfway across a sector: on the cuts between the 16 sectors the distance is 0)
    const Vec3 across(std::cos(kPi / 16), 0.0, std::sin(kPi / 16));
    EXPECT_LT(c.signedDistance(0.05 * across), 0.0);     // the dished centre
    EXPECT_LT(c.signedDistance(0.12 * across), -0.005);  // the tyre
    const SurfaceSamples s = sampleSurface(c, 0.004);
    int onBore = 0;
    for (const Vec3& q : s.points)
        onBore += std::abs(std::hypot(q.x(), q.z()) - 0.017) < 0.001;
    EXPECT_GT(onBore, 20);
    // and a bore as wide as the rim is refused, naming it
    const auto e = checkGeometry(shape(
        "wheel", {{"radius", 0.14}, {"rim_radius", 0.09}, {"width", 0.08}, {"bore_radius", 0.1}}));
    ASSERT_TRUE(e);
    EXPECT_EQ(e->first, "bore_radius");
}

// A brake disc's hat stands on its plate with a step, as a hub bell does: a pinch on the hat's
// outer wall meets that wall. (One hull per sector of both filled the step with a cone from
// the hat's top edge to the plate's rim, and the pinch met the slope.)
TEST(PartLibrary, ABrakeDiscsHatStandsOnItsPlateWithAStep) {
    const PartAsset disc = buildLibraryPart(shape("brake_disc", {{"radius", 0.08},
                                                                 {"thickness", 0.012},
                                                                 {"hub_radius", 0.04},
                                                                 {"bore_radius", 0.02},
                                                                 {"hat_height", 0.03}}));
    const PartShape& c = *disc.collision;
    // the part's frame is its bounds' centre: the plate from y = -0.015 to -0.003, the hat's
    // top at 0.015; halfway across a sector (on the cuts between sectors the distance is 0)
    const Vec3 across(std::cos(kPi / 16), 0.0, std::sin(kPi / 16));
    const Vec3 beside = 0.046 * across + Vec3(0, 0.006, 0);  // 6 mm off the hat's wall
    EXPECT_NEAR(c.signedDistance(beside), 0.006, 0.0015);
    EXPECT_LT(c.signedDistance(0.06 * across + Vec3(0, -0.009, 0)), -0.002);  // the plate
    EXPECT_LT(c.signedDistance(0.03 * across + Vec3(0, 0.013, 0)), -0.001);   // the hat's top
    EXPECT_GT(c.signedDistance(Vec3(0, 0.0, 0)), 0.015);                      // the bore
}

TEST(PartLibrary, RefusesImpossibleDimensions) {
    EXPECT_TRUE(checkGeometry(
        shape("tube", {{"outer_radius", 0.01}, {"inner_radius", 0.02}, {"height", 1}})));
    EXPECT_THROW(buildLibraryPart(shape("tube", {{"outer_radius", 0.01}, {"inner_radius", 0.02}})),
                 std::invalid_argument);
    EXPECT_THROW(buildLibraryPart(shape("box", {{"width", -1.0}})), std::invalid_argument);
    EXPECT_THROW(buildLibraryPart(shape("dodecahedron")), std::invalid_argument);
}

}  // namespace
}  // namespace handson
