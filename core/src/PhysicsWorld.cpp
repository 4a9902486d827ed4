#include <handson/core/PhysicsWorld.h>

#include <btBulletDynamicsCommon.h>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>

namespace handson {
namespace {

btVector3 bt(const Vec3& v) {
    return btVector3(v.x(), v.y(), v.z());
}
Vec3 eig(const btVector3& v) {
    return Vec3(v.x(), v.y(), v.z());
}
btTransform bt(const Pose& p) {
    return btTransform(btQuaternion(p.rotation.x(), p.rotation.y(), p.rotation.z(), p.rotation.w()),
                       bt(p.position));
}
Pose eig(const btTransform& t) {
    const btQuaternion q = t.getRotation();
    Pose p;
    p.position = eig(t.getOrigin());
    p.rotation = Quat(q.w(), q.x(), q.y(), q.z()).normalized();
    return p;
}

// Volume-weighted centre of a shape in its own frame (Bullet wants bodies at their centre).
Vec3 centreOfVolume(const PartShape& shape) {
    if (const auto* hull = std::get_if<ConvexHullShape>(&shape.geometry)) {
        Vec3 c = Vec3::Zero();
        double v = 0.0;
        for (const auto& t : hull->triangles) {
            const double dv =
                hull->points[t[0]].dot(hull->points[t[1]].cross(hull->points[t[2]])) / 6.0;
            c += dv * (hull->points[t[0]] + hull->points[t[1]] + hull->points[t[2]]) / 4.0;
            v += dv;
        }
        return c / v;
    }
    if (const auto* compound = std::get_if<CompoundShape>(&shape.geometry)) {
        Vec3 c = Vec3::Zero();
        double v = 0.0;
        for (const auto& [pose, child] : compound->children) {
            const double dv = child->volume();
            c += dv * (pose.toTransform() * centreOfVolume(*child));
            v += dv;
        }
        return v > 0.0 ? Vec3(c / v) : Vec3::Zero();
    }
    return Vec3::Zero();
}

// Hulls touch face against face (polyhedral features, clipped contacts): a lying prism rests on
// a whole edge instead of tipping onto one end and through the bench, as GJK's one point a
// step let it. Against the bench and the primitives a hull collides `margin` outside its
// points; two hulls clip against each other without their margins (a hull set on a hull
// settles up to two margins lower, measured: 2 mm for 1 mm margins).
// The margin goes first: the hull caches its bounds with the margin of the moment (measured:
// set after, Bullet's 4 cm default stayed in them, and an 8 mm pin's bounds were 88 mm across,
// overlapping every neighbour's on a 6 cm grid: pairs collided each substep, one island).
std::unique_ptr<btCollisionShape> polyhedral(std::unique_ptr<btConvexHullShape> h, double margin,
                                             bool padded = false) {
    if (padded) h->recalcLocalAabb();
    h->setMargin(margin);
    if (padded) return h;  // read for its bounds only: no faces to clip with
    h->recalcLocalAabb();
    h->initializePolyhedralFeatures();
    return h;
}

// Contacts break (and are made) within a threshold Bullet derives from a shape's bounds: its
// bounding sphere's reach times gContactBreakingThreshold. The shapes' bounds once carried
// Bullet's 4 cm default margin (above), and the contact thresholds every part was tuned with
// came from those padded bounds. The bounds are tight now; each manifold keeps the threshold
// of the padded shape, worked out once per part (PhysicsWorld::addPart), so that contacts
// behave as they were tuned, while the broadphase and islands see the true bounds.
class ThresholdDispatcher : public btCollisionDispatcher {
  public:
    using btCollisionDispatcher::btCollisionDispatcher;
    std::map<const btCollisionShape*, double> thresholds;

