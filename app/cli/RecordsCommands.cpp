// handson-cli experiment, export and trainer: the records of app/records from the command line.

#include <handson/records/Experiment.h>
#include <handson/records/Export.h>
#include <handson/records/Records.h>
#include <handson/records/TrialData.h>
#include <handson/report/Report.h>
#include <handson/trial/TrialRun.h>
#include <handson/xapi/Lrs.h>

#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "Commands.h"

namespace handson::cli {

bool wholeNumber(const std::string& text, long lo, long hi, long* out) {
    char* end = nullptr;
    const long n = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || n < lo || n > hi) return false;
    *out = n;
    return true;
}

namespace {

constexpr const char* kExperimentUsage =
    "usage: handson-cli experiment --report DIR [--trainees N] [--trials K] [--tasks LIST]\n"
    "                              [--methods LIST] [--seed S] [--jobs N] [--db URL] [--quiet]\n"
    "                              [--shard K/N] [--protocol paper] [--open-loop]\n"
    "                              [--ablations LIST|all] [--xapi [--lrs URL]]\n"
    "\n"
    "Runs the paper's comparison with synthetic trainees: N trainees x K trials x tasks x\n"
    "methods, every trial written to the records, and writes a report in DIR: index.html with\n"
    "the summary tables and bar charts (charts/*.png), summary.json with the exact numbers,\n"
    "summary.csv and trials.csv. Progress and the time left go to stderr. A trial the records\n"
    "hold already (the same trainee, task, method and trial number) is not run again: an\n"
    "interrupted experiment started again runs what is missing, and one whose trials are all\n"
    "stored (merged shards) only writes the report.\n"
    "\n"
    "  --trainees N   synthetic trainees (default 2; the paper had 32)\n"
    "  --trials K     trials of each task with each method per trainee (default 1; paper 3)\n"
    "  --tasks LIST   comma-separated: SCENE/TASK, a task id, a scene name (all its tasks) or\n"
    "                 all (default all; 'handson-cli scenes' lists them)\n"
    "  --methods LIST comma-separated of ours, physics, gesture, controller (default all four)\n"
    "  --seed S       the experiment's seed (default 1): the same seed, the same trials\n"
    "  --jobs N       trials simulated at once, one thread each (default: the machine's\n"
    "                 cores); the records are written in the plan's order and do not depend\n"
    "                 on it\n"
    "  --db URL       the records (default $HANDSON_DB, else the user's SQLite file):\n"
    "                 sqlite:PATH or postgresql://USER[:PASSWORD]@HOST[:PORT]/DATABASE\n"
    "  --shard K/N    run only shard K of N of the plan (every N-th trial from the K-th), e.g.\n"
    "                 one task of a Slurm job array; the shards' records go to one server or\n"
    "                 are merged ('handson-cli merge'); --report is optional with a shard\n"
    "  --protocol paper  the paper's plan: 32 trainees x 3 trials x every task x the four\n"
    "                 methods (options given besides it win)\n"
    "  --ablations LIST  ablations crossed with ours, each a method 'ours+NAME' in the\n"
    "                 records and the report: no-bind, block-fast-grasps, eq2-undamped,\n"
    "                 constant-stiffness, no-pad-wrap, or all (docs/experiment.md)\n"
    "  --xapi         send each trial's xAPI statements to the LRS of --lrs or\n"
    "                 $HANDSON_XAPI_URL as it is stored, through the offline queue beside the\n"
    "                 database (what waits is sent first; an HTTPS LRS of the company's own\n"
    "                 certificate authority: $HANDSON_XAPI_CA_FILE; docs/xapi.md)\n"
    "  --open-loop    trainees that replay the reference script whatever happens (before\n"
    "                 issue 16); by default a trainee watches the scene, grasps again a part\n"
    "                 it dropped and places again what missed\n"
    "  --quiet        no progress bar\n";

constexpr const char* kMergeUsage =
    "usage: handson-cli merge --into URL FROM_URL...\n"
    "\n"
    "Copies every trainee and trial (steps, events, questionnaire, stored input) of each FROM\n"
    "database into the --into database, keeping the trials' ids, numbers and times: the records\n"
    "of experiment shards (--shard K/N) made one. A trial the target has already is skipped, so\n"
    "merging twice stores once. Trainer accounts are not copied. URLs as for --db (a bare path\n"
    "is a SQLite file).\n";

constexpr const char* kExportUsage =
    "usage: handson-cli export --out DIR [--format csv|json] [--pseudonymise] [--db URL]\n"
    "                          [--trainer NAME] [--raw-csv]\n"
    "\n"
    "Exports every trial (trials, steps, events and the summary per task and method, one file\n"
    "each, plus export.json saying what and from where). A trainer's export: the trainer's name\n"
    "from --trainer or $HANDSON_TRAINER, the password from $HANDSON_TRAINER_PASSWORD or the\n"
    "first line of stdin. --pseudonymise replaces trainee ids by salted hashes and leaves out\n"
    "names, comments and workstations, for sharing outside the company.\n"
    "CSV text cells that begin with = + - @ tab or CR get a leading ' so that no spreadsheet\n"
    "runs them as formulas; --raw-csv writes them exactly as stored (JSON is always exact).\n";

constexpr const char* kTrainerUsage =
    "usage: handson-cli trainer add NAME [--db URL] [--as TRAINER]\n"
    "       handson-cli trainer list [--db URL]\n"
    "\n"
    "add: a trainer account. The new password (8 characters or more) comes from\n"
    "$HANDSON_NEW_PASSWORD or the first line of stdin. The first trainer of a database may be\n"
    "added by anyone; later ones only --as an existing trainer, whose password comes from\n"
    "$HANDSON_TRAINER_PASSWORD or the next line of stdin. Passwords are stored salted and hashed\n"
    "(PBKDF2-SHA256), never in plain text.\n"
    "list: whether the database has trainers (names are not listed).\n";

/// A secret from the environment, or a line of stdin (not echoed on a terminal).
std::string secret(const char* env, const char* prompt) {
    if (const char* v = std::getenv(env); v && *v) return v;
    const bool tty = ::isatty(STDIN_FILENO) != 0;
    termios saved{};
    if (tty) {
        std::fprintf(stderr, "%s: ", prompt);
        ::tcgetattr(STDIN_FILENO, &saved);
        termios quiet = saved;
        quiet.c_lflag &= ~static_cast<tcflag_t>(ECHO);
        ::tcsetattr(STDIN_FILENO, TCSANOW, &quiet);
    }
    std::string line;
    std::getline(std::cin, line);
    if (tty) {
        ::tcsetattr(STDIN_FILENO, TCSANOW, &saved);
        std::fputc('\n', stderr);
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
}

std::vector<std::string> splitList(const std::string& text) {
    std::vector<std::string> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        const auto a = item.find_first_not_of(' ');
        const auto b = item.find_last_not_of(' ');
        if (a != std::string::npos) out.push_back(item.substr(a, b - a + 1));
    }
    return out;
}

std::string clock(double seconds) {
    const long s = std::lround(std::max(0.0, seconds));
    char buf[32];
    if (s >= 3600)
        std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
    else
        std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
    return buf;
}

void drawProgress(const records::ExperimentProgress& p, bool tty) {
    constexpr int kWidth = 28;
    const int filled = p.total > 0 ? kWidth * p.done / p.total : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    const std::string left = p.done > 0 ? clock(p.remainingS) : "?";
    if (tty) {
        std::fprintf(stderr, "\r\033[K[%s] %d/%d  %s elapsed, %s left  %s", bar.c_str(), p.done,
                     p.total, clock(p.elapsedS).c_str(), left.c_str(), p.current.c_str());
        if (p.done == p.total) std::fputc('\n', stderr);
    } else {
        std::fprintf(stderr, "[%s] %d/%d  %s elapsed, %s left  %s\n", bar.c_str(), p.done, p.total,
                     clock(p.elapsedS).c_str(), left.c_str(), p.current.c_str());
    }
    std::fflush(stderr);
}

}  // namespace

