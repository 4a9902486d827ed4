#pragma once
// One training scene in motion: both virtual hands (or controllers), the rigid parts, the
// contacts between them and the grasp of each part, in fixed substeps driven by input time.
//
// The simulation owns the substep loop. Each substep: the hands advance (HandSimulator: the
// skeleton interpolated, the particles' skin vertices skinned, eq. 1, and the particles stepped,
// eq. 2 and 5) -> the contact pass (Contacts.h) -> the interaction method (Interaction.h: the
// assisted grasp's state machine and eq. 3, or gesture or controller binding) -> the follow of
// held parts (Follow.h, eq. 4) -> the rigid-body step (PhysicsWorld) -> the threaded
// joints turn and hold their fasteners on their helices (FasteningPass.h) -> the grasp offsets
// adapt -> the measures (Measures.h). Each pass reads the constant PartModels and writes the
// PartStates.

#include <handson/core/Contacts.h>
#include <handson/core/ControllerFrame.h>
#include <handson/core/Effectors.h>
#include <handson/core/FasteningPass.h>
#include <handson/core/HandSimulator.h>
#include <handson/core/Interaction.h>
#include <handson/core/Measures.h>
#include <handson/core/PartModel.h>
#include <handson/core/PartState.h>
#include <handson/core/PhysicsWorld.h>
#include <handson/core/SurfaceIndex.h>

#include <memory>
#include <vector>

namespace handson {

class Simulation {
  public:
    explicit Simulation(const HandSettings& settings = {}, const PhysicsSettings& physics = {});
    ~Simulation();
    /// The simulation in `other`'s state: the hands, the grasps, the parts' states and models
    /// (shared), the fastening, the measures, and a copy of its physics (PhysicsWorld's copy:
    /// Bullet's caches made anew). It steps exactly as `other` does from then on when `other`
    /// was copied right after keyframe().
    Simulation(const Simulation& other);
    Simulation& operator=(const Simulation&) = delete;

    /// Makes this moment a keyframe: Bullet's caches are made anew (PhysicsWorld::renewCaches),
    /// so that a copy taken now steps exactly as this simulation does. Between frames only.
    void keyframe() { physics_.renewCaches(); }

    /// Adds a part and samples its surface (HandSettings::sampleSpacing unless `spacing` > 0).
    /// Parts given the same shape object share one set of samples and one kd-tree.
    PartId addPart(const BodyDescription& part, double spacing = 0.0);
    /// Threads `fastener` (a movable part; its axis its +y, toward the head) into the feature
    /// whose seated pose is `feature` (+y out of the hole), cut in `carrier` (-1: none):
    /// Fastening.h. Returns the joint.
    /// Throws as FasteningPass::addJoint does.
    int addThreadedJoint(PartId fastener, const FastenerSpec& spec, const Pose& feature,
                         PartId carrier = -1);
    /// Puts a joint in service: seated and tightened to `torque` N·m (FasteningPass::fit).
    void fitThreadedJoint(int joint, double torque);
    /// Makes `part` a tool whose drive may engage the joints' fasteners. Returns the tool.
    int addTool(PartId part, const ToolSpec& spec);
    const FasteningPass& fastening() const { return fastening_; }
    FasteningSettings& fasteningSettings() { return fastening_.settings(); }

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
    /// The part's constant model (shape, surface samples, bounds); throws std::out_of_range.
    const PartModel& model(PartId id) const;
    /// The part's surface samples and their kd-tree.
    const SurfaceIndex& surface(PartId id) const { return *model(id).surface; }
    /// Contacts of the last substep.
    const std::vector<Contact>& contacts() const { return contacts_; }
    const SimulationMetrics& metrics() const { return metrics_; }
    double time() const { return hands_.time(); }

    /// How a hand (or controller) grips now: compared later to tell whether it opened.
    Grip grip(Side side) const { return effectors_.grip(side); }
    /// Whether the grip of `side` has opened since it was `then`.
    bool opened(Side side, const Grip& then) const { return effectors_.opened(side, then); }

  private:
    void substep(double time);
    /// The tracked rule's finger stop (HandSettings::heldFingerDepth): `side`'s contact pose
    /// out of every part that hand holds.
    void stopHeldFingers(Side side, SkeletonPose& pose) const;

    HandSettings settings_;
    HandSimulator hands_;
    PhysicsWorld physics_;
    Effectors effectors_;
    std::unique_ptr<Interaction> interaction_;
    ContactPass contactPass_;
    FasteningPass fastening_;
    std::vector<PartModel> models_;
    std::vector<PartState> parts_;
    std::vector<Contact> contacts_;
    SimulationMetrics metrics_;
};

}  // namespace handson
