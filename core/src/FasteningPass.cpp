#include <handson/core/FasteningPass.h>
#include <handson/core/Hold.h>
#include <handson/core/StepContext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace handson {

namespace {

// rotation sense of tightening about a fastener's +y (its axis toward the head): a right-hand
// thread tightens clockwise seen from the head
double tighteningSense(ThreadHand hand) {
    return hand == ThreadHand::Right ? -1.0 : 1.0;
}

// m a fastener that came free is set off its feature's mouth
constexpr double kThreadClearance = 0.0005;

std::string millimetres(double m) {
    char text[32];
    std::snprintf(text, sizeof text, "%g mm", m * 1000.0);
    return text;
}

}  // namespace

int FasteningPass::addJoint(const StepContext& ctx, PartId fastener, const FastenerSpec& spec,
                            const Pose& feature, PartId carrier) {
    if (fastener < 0 || static_cast<std::size_t>(fastener) >= ctx.parts.size())
        throw std::out_of_range("threaded joint: no part " + std::to_string(fastener));
    const std::string name = ctx.physics.description(fastener).name;
    if (ctx.physics.isStatic(fastener))
        throw std::invalid_argument("threaded joint: the fastener " + name +
                                    " is a fixture; a fastener must be movable");
    if (!(spec.thread.pitch > 0.0) || !(spec.thread.diameter > spec.thread.pitch))
        throw std::invalid_argument("threaded joint " + name +
                                    ": the pitch must be positive and smaller than the diameter");
    if (!(spec.threadLength > 0.0))
        throw std::invalid_argument("threaded joint " + name + ": the thread length must be > 0");
    if (!(spec.runningTorque >= 0.0) || !(spec.seatStiffness > 0.0) ||
        !(spec.breakawayRatio >= 0.0))
        throw std::invalid_argument(
            "threaded joint " + name +
            ": running torque and breakaway ratio must be >= 0, seat stiffness > 0");
    if (!(spec.startAngle > 0.0) || !(spec.captureAngle >= spec.startAngle))
        throw std::invalid_argument("threaded joint " + name +
                                    ": start angle must be > 0 and capture angle >= it");
    for (const Joint& j : joints_) {
        if (j.part == fastener)
            throw std::invalid_argument("threaded joint: " + name + " already has a feature");
    }
    if (carrier >= static_cast<PartId>(ctx.parts.size()) || carrier == fastener)
        throw std::out_of_range("threaded joint " + name + ": no carrier part " +
                                std::to_string(carrier));
    Joint j;
    j.carrier = carrier < 0 ? -1 : carrier;
    j.part = fastener;
    j.spec = spec;
    j.feature = feature;
    joints_.push_back(j);
    return static_cast<int>(joints_.size()) - 1;
}

void FasteningPass::fit(StepContext& ctx, int joint, double torque) {
    Joint& j = joints_.at(static_cast<std::size_t>(joint));
    if (!(torque >= 0.0) || !std::isfinite(torque))
        throw std::invalid_argument("threaded joint " + ctx.physics.description(j.part).name +
                                    ": a fitted torque must be >= 0");
    const Pose pose = ctx.physics.pose(j.part);
    const Vec3 axis = j.feature.rotation * Vec3::UnitY();
    const double sense = tighteningSense(j.spec.thread.hand);
    j.state = ThreadState{};
    j.state.phase = ThreadPhase::Seated;
    j.state.angle =
        j.spec.seatAngle() + std::max(0.0, torque - j.spec.runningTorque) / j.spec.seatStiffness;
    j.state.torque = std::max(torque, j.spec.runningTorque);
    j.state.peakTorque = j.state.torque;
    // where it would have started to end here: at the mouth, turned back by the angle
    const Quat aligned =
        (Quat::FromTwoVectors(pose.rotation * Vec3::UnitY(), axis) * pose.rotation).normalized();
    j.start.rotation =
        (Quat(Eigen::AngleAxisd(-sense * j.state.angle, axis)) * aligned).normalized();
    j.start.position = j.feature.position + axis * j.spec.threadLength;
    j.lastTarget.reset();
    j.holder = -1;
    ctx.physics.setPose(j.part, threadedPose(j.spec, j.start, j.state.angle));
    ctx.physics.setGravityEnabled(j.part, false);
    if (j.carrier >= 0) ctx.physics.setPassThrough(j.part, j.carrier, true);
}

