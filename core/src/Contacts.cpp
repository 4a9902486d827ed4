#include <handson/core/AssistedGrasp.h>
#include <handson/core/Contacts.h>
#include <handson/core/StepContext.h>
#include <handson/core/SurfaceIndex.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace handson {

namespace {

// The point of particle `i`'s bone axis nearest to it (the palm: its centre), world.
Vec3 boneAxisPoint(const HandState& hand, const HandModel& model, int i) {
    const Vec3& x = hand.particles.position[static_cast<std::size_t>(i)];
    const int b = model.particleBones[static_cast<std::size_t>(i)];
    const Pose& bone = hand.contactPose.bones[b];
    if (!isCapsuleBone(b)) return bone.position;
    const Vec3 axis = model.boneShapes[b].length * (bone.rotation * Vec3::UnitZ());
    const double t = std::clamp((x - bone.position).dot(axis) / axis.squaredNorm(), 0.0, 1.0);
    return bone.position + t * axis;
}

// Whether sample `q`'s face looks at `p` (part frame).
bool faces(const SurfaceSamples& samples, int q, const Vec3& p) {
    return (p - samples.points[q]).dot(samples.normals[q]) > 0.0;
}

// The sample within `radius` of `local` nearest to it whose face looks at `bone` (part frame);
// `near` is scratch.
std::optional<int> nearestFacing(const SurfaceIndex& surface, const Vec3& local, const Vec3& bone,
                                 double radius, std::vector<int>& near) {
    const SurfaceSamples& samples = surface.samples();
    near.clear();
    surface.allWithin(local, radius, near);
    double best = std::numeric_limits<double>::infinity();
    std::optional<int> facing;
    for (int q : near) {
        if (!faces(samples, q, bone)) continue;
        const double d2 = (local - samples.points[q]).squaredNorm();
        if (d2 >= best) continue;
        best = d2;
        facing = q;
    }
    return facing;
}

// N: one particle's share of a grip (a skin patch a few mm across pressed hard)
constexpr double kMaxGripPerContact = 5.0;

// The share (0..1] of contact moments that keeps contacts of rotational stiffness `stiffness`
// (N m per rad: the sum of k (r x n)(r x n)^T) on a body of inverse inertia `inverseInertia`
// below the angular frequency whose square is `most`: the largest eigenvalue of
// I^-1/2 K I^-1/2.
double turnScale(const Mat3& inverseInertia, const Mat3& stiffness, double most) {
    const Eigen::SelfAdjointEigenSolver<Mat3> inertia(inverseInertia);
    const Mat3 root = inertia.operatorSqrt();
    const Eigen::SelfAdjointEigenSolver<Mat3> modes(root * stiffness * root,
                                                    Eigen::EigenvaluesOnly);
    const double fastest = modes.eigenvalues().maxCoeff();  // (rad/s)^2
    return fastest > most ? most / fastest : 1.0;
}
}  // namespace

void ContactPass::begin(StepContext& ctx, std::vector<Contact>& contacts) {
    contacts.clear();
    for (PartState& p : ctx.parts) {
        // only parts touched last substep have contact sums to clear: idle parts cost nothing
        if (p.status.contacts == 0 && !isHeld(p.status.state)) continue;
        for (auto& side : p.contacts.near)
            side.fill(BoneContactTotal{});
        p.status.contacts = 0;
        p.contacts.bySide = {};
        p.contacts.grip = {};
        p.contacts.handVelocity = {Vec3::Zero(), Vec3::Zero()};
        for (auto& side : p.contacts.bones)
            side.fill(BoneContactTotal{});
    }
}

