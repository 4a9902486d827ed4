#include <handson/core/HandScript.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace handson {
namespace {

HandPose blend(const HandPose& a, const HandPose& b, double s) {
    HandPose r;
    r.palm = interpolate(a.palm, b.palm, s);
    for (int f = 0; f < kFingerCount; ++f) {
        r.fingers[f].spread = a.fingers[f].spread + s * (b.fingers[f].spread - a.fingers[f].spread);
        for (int k = 0; k < 3; ++k) {
            r.fingers[f].flex[k] =
                a.fingers[f].flex[k] + s * (b.fingers[f].flex[k] - a.fingers[f].flex[k]);
        }
    }
    return r;
}

}  // namespace

HandScript::HandScript(Side side, HandDimensions dims) : side_(side), dims_(std::move(dims)) {}

HandScript& HandScript::key(double time, const Pose& palm, double grip, double pinch) {
    return key(time, HandPose::fromGrip(palm, grip, pinch));
}

HandScript& HandScript::key(double time, const HandPose& pose) {
    if (!keys_.empty() && !(time > keys_.back().time)) {
        throw std::invalid_argument(
            "hand script keys must have increasing times: " + std::to_string(time) + " after " +
            std::to_string(keys_.back().time));
    }
    keys_.push_back({time, pose});
    return *this;
}

HandScript& HandScript::holdUntil(double time) {
    if (keys_.empty()) throw std::invalid_argument("holdUntil needs a key before it");
    return key(time, keys_.back().pose);
}

HandScript& HandScript::dropout(double from, double to) {
    dropouts_.emplace_back(from, to);
    return *this;
}

double HandScript::duration() const {
    return keys_.empty() ? 0.0 : keys_.back().time;
}

std::optional<HandPose> HandScript::poseAt(double time) const {
    if (keys_.empty()) return std::nullopt;
    for (const auto& [from, to] : dropouts_) {
        if (time >= from && time < to) return std::nullopt;
    }
    if (time <= keys_.front().time) return keys_.front().pose;
    for (std::size_t i = 1; i < keys_.size(); ++i) {
        if (time <= keys_[i].time) {
            const Key& a = keys_[i - 1];
            const Key& b = keys_[i];
            // ease in and out: hands speed up and slow down, they do not jump to a speed
            const double u = (time - a.time) / (b.time - a.time);
            return blend(a.pose, b.pose, u * u * (3.0 - 2.0 * u));
        }
    }
    return keys_.back().pose;
}

std::optional<TrackedHand> HandScript::handAt(double time) const {
    const std::optional<HandPose> pose = poseAt(time);
    if (!pose) return std::nullopt;
    TrackedHand hand = poseHand(dims_, side_, *pose);
    hand.trackerId = side_ == Side::Left ? 1 : 2;
    return hand;
}

std::vector<HandFrame> scriptFrames(const std::vector<const HandScript*>& scripts, double rate) {
    double end = 0.0;
    for (const HandScript* s : scripts)
        end = std::max(end, s->duration());
    std::vector<HandFrame> frames;
    const long count = static_cast<long>(std::floor(end * rate + 1e-9)) + 1;
    for (long i = 0; i < count; ++i) {
        HandFrame f;
        f.timestamp = static_cast<double>(i) / rate;
        for (const HandScript* s : scripts)
            f.hand(s->side()) = s->handAt(f.timestamp);
        frames.push_back(std::move(f));
    }
    return frames;
}

PinchGrip pinchGripFor(const HandDimensions& dims, Side side, double width, double squeeze) {
    // pads face each other about a finger radius from the tip joints
    const double padOffset = dims.capsuleRadius(0, 2) + dims.capsuleRadius(1, 2);
    const double wanted = width + padOffset - 2.0 * squeeze;
    auto tips = [&](double pinch) {
        const TrackedHand h = poseHand(dims, side, HandPose::fromGrip(Pose{}, 0.0, pinch));
        return std::make_pair(h.joint(0, kTip), h.joint(1, kTip));
    };
    auto distance = [&](double pinch) {
        const auto [t, i] = tips(pinch);
        return (i - t).norm();
    };
    PinchGrip grip;
    double lo = 0.0, hi = kPressedPinch;
    if (distance(0.0) < wanted) {
        grip.fits = false;
        hi = 0.0;
    } else {
        for (int it = 0; it < 50; ++it) {  // the tips close monotonically with the pinch
            const double mid = 0.5 * (lo + hi);
            (distance(mid) > wanted ? lo : hi) = mid;
        }
    }
    grip.pinch = hi;
    const auto [thumb, index] = tips(grip.pinch);
    grip.centre = 0.5 * (thumb + index);
    grip.axis = (index - thumb).normalized();
    return grip;
}