int FasteningPass::addTool(const StepContext& ctx, PartId part, const ToolSpec& spec) {
    if (part < 0 || static_cast<std::size_t>(part) >= ctx.parts.size())
        throw std::out_of_range("tool: no part " + std::to_string(part));
    const std::string name = ctx.physics.description(part).name;
    if (ctx.physics.isStatic(part))
        throw std::invalid_argument("tool " + name + " is a fixture; a tool must be movable");
    if (!(spec.size > 0.0) || !(spec.lever > 0.0))
        throw std::invalid_argument("tool " + name + ": size and lever must be > 0");
    if (spec.kind == ToolKind::TorqueWrench && !(spec.setting > 0.0))
        throw std::invalid_argument("tool " + name + ": a torque wrench's setting must be > 0");
    if (!(spec.driveAxis.norm() > 0.0))
        throw std::invalid_argument("tool " + name + ": its drive axis is zero");
    Tool t;
    t.part = part;
    t.spec = spec;
    t.spec.driveAxis.normalize();
    tools_.push_back(t);
    return static_cast<int>(tools_.size()) - 1;
}

int FasteningPass::jointOf(PartId id) const {
    for (std::size_t j = 0; j < joints_.size(); ++j) {
        if (joints_[j].part == id) return static_cast<int>(j);
    }
    return -1;
}

int FasteningPass::toolOf(PartId id) const {
    for (std::size_t t = 0; t < tools_.size(); ++t) {
        if (tools_[t].part == id) return static_cast<int>(t);
    }
    return -1;
}

std::optional<std::pair<Quat, int>> FasteningPass::holderTarget(const StepContext& ctx,
                                                                PartId part) {
    const PartState& ps = ctx.parts[static_cast<std::size_t>(part)];
    if (!isHeld(ps.status.state)) return std::nullopt;
    for (Side s : kSides) {
        const int i = sideIndex(s);
        if (!ps.status.heldBy[static_cast<std::size_t>(i)]) continue;
        const Pose target =
            compose(holdAnchor(ctx, ps, s), ps.hold.offset[static_cast<std::size_t>(i)]);
        return std::make_pair(target.rotation, i);
    }
    return std::nullopt;
}

void FasteningPass::takeHoldHere(StepContext& ctx, PartId part, const Pose& pose) {
    PartState& ps = ctx.parts[static_cast<std::size_t>(part)];
    if (!isHeld(ps.status.state)) return;
    for (Side s : kSides) {
        const auto i = static_cast<std::size_t>(sideIndex(s));
        if (!ps.status.heldBy[i]) continue;
        ps.hold.offset[i] = compose(inverse(holdAnchor(ctx, ps, s)), pose);
    }
    ps.hold.previousTarget.reset();
}

double FasteningPass::commandedTurn(const StepContext& ctx, PartId part, const Vec3& axis,
                                    ThreadHand hand, std::optional<Quat>& last, int& holder) {
    const auto target = holderTarget(ctx, part);
    if (!target) {
        last.reset();
        holder = -1;
        return 0.0;
    }
    if (!last || holder != target->second) {
        // a new grip: it turns from here on
        last = target->first;
        holder = target->second;
        return 0.0;
    }
    const double twist = twistAngle(*last, target->first, axis);
    last = target->first;
    return tighteningSense(hand) * twist;
}