void ContactPass::boundTouchedSpeeds(StepContext& ctx) {
    for (std::size_t i = 0; i < ctx.parts.size(); ++i) {
        PartState& p = ctx.parts[i];
        if (p.status.contacts == 0 || isHeld(p.status.state)) continue;
        const PartId id = ctx.models[i].id;
        if (ctx.physics.isStatic(id)) continue;
        // relative to the hand that touches it (both: their mean, weighted by contacts)
        const auto& bySide = p.contacts.bySide;
        const int n = bySide[0] + bySide[1];
        if (n == 0) continue;
        // a part just let go moves with the hand that let it go, not with its opening fingers
        // (they sweep through it as they part: a ring on the index, a bar in wrapped fingers)
        const Vec3 hand = p.status.state == GraspState::Released
                              ? p.hold.releaseVelocity
                              : Vec3((bySide[0] * p.contacts.handVelocity[0] +
                                      bySide[1] * p.contacts.handVelocity[1]) /
                                     n);
        const Vec3 v = ctx.physics.linearVelocity(id);
        // no faster than the hand by more than the slip: closing fingers never fling a light
        // part. The speed is bound, not the motion relative to the hand, so a hand that only
        // brushes a part does not drag it along (a palm grazing a box at 2 m/s). Falling
        // out of a grip is not being flung: the fall below the hand is not bound.
        const double falling = std::min(v.y() - hand.y(), 0.0);
        Vec3 moving = v;
        moving.y() -= falling;
        const double limit = hand.norm() + ctx.settings.maxTouchSlip;
        const Vec3 w = ctx.physics.angularVelocity(id);
        const double spinLimit =
            ctx.settings.maxTouchSlip / std::max(0.5 * ctx.models[i].size, 0.005);
        const bool fast = moving.norm() > limit, spinning = w.norm() > spinLimit;
        if (!fast && !spinning) continue;
        const Vec3 down(0.0, falling, 0.0);
        ctx.physics.setVelocity(id, fast ? Vec3(moving * (limit / moving.norm()) + down) : v,
                                spinning ? Vec3(w * (spinLimit / w.norm())) : w);
    }
}

