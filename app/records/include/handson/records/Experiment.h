#pragma once
// The paper's comparison, repeated: N synthetic trainees x K trials x tasks x methods, every
// trial written to the records. A synthetic trainee is a closed-loop controller following a
// task's reference hand script (app/trial Trainee.h), with a seed for its pace, wandering,
// measured tremor and reaction time; one trainee's trial k has the same seed for every method,
// as a subject repeats the same task with each method, and each method adds its motor model.

#include <handson/core/HandSettings.h>
#include <handson/records/Records.h>
#include <handson/scenes/Scene.h>

#include <functional>
#include <string>
#include <vector>

namespace handson::records {

struct ExperimentTask {
    SceneDescription scene;
    std::string task;
    std::string scriptFile, scriptText;  ///< the task's reference script
};

/// The tasks a list names: "all", a scene ("workbench": its tasks), a task id ("place-all") or
/// "SCENE/TASK". Throws std::invalid_argument naming what is unknown and what there is.
std::vector<ExperimentTask> resolveTasks(const std::vector<std::string>& names);

struct ExperimentPlan {
    int trainees = 2;
    int trials = 1;
    std::vector<ExperimentTask> tasks;
    std::vector<InteractionMethod> methods;
    /// ablations (app/trial TrialRun.h, ablations()) crossed with the assisted grasp: each adds
    /// the method "ours+NAME" to the plan, after the methods
    std::vector<std::string> ablations;
    unsigned seed = 1;
    std::string workstation;  ///< empty: this machine's name
    /// trials simulated at once, on as many threads; each trial alone (its own scene, hands and
    /// physics), saved to the records by the calling thread in the plan's order, so that the
    /// records are the same whatever the count
    int jobs = 1;
    /// this run's share of the plan: shard K of N (1-based) takes the trials whose place in
    /// the plan's order is K-1 modulo N; shards are independent and their records merge
    /// (mergeRecords) into what one run stores
    int shard = 1, shards = 1;
    /// closed-loop trainees (app/trial Trainee.h: they watch the scene, grasp again what they
    /// dropped, place again what missed), or, false, the reference script replayed as a
    /// seeded variation whatever happens (the trainees before issue 16)
    bool closedLoop = true;
};

/// The synthetic trainee seed of trainee `trainee` (0-based) in trial `trial` of experiment
/// `seed`: the input of that trial, for every task and method.
unsigned traineeSeed(unsigned seed, int trainee, int trial);
/// "synthetic 03 (seed 7)": names are unique in the records, one per trainee and seed.
std::string syntheticTraineeName(unsigned seed, int trainee);

struct ExperimentProgress {
    int done = 0, total = 0;
    double elapsedS = 0.0;
    double remainingS = 0.0;  ///< estimated from the trials done so far
    std::string current;      ///< "synthetic 01 (seed 7) · workbench/place-all · ours · trial 1"
};

struct ExperimentResult {
    /// the trials of the plan (of this shard), in the plan's order: run now or found stored
    std::vector<std::string> trialIds;
    int run = 0;      ///< trials simulated now
    int present = 0;  ///< trials the records had already (same trainee, task, method, number)
    int queued = 0;   ///< trials that went to the outbox
    double elapsedS = 0.0;
};

/// Runs the plan, saving each trial as it finishes, in the plan's order. A trial is numbered by
/// its trial in the plan (1..trials), and one the records hold already (the same trainee,
/// scene, task, method and number) is not run again: an experiment interrupted and started
/// again runs only what is missing. `progress` is called before each trial is saved (with one
/// job: before it runs) and once at the end. Throws std::invalid_argument for an empty plan,
/// fewer than one job or a shard outside 1..N; a trial that throws stops the experiment with
/// its error once the trials before it are saved.
/// `stored`, when given, is called on the calling thread with each trial run now once it is
/// saved (stored or queued; its id filled in) and its task's scene: what sends it to a learning
/// record store (app/xapi).
ExperimentResult runExperiment(
    Records& records, const ExperimentPlan& plan,
    const std::function<void(const ExperimentProgress&)>& progress = {},
    const std::function<void(const TrialRecord&, const SceneDescription&)>& stored = {});

}  // namespace handson::records
