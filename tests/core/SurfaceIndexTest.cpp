#include <handson/core/SurfaceIndex.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <limits>
#include <random>

namespace handson {
namespace {

TEST(SurfaceIndex, NearestWithinMatchesBruteForce) {
    const SurfaceIndex index(sampleSurface(PartShape{BoxShape{Vec3(0.03, 0.02, 0.01)}}, 0.001));
    const auto& pts = index.samples().points;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.04, 0.04);
    int found = 0;
    for (int q = 0; q < 2000; ++q) {
        const Vec3 p(u(rng), u(rng), u(rng));
        const double radius = 0.005;
        int best = -1;
        double bestD = radius;
        for (std::size_t i = 0; i < pts.size(); ++i) {
            const double d = (pts[i] - p).norm();
            if (d < bestD) {
                bestD = d;
                best = static_cast<int>(i);
            }
        }
        const std::optional<int> r = index.nearestWithin(p, radius);
        ASSERT_EQ(r.has_value(), best >= 0) << "query " << q;
        if (r) {
            ++found;
            // ties may pick another sample at the same distance
            EXPECT_NEAR((pts[*r] - p).norm(), bestD, 1e-9) << "query " << q;
        }
    }
    EXPECT_GT(found, 100);
}

TEST(SurfaceIndex, AllWithinFindsEverySampleInTheBall) {
    const SurfaceIndex index(sampleSurface(PartShape{SphereShape{0.02}}, 0.001));
    const Vec3 p(0.0, 0.021, 0.0);
    std::vector<int> hits;
    index.allWithin(p, 0.004, hits);
    int brute = 0;
    for (const Vec3& s : index.samples().points)
        brute += (s - p).norm() <= 0.004 ? 1 : 0;
    EXPECT_EQ(static_cast<int>(hits.size()), brute);
    EXPECT_GT(brute, 10);
    EXPECT_FALSE(index.nearestWithin(Vec3(0.0, 0.1, 0.0), 0.004).has_value());
}

// Every query the contact pass makes, against brute force, on parts unlike the tuned ones: a
// thin plate, a long shaft, a compound of two offset boxes, a 1.2 m panel (whose grid gets
// larger cells), a 3 mm pin; points inside, on, near and far outside the samples' bounds;
// radii from 0 to the part's size and beyond. nearestWithin finds a sample at the nearest
// distance (strictly within the radius) exactly, or none when none is that near; allWithin
// finds exactly the samples strictly within the radius, each once.
TEST(SurfaceIndex, EveryQueryMatchesBruteForceOnPartsOfEverySize) {
    auto compound = [] {
        CompoundShape c;
        Pose a, b;
        a.position = Vec3(-0.02, 0.0, 0.0);
        b.position = Vec3(0.03, 0.01, 0.0);
        b.rotation = Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ()));
        c.children.push_back(
            {a, std::make_shared<const PartShape>(PartShape{BoxShape{Vec3(0.02, 0.005, 0.01)}})});
        c.children.push_back(
            {b, std::make_shared<const PartShape>(PartShape{CylinderShape{0.008, 0.015}})});
        return PartShape{c};
    };
    const std::vector<std::pair<PartShape, double>> parts = {
        {PartShape{BoxShape{Vec3(0.04, 0.001, 0.04)}}, 0.002},  // a thin plate
        {PartShape{CylinderShape{0.005, 0.15}}, 0.002},         // a long shaft
        {compound(), 0.002},                                    // two offset hulls
        {PartShape{BoxShape{Vec3(0.6, 0.02, 0.4)}}, 0.002},     // a 1.2 m panel
        {PartShape{CylinderShape{0.0015, 0.004}}, 0.0005},      // a 3 mm pin
    };
    std::mt19937 rng(11);
    for (const auto& [shape, spacing] : parts) {
        const SurfaceIndex index(sampleSurface(shape, spacing));
        const auto& pts = index.samples().points;
        ASSERT_GT(pts.size(), 10u);
        Eigen::AlignedBox3d box;
        for (const Vec3& q : pts)
            box.extend(q);
        const double size = box.sizes().norm();
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<int> hits;
        for (int q = 0; q < 400; ++q) {
            // half near a sample (the contact pass's queries), half anywhere in twice the box
            Vec3 p;
            if (q % 2 == 0) {
                p = pts[static_cast<std::size_t>(unit(rng) * static_cast<double>(pts.size() - 1))] +
                    Vec3(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5) * 4.0 * spacing;
            } else {
                p = box.center() + (Vec3(unit(rng), unit(rng), unit(rng)) - Vec3::Constant(0.5))
                                       .cwiseProduct(2.0 * box.sizes() + Vec3::Constant(0.02));
            }
            const double radius =
                std::array<double, 6>{0.0, spacing, 3.0 * spacing, 0.006, 0.25 * size, 2.0 * size}
                    [static_cast<std::size_t>(q % 6)];
            SCOPED_TRACE("query " + std::to_string(q) + " radius " + std::to_string(radius));
            double nearest = radius * radius;
            bool any = false;
            std::vector<int> within;
            for (std::size_t i = 0; i < pts.size(); ++i) {
                const double d = (pts[i] - p).squaredNorm();
                if (d < radius * radius) within.push_back(static_cast<int>(i));
                if (d < nearest) {
                    nearest = d;
                    any = true;
                }
            }
            const std::optional<int> r = index.nearestWithin(p, radius);
            ASSERT_EQ(r.has_value(), any);
            if (r) {
                EXPECT_EQ((pts[static_cast<std::size_t>(*r)] - p).squaredNorm(), nearest);
            }
            hits.clear();
            index.allWithin(p, radius, hits);
            std::sort(hits.begin(), hits.end());
            EXPECT_EQ(hits, within);
        }
    }
    // no hit for a point that is not a number, or a negative radius
    const SurfaceIndex index(sampleSurface(PartShape{SphereShape{0.02}}, 0.002));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(index.nearestWithin(Vec3(nan, 0.0, 0.0), 0.01).has_value());
    EXPECT_FALSE(index.nearestWithin(Vec3(0.0, 0.02, 0.0), -1.0).has_value());
    std::vector<int> none;
    index.allWithin(Vec3(0.0, nan, 0.0), 0.01, none);
    EXPECT_TRUE(none.empty());
}

}  // namespace
}  // namespace handson
