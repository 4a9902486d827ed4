#include <handson/core/GraspTest.h>

#include <algorithm>

namespace handson {

namespace {

// how well normals `an` (at a) and `bn` (at b, `d` = b - a, |d| = len) oppose: the worse of the
// two angles' cosines, or -1 where they do not (graspTest)
double opposes(const Vec3& an, const Vec3& bn, const Vec3& d, double len, double cosPhi,
               double patch) {
    double how = -1.0;
    if (len >= 1e-3) {
        const Vec3 u = d / len;
        if (an.dot(u) < -cosPhi && bn.dot(-u) < -cosPhi) how = std::min(-an.dot(u), -bn.dot(-u));
    }
    if (how < 0.0 && patch > 0.0) {
        // soft pads: the normals oppose about one axis, and the patches overlap across it
        const Vec3 axis = bn - an;
        if (axis.norm() > 1e-9) {
            const Vec3 w = axis.normalized();
            const double along = d.dot(w);
            const double across = (d - along * w).norm();
            if (-an.dot(w) > cosPhi && bn.dot(w) > cosPhi && along > -1e-3 && across <= patch)
                how = std::min(-an.dot(w), bn.dot(w));
        }
    }
    return how;
}

}  // namespace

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
            double how = -1.0;  // how well: the worse of the two angles, at the best normals
            Vec3 bestA = a.normal, bestB = b.normal;
            const int na = a.edgeNormal.squaredNorm() > 0.0 ? 2 : 1;
            const int nb = b.edgeNormal.squaredNorm() > 0.0 ? 2 : 1;
            for (int ia = 0; ia < na; ++ia) {
                for (int ib = 0; ib < nb; ++ib) {
                    const Vec3& an = ia == 0 ? a.normal : a.edgeNormal;
                    const Vec3& bn = ib == 0 ? b.normal : b.edgeNormal;
                    const double h = opposes(an, bn, d, len, cosPhi, patch);
                    if (h > how) {
                        how = h;
                        bestA = an;
                        bestB = bn;
                    }
                }
            }
            if (how >= 0.0) {
                r.opposing = true;
                r.hands[static_cast<std::size_t>(a.side)] = true;
                r.hands[static_cast<std::size_t>(b.side)] = true;
                if (how > bestOpposition) {
                    bestOpposition = how;
                    r.best = Opposition{a.point, bestA, b.point, bestB};
                }
            }
        }
    }
    return r;
}

}  // namespace handson
