#include <handson/core/Simulation.h>

#include <algorithm>
#include <stdexcept>

namespace handson {

std::string_view graspStateName(GraspState s) {
    switch (s) {
        case GraspState::Free:
            return "free";
        case GraspState::Touched:
            return "touched";
        case GraspState::Grasped:
            return "grasped";
        case GraspState::Bound:
            return "bound";
        case GraspState::Released:
            return "released";
    }
    return "?";
}

namespace {

// Contacts of one hand bone on one part, summed for the grasp test (eq. 3).
struct BoneContact {
    Vec3 point = Vec3::Zero();
    Vec3 normal = Vec3::Zero();
    double weight = 0.0;
};

// Rotation vector taking `from` to `to` (shortest way).
Vec3 rotationBetween(const Quat& from, const Quat& to) {
    Quat d = (to * from.conjugate()).normalized();
    if (d.w() < 0.0) d.coeffs() = -d.coeffs();
    const Eigen::AngleAxisd aa(d);
    return aa.angle() * aa.axis();
}

}  // namespace

struct Simulation::Part {
    PartId id = -1;
    std::shared_ptr<const PartShape> shape;
    std::shared_ptr<const SurfaceIndex> surface;
    Eigen::AlignedBox3d localBounds;
    double size = 0.0;
    PartStatus status;

    // grasp
    double stateSince = 0.0;
    double lastContact = -1e9;
    std::optional<double> oppositionSince;
    double lastOpposition = -1e9;
    bool opposing = false;
    std::array<bool, 2> opposingHands{};
    std::array<Pose, 2> offset{};  ///< part pose in the anchor's frame, per holding side
    std::array<Grip, 2> gripAtGrasp{};
    std::array<Vec3, 2> slipReference{};
    std::optional<Pose> previousTarget;
    std::array<std::array<BoneContact, kBoneCount>, 2> bones{};
    std::array<int, 2> contactsBySide{};

