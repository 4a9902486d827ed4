#include <handson/core/TaskRunner.h>

#include <cstdio>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <tuple>

namespace handson {

std::string_view taskEventName(TaskEvent::Kind k) {
    constexpr std::array<std::string_view, 16> names = {
        "step_done", "grasp",       "release",    "snap",           "drop",           "wrong_order",
        "succeeded", "failed",      "floor",      "thread_started", "cross_threaded", "seated",
        "click",     "over_torque", "wrong_tool", "came_free"};
    return names[static_cast<std::size_t>(k)];
}

std::string_view stepActionName(StepAction a) {
    switch (a) {
        case StepAction::Place:
            return "place";
        case StepAction::Remove:
            return "remove";
        case StepAction::Thread:
            return "thread";
        case StepAction::Tighten:
            return "tighten";
        case StepAction::Loosen:
            return "loosen";
    }
    return "place";
}

namespace {

bool fastening(StepAction a) {
    return a == StepAction::Thread || a == StepAction::Tighten || a == StepAction::Loosen;
}

std::string newtonMetres(double t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f N·m", t);
    return text;
}

std::string toolName(const std::optional<ToolKind>& k) {
    return k ? std::string(toolKindName(*k)) : std::string("the hand");
}

}  // namespace

TaskRunner::TaskRunner(Task task, const std::vector<Target>& targets,
                       std::map<std::string, PartId> parts, const Simulation& sim,
                       TaskSettings settings)
    : task_(std::move(task)), parts_(std::move(parts)), settings_(settings) {
    for (const Target& t : targets)
        targets_[t.id] = t;
    for (const TaskStep& s : task_.steps) {
        if (!parts_.count(s.part)) {
            throw std::invalid_argument("task " + task_.id + ": step " + s.id + " names part '" +
                                        s.part + "', which the scene does not have");
        }
        if (s.action == StepAction::Place && !targets_.count(s.target)) {
            throw std::invalid_argument("task " + task_.id + ": step " + s.id + " names target '" +
                                        s.target + "', which the scene does not have");
        }
        if (fastening(s.action) && sim.fastening().jointOf(parts_.at(s.part)) < 0) {
            throw std::invalid_argument("task " + task_.id + ": step " + s.id + " (" +
                                        std::string(stepActionName(s.action)) + ") names part '" +
                                        s.part + "', which has no thread");
        }
        if (s.action == StepAction::Tighten && !(s.torque > 0.0)) {
            throw std::invalid_argument("task " + task_.id + ": step " + s.id +
                                        " (tighten) needs a torque > 0");
        }
    }
    wasThreaded_.assign(task_.steps.size(), false);
    wrongToolLatched_.assign(task_.steps.size(), false);
    fasteningSeen_ = sim.fastening().events().size();
    progress_.resize(task_.steps.size());
    goalSince_.assign(task_.steps.size(), -1.0);
    goalPose_.assign(task_.steps.size(), Pose{});
    wrongOrderLatched_.assign(task_.steps.size(), false);
    for (const auto& [name, id] : parts_) {
        start_[id] = sim.physics().pose(id).position;
        lastState_[id] = sim.status(id).state;
    }
    startTime_ = sim.time();
    startDrops_ = sim.metrics().drops;
    for (std::size_t i = 0; i < task_.steps.size(); ++i) {
        progress_[i].availableAt = available(i) ? 0.0 : -1.0;
        progress_[i].fastening = fastening(task_.steps[i].action);
        // a part that starts where a later step wants it (a bolt still in its hole) has made no
        // wrong-order attempt: only arriving there does
        const TaskStep& s = task_.steps[i];
        if (s.action == StepAction::Place) {
            wrongOrderLatched_[i] =
                inTolerance(sim.physics().pose(parts_.at(s.part)), targets_.at(s.target));
        }
    }
}

std::pair<double, double> TaskRunner::offTarget(const Pose& part, const Target& target) {
    const double distance = (part.position - target.pose.position).norm();
    double angle = 0.0;
    if (target.insertionAxis) {
        // along an insertion axis only the axis matters (a bolt may turn in its hole)
        const Vec3 a = part.rotation * Vec3::UnitY();
        const Vec3 b = target.pose.rotation * Vec3::UnitY();
        angle = std::acos(std::clamp(a.dot(b), -1.0, 1.0));
    } else {
        angle = part.rotation.angularDistance(target.pose.rotation);
    }
    return {distance, angle};
}

namespace {

bool within(const std::pair<double, double>& off, const Target& target) {
    return off.first <= target.positionTolerance &&
           (!target.angleTolerance || off.second <= *target.angleTolerance);
}

}  // namespace

bool TaskRunner::inTolerance(const Pose& part, const Target& target) {
    return within(offTarget(part, target), target);
}

bool TaskRunner::available(std::size_t step) const {
    for (const std::string& before : task_.steps[step].after) {
        for (std::size_t j = 0; j < task_.steps.size(); ++j) {
            if (task_.steps[j].id == before && !progress_[j].done) return false;
        }
    }
    return true;
}

int TaskRunner::currentStep() const {
    for (std::size_t i = 0; i < task_.steps.size(); ++i) {
        if (!progress_[i].done && available(i)) return static_cast<int>(i);
    }
    return -1;
}

int TaskRunner::stepsDone() const {
    return static_cast<int>(std::count_if(progress_.begin(), progress_.end(),
                                          [](const StepProgress& p) { return p.done; }));
}

void TaskRunner::record(TaskEvent e) {
    pending_.push_back(e);
    all_.push_back(std::move(e));
}

std::vector<TaskEvent> TaskRunner::takeEvents() {
    std::vector<TaskEvent> out;
    out.swap(pending_);
    return out;
}

void TaskRunner::update(Simulation& sim) {
    if (outcome_ != TaskOutcome::Running) return;
    elapsed_ = sim.time() - startTime_;
    const double t = elapsed_;

    // grasp, release and drop events of the task's parts
    for (const auto& [name, id] : parts_) {
        const GraspState now = sim.status(id).state;
        const GraspState before = lastState_[id];
        const bool heldNow = isHeld(now);
        const bool heldBefore = isHeld(before);
        if (heldNow && !heldBefore) record({TaskEvent::Kind::Grasp, t, "", name, ""});
        if (!heldNow && heldBefore) record({TaskEvent::Kind::Release, t, "", name, ""});
        lastState_[id] = now;
    }
    // a part that fell off onto the floor: where it lies, once a fall
    for (const auto& [name, id] : parts_) {
        const bool down = sim.physics().onFloor(id);
        if (down && !onFloor_[id]) {
            const Vec3 p = sim.physics().pose(id).position;
            char where[96];
            std::snprintf(where, sizeof where, "on the floor at x %.2f m, z %.2f m", p.x(), p.z());
            record({TaskEvent::Kind::Floor, t, "", name, where});
        }
        onFloor_[id] = down;
    }
    // what the threads did, as task events on their parts
    const std::vector<FasteningEvent>& fe = sim.fastening().events();
    for (; fasteningSeen_ < fe.size(); ++fasteningSeen_) {
        const FasteningEvent& e = fe[fasteningSeen_];
        const PartId id = sim.fastening().fastener(e.joint);
        std::string name;
        for (const auto& [n, p] : parts_) {
            if (p == id) name = n;
        }
        if (name.empty()) continue;  // not one of this task's parts
        const std::string by =
            e.tool >= 0
                ? " with the " + std::string(toolKindName(sim.fastening().toolSpec(e.tool).kind))
                : "";
        switch (e.kind) {
            case FasteningEvent::Kind::Started:
                record({TaskEvent::Kind::ThreadStarted, t, "", name, e.detail + by});
                break;
            case FasteningEvent::Kind::CrossThreaded:
                record({TaskEvent::Kind::CrossThreaded, t, "", name, e.detail + by});
                break;
            case FasteningEvent::Kind::Seated:
                record({TaskEvent::Kind::Seated, t, "", name, newtonMetres(e.torque) + by});
                break;
            case FasteningEvent::Kind::Click:
                record({TaskEvent::Kind::Click, t, "", name, "at " + newtonMetres(e.torque) + by});
                break;
            case FasteningEvent::Kind::WrongTool:
                record({TaskEvent::Kind::WrongTool, t, "", name, e.detail});
                break;
            case FasteningEvent::Kind::CameFree:
                record({TaskEvent::Kind::CameFree, t, "", name, by.empty() ? "" : by.substr(1)});
                break;
            case FasteningEvent::Kind::ToolOn:
            case FasteningEvent::Kind::ToolOff:
                break;
        }
    }
    const long drops = sim.metrics().drops - startDrops_;
    for (; drops_ < drops; ++drops_)
        record({TaskEvent::Kind::Drop, t, "", "", "a held part fell"});

    for (std::size_t i = 0; i < task_.steps.size(); ++i) {
        if (progress_[i].done) continue;
        const TaskStep& step = task_.steps[i];
        const PartId id = parts_.at(step.part);
        const Pose pose = sim.physics().pose(id);
        const GraspState state = sim.status(id).state;
        const bool released = !isHeld(state);
        bool goal = false;
        bool there = false;  // at the goal, held or not, moving or not
        if (fastening(step.action)) {
            const int joint = sim.fastening().jointOf(id);
            const ThreadState& th = sim.fastening().thread(joint);
            progress_[i].torque = th.peakTorque;
            progress_[i].turns = th.turns();
            if (th.phase != ThreadPhase::Free) wasThreaded_[i] = true;
            if (step.action == StepAction::Thread) {
                goal = th.phase == ThreadPhase::Seated && sim.fastening().tightened(joint);
            } else if (step.action == StepAction::Tighten) {
                const double lo = step.torque * (1.0 - step.torqueTolerance);
                const double hi = step.torque * (1.0 + step.torqueTolerance);
                if (th.peakTorque > hi && !progress_[i].overTorque && available(i)) {
                    progress_[i].overTorque = true;
                    record(
                        {TaskEvent::Kind::OverTorque, t, step.id, step.part,
                         newtonMetres(th.peakTorque) + ", asked " + newtonMetres(step.torque) +
                             " within " +
                             std::to_string(static_cast<int>(step.torqueTolerance * 100.0 + 0.5)) +
                             " %"});
                }
                const bool rightTool =
                    !step.tool || sim.fastening().tightenedWith(joint) == step.tool;
                // done once the hand or the tool has left it (it is not being turned on)
                const bool leftAlone = !isHeld(state) && sim.fastening().jointTool(joint) < 0;
                // tightened in the trial: a bolt in service is not done by standing there
                const bool tightened = sim.fastening().tightened(joint);
                goal = th.phase == ThreadPhase::Seated && th.peakTorque >= lo &&
                       th.peakTorque <= hi && rightTool && leftAlone && tightened;
                if (th.phase == ThreadPhase::Seated && th.peakTorque >= lo && !rightTool &&
                    tightened && !wrongToolLatched_[i]) {
                    wrongToolLatched_[i] = true;
                    record({TaskEvent::Kind::WrongTool, t, step.id, step.part,
                            "tightened with " + toolName(sim.fastening().tightenedWith(joint)) +
                                "; the step asks the " + toolName(step.tool)});
                }
            } else {  // Loosen: out of its thread and away
                const bool rightTool =
                    !step.tool || sim.fastening().loosenedWith(joint) == step.tool;
                goal = wasThreaded_[i] && th.phase == ThreadPhase::Free && rightTool &&
                       (pose.position - start_[id]).norm() > step.removeDistance;
            }
            there = goal;
        } else if (step.action == StepAction::Remove) {
            goal = (pose.position - start_[id]).norm() > step.removeDistance;
            there = goal;
        } else {
            const Target& target = targets_.at(step.target);
            // at rest: slow, and (below) staying put for restSeconds; a part that only trembles
            // in place (contact jitter) is at rest too
            const bool atRest = sim.physics().linearVelocity(id).norm() < settings_.restSpeed;
            const std::pair<double, double> off = offTarget(pose, target);
            std::tie(progress_[i].offBy, progress_[i].offByAngle) = off;
            const bool in = within(off, target);
            const bool locked = sim.physics().isLocked(id);
            there = in || locked;
            if (in && released && target.snap && !locked && available(i)) {
                sim.physics().lock(id, target.pose);  // slides into the exact pose and stays
                record({TaskEvent::Kind::Snap, t, step.id, step.part, "into " + target.id});
            }
            const bool lockedNow = sim.physics().isLocked(id);
            goal = (in || lockedNow) && released && (atRest || lockedNow);
        }
        if (!there) wrongOrderLatched_[i] = false;  // it left: arriving again is a new attempt
        if (!goal) {
            goalSince_[i] = -1.0;
            continue;
        }
        if (!available(i)) {
            if (!wrongOrderLatched_[i]) {
                wrongOrderLatched_[i] = true;
                ++progress_[i].wrongOrder;
                ++wrongOrder_;
                record({TaskEvent::Kind::WrongOrder, t, step.id, step.part,
                        "done before the steps it comes after"});
            }
            continue;
        }
        if (goalSince_[i] >= 0.0 &&
            ((pose.position - goalPose_[i].position).norm() > settings_.restDrift ||
             pose.rotation.angularDistance(goalPose_[i].rotation) > settings_.restTurn)) {
            goalSince_[i] = -1.0;  // it moved on: wait again
        }
        if (goalSince_[i] < 0.0) {
            goalSince_[i] = t;
            goalPose_[i] = pose;
        }
        // (a fastening step is done the moment its thread says so)
        const double hold = step.action == StepAction::Place ? settings_.restSeconds : 0.0;
        if (t - goalSince_[i] + 1e-9 < hold) continue;
        progress_[i].done = true;
        progress_[i].doneAt = t;
        record({TaskEvent::Kind::StepDone, t, step.id, step.part, step.instruction});
        for (std::size_t j = 0; j < task_.steps.size(); ++j) {
            if (!progress_[j].done && available(j) && progress_[j].availableAt < 0.0) {
                progress_[j].availableAt = t;
            }
        }
    }
    if (stepsDone() == static_cast<int>(task_.steps.size())) {
        outcome_ = TaskOutcome::Succeeded;
        completed_ = t;
        record({TaskEvent::Kind::Succeeded, t, "", "", task_.title});
    } else if (t > task_.timeLimit) {
        outcome_ = TaskOutcome::Failed;
        record({TaskEvent::Kind::Failed, t, "", "",
                "the time limit of " + std::to_string(static_cast<int>(task_.timeLimit)) +
                    " s ran out with " + std::to_string(stepsDone()) + " of " +
                    std::to_string(task_.steps.size()) + " steps done"});
    }
}

}  // namespace handson