void ContactPass::touch(StepContext& ctx, HandSimulator& hands, Side side,
                        std::vector<Contact>& contacts) {
    const HandSettings& settings = ctx.settings;
    PhysicsWorld& physics = ctx.physics;
    const HandState& hand = hands.hand(side);
    const HandModel& model = *hand.model;
    const ParticleState& particles = hand.particles;
    const double r = settings.particleRadius;
    const double dt = settings.substep;

    // the hand's bounds: its particles and bone capsules
    Eigen::AlignedBox3d handBox;
    for (const Vec3& x : particles.position)
        handBox.extend(x);
    for (int b = 0; b < kBoneCount; ++b)
        handBox.extend(hand.contactPose.bones[b].position);
    handBox.min() -= Vec3::Constant(0.03);
    handBox.max() += Vec3::Constant(0.03);

    // the bench: the skin rests on its top instead of passing through it (a particle within
    // its box is put back on the top, as on a fixture; a hand tracked deeper than the bench is
    // thick has gone through it, and its skin with it)
    if (const auto bench = physics.benchBounds(); bench && handBox.min().y() < r) {
        Eigen::AlignedBox3d reach = *bench;
        reach.max().y() += r;
        for (int i = 0; i < model.particleCount(); ++i) {
            const Vec3& x = particles.position[i];
            if (!reach.contains(x)) continue;
            const double depth = r - x.y();
            ctx.metrics.maxBenchPenetration = std::max(ctx.metrics.maxBenchPenetration, depth);
            ++ctx.metrics.benchContacts;
            hands.pushOut(side, i, depth, Vec3::UnitY());
        }
    }

    for (std::size_t index = 0; index < ctx.parts.size(); ++index) {
        const PartModel& part = ctx.models[index];
        PartState& state = ctx.parts[index];
        const Eigen::AlignedBox3d partBox = physics.bounds(part.id);
        // fingers opening out of a part they had squeezed into pass through it until they are
        // out (or the hand is away from it: a hand that comes back touches it again)
        bool& passing = state.hold.passThrough[static_cast<std::size_t>(sideIndex(side))];
        const auto si = static_cast<std::size_t>(sideIndex(side));
        if (!handBox.intersects(partBox)) {
            passing = false;
            state.contacts.stored[si].clear();
            state.contacts.storedBone[si].fill(0.0);
            continue;
        }
        if (passing && !isHeld(state.status.state)) {
            if (pinchOnPart(ctx, part, side).across) continue;
            passing = false;
        }
        const bool held = isHeld(state.status.state);
        // a held part's reach takes in the particles near it (keepGap), not only those on it
        const double reachOut = held ? r + settings.keepGap : r;
        Eigen::AlignedBox3d worldReach = partBox;
        worldReach.min() -= Vec3::Constant(reachOut);
        worldReach.max() += Vec3::Constant(reachOut);
        // a part bound rigidly (fast hand, gesture) is not pushed by the skin
        const bool pushable = !physics.isStatic(part.id) && state.status.state != GraspState::Bound;
        const Pose pose = physics.pose(part.id);
        const Transform toWorld = pose.toTransform();
        const Transform toLocal = toWorld.inverse();
        const Mat3 rotation = toWorld.linear();
        const SurfaceSamples& samples = part.surface->samples();
        Eigen::AlignedBox3d reach = part.localBounds, nearReach = part.localBounds;
        reach.min() -= Vec3::Constant(r);
        reach.max() += Vec3::Constant(r);
        nearReach.min() -= Vec3::Constant(reachOut);
        nearReach.max() += Vec3::Constant(reachOut);

        // particles: the nearest sample within reach gives point, normal and depth
        candidates_.clear();
        for (int i = 0; i < model.particleCount(); ++i) {
            // cheap world-box test first: most particles are nowhere near most parts
            if (!worldReach.contains(particles.position[i])) continue;
            const Vec3 local = toLocal * particles.position[i];
            if (!nearReach.contains(local)) continue;
            const bool inReach = reach.contains(local);  // else it is only near
            std::optional<int> q = part.surface->nearestWithin(local, r + samples.spacing);
            if (!q) {
                // deeper inside than the search reaches: find the way out, searching no farther
                // than the surface is (the shape's distance bounds it); a point outside the
                // part's bounds is outside it
                if (!part.localBounds.contains(local)) continue;
                const double inside = -part.shape->signedDistanceBelow(local, 0.0);
                if (inside <= 0.0) continue;
                q = part.surface->nearestWithin(local, inside + 2.0 * samples.spacing);
                if (!q) q = part.surface->nearestWithin(local, part.size);
                if (!q) continue;
            }
            double distance = (local - samples.points[*q]).dot(samples.normals[*q]);
            // the centre past the nearest sample's face (by less than a radius), and that face
            // looking away from the particle's bone: on a part thinner than a particle (a plate
            // pinched at its rim) it is the far face, and the particle would be pushed through
            // (a particle deeper in is not near a thin part's far face); the skin lies between
            // its bone and the part, so it is pushed out of the nearest face that looks at its
            // bone
            // The same for a centre already past the far face (pushed through a plate thinner
            // than a particle in one substep, or by a squeeze deeper than the plate): that face
            // looks away from the bone and the face opposite it looks at the bone, within the
            // plate's thickness; without this the particle would go on pushing the plate from
            // the wrong side (a thumb under a plate lifting it off the thumb)
            if (distance > -r && distance < r) {
                const Vec3 bone = toLocal * boneAxisPoint(hand, model, i);
                if (!faces(samples, *q, bone)) {
                    if (const auto facing = nearestFacing(*part.surface, local, bone,
                                                          r + 2.0 * samples.spacing, near_)) {
                        if (distance < 0.0 ||
                            samples.normals[*facing].dot(samples.normals[*q]) < -0.5) {
                            q = facing;
                            distance = (local - samples.points[*q]).dot(samples.normals[*q]);
                        }
                    }
                }
            }
            // past the edge of the nearest sample's face (beside a washer's top face, level
            // with its rim) the distance to that face's plane is much less than to the part:
            // a pad beside a 2.4 mm washer was taken as pressing on its top, and pushed it
            // down instead of pinching its rim. Farther out along the face than its samples
            // lie apart, the particle touches the edge: the distance and the normal are the
            // sample's own
            Vec3 normal = samples.normals[*q];
            if (distance > 0.0) {
                const Vec3 off = local - samples.points[*q];
                if ((off - distance * normal).squaredNorm() > samples.spacing * samples.spacing) {
                    distance = off.norm();
                    normal = off / distance;
                }
            }
            if (distance >= r || !inReach) {
                // near a held part, not touching it: it may still be enclosed by this digit
                if (held && distance < r + settings.keepGap) {
                    BoneContactTotal& n =
                        state.contacts.near[sideIndex(side)]
                                           [static_cast<std::size_t>(model.particleBones[i])];
                    const double w = std::min(r + settings.keepGap - distance, settings.keepGap);
                    n.point += w * (toWorld * samples.points[*q]);
                    n.normal += w * (rotation * normal);
                    n.weight += w;
                }
                continue;
            }
            candidates_.push_back({i, *q, r - distance, normal});
        }

        const double mass = physics.mass(part.id);
        const int n = static_cast<int>(candidates_.size());
        // the part's contacts together stay below one stiffness and damping the step can carry
        const double k =
            n > 0 ? std::min(settings.contactStiffness,
                             mass * settings.maxContactFrequency * settings.maxContactFrequency / n)
                  : 0.0;
        const double share = n > 0 ? mass / n : 0.0;
        const bool enclosing = settings.graspRule == GraspRule::TrackedContacts &&
                               state.timing.enclosing[static_cast<std::size_t>(sideIndex(side))];
        const double scale =
            state.status.state != GraspState::Grasped
                ? (enclosing && !isHeld(state.status.state) ? settings.heldContactScale : 1.0)
            // the tracked rule holds a part where the hand took it: the tracked fingers sit in
            // it or off it by millimetres, and their skin's push drifted held parts 5 cm
            : settings.graspRule == GraspRule::TrackedContacts ? 0.0
                                                               : settings.heldContactScale;
        const double damping = 2.0 * settings.contactDamping * std::sqrt(k * share);
        const double frictionSlope = 0.5 * share / dt;  // viscous up to the Coulomb bound
        forces_.clear();
        double total = 0.0;
        // the contacts' levers about the centre of mass: the sum of (r x n)(r x n)^T (m^2)
        const Vec3 centre = physics.centreOfMass(part.id);
        const Mat3 inverseInertia = physics.inverseInertia(part.id);
        Mat3 levers = Mat3::Zero();
        double grip = 0.0;
        Vec3 velocitySum = Vec3::Zero();
        BoneContactTotal* totals = state.contacts.bones[sideIndex(side)].data();
        // the grip's stored compression (PartContacts::stored): what this hand held it with
        const bool holding = held && state.status.heldBy[si];
        std::vector<std::pair<int, double>>& stored = state.contacts.stored[si];
        storedNext_.clear();
        for (const Candidate& c : candidates_) {
            double push = c.depth;  // the depth it pushes with
            if (holding) {
                storedNext_.emplace_back(c.particle, c.depth);
            } else if (!stored.empty() && settings.storedCompression) {
                const auto it = std::lower_bound(stored.begin(), stored.end(), c.particle,
                                                 [](const std::pair<int, double>& e, int particle) {
                                                     return e.first < particle;
                                                 });
                if (it != stored.end() && it->first == c.particle) {
                    push = std::max(0.0, c.depth - it->second);
                    storedNext_.emplace_back(c.particle, std::min(it->second, c.depth));
                }
            }
            const Vec3 normal = rotation * c.normal;
            const Vec3 point = toWorld * samples.points[c.sample];
            const Vec3& v = particles.velocity[c.particle];
            const int bone = model.particleBones[c.particle];
            // the grip: how deep the tracked skin (the particle's vertex) lies in the part
            const Vec3 target =
                toLocal * hand.particleSkin[static_cast<std::size_t>(
                              model.particleVertices[static_cast<std::size_t>(c.particle)])];
            // (only a vertex within r of the surface squeezes: the distance need not be exact
            // beyond it)
            const double squeeze = r - part.shape->signedDistanceBelow(target, r);
            if (squeeze > 0.0)
                grip += std::min(settings.contactStiffness * squeeze, kMaxGripPerContact);
            velocitySum += v;
            // (a particle that rests within the compression it held the part with does not push)
            if (pushable && push > 0.0) {
                const Vec3 relative = v - physics.pointVelocity(part.id, point);
                const double vn = relative.dot(normal);
                // a particle far inside (a vertex driven deep by the tracker) pushes no harder
                // than one two radii in
                const double fn =
                    std::min(k * std::min(push, 2.0 * r) + damping * std::max(0.0, -vn),
                             settings.maxContactForce);
                const Vec3 vt = relative - vn * normal;
                const double vtNorm = vt.norm();
                Vec3 force = -fn * normal;
                if (vtNorm > 1e-9) {
                    force +=
                        std::min(frictionSlope * vtNorm, settings.skinFriction * fn) / vtNorm * vt;
                }
                forces_.emplace_back(force, point);
                total += force.norm();
                const Vec3 lever = (point - centre).cross(normal);
                levers += lever * lever.transpose();
            }
            // the skin gives: the particle goes back out, and stops moving inward
            hands.pushOut(side, c.particle, c.depth, normal);

            BoneContactTotal& agg = totals[bone];
            agg.point += c.depth * point;
            agg.normal += c.depth * normal;
            agg.weight += c.depth;
            ctx.metrics.maxParticlePenetration =
                std::max(ctx.metrics.maxParticlePenetration, c.depth);
            contacts.push_back({part.id, side, c.particle, bone, point, normal, c.depth});
        }
        stored.swap(storedNext_);
        // a whole hand presses no harder than a strong real one
        const double bound = total > settings.maxHandForce ? settings.maxHandForce / total : 1.0;
        // and turn it no stiffer than they push it: a light part touched far from its centre
        // (a plate pinched at its rim) has little inertia for that lever, and the same
        // stiffness spun it at tens of rad/s within one substep. Their moments are scaled so
        // that the contacts' rotational frequency stays below maxContactFrequency as well
        const double f2 = settings.maxContactFrequency * settings.maxContactFrequency;
        const double turn = n > 0 ? turnScale(inverseInertia, k * levers, f2) : 1.0;
        for (const auto& [force, point] : forces_) {
            physics.applyForce(part.id, scale * bound * force, point, turn);
        }
        state.status.contacts += n;
        state.contacts.bySide[sideIndex(side)] += n;
        state.contacts.grip[sideIndex(side)] = std::min(grip, settings.maxGripForce);
        state.contacts.handVelocity[sideIndex(side)] =
            n > 0 ? Vec3(velocitySum / n) : hand.palmVelocity;

        // bone capsules: bounded pushes, never an infinite-mass shove, and no stiffer than the
        // step carries for the part's mass (a bone's 2,000 N/m flung a 2 g screw at metres a
        // second): a bone is one contact, allowed twice the particles' frequency (w dt ~ 0.9)
        // (the tracked rule: a tracked bone a few millimetres inside a part no hand holds is
        // the tracker's error, not a push: trackedBoneSlack)
        const double boneSlack =
            settings.graspRule == GraspRule::TrackedContacts && !isHeld(state.status.state)
                ? settings.trackedBoneSlack
                : 0.0;
        const double boneK =
            std::min(settings.boneStiffness,
                     4.0 * mass * settings.maxContactFrequency * settings.maxContactFrequency);
        for (int b = 0; b < kBoneCount; ++b) {
            if (!isCapsuleBone(b)) continue;
            const Pose& bonePose = hand.contactPose.bones[b];
            const BoneShape& shape = model.boneShapes[b];
            const Vec3 a = toLocal * bonePose.position;
            const Vec3 e =
                toLocal * (bonePose.position + shape.length * (bonePose.rotation * Vec3::UnitZ()));
            Eigen::AlignedBox3d segmentBox(a.cwiseMin(e), a.cwiseMax(e));
            segmentBox.min() -= Vec3::Constant(shape.radius);
            segmentBox.max() += Vec3::Constant(shape.radius);
            double& boneStored = state.contacts.storedBone[si][static_cast<std::size_t>(b)];
            if (!segmentBox.intersects(part.localBounds)) {
                boneStored = 0.0;
                continue;
            }
            near_.clear();
            part.surface->allWithin(0.5 * (a + e), 0.5 * shape.length + shape.radius, near_);
            double deepest = 0.0;
            int deepestSample = -1;
            const Vec3 axis = e - a;
            for (int q : near_) {
                const Vec3& s = samples.points[q];
                const double t = std::clamp((s - a).dot(axis) / axis.squaredNorm(), 0.0, 1.0);
                const double depth = shape.radius - (s - (a + t * axis)).norm();
                if (depth > deepest) {
                    deepest = depth;
                    deepestSample = q;
                }
            }
            if (deepestSample < 0) {
                boneStored = 0.0;
                continue;
            }
            double boneDepth = deepest;  // the depth it pushes with (the stored compression's)
            if (holding) {
                boneStored = deepest;
            } else if (settings.storedCompression) {
                boneDepth = std::max(0.0, deepest - boneStored);
                boneStored = std::min(boneStored, deepest);
            }
            const Vec3 normal = rotation * samples.normals[deepestSample];
            const Vec3 point = toWorld * samples.points[deepestSample];
            if (pushable) {
                const double f =
                    std::min(boneK * std::max(0.0, boneDepth - boneSlack), settings.maxBoneForce);
                // a bone turns the part no stiffer than it pushes it (as the particles)
                const Vec3 lever = (point - centre).cross(normal);
                const double turns = boneK * lever.dot(inverseInertia * lever);  // (rad/s)^2
                const double boneTurn = turns > 4.0 * f2 ? 4.0 * f2 / turns : 1.0;
                physics.applyForce(part.id, -scale * f * normal, point, boneTurn);
            }
            BoneContactTotal& agg = totals[b];
            agg.point += deepest * point;
            agg.normal += deepest * normal;
            agg.weight += deepest;
            ctx.metrics.maxBonePenetration = std::max(ctx.metrics.maxBonePenetration, deepest);
            contacts.push_back({part.id, side, -1, b, point, normal, deepest});
            ++state.status.contacts;
            ++state.contacts.bySide[sideIndex(side)];
        }
    }
}

}  // namespace handson
