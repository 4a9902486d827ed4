#pragma once
// Runs one task over a simulation: every frame it evaluates each step (the part within
// tolerance of its target, released, at rest; or taken off), tracks the current step, per-step
// times, wrong-order attempts, drops and the outcome, snaps parts into targets that say so, and
// emits events (step done, grasp, release, snap, drop, wrong order, success, failure) for the GUI
// and the records.

#include <handson/core/Simulation.h>
#include <handson/core/Task.h>

#include <map>
#include <string>
#include <vector>

namespace handson {

struct TaskEvent {
    enum class Kind {
        StepDone,
        Grasp,
        Release,
        Snap,
        Drop,
        WrongOrder,
        Succeeded,
        Failed,
        Floor,  ///< a part fell off onto the room's floor; `detail` says where
        // fastening (Fastening.h): `detail` says how much, which tool
        ThreadStarted,
        CrossThreaded,
        Seated,
        Click,       ///< a torque wrench on the part clicked
        OverTorque,  ///< a Tighten step's part tightened beyond its tolerance
        WrongTool,   ///< a tool that does not fit put on it, or a step done with another tool
        CameFree,    ///< turned out of its thread
    };
    Kind kind;
    double time = 0.0;  ///< s, from the start of the trial
    std::string step;   ///< the step concerned, when one is
    std::string part;   ///< the part concerned, when one is
    std::string detail;
};
std::string_view taskEventName(TaskEvent::Kind k);

enum class TaskOutcome { Running, Succeeded, Failed };

struct StepProgress {
    bool done = false;
    double doneAt = 0.0;        ///< s from the start
    double availableAt = -1.0;  ///< s, when its prerequisites were all done (-1: not yet)
    int wrongOrder = 0;         ///< times its part reached its goal before its turn
    /// a placing step not done: how far its part is from its target now (m), and turned from
    /// it (rad; about the insertion axis not counted, as the tolerance counts it)
    double offBy = 0.0;
    double offByAngle = 0.0;
    /// a fastening step (Thread, Tighten, Loosen): N·m, the achieved torque (Tighten: as it was
    /// done or now), and turns
    bool fastening = false;
    double torque = 0.0;
    double turns = 0.0;
    bool overTorque = false;  ///< a Tighten step's part went past its tolerance (once recorded)
};

struct TaskSettings {
    double restSpeed = 0.05;   ///< m/s: a part slower than this may be at rest
    double restDrift = 0.003;  ///< m: ... and moving less than this over restSeconds
    double restTurn = 0.09;    ///< rad (5 degrees): ... and turning less than this
    double restSeconds = 0.2;  ///< in place, released and at rest this long
};

class TaskRunner {
  public:
    /// `parts` maps part ids to the simulation's parts; every step's part and target must be
    /// there (throws std::invalid_argument otherwise).
    TaskRunner(Task task, const std::vector<Target>& targets, std::map<std::string, PartId> parts,
               const Simulation& sim, TaskSettings settings = {});

    /// Evaluates the task after the simulation reached `time` (s, the simulation's clock).
    void update(Simulation& sim);

    TaskOutcome outcome() const { return outcome_; }
    /// The first step not yet done whose prerequisites are done (-1 when none is left).
    int currentStep() const;
    const Task& task() const { return task_; }
    const std::vector<StepProgress>& progress() const { return progress_; }
    int stepsDone() const;
    int wrongOrderAttempts() const { return wrongOrder_; }
    long drops() const { return drops_; }
    double elapsed() const { return elapsed_; }           ///< s since the start
    double completionTime() const { return completed_; }  ///< s, when it succeeded
    /// Events since the last call.
    std::vector<TaskEvent> takeEvents();
    const std::vector<TaskEvent>& allEvents() const { return all_; }

    /// Whether `part` is within tolerance of `target` now.
    static bool inTolerance(const Pose& part, const Target& target);
    /// How far `part` is from `target` (m) and turned from it (rad), as the tolerance measures.
    static std::pair<double, double> offTarget(const Pose& part, const Target& target);

  private:
    bool available(std::size_t step) const;
    void record(TaskEvent e);

    Task task_;
    std::map<std::string, Target> targets_;
    std::map<std::string, PartId> parts_;
    TaskSettings settings_;
    std::vector<StepProgress> progress_;
    std::vector<Pose> goalPose_;           ///< where the part was when its goal began to hold
    std::vector<double> goalSince_;        ///< when the goal condition began to hold (-1: not)
    std::vector<bool> wrongOrderLatched_;  ///< counted once per arrival
    std::map<PartId, Vec3> start_;         ///< where each part began
    std::map<PartId, GraspState> lastState_;
    std::map<PartId, bool> onFloor_;      ///< the parts on the floor at the last update
    std::size_t fasteningSeen_ = 0;       ///< the fastening events already turned into task events
    std::vector<bool> wasThreaded_;       ///< per step: its fastener has been in its thread
    std::vector<bool> wrongToolLatched_;  ///< per step: a wrong tool reported (once)
    double startTime_ = 0.0;
    double elapsed_ = 0.0;
    double completed_ = 0.0;
    long startDrops_ = 0;
    long drops_ = 0;
    int wrongOrder_ = 0;
    TaskOutcome outcome_ = TaskOutcome::Running;
    std::vector<TaskEvent> pending_;
    std::vector<TaskEvent> all_;
};

}  // namespace handson
