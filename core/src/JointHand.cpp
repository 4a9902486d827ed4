#include <handson/core/HandPoser.h>
#include <handson/core/JointHand.h>

namespace handson {

namespace {
// share of the way from the wrist to a knuckle where the palm's centre and the metacarpal bases
// lie, from the default hand (HandDimensions: wrist 55 mm behind the palm centre, the carps 13 mm
// in front of the wrist, the knuckles about 80 mm from it)
constexpr double kPalmCentreShare = 0.6;
constexpr double kCarpShare = 0.16;
}  // namespace

JointHandResult mapJointHand(Side side, const Joints21& j) {
    JointHandResult result;
    for (const Vec3& p : j) {
        if (!allFinite(p)) {
            result.reason = RejectReason::NonFiniteValue;
            return result;
        }
    }
    const Vec3& wrist = j[0];
    const Vec3& indexMcp = j[5];
    const Vec3& middleMcp = j[9];
    const Vec3& littleMcp = j[17];
    Vec3 z = middleMcp - wrist;
    Vec3 across = indexMcp - littleMcp;  // toward the thumb's side
    if (z.norm() < 1e-4 || across.norm() < 1e-4) {
        result.reason = RejectReason::ZeroDirection;
        return result;
    }
    z.normalize();
    Vec3 x = side == Side::Right ? across : Vec3(-across);
    x -= x.dot(z) * z;
    if (x.norm() < 1e-4) {
        result.reason = RejectReason::ZeroDirection;
        return result;
    }
    x.normalize();
    const Vec3 y = z.cross(x);  // x = y cross z

    TrackedHand hand;
    hand.side = side;
    hand.trackerId = sideIndex(side);
    Mat3 r;
    r.col(0) = x;
    r.col(1) = y;
    r.col(2) = z;
    hand.palm.rotation = Quat(r).normalized();
    const Vec3 knuckles = 0.25 * (j[5] + j[9] + j[13] + j[17]);
    hand.palm.position = wrist + kPalmCentreShare * (knuckles - wrist);
    hand.wrist = wrist;
    FingerJoints& thumb = hand.fingers[0];
    thumb.joints = {j[1], j[1], j[2], j[3], j[4]};
    for (int f = 1; f < kFingerCount; ++f) {
        const int base = 5 + 4 * (f - 1);
        FingerJoints& out = hand.fingers[static_cast<std::size_t>(f)];
        out.joints[kCarp] = wrist + kCarpShare * (j[base] - wrist);
        for (int k = 0; k < 4; ++k)
            out.joints[static_cast<std::size_t>(kMcp + k)] = j[static_cast<std::size_t>(base + k)];
    }
    hand.metacarpalsTracked = false;
    hand.grabStrength = estimateGrabStrength(hand);
    hand.pinchStrength = estimatePinchStrength(hand);
    hand.confidence = 1.0;
    result.hand = hand;
    return result;
}

}  // namespace handson