    // measures
    bool held = false;
    double lastHeld = -1e9;
    int heldSide = 0;
    Grip heldGrip;
    bool wasInContact = false;
    double contactEnded = -1e9;
    double handSpeedInContact = 0.0;
    bool flingCounted = false;
};

Simulation::Simulation(const HandSettings& settings, const PhysicsSettings& physics)
    : settings_(settings), hands_(settings), physics_(physics) {}

Simulation::~Simulation() = default;

PartId Simulation::addPart(const PartDescription& description, double spacing) {
    Part p;
    p.id = physics_.addPart(description);
    p.shape = description.shape;
    // parts that share a shape (a box of bolts) share its samples and kd-tree
    const double s = spacing > 0.0 ? spacing : settings_.sampleSpacing;
    for (const Part& other : parts_) {
        if (other.shape == description.shape && other.surface->samples().spacing == s) {
            p.surface = other.surface;
            break;
        }
    }
    if (!p.surface) {
        p.surface = std::make_shared<const SurfaceIndex>(sampleSurface(*description.shape, s));
    }
    p.localBounds = description.shape->bounds();
    p.size = p.localBounds.sizes().norm();
    parts_.push_back(std::move(p));
    return parts_.back().id;
}

const PartStatus& Simulation::status(PartId id) const {
    return parts_.at(static_cast<std::size_t>(id)).status;
}

const SurfaceIndex& Simulation::surface(PartId id) const {
    return *parts_.at(static_cast<std::size_t>(id)).surface;
}

int Simulation::push(const HandFrame& frame, const ControllerFrame& controllers) {
    previousControllers_ = controllers_;
    controllers_ = controllers;
    pushStart_ = hands_.time();
    pushEnd_ = frame.timestamp;
    for (int i = 0; i < 2; ++i) {
        const auto& c = controllers_.controllers[i];
        const auto& p = previousControllers_.controllers[i];
        const double span = pushEnd_ - pushStart_;
        controllerSpeed_[i] =
            (c && p && span > 0.0) ? (c->pose.position - p->pose.position).norm() / span : 0.0;
    }
    return hands_.push(frame, [this](HandSimulator&, double time) { substep(time); });
}

Simulation::Grip Simulation::grip(Side side) const {
    Grip g;
    if (settings_.method == InteractionMethod::Controller) {
        const auto& c = controllers_.controllers[sideIndex(side)];
        g.trigger = c ? c->trigger : 0.0;
        return g;
    }
    const HandState& h = hands_.hand(side);
    if (!h.active) return g;
    g.activation = h.activation;
    g.aperture = (h.tracked.joint(0, kTip) - h.tracked.joint(1, kTip)).norm();
    g.grab = h.tracked.grabStrength;
    return g;
}

bool Simulation::opened(Side side, const Grip& then) const {
    if (settings_.method == InteractionMethod::Controller) {
        return grip(side).trigger < settings_.triggerRelease;
    }
    if (!hands_.hand(side).active) return true;
    // a hand tracked anew (after a pause or a long dropout) holds nothing it held before
    if (then.activation != hands_.hand(side).activation) return true;
    const Grip now = grip(side);
    return now.aperture > then.aperture + settings_.openAperture ||
           now.grab < then.grab - settings_.openGrab;
}

Pose Simulation::anchor(Side side) const {
    if (settings_.method == InteractionMethod::Controller) {
        // controllers come once a frame: interpolate between frames like the hands
        const auto& c = controllers_.controllers[sideIndex(side)];
        const auto& p = previousControllers_.controllers[sideIndex(side)];
        if (!c) return Pose{};
        if (!p || !(pushEnd_ > pushStart_)) return c->pose;
        const double s =
            std::clamp((substepTime_ - pushStart_) / (pushEnd_ - pushStart_), 0.0, 1.0);
        return interpolate(p->pose, c->pose, s);
    }
    return hands_.hand(side).pose.bones[kPalmBone];
}

double Simulation::handSpeed(Side side) const {
    if (settings_.method == InteractionMethod::Controller) {
        return controllerSpeed_[sideIndex(side)];
    }
    const HandState& h = hands_.hand(side);
    return h.active ? h.palmVelocity.norm() : 0.0;
}

void Simulation::substep(double time) {
    substepTime_ = time;
    contacts_.clear();
    for (Part& p : parts_) {
        // only parts touched last substep have contact sums to clear: idle parts cost nothing
        if (p.status.contacts == 0) continue;
        p.status.contacts = 0;
        p.contactsBySide = {};
        for (auto& side : p.bones)
            side.fill(BoneContact{});
    }
    if (settings_.method != InteractionMethod::Controller) {
        for (Side s : kSides) {
            if (hands_.hand(s).active) touchParts(s);
        }
    }
    switch (settings_.method) {
        case InteractionMethod::Ours:
        case InteractionMethod::Physics:
            for (Part& p : parts_)
                updateGrasp(p, time);
            break;
        case InteractionMethod::Gesture:
            updateGesture(time);
            break;
        case InteractionMethod::Controller:
            updateController(time);
            break;
    }
    for (Part& p : parts_) {
        if (p.status.state == GraspState::Grasped || p.status.state == GraspState::Bound) {
            follow(p, settings_.substep);
        }
    }
    physics_.step(settings_.substep);
    for (Part& p : parts_) {
        if (p.status.state == GraspState::Grasped || p.status.state == GraspState::Bound) {
            afterStep(p, settings_.substep);
        }
        measure(p, time);
    }
}

void Simulation::touchParts(Side side) {
    HandState& hand = hands_.hand(side);
    const HandModel& model = *hand.model;
    ParticleState& particles = hand.particles;
    const double r = settings_.particleRadius;
    const double dt = settings_.substep;

    // the hand's bounds: its particles and bone capsules
    Eigen::AlignedBox3d handBox;
    for (const Vec3& x : particles.position)
        handBox.extend(x);
    for (int b = 0; b < kBoneCount; ++b)
        handBox.extend(hand.pose.bones[b].position);
    handBox.min() -= Vec3::Constant(0.03);
    handBox.max() += Vec3::Constant(0.03);

    struct Candidate {
        int particle;
        int sample;
        double depth;
    };
    std::vector<Candidate> candidates;
    std::vector<std::pair<Vec3, Vec3>> forces;  // force, world point
    std::vector<int> near;
    for (Part& part : parts_) {
        const Eigen::AlignedBox3d partBox = physics_.bounds(part.id);
        if (!handBox.intersects(partBox)) continue;
        Eigen::AlignedBox3d worldReach = partBox;
        worldReach.min() -= Vec3::Constant(r);
        worldReach.max() += Vec3::Constant(r);
        // a part bound rigidly (fast hand, gesture) is not pushed by the skin
        const bool pushable = !physics_.isStatic(part.id) && part.status.state != GraspState::Bound;
        const Pose pose = physics_.pose(part.id);
        const Transform toWorld = pose.toTransform();
        const Transform toLocal = toWorld.inverse();
        const Mat3 rotation = toWorld.linear();
        const SurfaceSamples& samples = part.surface->samples();
        Eigen::AlignedBox3d reach = part.localBounds;
        reach.min() -= Vec3::Constant(r);
        reach.max() += Vec3::Constant(r);

        // particles: the nearest sample within reach gives point, normal and depth
        candidates.clear();
        for (int i = 0; i < model.particleCount(); ++i) {
            // cheap world-box test first: most particles are nowhere near most parts
            if (!worldReach.contains(particles.position[i])) continue;
            const Vec3 local = toLocal * particles.position[i];
            if (!reach.contains(local)) continue;
            std::optional<int> q = part.surface->nearestWithin(local, r + samples.spacing);
            if (!q) {
                // deeper inside than the search reaches: find the way out, searching no farther
                // than the surface is (the shape's distance bounds it)
                const double inside = -part.shape->signedDistance(local);
                if (inside <= 0.0) continue;
                q = part.surface->nearestWithin(local, inside + 2.0 * samples.spacing);
                if (!q) q = part.surface->nearestWithin(local, part.size);
                if (!q) continue;
            }
            const double distance = (local - samples.points[*q]).dot(samples.normals[*q]);
            if (distance >= r) continue;
            candidates.push_back({i, *q, r - distance});
        }

        const double mass = physics_.mass(part.id);
        const int n = static_cast<int>(candidates.size());
        // the part's contacts together stay below one stiffness and damping the step can carry
        const double k =
            n > 0 ? std::min(settings_.contactStiffness, mass * settings_.maxContactFrequency *
                                                             settings_.maxContactFrequency / n)
                  : 0.0;
        const double share = n > 0 ? mass / n : 0.0;
        const bool held = part.status.state == GraspState::Grasped;
        const double scale = held ? settings_.heldContactScale : 1.0;
        const double damping = 2.0 * settings_.contactDamping * std::sqrt(k * share);
        const double frictionSlope = 0.5 * share / dt;  // viscous up to the Coulomb bound
        forces.clear();
        double total = 0.0;
        for (const Candidate& c : candidates) {
            const Vec3 normal = rotation * samples.normals[c.sample];
            const Vec3 point = toWorld * samples.points[c.sample];
            Vec3& v = particles.velocity[c.particle];
            const int bone = model.particleBones[c.particle];
            if (pushable) {
                const Vec3 relative = v - physics_.pointVelocity(part.id, point);
                const double vn = relative.dot(normal);
                // a particle far inside (a vertex driven deep by the tracker) pushes no harder
                // than one two radii in
                const double fn =
                    std::min(k * std::min(c.depth, 2.0 * r) + damping * std::max(0.0, -vn),
                             settings_.maxContactForce);
                const Vec3 vt = relative - vn * normal;
                const double vtNorm = vt.norm();
                Vec3 force = -fn * normal;
                if (vtNorm > 1e-9) {
                    force +=
                        std::min(frictionSlope * vtNorm, settings_.skinFriction * fn) / vtNorm * vt;
                }
                forces.emplace_back(force, point);
                total += force.norm();
            }
            // the skin gives: the particle goes back out, and stops moving inward
            particles.position[c.particle] += c.depth * normal;
            const double inward = v.dot(normal);
            if (inward < 0.0) v -= inward * normal;

            BoneContact& agg = part.bones[sideIndex(side)][bone];
            agg.point += c.depth * point;
            agg.normal += c.depth * normal;
            agg.weight += c.depth;
            metrics_.maxParticlePenetration = std::max(metrics_.maxParticlePenetration, c.depth);
            contacts_.push_back({part.id, side, c.particle, bone, point, normal, c.depth});
        }
        // a whole hand presses no harder than a strong real one
        const double bound = total > settings_.maxHandForce ? settings_.maxHandForce / total : 1.0;
        for (const auto& [force, point] : forces) {
            physics_.applyForce(part.id, scale * bound * force, point);
        }
        part.status.contacts += n;
        part.contactsBySide[sideIndex(side)] += n;

        // bone capsules: bounded pushes, never an infinite-mass shove
        for (int b = 0; b < kBoneCount; ++b) {
            if (!isCapsuleBone(b)) continue;
            const Pose& bonePose = hand.pose.bones[b];
            const BoneShape& shape = model.boneShapes[b];
            const Vec3 a = toLocal * bonePose.position;
            const Vec3 e =
                toLocal * (bonePose.position + shape.length * (bonePose.rotation * Vec3::UnitZ()));
            Eigen::AlignedBox3d segmentBox(a.cwiseMin(e), a.cwiseMax(e));
            segmentBox.min() -= Vec3::Constant(shape.radius);
            segmentBox.max() += Vec3::Constant(shape.radius);
            if (!segmentBox.intersects(part.localBounds)) continue;
            near.clear();
            part.surface->allWithin(0.5 * (a + e), 0.5 * shape.length + shape.radius, near);
            double deepest = 0.0;
            int deepestSample = -1;
            const Vec3 axis = e - a;
            for (int q : near) {
                const Vec3& s = samples.points[q];
                const double t = std::clamp((s - a).dot(axis) / axis.squaredNorm(), 0.0, 1.0);
                const double depth = shape.radius - (s - (a + t * axis)).norm();
                if (depth > deepest) {
                    deepest = depth;
                    deepestSample = q;
                }
            }
            if (deepestSample < 0) continue;
            const Vec3 normal = rotation * samples.normals[deepestSample];
            const Vec3 point = toWorld * samples.points[deepestSample];
            if (pushable) {
                const double f =
                    std::min(settings_.boneStiffness * deepest, settings_.maxBoneForce);
                physics_.applyForce(part.id, -scale * f * normal, point);
            }
            BoneContact& agg = part.bones[sideIndex(side)][b];
            agg.point += deepest * point;
            agg.normal += deepest * normal;
            agg.weight += deepest;
            metrics_.maxBonePenetration = std::max(metrics_.maxBonePenetration, deepest);
            contacts_.push_back({part.id, side, -1, b, point, normal, deepest});
            ++part.status.contacts;
            ++part.contactsBySide[sideIndex(side)];
        }
    }
}

void Simulation::updateGrasp(Part& part, double time) {
    PartStatus& st = part.status;
    const bool contact = st.contacts > 0;
    if (contact) part.lastContact = time;

    // eq. 3 on contacts summed per bone: two bones of different fingers (or a finger and the
    // palm, or two hands) whose normals oppose along the line between them
    part.opposing = false;
    part.opposingHands = {};
    st.opposition.reset();
    if (settings_.method == InteractionMethod::Ours && contact) {
        std::array<BoneContactSum, 2 * kBoneCount> sums{};
        int count = 0;
        for (int s = 0; s < 2; ++s) {
            for (int b = 0; b < kBoneCount; ++b) {
                const BoneContact& c = part.bones[s][b];
                if (c.weight <= 0.0) continue;
                sums[count++] = {s, boneFinger(b), c.point / c.weight, c.normal.normalized()};
            }
        }
        // hysteresis: a held part keeps its grasp over a wider cone than it takes to grasp it
        const bool held = st.state == GraspState::Grasped || st.state == GraspState::Bound;
        const double cosPhi =
            std::cos(degToRad(held ? settings_.keepAngleDeg : settings_.graspAngleDeg));
        const GraspTestResult test = graspTest(sums.data(), count, cosPhi);
        part.opposing = test.opposing;
        part.opposingHands = test.hands;
        st.opposition = test.best;
    }

    switch (st.state) {
        case GraspState::Free:
            if (contact) {
                st.state = GraspState::Touched;
                part.stateSince = time;
            }
            break;
        case GraspState::Released:
            if (time - part.stateSince >= settings_.touchReleaseSeconds) {
                st.state = contact ? GraspState::Touched : GraspState::Free;
                part.stateSince = time;
            }
            break;
        case GraspState::Touched:
            if (part.opposing) {
                if (!part.oppositionSince) part.oppositionSince = time;
                if (time - *part.oppositionSince >= settings_.graspOnSeconds - 1e-12) {
                    grasp(part, part.opposingHands);
                    part.lastOpposition = time;
                }
            } else {
                part.oppositionSince.reset();
            }
            if (!contact && time - part.lastContact > settings_.touchReleaseSeconds) {
                st.state = GraspState::Free;
                part.stateSince = time;
            }
            break;
        case GraspState::Grasped:
        case GraspState::Bound: {
            if (part.opposing) {
                part.lastOpposition = time;
                // a second hand that now opposes too holds the part as well
                for (Side s : kSides) {
                    const int i = sideIndex(s);
                    if (part.opposingHands[i] && !st.heldBy[i]) {
                        part.offset[i] = compose(inverse(anchor(s)), physics_.pose(part.id));
                        part.gripAtGrasp[i] = grip(s);
                        part.slipReference[i] = part.offset[i].position;
                        st.heldBy[i] = true;
                    }
                }
            }
            double speed = 0.0;
            for (Side s : kSides) {
                const int i = sideIndex(s);
                if (!st.heldBy[i]) continue;
                if (!hands_.hand(s).active) {
                    st.heldBy[i] = false;  // that hand is gone (beyond the tracking hold)
                    continue;
                }
                if (opened(s, part.gripAtGrasp[i])) {
                    st.heldBy[i] = false;  // that hand opened
                    continue;
                }
                speed = std::max(speed, handSpeed(s));
            }
            if (!st.heldBy[0] && !st.heldBy[1]) {
                release(part, time);
                break;
            }
            if (time - part.lastOpposition > settings_.releaseAfterSeconds) {
                release(part, time);
                break;
            }
            if (st.state == GraspState::Grasped && speed > settings_.bindSpeed) {
                st.state = GraspState::Bound;
            } else if (st.state == GraspState::Bound && speed < settings_.unbindSpeed) {
                st.state = GraspState::Grasped;
            }
            break;
        }
    }
}

void Simulation::grasp(Part& part, const std::array<bool, 2>& holders) {
    const Pose pose = physics_.pose(part.id);
    part.status.heldBy = {};
    for (Side s : kSides) {
        const int i = sideIndex(s);
        if (!holders[i]) continue;
        part.offset[i] = compose(inverse(anchor(s)), pose);
        part.gripAtGrasp[i] = grip(s);
        part.slipReference[i] = part.offset[i].position;
        part.status.heldBy[i] = true;
    }
    part.status.state = GraspState::Grasped;
    part.previousTarget.reset();
    physics_.setGravityEnabled(part.id, false);  // gravity compensated while held
    ++metrics_.grasps;
}

void Simulation::bind(Part& part, Side side, const Pose& anchorPose, GraspState state) {
    const int i = sideIndex(side);
    part.status.heldBy = {};
    part.status.heldBy[i] = true;
    part.offset[i] = compose(inverse(anchorPose), physics_.pose(part.id));
    part.gripAtGrasp[i] = grip(side);
    part.slipReference[i] = part.offset[i].position;
    part.status.state = state;
    part.previousTarget.reset();
    physics_.setGravityEnabled(part.id, false);
    ++metrics_.grasps;
}

void Simulation::release(Part& part, double time) {
    part.status.heldBy = {};
    part.status.state = GraspState::Released;
    part.stateSince = time;
    part.oppositionSince.reset();
    part.previousTarget.reset();
    physics_.setGravityEnabled(part.id, true);
    ++metrics_.releases;
}

void Simulation::updateGesture(double time) {
    for (Part& p : parts_) {
        // contact bookkeeping only: parts are pushed, never grasped, by the skin
        if (p.status.state == GraspState::Bound) continue;
        if (p.status.contacts > 0) {
            p.lastContact = time;
            p.status.state = GraspState::Touched;
        } else if (time - p.lastContact > settings_.touchReleaseSeconds) {
            p.status.state = GraspState::Free;
        }
    }
    for (Side s : kSides) {
        const int i = sideIndex(s);
        const HandState& h = hands_.hand(s);
        Part* bound = nullptr;
        for (Part& p : parts_) {
            if (p.status.state == GraspState::Bound && p.status.heldBy[i]) bound = &p;
        }
        // the Interaction Engine's grab: grab or pinch strength over a threshold
        const double c = h.active ? std::max(h.tracked.grabStrength, h.tracked.pinchStrength) : 0.0;
        if (bound) {
            if (!h.active || c < settings_.gestureRelease ||
                bound->gripAtGrasp[i].activation != h.activation) {
                release(*bound, time);
            }
            continue;
        }
        if (!h.active || c <= settings_.gestureGrab) continue;
        // the grip point: between thumb tip and index tip
        const Vec3 grip = 0.5 * (h.tracked.joint(0, kTip) + h.tracked.joint(1, kTip));
        Part* nearest = nullptr;
        double best = settings_.gestureReach;
        for (Part& p : parts_) {
            if (physics_.isStatic(p.id) || p.status.state == GraspState::Bound) continue;
            const Vec3 local = physics_.pose(p.id).toTransform().inverse() * grip;
            const double d = p.shape->signedDistance(local);
            if (d < best) {
                best = d;
                nearest = &p;
            }
        }
        if (nearest) bind(*nearest, s, anchor(s), GraspState::Bound);
    }
}

void Simulation::updateController(double time) {
    for (Side s : kSides) {
        const int i = sideIndex(s);
        const auto& c = controllers_.controllers[i];
        Part* bound = nullptr;
        for (Part& p : parts_) {
            if (p.status.state == GraspState::Bound && p.status.heldBy[i]) bound = &p;
        }
        if (!c) {
            if (bound) release(*bound, time);  // the wand lost tracking
            continue;
        }
        if (bound) {
            if (c->trigger < settings_.triggerRelease) release(*bound, time);
            continue;
        }
        const auto& before = previousControllers_.controllers[i];
        const bool pressed = c->trigger > settings_.triggerPress &&
                             (!before || before->trigger <= settings_.triggerPress);
        if (!pressed) continue;
        const Pose wand = anchor(s);
        const Vec3 tip = wand.position;
        Part* nearest = nullptr;
        double best = settings_.controllerReach;
        for (Part& p : parts_) {
            if (physics_.isStatic(p.id) || p.status.state == GraspState::Bound) continue;
            const double d =
                p.shape->signedDistance(physics_.pose(p.id).toTransform().inverse() * tip);
            if (d < best) {
                best = d;
                nearest = &p;
            }
        }
        if (!nearest) {
            // nothing within reach: the ray grabs at a distance
            const Vec3 forward = wand.rotation * -Vec3::UnitZ();
            if (const auto hit =
                    physics_.rayTest(tip, tip + settings_.controllerRayLength * forward)) {
                nearest = &parts_[static_cast<std::size_t>(hit->part)];
            }
        }
        if (nearest) bind(*nearest, s, wand, GraspState::Bound);
    }
}

void Simulation::follow(Part& part, double dt) {
    // eq. 4, damped: steer the part toward the hand pose composed with the grasp offset
    std::array<Pose, 2> targets;
    int holders = 0;
    for (Side s : kSides) {
        const int i = sideIndex(s);
        if (part.status.heldBy[i]) targets[holders++] = compose(anchor(s), part.offset[i]);
    }
    if (holders == 0) return;
    const Pose target = holders == 1 ? targets[0] : interpolate(targets[0], targets[1], 0.5);
    // The step that follows takes the part from the previous instant (where it is now) to this
    // one: move with the target, and close `gain` of the error the two had at that instant.
    const Pose previous = part.previousTarget ? *part.previousTarget : target;
    const Vec3 targetVelocity = (target.position - previous.position) / dt;
    const Vec3 targetSpin = rotationBetween(previous.rotation, target.rotation) / dt;
    part.previousTarget = target;
    const Pose current = physics_.pose(part.id);
    const bool rigid = part.status.state == GraspState::Bound;
    const double gain = rigid ? 1.0 : settings_.followGain;
    Vec3 dv = gain * (previous.position - current.position) / dt;
    Vec3 dw = gain * rotationBetween(current.rotation, previous.rotation) / dt;
    if (!rigid) {
        // a part pressed against something that does not give (a bolt into a tight hole) must
        // not be driven ever harder: the correction is bounded, so the contact wins calmly
        const double maxDv = settings_.maxFollowCorrection;
        const double maxDw = settings_.maxFollowCorrection / 0.02;  // as at 2 cm from the centre
        if (dv.norm() > maxDv) dv *= maxDv / dv.norm();
        if (dw.norm() > maxDw) dw *= maxDw / dw.norm();
    }
    physics_.setVelocity(part.id, targetVelocity + dv, targetSpin + dw);
}

void Simulation::afterStep(Part& part, double dt) {
    // after the step the part and the hand are at the same instant: compare them
    const bool rigid = part.status.state == GraspState::Bound;
    const Pose current = physics_.pose(part.id);
    for (Side s : kSides) {
        const int i = sideIndex(s);
        if (!part.status.heldBy[i]) continue;
        const Pose relative = compose(inverse(anchor(s)), current);
        metrics_.maxSlip =
            std::max(metrics_.maxSlip, (relative.position - part.slipReference[i]).norm());
        // the offset follows what the fingers did to the part (rolled, turned it): it is not
        // simply parented to the hand
        if (!rigid && settings_.method == InteractionMethod::Ours) {
            Pose adapted = interpolate(part.offset[i], relative, settings_.offsetAdaptRate * dt);
            // the grip may turn a part, but slowly: an offset that followed any spin would let
            // contact torques spin a small part up without limit
            const double turned = part.offset[i].rotation.angularDistance(adapted.rotation);
            const double allowed = settings_.maxOffsetTurnRate * dt;
            if (turned > allowed) {
                adapted.rotation =
                    part.offset[i].rotation.slerp(allowed / turned, adapted.rotation);
            }
            part.offset[i] = adapted;
        }
    }
}

void Simulation::measure(Part& part, double time) {
    const PartStatus& st = part.status;
    // held: bound or grasped, or gripped by two fingers (or a finger and the palm) of one hand
    // and moving with it
    int gripping = -1;
    const Vec3 partVelocity = st.contacts > 0 ? physics_.linearVelocity(part.id) : Vec3::Zero();
    for (int s = 0; s < 2 && st.contacts > 0; ++s) {
        std::array<bool, kFingerCount + 1> fingers{};
        for (int b = 0; b < kBoneCount; ++b) {
            if (part.bones[s][b].weight > 0.0) fingers[boneFinger(b) + 1] = true;
        }
        // and carried: moving with the hand (two fingers brushing a resting part hold nothing)
        const bool carried =
            partVelocity.norm() > 0.05 &&
            (partVelocity - hands_.hand(kSides[static_cast<std::size_t>(s)]).palmVelocity).norm() <
                0.15;
        if (carried && std::count(fingers.begin(), fingers.end(), true) >= 2) gripping = s;
    }
    if (st.heldBy[0]) gripping = 0;
    if (st.heldBy[1]) gripping = 1;
    if (gripping >= 0) {
        const Grip now = grip(kSides[static_cast<std::size_t>(gripping)]);
        if (!part.held || part.heldSide != gripping) {
            part.held = true;
            part.heldSide = gripping;
            part.heldGrip = now;
        }
        // remember the grip at its tightest while holding
        part.heldGrip.aperture = std::min(part.heldGrip.aperture, now.aperture);
        part.heldGrip.grab = std::max(part.heldGrip.grab, now.grab);
        part.heldGrip.trigger = std::max(part.heldGrip.trigger, now.trigger);
        part.lastHeld = time;
    } else if (part.held && time - part.lastHeld > 0.1) {
        part.held = false;
        // the part left a hand that stays as closed as it was: an accidental drop
        if (!opened(kSides[static_cast<std::size_t>(part.heldSide)], part.heldGrip))
            ++metrics_.drops;
    }

    const bool inContact = st.contacts > 0 || st.heldBy[0] || st.heldBy[1];
    if (inContact) {
        double speed = 0.0;
        for (Side s : kSides) {
            if (part.contactsBySide[sideIndex(s)] > 0 || st.heldBy[sideIndex(s)]) {
                speed = std::max(speed, handSpeed(s));
            }
        }
        if (!part.wasInContact) part.handSpeedInContact = 0.0;
        part.handSpeedInContact = std::max(part.handSpeedInContact, speed);
        part.wasInContact = true;
        part.contactEnded = time;
        part.flingCounted = false;
    } else if (part.wasInContact) {
        if (time - part.contactEnded <= 0.15) {
            // falling is not flying off: count what goes sideways or up
            const Vec3 v = physics_.linearVelocity(part.id);
            const double s =
                std::sqrt(v.x() * v.x() + v.z() * v.z() + std::pow(std::max(v.y(), 0.0), 2));
            const double excess = s - part.handSpeedInContact;
            metrics_.maxExcessSpeed = std::max(metrics_.maxExcessSpeed, excess);
            if (excess > settings_.flingMargin && !part.flingCounted) {
                ++metrics_.flings;
                part.flingCounted = true;
            }
        } else {
            part.wasInContact = false;
        }
    }
}

}  // namespace handson
