#include <handson/core/AssistedGrasp.h>
#include <handson/core/ContactWrench.h>
#include <handson/core/HandModel.h>
#include <handson/core/Hold.h>
#include <handson/core/PartModel.h>
#include <handson/core/StepContext.h>
#include <handson/core/SurfaceIndex.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace handson {

namespace {

// Whether two digits (a finger, or the palm) of the hands `holders` touch the part from
// opposite sides: their mean contact points on opposite sides of its centre `centre`, or their
// mean contact normals more than 90 degrees apart (pads wrapped round a part smaller than
// they are). The part is then still enclosed; a flat hand on one face, one finger, or one
// palm, encloses nothing.
bool enclosed(const PartState& part, const std::array<bool, 2>& holders, const Vec3& centre) {
    constexpr std::size_t kDigits = 2 * (kFingerCount + 1);
    std::array<Vec3, kDigits> sides, normals;
    std::size_t count = 0;
    for (std::size_t s = 0; s < 2; ++s) {
        if (!holders[s]) continue;
        // the touching particles, and (held) those within keepGap of the part
        std::array<BoneContactTotal, kFingerCount + 1> digit = digitTotals(part.contacts.bones[s]);
        const std::array<BoneContactTotal, kFingerCount + 1> near =
            digitTotals(part.contacts.near[s]);
        for (std::size_t k = 0; k < digit.size(); ++k) {
            digit[k].point += near[k].point;
            digit[k].normal += near[k].normal;
            digit[k].weight += near[k].weight;
        }
        for (const BoneContactTotal& d : digit) {
            if (d.weight <= 0.0) continue;
            sides[count] = d.point / d.weight - centre;
            normals[count] = d.normal;
            ++count;
        }
    }
    for (std::size_t a = 0; a < count; ++a) {
        for (std::size_t b = a + 1; b < count; ++b) {
            if (sides[a].dot(sides[b]) < 0.0 || normals[a].dot(normals[b]) < 0.0) return true;
        }
    }
    return false;
}

// One bone's touch for a hook: its mean contact point and (not normalised) normal; a zero
// normal: it does not touch
struct BoneTouch {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::Zero();
};
using HandTouch = std::array<BoneTouch, kBoneCount>;

// Whether the fingers of hand `side`, touching as `touch`, hook the part
// (HandSettings::hookAngleDeg): two or more of them under it, one beyond its centre from the
// palm facing away from the palm, and the hand curled.
bool hooksBy(const StepContext& ctx, const HandTouch& touch, Side side, const Vec3& centre) {
    const HandSettings& settings = ctx.settings;
    const HandState& hand = ctx.hands.hand(side);
    if (!hand.active || hand.tracked.grabStrength < settings.hookGrab) return false;
    const Vec3 g = ctx.physics.gravity();
    if (g.squaredNorm() <= 0.0) return false;
    const Vec3 down = g.normalized();
    Vec3 away = centre - hand.pose.bones[kPalmBone].position;  // from the palm, horizontal
    away -= away.dot(down) * down;
    if (away.norm() < 1e-6) return false;
    away.normalize();
    const double cosUnder = std::cos(degToRad(settings.hookAngleDeg));
    std::array<bool, kFingerCount> under{};
    bool beyond = false;
    for (int b = 0; b < kBoneCount; ++b) {
        const int finger = boneFinger(b);
        if (finger < 1) continue;  // the palm and the thumb hold no hook
        const BoneTouch& c = touch[static_cast<std::size_t>(b)];
        if (c.normal.norm() < 1e-12) continue;
        const Vec3 n = c.normal.normalized();
        if (n.dot(down) >= cosUnder) under[static_cast<std::size_t>(finger)] = true;
        if (n.dot(away) >= 0.5 && (c.point - centre).dot(away) > 0.0) beyond = true;
    }
    return beyond && std::count(under.begin(), under.end(), true) >= 2;
}

// hooksBy() on the contacts of hand `side`'s skin and bones with the part
bool hooks(const StepContext& ctx, const PartState& part, Side side, const Vec3& centre) {
    HandTouch touch{};
    for (int b = 0; b < kBoneCount; ++b) {
        const BoneContactTotal& c =
            part.contacts.bones[sideIndex(side)][static_cast<std::size_t>(b)];
        if (c.weight <= 0.0) continue;
        touch[static_cast<std::size_t>(b)] = {c.point / c.weight, c.normal};
    }
    return hooksBy(ctx, touch, side, centre);
}

double palmDistance(const StepContext& ctx) {
    return (ctx.hands.hand(Side::Left).pose.bones[kPalmBone].position -
            ctx.hands.hand(Side::Right).pose.bones[kPalmBone].position)
        .norm();
}

// Whether a hand touching the part moves faster than blockGraspSpeed (no grasp may begin then:
// the ablation after Masurovsky et al. 2020).
bool movingTooFast(const StepContext& ctx, const PartState& part) {
    const double limit = ctx.settings.blockGraspSpeed;
    if (!std::isfinite(limit)) return false;
    for (Side s : kSides) {
        if (part.contacts.bySide[static_cast<std::size_t>(sideIndex(s))] > 0 &&
            ctx.effectors.speed(s) > limit)
            return true;
    }
    return false;
}

// Whether the grip of `hands` is clearly too weak for the part: the friction it gives below
// weakGripShare of the weight, or (one hand) the moment its pads press back with below
// weakGripShare of the weight's moment about where it holds. A pinch presses back on a part's
// tipping over a pad's width (graspPatchRadius) on either side of the grip, with the grip
// force; the weight tips it over the horizontal distance from the hand's contacts (their
// depth-weighted centre) to the centre of mass: a heavy plate pinched at its rim twists out.
bool gripTooWeak(const StepContext& ctx, const PartModel& model, const PartState& part,
                 const std::array<bool, 2>& hands) {
    const HandSettings& settings = ctx.settings;
    const double weight = part.status.weight;
    if (gripFriction(settings, part, hands) < settings.weakGripShare * weight) return true;
    if (hands[0] == hands[1]) return false;  // two hands: the weight lies between them
    const std::size_t side = hands[0] ? 0 : 1;
    Vec3 point = Vec3::Zero();
    double depth = 0.0;
    for (const BoneContactTotal& c : part.contacts.bones[side]) {
        point += c.point;
        depth += c.weight;
    }
    if (depth <= 0.0) return false;
    point /= depth;
    const Vec3 g = ctx.physics.gravity();
    if (g.squaredNorm() <= 0.0) return false;
    Vec3 lever = ctx.physics.pose(model.id).position - point;
    lever -= lever.dot(g) / g.squaredNorm() * g;
    const double moment = weight * lever.norm();
    return part.contacts.grip[side] * settings.graspPatchRadius < settings.weakGripShare * moment;
}

// A part that is not held: Free until touched; Released for touchReleaseSeconds, then
// Touched or Free.
void touchOrFree(PartStatus& st, GraspTiming& t, bool contact, double time,
                 const HandSettings& settings) {
    if (st.state == GraspState::Free) {
        if (!contact) return;
        st.state = GraspState::Touched;
        t.stateSince = time;
    } else if (time - t.stateSince >= settings.touchReleaseSeconds) {
        st.state = contact ? GraspState::Touched : GraspState::Free;
        t.stateSince = time;
    }
}

// A touched part no hand has touched for touchReleaseSeconds is Free again.
void untouchedToFree(PartStatus& st, GraspTiming& t, bool contact, double time,
                     const HandSettings& settings) {
    if (contact || time - t.lastContact <= settings.touchReleaseSeconds) return;
    st.state = GraspState::Free;
    t.stateSince = time;
}

// A held part binds rigidly while its holders move faster than gamma (bindSpeed) and is
// grasped again below unbindSpeed.
void bindBySpeed(PartStatus& st, HoldOffsets& hold, double speed, const HandSettings& settings) {
    if (st.state == GraspState::Grasped && speed > settings.bindSpeed) {
        st.state = GraspState::Bound;
    } else if (st.state == GraspState::Bound && speed < settings.unbindSpeed) {
        st.state = GraspState::Grasped;
        hold.unbound = true;
    }
}

// Where a pad's contacts (`sum`) lie within HandSettings::padWrap of an edge of the part, the
// normal of the face across it: of the surface samples that near their mean point, the one
// turned farthest from the pad's mean normal, if by more than 45 degrees and no more than 95
// (a pad wraps round one edge, onto a face that still faces it, not under a thin part to its
// far side) (world); else zero
Vec3 edgeNormal(const StepContext& ctx, const PartModel& model, const BoneContactSum& sum) {
    const double wrap = ctx.settings.padWrap;
    if (!(wrap > 0.0) || !model.surface) return Vec3::Zero();
    const Transform toWorld = ctx.physics.pose(model.id).toTransform();
    const Mat3 rotation = toWorld.linear();
    const Vec3 local = toWorld.inverse() * sum.point;
    const Vec3 normal = rotation.transpose() * sum.normal;
    const SurfaceSamples& samples = model.surface->samples();
    thread_local std::vector<int> near;
    near.clear();
    // (the spacing added: a face's nearest sample may lie that far from its nearest point)
    model.surface->allWithin(local, wrap + samples.spacing, near);
    const double most = std::cos(degToRad(95.0));
    double least = std::cos(degToRad(45.0));
    Vec3 across = Vec3::Zero();
    for (int q : near) {
        const Vec3& n = samples.normals[static_cast<std::size_t>(q)];
        const double c = n.dot(normal);
        if (c < least && c >= most) {
            least = c;
            across = n;
        }
    }
    return across.squaredNorm() > 0.0 ? Vec3(rotation * across) : Vec3::Zero();
}

// --- GraspRule::TrackedContacts: the tracked hand's bones against the part ---

// Each bone of a hand against a part, from where the tracker puts it (not where the skin
// stopped): its gap (m, from the bone's surface to the part's; negative inside), and the nearest
// surface point and normal there (world). Bones farther than the reach have kNoGap.
struct BoneReach {
    double gap = kNoGap;
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::Zero();
};
using HandReach = std::array<BoneReach, kBoneCount>;

// `at`: where the part is taken to be (where it lies, or for a holder where its hand holds it)
HandReach trackedReach(const StepContext& ctx, const PartModel& model, Side side, double reach,
                       const Pose& at) {
    HandReach out{};
    const HandState& hand = ctx.hands.hand(side);
    if (!hand.active || !hand.model) return out;
    const Transform toWorld = at.toTransform();
    const Transform toLocal = toWorld.inverse();
    const Mat3 rotation = toWorld.linear();
    const SurfaceSamples& samples = model.surface->samples();
    // a hand whose palm is far from the part reaches none of it
    const Vec3 palmLocal = toLocal * hand.pose.bones[kPalmBone].position;
    if (model.localBounds.exteriorDistance(palmLocal) > 0.25) return out;
    const auto consider = [&](int bone, const Vec3& world, double radius) {
        const Vec3 local = toLocal * world;
        if (model.localBounds.exteriorDistance(local) > radius + reach) return;
        const double d = model.shape->signedDistanceBelow(local, radius + reach);
        const double gap = d - radius;
        if (gap > reach || gap >= out[static_cast<std::size_t>(bone)].gap) return;
        const std::optional<int> q =
            model.surface->nearestWithin(local, std::abs(d) + 2.0 * samples.spacing);
        if (!q) return;
        BoneReach& r = out[static_cast<std::size_t>(bone)];
        r.gap = gap;
        r.point = toWorld * samples.points[static_cast<std::size_t>(*q)];
        r.normal = rotation * samples.normals[static_cast<std::size_t>(*q)];
    };
    const HandModel& hm = *hand.model;
    for (int b = 0; b < kBoneCount; ++b) {
        const Pose& pose = hand.pose.bones[b];
        if (b == kPalmBone) {
            // the palm's skin: its centre and three points toward its sides and the fingers
            const double half = hm.boneShapes[kPalmBone].radius;
            for (const Vec3& on : {Vec3(0, -half, 0), Vec3(0.018, -half, 0), Vec3(-0.018, -half, 0),
                                   Vec3(0, -half, 0.025)})
                consider(b, pose.position + pose.rotation * on, 0.0);
            continue;
        }
        if (!isCapsuleBone(b)) continue;
        const BoneShape& shape = hm.boneShapes[b];
        const Vec3 axis = shape.length * (pose.rotation * Vec3::UnitZ());
        for (double t : {0.0, 0.5, 1.0})
            consider(b, pose.position + t * axis, shape.radius);
    }
    return out;
}

// the bones of `reach` within `gap`, bit b for bone b
unsigned bonesWithin(const HandReach& reach, double gap) {
    unsigned bones = 0;
    for (int b = 0; b < kBoneCount; ++b) {
        if (reach[static_cast<std::size_t>(b)].gap <= gap) bones |= 1u << b;
    }
    return bones;
}

// m: the gap of a hand's second-closest digit (the palm and the five fingers, each its closest
// bone): a grasp needs two
double secondDigitGap(const HandReach& reach) {
    std::array<double, kFingerCount + 1> digit;
    digit.fill(kNoGap);
    for (int b = 0; b < kBoneCount; ++b) {
        auto& d = digit[static_cast<std::size_t>(boneFinger(b) + 1)];
        d = std::min(d, reach[static_cast<std::size_t>(b)].gap);
    }
    std::sort(digit.begin(), digit.end());
    return digit[1];
}

// N: the most the digits of `reach` within `gap` squeeze with (HandSettings capacities)
double gripCapacity(const HandSettings& settings, const HandReach& reach, double gap) {
    std::array<bool, kFingerCount + 1> on{};
    for (int b = 0; b < kBoneCount; ++b) {
        if (reach[static_cast<std::size_t>(b)].gap <= gap)
            on[static_cast<std::size_t>(boneFinger(b) + 1)] = true;
    }
    const long fingers = std::count(on.begin() + 1, on.end(), true);
    if (on[0] && fingers >= 2) return settings.powerCapacity;
    const long digits = fingers + (on[0] ? 1 : 0);
    if (digits >= 3) return settings.palmarCapacity;
    if (digits == 2) return settings.pinchCapacity;
    return 0.0;
}

// The tracked bones within `gap` as eq. 3's bone sums, and each hand's four fingers as one
// group (a power grasp), appended to `sums` from `count`.
void trackedSums(const HandReach& reach, int side, double gap, BoneContactSum* sums, int& count) {
    Vec3 groupPoint = Vec3::Zero(), groupNormal = Vec3::Zero();
    int groupBones = 0;
    for (int b = 0; b < kBoneCount; ++b) {
        const BoneReach& r = reach[static_cast<std::size_t>(b)];
        if (r.gap > gap) continue;
        sums[count++] = {side, boneFinger(b), r.point, r.normal};
        if (boneFinger(b) >= 1) {
            groupPoint += r.point;
            groupNormal += r.normal;
            ++groupBones;
        }
    }
    if (groupBones > 1 && groupNormal.norm() > 1e-9)
        sums[count++] = {side, kFingerGroup, groupPoint / groupBones, groupNormal.normalized()};
}

// Whether two digits of hand reach `reach` within `gap` lie on opposite sides of `centre`
// (or face each other): the part is still enclosed
bool trackedEnclosed(const HandReach& reach, double gap, const Vec3& centre) {
    std::array<Vec3, kFingerCount + 1> side, normal;
    std::array<double, kFingerCount + 1> weight{};
    for (auto& v : side)
        v.setZero();
    for (auto& v : normal)
        v.setZero();
    for (int b = 0; b < kBoneCount; ++b) {
        const BoneReach& r = reach[static_cast<std::size_t>(b)];
        if (r.gap > gap) continue;
        const auto d = static_cast<std::size_t>(boneFinger(b) + 1);
        side[d] += r.point - centre;
        normal[d] += r.normal;
        weight[d] += 1.0;
    }
    for (std::size_t a = 0; a < side.size(); ++a) {
        for (std::size_t b = a + 1; b < side.size(); ++b) {
            if (weight[a] <= 0.0 || weight[b] <= 0.0) continue;
            if (side[a].dot(side[b]) < 0.0 || normal[a].dot(normal[b]) < 0.0) return true;
        }
    }
    return false;
}

// The tracked bones within `gap` of hand `side` as pads on the part, appended from `count`
void trackedPads(const HandReach& reach, int side, double gap, PadContact* pads, int& count) {
    for (const BoneReach& r : reach) {
        if (r.gap <= gap) pads[count++] = {r.point, r.normal, side};
    }
}

// Whether the tracked bones within reach carry the part by the force balance (ContactWrench.h)
// under `load` (N, what they must give it), with a grip the hands can give: the least pressing
// force that balances it, shared by two sides and with the people's safety margin, against the
// capacity of the hands that press. `needed` and `capacity` are set (N), `hands` to the hands
// that press.
bool balanceCarries(const StepContext& ctx, const PartModel& model,
                    const std::array<HandReach, 2>& reach, const std::array<double, 2>& gap,
                    const Vec3& load, double* needed, double* capacity,
                    std::array<bool, 2>* hands) {
    std::array<PadContact, 2 * kBoneCount> pads{};
    int count = 0;
    for (int s = 0; s < 2; ++s)
        trackedPads(reach[static_cast<std::size_t>(s)], s, gap[static_cast<std::size_t>(s)],
                    pads.data(), count);
    // (a fixture has no weight; two pads are eq. 3's pair, judged there)
    if (count < 3 || load.squaredNorm() <= 0.0) return false;
    const HandSettings& settings = ctx.settings;
    const CarryResult c = carryForces(pads.data(), count, ctx.physics.centreOfMass(model.id), load,
                                      settings.skinFriction, settings.graspPatchRadius);
    if (!c.carries) return false;
    double can = 0.0;
    for (std::size_t s = 0; s < 2; ++s) {
        if (c.hands[s]) can += gripCapacity(settings, reach[s], gap[s]);
    }
    *needed = settings.gripSafety * 0.5 * c.normalSum;
    *capacity = can;
    *hands = c.hands;
    return *needed <= can;
}

// N: the grip that carries the part by friction between opposing digits (two faces), with the
// people's safety margin, against its weight and the holders' acceleration `acceleration`
double gripNeeded(const HandSettings& settings, double mass, const Vec3& gravity,
                  const Vec3& acceleration) {
    return settings.gripSafety * mass * (acceleration - gravity).norm() /
           (2.0 * settings.skinFriction);
}

// Whether the hands' tracked grip can carry the part: the friction of what they can squeeze
// with against what it needs, and (one hand) the moment the squeezed pads press back with over
// a pad's width against the weight's moment about where the hand holds it (a heavy disc
// pinched at its rim twists out)
bool trackedTooWeak(const StepContext& ctx, const PartModel& model, const PartState& part,
                    const std::array<HandReach, 2>& reach, const std::array<double, 2>& gap,
                    const std::array<bool, 2>& hands, const Vec3& acceleration, double* needed,
                    double* capacity) {
    const HandSettings& settings = ctx.settings;
    double can = 0.0;
    for (std::size_t s = 0; s < 2; ++s) {
        if (hands[s]) can += gripCapacity(settings, reach[s], gap[s]);
    }
    const double need =
        gripNeeded(settings, ctx.physics.mass(model.id), ctx.physics.gravity(), acceleration);
    *needed = need;
    *capacity = can;
    if (can < need) return true;
    if (hands[0] == hands[1]) return false;  // two hands: the weight lies between them
    const std::size_t s = hands[0] ? 0 : 1;
    Vec3 point = Vec3::Zero();
    int n = 0;
    for (const BoneReach& r : reach[s]) {
        if (r.gap > gap[s]) continue;
        point += r.point;
        ++n;
    }
    if (n == 0) return true;
    point /= n;
    const Vec3 g = ctx.physics.gravity();
    if (g.squaredNorm() <= 0.0) return false;
    Vec3 lever = ctx.physics.centreOfMass(model.id) - point;
    lever -= lever.dot(g) / g.squaredNorm() * g;
    return can * settings.graspPatchRadius <
           settings.weakGripShare * part.status.weight * lever.norm();
}

}  // namespace

