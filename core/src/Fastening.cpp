#include <handson/core/Fastening.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace handson {

namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

struct PitchRow {
    double diameter;  // mm
    double coarse;    // mm
    double fine;      // mm, ISO 261's first-choice fine pitch
};
// ISO 261 (ISO general purpose metric screw threads, selected sizes), first choice sizes and
// the second choice ones a technician meets (M14, M18, M22, M27)
constexpr std::array<PitchRow, 19> kPitches = {{
    {1.6, 0.35, 0.2}, {2.0, 0.4, 0.25}, {2.5, 0.45, 0.35}, {3.0, 0.5, 0.35},  {4.0, 0.7, 0.5},
    {5.0, 0.8, 0.5},  {6.0, 1.0, 0.75}, {8.0, 1.25, 1.0},  {10.0, 1.5, 1.25}, {12.0, 1.75, 1.5},
    {14.0, 2.0, 1.5}, {16.0, 2.0, 1.5}, {18.0, 2.5, 1.5},  {20.0, 2.5, 1.5},  {22.0, 2.5, 1.5},
    {24.0, 3.0, 2.0}, {27.0, 3.0, 2.0}, {30.0, 3.5, 2.0},  {36.0, 4.0, 3.0},
}};

// the rotation of `q` about the unit `axis` (swing-twist decomposition), in (-pi, pi]
double twistAbout(const Quat& q, const Vec3& axis) {
    const double along = q.vec().dot(axis);
    double angle = 2.0 * std::atan2(along, q.w());
    if (angle > kTwoPi / 2.0) angle -= kTwoPi;
    if (angle <= -kTwoPi / 2.0) angle += kTwoPi;
    return angle;
}

}  // namespace

double twistAngle(const Quat& from, const Quat& to, const Vec3& axis) {
    return twistAbout((to * from.conjugate()).normalized(), axis);
}

std::optional<double> isoMetricPitch(double diameterMm, bool fine) {
    for (const PitchRow& r : kPitches) {
        if (std::abs(r.diameter - diameterMm) < 1e-9) return (fine ? r.fine : r.coarse) * 1e-3;
    }
    return std::nullopt;
}

ThreadSpec parseMetricThread(std::string_view designation) {
    const std::string text(designation);
    const auto bad = [&](const std::string& why) {
        return std::invalid_argument("thread '" + text + "': " + why +
                                     " (write M8, M8x1 or M10x1.25-LH)");
    };
    std::string s = text;
    ThreadSpec spec;
    for (const char* suffix : {"-LH", "-lh", " LH"}) {
        const std::string sfx(suffix);
        if (s.size() > sfx.size() && s.compare(s.size() - sfx.size(), sfx.size(), sfx) == 0) {
            spec.hand = ThreadHand::Left;
            s.resize(s.size() - sfx.size());
            break;
        }
    }
    if (s.empty() || (s[0] != 'M' && s[0] != 'm')) throw bad("a metric thread starts with M");
    const std::size_t x = s.find_first_of("xX");
    const std::string size = s.substr(1, x == std::string::npos ? std::string::npos : x - 1);
    char* end = nullptr;
    const double d = std::strtod(size.c_str(), &end);
    if (size.empty() || end != size.c_str() + size.size() || !(d > 0.0) || !std::isfinite(d))
        throw bad("the nominal diameter is not a number of millimetres");
    spec.diameter = d * 1e-3;
    if (x == std::string::npos) {
        const std::optional<double> p = isoMetricPitch(d);
        if (!p)
            throw bad("ISO 261 lists no coarse pitch for M" + size + "; give one (M" + size +
                      "x1.5)");
        spec.pitch = *p;
    } else {
        const std::string pitch = s.substr(x + 1);
        const double p = std::strtod(pitch.c_str(), &end);
        if (pitch.empty() || end != pitch.c_str() + pitch.size() || !(p > 0.0) || !std::isfinite(p))
            throw bad("the pitch is not a number of millimetres");
        if (p >= d) throw bad("the pitch is not smaller than the diameter");
        spec.pitch = p * 1e-3;
    }
    return spec;
}