std::string readSecret(const char* env, const char* prompt) {
    return secret(env, prompt);
}

int experimentCommand(const std::vector<std::string>& args) {
    long trainees = 2, trials = 1, seed = 1;
    long jobs = std::max(1L, static_cast<long>(std::thread::hardware_concurrency()));
    long shard = 1, shards = 1;
    std::string tasksText = "all", methodsText = "ours,physics,gesture,controller", db, reportDir;
    bool quiet = false, openLoop = false, sendXapi = false;
    std::string protocol, ablationsText, lrs;
    bool traineesGiven = false, trialsGiven = false, tasksGiven = false, methodsGiven = false;
    std::string command = "handson-cli experiment";
    for (const std::string& a : args)
        command += " " + a;
    // the command line goes into the report: never with a password in it
    command = records::redactSecrets(command);
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool value = i + 1 < args.size();
        if (a == "--help" || a == "-h") {
            std::fputs(kExperimentUsage, stdout);
            return kExitOk;
        } else if (a == "--quiet") {
            quiet = true;
        } else if (a == "--ablations" && value) {
            ablationsText = args[++i];
        } else if (a == "--open-loop") {
            openLoop = true;
        } else if (a == "--xapi") {
            sendXapi = true;
        } else if (a == "--lrs" && value) {
            lrs = args[++i];
        } else if (a == "--protocol" && value) {
            protocol = args[++i];
            if (protocol != "paper") {
                std::fprintf(stderr,
                             "handson-cli experiment: --protocol knows 'paper' (32 trainees x 3 "
                             "trials x every task x the four methods), not '%s'\n",
                             protocol.c_str());
                return kExitUsage;
            }
        } else if (a == "--trainees" && value) {
            traineesGiven = true;
            if (!wholeNumber(args[++i], 1, 10000, &trainees)) {
                std::fprintf(stderr, "handson-cli experiment: --trainees needs 1 to 10000\n");
                return kExitUsage;
            }
        } else if (a == "--trials" && value) {
            trialsGiven = true;
            if (!wholeNumber(args[++i], 1, 1000, &trials)) {
                std::fprintf(stderr, "handson-cli experiment: --trials needs 1 to 1000\n");
                return kExitUsage;
            }
        } else if (a == "--seed" && value) {
            if (!wholeNumber(args[++i], 0, 2147483647L, &seed)) {
                std::fprintf(stderr, "handson-cli experiment: --seed needs a whole number >= 0\n");
                return kExitUsage;
            }
        } else if (a == "--jobs" && value) {
            if (!wholeNumber(args[++i], 1, 256, &jobs)) {
                std::fprintf(stderr, "handson-cli experiment: --jobs needs 1 to 256\n");
                return kExitUsage;
            }
        } else if (a == "--shard" && value) {
            const std::string& v = args[++i];
            const auto slash = v.find('/');
            if (slash == std::string::npos ||
                !wholeNumber(v.substr(slash + 1), 1, 100000, &shards) ||
                !wholeNumber(v.substr(0, slash), 1, shards, &shard)) {
                std::fprintf(stderr,
                             "handson-cli experiment: --shard needs K/N with 1 <= K <= N, not "
                             "'%s'\n",
                             v.c_str());
                return kExitUsage;
            }
        } else if (a == "--tasks" && value) {
            tasksText = args[++i];
            tasksGiven = true;
        } else if (a == "--methods" && value) {
            methodsText = args[++i];
            methodsGiven = true;
        } else if (a == "--db" && value) {
            db = args[++i];
        } else if (a == "--report" && value) {
            reportDir = args[++i];
        } else {
            std::fprintf(stderr,
                         "handson-cli experiment: unknown option or missing value '%s'\n\n%s",
                         records::redactSecrets(a).c_str(), kExperimentUsage);
            return kExitUsage;
        }
    }
    if (!protocol.empty()) {
        // the paper's plan (Sec. 5): 32 subjects x 3 trials of every task with each method;
        // what the command line names besides wins
        if (!traineesGiven) trainees = 32;
        if (!trialsGiven) trials = 3;
        if (!tasksGiven) tasksText = "all";
        if (!methodsGiven) methodsText = "ours,physics,gesture,controller";
    }
    if (reportDir.empty() && shards == 1) {
        std::fprintf(stderr, "handson-cli experiment: --report DIR is required\n\n%s",
                     kExperimentUsage);
        return kExitUsage;
    }
    records::ExperimentPlan plan;
    plan.trainees = static_cast<int>(trainees);
    plan.trials = static_cast<int>(trials);
    plan.seed = static_cast<unsigned>(seed);
    plan.jobs = static_cast<int>(jobs);
    plan.shard = static_cast<int>(shard);
    plan.shards = static_cast<int>(shards);
    plan.closedLoop = !openLoop;
    try {
        for (const std::string& m : splitList(methodsText))
            plan.methods.push_back(methodFromName(m));
        plan.tasks = records::resolveTasks(splitList(tasksText));
        for (const std::string& a : splitList(ablationsText)) {
            if (a == "all") {
                for (const Ablation& known : ablations())
                    plan.ablations.push_back(known.name);
            } else {
                plan.ablations.push_back(methodVariantFromName("ours+" + a).ablation);
            }
        }
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "handson-cli experiment: %s\n", e.what());
        return kExitUsage;
    }
    if ((plan.methods.empty() && plan.ablations.empty()) || plan.tasks.empty()) {
        std::fprintf(stderr, "handson-cli experiment: --tasks and --methods name none\n");
        return kExitUsage;
    }
    std::string planText = std::to_string(trainees) + " trainees x " + std::to_string(trials) +
                           (trials == 1 ? " trial" : " trials") + " x ";
    for (std::size_t i = 0; i < plan.tasks.size(); ++i)
        planText += (i ? ", " : "") + plan.tasks[i].scene.name + "/" + plan.tasks[i].task;
    planText += " x ";
    for (std::size_t i = 0; i < plan.methods.size(); ++i)
        planText += (i ? ", " : "") + std::string(methodName(plan.methods[i]));
    for (std::size_t i = 0; i < plan.ablations.size(); ++i)
        planText += (i || !plan.methods.empty() ? ", ours+" : "ours+") + plan.ablations[i];
    if (shards > 1)
        planText += " (shard " + std::to_string(shard) + "/" + std::to_string(shards) + ")";
    planText += openLoop ? "; open-loop trainees" : "; closed-loop trainees";

    auto recordsDb = records::Records::open(db.empty() ? records::defaultDatabaseUrl() : db);
    std::fprintf(stderr, "experiment: %s; records %s%s\n", planText.c_str(),
                 recordsDb->url().redacted().c_str(),
                 recordsDb->connected() ? "" : " (unreachable: trials go to the outbox)");
    // learning records: what waits goes first, then each trial as it is stored
    std::unique_ptr<xapi::XapiSink> sink;
    xapi::FlushResult xapiTotal;
    std::map<std::string, records::Trainee> xapiTrainees;
    const auto addUp = [&](const xapi::FlushResult& r) {
        xapiTotal.sent += r.sent;
        xapiTotal.refused += r.refused;
        xapiTotal.waiting = r.waiting;
        xapiTotal.error = r.error;
        for (const std::string& why : r.refusals)
            std::fprintf(stderr, "\nhandson-cli experiment: xAPI: %s\n", why.c_str());
    };
    if (sendXapi) {
        xapi::LrsConfig config = xapi::lrsConfigFromEnvironment();
        if (!lrs.empty()) config.endpoint = lrs;
        if (config.endpoint.empty()) {
            std::fprintf(stderr,
                         "handson-cli experiment: --xapi needs --lrs URL or $HANDSON_XAPI_URL\n");
            return kExitUsage;
        }
        sink = std::make_unique<xapi::XapiSink>(
            config, xapi::defaultQueuePath(db.empty() ? records::defaultDatabaseUrl() : db));
        addUp(sink->flush());
    }
    const bool tty = ::isatty(STDERR_FILENO) != 0;
    const records::ExperimentResult run = records::runExperiment(
        *recordsDb, plan,
        [&](const records::ExperimentProgress& p) {
            if (!quiet) drawProgress(p, tty);
        },
        [&](const records::TrialRecord& t, const SceneDescription& scene) {
            if (!sink) return;
            auto it = xapiTrainees.find(t.traineeId);
            if (it == xapiTrainees.end()) {
                records::Trainee who;
                who.id = t.traineeId;
                for (const records::Trainee& known : recordsDb->trainees()) {
                    if (known.id == t.traineeId) who = known;
                }
                it = xapiTrainees.emplace(t.traineeId, who).first;
            }
            const std::string pseudonym = sink->config().actor.pseudonymise
                                              ? recordsDb->pseudonymOf(t.traineeId)
                                              : std::string();
            addUp(sink->send(t, it->second, pseudonym, &scene));
        });
    if (sink) {
        const xapi::QueueStatus s = sink->status();
        std::fprintf(stderr,
                     "experiment: xAPI to %s: %d statements sent, %d refused, %d waiting%s%s\n",
                     xapi::redactedEndpoint(sink->config().endpoint).c_str(), xapiTotal.sent,
                     xapiTotal.refused, s.waiting, xapiTotal.error.empty() ? "" : ": ",
                     xapiTotal.error.c_str());
    }

    // the report from what the records hold (each synthetic trainee may read their own)
    std::vector<records::TrialRecord> stored;
    std::vector<records::Trainee> reported;
    if (run.queued == 0) {
        const std::set<std::string> ids(run.trialIds.begin(), run.trialIds.end());
        std::set<std::string> owners;
        for (int i = 0; i < plan.trainees; ++i) {
            auto t = recordsDb->traineeByName(records::syntheticTraineeName(plan.seed, i));
            if (t && owners.insert(t->id).second) reported.push_back(*t);
        }
        for (const std::string& owner : owners) {
            for (records::TrialRecord& t : recordsDb->trials(recordsDb->asTrainee(owner))) {
                if (ids.count(t.id)) stored.push_back(std::move(t));
            }
        }
    } else {
        std::fprintf(stderr,
                     "handson-cli experiment: %d of %zu trials wait in the outbox (%s cannot be "
                     "reached); they are sent on the next run. No report until they are stored.\n",
                     run.queued, run.trialIds.size(), recordsDb->url().redacted().c_str());
        return kExitInputError;
    }
    if (run.present > 0)
        std::fprintf(stderr,
                     "experiment: %d of %zu trials were in the records already, not run again\n",
                     run.present, run.trialIds.size());
    if (reportDir.empty()) {
        std::printf("experiment: %d trials run in %s (%s), %d stored before\n", run.run,
                    clock(run.elapsedS).c_str(), recordsDb->url().redacted().c_str(), run.present);
        return kExitOk;
    }
    report::ReportInfo info;
    info.command = command;
    info.trainees = reported;
    info.seed = plan.seed;
    info.plan = planText;
    info.database = recordsDb->url().redacted();
    info.version = records::appVersion();
    const report::ReportResult report = report::writeReport(reportDir, stored, info);
    std::printf("experiment: %zu trials in %s (%s)\nreport: %s\n", stored.size(),
                clock(run.elapsedS).c_str(), recordsDb->url().redacted().c_str(),
                report.files.front().c_str());
    if (!report.charts)
        std::fprintf(stderr, "handson-cli experiment: no charts: %s\n", report.chartsNote.c_str());
    for (const records::SummaryRow& r : records::summarise(stored)) {
        char time[32] = "—";
        if (r.completionTime.mean)
            std::snprintf(time, sizeof time, "%.2f s", *r.completionTime.mean);
        std::printf("  %-32s %-10s n=%-3d success %5.1f%%  time %-9s  drops/trial %.2f\n",
                    (r.scene + "/" + r.task).c_str(), r.method.c_str(), r.n,
                    100.0 * r.success.mean.value_or(0.0), time, r.drops.mean.value_or(0.0));
    }
    return kExitOk;
}

