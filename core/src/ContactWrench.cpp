#include <handson/core/ContactWrench.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace handson {

namespace {

constexpr int kMaxPads = 32;
constexpr int kEdges = 6;                    // a friction cone's linearised edges
constexpr int kPerPad = kEdges + 4 + 2;      // edges, tilts about the tangents, twists
constexpr int kRows = 6;                     // force and moment
constexpr double kMomentLength = 0.05;       // m: moments are scaled by this into forces
constexpr double kPivotTolerance = 1e-10;    // a tableau entry that counts as non-zero
constexpr double kFeasibleTolerance = 1e-9;  // N: what the balance may leave over
constexpr int kMaxPivots = 400;

// The dense tableau of: minimise c.x subject to A x = b, x >= 0, with an artificial variable a
// row. Columns 0..n-1 the variables, n..n+m-1 the artificials, n+m the right-hand side; rows
// 0..m-1 the constraints, m the reduced costs.
class Tableau {
  public:
    Tableau(int rows, int columns)
        : m_(rows),
          n_(columns),
          width_(columns + rows + 1),
          t_(static_cast<std::size_t>((rows + 1) * (columns + rows + 1)), 0.0),
          basis_(static_cast<std::size_t>(rows), 0) {}

    double& at(int r, int c) { return t_[static_cast<std::size_t>(r * width_ + c)]; }
    double at(int r, int c) const { return t_[static_cast<std::size_t>(r * width_ + c)]; }
    int rhs() const { return n_ + m_; }
    int& basis(int r) { return basis_[static_cast<std::size_t>(r)]; }

    void pivot(int row, int column) {
        const double p = at(row, column);
        for (int c = 0; c < width_; ++c)
            at(row, c) /= p;
        for (int r = 0; r <= m_; ++r) {
            if (r == row) continue;
            const double f = at(r, column);
            if (f == 0.0) continue;
            for (int c = 0; c < width_; ++c)
                at(r, c) -= f * at(row, c);
        }
        basis(row) = column;
    }

    // Bland's rule over the first `columns` columns until no reduced cost is negative. False when
    // unbounded or out of pivots.
    bool optimise(int columns) {
        for (int k = 0; k < kMaxPivots; ++k) {
            int enter = -1;
            for (int c = 0; c < columns && enter < 0; ++c) {
                if (at(m_, c) < -kPivotTolerance) enter = c;
            }
            if (enter < 0) return true;
            int leave = -1;
            double best = 0.0;
            for (int r = 0; r < m_; ++r) {
                const double a = at(r, enter);
                if (a <= kPivotTolerance) continue;
                const double ratio = at(r, rhs()) / a;
                if (leave < 0 || ratio < best - 1e-15 ||
                    (ratio <= best + 1e-15 && basis(r) < basis(leave))) {
                    leave = r;
                    best = ratio;
                }
            }
            if (leave < 0) return false;
            pivot(leave, enter);
        }
        return false;
    }

    int m_, n_, width_;
    std::vector<double> t_;
    std::vector<int> basis_;
};

// unit tangents of the plane normal to `n`
void tangents(const Vec3& n, Vec3& t1, Vec3& t2) {
    const Vec3 a = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
    t1 = n.cross(a).normalized();
    t2 = n.cross(t1);
}

}  // namespace

CarryResult carryForces(const PadContact* pads, int count, const Vec3& centre, const Vec3& load,
                        double mu, double patch) {
    CarryResult out;
    count = std::min(count, kMaxPads);
    if (count <= 0) return out;
    const int n = count * kPerPad;
    Tableau tab(kRows, n);
    // each generator: one unit of normal force, its wrench (force, moment / kMomentLength)
    const auto put = [&](int column, const Vec3& force, const Vec3& moment) {
        for (int r = 0; r < 3; ++r) {
            tab.at(r, column) = force[r];
            tab.at(3 + r, column) = moment[r] / kMomentLength;
        }
    };
    for (int i = 0; i < count; ++i) {
        const PadContact& pad = pads[i];
        const Vec3 lever = pad.point - centre;
        Vec3 t1, t2;
        tangents(pad.normal, t1, t2);
        const Vec3 press = -pad.normal;
        int column = i * kPerPad;
        for (int e = 0; e < kEdges; ++e) {
            const double a = 2.0 * kPi * e / kEdges;
            const Vec3 f = press + mu * (std::cos(a) * t1 + std::sin(a) * t2);
            put(column++, f, lever.cross(f));
        }
        const Vec3 pressMoment = lever.cross(press);
        for (const Vec3& tilt : {t1, Vec3(-t1), t2, Vec3(-t2)})
            put(column++, press, pressMoment + patch * tilt);
        for (double s : {1.0, -1.0})
            put(column++, press, pressMoment + s * mu * patch * pad.normal);
    }
    // the balance: the pads' wrench equals the load (with no moment about the centre of mass);
    // rows made non-negative for the artificial start
    double b[kRows] = {load.x(), load.y(), load.z(), 0.0, 0.0, 0.0};
    for (int r = 0; r < kRows; ++r) {
        const double sign = b[r] < 0.0 ? -1.0 : 1.0;
        for (int c = 0; c < n; ++c)
            tab.at(r, c) *= sign;
        tab.at(r, n + r) = 1.0;
        tab.at(r, tab.rhs()) = sign * b[r];
        tab.basis(r) = n + r;
    }
    // phase one: minimise the artificials
    for (int c = 0; c < n; ++c) {
        double s = 0.0;
        for (int r = 0; r < kRows; ++r)
            s += tab.at(r, c);
        tab.at(kRows, c) = -s;
    }
    double sumB = 0.0;
    for (int r = 0; r < kRows; ++r)
        sumB += tab.at(r, tab.rhs());
    tab.at(kRows, tab.rhs()) = -sumB;
    if (!tab.optimise(n)) return out;
    if (-tab.at(kRows, tab.rhs()) > kFeasibleTolerance * (1.0 + load.norm())) return out;
    // artificials left in the basis (at zero) go out where a variable can take their place
    for (int r = 0; r < kRows; ++r) {
        if (tab.basis(r) < n) continue;
        for (int c = 0; c < n; ++c) {
            if (std::abs(tab.at(r, c)) > 1e-8) {
                tab.pivot(r, c);
                break;
            }
        }
    }
    // phase two: the least total normal force (each generator is one unit of it)
    for (int c = 0; c < tab.width_; ++c)
        tab.at(kRows, c) = 0.0;
    for (int c = 0; c < n; ++c)
        tab.at(kRows, c) = 1.0;
    for (int r = 0; r < kRows; ++r) {
        if (tab.basis(r) >= n) continue;
        for (int c = 0; c < tab.width_; ++c)
            tab.at(kRows, c) -= tab.at(r, c);
    }
    if (!tab.optimise(n)) return out;
    out.carries = true;
    out.normalSum = -tab.at(kRows, tab.rhs());
    for (int r = 0; r < kRows; ++r) {
        const int c = tab.basis(r);
        if (c < n && tab.at(r, tab.rhs()) > 1e-9)
            out.hands[static_cast<std::size_t>(pads[c / kPerPad].side)] = true;
    }
    return out;
}

}  // namespace handson
