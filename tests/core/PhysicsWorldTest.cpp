#include <handson/core/PhysicsWorld.h>

#include <gtest/gtest.h>

#include <cstring>

namespace handson {
namespace {

BodyDescription part(const std::string& name, PartShape shape, double mass, const Vec3& at) {
    BodyDescription d;
    d.name = name;
    d.shape = std::make_shared<PartShape>(std::move(shape));
    d.mass = mass;
    d.pose.position = at;
    return d;
}

void run(PhysicsWorld& w, double seconds) {
    const int steps = static_cast<int>(std::lround(seconds * 240.0));
    for (int i = 0; i < steps; ++i)
        w.step(1.0 / 240.0);
}

TEST(PhysicsWorld, PartsFallAndRestOnTheBenchWithoutFloating) {
    PhysicsWorld w;
    const PartId cube = w.addPart(
        part("cube", PartShape{BoxShape{Vec3::Constant(0.025)}}, 0.2, Vec3(0.0, 0.1, 0.0)));
    const PartId ball =
        w.addPart(part("ball", PartShape{SphereShape{0.02}}, 0.1, Vec3(0.2, 0.05, 0.0)));
    // a bolt 8 mm across, 40 mm long, lying on its side
    BodyDescription boltDesc =
        part("bolt", PartShape{CylinderShape{0.004, 0.02}}, 0.1, Vec3(-0.2, 0.02, 0.0));
    boltDesc.pose.rotation = Quat(Eigen::AngleAxisd(kPi / 2, Vec3::UnitZ()));
    const PartId bolt = w.addPart(boltDesc);
    run(w, 2.0);
    // resting where the geometry says, to within a millimetre: no 4 cm default margin
    EXPECT_NEAR(w.pose(cube).position.y(), 0.025, 0.001);
    EXPECT_NEAR(w.pose(bolt).position.y(), 0.004, 0.001);
    EXPECT_NEAR(w.pose(ball).position.y(), 0.02, 0.001);
    EXPECT_LT(w.linearVelocity(cube).norm(), 0.01);
    run(w, 3.0);
    EXPECT_TRUE(w.isAsleep(cube));                         // resting parts sleep: they cost nothing
    EXPECT_NEAR(w.pose(bolt).position.y(), 0.004, 0.001);  // and nothing sinks in
}

// A part that falls off the bench comes to rest on the room's floor, where it landed, asleep,
// and says so; one set back on the bench is not on the floor; without the floor it falls on
TEST(PhysicsWorld, APartOffTheBenchComesToRestOnTheFloor) {
    PhysicsWorld w;
    const Vec3 off(1.2, 0.1, 0.0);  // beyond the bench's 0.8 m half length
    const PartId cube =
        w.addPart(part("cube", PartShape{BoxShape{Vec3::Constant(0.025)}}, 0.2, off));
    const PartId ball =
        w.addPart(part("ball", PartShape{SphereShape{0.02}}, 0.1, Vec3(0.0, 0.1, 0.0)));
    w.setVelocity(cube, Vec3(0.3, 0.0, 0.1), Vec3(0.0, 2.0, 0.0));
    run(w, 2.0);
    EXPECT_TRUE(w.onFloor(cube));
    EXPECT_FALSE(w.onFloor(ball));
    EXPECT_NEAR(w.bounds(cube).min().y(), kRoomFloorHeight, 1e-9);
    EXPECT_GT(w.pose(cube).position.x(), 1.2);  // where it landed, not back at the bench
    EXPECT_TRUE(w.isAsleep(cube));
    const double y = w.pose(cube).position.y();
    run(w, 1.0);
    EXPECT_EQ(w.pose(cube).position.y(), y);  // it stays
    Pose back;
    back.position = Vec3(0.0, 0.2, 0.2);
    w.setPose(cube, back);
    EXPECT_FALSE(w.onFloor(cube));
    run(w, 1.0);
    EXPECT_FALSE(w.onFloor(cube));
    EXPECT_NEAR(w.pose(cube).position.y(), 0.025, 0.001);  // on the bench again

    PhysicsSettings none;
    none.floor = false;
    PhysicsWorld bottomless(none);
    const PartId falls =
        bottomless.addPart(part("cube", PartShape{BoxShape{Vec3::Constant(0.025)}}, 0.2, off));
    run(bottomless, 1.0);
    EXPECT_LT(bottomless.pose(falls).position.y(), kRoomFloorHeight - 1.0);
    EXPECT_FALSE(bottomless.onFloor(falls));
}

TEST(PhysicsWorld, AStackOfBoxesHolds) {
    PhysicsWorld w;
    std::vector<PartId> boxes;
    for (int i = 0; i < 5; ++i) {
        boxes.push_back(w.addPart(part("box", PartShape{BoxShape{Vec3(0.03, 0.02, 0.03)}}, 0.3,
                                       Vec3(0.0, 0.02 + 0.04 * i + 0.0005 * i, 0.0))));
    }
    run(w, 3.0);
    for (int i = 0; i < 5; ++i) {
        const Vec3 p = w.pose(boxes[static_cast<std::size_t>(i)]).position;
        EXPECT_NEAR(p.y(), 0.02 + 0.04 * i, 0.002) << "box " << i;
        // standing: a collapsing stack would slide by centimetres (boxes are 6 cm across)
        EXPECT_LT(std::hypot(p.x(), p.z()), 0.01) << "box " << i;
    }
}

TEST(PhysicsWorld, ForcesVelocitiesAndGravity) {
    PhysicsWorld w;
    const PartId p = w.addPart(part("p", PartShape{SphereShape{0.02}}, 0.5, Vec3(0.0, 0.5, 0.0)));
    w.setGravityEnabled(p, false);
    run(w, 0.5);
    EXPECT_NEAR(w.pose(p).position.y(), 0.5, 1e-12);  // floats when gravity is off
    // F = m a: 1 N on 0.5 kg for one step of 1/240 s
    w.applyForce(p, Vec3(1.0, 0.0, 0.0), w.pose(p).position);
    w.step(1.0 / 240.0);
    EXPECT_NEAR(w.linearVelocity(p).x(), 2.0 / 240.0, 1e-9);
    // an off-centre force also spins it
    w.applyForce(p, Vec3(0.0, 0.0, 1.0), w.pose(p).position + Vec3(0.02, 0.0, 0.0));
    w.step(1.0 / 240.0);
    EXPECT_GT(w.angularVelocity(p).norm(), 0.1);
    w.setVelocity(p, Vec3(0.0, 0.3, 0.0), Vec3::Zero());
    EXPECT_NEAR(w.linearVelocity(p).y(), 0.3, 1e-12);
    w.setGravityEnabled(p, true);
    w.step(1.0 / 240.0);
    EXPECT_LT(w.linearVelocity(p).y(), 0.3);
    EXPECT_THROW(w.addPart(BodyDescription{}), std::invalid_argument);
}

TEST(PhysicsWorld, OffCentreShapesTurnAboutTheirCentreOfMass) {
    // an L bracket: the part frame is not its centre of mass, the pose still is the part frame's
    auto arm = std::make_shared<PartShape>(PartShape{BoxShape{Vec3(0.04, 0.005, 0.01)}});
    auto leg = std::make_shared<PartShape>(PartShape{BoxShape{Vec3(0.005, 0.03, 0.01)}});
    Pose armPose;
    armPose.position = Vec3(0.035, -0.025, 0.0);
    PhysicsWorld w;
    const PartId id =
        w.addPart(part("bracket", PartShape{CompoundShape{{{armPose, arm}, {Pose{}, leg}}}}, 0.2,
                       Vec3(0.0, 0.2, 0.0)));
    EXPECT_LT((w.pose(id).position - Vec3(0.0, 0.2, 0.0)).norm(), 1e-12);
    run(w, 2.0);
    // it lands on the arm's face: arm bottom at y = 0
    const Pose rest = w.pose(id);
    EXPECT_NEAR(rest.position.y(), 0.025 + 0.005, 0.002);
}

TEST(PhysicsWorld, SameInputsGiveBitIdenticalTrajectories) {
    auto simulate = [] {
        PhysicsWorld w;
        std::vector<Vec3> trajectory;
        for (int i = 0; i < 6; ++i) {
            w.addPart(part("c", PartShape{BoxShape{Vec3::Constant(0.02)}}, 0.2,
                           Vec3(0.01 * i, 0.05 + 0.045 * i, 0.003 * i)));
        }
        for (int s = 0; s < 480; ++s) {
            w.step(1.0 / 240.0);
            for (int i = 0; i < w.partCount(); ++i)
                trajectory.push_back(w.pose(i).position);
        }
        return trajectory;
    };
    const auto a = simulate();
    const auto b = simulate();
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)), 0);
}

