#pragma once
// One training scene in motion: both virtual hands (or controllers), the rigid parts, the
// contacts between them and the grasp of each part, in fixed substeps driven by input time.
//
// Each substep: skin and particles (HandSimulator) -> contacts of particles and bones with the
// parts whose bounds overlap the hand (FLANN radius queries in each part's frame) -> bounded
// penalty and friction forces into Bullet, particles pushed out -> grasp state per part
// (eq. 3 opposition, eq. 4 follow, binding above gamma) -> Bullet step -> measures.

#include <handson/core/GraspTest.h>
#include <handson/core/HandSimulator.h>
#include <handson/core/PhysicsWorld.h>
#include <handson/core/SurfaceIndex.h>

#include <array>
#include <memory>
#include <optional>
#include <vector>

namespace handson {

/// An HTC Vive style wand: its pose (the wand points along its -z) and trigger.
struct ControllerState {
    Pose pose;
    double trigger = 0.0;  ///< [0, 1]
};

/// Controllers at one instant, for InteractionMethod::Controller.
struct ControllerFrame {
    std::array<std::optional<ControllerState>, 2> controllers;  ///< left, right
};

enum class GraspState {
    Free,      ///< nothing touches it
    Touched,   ///< in contact, not held
    Grasped,   ///< held by opposition (eq. 3), following the hand (eq. 4)
    Bound,     ///< held rigidly: the hand is fast (ours), or gesture / controller binding
    Released,  ///< just let go; back to Touched or Free once contact settles
};
std::string_view graspStateName(GraspState s);

/// One contact between the skin (or a bone) and a part.
struct Contact {
    PartId part = -1;
    Side side = Side::Right;
    int particle = -1;           ///< -1 for a bone contact
    int bone = 0;                ///< the particle's bone, or the colliding bone
    Vec3 point = Vec3::Zero();   ///< world, on the part's surface
    Vec3 normal = Vec3::Zero();  ///< world, out of the part
    double depth = 0.0;          ///< m, how far the particle (or bone) was inside
};

struct SimulationMetrics {
    long grasps = 0;
    long releases = 0;
    long drops = 0;        ///< a held part fell while the grip stayed closed
    long flings = 0;       ///< a part left a contact faster than the hand, by the margin
    double maxSlip = 0.0;  ///< m, drift of a held part relative to its hand
    double maxParticlePenetration = 0.0;  ///< m, deepest particle before it was pushed out
    double maxBonePenetration = 0.0;      ///< m, deepest a bone capsule went into a part
    double maxExcessSpeed = 0.0;          ///< m/s, part speed over the hand's after a contact
};

/// What the simulation knows about one part beyond its rigid body.
struct PartStatus {
    GraspState state = GraspState::Free;
    std::array<bool, 2> heldBy{};  ///< hands (or controllers) holding it: left, right
    int contacts = 0;              ///< particle and bone contacts in the last substep
    /// The pair of contacts (summed per bone) that opposes best (eq. 3, method ours), in the
    /// last substep: what makes or keeps the grasp, for the overlays. Empty when none opposes.
    using Opposition = handson::Opposition;  ///< see GraspTest.h
    std::optional<Opposition> opposition;
};

class Simulation {
  public:
    explicit Simulation(const HandSettings& settings = {}, const PhysicsSettings& physics = {});
    ~Simulation();

    /// Adds a part and samples its surface (HandSettings::sampleSpacing unless `spacing` > 0).
    /// Parts given the same shape object share one set of samples and one kd-tree.
    PartId addPart(const PartDescription& part, double spacing = 0.0);
    /// Uses `model` for its side instead of building one from the first tracked frame.
    void setHandModel(std::shared_ptr<const HandModel> model) { hands_.setModel(std::move(model)); }

    /// Advances to `frame.timestamp` (validated frames only: see FrameGate). `controllers`
    /// drives InteractionMethod::Controller. Returns the substeps run.
    int push(const HandFrame& frame, const ControllerFrame& controllers = {});

    const HandSimulator& hands() const { return hands_; }
    const PhysicsWorld& physics() const { return physics_; }
    PhysicsWorld& physics() { return physics_; }
    const HandSettings& settings() const { return settings_; }
    /// Grasp state of a part; throws std::out_of_range for an unknown id.
    const PartStatus& status(PartId id) const;
    /// The part's surface samples and their kd-tree.
    const SurfaceIndex& surface(PartId id) const;
    /// Contacts of the last substep.
    const std::vector<Contact>& contacts() const { return contacts_; }
    const SimulationMetrics& metrics() const { return metrics_; }
    double time() const { return hands_.time(); }

    /// How a hand (or controller) grips at one moment: compared later to tell whether it opened.
    struct Grip {
        double aperture = 0.0;  ///< m, thumb tip to index tip
        double grab = 0.0;      ///< grab strength
        double trigger = 0.0;   ///< controller trigger
        long activation = -1;   ///< which tracking of the hand (HandState::activation) it was
    };
    Grip grip(Side side) const;
    /// Whether the grip of `side` has opened since it was `then`.
    bool opened(Side side, const Grip& then) const;

  private:
    struct Part;
    void substep(double time);
    void touchParts(Side side);
    void updateGrasp(Part& part, double time);
    void updateGesture(double time);
    void updateController(double time);
    void follow(Part& part, double dt);
    void afterStep(Part& part, double dt);
    void measure(Part& part, double time);
    void bind(Part& part, Side side, const Pose& anchor, GraspState state);
    void grasp(Part& part, const std::array<bool, 2>& hands);
    void release(Part& part, double time);
    Pose anchor(Side side) const;
    double handSpeed(Side side) const;

    HandSettings settings_;
    HandSimulator hands_;
    PhysicsWorld physics_;
    std::vector<Part> parts_;
    std::vector<Contact> contacts_;
    SimulationMetrics metrics_;
    ControllerFrame controllers_;
    ControllerFrame previousControllers_;
    std::array<double, 2> controllerSpeed_{};
    double pushStart_ = 0.0;
    double pushEnd_ = 0.0;
    double substepTime_ = 0.0;
};

}  // namespace handson