    btPersistentManifold* getNewManifold(const btCollisionObject* a,
                                         const btCollisionObject* b) override {
        btPersistentManifold* m = btCollisionDispatcher::getNewManifold(a, b);
        const auto ia = thresholds.find(a->getCollisionShape());
        const auto ib = thresholds.find(b->getCollisionShape());
        if (ia == thresholds.end() && ib == thresholds.end()) return m;
        const double ta =
            ia != thresholds.end()
                ? ia->second
                : a->getCollisionShape()->getContactBreakingThreshold(gContactBreakingThreshold);
        const double tb =
            ib != thresholds.end()
                ? ib->second
                : b->getCollisionShape()->getContactBreakingThreshold(gContactBreakingThreshold);
        m->setContactBreakingThreshold(std::min(ta, tb));
        return m;
    }
};

// m: Bullet's rolling and spinning friction (a torque of this lever times the normal force,
// combined with the other body's friction)
constexpr double kRollingFriction = 0.002;

// Bullet's btCylinderShape lets a cylinder a few mm across sink into a box and fall through it
// (a bolt lying on the bench, measured): cylinders collide as 32-sided prisms instead.
std::vector<Vec3> prism(double radius, double halfHeight) {
    std::vector<Vec3> points;
    constexpr int kSides = 32;
    // circumscribed, so that the prism's flats touch the true radius
    const double r = radius / std::cos(kPi / kSides);
    for (int k = 0; k < kSides; ++k) {
        const double a = 2.0 * kPi * k / kSides;
        points.emplace_back(r * std::cos(a), -halfHeight, r * std::sin(a));
        points.emplace_back(r * std::cos(a), halfHeight, r * std::sin(a));
    }
    return points;
}

}  // namespace

struct PhysicsWorld::Impl {
    // A part's Bullet shapes, made once and shared by every copy of the world (a keyframe's
    // copy steps with the very shapes the original does; Bullet reads a shape, never writes it,
    // while it steps)
    struct Shapes {
        std::unique_ptr<btCollisionShape> shape;  // the body's (centred on the centre of mass)
        std::vector<std::unique_ptr<btCollisionShape>> children;
        btVector3 inertia{0, 0, 0};  // the local inertia the body was made with
    };
    struct Part {
        BodyDescription description;
        std::shared_ptr<Shapes> shapes;
        std::unique_ptr<btDefaultMotionState> motion;
        std::unique_ptr<btRigidBody> body;
        btTransform partInBody;  // the part frame seen from the body (centre of mass) frame
        bool locked = false;     // lock() put it into a target for good
        bool onFloor = false;    // it fell to the room's floor and lies there
    };

    PhysicsSettings settings;
    // Bullet's pools hold 4096 contact manifolds and 4096 collision algorithms by default (8 MB
    // a world, allocated up front); beyond its pools Bullet allocates each from the heap. The
    // window keeps a world for every keyframe of a trial: a five-minute A320 trial kept 1.5 GB
    // of keyframes with the default pools and the broadphase sized for 16,384 bodies, 186 MB
    // with pools of 256 and a broadphase that grows (seek_bench). Pools of 32: a keyframe's
    // copy of the run 0.5 MB (256: 0.9 MB).
    static btDefaultCollisionConstructionInfo pools() {
        btDefaultCollisionConstructionInfo info;
        info.m_defaultMaxPersistentManifoldPoolSize = 32;
        info.m_defaultMaxCollisionAlgorithmPoolSize = 32;
        return info;
    }
    btDefaultCollisionConfiguration configuration{pools()};
    ThresholdDispatcher dispatcher{&configuration};
    // the bodies the broadphase has room for: it grows (the world made anew, as a copy is) when
    // a part does not fit, up to 16,384
    int capacity;
    // sweep and prune over a 200 m workshop: Bullet's dynamic AABB tree fattens every box by
    // 5 cm, which joins parts 2 cm apart into one island that no part can leave to sleep
    // (measured: 100 resting boxes kept awake by one pushed block)
    btAxisSweep3 broadphase;
    btSequentialImpulseConstraintSolver solver;
    btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &configuration};
    std::vector<Part> parts;
    std::shared_ptr<btBoxShape> benchShape;
    std::unique_ptr<btRigidBody> bench;
    double time = 0.0;
    // the pairs setPassThrough() let through each other (first id < second)
    std::set<std::pair<PartId, PartId>> passThrough;

