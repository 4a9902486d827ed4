#include <handson/records/Experiment.h>

#include <handson/records/TrialData.h>
#include <handson/scenes/Resources.h>
#include <handson/trial/Seeds.h>
#include <handson/trial/TrialRun.h>

#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace handson::records {
namespace {

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument("cannot read the reference script " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

ExperimentTask makeTask(const SceneDescription& scene, const Task& task) {
    ExperimentTask t;
    t.scene = scene;
    t.task = task.id;
    t.scriptFile = referenceScript(scene.name, task.id);
    if (t.scriptFile.empty())
        throw std::invalid_argument("task " + scene.name + "/" + task.id +
                                    " has no reference script to vary");
    t.scriptText = readText(t.scriptFile);
    return t;
}

}  // namespace

std::vector<ExperimentTask> resolveTasks(const std::vector<std::string>& names) {
    std::vector<SceneDescription> scenes;
    for (const std::string& n : builtInScenes())
        scenes.push_back(findScene(n));
    std::vector<ExperimentTask> out;
    const auto add = [&](const SceneDescription& s, const Task& t) {
        for (const ExperimentTask& e : out) {
            if (e.scene.name == s.name && e.task == t.id) return;
        }
        out.push_back(makeTask(s, t));
    };
    for (const std::string& name : names) {
        bool found = false;
        for (const SceneDescription& s : scenes) {
            for (const Task& t : s.tasks) {
                if (name == "all" || name == s.name || name == t.id ||
                    name == s.name + "/" + t.id) {
                    add(s, t);
                    found = true;
                }
            }
        }
        if (!found) {
            std::string known;
            for (const SceneDescription& s : scenes) {
                for (const Task& t : s.tasks)
                    known += (known.empty() ? "" : ", ") + s.name + "/" + t.id;
            }
            throw std::invalid_argument("no built-in task or scene '" + name +
                                        "' (there are: " + known + "; or a scene's name, or all)");
        }
    }
    return out;
}

unsigned traineeSeed(unsigned seed, int trainee, int trial) {
    const std::uint64_t h =
        splitmix64(splitmix64(splitmix64(seed) + static_cast<std::uint64_t>(trainee)) +
                   static_cast<std::uint64_t>(trial));
    return static_cast<unsigned>(h & 0x7fffffffU);
}

std::string syntheticTraineeName(unsigned seed, int trainee) {
    char name[64];
    std::snprintf(name, sizeof name, "synthetic %02d (seed %u)", trainee + 1, seed);
    return name;
}

ExperimentResult runExperiment(
    Records& records, const ExperimentPlan& plan,
    const std::function<void(const ExperimentProgress&)>& progress,
    const std::function<void(const TrialRecord&, const SceneDescription&)>& onStored) {
    if (plan.trainees < 1 || plan.trials < 1 || plan.tasks.empty() ||
        (plan.methods.empty() && plan.ablations.empty()))
        throw std::invalid_argument(
            "an experiment needs at least one trainee, trial, task and "
            "method");
    if (plan.jobs < 1) throw std::invalid_argument("an experiment needs at least one job");
    if (plan.shards < 1 || plan.shard < 1 || plan.shard > plan.shards)
        throw std::invalid_argument("shard " + std::to_string(plan.shard) + "/" +
                                    std::to_string(plan.shards) + " is not one of 1.." +
                                    std::to_string(plan.shards));
    const auto start = std::chrono::steady_clock::now();
    const auto seconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    ExperimentResult result;
    ExperimentProgress p;
    const std::string workstation = plan.workstation.empty() ? workstationName() : plan.workstation;

    // the plan's trials in order: trainee, trial, task, method
    struct Planned {
        int trainee = 0, trial = 0;
        const ExperimentTask* task = nullptr;
        MethodVariant method;
        unsigned seed = 0;
        std::size_t slot = 0;  // its place in result.trialIds
    };
    // what the records hold already, by trainee (nothing known while they cannot be reached:
    // then every trial runs, and goes to the outbox, which skips what the server has)
    std::map<int, std::map<std::string, std::string>> stored;
    const auto storedOf = [&](int trainee) -> const std::map<std::string, std::string>& {
        auto it = stored.find(trainee);
        if (it != stored.end()) return it->second;
        auto& keys = stored[trainee];
        if (records.connected()) {
            if (auto t = records.traineeByName(syntheticTraineeName(plan.seed, trainee)))
                keys = records.storedTrialKeys(t->id);
        }
        return keys;
    };
    std::vector<MethodVariant> variants;
    for (InteractionMethod m : plan.methods)
        variants.push_back(MethodVariant{m, ""});
    for (const std::string& a : plan.ablations)
        variants.push_back(methodVariantFromName("ours+" + a));
    std::vector<Planned> planned;
    long place = 0;
    for (int i = 0; i < plan.trainees; ++i) {
        for (int k = 0; k < plan.trials; ++k) {
            for (const ExperimentTask& task : plan.tasks) {
                for (const MethodVariant& method : variants) {
                    if (place++ % plan.shards != plan.shard - 1) continue;
                    const auto& keys = storedOf(i);
                    const auto there =
                        keys.find(trialKey(task.scene.name, task.task, method.name(), k + 1));
                    result.trialIds.push_back(there == keys.end() ? "" : there->second);
                    if (there != keys.end()) {
                        ++result.present;
                        continue;
                    }
                    planned.push_back({i, k, &task, method, traineeSeed(plan.seed, i, k),
                                       result.trialIds.size() - 1});
                }
            }
        }
    }
    p.total = static_cast<int>(planned.size());
    // a closed-loop trainee's options for a planned trial (an ablation named, to replay with it)
    const auto optionsOf = [](const Planned& t) {
        TraineeOptions o;
        o.seed = t.seed;
        if (!t.method.ablation.empty()) o.variant = t.method.name();
        return o;
    };
    // what a trial gives: its input and report, or the error it threw
    struct Done {
        TrialInput input;
        TrialReport report;
        std::optional<TraineeTrial> trainee;  // closed loop: what the trainee did
        std::string startedAt, endedAt;
        std::exception_ptr error;
    };
    const auto simulate = [&](const Planned& t) {
        Done d;
        try {
            if (plan.closedLoop) {
                d.startedAt = utcNow();
                d.trainee = runTraineeTrial(t.task->scene, t.task->task, t.task->scriptText,
                                            t.task->scriptFile, t.method.method, optionsOf(t), {},
                                            t.method.settings());
                d.endedAt = utcNow();
                d.report = d.trainee->report;
                d.trainee->input.frames.clear();  // the records keep the trainee, not its frames
                d.trainee->input.controllers.clear();
                d.input.description = d.trainee->input.description;
            } else {
                d.input = scriptTrialInput(t.task->scriptText, t.task->scriptFile, t.task->scene,
                                           t.method.method, t.seed, t.task->task);
                d.startedAt = utcNow();
                d.report = runTrial(t.task->scene, t.task->task, d.input, t.method.method, {},
                                    t.method.settings());
                d.endedAt = utcNow();
            }
        } catch (...) {
            d.error = std::current_exception();
        }
        return d;
    };

    // with several jobs, threads simulate the trials ahead (at most 2 x jobs beyond the next to
    // be saved, so that finished trials waiting for an earlier one stay few); this thread saves
    // them in order
    const std::size_t jobs =
        std::max<std::size_t>(1, std::min(static_cast<std::size_t>(plan.jobs), planned.size()));
    std::mutex mutex;
    std::condition_variable changed;
    std::vector<std::optional<Done>> finished(planned.size());
    std::size_t next = 0, saving = 0;
    bool stop = false;
    std::vector<std::thread> workers;
    if (jobs > 1) {
        for (std::size_t w = 0; w < jobs; ++w) {
            workers.emplace_back([&] {
                for (;;) {
                    std::size_t mine = 0;
                    {
                        std::unique_lock<std::mutex> lock(mutex);
                        changed.wait(lock, [&] {
                            return stop || next >= planned.size() || next < saving + 2 * jobs;
                        });
                        if (stop || next >= planned.size()) return;
                        mine = next++;
                    }
                    Done d = simulate(planned[mine]);
                    std::lock_guard<std::mutex> lock(mutex);
                    finished[mine] = std::move(d);
                    changed.notify_all();
                }
            });
        }
    }
    const auto joinAll = [&] {
        {
            std::lock_guard<std::mutex> lock(mutex);
            stop = true;
        }
        changed.notify_all();
        for (std::thread& w : workers)
            w.join();
        workers.clear();
    };

    std::optional<Trainee> trainee;
    std::optional<Session> session;
    try {
        for (std::size_t n = 0; n < planned.size(); ++n) {
            const Planned& t = planned[n];
            if (!trainee || t.trainee != planned[n - 1].trainee) {
                trainee = records.ensureTrainee(syntheticTraineeName(plan.seed, t.trainee));
                session = records.startSession(trainee->id, workstation);
            }
            p.current = trainee->name + " · " + t.task->scene.name + "/" + t.task->task + " · " +
                        t.method.name() + " · trial " + std::to_string(t.trial + 1);
            p.elapsedS = seconds();
            p.remainingS = p.done > 0 ? p.elapsedS / p.done * (p.total - p.done) : 0.0;
            if (progress) progress(p);
            Done d;
            if (jobs > 1) {
                std::unique_lock<std::mutex> lock(mutex);
                changed.wait(lock, [&] { return finished[n].has_value(); });
                d = std::move(*finished[n]);
                finished[n].reset();
                saving = n + 1;
                changed.notify_all();
            } else {
                d = simulate(t);
            }
            if (d.error) std::rethrow_exception(d.error);
            TrialRecord record =
                recordFromReport(d.report, trainee->id, session->id,
                                 d.trainee ? storeTrainee(t.task->scriptText, t.task->scriptFile,
                                                          t.task->task, optionsOf(t))
                                           : storeScript(t.task->scriptText, t.task->scriptFile,
                                                         t.seed, d.input.description));
            if (d.trainee) addTraineeEvents(record, *d.trainee);
            record.method = t.method.name();
            record.startedAt = d.startedAt;
            record.endedAt = d.endedAt;
            record.workstation = workstation;
            record.trialNumber = t.trial + 1;
            std::optional<TrialRecord> kept;
            if (onStored) kept = record;
            const SaveResult saved = records.saveTrial(std::move(record));
            result.trialIds[t.slot] = saved.trialId;
            if (onStored) {
                kept->id = saved.trialId;
                onStored(*kept, t.task->scene);
            }
            if (saved.where == SaveResult::Where::Queued) ++result.queued;
            ++result.run;
            ++p.done;
        }
    } catch (...) {
        joinAll();
        throw;
    }
    joinAll();
    p.elapsedS = result.elapsedS = seconds();
    p.remainingS = 0.0;
    p.current.clear();
    if (progress) progress(p);
    return result;
}

}  // namespace handson::records
