#pragma once
// Hand scripts for tasks (docs/scene-format.md): keyframes (palm pose, grip, pinch) and
// object-relative actions (reach a part, grasp it, carry it to a target, turn it, release, wait)
// compiled against a scene into the motion of one hand. Every built-in task ships a reference
// script that completes it. A synthetic trainee turns a script into a seeded, human-like
// variation: slower or faster, a path that wanders, and tremor with the amplitude and spectrum
// measured from the real Leap recordings.

#include <handson/core/HandScript.h>
#include <handson/core/HandSettings.h>
#include <handson/core/Simulation.h>
#include <handson/scenes/Scene.h>
#include <handson/scenes/TrialInput.h>

#include <algorithm>
#include <array>
#include <limits>
#include <map>

#include <optional>
#include <string>
#include <vector>

namespace handson {

/// Which hand a version-2 action moves.
enum class ScriptHand { Left, Right, Both };

struct ScriptAction {
    enum class Kind { Wait, Reach, Grasp, Carry, Turn, Release, Pose };
    Kind kind = Kind::Wait;
    std::string part;                 ///< Reach
    std::optional<double> depth;      ///< Reach: the pinch this far below the part's top (m)
    std::optional<Vec3> gripAt;       ///< Reach: the pinch centre in the part's frame (m)
    std::optional<double> gripWidth;  ///< Reach: what the fingers close on (m)
    std::optional<char> across;       ///< Reach: 'x' or 'z', the world axis thumb to index
    std::optional<Vec3> acrossAxis;   ///< Reach (version 2): any direction thumb to index
    std::optional<Vec3> palmFacing;   ///< Reach (version 2): where the palm faces (world)
    /// Reach (version 2, "power"): the fingers wrapped round a bar, the palm on it, instead of a
    /// pinch; the bar's axis (world) and diameter (m), where the script says (gripAt: a point
    /// on its axis)
    bool power = false;
    std::optional<Vec3> barAxis;
    std::optional<double> barDiameter;
    /// Reach with both hands (version 2, "palms"): the palms press along this horizontal
    /// direction (world; the left hand on its negative side) through palmsAt (the part's frame),
    /// instead of across x through the part's bounds' centre
    std::optional<Vec3> palmsAcross;
    std::optional<Vec3> palmsAt;
    Vec3 turnAxis = Vec3::UnitY();  ///< Turn (version 2: any axis; 1: the vertical)
    /// version 2: the hand it moves (a two-hand script: both unless it says; one-hand: its own)
    std::optional<ScriptHand> hand;
    std::string target;  ///< Carry
    std::optional<double> seconds;
    double degrees = 0.0;  ///< Turn, about turnAxis through the part
    /// Turn: about turnAxis through this part's origin instead (a held tool swung about the
    /// fastener it is on)
    std::string about;
    /// Grasp: m the closed hand lifts the part (0: it holds it where it is, a fastener in its
    /// hole turned where it stands)
    double lift = 0.10;
    Pose palm;                       ///< Pose
    double grip = 0.0, pinch = 0.0;  ///< Pose
    int line = 0;
    int column = 0;
    int index = 0;  ///< its place in the list, for messages