PinchGrip pinchAt(const HandDimensions& dims, Side side, double pinch, double about) {
    const TrackedHand h = poseHand(dims, side, HandPose::fromGrip(Pose{}, 0.0, pinch));
    PinchGrip g;
    g.pinch = pinch;
    const Vec3 mid = 0.5 * (h.joint(0, kTip) + h.joint(1, kTip));
    g.centre = mid + about * (h.joint(1, kTip) - mid);
    g.axis = (h.joint(1, kTip) - h.joint(0, kTip)).normalized();
    return g;
}

std::vector<Pose> aimedClosing(const HandDimensions& dims, Side side, const Pose& closedPalm,
                               double openPinch, double closedPinch, double about, int steps) {
    // the point that stays put, where it is when the pinch has closed
    const Vec3 anchor = closedPalm.toTransform() * pinchAt(dims, side, closedPinch, about).centre;
    std::vector<Pose> palms;
    for (int k = 0; k <= steps; ++k) {
        const double f = static_cast<double>(k) / steps;
        Pose palm = closedPalm;
        palm.position =
            anchor -
            palm.rotation *
                pinchAt(dims, side, openPinch + f * (closedPinch - openPinch), about).centre;
        palms.push_back(palm);
    }
    return palms;
}

namespace {

// Whether bone `seg` of finger `f` of `h` sinks `squeeze` into the bar of radius `r` along the
// palm-frame line through `barPoint` with direction x (sampled at five points along it).
bool sinksIntoBar(const HandDimensions& dims, const TrackedHand& h, int f, int seg,
                  const Vec3& barPoint, double r, double squeeze) {
    const Vec3 a = h.joint(f, kMcp + seg), b = h.joint(f, kMcp + seg + 1);
    for (int i = 0; i <= 4; ++i) {
        const Vec3 d = a + (b - a) * (i / 4.0) - barPoint;
        if (std::hypot(d.y(), d.z()) - r - dims.capsuleRadius(f, seg) < -squeeze) return true;
    }
    return false;
}

// Smallest grip (0..1) at which a finger's distal capsule sinks `squeeze` into the bar of
// radius `r` along the palm-frame line through `barPoint` with direction x: the fingers
// wrapped round it, not only touching it with their middle phalanges. None: no finger does.
std::optional<double> wrappingGrip(const HandDimensions& dims, Side side, const Vec3& barPoint,
                                   double r, double squeeze) {
    for (int k = 0; k <= 50; ++k) {
        const double g = 0.02 * k;
        const TrackedHand h = poseHand(dims, side, HandPose::fromGrip(Pose{}, g, 0.0));
        for (int f = 1; f < kFingerCount; ++f) {
            if (sinksIntoBar(dims, h, f, 2, barPoint, r, squeeze)) return g;
        }
    }
    return std::nullopt;
}

// The thumb held out flat in the palm's plane (flexion of its three bones).
constexpr std::array<double, 3> kThumbOut = {-0.61, 0.0, 0.0};  // -35 degrees at the base

// The share of the way (0..1) from out flat to where `grip` takes it at which the thumb reaches
// the bar of radius `r` along the palm-frame line through `barPoint` with direction x (sinks
// `squeeze` into it) or its tip comes down past the bar (a thumb wrapped behind a bar that it
// does not quite reach stops there; it does not plunge on into what holds the bar up).
double thumbShareFor(const HandDimensions& dims, Side side, const Vec3& barPoint, double r,
                     double squeeze, double grip) {
    for (int k = 0; k <= 50; ++k) {
        const double share = 0.02 * k;
        const TrackedHand h = poseHand(dims, side, powerPose(Pose{}, grip, share));
        if (h.joint(0, kTip).y() < barPoint.y() - r) return share;
        for (int seg = 0; seg < 3; ++seg) {
            if (sinksIntoBar(dims, h, 0, seg, barPoint, r, squeeze)) return share;
        }
    }
    return 1.0;
}

}  // namespace

