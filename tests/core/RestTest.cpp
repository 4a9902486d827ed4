// A part set down on a flat bench stays where it is (issue 14): every primitive lying and
// standing, long and small, light and heavy, moves less than 1 mm in 30 s with no hand.

#include <handson/core/PhysicsWorld.h>

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace handson {
namespace {

struct Resting {
    std::string name;
    PartShape shape;
    double mass;
    Pose pose;
};

Pose at(double y, const Quat& q = Quat::Identity()) {
    Pose p;
    p.position = Vec3(0.0, y, 0.0);
    p.rotation = q;
    return p;
}

const Quat kLying(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));  // the part's y along world x

std::vector<Resting> restingParts() {
    std::vector<Resting> parts;
    // long lying cylinders: the 600 x 20 mm one sank 12-15 mm into the bench in 0.3 s
    for (double length : {0.05, 0.15, 0.3, 0.6}) {
        for (double diameter : {0.005, 0.02, 0.03}) {
            for (double mass : {0.01, 1.0, 5.0}) {
                parts.push_back({"cylinder " + std::to_string(length) + " x " +
                                     std::to_string(diameter) + " lying, " + std::to_string(mass) +
                                     " kg",
                                 PartShape{CylinderShape{0.5 * diameter, 0.5 * length}}, mass,
                                 at(0.5 * diameter, kLying)});
            }
        }
    }
    // rods and capsules lying: they rolled away by themselves
    for (double length : {0.05, 0.3}) {
        parts.push_back({"capsule " + std::to_string(length) + " lying",
                         PartShape{CapsuleShape{0.008, 0.5 * length}}, 0.2, at(0.008, kLying)});
    }
    parts.push_back({"ball 4 mm", PartShape{SphereShape{0.002}}, 0.002, at(0.002)});
    parts.push_back({"ball 60 mm", PartShape{SphereShape{0.03}}, 0.9, at(0.03)});
    parts.push_back(
        {"cylinder standing 4 mm", PartShape{CylinderShape{0.002, 0.005}}, 0.002, at(0.005)});
    parts.push_back({"disc 300 mm", PartShape{CylinderShape{0.15, 0.0225}}, 10.0, at(0.0225)});
    parts.push_back(
        {"plate 400 x 8 mm", PartShape{BoxShape{Vec3(0.2, 0.004, 0.2)}}, 10.0, at(0.004)});
    parts.push_back({"box 5 mm", PartShape{BoxShape{Vec3::Constant(0.0025)}}, 0.002, at(0.0025)});
    parts.push_back({"hull hexagon lying", PartShape{ConvexHullShape::fromPoints([] {
                         std::vector<Vec3> p;
                         for (int k = 0; k < 6; ++k) {
                             const double a = kPi / 3.0 * k;
                             for (double z : {-0.1, 0.1})
                                 p.emplace_back(0.01 * std::cos(a), 0.01 * std::sin(a), z);
                         }
                         return p;
                     }())},
                     0.3, at(0.01 * std::sin(kPi / 3.0))});
    return parts;
}

TEST(Rest, EveryPrimitiveSetDownOnTheBenchMovesLessThanAMillimetreIn30Seconds) {
    for (const Resting& r : restingParts()) {
        PhysicsWorld w;
        BodyDescription d;
        d.name = r.name;
        d.shape = std::make_shared<PartShape>(r.shape);
        d.mass = r.mass;
        d.pose = r.pose;
        const PartId id = w.addPart(d);
        double worst = 0.0;
        for (int i = 0; i < 30 * 240; ++i) {
            w.step(1.0 / 240.0);
            worst = std::max(worst, (w.pose(id).position - r.pose.position).norm());
        }
        EXPECT_LT(worst, 0.001) << r.name << ": moved " << worst * 1000.0 << " mm";
        EXPECT_LT(w.pose(id).rotation.angularDistance(r.pose.rotation), 0.02) << r.name;
    }
}

// Set down with a little sideways speed (a hand lets go while moving), a lying rod stops
// instead of rolling on.
TEST(Rest, ARodOrBallSetDownMovingStopsRollingWithinTenCentimetres) {
    for (const PartShape& shape :
         {PartShape{CapsuleShape{0.008, 0.1}}, PartShape{CylinderShape{0.008, 0.1}},
          PartShape{SphereShape{0.02}}}) {
        PhysicsWorld w;
        BodyDescription d;
        d.name = "rod";
        d.shape = std::make_shared<PartShape>(shape);
        d.mass = 0.2;
        const double radius = std::holds_alternative<SphereShape>(shape.geometry) ? 0.02 : 0.008;
        d.pose = at(radius, kLying);
        const PartId id = w.addPart(d);
        w.setVelocity(id, Vec3(0.0, 0.0, 0.1), Vec3(0.1 / radius, 0.0, 0.0));  // rolling along z
        for (int i = 0; i < 10 * 240; ++i)
            w.step(1.0 / 240.0);
        EXPECT_LT(std::abs(w.pose(id).position.z()), 0.1);  // rolled on for ever before
        EXPECT_LT(w.linearVelocity(id).norm(), 0.002);
    }
}

}  // namespace
}  // namespace handson