    // Not read from a file: a closed-loop trainee's motor model (app/trial Trainee.h) sets these.
    /// Reach: the controller's ray grab. The wand is pointed at the part's centre from a palm
    /// at `rayFrom` (world) and its trigger pulled there; the part is held where the ray found
    /// it. Only the controller compiles it.
    std::optional<Vec3> rayFrom;
    /// Carry: the hand turns the part by at most this (rad) in one grasp. A carry that needs
    /// more turns it this far where the part was taken and sets it down there instead (the
    /// release after it is a regrasp to turn).
    std::optional<double> maxTurn;
    /// Carry: s the hand waits over the target before it comes down (the fingers turning the
    /// part in the hand).
    double extraSeconds = 0.0;
};

constexpr double kMinScriptRate = 1.0;        ///< Hz
constexpr double kMaxScriptRate = 1000.0;     ///< Hz: no tracker gives more
constexpr double kMaxActionSeconds = 3600.0;  ///< s, one action
constexpr double kSettleSeconds = 1.0;        ///< s a scene settles alone for "aim": "settled"

struct TaskScriptFile {
    std::string file;
    std::string scene;             ///< the scene it is written for
    std::string task;              ///< the task it completes (may be empty)
    std::array<int, 2> sceneAt{};  ///< line, column of the "scene" field
    std::array<int, 2> taskAt{};   ///< line, column of the "task" field
    int version = 1;  ///< 1 or 2 (2 adds pinches in any direction, turns about any axis and
                      ///< aiming at where the parts settle)
    Side side = Side::Right;
    double rate = 90.0;  ///< Hz of the frames it gives
    Vec3 start{0.0, 0.22, 0.18};
    /// Not read from a file: where each hand's palm is when the motion begins (left, right),
    /// instead of palm down at `start` (a closed-loop trainee compiles each move from where its
    /// hand is).
    std::array<std::optional<Pose>, 2> startPalm{};
    /// Version 2, "aim": "settled": the script aims at where each part lies after it settled
    /// alone for kSettleSeconds (a part declared a little above the bench, or tipping onto a
    /// flat), not where the scene declares it.
    bool aimSettled = false;
    /// Version 2, "hand": "both": two hands, the left one first in CompiledScript; actions
    /// move both together (one part between two palms) unless they name one.
    bool twoHands = false;
    std::vector<ScriptAction> actions;
};

/// Reads and checks a hand script. Throws SceneError with file, line, column and field.
TaskScriptFile loadTaskScript(const std::string& path);
TaskScriptFile parseTaskScript(const std::string& text, const std::string& file);

/// One key of the compiled motion.
struct MotionKey {
    double time = 0.0;
    Pose palm;
    double grip = 0.0, pinch = 0.0;
    /// A power grasp's thumb: this share of the way from held out flat in the palm's plane to
    /// where `grip` takes it (powerPose); none: as grip and pinch take it.
    std::optional<double> thumbOut;
    bool holding = false;  ///< a part is held from this key to the next (the trigger, for wands)
    bool travel = false;   ///< the segment to this key is a free move (it may wander)
};

/// One hand's compiled motion.
struct HandTrack {
    Side side = Side::Right;
    std::vector<MotionKey> keys;
};

struct CompiledScript {
    Side side = Side::Right;
    double rate = 90.0;
    std::vector<MotionKey> keys;
    /// A two-hand script's right hand (`side` and `keys` are then its left)
    std::optional<HandTrack> secondHand;
    double tremorScale = 0.0;  ///< 0: none; 1: the measured tremor
    unsigned seed = 0;
    double duration() const {
        const double first = keys.empty() ? 0.0 : keys.back().time;
        const double second =
            secondHand && !secondHand->keys.empty() ? secondHand->keys.back().time : 0.0;
        return std::max(first, second);
    }
};

/// Where every movable part of `scene` lies after `seconds` alone (no hands): the poses a
/// version-2 script with "aim": "settled" compiles against. Deterministic.
std::map<std::string, Pose> settledPoses(const SceneDescription& scene,
                                         double seconds = kSettleSeconds);

/// Compiles the actions against `scene` (part poses, targets, part shapes). Gesture binding
/// closes the pinch fully where the others pinch to the part's width. Throws SceneError at the
/// action that cannot be done (an unknown part, a part too wide to pinch, carry without grasp).
CompiledScript compileTaskScript(const TaskScriptFile& script, const SceneDescription& scene,
                                 InteractionMethod method = InteractionMethod::Ours);

/// Tremor measured from the real recordings: per-axis RMS of the palm's high-passed motion (m)
/// and its spectral centroid (Hz). See docs/scene-format.md for the figures.
struct TremorProfile {
    Vec3 rms = Vec3::Zero();
    double centroidHz = 0.0;
};
/// The profile of a stream of frames (one side), resampled at 100 Hz and high-passed (the
/// residual from a 0.25 s moving average).
TremorProfile measureTremor(const std::vector<HandFrame>& frames, Side side);
/// What the synthetic trainee uses: the steadiest real recording (pinch-57fps).
TremorProfile defaultTremor();

/// A synthetic trainee of `seed`: the same script slower or faster (a personal pace and a
/// per-move jitter), with wandering free moves and tremor. Deterministic for a seed. `move`
/// other than 0: one move of a closed-loop trainee (app/trial Trainee.h), the trainee's pace
/// with that move's own wandering and tremor.
CompiledScript syntheticTrainee(const CompiledScript& reference, unsigned seed, unsigned move = 0);

/// A compiled script's frames one at a time (with its tremor), each with the wand state that
/// goes with it: exactly what scriptMotionFrames() and scriptControllerFrames() give, up to
/// `endTime` (s), without holding them all.
class ScriptFrameStream : public TrialFrameSource {
  public:
    explicit ScriptFrameStream(const CompiledScript& script,
                               double endTime = std::numeric_limits<double>::infinity(),
                               const HandDimensions& dims = HandDimensions::defaultAdult());
    bool next(HandFrame& frame, ControllerFrame& wands) override;
    long frameCount() const { return count_; }

  private:
    ControllerFrame wandsFor(const HandFrame& frame);
    static constexpr int kWaves = 4;
    using Waves = std::array<std::array<double, kWaves>, 3>;
    Vec3 tremorAt(double t, const Waves& freq, const Waves& phase) const;
    CompiledScript script_;
    HandScript hand_;
    std::optional<HandScript> second_;  // a two-hand script's right hand
    long count_ = 0;
    long next_ = 0;
    std::size_t key_ = 0, secondKey_ = 0;
    std::array<Vec3, 2> wandTip_{};  // per side
    TremorProfile tremor_;
    Waves freq_{}, phase_{}, secondFreq_{}, secondPhase_{};
};

/// The frames of a compiled script (with its tremor), and the wand states that go with them
/// (a controller held in the hand, its trigger pulled while a part is held).
std::vector<HandFrame> scriptMotionFrames(
    const CompiledScript& script, const HandDimensions& dims = HandDimensions::defaultAdult());
std::vector<ControllerFrame> scriptControllerFrames(const CompiledScript& script,
                                                    const std::vector<HandFrame>& frames);

}  // namespace handson