HandPose powerPose(const Pose& palm, double grip, double thumbShare) {
    HandPose pose = HandPose::fromGrip(palm, grip, 0.0);
    const std::array<double, 3> closed = pose.fingers[0].flex;
    for (std::size_t i = 0; i < 3; ++i)
        pose.fingers[0].flex[i] = kThumbOut[i] + thumbShare * (closed[i] - kThumbOut[i]);
    return pose;
}

Pose lateralPalm(const HandDimensions& dims, Side side, const Vec3& centre, const Vec3& across,
                 const Vec3& into, double width) {
    const TrackedHand closed = poseHand(dims, side, HandPose::lateral(Pose{}, 1.0));
    const FingerJoints& index = closed.fingers[1];
    const Vec3 middle = 0.5 * (index.joints[kPip] + index.joints[kDip]);
    const Vec3 thumbward = side == Side::Right ? Vec3(Vec3::UnitX()) : Vec3(-Vec3::UnitX());
    const Vec3 gap = middle + thumbward * (dims.capsuleRadius(1, 1) + 0.5 * width);
    Vec3 away = gap - thumbward * thumbward.dot(gap);
    away.normalize();
    Mat3 local, world;
    local << thumbward, away, thumbward.cross(away);
    world << across, into, across.cross(into);
    Pose palm;
    palm.rotation = Quat(Mat3(world * local.transpose())).normalized();
    palm.position = centre - palm.rotation * gap;
    return palm;
}

PowerGrip powerGripFor(const HandDimensions& dims, Side side, const Vec3& centre,
                       const Vec3& barAxis, double diameter, double squeeze) {
    // the palm on the bar, facing down, the bar across the hand below the knuckles
    const double r = 0.5 * diameter;
    Mat3 world;
    world.col(1) = Vec3::UnitY();
    world.col(0) = (barAxis - barAxis.dot(world.col(1)) * world.col(1)).normalized();
    world.col(2) = world.col(0).cross(world.col(1));
    PowerGrip g;
    g.palm.rotation = Quat(world).normalized();
    const Vec3 barInPalm(0.0, -(0.5 * dims.palmThickness + r - squeeze),
                         dims.fingers[2].base.z() - 0.012);
    g.palm.position = centre - g.palm.rotation * barInPalm;
    g.barInPalm = barInPalm;
    g.radius = r;
    const std::optional<double> grip = wrappingGrip(dims, side, barInPalm, r, squeeze);
    g.grip = grip.value_or(1.0);
    // wrapped round it: the middle finger's tip comes down past the bar's axis (on a bar too
    // thick for the hand the curling fingertips press on its top)
    const TrackedHand closed = poseHand(dims, side, HandPose::fromGrip(Pose{}, g.grip, 0.0));
    g.fits = grip.has_value() && closed.joint(2, kTip).y() < barInPalm.y();
    g.thumbShare = thumbShareFor(dims, side, barInPalm, r, squeeze, g.grip);
    return g;
}

PowerGrip closedToFist(const HandDimensions& dims, Side side, PowerGrip g, double squeeze) {
    g.grip = 1.0;
    g.thumbShare = thumbShareFor(dims, side, g.barInPalm, g.radius, squeeze, g.grip);
    return g;
}

Pose palmForGrip(const PinchGrip& grip, const Vec3& target, const Vec3& axis,
                 const Vec3& palmFacing) {
    // palm frame: the grip axis and the palm normal (-y) made orthonormal; the same in the world
    auto frame = [](const Vec3& first, const Vec3& second) {
        Mat3 m;
        m.col(0) = first.normalized();
        m.col(1) = (second - second.dot(m.col(0)) * m.col(0)).normalized();
        m.col(2) = m.col(0).cross(m.col(1));
        return m;
    };
    const Mat3 local = frame(grip.axis, -Vec3::UnitY());
    const Mat3 world = frame(axis, palmFacing);
    Pose palm;
    palm.rotation = Quat(world * local.transpose()).normalized();
    palm.position = target - palm.rotation * grip.centre;
    return palm;
}

}  // namespace handson
