// handson-cli run: one trial of a scene's task, headless; handson-cli scenes: what is built in.

#include <handson/devices/Recording.h>
#include <handson/records/Records.h>
#include <handson/records/TrialData.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/SceneInstance.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/Trainee.h>
#include <handson/trial/TrialRun.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>

#include "Commands.h"

namespace handson::cli {
namespace {

// A placing step not done, and where its part was left.
struct NotDone {
    std::string step;
    double mm = 0.0, deg = 0.0;
};
std::vector<NotDone> notDone(const TrialReport& r) {
    std::vector<NotDone> out;
    for (std::size_t i = 0; i < r.steps.size() && i < r.stepIds.size(); ++i) {
        const StepProgress& p = r.steps[i];
        if (p.done || (p.offBy == 0.0 && p.offByAngle == 0.0)) continue;
        out.push_back({r.stepIds[i], 1e3 * p.offBy, radToDeg(p.offByAngle)});
    }
    return out;
}
// The fastening steps (docs/fastening.md): what each was tightened to and how far it turned.
nlohmann::json fasteningJson(const TrialReport& r) {
    nlohmann::json out = nlohmann::json::array();
    for (std::size_t i = 0; i < r.steps.size() && i < r.stepIds.size(); ++i) {
        const StepProgress& p = r.steps[i];
        if (!p.fastening) continue;
        out.push_back({{"step", r.stepIds[i]},
                       {"done", p.done},
                       {"torque_nm", p.torque},
                       {"turns", p.turns},
                       {"over_torque", p.overTorque}});
    }
    return out;
}

nlohmann::json notDoneJson(const TrialReport& r) {
    nlohmann::json out = nlohmann::json::array();
    for (const NotDone& n : notDone(r))
        out.push_back({{"step", n.step}, {"off_target_mm", n.mm}, {"off_target_deg", n.deg}});
    return out;
}

constexpr const char* kRunUsage =
    "usage: handson-cli run --scene NAME|FILE --task ID --input FILE\n"
    "                       [--method ours|physics|gesture|controller] [--trainee-seed N] "
    "[--json]\n"
    "                       [--events] [--trace PART] [--trainee NAME [--db URL]]\n"
    "                       [--closed-loop [--fumble-at S]]\n"
    "\n"
    "Runs one trial headless and reports: success, completion time, steps done and total (and\n"
    "for each step not done, how far its part was left from its target), drops, flings,\n"
    "wrong-order attempts, largest penetration (mm), the simulation's time per frame (median\n"
    "and 99th percentile, ms) and frames.\n"
    "\n"
    "  --scene      a built-in scene ('handson-cli scenes' lists them) or a scene file\n"
    "  --task       the task's id\n"
    "  --input      a hand script (.json, e.g. resources/scripts/SCENE-TASK.json) or a recording\n"
    "               (HandsOn .jsonl, Leap v6 .jsonl, leapjs-playback .json.lz); 'reference' takes\n"
    "               the task's own reference script\n"
    "  --method     how the hand takes hold of parts (default ours)\n"
    "  --trainee-seed N  a synthetic trainee: the script slower or faster, wandering, with tremor\n"
    "  --closed-loop  the synthetic trainee (seed --trainee-seed, default 1) follows the hand\n"
    "               script move by move, watching the scene: it grasps again a part it sees\n"
    "               left behind, places again what missed, gives up a move after 4 tries\n"
    "  --fumble-at S  with --closed-loop: the trainee's fingers open for 0.15 s at S seconds\n"
    "  --json       print exactly one JSON object\n"
    "  --events     list every grasp and release too (which part, when), not only the steps\n"
    "  --trace PART  print a line per frame on standard error: PART's grasp state, whether the\n"
    "               hand opposes it, the hands that hold it, its contacts, grip force and\n"
    "               weight (N), position (m), turn from where it started (deg), and the bones\n"
    "               touching it per hand (0 the palm, then 3 per finger from the thumb) with\n"
    "               their contacts' mean normal out of the part; then\n"
    "               each tracked hand's palm, thumb tip and index tip (m)\n"
    "  --trainee    save the trial, with its input, to this trainee's records (created if new)\n"
    "  --db URL     the records (default $HANDSON_DB, else the user's SQLite file)\n"
    "\n"
    "exit status: 0 the trial ran (whatever its outcome), 1 bad scene, task or input, 2 bad "
    "options\n";

constexpr const char* kScenesUsage =
    "usage: handson-cli scenes [--json]\n\nLists the built-in scenes and their tasks with ids.\n";

bool isScript(const std::string& path) {
    const auto ends = [&](const char* s) {
        const std::string suffix(s);
        return path.size() >= suffix.size() &&
               path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
    };
    return ends(".json") && !ends(".meta.json");
}

// One frame of --trace: the part `id`'s grasp and contacts, on standard error.
void traceLine(const Simulation& sim, PartId id, std::optional<Quat>& started) {
    const PartStatus& st = sim.status(id);
    const Pose pose = sim.physics().pose(id);
    if (!started) started = pose.rotation;
    // per hand and bone touching it: its contacts' mean normal (out of the part)
    std::array<std::array<Vec3, kBoneCount>, 2> normals;
    for (auto& hand : normals)
        hand.fill(Vec3::Zero());
    for (const Contact& c : sim.contacts()) {
        if (c.part == id)
            normals[static_cast<std::size_t>(sideIndex(c.side))]
                   [static_cast<std::size_t>(c.bone)] += c.normal;
    }
    std::string bones;
    for (int side = 0; side < 2; ++side) {
        bones += side == 0 ? " L" : " R";
        for (int b = 0; b < kBoneCount; ++b) {
            const Vec3& n = normals[static_cast<std::size_t>(side)][static_cast<std::size_t>(b)];
            if (n.squaredNorm() == 0.0) continue;
            const Vec3 u = n.normalized();
            char text[64];
            std::snprintf(text, sizeof text, " %d(%.2f,%.2f,%.2f)", b, u.x(), u.y(), u.z());
            bones += text;
        }
    }
    // each tracked hand: its palm and its thumb and index tips, as tracked (m)
    std::string hands;
    for (const Side side : {Side::Left, Side::Right}) {
        const HandState& h = sim.hands().hand(side);
        if (!h.active) continue;
        const auto xyz = [](const Vec3& v) {
            char b[64];
            std::snprintf(b, sizeof b, " %.4f %.4f %.4f", v.x(), v.y(), v.z());
            return std::string(b);
        };
        hands += std::string(side == Side::Left ? " | L" : " | R") + " palm" +
                 xyz(h.tracked.palm.position) + " thumb" + xyz(h.tracked.joint(0, kTip)) +
                 " index" + xyz(h.tracked.joint(1, kTip));
    }
    // a threaded fastener: its thread; a tool: the fastener it is on
    std::string fastening;
    const FasteningPass& fp = sim.fastening();
    if (const int j = fp.jointOf(id); j >= 0) {
        char text[96];
        std::snprintf(text, sizeof text, " thread %s %.2f turns %.2f N·m",
                      std::string(threadPhaseName(fp.thread(j).phase)).c_str(),
                      fp.thread(j).turns(), fp.thread(j).torque);
        fastening = text;
    }
    if (const int t = fp.toolOf(id); t >= 0) {
        const int on = fp.toolJoint(t);
        fastening =
            on < 0 ? " tool off" : " tool on " + sim.physics().description(fp.fastener(on)).name;
    }
    std::fprintf(stderr,
                 "%.3f %-8s %s held %d%d contacts %3d grip %6.2f N weight %6.2f N at %8.4f %8.4f "
                 "%8.4f turned %5.1f deg%s bones%s%s\n",
                 sim.time(), std::string(graspStateName(st.state)).c_str(),
                 st.opposition ? "opp" : "---", st.heldBy[0], st.heldBy[1], st.contacts,
                 st.gripForce, st.weight, pose.position.x(), pose.position.y(), pose.position.z(),
                 radToDeg(pose.rotation.angularDistance(*started)), fastening.c_str(),
                 bones.c_str(), hands.c_str());
}

}  // namespace

int scenesCommand(const std::vector<std::string>& args) {
    bool json = false;
    for (const std::string& a : args) {
        if (a == "--help" || a == "-h") {
            std::fputs(kScenesUsage, stdout);
            return kExitOk;
        }
        if (a == "--json") {
            json = true;
        } else {
            std::fprintf(stderr, "handson-cli scenes: unknown option '%s'\n", a.c_str());
            return kExitUsage;
        }
    }
    nlohmann::json out = nlohmann::json::array();
    for (const std::string& name : builtInScenes()) {
        SceneDescription s;
        try {
            s = findScene(name);
        } catch (const SceneError& e) {
            std::fprintf(stderr, "handson-cli scenes: %s\n", e.what());
            return kExitInputError;
        }
        nlohmann::json tasks = nlohmann::json::array();
        if (!json)
            std::printf("%s  %s (%zu parts)\n", s.name.c_str(), s.title.c_str(), s.parts.size());
        for (const Task& t : s.tasks) {
            tasks.push_back({{"id", t.id},
                             {"title", t.title},
                             {"steps", t.steps.size()},
                             {"time_limit_s", t.timeLimit},
                             {"reference_script", referenceScript(s.name, t.id)}});
            if (!json) {
                std::printf("  task %-22s %s (%zu steps, %.0f s)\n", t.id.c_str(), t.title.c_str(),
                            t.steps.size(), t.timeLimit);
            }
        }
        out.push_back({{"name", s.name}, {"title", s.title}, {"file", s.file}, {"tasks", tasks}});
    }
    if (json) std::cout << out.dump(2) << std::endl;
    return kExitOk;
}

int runCommand(const std::vector<std::string>& args) {
    std::string sceneName, taskId, input, methodText = "ours", trainee, dbUrl, tracePart;
    std::optional<unsigned> seed;
    bool json = false;
    bool allEvents = false;
    bool closedLoop = false;
    std::optional<double> fumbleAt;
    bool traineeGiven = false;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool value = i + 1 < args.size();
        if (a == "--help" || a == "-h") {
            std::fputs(kRunUsage, stdout);
            return kExitOk;
        } else if (a == "--json") {
            json = true;
        } else if (a == "--events") {
            allEvents = true;
        } else if (a == "--trace" && value) {
            tracePart = args[++i];
        } else if (a == "--scene" && value) {
            sceneName = args[++i];
        } else if (a == "--task" && value) {
            taskId = args[++i];
        } else if (a == "--input" && value) {
            input = args[++i];
        } else if (a == "--method" && value) {
            methodText = args[++i];
        } else if (a == "--trainee" && value) {
            trainee = args[++i];
            traineeGiven = true;
        } else if (a == "--db" && value) {
            dbUrl = args[++i];
        } else if (a == "--closed-loop") {
            closedLoop = true;
        } else if (a == "--fumble-at" && value) {
            char* end = nullptr;
            const double t = std::strtod(args[i + 1].c_str(), &end);
            if (*end != '\0' || !(t >= 0.0) || !std::isfinite(t)) {
                std::fprintf(stderr, "handson-cli run: --fumble-at needs seconds >= 0\n");
                return kExitUsage;
            }
            fumbleAt = t;
            ++i;
        } else if (a == "--trainee-seed" && value) {
            char* end = nullptr;
            const long n = std::strtol(args[i + 1].c_str(), &end, 10);
            if (*end != '\0' || n < 0) {
                std::fprintf(stderr, "handson-cli run: --trainee-seed needs a whole number >= 0\n");
                return kExitUsage;
            }
            seed = static_cast<unsigned>(n);
            ++i;
        } else {
            std::fprintf(stderr, "handson-cli run: unknown option or missing value '%s'\n\n%s",
                         records::redactSecrets(a).c_str(), kRunUsage);
            return kExitUsage;
        }
    }
    if (fumbleAt && !closedLoop) {
        std::fprintf(stderr, "handson-cli run: --fumble-at needs --closed-loop\n");
        return kExitUsage;
    }
    if (sceneName.empty() || taskId.empty() || input.empty()) {
        std::fprintf(stderr, "handson-cli run: --scene, --task and --input are required\n\n%s",
                     kRunUsage);
        return kExitUsage;
    }
    if (traineeGiven) {
        if (const auto problem = records::traineeNameProblem(trainee)) {
            std::fprintf(stderr, "handson-cli run: --trainee: %s\n", problem->c_str());
            return kExitUsage;
        }
    }
    InteractionMethod method;
    try {
        method = methodFromName(methodText);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "handson-cli run: %s\n", e.what());
        return kExitUsage;
    }
    try {
        const SceneDescription scene = findScene(sceneName);
        if (!scene.task(taskId)) {
            std::string known;
            for (const Task& t : scene.tasks)
                known += (known.empty() ? "" : ", ") + t.id;
            std::fprintf(stderr, "handson-cli run: scene %s has no task '%s' (it has: %s)\n",
                         scene.name.c_str(), taskId.c_str(), known.c_str());
            return kExitInputError;
        }
        if (input == "reference") {
            input = referenceScript(scene.name, taskId);
            if (input.empty()) {
                std::fprintf(stderr, "handson-cli run: task %s has no reference script\n",
                             taskId.c_str());
                return kExitInputError;
            }
        }
        // a part to trace that the scene lacks: said before any trial is run or saved
        if (!tracePart.empty() && !scene.part(tracePart)) {
            std::fprintf(stderr, "handson-cli run: --trace: scene %s has no part '%s'\n",
                         scene.name.c_str(), tracePart.c_str());
            return kExitUsage;
        }
        TrialInput trial;
        records::StoredInput stored;
        std::optional<TraineeTrial> closed;
        if (closedLoop && !isScript(input)) {
            std::fprintf(stderr,
                         "handson-cli run: --closed-loop follows a hand script, not a "
                         "recording\n");
            return kExitUsage;
        }
        std::string scriptText;
        TraineeOptions closedOptions;
        closedOptions.seed = seed.value_or(1u);
        closedOptions.fumbleAt = fumbleAt;
        if (isScript(input)) {
            std::ifstream in(input, std::ios::binary);
            if (!in) throw SceneError(input, 0, 0, "", "no such file, or it cannot be read");
            std::ostringstream text;
            text << in.rdbuf();
            scriptText = text.str();
        }
        if (closedLoop) {
            stored = records::storeTrainee(scriptText, input, taskId, closedOptions);
        } else if (isScript(input)) {
            trial = scriptTrialInput(scriptText, input, scene, method, seed, taskId);
            stored = records::storeScript(scriptText, input, seed, trial.description);
        } else {
            auto source = openRecording(input);
            trial.frames = readAllFrames(*source);
            trial.description = source->description();
            if (seed) {
                std::fprintf(
                    stderr,
                    "handson-cli run: --trainee-seed varies hand scripts, not recordings\n");
                return kExitUsage;
            }
        }
        if (!trainee.empty() && stored.format.empty()) stored = records::storeFrames(trial);
        // the records first: a database that cannot even be opened stops the run before the
        // trainee's time is spent on a trial that could not be kept
        std::unique_ptr<records::Records> db;
        if (!trainee.empty())
            db = records::Records::open(dbUrl.empty() ? records::defaultDatabaseUrl() : dbUrl);
        const std::string startedAt = records::utcNow();
        AfterTrialFrame trace;
        if (!tracePart.empty()) {
            // the part's simulation id, found on the first frame
            trace = [&tracePart, id = std::optional<PartId>(), started = std::optional<Quat>()](
                        const SceneInstance& instance, const TaskRunner&) mutable {
                if (!id) id = instance.part(tracePart).simId;
                traceLine(instance.simulation(), *id, started);
            };
        }
        TrialReport r;
        if (closedLoop) {
            closed =
                runTraineeTrial(scene, taskId, scriptText, input, method, closedOptions, trace);
            r = closed->report;
        } else {
            r = runTrial(scene, taskId, trial, method, trace);
        }
        std::string savedAs;
        if (db) {
            const records::Trainee who = db->ensureTrainee(trainee);
            const records::Session session = db->startSession(who.id, records::workstationName());
            records::TrialRecord record =
                records::recordFromReport(r, who.id, session.id, std::move(stored));
            if (closed) records::addTraineeEvents(record, *closed);
            record.startedAt = startedAt;
            const records::SaveResult saved = db->saveTrial(std::move(record));
            savedAs = saved.trialId + (saved.where == records::SaveResult::Where::Queued
                                           ? " (" + saved.reason + ")"
                                           : " in " + db->url().redacted());
        }
        if (json) {
            const nlohmann::json out{
                {"success", r.success},
                {"completion_time_s",
                 r.success ? nlohmann::json(r.completionTime) : nlohmann::json(nullptr)},
                {"steps_completed", r.stepsCompleted},
                {"steps_total", r.stepsTotal},
                {"steps_not_done", notDoneJson(r)},
                {"drops", r.drops},
                {"flings", r.flings},
                {"wrong_order", r.wrongOrder},
                {"max_penetration_mm", r.maxPenetrationMm},
                {"sim_step_ms_p50", r.stepMsP50},
                {"sim_step_ms_p99", r.stepMsP99},
                {"frames", r.frames}};
            nlohmann::json o = out;
            if (!savedAs.empty()) o["saved"] = savedAs;
            // a task with fastening steps: each one's torque and turns
            if (const nlohmann::json f = fasteningJson(r); !f.empty()) o["fastening"] = f;
            if (closed) {
                o["trainee"] = {{"regrasps", closed->stats.regrasps},
                                {"replacements", closed->stats.replacements},
                                {"given_up", closed->stats.givenUp},
                                {"turn_regrasps", closed->stats.turnRegrasps},
                                {"steps_in", closed->stats.stepsIn},
                                {"ray_grabs", closed->stats.rayGrabs},
                                {"reaims", closed->stats.reaims},
                                {"lost_s", closed->stats.lostS},
                                {"reaction_s", closed->stats.motor.reaction}};
            }
            std::cout << o.dump(2) << std::endl;
        } else {
            std::printf("trial: scene %s, task %s, method %s\n  input: %s\n", r.scene.c_str(),
                        r.task.c_str(), r.method.c_str(), r.input.c_str());
            std::printf("  outcome          %s\n",
                        r.success
                            ? "success"
                            : (r.outcome == TaskOutcome::Failed ? "failed: time limit"
                                                                : "not finished: the input ended"));
            if (r.success) std::printf("  completion time  %.2f s\n", r.completionTime);
            std::printf("  steps            %d of %d\n", r.stepsCompleted, r.stepsTotal);
            // where each placing step not done left its part: what a trainer asks first
            for (const NotDone& n : notDone(r)) {
                std::printf(
                    "    not done       %s: its part %.0f mm from its target, %.0f deg off\n",
                    n.step.c_str(), n.mm, n.deg);
            }
            for (const nlohmann::json& f : fasteningJson(r)) {
                std::printf("    fastening      %s: %.1f N·m, %.2f turns%s%s\n",
                            f.at("step").get<std::string>().c_str(),
                            f.at("torque_nm").get<double>(), f.at("turns").get<double>(),
                            f.at("done").get<bool>() ? "" : ", not done",
                            f.at("over_torque").get<bool>() ? ", over torque" : "");
            }
            std::printf("  drops, flings    %ld, %ld\n", r.drops, r.flings);
            std::printf("  wrong order      %d\n", r.wrongOrder);
            std::printf("  max penetration  %.1f mm\n", r.maxPenetrationMm);
            std::printf("  sim step         %.2f ms median, %.2f ms 99th percentile per frame\n",
                        r.stepMsP50, r.stepMsP99);
            std::printf("  frames           %ld\n", r.frames);
            if (!savedAs.empty()) std::printf("  saved            trial %s\n", savedAs.c_str());
            if (closed) {
                const TraineeStats& t = closed->stats;
                std::printf(
                    "  trainee          %d regrasps, %d placed again, %d given up, %d regrasps "
                    "to turn, %.2f s lost (reaction %.2f s)\n"
                    "                   %d steps in or back, %d ray grabs, %d carries aimed anew\n",
                    t.regrasps, t.replacements, t.givenUp, t.turnRegrasps, t.lostS,
                    t.motor.reaction, t.stepsIn, t.rayGrabs, t.reaims);
                for (const TraineeEvent& e : closed->events) {
                    std::printf("  %7.2f s  %-11s %s (%.2f s lost)\n", e.time,
                                std::string(traineeEventName(e.kind)).c_str(), e.part.c_str(),
                                e.lost);
                }
            }
            for (const TaskEvent& e : r.events) {
                const bool hold =
                    e.kind == TaskEvent::Kind::Grasp || e.kind == TaskEvent::Kind::Release;
                if (hold && !allEvents) continue;
                const std::string& what = hold ? e.part : e.step;
                std::printf("  %7.2f s  %-11s %s%s%s\n", e.time,
                            std::string(taskEventName(e.kind)).c_str(), what.c_str(),
                            what.empty() || e.detail.empty() ? "" : ": ", e.detail.c_str());
            }
        }
        return kExitOk;
    } catch (const SceneError& e) {
        std::fprintf(stderr, "handson-cli run: %s\n", e.what());
    } catch (const RecordingError& e) {
        std::fprintf(stderr, "handson-cli run: %s\n", e.what());
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "handson-cli run: %s\n", e.what());
    }
    return kExitInputError;
}

}  // namespace handson::cli