    static constexpr int kFirstCapacity = 64;
    static constexpr int kMostCapacity = 16384;  // Bullet's sweep and prune: 16-bit handles

    explicit Impl(const PhysicsSettings& s, int bodies = kFirstCapacity)
        : settings(s),
          capacity(bodies),
          broadphase(btVector3(-100, -100, -100), btVector3(100, 100, 100),
                     static_cast<unsigned short>(bodies)) {
        // Bullet grows every bounding box by this (2 cm by default) and joins bodies whose
        // boxes overlap into one island: parts 2 cm apart then all stay awake while any one
        // moves. At millimetre scale 5 mm is plenty for keeping contacts. (A Bullet global:
        // same for all.)
        gContactBreakingThreshold = 0.005;
        world.setGravity(bt(settings.gravity));
        // only moving bodies' bounds are brought up to date each step (a sleeping part does
        // not move; one given a pose is woken, and its bounds follow)
        world.setForceUpdateAllAabbs(false);
    }

    void addBench(std::shared_ptr<btBoxShape> shape) {
        benchShape = std::move(shape);
        btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, benchShape.get());
        info.m_startWorldTransform.setIdentity();
        info.m_startWorldTransform.setOrigin(btVector3(0.0, -settings.benchHalfExtents.y(), 0.0));
        info.m_friction = settings.benchFriction;
        bench = std::make_unique<btRigidBody>(info);
        bench->setUserIndex(-1);
        world.addRigidBody(bench.get());
    }

    // A body for `p` (its description, shapes and motion state set) as addPart makes it, at
    // `bodyPose`, static when `locked`; not yet in the world.
    void makeBody(Part& p, const btTransform& bodyPose, PartId id) const {
        const BodyDescription& d = p.description;
        const double mass = p.locked ? 0.0 : d.mass;
        btRigidBody::btRigidBodyConstructionInfo info(
            mass, p.motion.get(), p.shapes->shape.get(),
            p.locked ? btVector3(0, 0, 0) : p.shapes->inertia);
        info.m_friction = d.friction;
        info.m_restitution = d.restitution;
        // rolling resistance (kRollingFriction): a ball, a capsule or a lying rod set down
        // stops instead of rolling on for ever on a flat bench
        info.m_rollingFriction = kRollingFriction;
        info.m_spinningFriction = kRollingFriction;
        p.body = std::make_unique<btRigidBody>(info);
        // (the body begins where its motion state is; a copy's is where the original drew it)
        p.body->setWorldTransform(bodyPose);
        p.body->setInterpolationWorldTransform(bodyPose);
        p.body->updateInertiaTensor();
        p.body->setUserIndex(static_cast<int>(id));
        p.body->setSleepingThresholds(settings.sleepLinear, settings.sleepAngular);
        if (p.locked) {
            p.body->setCollisionFlags(p.body->getCollisionFlags() |
                                      btCollisionObject::CF_STATIC_OBJECT);
        }
        // small fast parts: sweep them so they cannot tunnel through the bench
        const Eigen::AlignedBox3d b = d.shape->bounds();
        const double smallest = b.sizes().minCoeff();
        p.body->setCcdMotionThreshold(0.5 * smallest);
        p.body->setCcdSweptSphereRadius(0.4 * smallest);
    }

    // A world in the state of this one, bit for bit in everything a body carries (poses,
    // velocities, forces, sleep, gravity, the parts locked, let through or on the floor), with
    // Bullet's caches made anew: its pairs found and its contact points made from the poses as
    // they are (no warm start, no points kept from earlier steps). Made the same way twice,
    // two copies step alike; a copy of a copy is the copy.
    std::unique_ptr<Impl> copy(int room = 0) const {
        auto c = std::make_unique<Impl>(settings, std::max(room, capacity));
        c->time = time;
        c->passThrough = passThrough;
        c->dispatcher.thresholds = dispatcher.thresholds;
        if (bench) c->addBench(benchShape);
        c->parts.reserve(parts.size());
        for (std::size_t i = 0; i < parts.size(); ++i) {
            const Part& o = parts[i];
            const btRigidBody& ob = *o.body;
            Part p;
            p.description = o.description;
            p.shapes = o.shapes;
            p.partInBody = o.partInBody;
            p.locked = o.locked;
            p.onFloor = o.onFloor;
            p.motion = std::make_unique<btDefaultMotionState>(*o.motion);
            c->makeBody(p, ob.getWorldTransform(), static_cast<PartId>(i));
            btRigidBody& b = *p.body;
            b.setInterpolationWorldTransform(ob.getInterpolationWorldTransform());
            b.setFlags(ob.getFlags());
            c->world.addRigidBody(&b);
            b.setGravity(ob.getGravity());
            b.setLinearVelocity(ob.getLinearVelocity());
            b.setAngularVelocity(ob.getAngularVelocity());
            b.setInterpolationLinearVelocity(ob.getInterpolationLinearVelocity());
            b.setInterpolationAngularVelocity(ob.getInterpolationAngularVelocity());
            b.clearForces();
            b.applyCentralForce(ob.getTotalForce());
            b.applyTorque(ob.getTotalTorque());
            b.setHitFraction(ob.getHitFraction());
            b.forceActivationState(ob.getActivationState());
            b.setDeactivationTime(ob.getDeactivationTime());
            c->parts.push_back(std::move(p));
        }
        for (const auto& [a, b] : passThrough) {
            c->parts[static_cast<std::size_t>(a)].body->setIgnoreCollisionCheck(
                c->parts[static_cast<std::size_t>(b)].body.get(), true);
            c->parts[static_cast<std::size_t>(b)].body->setIgnoreCollisionCheck(
                c->parts[static_cast<std::size_t>(a)].body.get(), true);
        }
        // the contacts of every movable part, awake or asleep, found once from where the parts
        // lie (supported() reads them before the next step; a sleeping part's contacts are
        // otherwise never looked at again until it wakes), the sleep then as it was
        std::vector<int> states;
        for (Part& p : c->parts) {
            states.push_back(p.body->getActivationState());
            if (p.body->getInvMass() != 0.0) p.body->forceActivationState(ACTIVE_TAG);
        }
        c->world.performDiscreteCollisionDetection();
        // (forcing the state leaves the deactivation time as it was set above)
        for (std::size_t i = 0; i < c->parts.size(); ++i)
            c->parts[i].body->forceActivationState(states[i]);
        return c;
    }

    ~Impl() {
        for (auto& p : parts)
            world.removeRigidBody(p.body.get());
        if (bench) world.removeRigidBody(bench.get());
    }

    // whether a movable part is awake (the first one found is enough: a substep asks it)
    bool anyAwake() const {
        for (const Part& p : parts) {
            if (p.body->getInvMass() != 0.0 && p.body->isActive()) return true;
        }
        return false;
    }

    Part& at(PartId id) {
        if (id < 0 || id >= static_cast<int>(parts.size())) {
            throw std::out_of_range("no part with id " + std::to_string(id));
        }
        return parts[static_cast<std::size_t>(id)];
    }

    std::unique_ptr<btCollisionShape> makeShape(
        const PartShape& shape, double margin, std::vector<std::unique_ptr<btCollisionShape>>& keep,
        bool padded = false) {
        std::unique_ptr<btCollisionShape> s;
        if (const auto* b = std::get_if<BoxShape>(&shape.geometry)) {
            s = std::make_unique<btBoxShape>(bt(b->halfExtents));
        } else if (const auto* sp = std::get_if<SphereShape>(&shape.geometry)) {
            s = std::make_unique<btSphereShape>(sp->radius);
        } else if (const auto* c = std::get_if<CylinderShape>(&shape.geometry)) {
            // the prism's faces a margin inside the true surface: Bullet adds it outside (a thin
            // pin's margin smaller, so that its flat end does not become a rocker)
            const double m = std::min(margin, 0.1 * std::min(c->radius, c->halfHeight));
            auto h = std::make_unique<btConvexHullShape>();
            for (const Vec3& p : prism(c->radius - m, c->halfHeight - m))
                h->addPoint(bt(p), false);
            return polyhedral(std::move(h), m, padded);
        } else if (const auto* cap = std::get_if<CapsuleShape>(&shape.geometry)) {
            s = std::make_unique<btCapsuleShape>(cap->radius, 2.0 * cap->halfHeight);
        } else if (const auto* hull = std::get_if<ConvexHullShape>(&shape.geometry)) {
            auto h = std::make_unique<btConvexHullShape>();
            for (const Vec3& p : hull->points)
                h->addPoint(bt(p), false);
            return polyhedral(std::move(h), margin, padded);
        } else if (const auto* compound = std::get_if<CompoundShape>(&shape.geometry)) {
            auto c2 = std::make_unique<btCompoundShape>();
            for (const auto& [pose, child] : compound->children) {
                auto childShape = makeShape(*child, margin, keep, padded);
                c2->addChildShape(bt(pose), childShape.get());
                keep.push_back(std::move(childShape));
            }
            s = std::move(c2);
        }
        // spheres and capsules keep their radius as margin; the rest get a small one
        if (!std::holds_alternative<SphereShape>(shape.geometry) &&
            !std::holds_alternative<CapsuleShape>(shape.geometry)) {
            s->setMargin(margin);
        }
        return s;
    }
};

