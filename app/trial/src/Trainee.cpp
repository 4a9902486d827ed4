#include <handson/core/HandPoser.h>
#include <handson/core/TaskRunner.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/Seeds.h>
#include <handson/trial/Trainee.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

namespace handson {
namespace {

// how far (m) the part may drift in the palm's frame while carried before the trainee sees
// that it does not move with the hand
constexpr double kLeftBehind = 0.03;
// s after the fingers closed before the trainee judges whether the part follows (it has
// begun to lift by then)
constexpr double kJudgeAfter = 0.3;
constexpr double kFumbleSeconds = 0.15;
// m the part rises with the hand before the trainee looks where it sits in the hand (re-aim)
constexpr double kLifted = 0.005;
// s the trainee waits after its last move for the task to end
constexpr double kAfterLastMove = 3.0;

// A move: the actions from a reach to the release that ends it, or actions outside any reach
// (waits, poses) played as they are.
struct Move {
    std::vector<ScriptAction> actions;
    std::string part;  // the part it takes; empty: no part
};

std::vector<Move> movesOf(const std::vector<ScriptAction>& actions) {
    std::vector<Move> out;
    Move current;
    bool open = false;  // a reach begun, its release not yet met
    const auto flush = [&] {
        if (!current.actions.empty()) out.push_back(current);
        current = Move{};
    };
    for (const ScriptAction& a : actions) {
        if (a.kind == ScriptAction::Kind::Reach && !open) {
            flush();
            current.part = a.part;
            open = true;
        }
        current.actions.push_back(a);
        if (a.kind == ScriptAction::Kind::Release && open) {
            open = false;
            flush();
        }
    }
    flush();
    return out;
}

// Holds the keys from key `at` on `seconds` later, the hand still at key `at - 1` meanwhile.
void dwellBefore(std::vector<MotionKey>& keys, std::size_t at, double seconds) {
    if (seconds <= 0.0 || at == 0 || at >= keys.size()) return;
    MotionKey still = keys[at - 1];
    still.time += seconds;
    still.travel = false;
    for (std::size_t i = at; i < keys.size(); ++i)
        keys[i].time += seconds;
    keys.insert(keys.begin() + static_cast<std::ptrdiff_t>(at), still);
}

// The motor model's dwells put into one hand's keys: after the fingers closed on the part
// (the first key holding) and before they open at the goal (the first key after not holding).
void addDwells(std::vector<MotionKey>& keys, const MotorModel& motor) {
    for (std::size_t i = 1; i < keys.size(); ++i) {
        if (keys[i].holding && !keys[i - 1].holding) {
            dwellBefore(keys, i + 1, motor.graspDwell);
            i += 1;
        } else if (!keys[i].holding && keys[i - 1].holding) {
            dwellBefore(keys, i, motor.releaseDwell);
            i += 1;
        }
    }
}

// m from the shoulder to where the controller's hand points its ray from (the arm out, not
// leaning)
constexpr double kRayArm = 0.55;
// m: no larger a part turns in the fingers (a screw, a nut, a plug; not a block)
constexpr double kFingerTurnSize = 0.06;
// a turn of this little (rad) counts as none
constexpr double kNoTurn = 1e-3;

// The twist about the vertical of rotation `q` (rad).
double yawOf(const Quat& q) {
    const Vec3 x = q * Vec3::UnitX();
    return std::atan2(-x.z(), x.x());
}

// What one attempt of a move became under the motor model.
struct Adapted {
    bool turnLimited = false;  // its carry turns the part only as far as a grasp turns
    int steps = 0;             // steps in and back
    bool ray = false;          // the controller's ray takes the part
};

// The motor model put into one move's actions, seen against where the parts lie now:
// - a part or target out of reach: a hand steps in before it reaches (and back when it is
//   done), the controller's ray takes a far part from where its arm reaches;
// - a carry that turns the part more than a grasp turns: the fingers turn a small pinched part
//   (at a cost in time), else the carry turns it as far as a grasp turns and sets it down;
// - a grip across a direction the script fixed turns with the part (a part set down turned,
//   or dropped, is taken across its own width again).
Adapted adaptMove(std::vector<ScriptAction>& actions, SceneDescription& now,
                  const SceneDescription& declared, const SceneInstance& instance,
                  const TaskScriptFile& script, const MotorModel& motor) {
    Adapted out;
    const auto reachAt = std::find_if(actions.begin(), actions.end(), [](const ScriptAction& a) {
        return a.kind == ScriptAction::Kind::Reach;
    });
    if (reachAt == actions.end()) return out;
    ScriptAction& reach = *reachAt;
    const SceneObject* part = now.part(reach.part);
    const SceneObject* was = declared.part(reach.part);
    if (!part || !was) return out;
    const bool both = script.twoHands && (!reach.hand || *reach.hand == ScriptHand::Both);
    std::optional<Side> side;
    if (!both) {
        side = script.twoHands ? (*reach.hand == ScriptHand::Left ? Side::Left : Side::Right)
                               : script.side;
    }
    const Vec3 shoulder = traineeShoulder(now, side);
    const Vec3 at = part->pose.position;
    const bool partFar = (at - shoulder).norm() > motor.reach;
    const auto carryAt = std::find_if(actions.begin(), actions.end(), [](const ScriptAction& a) {
        return a.kind == ScriptAction::Kind::Carry;
    });
    Target* target = nullptr;
    if (carryAt != actions.end()) {
        for (Target& t : now.targets) {
            if (t.id == carryAt->target) target = &t;
        }
    }
    const bool targetFar = target && (target->pose.position - shoulder).norm() > motor.reach;

    // the grip turned with the part about the vertical: across the direction the script fixed,
    // or else across the part's own narrower width as it was declared (the compiler's default,
    // across the narrower extent of its bounds as it lies now, would pinch a long part set
    // down turned across its length: a 32 cm rod at 100 degrees was 72 mm across the bench's x)
    const double yaw = yawOf(part->pose.rotation * was->pose.rotation.conjugate());
    if (std::abs(yaw) > degToRad(1.0) && !reach.power) {
        const Quat turn(Eigen::AngleAxisd(yaw, Vec3::UnitY()));
        if (reach.across || reach.acrossAxis) {
            const Vec3 axis = reach.acrossAxis       ? *reach.acrossAxis
                              : *reach.across == 'x' ? Vec3(Vec3::UnitX())
                                                     : Vec3(Vec3::UnitZ());
            reach.acrossAxis = turn * axis;
            reach.across.reset();
        } else if (!reach.palmFacing) {
            const Eigen::AlignedBox3d local = instance.part(reach.part).asset->mesh.bounds();
            Eigen::AlignedBox3d asDeclared;
            for (int corner = 0; corner < 8; ++corner)
                asDeclared.extend(
                    was->pose.rotation *
                    local.corner(static_cast<Eigen::AlignedBox3d::CornerType>(corner)));
            const Vec3 size = asDeclared.sizes();
            const bool acrossX = size.x() <= size.z();
            reach.acrossAxis = turn * (acrossX ? Vec3(Vec3::UnitX()) : Vec3(Vec3::UnitZ()));
            if (!reach.gripWidth) reach.gripWidth = acrossX ? size.x() : size.z();
        }
    }

    // a part lying tipped over (knocked down, dropped) is not pinched as deep below its top as
    // the script pinches it standing: the default depth (half its height, at most 2 cm)
    const Vec3 up = part->pose.rotation * Vec3::UnitY(), upWas = was->pose.rotation * Vec3::UnitY();
    if (reach.depth && up.dot(upWas) < std::cos(degToRad(30.0))) reach.depth.reset();

    // the turn the carry needs (as far as the target asks: a target of any orientation none,
    // one with an insertion axis the axis lined up, the twist about it free), and whether one
    // grasp gives it; the move is compiled against the target turned so
    if (carryAt != actions.end() && target) {
        // (the angle as the task runner judges it)
        const double need =
            target->angleTolerance ? TaskRunner::offTarget(part->pose, *target).second : 0.0;
        Quat wanted = part->pose.rotation;
        if (target->angleTolerance && target->insertionAxis) {
            wanted = (Quat::FromTwoVectors(part->pose.rotation * Vec3::UnitY(),
                                           target->pose.rotation * Vec3::UnitY()) *
                      part->pose.rotation)
                         .normalized();
        } else if (target->angleTolerance) {
            wanted = target->pose.rotation;
        }
        target->pose.rotation = wanted;
        if (need > motor.wristTurn + kNoTurn) {
            const double size = instance.part(reach.part).asset->mesh.bounds().sizes().maxCoeff();
            if (motor.inHandTurning && !reach.power && !both && size <= kFingerTurnSize) {
                carryAt->extraSeconds += (need - motor.wristTurn) / motor.inHandRate;
            } else {
                carryAt->maxTurn = motor.wristTurn;
                out.turnLimited = true;
            }
        }
    }

    // out of reach
    if (partFar && motor.rayGrab && !both) {
        reach.rayFrom = shoulder + kRayArm * (at - shoulder).normalized();
        out.ray = true;
    }
    const bool stepIn = partFar && !out.ray;
    const auto wait = [&](double seconds) {
        ScriptAction w;
        w.kind = ScriptAction::Kind::Wait;
        w.seconds = seconds;
        w.hand = reach.hand;
        w.line = reach.line;
        w.column = reach.column;
        w.index = reach.index;
        return w;
    };
    // after the grasp: a step back to a target within reach, or in to one out of it; after
    // the release: back from a target out of reach
    const bool stepCarrying = (stepIn && !targetFar) || (!stepIn && targetFar && !out.turnLimited);
    const bool stepBack = targetFar && !out.turnLimited;
    if (stepCarrying) {
        const auto grasp = std::find_if(actions.begin(), actions.end(), [](const ScriptAction& a) {
            return a.kind == ScriptAction::Kind::Grasp;
        });
        if (grasp != actions.end()) {
            actions.insert(grasp + 1, wait(motor.stepSeconds));
            ++out.steps;
        }
    }
    if (stepBack) {
        actions.push_back(wait(motor.stepSeconds));
        ++out.steps;
    }
    if (stepIn) {
        const auto r = std::find_if(actions.begin(), actions.end(), [](const ScriptAction& a) {
            return a.kind == ScriptAction::Kind::Reach;
        });
        actions.insert(r, wait(motor.stepSeconds));
        ++out.steps;
    }
    return out;
}

// A trainee re-aims a carry whose part would land farther than this share of its target's
// tolerance (the marker it sees) from where the move aimed it; nearer, its own accuracy rules.
constexpr double kReaimShare = 0.4;

// The part was taken `seen` in the palm's frame where the move planned `planned` (the fingers
// pushed it as they closed, the wand took it off centre): the keys of both hands after the
// segment under way at `local` move by the miss, so that the part, held as it is, lands where
// the move aimed it. Only the position is aimed anew (the targets' angle tolerances are wide,
// and a turn of the hands would unsettle a soft grasp). False when the miss is within
// `kReaimShare` of `tolerance` (m).
bool reaim(CompiledScript& c, double local, Side watched, const Transform& planned,
           const Transform& seen, double tolerance) {
    std::vector<MotionKey>& keys =
        c.secondHand && watched == c.secondHand->side ? c.secondHand->keys : c.keys;
    // the last key holding the part: where it is let go
    std::optional<std::size_t> end;
    for (std::size_t i = 0; i + 1 < keys.size(); ++i) {
        if (keys[i].holding && keys[i].time > local) end = i;
        if (end && !keys[i + 1].holding) break;
    }
    if (!end) return false;
    const auto under =
        std::find_if(keys.begin(), keys.end(), [&](const MotionKey& k) { return k.time > local; });
    if (under == keys.end()) return false;
    const double from = under->time;  // the segment under way ends here: the keys after move
    if (keys[*end].time <= from) return false;
    const Transform palm = keys[*end].palm.toTransform();
    const Vec3 miss = (palm * planned).translation() - (palm * seen).translation();
    if (miss.norm() <= kReaimShare * tolerance) return false;
    const auto move = [&](std::vector<MotionKey>& track) {
        for (MotionKey& k : track) {
            if (k.time > from + 1e-9) k.palm.position += miss;
        }
    };
    move(c.keys);
    if (c.secondHand) move(c.secondHand->keys);
    return true;
}

}  // namespace

Vec3 traineeShoulder(const SceneDescription& scene, std::optional<Side> side) {
    const double x = !side ? 0.0 : *side == Side::Left ? -0.18 : 0.18;
    return {x, 0.50, 0.5 * scene.benchSize.z()};
}

std::string_view traineeEventName(TraineeEvent::Kind kind) {
    switch (kind) {
        case TraineeEvent::Kind::Regrasp:
            return "trainee_regrasp";
        case TraineeEvent::Kind::Replace:
            return "trainee_replace";
        case TraineeEvent::Kind::TurnRegrasp:
            return "trainee_regrasp_to_turn";
        case TraineeEvent::Kind::Step:
            return "trainee_step";
        case TraineeEvent::Kind::RayGrab:
            return "trainee_ray_grab";
        case TraineeEvent::Kind::Reaim:
            return "trainee_reaim";
        case TraineeEvent::Kind::GiveUp:
            break;
    }
    return "trainee_give_up";
}

MotorModel motorModel(InteractionMethod method, unsigned seed) {
    MotorModel m;
    // simple visual reaction time: about 0.24 s (Card, Moran & Newell 1983, the Model Human
    // Processor: perceive 0.1 + decide 0.07 + act 0.07 s), spread between people
    std::mt19937 rng(static_cast<std::uint32_t>(splitmix64(seed ^ 0x5eedULL)));
    std::normal_distribution<double> normal(0.0, 1.0);
    m.reaction = std::clamp(0.24 + 0.04 * normal(rng), 0.15, 0.40);
    // accuracy: aimed movements end spread about the aim with a standard deviation of about a
    // quarter of the width people hit 96 % of the time (the effective width We = 4.133 SD;
    // MacKenzie, Human-Computer Interaction 7, 1992); the built-in targets are 15-30 mm:
    // 3 mm per axis, spread between people
    m.aimSd = std::clamp(0.003 * std::exp(0.3 * normal(rng)), 0.0015, 0.006);
    switch (method) {
        case InteractionMethod::Controller:
            // a trigger pressed and released: the keystroke-level model's button press or
            // release, 0.1 s each (Card, Moran & Newell 1980)
            m.graspDwell = 0.1;
            m.releaseDwell = 0.1;
            break;
        case InteractionMethod::Gesture:
            // the hand closed fully and held so until the binding takes, and opened wide to let
            // go: the recogniser's debounce (0.2 s, an assumption: Leap-style pinch and grab
            // detectors confirm over a few frames) on top of the closing
            m.graspDwell = 0.2;
            m.releaseDwell = 0.1;
            break;
        case InteractionMethod::Ours:
        case InteractionMethod::Physics:
            // the fingers hold as they close (no confirmation to wait for), and they turn a
            // small part they pinch
            m.inHandTurning = true;
            break;
    }
    m.rayGrab = method == InteractionMethod::Controller;
    return m;
}

TraineeTrial runTraineeTrial(const SceneDescription& scene, const std::string& taskId,
                             const std::string& scriptText, const std::string& scriptFile,
                             InteractionMethod method, const TraineeOptions& options,
                             const AfterTrialFrame& afterFrame, const HandSettings& settings) {
    const TaskScriptFile script = parseTaskScript(scriptText, scriptFile);
    TraineeTrial out;
    out.stats.motor = motorModel(method, options.seed);
    const MotorModel& motor = out.stats.motor;
    out.input.description =
        "closed-loop trainee (seed " + std::to_string(options.seed) + ") following " + scriptFile;
    TrialRun run(scene, taskId, method, out.input.description, settings);
    const Task& task = *scene.task(taskId);
    const double dt = 1.0 / script.rate;
    const HandDimensions dims = HandDimensions::defaultAdult();
    const Side watched = script.twoHands ? Side::Right : script.side;
    long frameIndex = 0;
    HandFrame last;
    ControllerFrame lastWands;

    // one frame into the trial at the next frame time; false once the trial has ended
    const auto give = [&](HandFrame f, ControllerFrame w) {
        f.timestamp = static_cast<double>(frameIndex) * dt;
        ++frameIndex;
        if (options.fumbleAt && f.timestamp >= *options.fumbleAt &&
            f.timestamp < *options.fumbleAt + kFumbleSeconds) {
            for (Side side : kSides) {
                if (auto& hand = f.hand(side))
                    hand = poseHand(dims, side, HandPose::fromGrip(hand->palm, 0.0));
                if (auto& c = w.controllers[static_cast<std::size_t>(side)]) c->trigger = 0.0;
            }
        }
        last = f;
        lastWands = w;
        const long before = run.frames();
        run.push(f, w);
        if (run.frames() > before) {  // kept: what the trial took (a frame after its end is not)
            out.input.frames.push_back(f);
            if (method == InteractionMethod::Controller) out.input.controllers.push_back(w);
            if (afterFrame) afterFrame(run.instance(), run.runner());
        }
        return !run.finished();
    };
    // the hands held still (as last given) for `seconds`
    const auto holdStill = [&](double seconds) {
        for (double t = 0.0; t < seconds - 1e-9; t += dt) {
            if (!give(last, lastWands)) return false;
        }
        return true;
    };
    // the step a move of `part` serves: the part's first step not done yet (a bolt taken out
    // and later put back has two), or none
    const auto stepFor = [&](const std::string& part) -> std::optional<std::size_t> {
        const auto& progress = run.runner().progress();
        for (std::size_t i = 0; i < task.steps.size(); ++i) {
            if (task.steps[i].part == part && !progress[i].done) return i;
        }
        return std::nullopt;
    };

    // a tool turned about a fastener serves the step that demands that tool on it (none has
    // the tool as its part): a torque wrench's pull that did not click is pulled again, where
    // it was taken as done whatever it did (half the torque trials of a seed ended at 5.9 N·m)
    const auto toolStepFor =
        [&](const std::string& part,
            const std::vector<ScriptAction>& actions) -> std::optional<std::size_t> {
        const auto tool =
            std::find_if(scene.parts.begin(), scene.parts.end(),
                         [&](const SceneObject& o) { return o.id == part && o.tool.has_value(); });
        if (tool == scene.parts.end()) return std::nullopt;
        for (const ScriptAction& a : actions) {
            if (a.kind != ScriptAction::Kind::Turn || a.about.empty()) continue;
            const std::optional<std::size_t> step = stepFor(a.about);
            if (step && task.steps[*step].tool && *task.steps[*step].tool == tool->tool->kind)
                return step;
        }
        return std::nullopt;
    };

    const std::vector<Move> moves = movesOf(script.actions);
    unsigned moveNumber = 0;
    for (const Move& move : moves) {
        if (run.finished()) break;
        std::optional<std::size_t> serves = move.part.empty() ? std::nullopt : stepFor(move.part);
        if (!serves && !move.part.empty()) serves = toolStepFor(move.part, move.actions);
        // a turn of a threaded fastener is one of the several that run it in or out (a hand
        // turns a screw a third of a turn at a time): let go, it is done whether or not the
        // step is yet, and the next turn goes on from there (judging each turn by the step
        // made the trainee repeat the first turn until it gave up, and a torque task ran out
        // of time before its wrench was taken)
        const bool turnsFastener =
            !move.part.empty() &&
            std::any_of(move.actions.begin(), move.actions.end(),
                        [](const ScriptAction& a) { return a.kind == ScriptAction::Kind::Turn; }) &&
            std::any_of(scene.parts.begin(), scene.parts.end(), [&](const SceneObject& o) {
                return o.id == move.part && o.thread.has_value();
            });
        // a tool carried onto a fastener: its socket or blade is guided onto the head by the
        // last, corrective part of the approach, as a part into its seat (the torque wrench put
        // 4.5 mm off the screw by the aim error, its socket never engaged, and the torque task
        // failed for half the trainees of every method)
        const bool carriesTool =
            !move.part.empty() &&
            std::any_of(scene.parts.begin(), scene.parts.end(), [&](const SceneObject& o) {
                return o.id == move.part && o.tool.has_value();
            });
        int turns = 0;  // regrasps to turn, which are not failed attempts
        for (int attempt = 0; attempt < kMaxAttempts && !run.finished(); ++attempt) {
            ++moveNumber;
            // the move as the trainee sees the scene now: parts where they lie, from its hands,
            // as its method's motor model makes it
            SceneDescription now = scene;
            for (SceneObject& o : now.parts)
                o.pose =
                    run.instance().simulation().physics().pose(run.instance().part(o.id).simId);
            TaskScriptFile seg = script;
            seg.actions = move.actions;
            seg.aimSettled = false;
            if (frameIndex > 0) {
                for (Side side : kSides) {
                    if (const auto& hand = last.hand(side))
                        seg.startPalm[static_cast<std::size_t>(side)] = hand->palm;
                }
            }
            const double begun = static_cast<double>(frameIndex) * dt;
            const Adapted adapted =
                adaptMove(seg.actions, now, scene, run.instance(), script, motor);
            // this placement's error: the carry aims where the trainee's accuracy puts it. A
            // part put down on a spot only (not a tool put on a head, nor a part fitted into a
            // seat): one fitted into a seat along its insertion axis is
            // guided in by the last, corrective part of the approach (the optimised submovements
            // of Meyer et al., Psychological Review 95, 1988), and a 3 mm error jammed the
            // A320's igniter plug and bolts against their ports. And the tolerance of the
            // carry's target (m): how far off a part may land before the trainee re-aims
            double tolerance = 0.0;
            {
                std::mt19937 aim(static_cast<std::uint32_t>(splitmix64(
                    (static_cast<std::uint64_t>(options.seed) << 20) ^ moveNumber ^ 0xa1a1ULL)));
                std::normal_distribution<double> error(0.0, motor.aimSd);
                const double dx = error(aim), dz = error(aim);
                for (const ScriptAction& a : seg.actions) {
                    if (a.kind != ScriptAction::Kind::Carry) continue;
                    for (Target& t : now.targets) {
                        if (t.id != a.target) continue;
                        if (!t.insertionAxis && !carriesTool) t.pose.position += Vec3(dx, 0.0, dz);
                        tolerance = t.positionTolerance;
                    }
                }
            }
            CompiledScript c;
            try {
                c = syntheticTrainee(compileTaskScript(seg, now, method), options.seed, moveNumber);
            } catch (const SceneError&) {
                // a move that cannot be made from here (the part fell where no grip reaches)
                if (!move.part.empty()) {
                    ++out.stats.givenUp;
                    out.events.push_back({TraineeEvent::Kind::GiveUp,
                                          static_cast<double>(frameIndex) * dt, move.part, 0.0});
                }
                break;
            }
            out.stats.stepsIn += adapted.steps;
            for (int k = 0; k < adapted.steps; ++k)
                out.events.push_back({TraineeEvent::Kind::Step, begun, move.part, 0.0});
            if (adapted.ray) {
                ++out.stats.rayGrabs;
                out.events.push_back({TraineeEvent::Kind::RayGrab, begun, move.part, 0.0});
            }
            addDwells(c.keys, motor);
            if (c.secondHand) addDwells(c.secondHand->keys, motor);
            const std::vector<MotionKey>& keys =
                c.secondHand && watched == c.secondHand->side ? c.secondHand->keys : c.keys;
            // when the watched hand holds the part, in the move's own time
            double holdFrom = -1.0, holdTo = -1.0;
            const MotionKey* closes = nullptr;  // the key it closes on the part at
            for (std::size_t i = 1; i < keys.size(); ++i) {
                if (holdFrom < 0.0 && keys[i].holding && !keys[i - 1].holding) {
                    holdFrom = keys[i].time;
                    closes = &keys[i];
                }
                if (holdFrom >= 0.0 && !keys[i].holding && keys[i - 1].holding) {
                    holdTo = keys[i - 1].time;
                    break;
                }
            }
            // where the move aims the part: the part as it lay when the move was made, in the
            // palm's frame where the watched hand closes on it
            const SceneObject* aimedPart = move.part.empty() ? nullptr : now.part(move.part);
            std::optional<Transform> plannedInPalm;
            if (closes && aimedPart)
                plannedInPalm =
                    closes->palm.toTransform().inverse() * aimedPart->pose.toTransform();
            // frame 0 of the move is where the hand already is: skip it once a hand was given
            auto stream = std::make_unique<ScriptFrameStream>(
                c, std::numeric_limits<double>::infinity(), dims);
            long streamed = 0;  // frames taken from the stream
            HandFrame f;
            ControllerFrame w;
            if (frameIndex > 0) {
                stream->next(f, w);
                ++streamed;
            }
            std::optional<Vec3> heldAt;  // the part in the palm's frame, once judged
            bool aimed = false;          // the carry's aim looked at (once, the part lifted)
            // m: the part is lifted once this high (5 mm over where it lay when planned)
            const double liftedAbove = aimedPart ? aimedPart->pose.position.y() + kLifted
                                                 : std::numeric_limits<double>::infinity();
            std::optional<double> noticed;
            bool abandoned = false, ended = false;
            const PartId part = move.part.empty() ? -1 : run.instance().part(move.part).simId;
            while (stream->next(f, w)) {
                ++streamed;
                const double local = f.timestamp;
                if (!give(f, w)) {
                    ended = true;
                    break;
                }
                if (part < 0 || holdFrom < 0.0) continue;
                const auto& hand = last.hand(watched);
                if (!hand) continue;
                const bool carrying = local >= holdFrom + kJudgeAfter && local <= holdTo;
                if (carrying && !noticed) {
                    const Pose seenPose = run.instance().simulation().physics().pose(part);
                    const Vec3& seen = seenPose.position;
                    const Vec3 inPalm =
                        hand->palm.rotation.conjugate() * (seen - hand->palm.position);
                    if (!heldAt) {
                        heldAt = inPalm;
                    } else if ((inPalm - *heldAt).norm() > kLeftBehind) {
                        noticed = last.timestamp;
                    }
                    // once the part is seen lifted with the hand (a part left on the bench is
                    // no grasp to aim from): aim the part, not the hand, at the goal
                    if (!noticed && !aimed && seen.y() > liftedAbove) {
                        aimed = true;
                        const Transform seenInPalm =
                            hand->palm.toTransform().inverse() * seenPose.toTransform();
                        if (options.reaim && plannedInPalm && tolerance > 0.0 &&
                            reaim(c, local, watched, *plannedInPalm, seenInPalm, tolerance)) {
                            ++out.stats.reaims;
                            out.events.push_back(
                                {TraineeEvent::Kind::Reaim, last.timestamp, move.part, 0.0});
                            stream = std::make_unique<ScriptFrameStream>(
                                c, std::numeric_limits<double>::infinity(), dims);
                            HandFrame skipped;
                            ControllerFrame skippedWands;
                            for (long k = 0; k < streamed; ++k)
                                stream->next(skipped, skippedWands);
                        }
                    }
                }
                if (noticed && last.timestamp >= *noticed + motor.reaction) {
                    abandoned = true;
                    break;
                }
            }
            if (ended) break;
            if (!abandoned) {
                if (move.part.empty()) break;
                // let go: look whether the step is done (the part settles meanwhile)
                if (!holdStill(motor.reaction)) break;
                // a tool that loosens (a ratchet breaking a bolt loose and running it out)
                // serves a step the hand finishes (spun out by hand, taken away): its swings
                // done, the move is
                const std::size_t servesAt = serves.value_or(task.steps.size());
                const bool loosens = carriesTool && servesAt < task.steps.size() &&
                                     task.steps[servesAt].action == StepAction::Loosen;
                if (servesAt >= task.steps.size() || run.runner().progress()[servesAt].done ||
                    turnsFastener || loosens)
                    break;
                if (adapted.turnLimited && turns < kMaxAttempts) {
                    // set down turned as far as the grasp turned it: take it again
                    ++turns;
                    ++out.stats.turnRegrasps;
                    out.stats.lostS += last.timestamp - begun;
                    out.events.push_back({TraineeEvent::Kind::TurnRegrasp, last.timestamp,
                                          move.part, last.timestamp - begun});
                    --attempt;
                    continue;
                }
            }
            // the attempt failed: the part is not in the hand (open it, take the part again
            // where it lies), or the step is not done (make the move again); or, the last
            // attempt, give the move up
            const bool finalTry = attempt + 1 >= kMaxAttempts;
            const TraineeEvent::Kind kind = finalTry    ? TraineeEvent::Kind::GiveUp
                                            : abandoned ? TraineeEvent::Kind::Regrasp
                                                        : TraineeEvent::Kind::Replace;
            ++(finalTry    ? out.stats.givenUp
               : abandoned ? out.stats.regrasps
                           : out.stats.replacements);
            out.stats.lostS += last.timestamp - begun;
            out.events.push_back({kind, last.timestamp, move.part, last.timestamp - begun});
        }
    }
    // the moves are over: the trainee waits, its hands still, for the task to end (at most
    // kAfterLastMove; a task left undone is a failure either way)
    if (frameIndex > 0 && !run.finished())
        holdStill(std::min(kAfterLastMove, task.timeLimit + dt - last.timestamp));
    out.report = run.report();
    return out;
}

}  // namespace handson
