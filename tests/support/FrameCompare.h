#pragma once
// Comparing HandFrames in tests: exactly (record -> playback) or within a tolerance (a frame
// that went through float text on the wire).

#include <handson/core/HandFrame.h>

#include <cmath>
#include <sstream>
#include <string>

namespace handson::test {

/// Empty when `a` and `b` agree within `tolerance` (0: bit for bit); else the first difference.
inline std::string frameDifference(const HandFrame& a, const HandFrame& b, double tolerance = 0.0) {
    std::ostringstream why;
    auto near = [&](double x, double y) {
        return tolerance == 0.0 ? x == y : std::abs(x - y) <= tolerance;
    };
    auto vec = [&](const Vec3& x, const Vec3& y) {
        return near(x.x(), y.x()) && near(x.y(), y.y()) && near(x.z(), y.z());
    };
    if (!near(a.timestamp, b.timestamp)) {
        why << "timestamp " << a.timestamp << " vs " << b.timestamp;
        return why.str();
    }
    for (Side s : kSides) {
        const auto& ha = a.hand(s);
        const auto& hb = b.hand(s);
        const std::string side(sideName(s));
        if (ha.has_value() != hb.has_value()) return side + " hand present in only one frame";
        if (!ha) continue;
        if (ha->trackerId != hb->trackerId) return side + " tracker id";
        if (!vec(ha->palm.position, hb->palm.position)) return side + " palm position";
        const Quat& qa = ha->palm.rotation;
        const Quat& qb = hb->palm.rotation;
        if (!(near(qa.w(), qb.w()) && near(qa.x(), qb.x()) && near(qa.y(), qb.y()) &&
              near(qa.z(), qb.z()))) {
            return side + " palm rotation";
        }
        if (!vec(ha->wrist, hb->wrist)) return side + " wrist";
        for (int f = 0; f < kFingerCount; ++f) {
            for (int j = 0; j < kJointCount; ++j) {
                if (!vec(ha->joint(f, j), hb->joint(f, j))) {
                    why << side << " finger " << f << " joint " << j;
                    return why.str();
                }
            }
            if (!near(ha->fingers[static_cast<std::size_t>(f)].width,
                      hb->fingers[static_cast<std::size_t>(f)].width)) {
                return side + " finger width";
            }
        }
        if (ha->metacarpalsTracked != hb->metacarpalsTracked) return side + " metacarpals flag";
        if (!near(ha->grabStrength, hb->grabStrength)) return side + " grab";
        if (!near(ha->pinchStrength, hb->pinchStrength)) return side + " pinch";
        if (!near(ha->confidence, hb->confidence)) return side + " confidence";
    }
    return "";
}

}  // namespace handson::test
