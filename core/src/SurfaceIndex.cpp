#include <handson/core/SurfaceIndex.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

namespace handson {

namespace {

// Cells of about three sample spacings: a contact query (a particle's radius plus a spacing)
// reaches 2 to 3 cells along each axis, each holding the samples of a few mm^2 of surface.
constexpr double kCellSpacings = 3.0;
// At most this many cells (4 bytes each): a large part gets larger cells instead.
constexpr std::size_t kMaxCells = std::size_t{1} << 21;

}  // namespace

// A uniform grid over the samples' bounds: the samples sorted by cell (x fastest, then y, then
// z; by index within a cell), and for each cell where its run of samples begins. A query visits
// the cells its ball overlaps, in that order, so its result (and which of two samples at the
// same distance is nearest) is the same on every machine and every run.
struct SurfaceIndex::Impl {
    Vec3 origin = Vec3::Zero();
    double cell = 1.0;
    std::array<long, 3> dims{0, 0, 0};
    std::vector<std::uint32_t> start;  ///< per cell, then one past the last: into order/points
    std::vector<int> order;            ///< sample indices, by cell
    std::vector<Vec3> points;          ///< their points, by cell (a query reads them in a row)

    explicit Impl(const SurfaceSamples& s) {
        if (s.size() == 0) return;
        Eigen::AlignedBox3d box;
        for (const Vec3& p : s.points)
            box.extend(p);
        const Vec3 size = box.sizes();
        cell = std::max(kCellSpacings * s.spacing, 1e-6);
        const auto cellsFor = [&](double c) {
            std::array<long, 3> d{};
            for (int k = 0; k < 3; ++k)
                d[static_cast<std::size_t>(k)] = static_cast<long>(std::floor(size[k] / c)) + 1;
            return d;
        };
        dims = cellsFor(cell);
        while (static_cast<double>(dims[0]) * static_cast<double>(dims[1]) *
                   static_cast<double>(dims[2]) >
               static_cast<double>(kMaxCells)) {
            cell *= 1.25;
            dims = cellsFor(cell);
        }
        origin = box.min();
        const std::size_t cells = static_cast<std::size_t>(dims[0] * dims[1] * dims[2]);
        std::vector<std::uint32_t> cellOf(s.size());
        start.assign(cells + 1, 0);
        for (std::size_t i = 0; i < s.size(); ++i) {
            cellOf[i] = static_cast<std::uint32_t>(flat(coordinate(s.points[i])));
            ++start[cellOf[i] + 1];
        }
        for (std::size_t c = 0; c < cells; ++c)
            start[c + 1] += start[c];
        order.resize(s.size());
        points.resize(s.size());
        std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < s.size(); ++i) {  // by index within a cell
            const std::uint32_t at = next[cellOf[i]]++;
            order[at] = static_cast<int>(i);
            points[at] = s.points[i];
        }
    }

    std::array<long, 3> coordinate(const Vec3& p) const {
        std::array<long, 3> c{};
        for (int k = 0; k < 3; ++k) {
            const auto kk = static_cast<std::size_t>(k);
            const double x = std::floor((p[k] - origin[k]) / cell);
            c[kk] = static_cast<long>(std::clamp(x, 0.0, static_cast<double>(dims[kk] - 1)));
        }
        return c;
    }
    long flat(const std::array<long, 3>& c) const {
        return c[0] + dims[0] * (c[1] + dims[1] * c[2]);
    }

    /// The cells of the box round the ball (p, radius), clipped to the grid, in `lo`..`hi`;
    /// false when the ball misses the grid (or p is not a point, or the radius is negative).
    bool ballBox(const Vec3& p, double radius, std::array<long, 3>& lo,
                 std::array<long, 3>& hi) const {
        if (!p.allFinite() || !(radius >= 0.0)) return false;
        for (int k = 0; k < 3; ++k) {
            const auto kk = static_cast<std::size_t>(k);
            const double u = (p[k] - origin[k]) / cell;
            const double a = std::max(std::floor(u - radius / cell), 0.0);
            const double b =
                std::min(std::floor(u + radius / cell), static_cast<double>(dims[kk] - 1));
            if (a > b) return false;
            lo[kk] = static_cast<long>(a);
            hi[kk] = static_cast<long>(b);
        }
        return true;
    }