PhysicsWorld::PhysicsWorld(const PhysicsSettings& settings)
    : impl_(std::make_unique<Impl>(settings)) {
    if (settings.bench) {
        auto shape = std::make_shared<btBoxShape>(bt(settings.benchHalfExtents));
        shape->setMargin(0.001);
        impl_->addBench(std::move(shape));
    }
}

PhysicsWorld::PhysicsWorld(const PhysicsWorld& other) : impl_(other.impl_->copy()) {}

void PhysicsWorld::renewCaches() {
    impl_ = impl_->copy();
}

PhysicsWorld::~PhysicsWorld() = default;

PartId PhysicsWorld::addPart(const BodyDescription& d) {
    if (!d.shape) throw std::invalid_argument("part '" + d.name + "' has no shape");
    // the sweep-and-prune broadphase has room for kMaxBodies handles; beyond, Bullet crashes
    if (impl_->world.getNumCollisionObjects() >= kMaxBodies) {
        throw std::length_error("the physics world is full (" + std::to_string(kMaxBodies) +
                                " bodies): part '" + d.name + "' does not fit");
    }
    if (!(d.mass >= 0.0)) throw std::invalid_argument("part '" + d.name + "' has a negative mass");
    // room for one more body (the bench takes one handle too); growing makes the world anew,
    // as renewCaches() does: a scene grows it while it is built, before its trial begins
    if (impl_->world.getNumCollisionObjects() + 1 >= impl_->capacity)
        impl_ = impl_->copy(std::min(Impl::kMostCapacity, 2 * impl_->capacity));
    Impl::Part p;
    p.description = d;
    p.shapes = std::make_shared<Impl::Shapes>();
    const Vec3 com = centreOfVolume(*d.shape);
    // the body's shape, shifted so that its origin is the centre of mass; `padded`: with the
    // bounds it once had (Bullet's default margin in them), for its contact threshold only
    const auto bodyShape = [&](std::vector<std::unique_ptr<btCollisionShape>>& keep,
                               bool padded) -> std::unique_ptr<btCollisionShape> {
        auto inner = impl_->makeShape(*d.shape, d.margin, keep, padded);
        if (com.norm() <= 1e-9) return inner;
        auto shifted = std::make_unique<btCompoundShape>();
        // unpadded, a compound's bounds take its margin, not Bullet's 4 cm default
        if (!padded) shifted->setMargin(d.margin);
        btTransform t;
        t.setIdentity();
        t.setOrigin(bt(-com));
        shifted->addChildShape(t, inner.get());
        keep.push_back(std::move(inner));
        return shifted;
    };
    p.shapes->shape = bodyShape(p.shapes->children, false);
    // Bullet takes a hull's or compound's inertia from its bounds (as a box), and the padded
    // bounds are what every part was tuned with (a small part turns as a larger box would):
    // its inertia and contact threshold come from the padded shape
    {
        std::vector<std::unique_ptr<btCollisionShape>> scratch;
        const auto padded = bodyShape(scratch, true);
        impl_->dispatcher.thresholds[p.shapes->shape.get()] =
            padded->getContactBreakingThreshold(gContactBreakingThreshold);
        if (d.mass > 0.0) padded->calculateLocalInertia(d.mass, p.shapes->inertia);
    }
    p.partInBody.setIdentity();
    p.partInBody.setOrigin(bt(-com));
    const btTransform bodyPose = bt(d.pose) * p.partInBody.inverse();
    p.motion = std::make_unique<btDefaultMotionState>(bodyPose);
    const auto id = static_cast<PartId>(impl_->parts.size());
    impl_->makeBody(p, bodyPose, id);
    impl_->world.addRigidBody(p.body.get());
    impl_->parts.push_back(std::move(p));
    return id;
}

