#include <handson/core/GraspTest.h>

#include <algorithm>

namespace handson {

GraspTestResult graspTest(const BoneContactSum* sums, int count, double cosPhi, double patch) {
    GraspTestResult r;
    double bestOpposition = -1.0;
    for (int k = 0; k < count; ++k) {
        for (int l = k + 1; l < count; ++l) {
            const BoneContactSum& a = sums[k];
            const BoneContactSum& b = sums[l];
            if (a.side == b.side) {
                if (a.finger == b.finger) continue;
                // a finger group and a finger it contains (the thumb and palm are not in it)
                const auto inGroup = [](int f) { return f >= 1 && f < kFingerGroup; };
                if ((a.finger == kFingerGroup && inGroup(b.finger)) ||
                    (b.finger == kFingerGroup && inGroup(a.finger)))
                    continue;
            }
            const Vec3 d = b.point - a.point;
            const double len = d.norm();
            double how = -1.0;  // how well: the worse of the two angles
            if (len >= 1e-3) {
                const Vec3 u = d / len;
                if (a.normal.dot(u) < -cosPhi && b.normal.dot(-u) < -cosPhi)
                    how = std::min(-a.normal.dot(u), -b.normal.dot(-u));
            }
            if (how < 0.0 && patch > 0.0) {
                // soft pads: the normals oppose about one axis, and the patches overlap across it
                const Vec3 axis = b.normal - a.normal;
                if (axis.norm() > 1e-9) {
                    const Vec3 w = axis.normalized();
                    const double along = d.dot(w);
                    const double across = (d - along * w).norm();
                    if (-a.normal.dot(w) > cosPhi && b.normal.dot(w) > cosPhi && along > -1e-3 &&
                        across <= patch)
                        how = std::min(-a.normal.dot(w), b.normal.dot(w));
                }
            }
            if (how >= 0.0) {
                r.opposing = true;
                r.hands[static_cast<std::size_t>(a.side)] = true;
                r.hands[static_cast<std::size_t>(b.side)] = true;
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