PinchOnPart pinchOnPart(const StepContext& ctx, const PartModel& model, Side side) {
    PinchOnPart on;
    const HandState& hand = ctx.hands.hand(side);
    if (!hand.active) return on;
    const Transform toPart = ctx.physics.pose(model.id).toTransform().inverse();
    const auto inside = [&](const Vec3& p) {
        return model.shape->signedDistanceBelow(p, 0.0) < 0.0;
    };
    const Vec3 thumb = toPart * hand.tracked.joint(0, kTip);
    on.through = inside(thumb);
    for (int finger = 1; finger <= 2; ++finger) {
        const Vec3 tip = toPart * hand.tracked.joint(finger, kTip);
        on.through = on.through || inside(tip);
        for (int k = 1; k < 10 && !on.across; ++k)
            on.across = inside(thumb + (tip - thumb) * (0.1 * k));
    }
    on.across = on.across || on.through;
    return on;
}

std::array<BoneContactTotal, kFingerCount + 1> digitTotals(
    const std::array<BoneContactTotal, kBoneCount>& bones) {
    std::array<BoneContactTotal, kFingerCount + 1> digit{};
    for (int b = 0; b < kBoneCount; ++b) {
        const BoneContactTotal& c = bones[static_cast<std::size_t>(b)];
        BoneContactTotal& d = digit[static_cast<std::size_t>(boneFinger(b) + 1)];
        d.point += c.point;
        d.normal += c.normal;
        d.weight += c.weight;
    }
    return digit;
}

