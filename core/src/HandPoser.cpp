#include <handson/core/HandPoser.h>

#include <algorithm>

namespace handson {
namespace {

double lerp(double a, double b, double s) {
    return a + s * (b - a);
}

double angleBetween(const Vec3& a, const Vec3& b) {
    return std::atan2(a.cross(b).norm(), a.dot(b));
}

}  // namespace

HandPose HandPose::fromGrip(const Pose& palm, double grip, double pinch) {
    grip = std::clamp(grip, 0.0, 1.0);
    pinch = std::clamp(pinch, 0.0, kPressedPinch);
    HandPose p;
    p.palm = palm;
    // fist: mcp 85, pip 100, dip 65 degrees; fingers close together as they curl
    const std::array<double, 3> fist = {degToRad(85), degToRad(100), degToRad(65)};
    const std::array<double, 4> closeSpread = {-degToRad(6), 0.0, degToRad(5), degToRad(12)};
    for (int f = 1; f < kFingerCount; ++f) {
        FingerPose& fp = p.fingers[static_cast<std::size_t>(f)];
        fp.spread = grip * closeSpread[static_cast<std::size_t>(f - 1)];
        for (std::size_t s = 0; s < 3; ++s)
            fp.flex[s] = grip * fist[s];
    }
    FingerPose& thumb = p.fingers[0];
    thumb.flex = {grip * degToRad(25), grip * degToRad(35), grip * degToRad(45)};

    // pinch: the index bends down to meet the thumb swung in under it (tips ~18 mm apart,
    // centre to centre, on the default hand); beyond 1 the index bends on (the pads pressed)
    const std::array<double, 3> indexPinch = {degToRad(45), degToRad(45), degToRad(30)};
    const std::array<double, 3> thumbPinch = {degToRad(5), 0.0, degToRad(5)};
    FingerPose& index = p.fingers[1];
    const double closing = std::min(pinch, 1.0);
    const double pressing = pinch - closing;
    const std::array<double, 3> indexPressed = {degToRad(30), degToRad(30), degToRad(20)};
    for (std::size_t s = 0; s < 3; ++s) {
        index.flex[s] = lerp(index.flex[s], indexPinch[s], closing) + pressing * indexPressed[s];
        thumb.flex[s] = lerp(thumb.flex[s], thumbPinch[s], closing);
    }
    index.spread = lerp(index.spread, 0.0, closing);
    thumb.spread = lerp(thumb.spread, -degToRad(20), closing);
    return p;
}

HandPose HandPose::lateral(const Pose& palm, double closing) {
    closing = std::clamp(closing, 0.0, kPressedPinch);
    HandPose p = fromGrip(palm, kLateralCurl, 0.0);
    // the thumb from beside the index (its tip 3 cm off the index's side) to its pad on the
    // middle phalanx's radial side (found by search over the thumb's joints on the default
    // hand: within 1.2 mm of where its pad meets that side); pressed, its last joint bends on
    FingerPose& thumb = p.fingers[0];
    const double on = std::min(closing, 1.0), pressing = closing - on;
    thumb.spread = lerp(degToRad(15), degToRad(-20), on);
    thumb.flex = {
        degToRad(-15), 0.0,
        lerp(degToRad(10), degToRad(50), on) + pressing / (kPressedPinch - 1.0) * degToRad(10)};
    return p;
}

TrackedHand poseHand(const HandDimensions& dims, Side side, const HandPose& pose) {
    TrackedHand hand;
    hand.side = side;
    hand.palm = pose.palm;
    hand.metacarpalsTracked = true;
    const Transform palm = pose.palm.toTransform();
    const double mirror = side == Side::Left ? -1.0 : 1.0;
    auto world = [&](Vec3 local) {
        local.x() *= mirror;
        return palm * local;
    };

    for (int f = 0; f < kFingerCount; ++f) {
        const FingerDimensions& fd = dims.fingers[static_cast<std::size_t>(f)];
        const FingerPose& fp = pose.fingers[static_cast<std::size_t>(f)];
        FingerJoints& out = hand.fingers[static_cast<std::size_t>(f)];
        // spread turns the finger about the palm normal; flexion bends it toward flexDirection
        const Vec3 dir0 = Eigen::AngleAxisd(fp.spread, Vec3::UnitY()) * fd.restDirection;
        const Vec3 axis = dir0.cross(fd.flexDirection).normalized();
        Vec3 p = fd.base;
        double bend = 0.0;
        out.joints[kCarp] = world(dims.carps[static_cast<std::size_t>(f)]);
        out.joints[kMcp] = world(p);
        for (std::size_t s = 0; s < 3; ++s) {
            bend += fp.flex[s];
            p += fd.lengths[s] * (Eigen::AngleAxisd(bend, axis) * dir0);
            out.joints[static_cast<std::size_t>(kMcp) + s + 1] = world(p);
        }
        out.width = 2.0 * fd.radius;
    }
    hand.wrist = world(dims.wrist);
    hand.grabStrength = estimateGrabStrength(hand);
    hand.pinchStrength = estimatePinchStrength(hand);
    hand.confidence = 1.0;
    return hand;
}

double estimateGrabStrength(const TrackedHand& hand) {
    const Vec3 forward = hand.palm.rotation * Vec3::UnitZ();
    double sum = 0.0;
    for (int f = 1; f < kFingerCount; ++f) {
        const Vec3 a = hand.joint(f, kPip) - hand.joint(f, kMcp);
        const Vec3 b = hand.joint(f, kDip) - hand.joint(f, kPip);
        const Vec3 c = hand.joint(f, kTip) - hand.joint(f, kDip);
        const double curl = angleBetween(forward, a) + angleBetween(a, b) + angleBetween(b, c);
        sum += std::clamp(curl / degToRad(230.0), 0.0, 1.0);
    }
    return sum / 4.0;
}

double estimatePinchStrength(const TrackedHand& hand) {
    double nearest = std::numeric_limits<double>::infinity();
    for (int f = 1; f < kFingerCount; ++f) {
        nearest = std::min(nearest, (hand.joint(0, kTip) - hand.joint(f, kTip)).norm());
    }
    // tips touching are ~20 mm apart (centre to centre); 60 mm apart is no pinch at all
    return std::clamp((0.06 - nearest) / 0.04, 0.0, 1.0);
}

}  // namespace handson