int mergeCommand(const std::vector<std::string>& args) {
    std::string into;
    std::vector<std::string> from;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kMergeUsage, stdout);
            return kExitOk;
        } else if (a == "--into" && i + 1 < args.size()) {
            into = args[++i];
        } else if (a.rfind("--", 0) == 0) {
            std::fprintf(stderr, "handson-cli merge: unknown option or missing value '%s'\n\n%s",
                         records::redactSecrets(a).c_str(), kMergeUsage);
            return kExitUsage;
        } else {
            from.push_back(a);
        }
    }
    if (into.empty() || from.empty()) {
        std::fprintf(
            stderr,
            "handson-cli merge: --into URL and at least one database to merge are needed\n\n%s",
            kMergeUsage);
        return kExitUsage;
    }
    auto target = records::Records::open(into);
    if (!target->connected()) {
        std::fprintf(stderr, "handson-cli merge: %s cannot be reached; nothing merged\n",
                     target->url().redacted().c_str());
        return kExitInputError;
    }
    int queued = 0;
    for (const std::string& url : from) {
        const records::DatabaseUrl parsed = records::parseDatabaseUrl(url);
        if (parsed.redacted() == target->url().redacted()) {
            std::fprintf(stderr, "handson-cli merge: %s is the target itself\n",
                         parsed.redacted().c_str());
            return kExitUsage;
        }
        if (parsed.kind == records::DatabaseUrl::Kind::Sqlite &&
            !std::ifstream(parsed.path).good()) {
            std::fprintf(stderr, "handson-cli merge: %s: no such database file\n",
                         parsed.path.c_str());
            return kExitInputError;
        }
        auto source = records::Records::open(url);
        if (!source->connected()) {
            std::fprintf(stderr, "handson-cli merge: %s cannot be reached\n",
                         source->url().redacted().c_str());
            return kExitInputError;
        }
        const records::MergeResult m = records::mergeRecords(*source, *target);
        queued += m.queued;
        std::printf("merge: %s: %d trainees, %d trials copied, %d already there%s\n",
                    source->url().redacted().c_str(), m.trainees, m.copied, m.present,
                    m.queued ? (", " + std::to_string(m.queued) + " to the outbox").c_str() : "");
    }
    return queued ? kExitInputError : kExitOk;
}

