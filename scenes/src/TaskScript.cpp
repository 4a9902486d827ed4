#include <handson/core/HandPoser.h>
#include <handson/core/HandScript.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "JsonReader.h"

namespace handson {
namespace {

using detail::Reader;

constexpr double kTravelSpeed = 0.35;  // m/s, the mean speed of a free move
constexpr double kHover = 0.10;        // m above the grasp and place poses

// an action lasts at most an hour: a longer one is a typo, and no task waits for it
double scriptSeconds(const Reader& r, const JsonValue& v, const std::string& field) {
    return r.atMost(v, field, r.positive(v, field, "s"), kMaxActionSeconds, "s");
}

ScriptAction action(const Reader& r, const JsonValue& v, const std::string& field) {
    r.object(v, field);
    const std::string kind = r.string(r.require(v, "do", field), field + ".do");
    ScriptAction a;
    a.line = v.line;
    a.column = v.column;
    auto seconds = [&]() {
        if (const JsonValue* s = v.find("seconds"))
            a.seconds = scriptSeconds(r, *s, field + ".seconds");
    };
    if (kind == "wait") {
        r.onlyKeys(v, field, {"do", "seconds"});
        a.kind = ScriptAction::Kind::Wait;
        a.seconds = scriptSeconds(r, r.require(v, "seconds", field), field + ".seconds");
    } else if (kind == "reach") {
        r.onlyKeys(v, field, {"do", "part", "seconds", "depth_mm", "grip"});
        a.kind = ScriptAction::Kind::Reach;
        a.part = r.id(r.require(v, "part", field), field + ".part");
        seconds();
        if (const JsonValue* d = v.find("depth_mm"))
            a.depth = r.atMost(*d, field + ".depth_mm", r.positive(*d, field + ".depth_mm", "mm"),
                               1000.0, "mm") *
                      1e-3;
        if (const JsonValue* g = v.find("grip")) {
            const std::string gf = field + ".grip";
            r.object(*g, gf);
            r.onlyKeys(*g, gf, {"at", "width_mm", "across"});
            a.gripAt = r.vec3(r.require(*g, "at", gf), gf + ".at", "m, in the part's frame",
                              scene_limits::kMaxDimension);
            const JsonValue& width = r.require(*g, "width_mm", gf);
            a.gripWidth = r.atMost(width, gf + ".width_mm",
                                   r.positive(width, gf + ".width_mm", "mm"), 1000.0, "mm") *
                          1e-3;
            if (const JsonValue* x = g->find("across")) {
                const std::string axis = r.string(*x, gf + ".across");
                if (axis != "x" && axis != "z")
                    r.fail(*x, gf + ".across", "expected \"x\" or \"z\"");
                a.across = axis[0];
            }
        }
    } else if (kind == "grasp") {
        r.onlyKeys(v, field, {"do", "seconds"});
        a.kind = ScriptAction::Kind::Grasp;
        seconds();
    } else if (kind == "carry") {
        r.onlyKeys(v, field, {"do", "target", "seconds"});
        a.kind = ScriptAction::Kind::Carry;
        a.target = r.id(r.require(v, "target", field), field + ".target");
        seconds();
    } else if (kind == "turn") {
        r.onlyKeys(v, field, {"do", "degrees", "seconds"});
        a.kind = ScriptAction::Kind::Turn;
        a.degrees = r.between(r.require(v, "degrees", field), field + ".degrees", -3600.0, 3600.0,
                              "degrees");
        seconds();
    } else if (kind == "release") {
        r.onlyKeys(v, field, {"do", "seconds"});
        a.kind = ScriptAction::Kind::Release;
        seconds();
    } else if (kind == "pose") {
        r.onlyKeys(v, field, {"do", "palm", "grip", "pinch", "seconds"});
        a.kind = ScriptAction::Kind::Pose;
        a.palm = r.pose(r.require(v, "palm", field), field + ".palm");
        auto unit = [&](const char* key, double& out) {
            if (const JsonValue* g = v.find(key)) {
                out = r.number(*g, field + "." + key, "a number from 0 to 1");
                if (out < 0.0 || out > 1.0)
                    r.fail(*g, field + "." + key, "expected a number from 0 to 1");
            }
        };
        unit("grip", a.grip);
        unit("pinch", a.pinch);
        a.seconds = scriptSeconds(r, r.require(v, "seconds", field), field + ".seconds");
    } else {
        r.fail(v, field + ".do",
               "unknown action \"" + kind +
                   "\"; expected wait, reach, grasp, carry, turn, release or pose");
    }
    return a;
}

Eigen::AlignedBox3d worldBounds(const PartShape& shape, const Pose& pose) {
    const Eigen::AlignedBox3d local = shape.bounds();
    Eigen::AlignedBox3d out;
    for (int i = 0; i < 8; ++i) {
        const Vec3 corner((i & 1) ? local.max().x() : local.min().x(),
                          (i & 2) ? local.max().y() : local.min().y(),
                          (i & 4) ? local.max().z() : local.min().z());
        out.extend(pose.position + pose.rotation * corner);
    }
    return out;
}

// Pose of the palm frame "palm down, fingers away from the user", turned by yaw about y.
Pose palmDown(const Vec3& at, double yaw = 0.0) {
    Mat3 down;
    down.col(2) = -Vec3::UnitZ();
    down.col(1) = Vec3::UnitY();
    down.col(0) = down.col(1).cross(down.col(2));
    Pose p;
    p.position = at;
    p.rotation = (Quat(Eigen::AngleAxisd(yaw, Vec3::UnitY())) * Quat(down)).normalized();
    return p;
}

// Thumb and index tips together: where the grip point is when the pinch is closed.
PinchGrip fullPinch(const HandDimensions& dims, Side side) {
    const TrackedHand h = poseHand(dims, side, HandPose::fromGrip(Pose{}, 0.0, 1.0));
    PinchGrip g;
    g.pinch = 1.0;
    g.centre = 0.5 * (h.joint(0, kTip) + h.joint(1, kTip));
    g.axis = (h.joint(1, kTip) - h.joint(0, kTip)).normalized();
    return g;
}

double travelTime(const Vec3& a, const Vec3& b, const std::optional<double>& given) {
    if (given) return *given;
    return std::max(0.6, 1.5 * (b - a).norm() / kTravelSpeed);  // eased: the peak is 1.5x the mean
}

}  // namespace

TaskScriptFile parseTaskScript(const std::string& text, const std::string& file) {
    const JsonValue root = parseJson(text, file);
    const Reader r(file);
    r.object(root, "");
    r.onlyKeys(root, "",
               {"format", "version", "scene", "task", "hand", "rate_hz", "start", "actions"});
    const JsonValue& format = r.require(root, "format", "");
    if (r.string(format, "format") != "handson-script")
        r.fail(format, "format", "expected \"handson-script\"");
    const JsonValue& version = r.require(root, "version", "");
    if (r.number(version, "version", "the format version (1)") != 1.0) {
        r.fail(version, "version", "unsupported script version; this HandsOn reads version 1");
    }
    TaskScriptFile s;
    s.file = file;
    const JsonValue& sceneValue = r.require(root, "scene", "");
    s.scene = r.id(sceneValue, "scene");
    s.sceneAt = {sceneValue.line, sceneValue.column};
    if (const JsonValue* t = root.find("task")) {
        s.task = r.id(*t, "task");
        s.taskAt = {t->line, t->column};
    }
    if (const JsonValue* h = root.find("hand")) {
        const std::string side = r.string(*h, "hand");
        if (side != "right" && side != "left") r.fail(*h, "hand", "expected \"right\" or \"left\"");
        s.side = side == "left" ? Side::Left : Side::Right;
    }
    if (const JsonValue* rate = root.find("rate_hz")) {
        s.rate = r.between(*rate, "rate_hz", kMinScriptRate, kMaxScriptRate, "Hz");
    }
    if (const JsonValue* start = root.find("start"))
        s.start = r.vec3(*start, "start", "m", scene_limits::kMaxPosition);
    const JsonValue& actions = r.require(root, "actions", "");
    if (!actions.isArray() || actions.array.empty())
        r.fail(actions, "actions", "expected a non-empty list");
    for (std::size_t i = 0; i < actions.array.size(); ++i) {
        s.actions.push_back(action(r, actions.array[i], "actions[" + std::to_string(i) + "]"));
        s.actions.back().index = static_cast<int>(i);
    }
    return s;
}

TaskScriptFile loadTaskScript(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SceneError(path, 0, 0, "", "no such file, or it cannot be read");
    std::stringstream buffer;
    buffer << in.rdbuf();
    return parseTaskScript(buffer.str(), path);
}

CompiledScript compileTaskScript(const TaskScriptFile& script, const SceneDescription& scene,
                                 InteractionMethod method) {
    if (script.scene != scene.name) {
        throw SceneError(script.file, script.sceneAt[0], script.sceneAt[1], "scene",
                         "the script is written for scene \"" + script.scene + "\", not for \"" +
                             scene.name + "\"");
    }
    CompiledScript out;
    out.side = script.side;
    out.rate = script.rate;
    const HandDimensions dims = HandDimensions::defaultAdult();
    const double mirror = script.side == Side::Left ? -1.0 : 1.0;
    auto fail = [&](const ScriptAction& a, const std::string& what) {
        throw SceneError(script.file, a.line, a.column, "actions[" + std::to_string(a.index) + "]",
                         what);
    };
    // what the script believes: where each part is
    std::map<std::string, Pose> parts;
    for (const SceneObject& p : scene.parts)
        parts[p.id] = p.pose;

    double t = 0.0;
    MotionKey now;
    now.palm = palmDown(Vec3(mirror * script.start.x(), script.start.y(), script.start.z()));
    auto key = [&](double dt, const Pose& palm, double grip, double pinch, bool travel = false) {
        t += dt;
        MotionKey k;
        k.time = t;
        k.palm = palm;
        k.grip = grip;
        k.pinch = pinch;
        k.holding = now.holding;
        k.travel = travel;
        out.keys.push_back(k);
        now = k;
    };
    key(0.0, now.palm, 0.0, 0.0);

    std::string reached, held;
    PinchGrip closed, open;
    Pose graspPalm;
    Pose partInPalm;  // the held part's frame seen from the palm
    for (const ScriptAction& a : script.actions) {
        switch (a.kind) {
            case ScriptAction::Kind::Wait:
                key(*a.seconds, now.palm, now.grip, now.pinch);
                break;
            case ScriptAction::Kind::Pose:
                key(*a.seconds, a.palm, a.grip, a.pinch, true);
                break;
            case ScriptAction::Kind::Reach: {
                if (!held.empty())
                    fail(a, "reach: the hand still holds " + held + "; release it first");
                const SceneObject* part = scene.part(a.part);
                if (!part) fail(a, "reach: no part \"" + a.part + "\" in scene " + scene.name);
                const auto model = partAsset(part->geometry);
                const Eigen::AlignedBox3d b = worldBounds(*model->collision, parts[a.part]);
                const Vec3 size = b.sizes();
                // pinch across the narrower horizontal extent, unless the script says where
                bool acrossX = a.across ? *a.across == 'x' : size.x() <= size.z();
                const double width = a.gripWidth ? *a.gripWidth : (acrossX ? size.x() : size.z());
                closed = pinchGripFor(dims, script.side, width, 0.002);
                open = pinchGripFor(dims, script.side, width + 0.03, 0.0);
                if (!closed.fits) {
                    std::ostringstream s;
                    s << "reach: " << a.part << " is " << std::lround(width * 1000)
                      << " mm across, wider than the hand's pinch";
                    fail(a, s.str());
                }
                if (!open.fits) open.pinch = 0.0;  // as wide as the hand opens
                Vec3 centre = b.center();
                const double depth = a.depth ? *a.depth : std::min(0.02, 0.5 * size.y());
                centre.y() = std::max(b.max().y() - depth, b.min().y() + 0.003);
                if (a.gripAt) centre = parts[a.part].position + parts[a.part].rotation * *a.gripAt;
                if (method == InteractionMethod::Gesture) {
                    // the gesture grab: the pinch closes just over the part, within the grab's
                    // reach, never squeezing it (a squeezing pinch pushes it away before it binds)
                    closed = fullPinch(dims, script.side);
                    open.pinch = 0.0;
                    centre = Vec3(b.center().x(), b.max().y() + 0.015, b.center().z());
                }
                graspPalm = palmForGrip(closed, centre, acrossX ? Vec3::UnitX() : Vec3::UnitZ());
                Pose above = graspPalm;
                above.position.y() += kHover;
                key(travelTime(now.palm.position, above.position, a.seconds), above, 0.0,
                    open.pinch, true);
                key(1.0, graspPalm, 0.0, open.pinch);
                reached = a.part;
                break;
            }
            case ScriptAction::Kind::Grasp: {
                if (reached.empty()) fail(a, "grasp: reach a part first");
                key(a.seconds.value_or(0.4), graspPalm, 0.0, closed.pinch);
                now.holding = true;
                out.keys.back().holding = true;
                key(0.2, graspPalm, 0.0, closed.pinch);
                partInPalm = compose(inverse(graspPalm), parts[reached]);
                held = reached;
                Pose lifted = graspPalm;
                lifted.position.y() += kHover;
                key(0.8, lifted, 0.0, closed.pinch);
                break;
            }
            case ScriptAction::Kind::Carry: {
                if (held.empty()) fail(a, "carry: grasp a part first");
                const Target* target = scene.target(a.target);
                if (!target)
                    fail(a, "carry: no target \"" + a.target + "\" in scene " + scene.name);
                Pose place = compose(target->pose, inverse(partInPalm));
                place.position.y() += 0.002;
                const Vec3 approach =
                    target->insertionAxis ? Vec3(-*target->insertionAxis) : Vec3(Vec3::UnitY());
                // into a snapping hole: let go just over it (what a trainee does with a bolt
                // over its hole) and let the snap seat it; pushing a part held a few
                // millimetres off the axis into a tight hole only jams it
                if (target->snap && target->insertionAxis && target->positionTolerance >= 0.025) {
                    place.position += 0.5 * target->positionTolerance * approach;
                }
                Pose above = place;
                above.position += kHover * approach;
                key(travelTime(now.palm.position, above.position, a.seconds), above, 0.0,
                    closed.pinch, true);
                key(0.3, above, 0.0, closed.pinch);
                key(0.8, place, 0.0, closed.pinch);
                parts[held] = target->pose;
                graspPalm = place;
                break;
            }
            case ScriptAction::Kind::Turn: {
                if (held.empty()) fail(a, "turn: grasp a part first");
                const Quat turn(Eigen::AngleAxisd(degToRad(a.degrees), Vec3::UnitY()));
                const Pose part = compose(now.palm, partInPalm);
                Pose palm;
                palm.rotation = (turn * now.palm.rotation).normalized();
                palm.position = part.position + turn * (now.palm.position - part.position);
                key(a.seconds.value_or(std::max(0.5, std::abs(a.degrees) / 90.0)), palm, 0.0,
                    closed.pinch);
                Pose p = compose(palm, partInPalm);
                parts[held] = p;
                graspPalm = palm;
                break;
            }
            case ScriptAction::Kind::Release: {
                if (held.empty()) fail(a, "release: the hand holds nothing");
                key(a.seconds.value_or(0.4), now.palm, 0.0,
                    (method == InteractionMethod::Gesture ? 0.0 : open.pinch));
                now.holding = false;
                out.keys.back().holding = false;
                Pose up = now.palm;
                up.position.y() += 0.12;
                key(0.6, up, 0.0, (method == InteractionMethod::Gesture ? 0.0 : open.pinch));
                key(0.3, up, 0.0, 0.0);
                held.clear();
                reached.clear();
                break;
            }
        }
    }
    key(0.5, now.palm, now.grip, now.pinch);
    return out;
}

TremorProfile measureTremor(const std::vector<HandFrame>& frames, Side side) {
    std::vector<double> ts;
    std::vector<Vec3> ps;
    for (const HandFrame& f : frames) {
        if (!f.hand(side)) continue;
        ts.push_back(f.timestamp);
        ps.push_back(f.hand(side)->palm.position);
    }
    TremorProfile out;
    if (ts.size() < 20) return out;
    const double dt = 0.01;
    std::vector<Vec3> q;
    std::size_t j = 0;
    for (double t = ts.front(); t <= ts.back(); t += dt) {
        while (j + 1 < ts.size() && ts[j + 1] < t)
            ++j;
        const double s = ts[j + 1] > ts[j] ? (t - ts[j]) / (ts[j + 1] - ts[j]) : 0.0;
        q.push_back(ps[j] + std::clamp(s, 0.0, 1.0) * (ps[j + 1] - ps[j]));
    }
    const int w = 25, half = w / 2;
    std::vector<Vec3> residual;
    for (std::size_t i = half; i + half < q.size(); ++i) {
        Vec3 mean = Vec3::Zero();
        for (int k = -half; k <= half; ++k)
            mean += q[static_cast<std::size_t>(static_cast<long>(i) + k)];
        residual.push_back(q[i] - mean / w);
    }
    if (residual.size() < 16) return out;
    Vec3 sq = Vec3::Zero();
    for (const Vec3& r : residual)
        sq += r.cwiseProduct(r);
    out.rms = (sq / static_cast<double>(residual.size())).cwiseSqrt();
    // spectral centroid above 4 Hz (a plain DFT: a few hundred samples)
    const std::size_t n = residual.size();
    double weighted = 0.0, total = 0.0;
    for (std::size_t k = 1; k < n / 2; ++k) {
        const double f = static_cast<double>(k) / (static_cast<double>(n) * dt);
        if (f < 4.0) continue;
        double power = 0.0;
        for (int axis = 0; axis < 3; ++axis) {
            double re = 0.0, im = 0.0;
            for (std::size_t i = 0; i < n; ++i) {
                const double a = 2.0 * kPi * static_cast<double>(k * i) / static_cast<double>(n);
                re += residual[i][axis] * std::cos(a);
                im -= residual[i][axis] * std::sin(a);
            }
            power += re * re + im * im;
        }
        weighted += f * power;
        total += power;
    }
    out.centroidHz = total > 0.0 ? weighted / total : 0.0;
    return out;
}

TremorProfile defaultTremor() {
    // measured by measureTremor on pinch-57fps, the steadiest real recording (the hand holds
    // still but for one pinch); RealRecordings tests re-measure it
    TremorProfile p;
    p.rms = Vec3(0.00009, 0.00020, 0.00011);
    p.centroidHz = 5.5;
    return p;
}

CompiledScript syntheticTrainee(const CompiledScript& reference, unsigned seed) {
    CompiledScript out = reference;
    out.seed = seed;
    out.tremorScale = 1.0;
    std::mt19937 rng(seed * 2654435761u + 12345u);
    std::normal_distribution<double> normal(0.0, 1.0);
    // a personal pace: log-normal around 1, mostly within 0.75 .. 1.35
    const double pace = std::clamp(std::exp(0.15 * normal(rng)), 0.7, 1.5);
    std::vector<MotionKey> keys;
    double t = 0.0;
    for (std::size_t i = 0; i < reference.keys.size(); ++i) {
        MotionKey k = reference.keys[i];
        if (i > 0) {
            const double segment = reference.keys[i].time - reference.keys[i - 1].time;
            const double jitter = std::clamp(1.0 + 0.1 * normal(rng), 0.8, 1.2);
            const double scaled = segment * pace * (k.travel ? jitter : 1.0);
            if (k.travel && segment > 0.5) {
                // the path wanders: a waypoint halfway, off the straight line
                MotionKey mid = keys.back();
                mid.time = t + 0.5 * scaled;
                mid.palm = interpolate(keys.back().palm, k.palm, 0.5);
                mid.palm.position +=
                    Vec3(0.012 * normal(rng), 0.01 * std::abs(normal(rng)), 0.012 * normal(rng));
                mid.grip = 0.5 * (keys.back().grip + k.grip);
                mid.pinch = 0.5 * (keys.back().pinch + k.pinch);
                mid.holding = keys.back().holding;
                mid.travel = true;
                keys.push_back(mid);
            }
            t += scaled;
        }
        k.time = t;
        keys.push_back(k);
    }
    out.keys = std::move(keys);
    return out;
}

namespace {

// The wand held in the hand of `frame`: its tip a fixed point under the palm (where a pinch of
// a few centimetres would be), pointing where the fingers point, its trigger pulled while the
// script holds a part. `key` is the script's key at or before the frame (advanced here).
ControllerFrame wandAt(const CompiledScript& script, std::size_t& key, const Vec3& wandTip,
                       const HandFrame& frame) {
    while (key + 1 < script.keys.size() && script.keys[key + 1].time <= frame.timestamp)
        ++key;
    ControllerFrame c;
    if (const auto& hand = frame.hand(script.side)) {
        ControllerState s;
        s.pose.position = hand->palm.position + hand->palm.rotation * wandTip;
        s.pose.rotation = hand->palm.rotation * Quat(Eigen::AngleAxisd(kPi, Vec3::UnitY()));
        s.trigger = script.keys[key].holding ? 1.0 : 0.0;
        c.controllers[static_cast<std::size_t>(sideIndex(script.side))] = s;
    }
    return c;
}

}  // namespace

ScriptFrameStream::ScriptFrameStream(const CompiledScript& script, double endTime,
                                     const HandDimensions& dims)
    : script_(script), hand_(script.side, dims) {
    for (const MotionKey& k : script_.keys)
        hand_.key(k.time, k.palm, k.grip, k.pinch);
    // the frames scriptFrames() gives: i / rate for i = 0 .. floor(end * rate)
    const double end = std::min(hand_.duration(), endTime);
    count_ = static_cast<long>(std::floor(end * script_.rate + 1e-9)) + 1;
    wandTip_ = pinchGripFor(HandDimensions::defaultAdult(), script_.side, 0.04).centre;
    if (script_.tremorScale > 0.0) {
        // band-limited tremor: a few sinusoids around the measured centroid, random phases,
        // scaled to the measured per-axis RMS (a sum of n unit sinusoids has RMS sqrt(n / 2))
        tremor_ = defaultTremor();
        std::mt19937 rng(script_.seed * 40503u + 7u);
        std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi), spread(-2.0, 2.0);
        for (auto& axis : freq_)
            for (double& f : axis)
                f = std::max(2.0, tremor_.centroidHz + spread(rng));
        for (auto& axis : phase_)
            for (double& f : axis)
                f = phase(rng);
    }
}

