#include <handson/core/FingerStop.h>
#include <handson/core/Follow.h>
#include <handson/core/Simulation.h>
#include <handson/core/StepContext.h>

namespace handson {

Simulation::Simulation(const HandSettings& settings, const PhysicsSettings& physics)
    : settings_(settings),
      hands_(settings),
      physics_(physics),
      effectors_(settings_, hands_),
      interaction_(makeInteraction(settings.method)) {}

Simulation::Simulation(const Simulation& other)
    : settings_(other.settings_),
      hands_(other.hands_),
      physics_(other.physics_),
      effectors_(other.effectors_, settings_, hands_),
      interaction_(other.interaction_->clone()),
      contactPass_(other.contactPass_),
      fastening_(other.fastening_),
      models_(other.models_),
      parts_(other.parts_),
      contacts_(other.contacts_),
      metrics_(other.metrics_) {}

Simulation::~Simulation() = default;

PartId Simulation::addPart(const BodyDescription& description, double spacing) {
    PartModel m;
    m.id = physics_.addPart(description);
    m.shape = description.shape;
    // parts that share a shape (a box of bolts) share its samples and kd-tree
    const double s = spacing > 0.0 ? spacing : settings_.sampleSpacing;
    for (const PartModel& other : models_) {
        if (other.shape == description.shape && other.surface->samples().spacing == s) {
            m.surface = other.surface;
            break;
        }
    }
    if (!m.surface) {
        m.surface = std::make_shared<const SurfaceIndex>(sampleSurface(*description.shape, s));
    }
    m.localBounds = description.shape->bounds();
    m.size = m.localBounds.sizes().norm();
    models_.push_back(std::move(m));
    parts_.emplace_back();
    return models_.back().id;
}

int Simulation::addThreadedJoint(PartId fastener, const FastenerSpec& spec, const Pose& feature,
                                 PartId carrier) {
    const StepContext ctx{settings_, hands_, effectors_, physics_, models_, parts_, metrics_};
    return fastening_.addJoint(ctx, fastener, spec, feature, carrier);
}

void Simulation::fitThreadedJoint(int joint, double torque) {
    StepContext ctx{settings_, hands_, effectors_, physics_, models_, parts_, metrics_};
    fastening_.fit(ctx, joint, torque);
}

int Simulation::addTool(PartId part, const ToolSpec& spec) {
    const StepContext ctx{settings_, hands_, effectors_, physics_, models_, parts_, metrics_};
    return fastening_.addTool(ctx, part, spec);
}

const PartStatus& Simulation::status(PartId id) const {
    return parts_.at(static_cast<std::size_t>(id)).status;
}

const PartModel& Simulation::model(PartId id) const {
    return models_.at(static_cast<std::size_t>(id));
}

int Simulation::push(const HandFrame& frame, const ControllerFrame& controllers) {
    effectors_.beginFrame(controllers, hands_.time(), frame.timestamp);
    if (!hands_.beginFrame(frame)) return 0;
    int steps = 0;
    HandSimulator::ContactAdjust adjust;
    if (settings_.graspRule == GraspRule::TrackedContacts && settings_.heldFingerDepth >= 0.0)
        adjust = [this](Side side, SkeletonPose& pose) { stopHeldFingers(side, pose); };
    while (hands_.substepDue()) {
        substep(hands_.substep(adjust));
        ++steps;
    }
    hands_.endFrame();
    return steps;
}

void Simulation::stopHeldFingers(Side side, SkeletonPose& pose) const {
    const HandState& hand = hands_.hand(side);
    if (!hand.model) return;
    for (std::size_t i = 0; i < parts_.size(); ++i) {
        const PartStatus& st = parts_[i].status;
        if (!isHeld(st.state) || !st.heldBy[static_cast<std::size_t>(sideIndex(side))]) continue;
        const PartModel& m = models_[i];
        stopFingersAt(*hand.model, m, physics_.pose(m.id), settings_.heldFingerDepth, pose);
    }
}

void Simulation::substep(double time) {
    effectors_.setTime(time);
    StepContext ctx{settings_, hands_, effectors_, physics_, models_, parts_, metrics_};
    contactPass_.begin(ctx, contacts_);
    if (interaction_->touchesWithSkin()) {
        for (Side s : kSides) {
            if (hands_.hand(s).active) contactPass_.touch(ctx, hands_, s, contacts_);
        }
    }
    interaction_->update(ctx, time);
    const double dt = settings_.substep;
    for (std::size_t i = 0; i < parts_.size(); ++i) {
        if (isHeld(parts_[i].status.state)) followHolders(ctx, models_[i], parts_[i], dt);
    }
    physics_.step(dt);
    if (interaction_->touchesWithSkin()) ContactPass::boundTouchedSpeeds(ctx);
    fastening_.update(ctx, time);
    for (std::size_t i = 0; i < parts_.size(); ++i) {
        if (isHeld(parts_[i].status.state)) adaptOffsets(ctx, models_[i], parts_[i], dt);
        measurePart(ctx, models_[i], parts_[i], time);
    }
}

}  // namespace handson