int exportCommand(const std::vector<std::string>& args) {
    std::string db, out, format = "csv", trainer;
    bool pseudonymise = false;
    records::CsvCells cells = records::CsvCells::Safe;
    if (const char* t = std::getenv("HANDSON_TRAINER")) trainer = t;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool value = i + 1 < args.size();
        if (a == "--help" || a == "-h") {
            std::fputs(kExportUsage, stdout);
            return kExitOk;
        } else if (a == "--pseudonymise" || a == "--pseudonymize") {
            pseudonymise = true;
        } else if (a == "--raw-csv") {
            cells = records::CsvCells::Raw;
        } else if (a == "--db" && value) {
            db = args[++i];
        } else if (a == "--out" && value) {
            out = args[++i];
        } else if (a == "--format" && value) {
            format = args[++i];
        } else if (a == "--trainer" && value) {
            trainer = args[++i];
        } else {
            std::fprintf(stderr, "handson-cli export: unknown option or missing value '%s'\n\n%s",
                         records::redactSecrets(a).c_str(), kExportUsage);
            return kExitUsage;
        }
    }
    if (out.empty() || trainer.empty()) {
        std::fprintf(stderr,
                     "handson-cli export: --out and a trainer (--trainer or "
                     "$HANDSON_TRAINER) are required\n\n%s",
                     kExportUsage);
        return kExitUsage;
    }
    records::ExportFormat fmt;
    try {
        fmt = records::exportFormatFromName(format);
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "handson-cli export: %s\n", e.what());
        return kExitUsage;
    }
    auto recordsDb = records::Records::open(db.empty() ? records::defaultDatabaseUrl() : db);
    const std::string password = secret("HANDSON_TRAINER_PASSWORD", "trainer's password");
    try {
        const records::Viewer viewer = recordsDb->asTrainer(trainer, password);
        const records::ExportResult r =
            records::exportRecords(*recordsDb, viewer, out, fmt, pseudonymise, cells);
        std::printf("exported %d trials of %d trainees%s from %s:\n", r.trials, r.trainees,
                    pseudonymise ? " (pseudonymised)" : "", recordsDb->url().redacted().c_str());
        for (const std::string& f : r.files)
            std::printf("  %s\n", f.c_str());
    } catch (const records::AccessDenied& e) {
        std::fprintf(stderr, "handson-cli export: %s\n", e.what());
        return kExitInputError;
    }
    return kExitOk;
}

