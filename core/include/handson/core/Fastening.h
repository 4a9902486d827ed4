#pragma once
// Threaded fasteners and the tools that turn them (docs/fastening.md).
//
// A threaded joint couples a fastener part (bolt, screw, nut, stud, plug) to a threaded feature
// (a hole, a stud, a nut seat): brought to the feature with its axis within startAngle and
// turned the tightening way, it starts and then moves on a helix, pitch per turn, and nowhere
// else (pushed along its axis without turning it does not move; turned back it comes out and is
// free). Started crooked (beyond startAngle, within captureAngle) it cross-threads: it jams
// within crossThreadTurns and the task records it. Until the head seats, turning meets the
// running torque; past the seat the torque rises with the angle (seatStiffness), and the
// highest torque reached is the achieved torque. Loosening a seated fastener needs the
// breakaway torque first.
//
// What turns it is a driver: a hand (or wand) holding it, whose grip reaches at most the
// finger-tight torque, or a tool held in the hand whose head engages the fastener's drive (a
// spanner, a ratchet, a screwdriver, a click-type torque wrench), reaching what its lever
// gives. The mechanics here are pure functions of the specs and the state; the Simulation runs
// them every substep (Simulation::addThreadedJoint, addTool).

#include <handson/core/Math.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace handson {

enum class ThreadHand { Right, Left };

/// A screw thread: nominal diameter and pitch (m), right- or left-handed.
struct ThreadSpec {
    double diameter = 0.008;
    double pitch = 0.00125;
    ThreadHand hand = ThreadHand::Right;
};

/// ISO 261 metric pitches (m) for a nominal diameter in mm: coarse, or the first fine pitch.
/// Empty for a size the tables do not list.
std::optional<double> isoMetricPitch(double diameterMm, bool fine = false);

/// Reads a metric thread designation: "M8" (coarse), "M8x1" (that pitch), "M10x1.25-LH"
/// (left-handed). Throws std::invalid_argument naming what is wrong.
ThreadSpec parseMetricThread(std::string_view designation);

/// How a tool takes hold of a fastener's head.
enum class Drive {
    Hex,        ///< an external hex head or a nut: spanners, sockets; size across flats
    HexSocket,  ///< an internal hex (Allen); size across flats
    Phillips,   ///< cross-recess; size the point number (1, 2, 3) in m as 0.001 * number
    Slot,       ///< slotted; size the blade width
};
std::string_view driveName(Drive d);
/// Throws std::invalid_argument for an unknown name.
Drive driveFromName(std::string_view name);

struct FastenerSpec {
    ThreadSpec thread;
    /// m: how far it runs in from its start (the tip at the feature's mouth) to its seat
    double threadLength = 0.012;
    double runningTorque = 0.15;  ///< N·m while it runs down, before the head or nut seats
    /// N·m per rad past the seat: how stiffly the joint's torque rises as it is tightened
    /// (a steel M8 joint: ~25 N·m over 60 degrees)
    double seatStiffness = 25.0;
    /// loosening a seated fastener needs this share of its achieved torque (at least the
    /// running torque) before it turns back
    double breakawayRatio = 0.8;
    double startAngle = degToRad(5.0);     ///< rad: axes within this start true
    double captureAngle = degToRad(25.0);  ///< rad: beyond startAngle, within this: cross-threads
    /// m: the fastener's axis this close to the feature's axis can start (0: a quarter of the
    /// diameter)
    double captureRadius = 0.0;
    /// turns a cross-threaded fastener goes in before it jams hard
    double crossThreadTurns = 0.5;
    Drive drive = Drive::Hex;
    double driveSize = 0.013;  ///< m, across flats (an M8 hex head: 13 mm)
    /// where a tool's drive meets the head, in the fastener's frame (its axis is +y, from the
    /// tip to the head; the frame's origin is the head's underside, where it seats)
    Vec3 drivePoint = Vec3(0.0, 0.005, 0.0);

    double seatAngle() const;  ///< rad turned from the start to the seat
    double effectiveCaptureRadius() const {
        return captureRadius > 0.0 ? captureRadius : 0.25 * thread.diameter;
    }
};

enum class ThreadPhase {
    Free,           ///< not in its feature (or turned back out)
    Running,        ///< started true, running down
    Seated,         ///< the head or nut has seated: torque rises with the angle
    CrossThreaded,  ///< started crooked: it jams
};
std::string_view threadPhaseName(ThreadPhase p);

struct ThreadState {
    ThreadPhase phase = ThreadPhase::Free;
    double angle = 0.0;   ///< rad turned in from the start (tightening positive)
    double torque = 0.0;  ///< N·m the joint resists with now
    /// N·m, the achieved torque: the highest reached tightening (since it last broke loose)
    double peakTorque = 0.0;
    bool brokenAway = false;  ///< loosening: the breakaway torque has been overcome
    /// rad a driver has turned back against a fastener not yet broken loose: the hand and the
    /// tool wind up through kBreakawayWindup before the reverse torque reaches the joint (a
    /// tremor, a lift off the head, is no loosening)
    double windup = 0.0;
    double turns() const;  ///< angle / 2 pi
};