void FasteningPass::updateTools(StepContext& ctx, double time) {
    for (std::size_t ti = 0; ti < tools_.size(); ++ti) {
        Tool& t = tools_[ti];
        const bool held = isHeld(ctx.parts[static_cast<std::size_t>(t.part)].status.state);
        if (t.joint >= 0) {
            bool off = !held;
            if (held) {
                // pulled off the head: its holder's grip wants it elsewhere than on the head
                // along the fastener's axis (the grip is taken anew on the head each substep:
                // what it wants beyond is this substep's pull; across the axis the hand swings
                // the tool round the head, which is the turning, not a pull off it: summed, a
                // 60 degree swing of a 115 mm lever took a torque wrench off at 3.9 N·m)
                const PartState& ps = ctx.parts[static_cast<std::size_t>(t.part)];
                const Vec3 axis =
                    ctx.physics.pose(joints_[static_cast<std::size_t>(t.joint)].part).rotation *
                    Vec3::UnitY();
                for (Side s : kSides) {
                    const auto i = static_cast<std::size_t>(sideIndex(s));
                    if (!ps.status.heldBy[i]) continue;
                    const Vec3 wanted = compose(holdAnchor(ctx, ps, s), ps.hold.offset[i]).position;
                    // (away from the head only: a hand still coming down as the socket went
                    // on pushes it on, which does not count toward a later pull)
                    const double forget = std::exp(-ctx.settings.substep / 1.0);
                    t.pull = axis * std::max(0.0, axis.dot(forget * t.pull) +
                                                      axis.dot(wanted - t.placed.position));
                    break;
                }
                off = t.pull.norm() > settings_.toolLeaveDistance;
                if (off) {
                    // pulled off: it comes away with the hand as the hand held it before the
                    // head kept it back (its grip was taken anew on the head each substep)
                    PartState& taken = ctx.parts[static_cast<std::size_t>(t.part)];
                    for (Side s : kSides) {
                        const auto i = static_cast<std::size_t>(sideIndex(s));
                        if (!taken.status.heldBy[i]) continue;
                        taken.hold.offset[i].position +=
                            holdAnchor(ctx, taken, s).rotation.conjugate() * t.pull;
                    }
                }
            }
            if (off) {
                t.cameOff = t.joint;
                ctx.physics.setPassThrough(t.part, joints_[static_cast<std::size_t>(t.joint)].part,
                                           false);
                joints_[static_cast<std::size_t>(t.joint)].tool = -1;
                record({FasteningEvent::Kind::ToolOff, time, t.joint, static_cast<int>(ti),
                        joints_[static_cast<std::size_t>(t.joint)].state.torque, ""});
                t.joint = -1;
                t.lastTarget.reset();
                t.holder = -1;
            }
            continue;
        }
        if (!held) continue;
        const Pose toolPose = ctx.physics.pose(t.part);
        const Vec3 drive = toolPose.toTransform() * t.spec.drivePoint;
        const Vec3 driveAxis = toolPose.rotation * t.spec.driveAxis;
        for (std::size_t ji = 0; ji < joints_.size(); ++ji) {
            Joint& j = joints_[ji];
            const Pose fp = ctx.physics.pose(j.part);
            const Vec3 head = fp.toTransform() * j.spec.drivePoint;
            const Vec3 axis = fp.rotation * Vec3::UnitY();
            const double distance = (drive - head).norm();
            if (distance > 3.0 * settings_.toolEngageDistance) {
                if (t.wrongOn == static_cast<int>(ji)) t.wrongOn = -1;
                if (t.cameOff == static_cast<int>(ji)) t.cameOff = -1;
            }
            if (j.tool >= 0 || t.cameOff == static_cast<int>(ji) ||
                distance > settings_.toolEngageDistance)
                continue;
            const double angle = std::acos(std::clamp(driveAxis.dot(-axis), -1.0, 1.0));
            if (angle > settings_.toolEngageAngle) continue;
            if (!toolFits(t.spec, j.spec)) {
                if (t.wrongOn != static_cast<int>(ji)) {
                    t.wrongOn = static_cast<int>(ji);
                    record({FasteningEvent::Kind::WrongTool, time, static_cast<int>(ji),
                            static_cast<int>(ti), j.state.torque,
                            "a " + millimetres(t.spec.size) + " " +
                                std::string(driveName(t.spec.drive)) + " " +
                                std::string(toolKindName(t.spec.kind)) + " does not fit the " +
                                millimetres(j.spec.driveSize) + " " +
                                std::string(driveName(j.spec.drive)) + " of " +
                                ctx.physics.description(j.part).name});
                }
                continue;
            }
            // on: the drive centred on the head, its axis along the fastener's; along the axis
            // it stays where the hand brought it, the socket part way on (pulled down onto the
            // head, a tool held by its handle's sides slid out of the pads: a 0.8 kg wrench
            // was let go as it went on 10 mm above its seat)
            Pose snapped = toolPose;
            snapped.rotation =
                (Quat::FromTwoVectors(driveAxis, -axis) * toolPose.rotation).normalized();
            const double standoff =
                std::clamp(axis.dot(drive - head), 0.0, settings_.toolEngageDistance);
            snapped.position = head + axis * standoff - snapped.rotation * t.spec.drivePoint;
            t.onFastener = compose(inverse(fp), snapped);
            t.extra = 0.0;
            t.joint = static_cast<int>(ji);
            t.lastTarget.reset();
            t.holder = -1;
            t.clicked = false;
            t.pull = Vec3::Zero();
            j.tool = static_cast<int>(ti);
            t.placed = snapped;
            ctx.physics.setPose(t.part, snapped);
            ctx.physics.setPassThrough(t.part, j.part, true);  // the socket round the head
            takeHoldHere(ctx, t.part, snapped);
            record({FasteningEvent::Kind::ToolOn, time, static_cast<int>(ji), static_cast<int>(ti),
                    j.state.torque, ""});
            break;
        }
    }
}

