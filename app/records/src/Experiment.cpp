#include <handson/records/Experiment.h>

#include <handson/records/TrialData.h>
#include <handson/scenes/Resources.h>
#include <handson/trial/TrialRun.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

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

/// splitmix64: well-spread seeds from small numbers
std::uint64_t mix(std::uint64_t x) {
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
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
    const std::uint64_t h = mix(mix(mix(seed) + static_cast<std::uint64_t>(trainee)) +
                                static_cast<std::uint64_t>(trial));
    return static_cast<unsigned>(h & 0x7fffffffU);
}

std::string syntheticTraineeName(unsigned seed, int trainee) {
    char name[64];
    std::snprintf(name, sizeof name, "synthetic %02d (seed %u)", trainee + 1, seed);
    return name;
}

ExperimentResult runExperiment(Records& records, const ExperimentPlan& plan,
                               const std::function<void(const ExperimentProgress&)>& progress) {
    if (plan.trainees < 1 || plan.trials < 1 || plan.tasks.empty() || plan.methods.empty())
        throw std::invalid_argument(
            "an experiment needs at least one trainee, trial, task and "
            "method");
    const auto start = std::chrono::steady_clock::now();
    const auto seconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    ExperimentResult result;
    ExperimentProgress p;
    p.total = plan.trainees * plan.trials * static_cast<int>(plan.tasks.size()) *
              static_cast<int>(plan.methods.size());
    const std::string workstation = plan.workstation.empty() ? workstationName() : plan.workstation;
    for (int i = 0; i < plan.trainees; ++i) {
        const Trainee trainee = records.ensureTrainee(syntheticTraineeName(plan.seed, i));
        const Session session = records.startSession(trainee.id, workstation);
        for (int k = 0; k < plan.trials; ++k) {
            const unsigned seed = traineeSeed(plan.seed, i, k);
            for (const ExperimentTask& task : plan.tasks) {
                for (InteractionMethod method : plan.methods) {
                    p.current = trainee.name + " · " + task.scene.name + "/" + task.task + " · " +
                                std::string(methodName(method)) + " · trial " +
                                std::to_string(k + 1);
                    p.elapsedS = seconds();
                    p.remainingS = p.done > 0 ? p.elapsedS / p.done * (p.total - p.done) : 0.0;
                    if (progress) progress(p);
                    const TrialInput input = scriptTrialInput(task.scriptText, task.scriptFile,
                                                              task.scene, method, seed, task.task);
                    const std::string startedAt = utcNow();
                    const TrialReport report = runTrial(task.scene, task.task, input, method);
                    TrialRecord record = recordFromReport(
                        report, trainee.id, session.id,
                        storeScript(task.scriptText, task.scriptFile, seed, input.description));
                    record.startedAt = startedAt;
                    record.endedAt = utcNow();
                    record.workstation = workstation;
                    const SaveResult saved = records.saveTrial(std::move(record));
                    result.trialIds.push_back(saved.trialId);
                    if (saved.where == SaveResult::Where::Queued) ++result.queued;
                    ++p.done;
                }
            }
        }
    }
    p.elapsedS = result.elapsedS = seconds();
    p.remainingS = 0.0;
    p.current.clear();
    if (progress) progress(p);
    return result;
}

}  // namespace handson::records
