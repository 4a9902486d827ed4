#pragma once
// A closed-loop synthetic trainee (issue 16): a controller, not a tape. It works through a
// task's reference script one move at a time (reach a part, grasp it, carry it, release it),
// compiling each move against where the part lies now and from where its hand is, and it
// watches what a person would see: whether the part moves with the hand while it carries it,
// where it sits in the hand once lifted (a part the grasp moved: the carry is aimed anew, so
// that the part, not the hand, lands on the goal), and whether the step is done once it let go. A
// part left behind (dropped, slipped, never held) is grasped again after the trainee's reaction
// time; a placement that missed is made again; a move that failed kMaxAttempts times is given up;
// the task's time limit ends it all. Its pace, path, tremor, accuracy and reaction time come from
// its seed (bit-exact), and each method adds its motor model (docs/experiment.md: the controller's
// trigger and its ray grab for parts out of reach, gesture binding's full closure, one grasp's turn
// of the wrist and the assisted grasp's turning in the fingers, a step in for a part out of reach).

#include <handson/trial/TrialRun.h>

#include <optional>
#include <string>
#include <vector>

namespace handson {

/// A move is tried at most this often (the first time and the retries).
constexpr int kMaxAttempts = 4;

/// What one method adds to a trainee's motion (s).
struct MotorModel {
    double reaction = 0.24;  ///< seeing that something went wrong to acting on it
    /// m, per horizontal axis: the spread of where the trainee puts a part down about where it
    /// aims (its accuracy; each placement draws its own error)
    double aimSd = 0.003;
    double graspDwell = 0.0;    ///< closed on the part, before it moves the part
    double releaseDwell = 0.0;  ///< at the goal, before it lets go
    /// rad: the most one grasp turns a held part (the wrist and forearm); a carry that needs
    /// more sets the part down turned this far and takes it again (a regrasp to turn)
    double wristTurn = 100.0 * kPi / 180.0;
    /// the fingers turn a small pinched part in the hand (the assisted grasp): a turn beyond
    /// wristTurn costs time at inHandRate (rad/s) instead of a regrasp
    bool inHandTurning = false;
    double inHandRate = 0.5 * kPi;
    /// m, shoulder to a part's centre: farther, a hand steps in first (stepSeconds each way)
    /// and the controller grabs it with its ray from where its arm reaches (rayFrom)
    double reach = 1.0;
    double stepSeconds = 0.55;
    bool rayGrab = false;
};

/// Where a trainee standing at the bench's front edge has the shoulder of `side` (both: between
/// the two), for the reach of the motor model: 0.5 m over the bench top, 0.18 m to its side.
Vec3 traineeShoulder(const SceneDescription& scene, std::optional<Side> side);
/// The motor model of trainee `seed` using `method` (docs/experiment.md gives the sources).
MotorModel motorModel(InteractionMethod method, unsigned seed);

struct TraineeOptions {
    unsigned seed = 1;
    /// the method as the records name it, with its ablation ("ours+no-bind"): kept with the
    /// stored trial so that it replays with the same settings; empty: the method alone
    std::string variant;
    /// A lapse, for tests and demonstrations: at this trial time (s) the fingers open for
    /// 0.15 s, whatever the trainee holds.
    std::optional<double> fumbleAt;
    /// Once it judged a grasp, the trainee aims the part, not its hand, at the goal: a part
    /// taken off where the move planned (pushed by the closing fingers) moves the rest of the
    /// carry by the miss (`trainee_reaim`). False, for tests: the hand goes where it planned.
    bool reaim = true;
};

struct TraineeEvent {
    /// Regrasp, Replace, GiveUp and TurnRegrasp cost the seconds of their attempt (`lost`);
    /// Step (a step in or back, out of reach) and RayGrab (the controller's ray took a part out
    /// of reach) are the motor model at work, lost 0.
    /// Reaim (the part sat in the hand other than the move planned, so the carry was aimed
    /// anew to land the part, not the hand, at the goal) is lost 0 too.
    enum class Kind { Regrasp, Replace, GiveUp, TurnRegrasp, Step, RayGrab, Reaim };
    Kind kind = Kind::Regrasp;
    double time = 0.0;  ///< s, when the trainee acted on it
    std::string part;
    double lost = 0.0;  ///< s of the attempt that failed
};
std::string_view traineeEventName(TraineeEvent::Kind kind);  ///< "trainee_regrasp", ...

struct TraineeStats {
    int regrasps = 0;      ///< moves begun again after the part was seen not to follow the hand
    int replacements = 0;  ///< moves made again after a release that did not do the step
    int givenUp = 0;       ///< moves abandoned after kMaxAttempts
    int turnRegrasps = 0;  ///< parts set down turned as far as a grasp turns, to take again
    int stepsIn = 0;       ///< steps towards a part or target out of reach (and back)
    int rayGrabs = 0;      ///< parts out of reach grabbed by the controller's ray
    int reaims = 0;        ///< carries aimed anew for a part taken off where the move planned
    double lostS = 0.0;    ///< s spent in attempts that failed
    MotorModel motor;
};

struct TraineeTrial {
    TrialReport report;
    TraineeStats stats;
    std::vector<TraineeEvent> events;
    /// The frames (and, for the controller, wand states) it gave: the trial replays from them.
    TrialInput input;
};

/// Runs `taskId` of `scene` with `method`, driven by a closed-loop trainee following the hand
/// script `scriptText` (read from `scriptFile`, for messages). Deterministic for the options.
/// `afterFrame`, when given, sees the instance after every frame; `settings` are the hand's (an
/// ablation's; its method is `method`).
/// Throws SceneError for a script that does not compile, std::invalid_argument for an unknown
/// task.
TraineeTrial runTraineeTrial(const SceneDescription& scene, const std::string& taskId,
                             const std::string& scriptText, const std::string& scriptFile,
                             InteractionMethod method, const TraineeOptions& options,
                             const AfterTrialFrame& afterFrame = {},
                             const HandSettings& settings = {});

}  // namespace handson
