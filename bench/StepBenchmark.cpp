// The whole simulation step (skinning, particles, proximity, contacts, grasp, Bullet) with a
// flat hand pressed onto a part, in scenes of 1 to 200 parts, against the baseline a user of a
// general-purpose engine would build: every particle a (kinematic) Bullet sphere body.
// Targets: under 0.5 ms a step with 1,088 particles touching and 100 parts, and at least 5x
// faster than the baseline. Arguments: particles, parts, samples per part.

#include <handson/core/HandScript.h>
#include <handson/core/Simulation.h>

#include <benchmark/benchmark.h>
#include <btBulletDynamicsCommon.h>

#include <map>

namespace handson {
namespace {

constexpr double kDt = 1.0 / 240.0;
constexpr double kPressed = 0.15;  // half size of the part the hand presses on

// Hand models by particle and vertex count, built once.
std::shared_ptr<const HandModel> model(int particles) {
    static std::map<int, std::shared_ptr<const HandModel>> cache;
    auto& m = cache[particles];
    if (!m) {
        HandSettings s;
        s.particleCount = particles;
        s.skinVertexCount = std::max(2161, particles + 200);
        m = HandModel::build(s, Side::Right, HandDimensions::defaultAdult());
    }
    return m;
}

// A flat hand, palm down, pressing 4 mm into the top of a wide box at the origin.
HandFrame pressingHand(double t) {
    Mat3 r;
    r.col(1) = Vec3::UnitY();
    r.col(2) = -Vec3::UnitZ();
    r.col(0) = r.col(1).cross(r.col(2));
    Pose palm;
    // the palm's skin is ~13 mm below its centre; the particles reach 4 mm further
    palm.position = Vec3(0.0, 2 * kPressed + 0.013 - 0.002, 0.02);
    palm.rotation = Quat(r);
    HandFrame f;
    f.timestamp = t;
    f.right = poseHand(HandDimensions::defaultAdult(), Side::Right, HandPose::fromGrip(palm, 0.0));
    return f;
}

// Sample spacing that gives about `samples` points on a cube of half size h.
double spacingFor(double h, int samples) {
    return std::sqrt(24.0 * h * h / samples);
}

// Places for up to ~300 small parts on the bench, around the pressed one.
Vec3 slot(int i) {
    int k = 0;
    for (double z = -0.4; z <= 0.4; z += 0.06) {
        for (double x = -0.75; x <= 0.75; x += 0.06) {
            if (std::abs(x) < 0.2 && std::abs(z) < 0.2) continue;
            if (++k == i) return Vec3(x, 0.02, z);
        }
    }
    return Vec3(0.0, 0.02 + 0.05 * i, -0.4);  // beyond the grid: stacked (not reached below 300)
}

struct Scene {
    std::unique_ptr<Simulation> sim;
    double time = 0.0;
};

Scene buildScene(int particles, int parts, int samples) {
    HandSettings settings;
    settings.particleCount = particles;
    Scene scene;
    scene.sim = std::make_unique<Simulation>(settings);
    scene.sim->setHandModel(model(particles));
    BodyDescription pressed;
    pressed.name = "pressed";
    pressed.shape = std::make_shared<PartShape>(PartShape{BoxShape{Vec3::Constant(kPressed)}});
    pressed.mass = 200.0;  // an engine block: the hand does not shove it away
    pressed.pose.position = Vec3(0.0, kPressed, 0.0);
    scene.sim->addPart(pressed, spacingFor(kPressed, samples));
    // the others: small boxes in rows on the bench, asleep once settled, one shared shape
    auto small = std::make_shared<PartShape>(PartShape{BoxShape{Vec3::Constant(0.02)}});
    for (int i = 1; i < parts; ++i) {
        BodyDescription d;
        d.name = "part";
        d.shape = small;
        d.mass = 0.2;
        d.pose.position = slot(i);
        scene.sim->addPart(d, spacingFor(0.02, samples));
    }
    // settle: the parts fall asleep, the hand presses in
    for (int i = 0; i < 1200; ++i)
        scene.sim->push(pressingHand(scene.time += kDt));
    return scene;
}

void BM_WholeStep(benchmark::State& state) {
    const int particles = static_cast<int>(state.range(0));
    const int parts = static_cast<int>(state.range(1));
    const int samples = static_cast<int>(state.range(2));
    Scene scene = buildScene(particles, parts, samples);
    for (auto _ : state) {
        scene.sim->push(pressingHand(scene.time += kDt));  // one frame = one substep
    }
    state.counters["touching"] = static_cast<double>(scene.sim->status(0).contacts);
    int awake = 0;
    for (int i = 0; i < scene.sim->physics().partCount(); ++i) {
        awake += scene.sim->physics().isAsleep(i) ? 0 : 1;
    }
    state.counters["awake"] = awake;
    state.counters["fps"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_WholeStep)
    ->ArgNames({"particles", "parts", "samples"})
    ->Args({1088, 1, 2000})
    ->Args({1088, 1, 100000})
    ->Args({1088, 10, 2000})
    ->Args({1088, 100, 2000})
    ->Args({1088, 100, 20000})
    ->Args({1088, 200, 2000})
    ->Args({1088, 200, 100000})
    ->Args({2161, 1, 2000})
    ->Args({2161, 100, 2000})
    ->Args({2161, 200, 100000})
    ->Unit(benchmark::kMicrosecond);

// The baseline: the same hand and parts, every particle a small dynamic Bullet sphere body that
// Bullet itself collides with the parts (and not with each other), driven toward its skin vertex
// by eq. 2: what a general-purpose engine user would build.
void BM_BulletSphereParticlesBaseline(benchmark::State& state) {
    const int particles = static_cast<int>(state.range(0));
    const int parts = static_cast<int>(state.range(1));
    btDefaultCollisionConfiguration configuration;
    btCollisionDispatcher dispatcher(&configuration);
    btDbvtBroadphase broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world(&dispatcher, &broadphase, &solver, &configuration);
    world.setGravity(btVector3(0, -9.81, 0));
    std::vector<std::unique_ptr<btCollisionShape>> shapes;
    std::vector<std::unique_ptr<btDefaultMotionState>> motions;
    std::vector<std::unique_ptr<btRigidBody>> bodies;
    auto add = [&](btCollisionShape* shape, double mass, const btVector3& at) {
        btVector3 inertia(0, 0, 0);
        if (mass > 0) shape->calculateLocalInertia(mass, inertia);
        btTransform t;
        t.setIdentity();
        t.setOrigin(at);
        motions.push_back(std::make_unique<btDefaultMotionState>(t));
        bodies.push_back(std::make_unique<btRigidBody>(
            btRigidBody::btRigidBodyConstructionInfo(mass, motions.back().get(), shape, inertia)));
        world.addRigidBody(bodies.back().get());
        return bodies.back().get();
    };
    shapes.push_back(std::make_unique<btBoxShape>(btVector3(0.8, 0.02, 0.45)));
    add(shapes.back().get(), 0.0, btVector3(0, -0.02, 0));
    shapes.push_back(std::make_unique<btBoxShape>(btVector3(kPressed, kPressed, kPressed)));
    shapes.back()->setMargin(0.001);
    add(shapes.back().get(), 5.0, btVector3(0, kPressed, 0));
    shapes.push_back(std::make_unique<btBoxShape>(btVector3(0.02, 0.02, 0.02)));
    shapes.back()->setMargin(0.001);
    btCollisionShape* small = shapes.back().get();
    for (int i = 1; i < parts; ++i) {
        const Vec3 at = slot(i);
        add(small, 0.2, btVector3(at.x(), at.y(), at.z()));
    }
    shapes.push_back(std::make_unique<btSphereShape>(0.004));
    btCollisionShape* sphere = shapes.back().get();
    std::vector<btRigidBody*> spheres;
    constexpr int kParticleGroup = 1 << 6;
    for (int i = 0; i < particles; ++i) {
        // a small dynamic body, so that contacts push it (the skin gives) and it pushes back;
        // particles do not collide with each other (as in the paper)
        btVector3 inertia(0, 0, 0);
        sphere->calculateLocalInertia(0.002, inertia);
        btTransform tr;
        tr.setIdentity();
        tr.setOrigin(btVector3(0, 1, 0));
        motions.push_back(std::make_unique<btDefaultMotionState>(tr));
        bodies.push_back(std::make_unique<btRigidBody>(btRigidBody::btRigidBodyConstructionInfo(
            0.002, motions.back().get(), sphere, inertia)));
        btRigidBody* b = bodies.back().get();
        b->setActivationState(DISABLE_DEACTIVATION);
        b->setGravity(btVector3(0, 0, 0));
        b->setFlags(b->getFlags() | BT_DISABLE_WORLD_GRAVITY);
        world.addRigidBody(b, kParticleGroup, btBroadphaseProxy::AllFilter & ~kParticleGroup);
        spheres.push_back(b);
    }
    // the same skin drives the spheres: eq. 2 sets each one's velocity toward its vertex
    HandSettings settings;
    settings.particleCount = particles;
    HandSimulator hands(settings);
    hands.setModel(model(particles));
    double t = 0.0;
    auto frame = [&] {
        const HandFrame f = pressingHand(t += kDt);
        if (!hands.beginFrame(f)) return;
        while (hands.substepDue()) {
            hands.substep();
            const HandState& s = hands.hand(Side::Right);
            const auto& vertexOf = s.model->particleVertices;
            const double beta = s.stiffness;
            for (int i = 0; i < particles; ++i) {
                const Vec3& p = s.particleSkin[vertexOf[i]];
                const btVector3 x = spheres[i]->getCenterOfMassPosition();
                const btVector3 v = spheres[i]->getLinearVelocity();
                const btVector3 pull = btVector3(p.x(), p.y(), p.z()) - x;
                spheres[i]->setLinearVelocity((1.0 - criticalDamping(beta)) * v +
                                              beta / kDt * pull);
            }
            world.stepSimulation(kDt, 0, kDt);
        }
        hands.endFrame();
    };
    for (int i = 0; i < 1200; ++i)
        frame();
    for (auto _ : state)
        frame();
    state.counters["fps"] =
        benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BulletSphereParticlesBaseline)
    ->ArgNames({"particles", "parts"})
    ->Args({1088, 1})
    ->Args({1088, 100})
    ->Args({2161, 100})
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace handson