TEST(PhysicsWorld, AFullWorldRefusesTheNextPartInsteadOfCrashing) {
    // Bullet's sweep-and-prune holds 16,384 handles and crashes beyond them
    PhysicsWorld w;
    const auto shape = std::make_shared<PartShape>(PartShape{BoxShape{Vec3::Constant(0.01)}});
    int added = 0;
    try {
        for (; added < PhysicsWorld::kMaxBodies + 10; ++added) {
            BodyDescription d;
            d.name = "p" + std::to_string(added);
            d.shape = shape;
            d.mass = 0.01;
            d.pose.position = Vec3(0.03 * (added % 200) - 3.0, 0.01, 0.03 * (added / 200) - 3.0);
            w.addPart(d);
        }
        FAIL() << "no part was refused";
    } catch (const std::length_error& e) {
        EXPECT_NE(std::string(e.what()).find("full"), std::string::npos) << e.what();
    }
    EXPECT_GE(added, PhysicsWorld::kMaxBodies - 2);
    EXPECT_LT(added, PhysicsWorld::kMaxBodies);
    w.step(1.0 / 240.0);  // and the world still steps
}

TEST(PhysicsWorld, ACopyTakenAsItsCachesAreRenewedStepsExactlyAsTheWorldDoes) {
    // a stack of boxes still settling and a ball rolling into it: contacts, warm starts, sleep
    PhysicsWorld world;
    BodyDescription box;
    box.shape = std::make_shared<PartShape>(PartShape{BoxShape{Vec3(0.02, 0.02, 0.02)}});
    box.mass = 0.3;
    for (int i = 0; i < 4; ++i) {
        box.pose.position = Vec3(0.001 * i, 0.021 + 0.041 * i, 0.0);
        world.addPart(box);
    }
    BodyDescription ball;
    ball.shape = std::make_shared<PartShape>(PartShape{SphereShape{0.015}});
    ball.mass = 0.1;
    ball.pose.position = Vec3(-0.2, 0.016, 0.0);
    const PartId b = world.addPart(ball);
    // a pin (a hull: polyhedral contacts) lying across the bench, let through the top box
    BodyDescription pin;
    pin.shape = std::make_shared<PartShape>(PartShape{CylinderShape{0.004, 0.03}});
    pin.mass = 0.02;
    pin.pose.position = Vec3(0.1, 0.005, 0.05);
    pin.pose.rotation = Quat(Eigen::AngleAxisd(0.5 * kPi, Vec3::UnitZ()));
    const PartId p = world.addPart(pin);
    world.setPassThrough(p, 3, true);
    world.setVelocity(b, Vec3(0.6, 0.0, 0.0), Vec3::Zero());
    for (int i = 0; i < 40; ++i)
        world.step(1.0 / 900.0);
    world.renewCaches();
    PhysicsWorld copy(world);
    for (int i = 0; i < 900; ++i) {
        world.step(1.0 / 900.0);
        copy.step(1.0 / 900.0);
        for (PartId k = 0; k < world.partCount(); ++k) {
            const Pose a = world.pose(k);
            const Pose c = copy.pose(k);
            ASSERT_EQ(std::memcmp(a.position.data(), c.position.data(), sizeof(double) * 3), 0)
                << "part " << k << " at step " << i;
            ASSERT_EQ(std::memcmp(a.rotation.coeffs().data(), c.rotation.coeffs().data(),
                                  sizeof(double) * 4),
                      0)
                << "part " << k << " at step " << i;
            ASSERT_EQ(world.isAsleep(k), copy.isAsleep(k));
            ASSERT_EQ(world.supported(k), copy.supported(k));
        }
    }
    // the ball reached the stack: something moved
    EXPECT_GT(world.pose(b).position.x(), -0.1);
}

}  // namespace
}  // namespace handson