void FasteningPass::update(StepContext& ctx, double time) {
    if (joints_.empty()) return;
    updateTools(ctx, time);
    for (std::size_t ji = 0; ji < joints_.size(); ++ji) {
        Joint& j = joints_[ji];
        const Pose pose = ctx.physics.pose(j.part);
        const Vec3 axis = pose.rotation * Vec3::UnitY();
        const ThreadHand hand = j.spec.thread.hand;
        Tool* tool = j.tool >= 0 ? &tools_[static_cast<std::size_t>(j.tool)] : nullptr;
        double toolTurn = 0.0;  // tightening-positive turn the tool's holder asked for
        double turn = 0.0;      // ... asked of the fastener
        double available = 0.0;
        if (tool) {
            toolTurn = commandedTurn(ctx, tool->part, axis, hand, tool->lastTarget, tool->holder);
            turn = toolTurn;
            // a ratchet (and a click-type torque wrench, a ratchet too) drives one way and
            // freewheels back
            const bool ratchets =
                tool->spec.kind == ToolKind::Ratchet || tool->spec.kind == ToolKind::TorqueWrench;
            if (ratchets && turn != 0.0 && (turn > 0.0) != tool->spec.ratchetTightens) turn = 0.0;
            available =
                toolTorqueLimit(tool->spec, settings_.handForce, settings_.screwdriverTorque);
        } else {
            turn = commandedTurn(ctx, j.part, axis, hand, j.lastTarget, j.holder);
            available = settings_.fingerTightTorque;
        }
        if (j.state.phase == ThreadPhase::Free) {
            if (!(turn > 0.0)) continue;
            const ThreadApproach a = threadApproach(pose, j.feature);
            bool crooked = false;
            if (!canStart(j.spec, a, &crooked)) continue;
            const Vec3 featureAxis = j.feature.rotation * Vec3::UnitY();
            j.start = pose;
            if (!crooked) {
                j.start.rotation =
                    (Quat::FromTwoVectors(axis, featureAxis) * pose.rotation).normalized();
                j.start.position = j.feature.position + featureAxis * j.spec.threadLength;
            }
            j.state = ThreadState{};
            j.state.phase = crooked ? ThreadPhase::CrossThreaded : ThreadPhase::Running;
            ctx.physics.setGravityEnabled(j.part, false);
            if (j.carrier >= 0) ctx.physics.setPassThrough(j.part, j.carrier, true);
            char detail[64];
            std::snprintf(detail, sizeof detail, "%.1f degrees off its axis", radToDeg(a.tilt));
            record({crooked ? FasteningEvent::Kind::CrossThreaded : FasteningEvent::Kind::Started,
                    time, static_cast<int>(ji), tool ? j.tool : -1, 0.0, detail});
        }
        // what loosened it is what broke it loose (a bolt broken loose with the ratchet and spun
        // out by hand was undone with the ratchet); one never tightened, what turned it back
        const auto tight = [&] {
            return !j.state.brokenAway && j.state.peakTorque > j.spec.runningTorque + 1e-9;
        };
        const bool tightBefore = tight();
        const TurnResult r = turnThread(j.spec, j.state, turn, available);
        const std::optional<ToolKind> by =
            tool ? std::optional<ToolKind>(tool->spec.kind) : std::nullopt;
        if (r.turned > 0.0) {
            j.tightenedWith = by;
            if (!by) j.tightenedByHand = true;
        }
        if (r.turned < 0.0 && (tightBefore || !j.brokeLoose)) {
            j.loosenedWith = by;
            j.brokeLoose = tightBefore;
        }
        if (tight()) j.brokeLoose = false;  // tight again: what loosens it next breaks it
        if (r.seated) {
            record({FasteningEvent::Kind::Seated, time, static_cast<int>(ji), tool ? j.tool : -1,
                    j.state.torque, ""});
        }
        const Pose now = threadedPose(j.spec, j.start, j.state.angle);
        ctx.physics.setPose(j.part, now);  // on its helix, whatever pushed it
        takeHoldHere(ctx, j.part, now);
        if (j.lastTarget) j.lastTarget = now.rotation;
        if (tool) {
            const double sense = tighteningSense(hand);
            // what the tool turned beyond the fastener: a ratchet's freewheel, a torque wrench
            // breaking past its setting; a spanner or a screwdriver turns only with the head
            const bool slips =
                tool->spec.kind == ToolKind::Ratchet || tool->spec.kind == ToolKind::TorqueWrench;
            if (slips) tool->extra += sense * (toolTurn - r.turned);
            if (tool->spec.kind == ToolKind::TorqueWrench) {
                if (toolTurn < 0.0) tool->clicked = false;
                if (toolTurn > 0.0 && r.stalled &&
                    j.state.torque >= tool->spec.setting * (1.0 - 1e-9) && !tool->clicked) {
                    tool->clicked = true;
                    record({FasteningEvent::Kind::Click, time, static_cast<int>(ji), j.tool,
                            j.state.torque, ""});
                }
            }
            const Pose turned{Vec3::Zero(), Quat(Eigen::AngleAxisd(tool->extra, Vec3::UnitY()))};
            const Pose toolPose = compose(now, compose(turned, tool->onFastener));
            tool->placed = toolPose;
            ctx.physics.setPose(tool->part, toolPose);
            takeHoldHere(ctx, tool->part, toolPose);
            if (tool->lastTarget) tool->lastTarget = toolPose.rotation;
        }
        if (r.cameFree) {
            record({FasteningEvent::Kind::CameFree, time, static_cast<int>(ji), tool ? j.tool : -1,
                    0.0, ""});
            // off its thread's first flank: clear of the part its thread is cut in (at the
            // mouth it touched it, and the contact as it came back shoved the hand's grip)
            Pose clear = now;
            clear.position += axis * kThreadClearance;
            ctx.physics.setPose(j.part, clear);
            takeHoldHere(ctx, j.part, clear);
            if (!isHeld(ctx.parts[static_cast<std::size_t>(j.part)].status.state))
                ctx.physics.setGravityEnabled(j.part, true);
            if (j.carrier >= 0) ctx.physics.setPassThrough(j.part, j.carrier, false);
            if (tool) {
                ctx.physics.setPassThrough(tool->part, j.part, false);
                record(
                    {FasteningEvent::Kind::ToolOff, time, static_cast<int>(ji), j.tool, 0.0, ""});
                tool->joint = -1;
                tool->lastTarget.reset();
                j.tool = -1;
            }
        }
    }
}

}  // namespace handson