std::string_view driveName(Drive d) {
    switch (d) {
        case Drive::Hex:
            return "hex";
        case Drive::HexSocket:
            return "hex-socket";
        case Drive::Phillips:
            return "phillips";
        case Drive::Slot:
            return "slot";
    }
    return "hex";
}

Drive driveFromName(std::string_view name) {
    for (Drive d : {Drive::Hex, Drive::HexSocket, Drive::Phillips, Drive::Slot}) {
        if (driveName(d) == name) return d;
    }
    throw std::invalid_argument("unknown drive '" + std::string(name) +
                                "' (hex, hex-socket, phillips, slot)");
}

double FastenerSpec::seatAngle() const {
    return kTwoPi * threadLength / thread.pitch;
}

std::string_view threadPhaseName(ThreadPhase p) {
    switch (p) {
        case ThreadPhase::Free:
            return "free";
        case ThreadPhase::Running:
            return "running";
        case ThreadPhase::Seated:
            return "seated";
        case ThreadPhase::CrossThreaded:
            return "cross-threaded";
    }
    return "free";
}

double ThreadState::turns() const {
    return angle / kTwoPi;
}

namespace {

// a cross-threaded fastener binds: it turns stiffly from the start and jams after
// crossThreadTurns, its torque then rising as steeply as a seated one's
constexpr double kCrossBinding = 3.0;  // times the running torque

double jamAngle(const FastenerSpec& spec) {
    return kTwoPi * spec.crossThreadTurns;
}

// the largest angle from `from` on at which the tightening torque stays within `available`
double reachableAngle(const FastenerSpec& spec, const ThreadState& state, double from,
                      double available) {
    if (tighteningTorque(spec, state, from) > available) return from;
    if (state.phase == ThreadPhase::CrossThreaded) {
        const double binding = kCrossBinding * spec.runningTorque;
        return std::max(from, jamAngle(spec) + (available - binding) / spec.seatStiffness);
    }
    return std::max(from, spec.seatAngle() + (available - spec.runningTorque) / spec.seatStiffness);
}

}  // namespace

double tighteningTorque(const FastenerSpec& spec, const ThreadState& state, double angle) {
    if (state.phase == ThreadPhase::CrossThreaded) {
        const double binding = kCrossBinding * spec.runningTorque;
        return binding + spec.seatStiffness * std::max(0.0, angle - jamAngle(spec));
    }
    return spec.runningTorque + spec.seatStiffness * std::max(0.0, angle - spec.seatAngle());
}

double looseningTorque(const FastenerSpec& spec, const ThreadState& state) {
    if (state.brokenAway) return spec.runningTorque;
    return std::max(spec.runningTorque, spec.breakawayRatio * state.peakTorque);
}

TurnResult turnThread(const FastenerSpec& spec, ThreadState& state, double commanded,
                      double available) {
    TurnResult r;
    if (state.phase == ThreadPhase::Free || commanded == 0.0 || !std::isfinite(commanded) ||
        !(available >= 0.0))
        return r;
    if (commanded > 0.0) {
        const double limit = reachableAngle(spec, state, state.angle, available);
        const double to = std::min(state.angle + commanded, limit);
        r.stalled = to < state.angle + commanded - 1e-12;
        r.turned = to - state.angle;
        state.torque = r.stalled ? std::min(available, tighteningTorque(spec, state, to))
                                 : tighteningTorque(spec, state, to);
        state.windup = 0.0;
        if (r.turned > 0.0) state.brokenAway = false;  // tightened anew: it must break away again
        state.angle = to;
        state.peakTorque = std::max(state.peakTorque, state.torque);
        if (state.phase == ThreadPhase::Running && state.angle >= spec.seatAngle() - 1e-12) {
            state.phase = ThreadPhase::Seated;
            r.seated = true;
        }
        return r;
    }
    // loosening
    if (!state.brokenAway && state.peakTorque > spec.runningTorque) {
        state.windup -= commanded;
        if (state.windup < kBreakawayWindup) {
            r.stalled = true;
            return r;
        }
    }
    const double needed = looseningTorque(spec, state);
    if (available < needed) {
        r.stalled = true;
        state.torque = available;
        return r;
    }
    state.brokenAway = true;
    state.peakTorque = 0.0;  // loose again: a new tightening achieves its own torque
    const double to = state.angle + commanded;
    state.torque = spec.runningTorque;
    // out past the thread's first flank (as far again as a wind-up: a tremor at the mouth
    // does not take it out and put it back)
    if (to <= -kBreakawayWindup) {
        r.turned = -state.angle;
        state = ThreadState{};
        r.cameFree = true;
        return r;
    }
    r.turned = commanded;
    state.angle = to;
    if (state.phase == ThreadPhase::Seated && to < spec.seatAngle())
        state.phase = ThreadPhase::Running;
    return r;
}

