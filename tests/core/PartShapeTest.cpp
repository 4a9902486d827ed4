#include <handson/core/PartShape.h>

#include <gtest/gtest.h>

#include <cmath>

namespace handson {
namespace {

std::vector<std::pair<std::string, PartShape>> shapes() {
    std::vector<Vec3> cube;
    for (int i = 0; i < 8; ++i) {
        cube.emplace_back(i & 1 ? 0.02 : -0.02, i & 2 ? 0.03 : -0.03, i & 4 ? 0.01 : -0.01);
    }
    cube.emplace_back(0.0, 0.0, 0.0);  // interior points do not matter
    auto arm = std::make_shared<PartShape>(PartShape{BoxShape{Vec3(0.04, 0.005, 0.01)}});
    auto leg = std::make_shared<PartShape>(PartShape{BoxShape{Vec3(0.005, 0.03, 0.01)}});
    Pose armPose, legPose;
    armPose.position = Vec3(0.035, -0.025, 0.0);
    legPose.position = Vec3(0.0, 0.0, 0.0);
    return {{"box", PartShape{BoxShape{Vec3(0.025, 0.025, 0.025)}}},
            {"sphere", PartShape{SphereShape{0.02}}},
            {"cylinder", PartShape{CylinderShape{0.015, 0.04}}},
            {"capsule", PartShape{CapsuleShape{0.004, 0.016}}},
            {"hull", PartShape{ConvexHullShape::fromPoints(cube)}},
            {"bracket", PartShape{CompoundShape{{{armPose, arm}, {legPose, leg}}}}}};
}

TEST(PartShape, SamplesLieOnTheSurfaceWithOutwardNormals) {
    for (const auto& [name, shape] : shapes()) {
        SCOPED_TRACE(name);
        const SurfaceSamples s = sampleSurface(shape, 0.002);
        ASSERT_GT(s.size(), 50u);
        ASSERT_EQ(s.points.size(), s.normals.size());
        for (std::size_t i = 0; i < s.size(); ++i) {
            ASSERT_LT(std::abs(shape.signedDistance(s.points[i])), 1e-9) << "sample " << i;
            ASSERT_NEAR(s.normals[i].norm(), 1.0, 1e-12);
            EXPECT_GT(shape.signedDistance(s.points[i] + 1e-4 * s.normals[i]), 0.0)
                << "sample " << i;
            EXPECT_LT(shape.signedDistance(s.points[i] - 1e-4 * s.normals[i]), 0.0)
                << "sample " << i;
        }
    }
}

TEST(PartShape, SampleDensityFollowsTheSpacing) {
    const PartShape box{BoxShape{Vec3(0.025, 0.025, 0.025)}};
    const double area = 6.0 * 0.05 * 0.05;
    for (double spacing : {0.001, 0.002, 0.004}) {
        const SurfaceSamples s = sampleSurface(box, spacing);
        EXPECT_NEAR(static_cast<double>(s.size()), area / (spacing * spacing),
                    0.15 * area / (spacing * spacing));
    }
    const PartShape sphere{SphereShape{0.02}};
    const SurfaceSamples s = sampleSurface(sphere, 0.002);
    EXPECT_NEAR(static_cast<double>(s.size()), 4 * kPi * 0.02 * 0.02 / 4e-6, 5.0);
    EXPECT_THROW(sampleSurface(box, 0.0), std::invalid_argument);
    EXPECT_THROW(sampleSurface(box, 1e-6), std::invalid_argument);
}

TEST(PartShape, VolumesAndBounds) {
    EXPECT_NEAR(PartShape{BoxShape{Vec3(0.01, 0.02, 0.03)}}.volume(), 48e-6, 1e-15);
    EXPECT_NEAR(PartShape{SphereShape{0.02}}.volume(), 4.0 / 3.0 * kPi * 8e-6, 1e-15);
    EXPECT_NEAR((PartShape{CylinderShape{0.01, 0.02}}.volume()), kPi * 1e-4 * 0.04, 1e-15);
    const auto all = shapes();
    EXPECT_NEAR(all[4].second.volume(), 0.04 * 0.06 * 0.02, 1e-12);  // the hull of a box
    const Eigen::AlignedBox3d b = all[5].second.bounds();            // the bracket
    EXPECT_NEAR(b.min().x(), -0.005, 1e-12);
    EXPECT_NEAR(b.max().x(), 0.075, 1e-12);
    EXPECT_NEAR(b.min().y(), -0.03, 1e-12);
    EXPECT_THROW(
        ConvexHullShape::fromPoints({Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3(1, 1, 0)}),
        std::invalid_argument);  // flat
}

TEST(PartShape, CompoundSamplesSkipWhereChildrenOverlap) {
    const auto bracket = shapes()[5].second;
    const SurfaceSamples s = sampleSurface(bracket, 0.001);
    for (std::size_t i = 0; i < s.size(); ++i) {
        // no sample deep inside the union
        ASSERT_GT(bracket.signedDistance(s.points[i]), -0.0003) << "sample " << i;
    }
}

// The faces two children of a compound share (the cuts between a ring's sectors) are inside
// the part, not on its surface: no sample lies on one. Two 10 mm cubes side by side sample as
// one 20 x 10 x 10 mm block (within the pattern's rounding), none on the plane x = 0 between
// them with a normal along x.
TEST(PartShape, ACompoundsCutsBetweenItsChildrenAreNotSampled) {
    auto cube = std::make_shared<PartShape>(PartShape{BoxShape{Vec3::Constant(0.005)}});
    Pose left, right;
    left.position = Vec3(-0.005, 0, 0);
    right.position = Vec3(0.005, 0, 0);
    const PartShape pair{CompoundShape{{{left, cube}, {right, cube}}}};
    const SurfaceSamples s = sampleSurface(pair, 0.001);
    const SurfaceSamples block =
        sampleSurface(PartShape{BoxShape{Vec3(0.01, 0.005, 0.005)}}, 0.001);
    int onTheCut = 0;
    for (std::size_t i = 0; i < s.size(); ++i) {
        if (std::abs(s.points[i].x()) < 1e-9 && std::abs(s.normals[i].x()) > 0.9) ++onTheCut;
    }
    EXPECT_EQ(onTheCut, 0);
    EXPECT_NEAR(static_cast<double>(s.size()), static_cast<double>(block.size()),
                0.15 * static_cast<double>(block.size()));
}

// The support function (the farthest a shape reaches along a direction) agrees with its
// samples: no sample lies beyond it, and some lie within a sample spacing of it, for every
// shape and a spread of directions; a turned child of a compound is measured in its own frame.
TEST(PartShape, TheSupportFunctionBoundsTheSurfaceTightly) {
    auto all = shapes();
    auto turned = std::make_shared<PartShape>(PartShape{BoxShape{Vec3(0.03, 0.004, 0.004)}});
    Pose at;
    at.position = Vec3(0.01, 0.02, 0);
    at.rotation = Quat(Eigen::AngleAxisd(0.7, Vec3::UnitZ()));
    all.emplace_back("turned", PartShape{CompoundShape{{{at, turned}}}});
    for (const auto& [name, shape] : all) {
        SCOPED_TRACE(name);
        const double spacing = 0.001;
        const SurfaceSamples s = sampleSurface(shape, spacing);
        for (int k = 0; k < 26; ++k) {
            const Vec3 d =
                Vec3(std::cos(0.9 * k) * std::sin(0.37 * k + 0.2), std::cos(0.37 * k + 0.2),
                     std::sin(0.9 * k) * std::sin(0.37 * k + 0.2))
                    .normalized();
            double farthest = -1.0;
            for (const Vec3& p : s.points)
                farthest = std::max(farthest, p.dot(d));
            const double h = shape.support(d);
            EXPECT_GE(h, farthest - 1e-9) << "direction " << k;
            EXPECT_LT(h, farthest + spacing) << "direction " << k;
        }
    }
}

}  // namespace
}  // namespace handson

