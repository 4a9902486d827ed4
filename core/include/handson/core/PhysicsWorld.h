#pragma once
// Rigid parts and static fixtures in Bullet (double precision): gravity, friction, restitution,
// part-part contact, the bench top at y = 0. Bullet stays inside core's sources.

#include <handson/core/PartShape.h>

#include <memory>
#include <optional>
#include <string>

namespace handson {

using PartId = int;

/// What PhysicsWorld makes a rigid body from: a part's collision shape, mass, friction and pose.
struct BodyDescription {
    std::string name;
    std::shared_ptr<const PartShape> shape;
    double mass = 0.2;      ///< kg; 0 makes a static fixture
    double friction = 0.6;  ///< Coulomb coefficient against other parts and fixtures
    double restitution = 0.1;
    Pose pose;  ///< of the part's frame in the world
    /// m; Bullet's collision margin. Its default, 4 cm, is larger than a screw: keep it small.
    double margin = 0.001;
};

/// m: the room's floor under the bench (a workbench 75 cm high), the plane y = this.
constexpr double kRoomFloorHeight = -0.75;

struct PhysicsSettings {
    Vec3 gravity = Vec3(0.0, -9.81, 0.0);
    /// The room's floor (kRoomFloorHeight): a part that falls off the bench comes to rest on it
    /// where it lands, asleep, instead of falling for ever (a part knocked off in a race-car
    /// trial was 16 km down at its end). Not a collision body: a part that reaches the plane is
    /// set on it (its lowest point on the plane) and stopped; nothing above it changes.
    bool floor = true;
    bool bench = true;  ///< a static box whose top is the plane y = 0
    Vec3 benchHalfExtents = Vec3(0.8, 0.02, 0.45);
    double benchFriction = 0.7;
    double sleepLinear = 0.01;  ///< m/s below which a resting part may sleep
    double sleepAngular = 0.1;  ///< rad/s below which a resting part may sleep
};

class PhysicsWorld {
  public:
    explicit PhysicsWorld(const PhysicsSettings& settings = {});
    ~PhysicsWorld();
    /// A world in this one's state with Bullet's caches made anew: every body's pose, velocity,
    /// force, sleep and gravity bit for bit, the parts locked, let through each other or on the
    /// floor, the clock; its pairs and contact points found again from where the parts lie (no
    /// contact points kept from earlier steps, no warm start). Bullet's caches cannot be
    /// copied exactly, so a copy steps as this world does only after renewCaches(): a copy of
    /// a world whose caches were just renewed steps exactly as that world does from then on.
    /// The collision shapes are shared (Bullet only reads them while it steps).
    PhysicsWorld(const PhysicsWorld& other);
    PhysicsWorld& operator=(const PhysicsWorld&) = delete;
    /// Makes Bullet's caches anew, as a copy has them (see the copy constructor): what a
    /// keyframe does (Simulation::keyframe). The parts lose the contact points earlier steps
    /// kept (the solver's warm start at resting contacts) and nothing else.
    void renewCaches();

    /// Bodies the world holds at most (the bench included): Bullet's sweep-and-prune
    /// broadphase has 16,384 handles and crashes beyond them.
    static constexpr int kMaxBodies = 16000;

    /// Adds a part; throws std::invalid_argument for a missing shape or a negative mass,
    /// std::length_error when the world already holds kMaxBodies.
    PartId addPart(const BodyDescription& part);
    int partCount() const;
    const BodyDescription& description(PartId id) const;

    /// Pose of the part's frame (not its centre of mass).
    Pose pose(PartId id) const;
    Vec3 linearVelocity(PartId id) const;  ///< of the part frame's origin
    Vec3 angularVelocity(PartId id) const;
    /// Velocity of the material point of the part now at `worldPoint`.
    Vec3 pointVelocity(PartId id, const Vec3& worldPoint) const;
    double mass(PartId id) const;
    /// m/s^2, the world's gravity.
    Vec3 gravity() const;
    /// The bench's box (its top is y = 0), if the world has one.
    std::optional<Eigen::AlignedBox3d> benchBounds() const;
    bool isStatic(PartId id) const;
    bool isAsleep(PartId id) const;
    /// Whether the part touches another body (the bench, a fixture, a part) within 2 mm in the
    /// last step's contacts: it rests on something
    bool supported(PartId id) const;
    /// World-space bounds, with the collision margin.
    Eigen::AlignedBox3d bounds(PartId id) const;
    /// Whether the part fell to the room's floor (PhysicsSettings::floor) and lies there.
    bool onFloor(PartId id) const;

    /// A force (N) at a world point, for the next step only; its moment about the centre of
    /// mass scaled by `torqueScale` (1: the force as it is).
    void applyForce(PartId id, const Vec3& force, const Vec3& worldPoint, double torqueScale = 1.0);
    /// 1/(kg m^2): the part's inverse inertia tensor, in world axes (zero for a static part).
    Mat3 inverseInertia(PartId id) const;
    /// The part's centre of mass (world).
    Vec3 centreOfMass(PartId id) const;
    /// Sets the velocities of the part frame's origin, waking it.
    void setVelocity(PartId id, const Vec3& linear, const Vec3& angular);
    /// Moves a part (and stops it); for tests, resets and snapping.
    void setPose(PartId id, const Pose& pose);
    /// Puts the part at `pose` and makes it static from now on (a target that snaps and locks).
    void lock(PartId id, const Pose& pose);
    /// Whether lock() was called for the part (it is then static too). The one record of a
    /// snapped part: the task runner reads it here.
    bool isLocked(PartId id) const;
    /// Whether `a` and `b` (parts) pass through each other (true) or collide (false, as every
    /// pair does at first): a fastener in its threaded hole, a tool's socket on the head.
    void setPassThrough(PartId a, PartId b, bool through);
    /// Whether the world's gravity acts on the part (off while a hand holds it).
    void setGravityEnabled(PartId id, bool enabled);

    struct RayHit {
        PartId part = -1;
        Vec3 point = Vec3::Zero();
        double distance = 0.0;  ///< m from the ray's start
    };
    /// The first movable part the segment from `from` to `to` hits, if any (fixtures and the
    /// bench are seen through).
    std::optional<RayHit> rayTest(const Vec3& from, const Vec3& to) const;

    /// One fixed step of `dt` seconds.
    void step(double dt);
    double time() const;

    /// Steps the world alone, `dt` at a time, until every movable part sleeps or `maxSeconds`
    /// have passed, then sets the clock back to 0: parts placed on the bench begin at rest and
    /// asleep, as they would after lying there untouched (a part placed in the air falls
    /// first; one that has not come to rest by then begins awake, where it got to). Returns
    /// the seconds stepped.
    double settle(double dt, double maxSeconds);
    /// The movable parts awake now.
    int awakeParts() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace handson