    /// Calls visit(run begin, run end) for the cells the ball (p, radius) overlaps, in order;
    /// nothing when the ball misses the grid.
    template <class Visit>
    void cellsNear(const Vec3& p, double radius, Visit&& visit) const {
        std::array<long, 3> lo{}, hi{};
        if (!ballBox(p, radius, lo, hi)) return;
        for (long z = lo[2]; z <= hi[2]; ++z) {
            for (long y = lo[1]; y <= hi[1]; ++y) {
                const long row = dims[0] * (y + dims[1] * z);
                // the cells of a row lie one after another: their runs are one run
                const std::uint32_t b = start[static_cast<std::size_t>(row + lo[0])];
                const std::uint32_t e = start[static_cast<std::size_t>(row + hi[0] + 1)];
                if (b < e) visit(b, e);
            }
        }
    }
};

SurfaceIndex::SurfaceIndex(SurfaceSamples samples)
    : samples_(std::move(samples)), impl_(std::make_unique<Impl>(samples_)) {}
SurfaceIndex::~SurfaceIndex() = default;
SurfaceIndex::SurfaceIndex(SurfaceIndex&&) noexcept = default;
SurfaceIndex& SurfaceIndex::operator=(SurfaceIndex&&) noexcept = default;

std::optional<int> SurfaceIndex::nearestWithin(const Vec3& p, double radius) const {
    if (samples_.size() == 0) return std::nullopt;
    const Impl& g = *impl_;
    std::array<long, 3> lo{}, hi{}, centre{};
    if (!g.ballBox(p, radius, lo, hi)) return std::nullopt;
    double best = radius * radius;  // strictly within
    std::uint32_t found = std::numeric_limits<std::uint32_t>::max();
    const Vec3* points = g.points.data();
    const auto scan = [&](std::size_t b, std::size_t e) {
        for (std::size_t k = b; k < e; ++k) {
            const double d = (points[k] - p).squaredNorm();
            if (d < best) {
                best = d;
                found = static_cast<std::uint32_t>(k);
            }
        }
    };
    // the cells in rings round the one p is in (unclamped: p may lie outside the grid), ring
    // after ring: a cell of ring k + 1 is at least k cells from p, so once a sample that near is
    // found no farther ring can hold a nearer one. The ball's box bounds every ring.
    for (std::size_t k = 0; k < 3; ++k) {
        const int kk = static_cast<int>(k);
        const double cell = std::floor((p[kk] - g.origin[kk]) / g.cell);
        centre[k] = static_cast<long>(
            std::clamp(cell, static_cast<double>(lo[k] - 1), static_cast<double>(hi[k] + 1)));
    }
    long rings = 0;
    for (std::size_t k = 0; k < 3; ++k)
        rings = std::max({rings, centre[k] - lo[k], hi[k] - centre[k]});
    for (long ring = 0; ring <= rings; ++ring) {
        if (found != std::numeric_limits<std::uint32_t>::max() && ring >= 2) {
            const double reach = static_cast<double>(ring - 1) * g.cell;
            if (best <= reach * reach) break;
        }
        const long z0 = std::max(lo[2], centre[2] - ring), z1 = std::min(hi[2], centre[2] + ring);
        const long y0 = std::max(lo[1], centre[1] - ring), y1 = std::min(hi[1], centre[1] + ring);
        const long x0 = std::max(lo[0], centre[0] - ring), x1 = std::min(hi[0], centre[0] + ring);
        for (long z = z0; z <= z1; ++z) {
            const bool zEdge = z == centre[2] - ring || z == centre[2] + ring;
            for (long y = y0; y <= y1; ++y) {
                const bool edge = zEdge || y == centre[1] - ring || y == centre[1] + ring;
                const long row = g.dims[0] * (y + g.dims[1] * z);
                if (edge) {  // the whole row of the ring's face
                    scan(g.start[static_cast<std::size_t>(row + x0)],
                         g.start[static_cast<std::size_t>(row + x1 + 1)]);
                    continue;
                }
                for (const long x : {centre[0] - ring, centre[0] + ring}) {
                    if (x < lo[0] || x > hi[0]) continue;
                    scan(g.start[static_cast<std::size_t>(row + x)],
                         g.start[static_cast<std::size_t>(row + x + 1)]);
                }
            }
        }
    }
    if (found == std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
    return g.order[found];
}

void SurfaceIndex::allWithin(const Vec3& p, double radius, std::vector<int>& out) const {
    if (samples_.size() == 0) return;
    const double r2 = radius * radius;
    const Vec3* points = impl_->points.data();
    const int* order = impl_->order.data();
    impl_->cellsNear(p, radius, [&](std::uint32_t b, std::uint32_t e) {
        for (std::uint32_t k = b; k < e; ++k) {
            if ((points[k] - p).squaredNorm() < r2) out.push_back(order[k]);
        }
    });
}

}  // namespace handson
