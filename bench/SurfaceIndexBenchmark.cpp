// The surface index (core SurfaceIndex: a uniform grid of cells three sample spacings wide)
// against the FLANN single kd-tree it replaced, on the same samples and the same queries in one
// run: the queries the contact pass makes of a part a hand touches. A particle near the surface
// asks for the nearest sample within r + spacing (6 mm); one deeper inside asks within its depth
// plus two spacings; a bone capsule asks for every sample within half its length plus its
// radius (20 mm); an edge particle asks for every sample within r + 2 spacings (8 mm).
// Parts: a 5 cm cube, a 16-sector wheel-like compound (a 36 cm disc), a 1.2 m panel.

#include <benchmark/benchmark.h>
#include <handson/core/SurfaceIndex.h>

#include <flann/algorithms/dist.h>
#include <flann/algorithms/kdtree_single_index.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>

namespace handson {
namespace {

constexpr double kSpacing = 0.002;

PartShape wheelLike() {
    // 16 sectors of a 36 cm disc, 10 cm thick, each a hull: as the race car's wheel
    CompoundShape c;
    for (int k = 0; k < 16; ++k) {
        const double a0 = 2.0 * kPi * k / 16.0, a1 = 2.0 * kPi * (k + 1) / 16.0;
        std::vector<Vec3> cloud;
        for (double y : {-0.05, 0.05}) {
            cloud.push_back(Vec3(0.0, y, 0.0));
            cloud.push_back(Vec3(0.18 * std::cos(a0), y, 0.18 * std::sin(a0)));
            cloud.push_back(Vec3(0.18 * std::cos(a1), y, 0.18 * std::sin(a1)));
        }
        c.children.push_back({Pose{}, std::make_shared<const PartShape>(
                                          PartShape{ConvexHullShape::fromPoints(cloud)})});
    }
    return PartShape{c};
}

PartShape shapeFor(int which) {
    switch (which) {
        case 0:
            return PartShape{BoxShape{Vec3::Constant(0.025)}};
        case 1:
            return wheelLike();
        default:
            return PartShape{BoxShape{Vec3(0.6, 0.02, 0.4)}};
    }
}

struct Query {
    Vec3 p;
    double radius;
};

// Queries as the contact pass makes them: near random surface samples, a few inside.
std::vector<Query> queriesFor(const SurfaceSamples& s, bool within) {
    std::mt19937 rng(3);
    std::uniform_int_distribution<std::size_t> pick(0, s.size() - 1);
    std::uniform_real_distribution<double> off(-0.006, 0.006);
    std::vector<Query> q;
    for (int i = 0; i < 4096; ++i) {
        const std::size_t k = pick(rng);
        const Vec3 p = s.points[k] + Vec3(off(rng), off(rng), off(rng));
        if (within) {
            q.push_back({p, i % 4 == 0 ? 0.020 : 0.008});
        } else {
            // one in eight deeper in: within its depth plus two spacings
            const bool deep = i % 8 == 0;
            q.push_back({deep ? Vec3(s.points[k] - 0.01 * s.normals[k]) : p,
                         deep ? 0.01 + 2.0 * kSpacing : 0.004 + kSpacing});
        }
    }
    return q;
}

class Nearest : public flann::ResultSet<double> {
  public:
    explicit Nearest(double r2) : worst_(r2) {}
    bool full() const override { return true; }
    void addPoint(double d, size_t i) override {
        if (d < worst_) {
            worst_ = d;
            index_ = static_cast<int>(i);
        }
    }
    double worstDist() const override { return worst_; }
    int index_ = -1;

  private:
    double worst_;
};

class Within : public flann::ResultSet<double> {
  public:
    Within(double r2, std::vector<int>& out) : r2_(r2), out_(out) {}
    bool full() const override { return true; }
    void addPoint(double d, size_t i) override {
        if (d < r2_) out_.push_back(static_cast<int>(i));
    }
    double worstDist() const override { return r2_; }

  private:
    double r2_;
    std::vector<int>& out_;
};

struct Flann {
    std::vector<double> coords;
    flann::KDTreeSingleIndex<flann::L2_Simple<double>> index;
    explicit Flann(const SurfaceSamples& s)
        : coords(flatten(s)),
          index(flann::Matrix<double>(coords.data(), s.size(), 3),
                flann::KDTreeSingleIndexParams(12)) {
        index.buildIndex();
    }
    static std::vector<double> flatten(const SurfaceSamples& s) {
        std::vector<double> c;
        for (const Vec3& p : s.points)
            c.insert(c.end(), {p.x(), p.y(), p.z()});
        return c;
    }
};

const char* kParts[] = {"cube_50mm", "wheel_16_hulls", "panel_1200mm"};

// One benchmark's part: its samples, the queries, both indexes, and which one is measured.
struct Setup {
    bool grid;
    SurfaceSamples samples;
    std::vector<Query> queries;
    SurfaceIndex index;
    Flann flann;
    Setup(const benchmark::State& state, bool within)
        : grid(state.range(1) == 0),
          samples(sampleSurface(shapeFor(static_cast<int>(state.range(0))), kSpacing)),
          queries(queriesFor(samples, within)),
          index(samples),
          flann(samples) {}
    std::string label(const benchmark::State& state) const {
        return std::string(kParts[state.range(0)]) + (grid ? " grid" : " flann kd-tree") + ", " +
               std::to_string(samples.size()) + " samples";
    }
};

void BM_Nearest(benchmark::State& state) {
    const Setup setup(state, false);
    const auto& [grid, samples, queries, index, flann] = setup;
    std::size_t i = 0;
    long hits = 0;
    for (auto _ : state) {
        const Query& q = queries[i++ % queries.size()];
        if (grid) {
            hits += index.nearestWithin(q.p, q.radius).has_value() ? 1 : 0;
        } else {
            const double query[3] = {q.p.x(), q.p.y(), q.p.z()};
            Nearest r(q.radius * q.radius);
            flann.index.findNeighbors(r, query, flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
            hits += r.index_ >= 0 ? 1 : 0;
        }
    }
    benchmark::DoNotOptimize(hits);
    state.SetLabel(setup.label(state));
}

void BM_AllWithin(benchmark::State& state) {
    const Setup setup(state, true);
    const auto& [grid, samples, queries, index, flann] = setup;
    std::vector<int> out;
    std::size_t i = 0;
    for (auto _ : state) {
        const Query& q = queries[i++ % queries.size()];
        out.clear();
        if (grid) {
            index.allWithin(q.p, q.radius, out);
        } else {
            const double query[3] = {q.p.x(), q.p.y(), q.p.z()};
            Within r(q.radius * q.radius, out);
            flann.index.findNeighbors(r, query, flann::SearchParams(flann::FLANN_CHECKS_UNLIMITED));
        }
        benchmark::DoNotOptimize(out.data());
    }
    state.SetLabel(setup.label(state));
}

BENCHMARK(BM_Nearest)->ArgNames({"part", "flann"})->ArgsProduct({{0, 1, 2}, {0, 1}});
BENCHMARK(BM_AllWithin)->ArgNames({"part", "flann"})->ArgsProduct({{0, 1, 2}, {0, 1}});

}  // namespace
}  // namespace handson
