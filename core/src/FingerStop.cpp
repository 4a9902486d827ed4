#include <handson/core/FingerStop.h>
#include <handson/core/SurfaceIndex.h>

#include <algorithm>
#include <cmath>

namespace handson {

namespace {

constexpr int kIterations = 4;            // turns per bone at most
constexpr double kMaxTurn = 0.5;          // rad per turn
constexpr double kLeastLeverShare = 0.3;  // a turn that moves the point out slower: searched
constexpr double kSearchStep = 0.15;      // rad (8.6 degrees)
constexpr int kSearchSteps = 8;           // up to 69 degrees either way
constexpr std::array<double, 5> kAlong{0.2, 0.4, 0.6, 0.8, 1.0};

struct Deepest {
    double gap = 0.0;  // m, the capsule's surface to the part's; negative inside
    Vec3 point = Vec3::Zero();
    Vec3 local = Vec3::Zero();
};

// The deepest point of a bone's capsule in the part (its axis points beyond the start joint)
Deepest deepestPoint(const PartModel& part, const Transform& toLocal, const Pose& bone,
                     const BoneShape& shape) {
    Deepest out;
    const Vec3 axis = shape.length * (bone.rotation * Vec3::UnitZ());
    for (double t : kAlong) {
        const Vec3 x = bone.position + t * axis;
        const Vec3 local = toLocal * x;
        if (part.localBounds.exteriorDistance(local) > shape.radius) continue;
        const double gap = part.shape->signedDistanceBelow(local, shape.radius) - shape.radius;
        if (gap < out.gap) out = {gap, x, local};
    }
    return out;
}

// Turns bone `b` and the bones beyond it on its finger by `r` about `pivot`
void turnFinger(SkeletonPose& pose, int b, const Vec3& pivot, const Quat& r) {
    const int last = boneIndex(boneFinger(b), 2);
    for (int c = b; c <= last; ++c) {
        Pose& p = pose.bones[static_cast<std::size_t>(c)];
        p.position = pivot + r * (p.position - pivot);
        p.rotation = (r * p.rotation).normalized();
    }
}

}  // namespace

int stopFingersAt(const HandModel& hand, const PartModel& part, const Pose& at, double depth,
                  SkeletonPose& pose) {
    if (!part.shape || !part.surface) return 0;
    const Transform toWorld = at.toTransform();
    const Transform toLocal = toWorld.inverse();
    const Mat3 rotation = toWorld.linear();
    const SurfaceSamples& samples = part.surface->samples();
    int turns = 0;
    for (int f = 0; f < kFingerCount; ++f) {
        for (int seg = 0; seg < 3; ++seg) {
            const int b = boneIndex(f, seg);
            if (!isCapsuleBone(b)) continue;
            const BoneShape& shape = hand.boneShapes[b];
            for (int k = 0; k < kIterations; ++k) {
                const Pose bone = pose.bones[static_cast<std::size_t>(b)];
                const Deepest d = deepestPoint(part, toLocal, bone, shape);
                if (d.gap >= -depth) break;
                // a finger turns about its flexion axis (the bone frame's x: across the hand)
                const Vec3 flexion = bone.rotation * Vec3::UnitX();
                const Vec3 lever = d.point - bone.position;
                const double length = lever.norm();
                if (length < 1e-6) break;
                // m/rad: how fast a turn moves the deepest point out along the nearest normal
                double rate = 0.0;
                const std::optional<int> q = part.surface->nearestWithin(
                    d.local, std::abs(d.gap) + shape.radius + 2.0 * samples.spacing);
                if (q) {
                    const Vec3 n = rotation * samples.normals[static_cast<std::size_t>(*q)];
                    rate = n.dot(flexion.cross(lever));
                }
                if (std::abs(rate) >= kLeastLeverShare * length) {
                    const double theta =
                        std::clamp((-d.gap - 0.5 * depth) / rate, -kMaxTurn, kMaxTurn);
                    turnFinger(pose, b, bone.position, Quat(Eigen::AngleAxisd(theta, flexion)));
                    ++turns;
                    continue;
                }
                // the nearest face is no way out by turning (a fingertip pushed into a face
                // along its length, near an edge): the least turn either way that brings it out
                // (or the one that brings it furthest out), in steps
                // (each sign's steps grow: its first that brings the bone out is its least)
                double best = 0.0, bestGap = d.gap;
                bool out = false;
                for (double sign : {1.0, -1.0}) {
                    for (int step = 1; step <= kSearchSteps; ++step) {
                        const double theta = sign * kSearchStep * step;
                        if (out && std::abs(theta) >= std::abs(best)) break;
                        // the bone turned about its own start: only its rotation changes
                        Pose turned = bone;
                        turned.rotation =
                            (Quat(Eigen::AngleAxisd(theta, flexion)) * bone.rotation).normalized();
                        const double g = deepestPoint(part, toLocal, turned, shape).gap;
                        if (g >= -depth) {
                            best = theta;
                            out = true;
                            break;
                        }
                        if (!out && g > bestGap) {
                            best = theta;
                            bestGap = g;
                        }
                    }
                }
                if (best != 0.0) {
                    turnFinger(pose, b, bone.position, Quat(Eigen::AngleAxisd(best, flexion)));
                    ++turns;
                }
                break;
            }
        }
    }
    return turns;
}

}  // namespace handson