int trainerCommand(const std::vector<std::string>& args) {
    if (args.empty() || args[0] == "--help" || args[0] == "-h") {
        std::fputs(kTrainerUsage, args.empty() ? stderr : stdout);
        return args.empty() ? kExitUsage : kExitOk;
    }
    const std::string action = args[0];
    std::string name, db, as;
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool value = i + 1 < args.size();
        if (a == "--db" && value) {
            db = args[++i];
        } else if (a == "--as" && value) {
            as = args[++i];
        } else if (action == "add" && name.empty() && a.rfind("--", 0) != 0) {
            name = a;
        } else {
            std::fprintf(stderr, "handson-cli trainer: unknown option or missing value '%s'\n\n%s",
                         records::redactSecrets(a).c_str(), kTrainerUsage);
            return kExitUsage;
        }
    }
    auto recordsDb = records::Records::open(db.empty() ? records::defaultDatabaseUrl() : db);
    if (action == "list") {
        std::printf("%s: %s\n", recordsDb->url().redacted().c_str(),
                    recordsDb->hasTrainers() ? "has trainers" : "no trainers yet");
        return kExitOk;
    }
    if (action != "add" || name.empty()) {
        std::fprintf(stderr, "handson-cli trainer: expected 'add NAME' or 'list'\n\n%s",
                     kTrainerUsage);
        return kExitUsage;
    }
    const std::string password = secret("HANDSON_NEW_PASSWORD", "new trainer's password");
    try {
        if (recordsDb->hasTrainers()) {
            if (as.empty()) {
                std::fprintf(stderr,
                             "handson-cli trainer: the database has trainers: add one "
                             "--as an existing trainer\n");
                return kExitUsage;
            }
            const records::Viewer by = recordsDb->asTrainer(
                as, secret("HANDSON_TRAINER_PASSWORD", "your (the existing trainer's) password"));
            recordsDb->addTrainer(name, password, &by);
        } else {
            recordsDb->addTrainer(name, password);
        }
    } catch (const records::AccessDenied& e) {
        std::fprintf(stderr, "handson-cli trainer: %s\n", e.what());
        return kExitInputError;
    } catch (const std::invalid_argument& e) {
        std::fprintf(stderr, "handson-cli trainer: %s\n", e.what());
        return kExitInputError;
    }
    std::printf("trainer '%s' added to %s\n", name.c_str(), recordsDb->url().redacted().c_str());
    return kExitOk;
}

}  // namespace handson::cli
