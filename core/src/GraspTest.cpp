#include <handson/core/GraspTest.h>

#include <algorithm>

namespace handson {

GraspTestResult graspTest(const BoneContactSum* sums, int count, double cosPhi) {
    GraspTestResult r;
    double bestOpposition = -1.0;
    for (int k = 0; k < count; ++k) {
        for (int l = k + 1; l < count; ++l) {
            const BoneContactSum& a = sums[k];
            const BoneContactSum& b = sums[l];
            if (a.side == b.side && a.finger == b.finger) continue;
            const Vec3 d = b.point - a.point;
            const double len = d.norm();
            if (len < 1e-3) continue;
            const Vec3 u = d / len;
            if (a.normal.dot(u) < -cosPhi && b.normal.dot(-u) < -cosPhi) {
                r.opposing = true;
                r.hands[static_cast<std::size_t>(a.side)] = true;
                r.hands[static_cast<std::size_t>(b.side)] = true;
                // how well: the worse of the two angles
                const double how = std::min(-a.normal.dot(u), -b.normal.dot(-u));
                if (how > bestOpposition) {
                    bestOpposition = how;
                    r.best = Opposition{a.point, a.normal, b.point, b.normal};
                }
            }
        }
    }
    return r;
}

}  // namespace handson