int PhysicsWorld::partCount() const {
    return static_cast<int>(impl_->parts.size());
}
const BodyDescription& PhysicsWorld::description(PartId id) const {
    return impl_->at(id).description;
}

Pose PhysicsWorld::pose(PartId id) const {
    const Impl::Part& p = impl_->at(id);
    return eig(p.body->getWorldTransform() * p.partInBody);
}

Vec3 PhysicsWorld::linearVelocity(PartId id) const {
    return pointVelocity(id, pose(id).position);
}

Vec3 PhysicsWorld::angularVelocity(PartId id) const {
    return eig(impl_->at(id).body->getAngularVelocity());
}

Vec3 PhysicsWorld::pointVelocity(PartId id, const Vec3& worldPoint) const {
    const btRigidBody& b = *impl_->at(id).body;
    return eig(b.getVelocityInLocalPoint(bt(worldPoint) - b.getCenterOfMassPosition()));
}

Vec3 PhysicsWorld::gravity() const {
    return impl_->settings.gravity;
}

std::optional<Eigen::AlignedBox3d> PhysicsWorld::benchBounds() const {
    if (!impl_->settings.bench) return std::nullopt;
    const Vec3& h = impl_->settings.benchHalfExtents;
    return Eigen::AlignedBox3d(Vec3(-h.x(), -2.0 * h.y(), -h.z()), Vec3(h.x(), 0.0, h.z()));
}

