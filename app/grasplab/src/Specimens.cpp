#include "Specimens.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace handson::grasplab {

namespace {

constexpr double kSteel = 7850.0;       // kg/m^3
constexpr double kStandHeight = 0.04;   // m: the fingers fit under a part on a stand
constexpr double kWidestPinch = 0.085;  // m: the open pinch of the default hand, pads apart

PartShape box(const Vec3& half) {
    return PartShape{BoxShape{half}};
}
PartShape cylinder(double radius, double halfHeight) {
    return PartShape{CylinderShape{radius, halfHeight}};
}

// A prism of `sides` sides about y (a flat facing -x when `flatDown` is false), across-flats
// `acrossFlats`, from y = y0 to y1.
PartShape prismShape(int sides, double acrossFlats, double y0, double y1, double phase) {
    const double r = 0.5 * acrossFlats / std::cos(kPi / sides);
    std::vector<Vec3> points;
    for (int k = 0; k < sides; ++k) {
        const double a = phase + 2.0 * kPi * k / sides;
        points.emplace_back(r * std::cos(a), y0, r * std::sin(a));
        points.emplace_back(r * std::cos(a), y1, r * std::sin(a));
    }
    return PartShape{ConvexHullShape::fromPoints(points)};
}

// A flat ring about y: `segments` convex blocks between radii r0 and r1, thickness t.
PartShape ring(double r0, double r1, double t, int segments = 16) {
    CompoundShape c;
    for (int k = 0; k < segments; ++k) {
        const double a0 = 2.0 * kPi * k / segments, a1 = 2.0 * kPi * (k + 1) / segments;
        std::vector<Vec3> points;
        for (double a : {a0, a1}) {
            for (double r : {r0, r1 / std::cos(kPi / segments)}) {
                points.emplace_back(r * std::cos(a), -0.5 * t, r * std::sin(a));
                points.emplace_back(r * std::cos(a), 0.5 * t, r * std::sin(a));
            }
        }
        c.children.emplace_back(
            Pose{}, std::make_shared<PartShape>(PartShape{ConvexHullShape::fromPoints(points)}));
    }
    return PartShape{std::move(c)};
}

Pose at(const Vec3& p, const Quat& q = Quat::Identity()) {
    Pose pose;
    pose.position = p;
    pose.rotation = q;
    return pose;
}

const Quat kLyingAlongZ(Eigen::AngleAxisd(kPi / 2, Vec3::UnitX()));  // the part's y along z

HandGrip pinch(Side side, const Vec3& centre, const Vec3& axis, double width,
               const Vec3& facing = -Vec3::UnitY(), const Vec3& approach = Vec3::UnitY()) {
    HandGrip g;
    g.kind = HandGrip::Kind::Pinch;
    g.side = side;
    g.centre = centre;
    g.axis = axis.normalized();
    g.palmFacing = facing.normalized();
    g.approach = approach.normalized();
    g.width = width;
    return g;
}

// A tripod: the middle finger's pad beside the index's, both against the thumb (a cube or a
// standing cylinder; round a ball the middle finger's pad does not reach it). It needs a part
// wide enough for the middle pad to reach it beside the index (50 mm: this hand spreads its
// fingers 2 cm apart and does not draw them together), and no wider than the pinch.
HandGrip tripod(HandGrip g) {
    g.tripod = true;
    return g;
}
bool tripodSize(double s) {
    return s >= 0.05 && s <= kWidestPinch;
}

HandGrip power(Side side, const Vec3& centre, const Vec3& barAxis, double diameter) {
    HandGrip g;
    g.kind = HandGrip::Kind::Power;
    g.side = side;
    g.centre = centre;
    g.axis = barAxis.normalized();
    g.width = diameter;
    g.approach = Vec3::UnitY();
    return g;
}

HandGrip press(Side side, const Vec3& point, const Vec3& normal) {
    HandGrip g;
    g.kind = HandGrip::Kind::Press;
    g.side = side;
    g.centre = point;
    g.axis = normal.normalized();
    g.approach = normal.normalized();
    return g;
}

// Both palms on the part's +-x faces at half-width `half`, height `y` (part frame).
std::vector<HandGrip> pressBoth(double half, double y = 0.0) {
    return {press(Side::Left, Vec3(-half, y, 0.0), -Vec3::UnitX()),
            press(Side::Right, Vec3(half, y, 0.0), Vec3::UnitX())};
}

// A vertical pinch (thumb below, index above) at the rim point `rim` of a flat part lying in
// the part's xz plane: the hand comes from outside, its palm facing the part's centre.
HandGrip rimPinch(Side side, const Vec3& rim, double thickness) {
    Vec3 out(rim.x(), 0.0, rim.z());
    out.normalize();
    return pinch(side, rim, Vec3::UnitY(), thickness, -out, out);
}

// A flat part `t` thick and `s` across, `shape`, on `stand` under its centre: one hand pinches
// its +x rim (up to 10 cm across), two hands both rims `twoHandInset` inside the edge (from
// 15 cm).
void flatOnStand(Specimen& sp, PartShape shape, PartShape stand, double s, double t,
                 GraspType grasp, double twoHandInset) {
    sp.shape = std::move(shape);
    sp.stands.push_back({std::move(stand), at(Vec3(0, 0.5 * kStandHeight, 0))});
    sp.standHeight = kStandHeight;
    sp.pose = at(Vec3(0, kStandHeight + 0.5 * t, 0));
    if (grasp == GraspType::Pinch && s <= 0.1)
        sp.grips = {rimPinch(Side::Right, Vec3(0.5 * s - 0.006, 0, 0), t)};
    if (grasp == GraspType::TwoHand && s >= 0.15)
        sp.grips = {rimPinch(Side::Left, Vec3(-0.5 * s + twoHandInset, 0, 0), t),
                    rimPinch(Side::Right, Vec3(0.5 * s - twoHandInset, 0, 0), t)};
}

}  // namespace