namespace handson {
namespace {

// A hull's distance takes each face's plane once (a box hull has 6 faces, fanned into 12
// triangles): the same as the maximum over every triangle's plane, inside and out, at a
// fraction of the work (the steering wheel's rim of hull sectors spent 58 % of a two-hand
// trial's time there). A turned child of a compound is measured in its own frame.
TEST(PartShape, AHullMeasuresEachFaceOnceAndAgreesWithItsTriangles) {
    std::vector<Vec3> prism;
    for (int k = 0; k < 6; ++k) {
        const double a = 2.0 * kPi * k / 6;
        prism.emplace_back(0.01 * std::cos(a), -0.02, 0.01 * std::sin(a));
        prism.emplace_back(0.01 * std::cos(a), 0.02, 0.01 * std::sin(a));
    }
    const ConvexHullShape hull = ConvexHullShape::fromPoints(prism);
    EXPECT_EQ(hull.faces.size(), 8u);  // six sides and two ends
    EXPECT_GT(hull.triangles.size(), hull.faces.size());
    const PartShape shape{hull};
    // the same measured over every triangle's plane
    const auto overTriangles = [&](const Vec3& p) {
        double d = -1e9;
        for (const auto& t : hull.triangles) {
            const Vec3& a = hull.points[t[0]];
            const Vec3 n = (hull.points[t[1]] - a).cross(hull.points[t[2]] - a).normalized();
            d = std::max(d, n.dot(p - a));
        }
        return d;
    };
    for (int i = 0; i < 200; ++i) {
        const Vec3 p(0.03 * std::sin(1.3 * i), 0.04 * std::cos(0.7 * i), 0.03 * std::sin(2.1 * i));
        EXPECT_NEAR(shape.signedDistance(p), overTriangles(p), 1e-12) << i;
    }
    Pose turned;
    turned.position = Vec3(0.05, 0.0, 0.0);
    turned.rotation = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));
    const PartShape compound{
        CompoundShape{{{turned, std::make_shared<PartShape>(PartShape{hull})}}}};
    // the prism's axis (its y) now lies along world -x: 20 mm from its centre to an end (the
    // hull is computed in single precision: to a hundredth of a millimetre)
    EXPECT_NEAR(compound.signedDistance(Vec3(0.05 - 0.025, 0.0, 0.0)), 0.005, 1e-5);
    EXPECT_NEAR(compound.signedDistance(Vec3(0.05, 0.0, 0.0)), -0.01 * std::cos(kPi / 6), 1e-5);
}

}  // namespace
}  // namespace handson