double PhysicsWorld::mass(PartId id) const {
    return impl_->at(id).description.mass;
}
bool PhysicsWorld::isStatic(PartId id) const {
    return impl_->at(id).description.mass == 0.0 || impl_->at(id).body->getInvMass() == 0.0;
}
bool PhysicsWorld::isLocked(PartId id) const {
    return impl_->at(id).locked;
}
bool PhysicsWorld::supported(PartId id) const {
    const btRigidBody* body = impl_->at(id).body.get();
    btDispatcher* dispatcher = impl_->world.getDispatcher();
    for (int m = 0; m < dispatcher->getNumManifolds(); ++m) {
        const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
        if (manifold->getBody0() != body && manifold->getBody1() != body) continue;
        for (int c = 0; c < manifold->getNumContacts(); ++c) {
            if (manifold->getContactPoint(c).getDistance() < 0.002) return true;
        }
    }
    return false;
}

bool PhysicsWorld::isAsleep(PartId id) const {
    return impl_->at(id).body->getActivationState() == ISLAND_SLEEPING;
}

Eigen::AlignedBox3d PhysicsWorld::bounds(PartId id) const {
    btVector3 lo, hi;
    impl_->at(id).body->getAabb(lo, hi);
    return Eigen::AlignedBox3d(eig(lo), eig(hi));
}