ThreadApproach threadApproach(const Pose& fastener, const Pose& feature) {
    ThreadApproach a;
    const Vec3 axis = feature.rotation * Vec3::UnitY();
    const Vec3 own = fastener.rotation * Vec3::UnitY();
    a.tilt = std::acos(std::clamp(own.dot(axis), -1.0, 1.0));
    const Vec3 d = fastener.position - feature.position;
    a.along = d.dot(axis);
    a.offAxis = (d - a.along * axis).norm();
    return a;
}

bool canStart(const FastenerSpec& spec, const ThreadApproach& a, bool* crooked) {
    // the tip at the feature's mouth: its frame (the head's underside) threadLength out, give or
    // take a chamfer's lead-in (3 mm in) and a lift off it (4 mm out)
    const bool atMouth =
        a.along >= spec.threadLength - 0.003 && a.along <= spec.threadLength + 0.004;
    const bool onAxis = a.offAxis <= spec.effectiveCaptureRadius();
    if (!atMouth || !onAxis || a.tilt > spec.captureAngle) return false;
    if (crooked) *crooked = a.tilt > spec.startAngle;
    return true;
}

Pose threadedPose(const FastenerSpec& spec, const Pose& start, double angle) {
    const Vec3 axis = start.rotation * Vec3::UnitY();
    const double sense = spec.thread.hand == ThreadHand::Right ? -1.0 : 1.0;
    Pose p;
    p.position = start.position - axis * (spec.thread.pitch * angle / kTwoPi);
    p.rotation = (Quat(Eigen::AngleAxisd(sense * angle, axis)) * start.rotation).normalized();
    return p;
}

std::string_view toolKindName(ToolKind k) {
    switch (k) {
        case ToolKind::Spanner:
            return "spanner";
        case ToolKind::Ratchet:
            return "ratchet";
        case ToolKind::Screwdriver:
            return "screwdriver";
        case ToolKind::TorqueWrench:
            return "torque-wrench";
    }
    return "spanner";
}

ToolKind toolKindFromName(std::string_view name) {
    for (ToolKind k :
         {ToolKind::Spanner, ToolKind::Ratchet, ToolKind::Screwdriver, ToolKind::TorqueWrench}) {
        if (toolKindName(k) == name) return k;
    }
    throw std::invalid_argument("unknown tool '" + std::string(name) +
                                "' (spanner, ratchet, screwdriver, torque-wrench)");
}

bool toolFits(const ToolSpec& tool, const FastenerSpec& fastener) {
    return tool.drive == fastener.drive && std::abs(tool.size - fastener.driveSize) <= 0.00025;
}

double toolTorqueLimit(const ToolSpec& tool, double handForce, double screwdriverTorque) {
    if (tool.kind == ToolKind::Screwdriver) return screwdriverTorque;
    const double byLever = tool.lever * handForce;
    if (tool.kind == ToolKind::TorqueWrench) return std::min(byLever, tool.setting);
    return byLever;
}

std::string_view fasteningEventName(FasteningEvent::Kind k) {
    constexpr std::array<std::string_view, 8> names = {
        "thread_started", "cross_threaded", "seated",   "click",
        "wrong_tool",     "tool_on",        "tool_off", "came_free"};
    return names[static_cast<std::size_t>(k)];
}

}  // namespace handson
