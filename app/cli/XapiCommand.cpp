// handson-cli xapi: the trials as xAPI statements (app/xapi, docs/xapi.md).

#include <handson/records/Database.h>
#include <handson/records/Records.h>
#include <handson/scenes/Resources.h>
#include <handson/xapi/Lrs.h>

#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>

#include "Commands.h"

namespace handson::cli {
namespace {

constexpr const char* kXapiUsage =
    "usage: handson-cli xapi preview TRIAL [--db URL] [--trainer NAME] [ACTOR OPTIONS]\n"
    "       handson-cli xapi send [--since WHEN] [--db URL] [--trainer NAME] [--lrs URL]\n"
    "                             [--queue FILE] [ACTOR OPTIONS]\n"
    "       handson-cli xapi status [--db URL] [--lrs URL] [--queue FILE]\n"
    "\n"
    "A trial as xAPI statements (attempted the task; completed or interacted per step;\n"
    "completed the task; passed or failed), sent to a learning record store's statements\n"
    "resource. Statements wait in an offline queue (beside a SQLite database: FILE.xapi-queue)\n"
    "until the LRS takes them; their ids are the trial's, so sending twice stores once.\n"
    "\n"
    "preview  prints the statements of the trial with that id (JSON), sending nothing\n"
    "send     queues every stored trial this LRS has not taken (started at or after --since,\n"
    "         ISO 8601, e.g. 2026-12-01 or 2026-12-01T08:00:00Z), then sends what waits\n"
    "status   what waits in the queue, what the LRS refused, the last problem\n"
    "\n"
    "  --db URL       the records (default $HANDSON_DB, else the user's SQLite file)\n"
    "  --trainer NAME a trainer (or $HANDSON_TRAINER; password from $HANDSON_TRAINER_PASSWORD\n"
    "                 or stdin): reading everyone's trials is a trainer's\n"
    "  --lrs URL      the LRS's xAPI endpoint (or $HANDSON_XAPI_URL), e.g.\n"
    "                 https://lrs.example.com/data/xAPI/; the key and secret come from\n"
    "                 $HANDSON_XAPI_KEY and $HANDSON_XAPI_SECRET and are never printed\n"
    "  --lrs-ca FILE  HTTPS: the certificate authorities (PEM) to trust for the LRS, e.g. the\n"
    "                 company's own (or $HANDSON_XAPI_CA_FILE; default the system's); the\n"
    "                 certificate and host name are always checked\n"
    "  --queue FILE   the offline queue (default beside the database)\n"
    "actor options (or $HANDSON_XAPI_ACTOR, $HANDSON_XAPI_HOME_PAGE, $HANDSON_XAPI_PSEUDONYMISE):\n"
    "  --actor account|mbox  the trainee as an account (id on --home-page; the default) or\n"
    "                 an e-mail address (the trainee's name must be one)\n"
    "  --home-page URL  the system the accounts are on (default the workstation's page under\n"
    "                 https://w3id.org/handson/xapi/workstation/)\n"
    "  --pseudonymise the trainee's pseudonym (salted hash of the database) instead of id and\n"
    "                 name\n"
    "\n"
    "exit status: 0 done (send: every statement taken), 1 a problem (the LRS away or refusing:\n"
    "its message is shown; what was not taken stays queued), 2 bad options\n";

struct Options {
    std::string action, trial, since, db, trainer, lrs, queue;
    xapi::LrsConfig config;
};

int usageError(const std::string& what) {
    std::fprintf(stderr, "handson-cli xapi: %s\n\n%s", what.c_str(), kXapiUsage);
    return kExitUsage;
}

// the scenes the statements take their names from: the built-in ones, by name
const SceneDescription* sceneNamed(const std::string& name) {
    static std::map<std::string, std::optional<SceneDescription>> cache;
    auto it = cache.find(name);
    if (it == cache.end()) {
        std::optional<SceneDescription> s;
        try {
            s = findScene(name);
        } catch (const std::exception&) {
        }
        it = cache.emplace(name, std::move(s)).first;
    }
    return it->second ? &*it->second : nullptr;
}

void printFlush(const xapi::FlushResult& r, const xapi::QueueStatus& s) {
    std::printf("xapi: %d statements sent, %d refused, %d waiting; %d trials taken by this LRS\n",
                r.sent, r.refused, r.waiting, s.trialsSent);
    for (const std::string& why : r.refusals)
        std::fprintf(stderr, "handson-cli xapi: %s\n", why.c_str());
    if (!r.error.empty())
        std::fprintf(stderr, "handson-cli xapi: %s; the statements stay queued\n", r.error.c_str());
}

}  // namespace

int xapiCommand(const std::vector<std::string>& args) {
    if (args.empty()) {
        std::fputs(kXapiUsage, stderr);
        return kExitUsage;
    }
    Options o;
    o.config = xapi::lrsConfigFromEnvironment();
    if (const char* t = std::getenv("HANDSON_TRAINER")) o.trainer = t;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        const bool value = i + 1 < args.size();
        if (a == "--help" || a == "-h") {
            std::fputs(kXapiUsage, stdout);
            return kExitOk;
        } else if (i == 0 && (a == "preview" || a == "send" || a == "status")) {
            o.action = a;
        } else if (o.action == "preview" && o.trial.empty() && a.rfind("--", 0) != 0) {
            o.trial = a;
        } else if (a == "--since" && value) {
            o.since = args[++i];
        } else if (a == "--db" && value) {
            o.db = args[++i];
        } else if (a == "--trainer" && value) {
            o.trainer = args[++i];
        } else if (a == "--lrs" && value) {
            o.config.endpoint = args[++i];
        } else if (a == "--lrs-ca" && value) {
            o.config.caFile = args[++i];
        } else if (a == "--queue" && value) {
            o.queue = args[++i];
        } else if (a == "--actor" && value) {
            const std::string k = args[++i];
            if (k != "account" && k != "mbox") return usageError("--actor is account or mbox");
            o.config.actor.kind =
                k == "mbox" ? xapi::ActorOptions::Kind::Mbox : xapi::ActorOptions::Kind::Account;
        } else if (a == "--home-page" && value) {
            o.config.actor.homePage = args[++i];
        } else if (a == "--pseudonymise" || a == "--pseudonymize") {
            o.config.actor.pseudonymise = true;
        } else {
            return usageError("unknown option or missing value '" + records::redactSecrets(a) +
                              "'");
        }
    }
    if (o.action.empty()) return usageError("say preview, send or status");
    if (o.action == "preview" && o.trial.empty()) return usageError("preview needs a trial id");
    if (o.action != "preview" && o.config.endpoint.empty())
        return usageError("no LRS: give --lrs URL or $HANDSON_XAPI_URL");
    if (o.action != "status" && o.trainer.empty())
        return usageError("a trainer (--trainer or $HANDSON_TRAINER) reads the trials");
    std::string since;
    if (!o.since.empty()) {
        // a date alone is that day from midnight UTC; compared as ISO 8601 text
        since = o.since.size() == 10 ? o.since + "T00:00:00.000Z" : o.since;
        if (since.size() < 19 || since[4] != '-' || since[7] != '-' || since[10] != 'T')
            return usageError("--since takes an ISO 8601 date or time, e.g. 2026-12-01");
    }