double gripForce(const PartState& part, const std::array<bool, 2>& hands) {
    double grip = 0.0;
    for (std::size_t i = 0; i < 2; ++i) {
        if (hands[i]) grip += part.contacts.grip[i];
    }
    return grip;
}

double gripFriction(const HandSettings& settings, const PartState& part,
                    const std::array<bool, 2>& hands) {
    return settings.skinFriction * gripForce(part, hands);
}

void AssistedGrasp::update(StepContext& ctx, double time) {
    const bool tracked = graspTest_ && ctx.settings.graspRule == GraspRule::TrackedContacts;
    for (std::size_t i = 0; i < ctx.parts.size(); ++i) {
        if (tracked) {
            updateTracked(ctx, ctx.models[i], ctx.parts[i], time);
        } else {
            updatePart(ctx, ctx.models[i], ctx.parts[i], time);
        }
    }
}

void AssistedGrasp::updatePart(StepContext& ctx, const PartModel& model, PartState& part,
                               double time) const {
    const HandSettings& settings = ctx.settings;
    PartStatus& st = part.status;
    GraspTiming& t = part.timing;
    const bool contact = st.contacts > 0;
    if (contact) t.lastContact = time;
    st.weight = ctx.physics.mass(model.id) * ctx.physics.gravity().norm();
    st.gripForce = gripForce(part, {true, true});

    // eq. 3 on contacts summed per bone: two bones of different fingers (or a finger and the
    // palm, or two hands) whose normals oppose along the line between them
    t.opposing = false;
    t.opposingHands = {};
    st.opposition.reset();
    if (graspTest_ && contact) {
        // per bone, and each hand's four fingers as one group (a power grasp)
        std::array<BoneContactSum, 2 * (kBoneCount + 1)> sums{};
        int count = 0;
        for (int s = 0; s < 2; ++s) {
            BoneContactTotal group;
            int groupBones = 0;
            for (int b = 0; b < kBoneCount; ++b) {
                const BoneContactTotal& c = part.contacts.bones[s][b];
                if (c.weight <= 0.0) continue;
                sums[count++] = {s, boneFinger(b), c.point / c.weight, c.normal.normalized()};
                if (boneFinger(b) >= 1) {
                    group.point += c.point;
                    group.normal += c.normal;
                    group.weight += c.weight;
                    ++groupBones;
                }
            }
            // one bone alone is already there; normals that cancel give no direction
            if (groupBones > 1 && group.normal.norm() > 1e-9)
                sums[count++] = {s, kFingerGroup, group.point / group.weight,
                                 group.normal.normalized()};
        }
        for (int k = 0; k < count; ++k)
            sums[static_cast<std::size_t>(k)].edgeNormal =
                edgeNormal(ctx, model, sums[static_cast<std::size_t>(k)]);
        // hysteresis: a held part keeps its grasp over a wider cone than it takes to grasp it
        const double cosPhi =
            std::cos(degToRad(isHeld(st.state) ? settings.keepAngleDeg : settings.graspAngleDeg));
        const GraspTestResult test =
            graspTest(sums.data(), count, cosPhi, settings.graspPatchRadius);
        t.opposing = test.opposing;
        t.opposingHands = test.hands;
        st.opposition = test.best;
    }
    // the hands whose fingers hook it
    std::array<bool, 2> hooking{};
    if (graspTest_ && contact) {
        const Vec3 centre = ctx.physics.centreOfMass(model.id);
        for (Side s : kSides)
            hooking[static_cast<std::size_t>(sideIndex(s))] = hooks(ctx, part, s, centre);
    }
    const bool hooked = hooking[0] || hooking[1];

    switch (st.state) {
        case GraspState::Free:
        case GraspState::Released:
            touchOrFree(st, t, contact, time, settings);
            break;
        case GraspState::Touched: {
            // a hand that let go by opening fully takes it again only once it has closed from
            // that grip, or its skin has left the part
            bool reopened = false;
            for (Side s : kSides) {
                const auto i = static_cast<std::size_t>(sideIndex(s));
                std::optional<Grip>& open = t.openedFully[i];
                if (!open) continue;
                const Grip now = ctx.effectors.grip(s);
                if (part.contacts.bySide[i] == 0 || now.activation != open->activation ||
                    now.aperture < open->aperture - settings.fullOpenMargin) {
                    open.reset();
                } else if (t.opposingHands[i]) {
                    reopened = true;
                }
            }
            // a fixture, or a part locked into its target, is touched but never held
            // a grasp begins where eq. 3 finds opposition and the opposing hands squeeze hard
            // enough for the part's weight and its moment (weakGripShare of them at least)
            // or the fingers hook it (its weight rests on them: no friction is asked of them)
            if (((t.opposing && !reopened && !gripTooWeak(ctx, model, part, t.opposingHands)) ||
                 hooked) &&
                holdable(ctx, model) && !movingTooFast(ctx, part)) {
                if (!t.oppositionSince) t.oppositionSince = time;
                if (time - *t.oppositionSince >= settings.graspOnSeconds - 1e-12) {
                    std::array<bool, 2> holders = hooking;
                    if (t.opposing && !reopened && !gripTooWeak(ctx, model, part, t.opposingHands))
                        holders = t.opposingHands;
                    beginGrasp(ctx, model, part, holders);
                    t.lastHolderContact = {time, time};
                    t.weakSince.reset();
                    t.lastOpposition = time;
                }
            } else {
                t.oppositionSince.reset();
            }
            untouchedToFree(st, t, contact, time, settings);
            break;
        }
        case GraspState::Grasped:
        case GraspState::Bound: {
            // who held it as this substep began: a hand that opens lets go of the part with its
            // motion (the release velocity), though it is no holder by the time the hold ends
            const std::array<bool, 2> holders = st.heldBy;
            if (!holdable(ctx, model)) {
                // it became static while held
                endHold(ctx, model, part, time, holders, ReleaseReason::Fixed);
                break;
            }
            if (t.opposing) {
                t.lastOpposition = time;
                // a second hand that now opposes too holds the part as well
                for (Side s : kSides) {
                    const int i = sideIndex(s);
                    if (t.opposingHands[i] && !st.heldBy[i]) {
                        addHolder(ctx, model, part, s);
                        t.lastHolderContact[static_cast<std::size_t>(i)] = time;
                    }
                }
            }
            // two hands holding it together let go when they part (their palms further apart
            // than when both took it, by the aperture that opens a pinch)
            if (st.heldBy[0] && st.heldBy[1]) {
                const double apart = palmDistance(ctx);
                if (!part.hold.palmsApartAtGrasp) part.hold.palmsApartAtGrasp = apart;
                if (apart > *part.hold.palmsApartAtGrasp + settings.openAperture) st.heldBy = {};
            } else {
                part.hold.palmsApartAtGrasp.reset();
            }
            ReleaseReason letGo =
                st.heldBy[0] || st.heldBy[1] ? ReleaseReason::None : ReleaseReason::PalmsParted;
            double speed = 0.0;
            for (Side s : kSides) {
                const int i = sideIndex(s);
                if (!st.heldBy[i]) continue;
                if (!ctx.hands.hand(s).active) {
                    st.heldBy[i] = false;  // that hand is gone (beyond the tracking hold)
                    letGo = ReleaseReason::HandGone;
                    continue;
                }
                // that hand opened: its pinch parted, or its grab eased, from the firmest it
                // held the part with (a pinch that took hold while still closing lets go when it
                // opens from where it closed to, not from where it first touched)
                // (or it opened as wide as the hand opens: a pinch across a part nearly that
                // wide has less than openAperture left)
                Grip& firmest = part.hold.gripAtGrasp[i];
                if (ctx.effectors.opened(s, firmest)) {
                    st.heldBy[i] = false;
                    letGo = ReleaseReason::Opened;
                    continue;
                }
                if (ctx.effectors.openedFully(s, firmest)) {
                    st.heldBy[i] = false;
                    letGo = ReleaseReason::Opened;
                    t.openedFully[static_cast<std::size_t>(i)] = ctx.effectors.grip(s);
                    continue;
                }
                const Grip now = ctx.effectors.grip(s);
                firmest.aperture = std::min(firmest.aperture, now.aperture);
                firmest.grab = std::max(firmest.grab, now.grab);
                firmest.trigger = std::max(firmest.trigger, now.trigger);
                // a hand whose skin has left the part lets go of it (opposition need not last:
                // a held part turns and shifts in the fingers)
                if (part.contacts.bySide[i] > 0 || st.state == GraspState::Bound)
                    t.lastHolderContact[i] = time;
                if (time - t.lastHolderContact[i] > settings.releaseAfterSeconds) {
                    st.heldBy[i] = false;
                    letGo = ReleaseReason::SkinLeft;
                    continue;
                }
                speed = std::max(speed, ctx.effectors.speed(s));
            }
            if (!st.heldBy[0] && !st.heldBy[1]) {
                endHold(ctx, model, part, time, holders, letGo);
                break;
            }
            // still enclosed by its holders (two digits on opposite sides of it): eq. 3's
            // opposition flickers as a held part shifts in the fingers, so it is not asked for
            // again; a flat hand on one face, or one finger, left on a part holds nothing
            // (bound above gamma, the skin lags the fast hand and its contacts come and go: the
            // binding lasts until the hand opens or slows down)
            const bool bound = st.state == GraspState::Bound;
            // (or a holder's fingers still hook it)
            const bool holderHooks = (st.heldBy[0] && hooking[0]) || (st.heldBy[1] && hooking[1]);
            // (or a holder's pinch closes on it or through it)
            bool pinching = false;
            for (Side s : kSides) {
                const auto i = static_cast<std::size_t>(sideIndex(s));
                part.hold.squeezedNow[i] = false;
                if (!st.heldBy[i]) continue;
                const PinchOnPart on = pinchOnPart(ctx, model, s);
                pinching = pinching || on.across;
                part.hold.squeezedNow[i] = on.through;
                part.hold.squeezed[i] = part.hold.squeezed[i] || on.through;
            }
            if (bound || holderHooks || pinching ||
                enclosed(part, st.heldBy, ctx.physics.bounds(model.id).center()))
                t.lastOpposition = time;
            if (time - t.lastOpposition > settings.releaseAfterSeconds) {
                endHold(ctx, model, part, time, holders, ReleaseReason::NotEnclosed);
                break;
            }
            // the grip clearly too weak for the part's weight, for a while: it slides or
            // twists out
            st.gripForce = gripForce(part, st.heldBy);
            if (!holderHooks && gripTooWeak(ctx, model, part, st.heldBy)) {
                if (!t.weakSince) t.weakSince = time;
                if (time - *t.weakSince > settings.releaseAfterSeconds) {
                    endHold(ctx, model, part, time, holders, ReleaseReason::TooWeak);
                    break;
                }
            } else {
                t.weakSince.reset();
            }
            bindBySpeed(st, part.hold, speed, settings);
            break;
        }
    }
}

