// Compiling a hand script against a scene (TaskScript.h): each action's hand motion from the
// parts' settled poses and the hand's dimensions, and the synthetic trainees varied from it.
// The file format is TaskScriptFormat.cpp, the frame stream TaskScriptStream.cpp.

#include <handson/core/HandPoser.h>
#include <handson/core/HandScript.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

namespace handson {
namespace {

constexpr double kTravelSpeed = 0.35;  // m/s, the mean speed of a free move
constexpr double kHover = 0.10;        // m above the grasp and place poses

Eigen::AlignedBox3d worldBounds(const PartShape& shape, const Pose& pose) {
    // round shapes turned have the bounds they had: a ball that rolled is as wide as before (its
    // local box turned 38 degrees was 56 mm across for a 40 mm ball, and a pinch that wide
    // never closed on it)
    if (const auto* sphere = std::get_if<SphereShape>(&shape.geometry)) {
        const Vec3 r = Vec3::Constant(sphere->radius);
        return Eigen::AlignedBox3d(pose.position - r, pose.position + r);
    }
    if (const auto* capsule = std::get_if<CapsuleShape>(&shape.geometry)) {
        const Vec3 axis = pose.rotation * Vec3(0.0, capsule->halfHeight, 0.0);
        const Vec3 reach = axis.cwiseAbs() + Vec3::Constant(capsule->radius);
        return Eigen::AlignedBox3d(pose.position - reach, pose.position + reach);
    }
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

// Where the part `shape` at `pose` begins and ends along the line through `point` (world) in the
// horizontal direction `axis`, and along the lines `offset` (m) to either side of it: the
// farthest the part reaches each way (m from `point`; the pads close on these), and how square
// its surface faces the pinch there (the least |n . axis| of the two ends). None when no line
// meets the part.
struct PinchReach {
    double lo = 0.0, hi = 0.0;
    double facing = 0.0;
};
std::optional<PinchReach> reachAlong(const PartShape& shape, const Pose& pose, const Vec3& point,
                                     const Vec3& axis, double offset) {
    const Transform toLocal = pose.toTransform().inverse();
    const Vec3 side = axis.cross(Vec3::UnitY()).normalized();
    const double far = shape.bounds().sizes().norm() + (point - pose.position).norm();
    constexpr double kStep = 0.0005;
    std::optional<PinchReach> out;
    Vec3 loAt = Vec3::Zero(), hiAt = Vec3::Zero();  // part frame
    for (const double o : {0.0, -offset, offset}) {
        const Vec3 from = point + o * side;
        const auto at = [&](double t) -> Vec3 { return toLocal * (from + t * axis); };
        // from far out on each side inward, to where the part begins
        const auto inside = [&](double t) { return shape.signedDistance(at(t)) <= 0.0; };
        // then onto the surface, between the last step outside and the first inside
        const auto surface = [&](double outside, double in) {
            for (int i = 0; i < 12; ++i) {
                const double mid = 0.5 * (outside + in);
                (inside(mid) ? in : outside) = mid;
            }
            return outside;
        };
        std::optional<double> hi, lo;
        for (double t = far; t > -far && !hi; t -= kStep)
            if (inside(t)) hi = surface(t + kStep, t);
        if (!hi) continue;
        for (double t = -far; t < far && !lo; t += kStep)
            if (inside(t)) lo = surface(t - kStep, t);
        if (!out) out = PinchReach{*lo, *hi, 0.0};
        if (*lo <= out->lo) out->lo = *lo, loAt = at(*lo);
        if (*hi >= out->hi) out->hi = *hi, hiAt = at(*hi);
    }
    if (!out) return out;
    // the surface's normal at each end (just outside it), from the distance's gradient
    const auto normal = [&](const Vec3& q) {
        constexpr double h = 0.0002;
        Vec3 g;
        for (int i = 0; i < 3; ++i) {
            Vec3 e = Vec3::Zero();
            e[i] = h;
            g[i] = shape.signedDistance(q + e) - shape.signedDistance(q - e);
        }
        return Vec3(pose.rotation * g.normalized());
    };
    out->facing = std::min(std::abs(normal(loAt).dot(axis)), std::abs(normal(hiAt).dot(axis)));
    return out;
}

// How far (m) the hand whose palm is at `palm`, pinching by `pinch`, stays from the nearest of
// `obstacles` (world boxes): the least distance from the surfaces of its digits' capsules and of
// its palm (a slab between the knuckles and the wrist). Negative: it reaches into one.
double handClearance(const HandDimensions& dims, Side side, const Pose& palm, double pinch,
                     const std::vector<Eigen::AlignedBox3d>& obstacles) {
    HandPose pose = HandPose::fromGrip(palm, 0.0, pinch);
    const TrackedHand h = poseHand(dims, side, pose);
    double clearance = std::numeric_limits<double>::infinity();
    const auto from = [&](const Vec3& q, double radius) {
        for (const Eigen::AlignedBox3d& box : obstacles)
            clearance = std::min(clearance, box.exteriorDistance(q) - radius);
    };
    for (int f = 0; f < kFingerCount; ++f) {
        for (int seg = 0; seg < 3; ++seg) {
            const Vec3 a = h.joint(f, kMcp + seg), b = h.joint(f, kMcp + seg + 1);
            for (int i = 0; i <= 4; ++i)
                from(a + (b - a) * (i / 4.0), dims.capsuleRadius(f, seg));
        }
        // the palm and the ball of the thumb: each metacarpal, from the wrist to the knuckle
        const Vec3 a = h.joint(f, kCarp), b = h.joint(f, kMcp);
        for (int i = 0; i <= 4; ++i)
            from(a + (b - a) * (i / 4.0), 0.5 * dims.palmThickness);
    }
    from(h.palm.position, 0.5 * dims.palmThickness);
    return clearance;
}

// m: a pinch whose thumb and index stay this far from every other part is left as it is
constexpr double kCrowdClearance = 0.008;
// the least |n . axis| where a turned pinch's pads meet the part (cos 25 deg)
constexpr double kSquarePinch = 0.906;

// m: a travelling palm passes this far over what it goes over (its fingers hang below it), and
// this far beside it; it rises no more than kMostLift over its path's ends to do so (a path
// under a wing or round an engine is the script writer's to choose, with "pose")
constexpr double kTravelBelow = 0.06;
constexpr double kTravelAside = 0.04;
constexpr double kTravelAbove = 0.05;
constexpr double kMostLift = 0.3;

double travelTime(const Vec3& a, const Vec3& b, const std::optional<double>& given) {
    if (given) return *given;
    return std::max(0.6, 1.5 * (b - a).norm() / kTravelSpeed);  // eased: the peak is 1.5x the mean
}

}  // namespace

CompiledScript compileTaskScript(const TaskScriptFile& script, const SceneDescription& scene,
                                 InteractionMethod method) {
    if (script.scene != scene.name) {
        throw SceneError(script.file, script.sceneAt[0], script.sceneAt[1], "scene",
                         "the script is written for scene \"" + script.scene + "\", not for \"" +
                             scene.name + "\"");
    }
    CompiledScript out;
    out.side = script.twoHands ? Side::Left : script.side;
    out.rate = script.rate;
    const HandDimensions dims = HandDimensions::defaultAdult();
    auto fail = [&](const ScriptAction& a, const std::string& what) {
        throw SceneError(script.file, a.line, a.column, "actions[" + std::to_string(a.index) + "]",
                         what);
    };
    // what the script believes: where each part is
    std::map<std::string, Pose> parts;
    std::map<std::string, double> threadedIn;  // m a threaded part has run in, as compiled
    if (script.aimSettled) {
        parts = settledPoses(scene);
    } else {
        for (const SceneObject& p : scene.parts)
            parts[p.id] = p.pose;
    }
    // a threaded part standing in its feature is as far in as it stands (a bolt in service is
    // all the way in; one a trainee ran in halfway, halfway); anywhere else it starts at 0
    for (const SceneObject& p : scene.parts) {
        const Target* feature = p.thread ? scene.target(p.threadInto) : nullptr;
        if (!feature) continue;
        const ThreadApproach at = threadApproach(parts[p.id], feature->pose);
        if (at.offAxis <= p.thread->effectiveCaptureRadius() && at.tilt <= p.thread->captureAngle &&
            at.along < p.thread->threadLength)
            threadedIn[p.id] =
                std::clamp(p.thread->threadLength - at.along, 0.0, p.thread->threadLength);
    }
    // a scene object's world bounds at `pose`
    auto boundsAt = [](const SceneObject& o, const Pose& pose) {
        return worldBounds(*partAsset(o.geometry)->collision, pose);
    };
    // the world bounds of the part an action reaches for, where the script believes it is
    auto boundsOfPart = [&](const ScriptAction& a) {
        const SceneObject* part = scene.part(a.part);
        if (!part) fail(a, "reach: no part \"" + a.part + "\" in scene " + scene.name);
        return boundsAt(*part, parts[a.part]);
    };
    // the target an action carries to, and the way a part comes into it
    auto targetOf = [&](const ScriptAction& a) -> const Target& {
        const Target* target = scene.target(a.target);
        if (!target) fail(a, "carry: no target \"" + a.target + "\" in scene " + scene.name);
        return *target;
    };
    auto approachOf = [](const Target& target) {
        return target.insertionAxis ? Vec3(-*target.insertionAxis) : Vec3(Vec3::UnitY());
    };
    std::vector<Eigen::AlignedBox3d> fixtureBounds;
    for (const SceneObject& f : scene.fixtures)
        fixtureBounds.push_back(boundsAt(f, f.pose));
    // The height a palm must travel at from `from` to `to` to pass over the fixtures and the
    // parts (where the script believes they are) in its way, carrying `carried` (its bounds
    // where they are as it sets off; none for an empty hand), or none where the straight line
    // is clear. What stands at either end is where the hand works: its own approach handles it
    // (a part reached for, its neighbours, the target's surroundings).
    auto travelHeight =
        [&](const Vec3& from, const Vec3& to, const std::string& held,
            const std::optional<Eigen::AlignedBox3d>& carried) -> std::optional<double> {
        double below = kTravelBelow, aside = kTravelAside;
        if (carried) {
            below = std::max(below, from.y() - carried->min().y() + 0.02);
            for (int i = 0; i < 4; ++i) {
                const Eigen::Vector2d corner((i & 1) ? carried->max().x() : carried->min().x(),
                                             (i & 2) ? carried->max().z() : carried->min().z());
                aside =
                    std::max(aside, (corner - Eigen::Vector2d(from.x(), from.z())).norm() + 0.02);
            }
        }
        const double length = (to - from).norm();
        const int samples = std::max(2, static_cast<int>(std::ceil(length / 0.01)));
        std::optional<double> need;
        auto over = [&](const Eigen::AlignedBox3d& b) {
            auto inside = [&](const Vec3& p) {
                return p.x() > b.min().x() - aside && p.x() < b.max().x() + aside &&
                       p.z() > b.min().z() - aside && p.z() < b.max().z() + aside;
            };
            if (inside(from) || inside(to)) return;
            for (int i = 1; i < samples; ++i) {
                const Vec3 p = from + (to - from) * (static_cast<double>(i) / samples);
                if (!inside(p)) continue;
                const double clear = b.max().y() + below;
                // under it (a wing, a cowl) or over it: nothing in the way
                if (p.y() >= clear || p.y() + kTravelAbove <= b.min().y()) continue;
                need = std::max(need.value_or(clear), clear);
            }
        };
        for (const Eigen::AlignedBox3d& b : fixtureBounds)
            over(b);
        for (const SceneObject& o : scene.parts) {
            if (o.id == held) continue;
            over(boundsAt(o, parts[o.id]));
        }
        if (need && *need - std::max(from.y(), to.y()) > kMostLift) return std::nullopt;
        return need;
    };

    // each hand's track: its keys, and what it has reached and holds
    struct Track {
        Side side = Side::Right;
        std::vector<MotionKey>* keys = nullptr;
        double t = 0.0;
        MotionKey now;
        std::string reached, held;
        PinchGrip closed, open;
        // an aimed pinch (a small part): the palm from where the open pinch is over the grip
        // point to where it has closed on it (aimedClosing); empty for a pinch that closes about
        // a still palm
        std::vector<Pose> closing;
        // a power grasp (reach with "power"): the grip it closes by and its thumb's share (the
        // pinch is then 0; the thumb is out flat while the hand is open)
        bool power = false;
        double closedGrip = 0.0, thumbShare = 1.0;
        Pose graspPalm;
        Pose partInPalm;  // the held part's frame seen from the palm
        // the held tool's drive is on a fastener (swung about it), or the held fastener was
        // turned out of its thread: a carry draws it off along this axis first
        std::optional<Vec3> drawOff;
    };
    std::vector<Track> tracks;
    auto addTrack = [&](Side side, std::vector<MotionKey>& keys) {
        Track h;
        h.side = side;
        h.keys = &keys;
        const double mirror = side == Side::Left ? -1.0 : 1.0;
        // both hands: each starts on its own side, 15 cm from the middle
        const double apart = script.twoHands ? 0.15 : 0.0;
        const auto& given = script.startPalm[side == Side::Left ? 0 : 1];
        h.now.palm = given ? *given
                           : palmDown(Vec3(mirror * (script.start.x() + apart), script.start.y(),
                                           script.start.z()));
        tracks.push_back(h);
    };
    if (script.twoHands) {
        out.secondHand.emplace();
        out.secondHand->side = Side::Right;
        addTrack(Side::Left, out.keys);
        addTrack(Side::Right, out.secondHand->keys);
    } else {
        addTrack(script.side, out.keys);
    }
    auto key = [](Track& h, double dt, const Pose& palm, double grip, double pinch,
                  bool travel = false) {
        h.t += dt;
        MotionKey k;
        k.time = h.t;
        k.palm = palm;
        k.grip = grip;
        k.pinch = pinch;
        if (h.power) k.thumbOut = grip > 0.0 ? h.thumbShare : 0.0;
        k.holding = h.now.holding;
        k.travel = travel;
        h.keys->push_back(k);
        h.now = k;
    };
    for (Track& h : tracks)
        key(h, 0.0, h.now.palm, 0.0, 0.0);
    // A travel of each hand in `hands` from where it is to `palmOf(i)`, at once and for the same
    // time, over what is in the way: the palms rise together (a part held between two hands
    // goes up level), go across, and come down to where they go. `given` is the script's time
    // for the whole travel.
    auto travelTogether = [&](const std::vector<Track*>& hands, const std::vector<Pose>& to,
                              double grip, const std::vector<double>& pinch,
                              const std::optional<double>& given, const std::string& held,
                              const std::optional<Eigen::AlignedBox3d>& carried) {
        double rise = 0.0, fall = 0.0;
        bool lifted = false;
        for (std::size_t i = 0; i < hands.size(); ++i) {
            const Vec3 from = hands[i]->now.palm.position;
            const std::optional<double> need = travelHeight(from, to[i].position, held, carried);
            if (!need) continue;
            lifted = true;
            rise = std::max(rise, *need - from.y());
            fall = std::max(fall, *need - to[i].position.y());
        }
        auto slowest = [&](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
            double most = 0.0;
            for (std::size_t i = 0; i < a.size(); ++i)
                most = std::max(most, travelTime(a[i], b[i], std::nullopt));
            return most;
        };
        std::vector<Vec3> start, end;
        for (std::size_t i = 0; i < hands.size(); ++i) {
            start.push_back(hands[i]->now.palm.position);
            end.push_back(to[i].position);
        }
        if (!lifted) {
            const double dt = given ? *given : slowest(start, end);
            for (std::size_t i = 0; i < hands.size(); ++i)
                key(*hands[i], dt, to[i], grip, pinch[i], true);
            return;
        }
        // up, across, down: the turn of the hand and its closing spread over the three
        std::vector<Vec3> up = start, across = end;
        for (std::size_t i = 0; i < hands.size(); ++i) {
            up[i].y() += std::max(rise, 0.0);
            across[i].y() += std::max(fall, 0.0);
        }
        // (rising and coming down are short moves: no floor of a whole travel's time)
        auto vertical = [&](const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
            double most = 0.3;
            for (std::size_t i = 0; i < a.size(); ++i)
                most = std::max(most, 1.5 * (b[i] - a[i]).norm() / kTravelSpeed);
            return most;
        };
        std::array<double, 3> dt = {vertical(start, up), slowest(up, across),
                                    vertical(across, end)};
        if (given) {
            const double sum = dt[0] + dt[1] + dt[2];
            for (double& d : dt)
                d *= *given / sum;
        }
        const double total = dt[0] + dt[1] + dt[2];
        for (std::size_t i = 0; i < hands.size(); ++i) {
            Track& h = *hands[i];
            const Pose from = h.now.palm;
            const double grip0 = h.now.grip, pinch0 = h.now.pinch;
            const std::array<Vec3, 3> points = {up[i], across[i], end[i]};
            double done = 0.0;
            for (std::size_t k = 0; k < 3; ++k) {
                done += dt[k];
                const double f = k == 2 ? 1.0 : done / total;
                Pose p;
                p.position = points[k];
                p.rotation = k == 2 ? to[i].rotation : from.rotation.slerp(f, to[i].rotation);
                key(h, dt[k], p, grip0 + f * (grip - grip0), pinch0 + f * (pinch[i] - pinch0),
                    true);
            }
        }
    };
    auto travelTo = [&](Track& h, const Pose& to, double grip, double pinch,
                        const std::optional<double>& given) {
        std::optional<Eigen::AlignedBox3d> carried;
        if (!h.held.empty()) {
            carried = boundsAt(*scene.part(h.held), compose(h.now.palm, h.partInPalm));
        }
        travelTogether({&h}, {to}, grip, {pinch}, given, h.held, carried);
    };
    // the hands meet: the earlier one holds still until the later one is there
    auto sync = [&]() {
        double latest = 0.0;
        for (const Track& h : tracks)
            latest = std::max(latest, h.t);
        for (Track& h : tracks) {
            if (h.t < latest) key(h, latest - h.t, h.now.palm, h.now.grip, h.now.pinch);
        }
    };

    auto single = [&](Track& h, const ScriptAction& a) {
        switch (a.kind) {
            case ScriptAction::Kind::Wait:
                key(h, *a.seconds, h.now.palm, h.now.grip, h.now.pinch);
                break;
            case ScriptAction::Kind::Pose:
                key(h, *a.seconds, a.palm, a.grip, a.pinch, true);
                break;
            case ScriptAction::Kind::Reach: {
                if (!h.held.empty())
                    fail(a, "reach: the hand still holds " + h.held + "; release it first");
                if (a.palmsAcross)
                    fail(a,
                         "reach: \"palms\" presses a part between both hands; this reach "
                         "moves one");
                const Eigen::AlignedBox3d b = boundsOfPart(a);
                const Vec3 size = b.sizes();
                h.power = false;
                h.closing.clear();
                if (a.rayFrom) {
                    if (method != InteractionMethod::Controller)
                        fail(a, "reach: only the controller's wand grabs a part by its ray");
                    // the wand (pointing where the fingers point: the palm's z) turned from
                    // palm down by the least rotation that points it from its tip at the
                    // part's centre
                    const Vec3 tip = pinchGripFor(dims, h.side, 0.04).centre;
                    Pose palm = palmDown(*a.rayFrom);
                    const Quat level = palm.rotation;
                    for (int k = 0; k < 4; ++k) {
                        const Vec3 from = palm.position + palm.rotation * tip;
                        const Vec3 to = b.center() - from;
                        if (to.norm() < 1e-6) break;
                        palm.rotation =
                            (Quat::FromTwoVectors(level * Vec3::UnitZ(), to) * level).normalized();
                    }
                    h.open = h.closed = pinchGripFor(dims, h.side, 0.04, 0.0);
                    h.closedGrip = 0.0;
                    h.graspPalm = palm;
                    travelTo(h, palm, 0.0, h.open.pinch, a.seconds);
                    key(h, 0.3, palm, 0.0, h.open.pinch);  // the ray steadied on the part
                    h.reached = a.part;
                    break;
                }
                if (a.power) {
                    // the palm comes down on the bar, the fingers wrap round it: by default
                    // the part's longer horizontal extent is the bar, through its bounds'
                    // centre, as thick as the part is across it
                    const bool alongX = size.x() >= size.z();
                    const Vec3 axis =
                        a.barAxis ? *a.barAxis : Vec3(alongX ? Vec3::UnitX() : Vec3::UnitZ());
                    const Vec3 centre =
                        a.gripAt ? Vec3(parts[a.part].position + parts[a.part].rotation * *a.gripAt)
                                 : Vec3(b.center());
                    const double diameter = a.barDiameter
                                                ? *a.barDiameter
                                                : std::min(size.y(), alongX ? size.z() : size.x());
                    PowerGrip g = powerGripFor(dims, h.side, centre, axis, diameter);
                    if (!g.fits) {
                        std::ostringstream m;
                        m << "reach: " << a.part << "'s bar is " << std::lround(diameter * 1000)
                          << " mm across, thicker than the fingers wrap round (say "
                             "\"diameter_mm\" if the bar is thinner than the part)";
                        fail(a, m.str());
                    }
                    if (method == InteractionMethod::Gesture) g = closedToFist(dims, h.side, g);
                    h.power = true;
                    h.closedGrip = g.grip;
                    h.thumbShare = g.thumbShare;
                    h.closed = PinchGrip{};  // no pinch: the thumb is out flat, then on the bar
                    h.open = h.closed;
                    h.graspPalm = g.palm;
                    Pose above = h.graspPalm;
                    above.position.y() += kHover;
                    travelTo(h, above, 0.0, 0.0, a.seconds);
                    key(h, 1.0, h.graspPalm, 0.0, 0.0);
                    h.reached = a.part;
                    break;
                }
                h.closedGrip = 0.0;
                // pinch across the narrower horizontal extent, unless the script says where
                const bool acrossX = a.across ? *a.across == 'x' : size.x() <= size.z();
                const Vec3 facing = a.palmFacing ? *a.palmFacing : Vec3(-Vec3::UnitY());
                Vec3 centre = b.center();
                const double depth = a.depth ? *a.depth : std::min(0.02, 0.5 * size.y());
                centre.y() = std::max(b.max().y() - depth, b.min().y() + 0.003);
                if (a.gripAt) centre = parts[a.part].position + parts[a.part].rotation * *a.gripAt;
                if (method == InteractionMethod::Gesture)
                    centre = Vec3(b.center().x(), b.max().y() + 0.015, b.center().z());
                // the pinch along `axis` (thumb to index): how wide, how closed and open, where
                // the palm is
                struct Pinch {
                    Vec3 axis;
                    double width = 0.0;
                    bool fits = true;  // no wider than the hand's pinch
                    PinchGrip closed, open;
                    Vec3 centre;  // the grip point (world)
                    Vec3 facing;  // the palm's normal (world)
                    Pose palm;
                    std::vector<Pose> closing;  // aimed: from open to closed
                    Pose openPalm() const { return closing.empty() ? palm : closing.front(); }
                };
                // `opening`: how much wider than the part the pinch opens before it closes
                // `width`, when given: the part's extent along `axis` (else its bounds'), and
                // `at` the grip point (else `centre`)
                const auto pinchAlong = [&](const Vec3& axis, double opening = 0.03,
                                            std::optional<double> width = std::nullopt,
                                            std::optional<Vec3> at = std::nullopt,
                                            std::optional<Vec3> facingAt = std::nullopt) {
                    Pinch p;
                    p.facing = facingAt ? *facingAt : facing;
                    p.axis = axis;
                    p.centre = at ? *at : centre;
                    // the part's extent along the pinch (its bounds seen along that direction)
                    p.width = a.gripWidth ? *a.gripWidth
                              : width     ? *width
                                          : size.cwiseProduct(axis.cwiseAbs()).sum();
                    p.closed = pinchGripFor(dims, h.side, p.width, 0.002);
                    p.fits = p.closed.fits;
                    p.open = pinchGripFor(dims, h.side, p.width + opening, 0.0);
                    if (!p.open.fits) p.open.pinch = 0.0;  // as wide as the hand opens
                    if (method == InteractionMethod::Gesture) {
                        // the gesture grab: the pinch closes just over the part, within the
                        // grab's reach, never squeezing it (a squeezing pinch pushes it away
                        // before it binds)
                        p.closed = fullPinch(dims, h.side);
                        p.open.pinch = 0.0;
                    }
                    p.palm = palmForGrip(p.closed, p.centre, axis, p.facing);
                    // a small flat part (a washer, a nut, a small cube: no taller than the
                    // pinch is wide): the tips close on the grip point, as a person closes a
                    // pinch on a part lying on the bench (the matrix's pinches do the same);
                    // about a still palm the tips sweep along the fingers and push it across
                    // the bench. A taller one (a bolt standing in its lug) is pinched above its
                    // support as before: aimed, the index's middle bone came down on a bolt's
                    // head. A hand holding a wand keeps it still as it pulls the trigger, and
                    // gesture binding closes over the part, not on it
                    if (p.width <= kAimedPinchWidth && size.y() <= p.width &&
                        (method == InteractionMethod::Ours || method == InteractionMethod::Physics))
                        p.closing =
                            aimedClosing(dims, h.side, p.palm, p.open.pinch, p.closed.pinch);
                    return p;
                };
                Pinch pinch = pinchAlong(
                    a.acrossAxis ? *a.acrossAxis : Vec3(acrossX ? Vec3::UnitX() : Vec3::UnitZ()));
                if (!pinch.fits) {
                    std::ostringstream s;
                    s << "reach: " << a.part << " is " << std::lround(pinch.width * 1000)
                      << " mm across, wider than the hand's pinch";
                    fail(a, s.str());
                }
                // among other parts, the thumb goes where there is room. Its proximal bone
                // stands out 3-4 cm beyond the pinch on its side: on a 55 mm grid it swept the
                // neighbour there by 26 mm (tests/scenes/CrowdTest.cpp). A pinch across z may
                // have its thumb on either side (the fingers pointing left or right); across x
                // the other way round, the fingers would point at the user. (Pinching a nut
                // across z instead, corner to corner, held nothing and pushed both neighbours.)
                // Where the script says how to pinch, or the thumb and index stay clear,
                // nothing changes.
                if (!a.across && !a.acrossAxis && !a.palmFacing && !a.gripWidth) {
                    // the neighbours: the other loose parts, not what the part lies in or on
                    // (a tray, a part it is stacked on: their bounds hold it) nor the fixtures
                    // (an engine's bounds are no measure of the room beside a bolt in its lug)
                    std::vector<Eigen::AlignedBox3d> others;
                    for (const SceneObject& o : scene.parts) {
                        if (o.id == a.part || o.fixture) continue;
                        const Eigen::AlignedBox3d box = boundsAt(o, parts[o.id]);
                        if (!box.intersects(b)) others.push_back(box);
                    }
                    const auto room = [&](const Pinch& p) {
                        return std::min(
                            handClearance(dims, h.side, p.openPalm(), p.open.pinch, others),
                            handClearance(dims, h.side, p.palm, p.closed.pinch, others));
                    };
                    double here = room(pinch);
                    if (here < kCrowdClearance) {
                        // the pinch turned about the vertical, the fingers pointing anywhere
                        // from left to right away from the user (thumb to index from -z round
                        // through +x to +z): the turn nearest the usual one with room, else
                        // the one with the most. On a 55 mm grid the thumb of a pinch across x
                        // lay over the bolt beside a nut, and its pad came down on it (9 mm)
                        const SceneObject& part = *scene.part(a.part);
                        const std::shared_ptr<const PartAsset> asset = partAsset(part.geometry);
                        const PartShape& shape = *asset->collision;
                        const Pose& at = parts[a.part];
                        const double usual = acrossX ? 0.0 : 90.0;
                        std::optional<Pinch> best;
                        double bestRoom = here + 0.002, bestTurn = 0.0;
                        for (int deg = -90; deg <= 90; deg += 15) {
                            const double th = degToRad(deg);
                            const Vec3 axis(std::cos(th), 0.0, std::sin(th));
                            // where the pads close on it: the part along the pinch through
                            // the grip point, and 3 mm to either side (a bolt pinched aslant
                            // across its shank is as wide as the shank's slant section, not
                            // as the bolt)
                            // (a line through a thin part: the grip point may lie above a
                            // washer, the pads reaching down past it)
                            Vec3 line = centre;
                            line.y() = std::clamp(line.y(), b.min().y() + 0.25 * size.y(),
                                                  b.max().y() - 0.25 * size.y());
                            const auto ends = reachAlong(shape, at, line, axis, 0.003);
                            // the pads must meet faces that face them: pinched aslant across
                            // its shank, a lying bolt turned in the pinch and was never held
                            if (!ends || ends->facing < kSquarePinch) continue;
                            const double width = ends->hi - ends->lo;
                            const Vec3 middle = centre + 0.5 * (ends->lo + ends->hi) * axis;
                            const Pinch flat = pinchAlong(axis, 0.03, width, middle);
                            if (!flat.fits) continue;
                            // and pitched: the fingers pointing down into the gap, the palm
                            // higher, facing down and ahead (a hand picking from a tray)
                            const Vec3 fingers = flat.palm.rotation * Vec3::UnitZ();
                            for (const int pitch : {0, 20, 40, 60}) {
                                if (deg == usual && pitch == 0) continue;
                                const double ph = degToRad(pitch);
                                const Vec3 facingThere =
                                    -std::cos(ph) * Vec3::UnitY() - std::sin(ph) * fingers;
                                const Pinch p =
                                    pitch == 0 ? flat
                                               : pinchAlong(axis, 0.03, width, middle, facingThere);
                                const double there = room(p);
                                const double turn = std::abs(deg - usual) + pitch;
                                const bool roomy = there >= kCrowdClearance;
                                const bool bestRoomy = bestRoom >= kCrowdClearance;
                                if ((roomy && (!bestRoomy || turn < bestTurn)) ||
                                    (!roomy && !bestRoomy && there > bestRoom)) {
                                    best = p;
                                    bestRoom = there;
                                    bestTurn = turn;
                                }
                            }
                        }
                        if (best) {
                            pinch = *best;
                            here = bestRoom;
                        }
                    }
                    // still short of room: the pinch opens less before it closes, as a hand
                    // reaching between parts does (open 3 cm wider than a nut on a 55 mm grid,
                    // the thumb's pad came down on the bolt beside it and pushed it 9 mm)
                    for (const double opening : {0.02, 0.015, 0.01}) {
                        if (here >= kCrowdClearance) break;
                        const Pinch narrower = pinchAlong(pinch.axis, opening, pinch.width,
                                                          pinch.centre, pinch.facing);
                        const double there = room(narrower);
                        if (there > here) {
                            pinch = narrower;
                            here = there;
                        }
                    }
                }
                h.closed = pinch.closed;
                h.open = pinch.open;
                h.graspPalm = pinch.palm;
                h.closing = pinch.closing;
                Pose above = pinch.openPalm();
                above.position.y() += kHover;
                travelTo(h, above, 0.0, h.open.pinch, a.seconds);
                key(h, 1.0, pinch.openPalm(), 0.0, h.open.pinch);
                h.reached = a.part;
                break;
            }
            case ScriptAction::Kind::Grasp: {
                if (h.reached.empty()) fail(a, "grasp: reach a part first");
                const double closeTime = a.seconds.value_or(0.4);
                if (h.closing.size() > 1) {
                    const double n = static_cast<double>(h.closing.size() - 1);
                    for (std::size_t k = 1; k < h.closing.size(); ++k) {
                        const double f = static_cast<double>(k) / n;
                        key(h, closeTime / n, h.closing[k], h.closedGrip,
                            h.open.pinch + f * (h.closed.pinch - h.open.pinch));
                    }
                } else {
                    key(h, closeTime, h.graspPalm, h.closedGrip, h.closed.pinch);
                }
                h.now.holding = true;
                h.keys->back().holding = true;
                key(h, 0.2, h.graspPalm, h.closedGrip, h.closed.pinch);
                h.partInPalm = compose(inverse(h.graspPalm), parts[h.reached]);
                h.held = h.reached;
                if (a.lift > 0.0) {
                    Pose lifted = h.graspPalm;
                    lifted.position.y() += a.lift;
                    key(h, 0.8, lifted, h.closedGrip, h.closed.pinch);
                }
                break;
            }
            case ScriptAction::Kind::Carry: {
                if (h.held.empty()) fail(a, "carry: grasp a part first");
                if (h.drawOff) {
                    // off the head, or out of the hole, along the fastener's axis first (a
                    // sideways pull is a swing, and the head keeps the socket: the hand lost
                    // the tool so; a bolt's shank stood in its bore)
                    Pose off = h.now.palm;
                    off.position += 0.03 * *h.drawOff;
                    key(h, 0.4, off, h.closedGrip, h.closed.pinch);
                    parts[h.held].position += 0.03 * *h.drawOff;
                    h.drawOff.reset();
                }
                const Target& target = targetOf(a);
                Pose place = compose(target.pose, inverse(h.partInPalm));
                place.position.y() += 0.002;
                const Vec3 approach = approachOf(target);
                // into a snapping hole: let go just over it (what a trainee does with a bolt
                // over its hole) and let the snap seat it; pushing a part h.held a few
                // millimetres off the axis into a tight hole only jams it
                if (target.snap && target.insertionAxis && target.positionTolerance >= 0.025) {
                    place.position += 0.5 * target.positionTolerance * approach;
                }
                if (a.maxTurn) {
                    // more to turn than one grasp turns: turn it that far over where it was
                    // taken and set it down there
                    const Pose part = compose(h.now.palm, h.partInPalm);
                    const Eigen::AngleAxisd need(
                        (target.pose.rotation * part.rotation.conjugate()).normalized());
                    if (need.angle() > *a.maxTurn + 1e-9) {
                        const Quat turn(Eigen::AngleAxisd(*a.maxTurn, need.axis()));
                        Pose palm;
                        palm.rotation = (turn * h.now.palm.rotation).normalized();
                        palm.position =
                            part.position + turn * (h.now.palm.position - part.position);
                        key(h, std::max(0.5, *a.maxTurn / (0.5 * kPi)), palm, h.closedGrip,
                            h.closed.pinch);
                        Pose down = palm;
                        down.position.y() = h.graspPalm.position.y() + 0.002;
                        key(h, 0.8, down, h.closedGrip, h.closed.pinch);
                        parts[h.held] = compose(down, h.partInPalm);
                        h.graspPalm = down;
                        break;
                    }
                }
                Pose above = place;
                above.position += kHover * approach;
                travelTo(h, above, h.closedGrip, h.closed.pinch, a.seconds);
                if (a.extraSeconds > 0.0)
                    key(h, a.extraSeconds, above, h.closedGrip, h.closed.pinch);
                key(h, 0.3, above, h.closedGrip, h.closed.pinch);
                key(h, 0.8, place, h.closedGrip, h.closed.pinch);
                parts[h.held] = target.pose;
                h.graspPalm = place;
                break;
            }
            case ScriptAction::Kind::Turn: {
                if (h.held.empty()) fail(a, "turn: grasp a part first");
                const Pose part = compose(h.now.palm, h.partInPalm);
                const double total = a.seconds.value_or(std::max(0.5, std::abs(a.degrees) / 90.0));
                // keys of at most 10 degrees where the palm goes round on the arc
                const int pieces =
                    std::max(1, static_cast<int>(std::ceil(std::abs(a.degrees) / 10.0)));
                // the palm `from` turned by `angle` (rad) about turnAxis through `centre`
                const auto onArc = [&](const Vec3& centre, const Pose& from, double angle) {
                    const Quat partial(Eigen::AngleAxisd(angle, a.turnAxis));
                    Pose p;
                    p.rotation = (partial * from.rotation).normalized();
                    p.position = centre + partial * (from.position - centre);
                    return p;
                };
                if (!a.about.empty()) {
                    // a held tool swung about the fastener it is on: the palm goes round the
                    // fastener's axis on the arc, the tool with it
                    const auto about = parts.find(a.about);
                    if (about == parts.end())
                        fail(a, "turn: no part '" + a.about + "' to turn about");
                    if (a.about == h.held) fail(a, "turn: 'about' names the part the hand holds");
                    const Pose from = h.now.palm;  // (each key moves h.now)
                    // a tool that drives the fastener this way turns it on its helix: the palm
                    // goes with it, in or out (a ratchet's and a torque wrench's return swing
                    // freewheels and leaves it)
                    const SceneObject* fastener = scene.part(a.about);
                    const SceneObject* tool = scene.part(h.held);
                    double advance = 0.0;  // m it runs in over the whole swing (out: < 0)
                    Vec3 axis = Vec3::UnitY();
                    if (fastener && fastener->thread && tool && tool->tool) {
                        const FastenerSpec& f = *fastener->thread;
                        axis = about->second.rotation * Vec3::UnitY();
                        const double sense = f.thread.hand == ThreadHand::Right ? -1.0 : 1.0;
                        const double tightening = sense * a.degrees * a.turnAxis.dot(axis);
                        const bool ratchets = tool->tool->kind == ToolKind::Ratchet ||
                                              tool->tool->kind == ToolKind::TorqueWrench;
                        if (!ratchets || (tightening > 0.0) == tool->tool->ratchetTightens) {
                            double& in = threadedIn[a.about];
                            const double to = std::clamp(in + f.thread.pitch * tightening / 360.0,
                                                         0.0, f.threadLength);
                            advance = to - in;
                            in = to;
                        }
                    }
                    Pose palm;
                    for (int k = 1; k <= pieces; ++k) {
                        const double share = static_cast<double>(k) / pieces;
                        palm = onArc(about->second.position, from, degToRad(a.degrees) * share);
                        palm.position -= axis * (advance * share);
                        key(h, total / pieces, palm, h.closedGrip, h.closed.pinch);
                    }
                    about->second.position -= axis * advance;
                    h.drawOff = about->second.rotation * Vec3::UnitY();
                    parts[h.held] = compose(palm, h.partInPalm);
                    h.graspPalm = palm;
                    break;
                }
                Pose palm = onArc(part.position, h.now.palm, degToRad(a.degrees));
                Pose p = compose(palm, h.partInPalm);
                // a threaded part turned the tightening way runs in pitch x turns (out the
                // other way), no farther than its seat nor out of its mouth: the hand goes with
                // its head (docs/fastening.md)
                double lastKey = total;
                const SceneObject* threaded = scene.part(h.held);
                if (threaded && threaded->thread) {
                    // the palm goes round the head on the arc (a straight line between the ends
                    // of a third of a turn leaves the head by centimetres halfway: the part
                    // stays where the thread has it), and down its helix
                    const FastenerSpec& f = *threaded->thread;
                    const Vec3 axis = part.rotation * Vec3::UnitY();
                    const double sense = f.thread.hand == ThreadHand::Right ? -1.0 : 1.0;
                    double& in = threadedIn[h.held];
                    // m: how far in it is, `share` of the way through the turn
                    const auto inAt = [&](double share) {
                        const double turns =
                            sense * a.degrees * share / 360.0 * a.turnAxis.dot(axis);
                        return std::clamp(in + f.thread.pitch * turns, 0.0, f.threadLength);
                    };
                    const Pose from = h.now.palm;  // (each key moves h.now)
                    for (int k = 1; k < pieces; ++k) {
                        const double share = static_cast<double>(k) / pieces;
                        Pose mid = onArc(part.position, from, degToRad(a.degrees) * share);
                        mid.position -= axis * (inAt(share) - in);
                        key(h, total / pieces, mid, h.closedGrip, h.closed.pinch);
                    }
                    lastKey = total / pieces;
                    const double to = inAt(1.0);
                    p.position -= axis * (to - in);
                    palm.position -= axis * (to - in);
                    in = to;
                    // turned out of its thread: a carry draws it out of its hole first
                    if (to <= 0.0) h.drawOff = axis;
                }
                key(h, lastKey, palm, h.closedGrip, h.closed.pinch);
                parts[h.held] = p;
                h.graspPalm = palm;
                break;
            }
            case ScriptAction::Kind::Release: {
                if (h.held.empty()) fail(a, "release: the hand holds nothing");
                h.drawOff.reset();
                key(h, a.seconds.value_or(0.4), h.now.palm, 0.0,
                    (method == InteractionMethod::Gesture ? 0.0 : h.open.pinch));
                h.now.holding = false;
                h.keys->back().holding = false;
                Pose up = h.now.palm;
                up.position.y() += 0.12;
                key(h, 0.6, up, 0.0, (method == InteractionMethod::Gesture ? 0.0 : h.open.pinch));
                key(h, 0.3, up, 0.0, 0.0);
                h.held.clear();
                h.reached.clear();
                h.closing.clear();
                h.power = false;  // clear of the part: the thumb relaxes from here on
                break;
            }
        }
    };

    // Both hands on one part: the palms pressed on its two sides across x (the left hand on
    // its -x side), fingers away from the user, at its middle height; they squeeze it, lift,
    // carry and turn it, and let go of it together.
    struct Pair {
        std::string reached, held;
        std::array<Vec3, 2> normal{};  // out of the part, at each palm
        std::array<Pose, 2> partInPalm;
    } pair;
    constexpr double kPairSqueeze = 0.006;  // m per side: a firm two-hand hold
    auto twoHanded = [&](const ScriptAction& a) {
        sync();
        const bool gesture = method == InteractionMethod::Gesture;
        auto both = [&](double dt, auto palmOf, double grip, bool travel = false) {
            for (std::size_t i = 0; i < tracks.size(); ++i)
                key(tracks[i], dt, palmOf(i, tracks[i].now.palm), grip, 0.0, travel);
        };
        auto travelPair = [&](auto palmOf, double grip, const std::optional<double>& given,
                              const std::string& held,
                              const std::optional<Eigen::AlignedBox3d>& carried) {
            std::vector<Track*> hands;
            std::vector<Pose> to;
            for (std::size_t i = 0; i < tracks.size(); ++i) {
                hands.push_back(&tracks[i]);
                to.push_back(palmOf(i, tracks[i].now.palm));
            }
            travelTogether(hands, to, grip, std::vector<double>(hands.size(), 0.0), given, held,
                           carried);
        };
        switch (a.kind) {
            case ScriptAction::Kind::Wait:
                both(
                    *a.seconds, [](std::size_t, const Pose& p) { return p; }, tracks[0].now.grip);
                break;
            case ScriptAction::Kind::Pose:
                fail(a, "pose: say which hand it is for (\"hand\": \"left\" or \"right\")");
                break;
            case ScriptAction::Kind::Reach: {
                for (const Track& h : tracks) {
                    if (!h.held.empty())
                        fail(a, "reach: a hand still holds " + h.held + "; release it first");
                }
                if (!pair.held.empty())
                    fail(a, "reach: the hands still hold " + pair.held + "; release it first");
                if (a.power)
                    fail(a,
                         "reach: a power grasp is one hand's; say which (\"hand\": \"left\" or "
                         "\"right\"); both hands together press the part between their palms");
                const Eigen::AlignedBox3d b = boundsOfPart(a);
                double y = b.center().y();
                if (a.depth) y = std::max(b.max().y() - *a.depth, b.min().y());
                // along x through the bounds' centre, or along the script's direction through
                // its point, to where the part's surface reaches along it (its support)
                const Vec3 across = a.palmsAcross.value_or(Vec3::UnitX());
                Vec3 centre(b.center().x(), y, b.center().z());
                std::array<double, 2> reach{};
                if (a.palmsAcross) {
                    const Pose& at = parts[a.part];
                    if (a.palmsAt) centre = at.position + at.rotation * *a.palmsAt;
                    const PartShape& shape = *partAsset(scene.part(a.part)->geometry)->collision;
                    const Vec3 local = at.rotation.conjugate() * across;
                    reach = {shape.support(-local) - across.dot(at.position),
                             shape.support(local) + across.dot(at.position)};
                }
                // the fingers level, across the direction, away from the user
                Vec3 fingers = Vec3::UnitY().cross(across);
                if (fingers.z() > 0.0) fingers = -fingers;
                std::array<Pose, 2> touching;
                for (std::size_t i = 0; i < 2; ++i) {
                    const Vec3 n = i == 0 ? Vec3(-across) : across;
                    Mat3 m;
                    m.col(1) = n;  // the back of the hand out, the palm on the part
                    m.col(2) = fingers.normalized();
                    m.col(0) = m.col(1).cross(m.col(2));
                    touching[i].rotation = Quat(m).normalized();
                    if (a.palmsAcross) {
                        // the surface's farthest reach along n, level with the centre
                        const double beyond = reach[i] - n.dot(centre);
                        touching[i].position = centre + n * (beyond + 0.5 * dims.palmThickness);
                    } else {
                        const double x = i == 0 ? b.min().x() : b.max().x();
                        touching[i].position =
                            Vec3(x, y, b.center().z()) + n * (0.5 * dims.palmThickness);
                    }
                    pair.normal[i] = n;
                }
                // (10 cm out: the thumbs, which stand out from the palms, clear the part)
                auto outside = [&](std::size_t i, const Pose&) {
                    Pose p = touching[i];
                    p.position += 0.1 * pair.normal[i];
                    return p;
                };
                auto over = [&](std::size_t i, const Pose& now) {
                    Pose p = outside(i, now);
                    p.position.y() += kHover;
                    return p;
                };
                travelPair(over, 0.1, a.seconds, "", std::nullopt);
                both(0.6, outside, 0.1);
                both(
                    0.6, [&](std::size_t i, const Pose&) { return touching[i]; }, 0.1);
                pair.reached = a.part;
                break;
            }
            case ScriptAction::Kind::Grasp: {
                if (pair.reached.empty()) fail(a, "grasp: reach a part with both hands first");
                auto squeezed = [&](std::size_t i, const Pose& now) {
                    Pose p = now;
                    p.position -= kPairSqueeze * pair.normal[i];
                    return p;
                };
                both(a.seconds.value_or(0.4), squeezed, gesture ? 1.0 : 0.1);
                for (Track& h : tracks) {
                    h.now.holding = true;
                    h.keys->back().holding = true;
                }
                both(
                    0.2, [](std::size_t, const Pose& p) { return p; }, gesture ? 1.0 : 0.1);
                for (std::size_t i = 0; i < 2; ++i)
                    pair.partInPalm[i] = compose(inverse(tracks[i].now.palm), parts[pair.reached]);
                pair.held = pair.reached;
                both(
                    0.8,
                    [](std::size_t, const Pose& p) {
                        Pose up = p;
                        up.position.y() += kHover;
                        return up;
                    },
                    gesture ? 1.0 : 0.1);
                break;
            }
            case ScriptAction::Kind::Carry: {
                if (pair.held.empty()) fail(a, "carry: grasp a part with both hands first");
                const Target& target = targetOf(a);
                const Vec3 approach = approachOf(target);
                auto place = [&](std::size_t i, const Pose&) {
                    Pose p = compose(target.pose, inverse(pair.partInPalm[i]));
                    p.position.y() += 0.002;
                    return p;
                };
                auto above = [&](std::size_t i, const Pose& now) {
                    Pose p = place(i, now);
                    p.position += kHover * approach;
                    return p;
                };
                const double grip = gesture ? 1.0 : 0.1;
                travelPair(above, grip, a.seconds, pair.held,
                           boundsAt(*scene.part(pair.held),
                                    compose(tracks[0].now.palm, pair.partInPalm[0])));
                both(0.3, above, grip);
                both(0.8, place, grip);
                parts[pair.held] = target.pose;
                break;
            }
            case ScriptAction::Kind::Turn: {
                if (pair.held.empty()) fail(a, "turn: grasp a part with both hands first");
                const Quat turn(Eigen::AngleAxisd(degToRad(a.degrees), a.turnAxis));
                const Vec3 centre = compose(tracks[0].now.palm, pair.partInPalm[0]).position;
                auto turned = [&](std::size_t, const Pose& now) {
                    Pose p;
                    p.rotation = (turn * now.rotation).normalized();
                    p.position = centre + turn * (now.position - centre);
                    return p;
                };
                both(a.seconds.value_or(std::max(0.5, std::abs(a.degrees) / 90.0)), turned,
                     gesture ? 1.0 : 0.1);
                parts[pair.held] = compose(tracks[0].now.palm, pair.partInPalm[0]);
                for (std::size_t i = 0; i < 2; ++i)
                    pair.normal[i] = turn * pair.normal[i];
                break;
            }
            case ScriptAction::Kind::Release: {
                if (pair.held.empty()) fail(a, "release: the hands hold nothing together");
                // the fingers straighten (a gesture binding lets go), then the palms part (the
                // assisted grasp lets go), clear of the part before they rise
                auto apart = [&](std::size_t i, const Pose& now) {
                    Pose p = now;
                    p.position += 0.1 * pair.normal[i];
                    return p;
                };
                both(
                    0.3, [](std::size_t, const Pose& p) { return p; }, 0.0);
                // let go here: a wand's trigger with the fingers, before the palms part (held
                // on while they part, the wand that holds the part dragged it 10 cm off its
                // seat: the controller binds a part to one wand)
                for (Track& h : tracks) {
                    h.now.holding = false;
                    h.keys->back().holding = false;
                }
                both(a.seconds.value_or(0.5), apart, 0.0);
                both(
                    0.6,
                    [](std::size_t, const Pose& p) {
                        Pose up = p;
                        up.position.y() += 0.12;
                        return up;
                    },
                    0.0);
                pair = Pair{};
                break;
            }
        }
        sync();
    };

    for (const ScriptAction& a : script.actions) {
        const bool both = script.twoHands && (!a.hand || *a.hand == ScriptHand::Both);
        if (!both) {
            const Side side =
                a.hand ? (*a.hand == ScriptHand::Left ? Side::Left : Side::Right) : script.side;
            Track* h = nullptr;
            for (Track& candidate : tracks)
                h = candidate.side == side ? &candidate : h;
            if (!h) fail(a, "the script moves one hand only; \"hand\": \"both\" moves two");
            single(*h, a);
            continue;
        }
        twoHanded(a);
    }
    sync();
    for (Track& h : tracks)
        key(h, 0.5, h.now.palm, h.now.grip, h.now.pinch);
    return out;
}

std::map<std::string, Pose> settledPoses(const SceneDescription& scene, double seconds) {
    SceneInstance instance(scene);
    Simulation& sim = instance.simulation();
    // the frames a trial's first second would be, with no hand in them
    for (long i = 0; static_cast<double>(i) / 90.0 < seconds; ++i) {
        HandFrame f;
        f.timestamp = static_cast<double>(i) / 90.0;
        sim.push(f);
    }
    std::map<std::string, Pose> out;
    for (const auto& [id, simId] : instance.movableParts())
        out[id] = sim.physics().pose(simId);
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

CompiledScript syntheticTrainee(const CompiledScript& reference, unsigned seed, unsigned move) {
    CompiledScript out = reference;
    out.seed = seed;
    out.tremorScale = 1.0;
    std::mt19937 rng(seed * 2654435761u + 12345u);
    std::normal_distribution<double> normal(0.0, 1.0);
    // a personal pace: log-normal around 1, mostly within 0.75 .. 1.35
    const double pace = std::clamp(std::exp(0.15 * normal(rng)), 0.7, 1.5);
    if (move != 0) {
        // one move of a closed-loop trainee: the same pace, its own wandering and tremor
        rng.seed(seed * 2654435761u + move * 40503u + 977u);
        out.seed = seed ^ (move * 2246822519u);
    }
    if (out.secondHand) {
        // two hands move together: one pace for both, the same instants, no wandering of one
        // hand alone (a part held between them would be pulled apart)
        for (MotionKey& k : out.keys)
            k.time *= pace;
        for (MotionKey& k : out.secondHand->keys)
            k.time *= pace;
        return out;
    }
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

}  // namespace handson