    const std::string dbUrl = o.db.empty() ? records::defaultDatabaseUrl() : o.db;
    auto recordsDb = records::Records::open(dbUrl);
    const std::string queuePath = o.queue.empty() ? xapi::defaultQueuePath(dbUrl) : o.queue;

    if (o.action == "status") {
        const xapi::StatementQueue queue(queuePath);
        const xapi::QueueStatus s = queue.status(o.config.endpoint);
        std::printf(
            "xapi: LRS %s, queue %s\n  waiting   %d statements\n  refused   %d\n  "
            "trials    %d taken\n",
            xapi::redactedEndpoint(o.config.endpoint).c_str(), queuePath.c_str(), s.waiting,
            s.refused, s.trialsSent);
        if (!s.lastError.empty()) std::printf("  last problem  %s\n", s.lastError.c_str());
        return s.waiting || s.refused ? kExitInputError : kExitOk;
    }

    const std::string password = readSecret("HANDSON_TRAINER_PASSWORD", "trainer's password");
    const records::Viewer viewer = recordsDb->asTrainer(o.trainer, password);
    std::map<std::string, records::Trainee> trainees;
    for (const records::Trainee& t : recordsDb->allTrainees(viewer))
        trainees[t.id] = t;
    const auto statementsOf = [&](const records::TrialRecord& t) {
        xapi::StatementInput in;
        in.trial = &t;
        if (auto it = trainees.find(t.traineeId); it != trainees.end()) in.trainee = it->second;
        if (o.config.actor.pseudonymise) in.pseudonym = recordsDb->pseudonymOf(t.traineeId);
        if (const SceneDescription* s = sceneNamed(t.scene)) in.names = xapi::taskNames(*s, t.task);
        return xapi::trialStatements(in, o.config.actor);
    };

    if (o.action == "preview") {
        const auto trial = recordsDb->trial(viewer, o.trial);
        if (!trial) {
            std::fprintf(stderr, "handson-cli xapi: no trial %s in %s\n", o.trial.c_str(),
                         recordsDb->url().redacted().c_str());
            return kExitInputError;
        }
        try {
            const nlohmann::json out = statementsOf(*trial);
            std::printf("%s\n", out.dump(2).c_str());
        } catch (const xapi::StatementError& e) {
            std::fprintf(stderr, "handson-cli xapi: %s\n", e.what());
            return kExitInputError;
        }
        return kExitOk;
    }

    // send: what this LRS has not taken, oldest first
    xapi::StatementQueue queue(queuePath);
    const xapi::LrsClient client(o.config);
    int queuedTrials = 0, skipped = 0, unbuildable = 0;
    for (const records::TrialRecord& t : recordsDb->trials(viewer)) {
        if (!since.empty() && t.startedAt < since) continue;
        if (queue.sent(o.config.endpoint, t.id)) {
            ++skipped;
            continue;
        }
        try {
            queue.enqueue(o.config.endpoint, t.id, statementsOf(t));
            ++queuedTrials;
        } catch (const xapi::StatementError& e) {
            ++unbuildable;
            std::fprintf(stderr, "handson-cli xapi: %s\n", e.what());
        }
    }
    std::printf("xapi: %d trials queued for %s (%d taken before)\n", queuedTrials,
                xapi::redactedEndpoint(o.config.endpoint).c_str(), skipped);
    const xapi::FlushResult r = queue.flush(client);
    printFlush(r, queue.status(o.config.endpoint));
    return r.error.empty() && r.refused == 0 && unbuildable == 0 ? kExitOk : kExitInputError;
}

}  // namespace handson::cli
