#pragma once
// The fastening pass of a substep (Fastening.h): after the rigid-body step, each threaded joint
// reads what turns it (the hand or wand that holds its fastener, or a tool engaged on its head),
// turns on its helix as far as the driver's torque reaches, and puts the fastener (and the tool)
// where the thread has them; the holders' grasp offsets are taken anew there, so a hand that
// turns further than the joint goes slips round it, and a hand that turns back, lets go and
// grips again turns it on from where it is (the regrasp people use).

#include <handson/core/Fastening.h>
#include <handson/core/PhysicsWorld.h>

#include <optional>
#include <vector>

namespace handson {

struct StepContext;

class FasteningPass {
  public:
    /// Throws std::invalid_argument for a spec that cannot work (pitch or length not positive,
    /// a static part) and std::out_of_range for an unknown part.
    /// `carrier`: the part the feature is cut in (the fastener passes through it while it is
    /// in the thread; -1: none, the feature stands alone)
    int addJoint(const StepContext& ctx, PartId fastener, const FastenerSpec& spec,
                 const Pose& feature, PartId carrier = -1);
    int addTool(const StepContext& ctx, PartId part, const ToolSpec& spec);
    /// Puts a joint in service before the first substep: seated in its feature and tightened to
    /// `torque` (its achieved torque; loosening it needs the breakaway torque), the fastener
    /// keeping its turn about its axis. Throws std::invalid_argument for a negative torque.
    void fit(StepContext& ctx, int joint, double torque);

    /// After the rigid-body step of the substep ending at `time`.
    void update(StepContext& ctx, double time);

    int joints() const { return static_cast<int>(joints_.size()); }
    int tools() const { return static_cast<int>(tools_.size()); }
    const ThreadState& thread(int joint) const {
        return joints_.at(static_cast<std::size_t>(joint)).state;
    }
    PartId fastener(int joint) const { return joints_.at(static_cast<std::size_t>(joint)).part; }
    const FastenerSpec& spec(int joint) const {
        return joints_.at(static_cast<std::size_t>(joint)).spec;
    }
    PartId toolPart(int tool) const { return tools_.at(static_cast<std::size_t>(tool)).part; }
    const ToolSpec& toolSpec(int tool) const {
        return tools_.at(static_cast<std::size_t>(tool)).spec;
    }
    /// What last turned the joint tightening, and what broke it loose (one never tightened:
    /// what last turned it back) (empty: a hand, or nothing yet).
    std::optional<ToolKind> tightenedWith(int joint) const {
        return joints_.at(static_cast<std::size_t>(joint)).tightenedWith;
    }
    std::optional<ToolKind> loosenedWith(int joint) const {
        return joints_.at(static_cast<std::size_t>(joint)).loosenedWith;
    }
    /// Whether anything has turned the joint tightening since the scene was built (a fitted
    /// fastener's torque is nobody's doing).
    bool tightened(int joint) const {
        return joints_.at(static_cast<std::size_t>(joint)).tightenedWith.has_value() ||
               joints_.at(static_cast<std::size_t>(joint)).tightenedByHand;
    }
    /// The tool engaged on a joint's fastener (-1: none).
    int jointTool(int joint) const { return joints_.at(static_cast<std::size_t>(joint)).tool; }
    /// The joint a tool is engaged on (-1: none).
    int toolJoint(int tool) const { return tools_.at(static_cast<std::size_t>(tool)).joint; }
    /// Every event so far, in order.
    const std::vector<FasteningEvent>& events() const { return events_; }
    /// Joint of the fastener part `id` (-1: it is not one).
    int jointOf(PartId id) const;
    /// Tool of the part `id` (-1: it is not one).
    int toolOf(PartId id) const;

  private:
    struct Joint {
        PartId part = -1;
        FastenerSpec spec;
        Pose feature;
        PartId carrier = -1;
        Pose start;  ///< where it started (aligned with the feature when it started true)
        ThreadState state;
        std::optional<Quat> lastTarget;  ///< its holder's target rotation a substep ago
        int holder = -1;                 ///< the side index whose target that was
        int tool = -1;
        std::optional<ToolKind> tightenedWith, loosenedWith;  // empty: by hand
        bool brokeLoose = false;  ///< loosenedWith is what broke it loose from tight
        bool tightenedByHand = false;
    };
    struct Tool {
        PartId part = -1;
        ToolSpec spec;
        int joint = -1;
        Pose onFastener;     ///< the tool's pose in the fastener's frame as it engaged
        Pose placed;         ///< where the pass put it last
        double extra = 0.0;  ///< rad it turned about the axis beyond the fastener since
        std::optional<Quat> lastTarget;
        int holder = -1;
        /// m: how far its holder's grip has pulled it off the head, summed over the substeps
        /// (forgotten over a second: a hand's drift while it turns is not a pull)
        Vec3 pull = Vec3::Zero();
        bool clicked = false;  ///< a torque wrench clicked and has not been turned back since
        int wrongOn = -1;      ///< the joint it was last put on without fitting (reported once)
        int cameOff = -1;      ///< the joint it was last taken off (not engaged again until away)
    };

    // the rotation its holder's grip wants for the part now, and that holder's side index
    static std::optional<std::pair<Quat, int>> holderTarget(const StepContext& ctx, PartId part);
    static void takeHoldHere(StepContext& ctx, PartId part, const Pose& pose);
    // tightening-positive turn about `axis` a holder asked of part since the last substep
    static double commandedTurn(const StepContext& ctx, PartId part, const Vec3& axis,
                                ThreadHand hand, std::optional<Quat>& last, int& holder);
    void updateTools(StepContext& ctx, double time);
    void record(FasteningEvent e) { events_.push_back(std::move(e)); }

    FasteningSettings settings_;
    std::vector<Joint> joints_;
    std::vector<Tool> tools_;
    std::vector<FasteningEvent> events_;

  public:
    FasteningSettings& settings() { return settings_; }
    const FasteningSettings& settings() const { return settings_; }
};

}  // namespace handson