void PhysicsWorld::applyForce(PartId id, const Vec3& force, const Vec3& worldPoint,
                              double torqueScale) {
    btRigidBody& b = *impl_->at(id).body;
    if (b.getInvMass() == 0.0) return;
    // wake it if it sleeps; forcing activation on every push would keep the whole world awake
    if (!b.isActive()) b.activate();
    const btVector3 lever = bt(worldPoint) - b.getCenterOfMassPosition();
    if (torqueScale == 1.0) {
        b.applyForce(bt(force), lever);
        return;
    }
    b.applyCentralForce(bt(force));
    b.applyTorque(torqueScale * lever.cross(bt(force)));
}

Mat3 PhysicsWorld::inverseInertia(PartId id) const {
    const btMatrix3x3& m = impl_->at(id).body->getInvInertiaTensorWorld();
    Mat3 out;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
            out(r, c) = m[r][c];
    }
    return out;
}

Vec3 PhysicsWorld::centreOfMass(PartId id) const {
    return eig(impl_->at(id).body->getCenterOfMassPosition());
}

void PhysicsWorld::setVelocity(PartId id, const Vec3& linear, const Vec3& angular) {
    Impl::Part& p = impl_->at(id);
    btRigidBody& b = *p.body;
    if (b.getInvMass() == 0.0) return;
    b.activate(true);
    // the body's centre of mass moves with the part origin's velocity plus w x r
    const btVector3 r = b.getCenterOfMassPosition() - bt(pose(id).position);
    b.setAngularVelocity(bt(angular));
    b.setLinearVelocity(bt(linear) + bt(angular).cross(r));
}

void PhysicsWorld::setPose(PartId id, const Pose& pose) {
    Impl::Part& p = impl_->at(id);
    const btTransform t = bt(pose) * p.partInBody.inverse();
    p.body->setWorldTransform(t);
    p.body->setInterpolationWorldTransform(t);
    p.motion->setWorldTransform(t);
    p.body->setLinearVelocity(btVector3(0, 0, 0));
    p.body->setAngularVelocity(btVector3(0, 0, 0));
    p.body->clearForces();
    p.body->activate(true);
    p.onFloor = false;
}

void PhysicsWorld::lock(PartId id, const Pose& pose) {
    setPose(id, pose);
    Impl::Part& p = impl_->at(id);
    p.locked = true;
    btRigidBody& b = *p.body;
    if (b.getInvMass() == 0.0) return;
    impl_->world.removeRigidBody(&b);
    b.setMassProps(0.0, btVector3(0, 0, 0));
    b.setCollisionFlags(b.getCollisionFlags() | btCollisionObject::CF_STATIC_OBJECT);
    b.updateInertiaTensor();
    impl_->world.addRigidBody(&b);
}

void PhysicsWorld::setPassThrough(PartId a, PartId b, bool through) {
    btRigidBody& x = *impl_->at(a).body;
    btRigidBody& y = *impl_->at(b).body;
    x.setIgnoreCollisionCheck(&y, through);
    y.setIgnoreCollisionCheck(&x, through);
    const std::pair<PartId, PartId> pair(std::min(a, b), std::max(a, b));
    if (through)
        impl_->passThrough.insert(pair);
    else
        impl_->passThrough.erase(pair);
    // the pair's cached contacts go with the change
    btOverlappingPairCache* pairs = impl_->world.getBroadphase()->getOverlappingPairCache();
    if (x.getBroadphaseHandle() && y.getBroadphaseHandle())
        pairs->removeOverlappingPair(x.getBroadphaseHandle(), y.getBroadphaseHandle(),
                                     impl_->world.getDispatcher());
    x.activate(true);
    y.activate(true);
}