std::vector<double> familySizes(Family family) {
    switch (family) {
        case Family::Box:
            return {0.005, 0.02, 0.05, 0.15, 0.3};
        case Family::Cylinder:
            return {0.004, 0.012, 0.03, 0.06, 0.12};
        case Family::Sphere:
            return {0.004, 0.012, 0.03, 0.06, 0.2};
        case Family::HexBolt:
            return {0.003, 0.005, 0.008, 0.012};
        case Family::Washer:
            return {0.008, 0.016, 0.024, 0.04};
        case Family::Plate:
            return {0.03, 0.08, 0.2, 0.4};
        case Family::Shaft:
            return {0.05, 0.15, 0.3, 0.6};
        case Family::Disc:
            return {0.03, 0.08, 0.15, 0.3};
        case Family::Ring:
            return {0.03, 0.06, 0.1};
        case Family::Handle:
            return {0.08, 0.12, 0.2};
    }
    return {};
}

std::vector<GraspType> graspTypesFor(Family family, double size) {
    std::vector<GraspType> types;
    for (GraspType g : kGraspTypes) {
        if (!makeSpecimen(family, size, g).grips.empty()) types.push_back(g);
    }
    return types;
}

Specimen makeSpecimen(Family family, double s, GraspType grasp) {
    Specimen sp;
    const bool pinchType = grasp == GraspType::Pinch;
    const bool twoHands = grasp == GraspType::TwoHand;
    switch (family) {
        case Family::Box: {  // a cube of edge s on the bench
            sp.shape = box(Vec3::Constant(0.5 * s));
            sp.pose = at(Vec3(0, 0.5 * s, 0));
            // a small cube is pinched low, where the pads reach it above the bench
            const double y = s < 0.02 ? -0.15 * s : 0.0;
            const HandGrip across = pinch(Side::Right, Vec3(0, y, 0), Vec3::UnitX(), s);
            if (pinchType && s <= kWidestPinch) sp.grips = {across};
            if (grasp == GraspType::Tripod && tripodSize(s)) sp.grips = {tripod(across)};
            if (twoHands && s >= 0.1) sp.grips = pressBoth(0.5 * s);
            break;
        }
        case Family::Cylinder: {  // standing, diameter s, height max(1.5 s, 1 cm)
            const double h = std::max(1.5 * s, 0.01);
            sp.shape = cylinder(0.5 * s, 0.5 * h);
            sp.pose = at(Vec3(0, 0.5 * h, 0));
            // pinched in the upper half, where the fingers meet it from above
            const HandGrip across = pinch(Side::Right, Vec3(0, 0.2 * h, 0), Vec3::UnitX(), s);
            if (pinchType && s <= kWidestPinch) sp.grips = {across};
            if (grasp == GraspType::Tripod && tripodSize(s)) sp.grips = {tripod(across)};
            if (twoHands && s >= 0.1) sp.grips = pressBoth(0.5 * s);
            break;
        }
        case Family::Sphere: {  // a ball of diameter s, on a ring stand if it is small enough to
                                // roll
            sp.shape = PartShape{SphereShape{0.5 * s}};
            sp.pose = at(Vec3(0, 0.5 * s, 0));
            if (pinchType && s <= kWidestPinch)
                sp.grips = {
                    pinch(Side::Right, Vec3(0, s < 0.02 ? -0.1 * s : 0.0, 0), Vec3::UnitX(), s)};
            if (twoHands && s >= 0.1) sp.grips = pressBoth(0.5 * s);
            break;
        }
        case Family::HexBolt: {  // shank diameter s, length 4 s, hex head 1.7 s across flats
            const double shank = 4.0 * s, head = 0.7 * s, flats = 1.7 * s;
            CompoundShape c;
            c.children.emplace_back(at(Vec3(0, 0.5 * shank, 0)),
                                    std::make_shared<PartShape>(cylinder(0.5 * s, 0.5 * shank)));
            c.children.emplace_back(
                Pose{}, std::make_shared<PartShape>(prismShape(6, flats, -head, 0.0, 0.0)));
            sp.shape = PartShape{std::move(c)};
            // lying, its axis along z, a flat of the head down
            const Quat lying = kLyingAlongZ;
            sp.pose = at(Vec3(0, 0.5 * flats, -0.5 * shank), lying);
            // the shank's middle, across the shank (the part's x after lying is world x)
            if (pinchType) {
                sp.grips = {pinch(Side::Right, Vec3(0, 0.5 * shank, 0),
                                  lying.conjugate() * Vec3::UnitX(), s)};
                sp.grips[0].palmFacing = lying.conjugate() * -Vec3::UnitY();
                sp.grips[0].approach = lying.conjugate() * Vec3::UnitY();
            }
            break;
        }
        case Family::Washer: {  // outer diameter s, hole 0.5 s, thickness 0.15 s (>= 1.5 mm)
            const double t = std::max(0.15 * s, 0.0015);
            sp.shape = ring(0.25 * s, 0.5 * s, t);
            sp.pose = at(Vec3(0, 0.5 * t, 0));
            // lying on the bench, pinched across its outer rim
            if (pinchType) sp.grips = {pinch(Side::Right, Vec3::Zero(), Vec3::UnitX(), s)};
            break;
        }
        case Family::Plate: {  // s x s, thickness 2 % of s (>= 2 mm), on a stand
            const double t = std::max(0.02 * s, 0.002);
            if (grasp == GraspType::Lateral) {
                // a key pinch of its rim: the index's side under it 8 mm in from the edge, the
                // thumb on top, the hand turned thumb up beside it; on a stand tall enough for
                // the curled fingers below the index (6 cm), and narrow enough to leave the
                // index's width free under the rim
                constexpr double kInset = 0.008, kLateralStand = 0.09;
                const double standHalf = 0.12 * s;
                if (0.5 * s - standHalf < kInset + 0.0095 || s > 0.1) break;
                sp.shape = box(Vec3(0.5 * s, 0.5 * t, 0.5 * s));
                sp.stands.push_back({box(Vec3(standHalf, 0.5 * kLateralStand, standHalf)),
                                     at(Vec3(0, 0.5 * kLateralStand, 0))});
                sp.standHeight = kLateralStand;
                sp.pose = at(Vec3(0, kLateralStand + 0.5 * t, 0));
                HandGrip g;
                g.kind = HandGrip::Kind::Lateral;
                g.side = Side::Right;
                g.centre = Vec3(0.5 * s - kInset, 0, 0);
                g.axis = Vec3::UnitY();
                g.approach = Vec3::UnitX();
                g.width = t;
                sp.grips = {g};
                break;
            }
            flatOnStand(sp, box(Vec3(0.5 * s, 0.5 * t, 0.5 * s)),
                        box(Vec3(0.12 * s, 0.5 * kStandHeight, 0.12 * s)), s, t, grasp, 0.006);
            break;
        }
        case Family::Shaft: {  // length s, diameter 5 % of s (5 to 30 mm), on two stands
            const double d = std::clamp(0.05 * s, 0.005, 0.03);
            sp.shape = cylinder(0.5 * d, 0.5 * s);
            // lying along x (across the user), so that the carry along -z moves it sideways, on
            // a block under either end
            for (double x : {-0.4 * s, 0.4 * s}) {
                sp.stands.push_back({box(Vec3(0.01, 0.5 * kStandHeight, 0.02)),
                                     at(Vec3(x, 0.5 * kStandHeight, 0))});
            }
            sp.standHeight = kStandHeight;
            const Quat alongX(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));
            sp.pose = at(Vec3(0, kStandHeight + 0.5 * d, 0), alongX);
            // the part's y is world x: a pinch across it is along world z
            const Vec3 acrossZ = alongX.conjugate() * Vec3::UnitZ();
            const Vec3 down = alongX.conjugate() * -Vec3::UnitY();
            const Vec3 up = alongX.conjugate() * Vec3::UnitY();
            if (pinchType && s <= 0.3) {
                sp.grips = {pinch(Side::Right, Vec3::Zero(), acrossZ, d, down, up)};
            }
            if (grasp == GraspType::Power && d >= 0.015)
                sp.grips = {power(Side::Right, Vec3::Zero(), Vec3::UnitY(), d)};
            if (twoHands && s >= 0.3) {
                if (d >= 0.015) {
                    sp.grips = {power(Side::Left, Vec3(0, -0.2 * s, 0), Vec3::UnitY(), d),
                                power(Side::Right, Vec3(0, 0.2 * s, 0), Vec3::UnitY(), d)};
                } else {
                    sp.grips = {pinch(Side::Left, Vec3(0, -0.2 * s, 0), acrossZ, d, down, up),
                                pinch(Side::Right, Vec3(0, 0.2 * s, 0), acrossZ, d, down, up)};
                }
            }
            break;
        }
        case Family::Disc: {  // diameter s, thickness 15 % of s, on a stand
            const double t = 0.15 * s;
            flatOnStand(sp, cylinder(0.5 * s, 0.5 * t), cylinder(0.2 * s, 0.5 * kStandHeight), s, t,
                        grasp, 0.008);
            break;
        }
        case Family::Ring: {  // outer diameter s, a tube 15 % of s wide and high, on the bench
            const double w = 0.15 * s;
            sp.shape = ring(0.5 * s - w, 0.5 * s, w);
            sp.pose = at(Vec3(0, 0.5 * w, 0));
            // across the rim: thumb outside, index in the hole
            if (pinchType) {
                sp.grips = {pinch(Side::Right, Vec3(0.5 * s - 0.5 * w, 0, 0), -Vec3::UnitX(), w)};
                sp.grips[0].closeAbout = 1.0;  // the hole is no wider than the open pinch
            }
            break;
        }
        case Family::Handle: {  // a bar s long, 22 mm across, on two posts 45 mm high, on a base
            const double d = 0.022, post = 0.045, base = 0.01;
            CompoundShape c;
            c.children.emplace_back(
                at(Vec3(0, 0.5 * base, 0)),
                std::make_shared<PartShape>(box(Vec3(0.5 * s + 0.01, 0.5 * base, 0.02))));
            for (double x : {-0.5 * s, 0.5 * s}) {
                c.children.emplace_back(
                    at(Vec3(x, base + 0.5 * post, 0)),
                    std::make_shared<PartShape>(box(Vec3(0.008, 0.5 * post, 0.008))));
            }
            const Quat alongX(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));
            c.children.emplace_back(at(Vec3(0, base + post, 0), alongX),
                                    std::make_shared<PartShape>(cylinder(0.5 * d, 0.5 * s)));
            sp.shape = PartShape{std::move(c)};
            sp.pose = at(Vec3::Zero());
            const Vec3 bar(0, base + post, 0);
            if (pinchType) sp.grips = {pinch(Side::Right, bar, Vec3::UnitZ(), d)};
            if (grasp == GraspType::Power && s >= 0.1)
                sp.grips = {power(Side::Right, bar, Vec3::UnitX(), d)};
            if (grasp == GraspType::Hook && s >= 0.1) {
                sp.grips = {power(Side::Right, bar, Vec3::UnitX(), d)};
                sp.grips[0].kind = HandGrip::Kind::Hook;
            }
            break;
        }
    }
    sp.referenceMass = kSteel * sp.shape.volume();
    return sp;
}

}  // namespace handson::grasplab