namespace handson {
namespace {

// A distance asked only below a bound (the squeeze of a vertex within a particle's radius, a
// sample buried in a sibling) is the distance itself wherever it is below the bound, bit for
// bit, and at least the bound elsewhere: a ring of 16 hull sectors, each turned and moved,
// sampled inside, on and far outside.
TEST(PartShape, ADistanceAskedBelowABoundIsExactUnderItAndAtLeastItAbove) {
    CompoundShape ring;
    for (int k = 0; k < 16; ++k) {
        const double a0 = 2.0 * kPi * k / 16, a1 = 2.0 * kPi * (k + 1) / 16;
        std::vector<Vec3> sector;
        for (double a : {a0, a1}) {
            for (double r : {0.02, 0.14}) {
                for (double y : {-0.04, 0.04})
                    sector.emplace_back(r * std::cos(a), y, r * std::sin(a));
            }
        }
        Pose pose;
        pose.position = Vec3(0.001 * k, 0.0, 0.0);
        pose.rotation = Quat(Eigen::AngleAxisd(0.01 * k, Vec3::UnitY()));
        ring.children.emplace_back(
            pose, std::make_shared<PartShape>(PartShape{ConvexHullShape::fromPoints(sector)}));
    }
    const PartShape shape{ring};
    int below = 0, above = 0;
    for (int i = 0; i < 2000; ++i) {
        const Vec3 p(0.2 * std::sin(1.37 * i), 0.08 * std::cos(0.71 * i),
                     0.2 * std::sin(2.13 * i + 0.4));
        const double exact = shape.signedDistance(p);
        for (double bound : {-0.01, 0.0, 0.004, 0.05}) {
            const double d = shape.signedDistanceBelow(p, bound);
            if (exact < bound) {
                EXPECT_EQ(d, exact) << i << " below " << bound;
                ++below;
            } else {
                EXPECT_GE(d, bound) << i << " below " << bound;
                ++above;
            }
        }
    }
    // both sides of the bounds were tried
    EXPECT_GT(below, 1000);
    EXPECT_GT(above, 1000);
    // and the largest faces come first in a hull (the sides of a long box before its ends)
    const ConvexHullShape slab = ConvexHullShape::fromPoints({{-0.1, -0.01, -0.05},
                                                              {0.1, -0.01, -0.05},
                                                              {-0.1, 0.01, -0.05},
                                                              {0.1, 0.01, -0.05},
                                                              {-0.1, -0.01, 0.05},
                                                              {0.1, -0.01, 0.05},
                                                              {-0.1, 0.01, 0.05},
                                                              {0.1, 0.01, 0.05}});
    ASSERT_EQ(slab.faces.size(), 6u);
    EXPECT_NEAR(std::abs(slab.faces[0].second.y()), 1.0, 1e-6);
    EXPECT_NEAR(std::abs(slab.faces[5].second.x()), 1.0, 1e-6);
}

}  // namespace
}  // namespace handson