void PhysicsWorld::setGravityEnabled(PartId id, bool enabled) {
    btRigidBody& b = *impl_->at(id).body;
    if (enabled) {
        b.setFlags(b.getFlags() & ~BT_DISABLE_WORLD_GRAVITY);
        b.setGravity(impl_->world.getGravity());
    } else {
        b.setFlags(b.getFlags() | BT_DISABLE_WORLD_GRAVITY);
        b.setGravity(btVector3(0, 0, 0));
    }
    b.activate(true);
}

std::optional<PhysicsWorld::RayHit> PhysicsWorld::rayTest(const Vec3& from, const Vec3& to) const {
    // all hits, nearest first, skipping what is not a movable part
    btCollisionWorld::AllHitsRayResultCallback hits(bt(from), bt(to));
    impl_->world.rayTest(bt(from), bt(to), hits);
    std::optional<RayHit> best;
    for (int i = 0; i < hits.m_collisionObjects.size(); ++i) {
        const btCollisionObject* o = hits.m_collisionObjects[i];
        const int id = o->getUserIndex();
        if (id < 0 || id >= partCount() || isStatic(id)) continue;
        const double d = hits.m_hitFractions[i] * (to - from).norm();
        if (!best || d < best->distance) best = RayHit{id, eig(hits.m_hitPointWorld[i]), d};
    }
    return best;
}

void PhysicsWorld::step(double dt) {
    // a world whose every movable part sleeps has nothing to step: a Bullet step would only
    // walk the sleeping bodies and their pairs (exactly: nothing moves, nothing wakes; a force,
    // a velocity or a pose given to a part wakes it first). Resting parts then cost nothing.
    // maxSubSteps 0: exactly one step of dt, no interpolation, no wall clock
    if (impl_->anyAwake()) impl_->world.stepSimulation(dt, 0, dt);
    impl_->time += dt;
    if (!impl_->settings.floor) return;
    // the room's floor: a part that reached it lies on it, stopped and asleep
    for (Impl::Part& p : impl_->parts) {
        btRigidBody& body = *p.body;
        // (a sleeping part has not moved: it is where the last step left it)
        if (body.getInvMass() == 0.0 || !body.isActive()) continue;
        btVector3 lo, hi;
        body.getAabb(lo, hi);
        if (lo.y() > kRoomFloorHeight) {
            if (p.onFloor && lo.y() > kRoomFloorHeight + 0.05) p.onFloor = false;  // picked up
            continue;
        }
        btTransform t = body.getWorldTransform();
        t.setOrigin(t.getOrigin() + btVector3(0.0, kRoomFloorHeight - lo.y(), 0.0));
        body.setWorldTransform(t);
        body.setInterpolationWorldTransform(t);
        if (body.getMotionState()) body.getMotionState()->setWorldTransform(t);
        impl_->world.updateSingleAabb(&body);
        body.setLinearVelocity(btVector3(0, 0, 0));
        body.setAngularVelocity(btVector3(0, 0, 0));
        body.setActivationState(ISLAND_SLEEPING);
        p.onFloor = true;
    }
}

bool PhysicsWorld::onFloor(PartId id) const {
    return impl_->at(id).onFloor;
}

double PhysicsWorld::time() const {
    return impl_->time;
}

int PhysicsWorld::awakeParts() const {
    int n = 0;
    for (const Impl::Part& p : impl_->parts)
        n += p.body->getInvMass() != 0.0 && p.body->isActive();
    return n;
}

double PhysicsWorld::settle(double dt, double maxSeconds) {
    const double start = impl_->time;
    while (impl_->anyAwake() && impl_->time - start + 0.5 * dt < maxSeconds)
        step(dt);
    const double stepped = impl_->time - start;
    impl_->time = 0.0;
    return stepped;
}

}  // namespace handson