/// The joint's resisting torque (N·m) at `angle` when turned the tightening way.
double tighteningTorque(const FastenerSpec& spec, const ThreadState& state, double angle);
/// The torque (N·m) a driver needs to turn the joint back from where it is now.
double looseningTorque(const FastenerSpec& spec, const ThreadState& state);

/// rad turned back against a seated joint before the reverse torque breaks it loose
constexpr double kBreakawayWindup = 0.05;  // 3 degrees

struct TurnResult {
    double turned = 0.0;    ///< rad it turned (tightening positive)
    bool stalled = false;   ///< the driver could not turn it as far as it was turned
    bool seated = false;    ///< it seated during this turn
    bool cameFree = false;  ///< it turned back out of its feature
};
/// Turns an engaged joint by `commanded` rad (tightening positive) with a driver that can apply
/// at most `available` N·m; updates the state.
TurnResult turnThread(const FastenerSpec& spec, ThreadState& state, double commanded,
                      double available);

/// How a free fastener at `fastener` (its frame) lies against a feature at `feature` (the seated
/// pose's frame; its +y points out of the hole): its axis' tilt (rad), its distance off the
/// feature's axis (m) and how far out along it (m; threadLength at the mouth).
struct ThreadApproach {
    double tilt = 0.0;
    double offAxis = 0.0;
    double along = 0.0;
};
ThreadApproach threadApproach(const Pose& fastener, const Pose& feature);
/// Whether a free fastener lying so may start when turned; `crooked` tells it would cross-thread.
bool canStart(const FastenerSpec& spec, const ThreadApproach& a, bool* crooked);

/// The pose of an engaged fastener: started at `start` (the pose it had, aligned to the feature
/// when it started true), turned in by `angle`.
Pose threadedPose(const FastenerSpec& spec, const Pose& start, double angle);

/// rad: how far `to` is turned from `from` about the unit `axis` (swing-twist), in (-pi, pi].
double twistAngle(const Quat& from, const Quat& to, const Vec3& axis);

enum class ToolKind { Spanner, Ratchet, Screwdriver, TorqueWrench };
std::string_view toolKindName(ToolKind k);
/// Throws std::invalid_argument for an unknown name.
ToolKind toolKindFromName(std::string_view name);

struct ToolSpec {
    ToolKind kind = ToolKind::Spanner;
    Drive drive = Drive::Hex;
    double size = 0.013;  ///< m, across flats (a 13 mm spanner or socket) or the bit's size
    double lever = 0.15;  ///< m, from where the hand holds it to the drive's axis
    /// the drive's centre and its axis (unit, pointing out of the drive toward the fastener's
    /// head: engaged, it runs along the fastener's axis, reversed) in the tool's frame
    Vec3 drivePoint = Vec3::Zero();
    Vec3 driveAxis = Vec3(0.0, -1.0, 0.0);
    /// a ratchet turns the fastener one way and freewheels back: true the tightening way
    bool ratchetTightens = true;
    double setting = 25.0;  ///< N·m: a torque wrench clicks and stops transmitting past it
};

/// Whether the tool's drive fits the fastener's head (same drive, size within 0.25 mm).
bool toolFits(const ToolSpec& tool, const FastenerSpec& fastener);
/// N·m a hand turning the tool can apply through it: its lever times `handForce` (N), a
/// screwdriver the grip's torque on its handle; a torque wrench no more than its setting.
double toolTorqueLimit(const ToolSpec& tool, double handForce, double screwdriverTorque);

/// Settings of the fastening pass (HandSettings keeps what depends on the hand).
struct FasteningSettings {
    /// N·m: what a hand turning a fastener directly reaches (finger-tight: a thumb and two
    /// fingers on an M8 head; docs/fastening.md)
    double fingerTightTorque = 1.2;
    double handForce = 200.0;        ///< N a hand pushes a tool's handle with, sustained
    double screwdriverTorque = 4.0;  ///< N·m a hand turns a screwdriver's handle with
    /// m: a tool's drive this close to a head engages it (a socket's lead-in; a trainee's
    /// wrench put 4.05 mm off a bolt standing free in its bore did not go on at 4 mm)
    double toolEngageDistance = 0.006;
    double toolEngageAngle = degToRad(12.0);
    /// m: a tool's holder pulling it this far off the head takes it off (a hand lifting a
    /// ratchet off a bolt: its pads slid up a 12 mm handle's sides while the head kept it, and
    /// at 12 mm the grasp had lost the tool, at 5 mm held it tilted; the tremor is 0.2 mm RMS)
    double toolLeaveDistance = 0.003;
};

/// What the fastening pass reports (the task runner turns them into task events).
struct FasteningEvent {
    enum class Kind {
        Started,        ///< started true
        CrossThreaded,  ///< started crooked
        Seated,
        Click,      ///< a torque wrench reached its setting and clicked
        WrongTool,  ///< a tool whose drive does not fit was put on the head
        ToolOn,     ///< a tool engaged the head
        ToolOff,
        CameFree,  ///< turned back out of its feature
    };
    Kind kind;
    double time = 0.0;
    int joint = -1;
    int tool = -1;        ///< the tool concerned (-1: none)
    double torque = 0.0;  ///< N·m: the achieved torque (seated, click), the joint's now
    std::string detail;
};
std::string_view fasteningEventName(FasteningEvent::Kind k);

}  // namespace handson