void AssistedGrasp::updateTracked(StepContext& ctx, const PartModel& model, PartState& part,
                                  double time) const {
    const HandSettings& settings = ctx.settings;
    PartStatus& st = part.status;
    GraspTiming& t = part.timing;
    const bool held = isHeld(st.state);
    st.weight = ctx.physics.mass(model.id) * ctx.physics.gravity().norm();

    // how far each hand's tracked digits are from the part; a holder keeps the part within
    // openMargin of the closest it has held it with (and always within trackingGap)
    const double reachOut = settings.trackingGap + 2.0 * settings.openMargin;
    std::array<HandReach, 2> reach{};
    std::array<double, 2> gap{settings.trackingGap, settings.trackingGap};
    bool near = false;
    for (Side s : kSides) {
        const auto i = static_cast<std::size_t>(sideIndex(s));
        // a holder is judged against where it holds the part (its grasp offset), not where the
        // part lags: a hand back from a tracking dropout, a jump ahead of it, has not opened
        const Pose at = held && st.heldBy[i]
                            ? compose(holdAnchor(ctx, part, s), part.hold.offset[i])
                            : ctx.physics.pose(model.id);
        reach[i] = trackedReach(ctx, model, s, reachOut, at);
        if (held && st.heldBy[i] && part.hold.closestGap[i] < kNoGap)
            gap[i] = std::max(gap[i], part.hold.closestGap[i] + settings.openMargin);
        for (const BoneReach& r : reach[i])
            near = near || r.gap <= settings.trackingGap;
    }
    const bool contact = st.contacts > 0 || near;
    if (contact) t.lastContact = time;
    for (std::size_t i = 0; i < 2; ++i)
        t.enclosing[i] = secondDigitGap(reach[i]) <= settings.trackingGap;

    // eq. 3 on the tracked bones within reach
    t.opposing = false;
    t.opposingHands = {};
    st.opposition.reset();
    if (near || held) {
        std::array<BoneContactSum, 2 * (kBoneCount + 1)> sums{};
        int count = 0;
        for (int s = 0; s < 2; ++s)
            trackedSums(reach[static_cast<std::size_t>(s)], s, gap[static_cast<std::size_t>(s)],
                        sums.data(), count);
        const double cosPhi =
            std::cos(degToRad(held ? settings.keepAngleDeg : settings.graspAngleDeg));
        const GraspTestResult test =
            graspTest(sums.data(), count, cosPhi, settings.graspPatchRadius);
        t.opposing = test.opposing;
        t.opposingHands = test.hands;
        st.opposition = test.best;
    }
    // a hook, from where the tracker puts the fingers (the skin and the bones that touch stop
    // at a held part's surface: FingerStop.h)
    std::array<bool, 2> hooking{};
    if (near || held) {
        const Vec3 centre = ctx.physics.centreOfMass(model.id);
        for (Side s : kSides) {
            const auto i = static_cast<std::size_t>(sideIndex(s));
            HandTouch touch{};
            for (std::size_t b = 0; b < touch.size(); ++b) {
                if (reach[i][b].gap <= gap[i]) touch[b] = {reach[i][b].point, reach[i][b].normal};
            }
            hooking[i] = hooksBy(ctx, touch, s, centre);
        }
    }
    const bool hooked = hooking[0] || hooking[1];
    double needed = 0.0, capacity = 0.0;

    switch (st.state) {
        case GraspState::Free:
        case GraspState::Released:
            touchOrFree(st, t, contact, time, settings);
            break;
        case GraspState::Touched: {
            // opposing tracked digits that can carry it (at rest: its weight), or a hook
            bool carries =
                t.opposing && !trackedTooWeak(ctx, model, part, reach, gap, t.opposingHands,
                                              Vec3::Zero(), &needed, &capacity);
            std::array<bool, 2> carriers = t.opposingHands;
            // no pair opposes, but all of them together balance its weight
            if (!carries && near && settings.forceBalance) {
                const Vec3 weight = -ctx.physics.mass(model.id) * ctx.physics.gravity();
                // (a pad presses where its tracked bone touches the part or is inside it: the
                // tracking gap's bones a few millimetres off a part make eq. 3's pairs, but taken
                // as pressing they grasped before the hand closed, and the part was carried where
                // the early hold found it: follow error 14.5 -> 15.1 mm over the set)
                carries = balanceCarries(ctx, model, reach, {0.0, 0.0}, weight, &needed, &capacity,
                                         &carriers);
            }
            if ((carries || hooked) && holdable(ctx, model) && !movingTooFast(ctx, part)) {
                if (!t.oppositionSince) t.oppositionSince = time;
                if (time - *t.oppositionSince >= settings.graspOnSeconds - 1e-12) {
                    for (std::size_t i = 0; i < 2; ++i)
                        part.hold.anchorBones[i] = bonesWithin(reach[i], gap[i]);
                    beginGrasp(ctx, model, part, carries ? carriers : hooking);
                    t.lastHolderContact = {time, time};
                    t.weakSince.reset();
                    t.lastOpposition = time;
                    st.gripForce = std::min(needed, capacity);
                }
            } else {
                t.oppositionSince.reset();
            }
            untouchedToFree(st, t, contact, time, settings);
            break;
        }
        case GraspState::Grasped:
        case GraspState::Bound: {
            const std::array<bool, 2> holders = st.heldBy;
            if (!holdable(ctx, model)) {
                endHold(ctx, model, part, time, holders, ReleaseReason::Fixed);
                break;
            }
            if (t.opposing) {
                for (Side s : kSides) {
                    const int i = sideIndex(s);
                    if (t.opposingHands[i] && !st.heldBy[i]) {
                        part.hold.anchorBones[static_cast<std::size_t>(i)] = bonesWithin(
                            reach[static_cast<std::size_t>(i)], gap[static_cast<std::size_t>(i)]);
                        addHolder(ctx, model, part, s);
                        t.lastHolderContact[static_cast<std::size_t>(i)] = time;
                    }
                }
            }
            ReleaseReason letGo = ReleaseReason::None;
            if (st.heldBy[0] && st.heldBy[1]) {
                const double apart = palmDistance(ctx);
                if (!part.hold.palmsApartAtGrasp) part.hold.palmsApartAtGrasp = apart;
                if (apart > *part.hold.palmsApartAtGrasp + settings.openAperture) {
                    st.heldBy = {};
                    letGo = ReleaseReason::PalmsParted;
                }
            } else {
                part.hold.palmsApartAtGrasp.reset();
            }
            double speed = 0.0;
            Vec3 acceleration = Vec3::Zero();
            int accelerating = 0;
            for (Side s : kSides) {
                const auto i = static_cast<std::size_t>(sideIndex(s));
                if (!st.heldBy[i]) continue;
                if (!ctx.hands.hand(s).active) {
                    st.heldBy[i] = false;
                    letGo = ReleaseReason::HandGone;
                    continue;
                }
                // tracked anew: another hand than the one that took it
                if (ctx.effectors.grip(s).activation != part.hold.gripAtGrasp[i].activation) {
                    st.heldBy[i] = false;
                    letGo = ReleaseReason::Opened;
                    continue;
                }
                // the hand opened away from the part: its second-closest digit has left it
                // (beyond trackingGap), or it is openMargin beyond the closest it held it with
                // while the pinch opened (openAperture) or the grab eased (openGrab): tracked
                // fingers that move about a held part (real holds open 15 mm in 28 % of
                // DexYCB's lifts) are not a hand letting go
                const double d = secondDigitGap(reach[i]);
                double& closest = part.hold.closestGap[i];
                closest = std::min(closest, d);
                Grip& firmest = part.hold.gripAtGrasp[i];
                const bool handOpened = ctx.effectors.opened(s, firmest);
                const Grip now = ctx.effectors.grip(s);
                firmest.aperture = std::min(firmest.aperture, now.aperture);
                firmest.grab = std::max(firmest.grab, now.grab);
                // (opened: do the bones still near where they held it oppose across it? A power
                // grip whose fingers open leaves the palm and the thumb side by side on it)
                std::array<double, kBoneCount>& boneClosest = part.hold.boneClosest[i];
                for (std::size_t b = 0; b < boneClosest.size(); ++b)
                    boneClosest[b] = std::min(boneClosest[b], reach[i][b].gap);
                bool stillOpposed = true;
                if (handOpened) {
                    HandReach still = reach[i];
                    for (std::size_t b = 0; b < still.size(); ++b) {
                        if (still[b].gap > boneClosest[b] + settings.openMargin)
                            still[b].gap = kNoGap;
                    }
                    std::array<BoneContactSum, kBoneCount + 1> kept{};
                    int count = 0;
                    trackedSums(still, sideIndex(s), settings.trackingGap, kept.data(), count);
                    stillOpposed =
                        graspTest(kept.data(), count, std::cos(degToRad(settings.keepAngleDeg)),
                                  settings.graspPatchRadius)
                            .opposing;
                }
                // in the air, a hand that opened but whose digits within reach still oppose across
                // the part still carries it (the person's did: it did not fall); set down on
                // something, it has let go
                const bool letGoHere = handOpened && !stillOpposed &&
                                       (ctx.physics.supported(model.id) || !t.opposingHands[i]);
                if (d > settings.trackingGap || letGoHere) {
                    st.heldBy[i] = false;
                    closest = kNoGap;
                    letGo = ReleaseReason::Opened;
                    continue;
                }
                gap[i] = std::max(settings.trackingGap, closest + settings.openMargin);
                // the holder's acceleration, from its palm's velocity over 40 ms or more
                const Vec3 v = ctx.effectors.releaseVelocity(s);
                if (part.hold.holderVelocityTime[i] < 0.0) {
                    part.hold.holderVelocity[i] = v;
                    part.hold.holderVelocityTime[i] = time;
                } else if (time - part.hold.holderVelocityTime[i] >= 0.04) {
                    part.hold.holderAcceleration[i] = (v - part.hold.holderVelocity[i]) /
                                                      (time - part.hold.holderVelocityTime[i]);
                    part.hold.holderVelocity[i] = v;
                    part.hold.holderVelocityTime[i] = time;
                }
                acceleration += part.hold.holderAcceleration[i];
                ++accelerating;
                speed = std::max(speed, ctx.effectors.speed(s));
            }
            if (!st.heldBy[0] && !st.heldBy[1]) {
                endHold(ctx, model, part, time, holders, letGo);
                break;
            }
            if (accelerating > 0) acceleration /= accelerating;
            const bool bound = st.state == GraspState::Bound;
            const bool holderHooks = (st.heldBy[0] && hooking[0]) || (st.heldBy[1] && hooking[1]);
            bool pinching = false, enclosedNow = false;
            const Vec3 centre = ctx.physics.bounds(model.id).center();
            for (Side s : kSides) {
                const auto i = static_cast<std::size_t>(sideIndex(s));
                part.hold.squeezedNow[i] = false;
                if (!st.heldBy[i]) continue;
                const PinchOnPart on = pinchOnPart(ctx, model, s);
                pinching = pinching || on.across;
                part.hold.squeezedNow[i] = on.through;
                part.hold.squeezed[i] = part.hold.squeezed[i] || on.through;
                enclosedNow = enclosedNow || trackedEnclosed(reach[i], gap[i], centre);
            }
            // (two hands, each on one side of it, enclose it together: t.opposing)
            // (or the bones within reach, all together, still carry its weight: a hook, fingers
            // inside a bowl; in the air only: set down, they do not hold it)
            const auto balanced = [&] {
                std::array<bool, 2> hands{};
                double need = 0.0, can = 0.0;
                return settings.forceBalance && !ctx.physics.supported(model.id) &&
                       balanceCarries(ctx, model, reach, gap,
                                      -ctx.physics.mass(model.id) * ctx.physics.gravity(), &need,
                                      &can, &hands);
            };
            if (bound || holderHooks || pinching || enclosedNow || t.opposing || balanced())
                t.lastOpposition = time;
            if (time - t.lastOpposition > settings.releaseAfterSeconds) {
                endHold(ctx, model, part, time, holders, ReleaseReason::NotEnclosed);
                break;
            }
            const bool weak = trackedTooWeak(ctx, model, part, reach, gap, st.heldBy, acceleration,
                                             &needed, &capacity);
            st.gripForce = std::min(needed, capacity);
            if (!holderHooks && !bound && weak) {
                if (!t.weakSince) t.weakSince = time;
                if (time - *t.weakSince > settings.releaseAfterSeconds) {
                    endHold(ctx, model, part, time, holders, ReleaseReason::TooWeak);
                    break;
                }
            } else {
                t.weakSince.reset();
            }
            bindBySpeed(st, part.hold, speed, settings);
            break;
        }
    }
}

}  // namespace handson