bool ScriptFrameStream::next(HandFrame& f, ControllerFrame& wands) {
    if (next_ >= count_) return false;
    f = HandFrame{};
    f.timestamp = static_cast<double>(next_) / script_.rate;
    ++next_;
    f.hand(script_.side) = hand_.handAt(f.timestamp);
    if (script_.tremorScale > 0.0) {
        if (auto& hand = f.hand(script_.side)) {
            const double norm = 1.0 / std::sqrt(kWaves / 2.0);
            Vec3 offset;
            for (int a = 0; a < 3; ++a) {
                double s = 0.0;
                for (int w = 0; w < kWaves; ++w)
                    s += std::sin(
                        2.0 * kPi *
                            freq_[static_cast<std::size_t>(a)][static_cast<std::size_t>(w)] *
                            f.timestamp +
                        phase_[static_cast<std::size_t>(a)][static_cast<std::size_t>(w)]);
                offset[a] = script_.tremorScale * tremor_.rms[a] * norm * s;
            }
            hand = transformed(*hand, Transform(Eigen::Translation3d(offset)));
        }
    }
    wands = wandsFor(f);
    return true;
}

ControllerFrame ScriptFrameStream::wandsFor(const HandFrame& f) {
    return wandAt(script_, key_, wandTip_, f);
}

std::vector<HandFrame> scriptMotionFrames(const CompiledScript& script,
                                          const HandDimensions& dims) {
    ScriptFrameStream stream(script, std::numeric_limits<double>::infinity(), dims);
    std::vector<HandFrame> frames;
    frames.reserve(static_cast<std::size_t>(stream.frameCount()));
    HandFrame f;
    ControllerFrame unused;
    while (stream.next(f, unused))
        frames.push_back(std::move(f));
    return frames;
}

std::vector<ControllerFrame> scriptControllerFrames(const CompiledScript& script,
                                                    const std::vector<HandFrame>& frames) {
    std::vector<ControllerFrame> out;
    out.reserve(frames.size());
    const Vec3 wandTip = pinchGripFor(HandDimensions::defaultAdult(), script.side, 0.04).centre;
    std::size_t key = 0;
    for (const HandFrame& f : frames)
        out.push_back(wandAt(script, key, wandTip, f));
    return out;
}

}  // namespace handson
