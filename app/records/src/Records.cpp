#include <handson/core/PrintableText.h>
#include <handson/records/Export.h>
#include <handson/records/Password.h>
#include <handson/records/Records.h>

#include <QByteArray>
#include <QCoreApplication>
#include <QCryptographicHash>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QRandomGenerator>
#include <QSqlDatabase>
#include <QSqlDriver>
#include <QSqlError>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QStandardPaths>
#include <QStringList>
#include <QUuid>
#include <QVariant>

#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "Connection.h"
#include "Schema.h"

namespace handson::records {

std::string newUuid() {
    return QUuid::createUuid().toString(QUuid::WithoutBraces).toLower().toStdString();
}

std::string utcNow() {
    return QDateTime::currentDateTimeUtc().toString(Qt::ISODateWithMs).toStdString();
}

namespace {

QVariant optionalDouble(const std::optional<double>& v) {
    return v ? QVariant(*v) : QVariant(QVariant::Double);
}

std::string outboxDefaultPath(const DatabaseUrl& url) {
    if (url.kind == DatabaseUrl::Kind::Sqlite) return url.path + ".outbox";
    const QString base = QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation);
    const QByteArray key = QCryptographicHash::hash(
        QByteArray::fromStdString(url.host + ":" + std::to_string(url.port) + "/" + url.database +
                                  "/" + url.user),
        QCryptographicHash::Sha256);
    return QDir(base)
        .filePath("HandsOn/outbox-" + QString::fromLatin1(key.toHex().left(12)) + ".sqlite")
        .toStdString();
}

// --- the trial as JSON, for the outbox ------------------------------------------------------

nlohmann::json toJson(const TrialRecord& t, const std::string& traineeName,
                      const Session& session) {
    nlohmann::json steps = nlohmann::json::array(), events = nlohmann::json::array();
    for (const StepRecord& st : t.steps) {
        steps.push_back({st.index, st.step, st.done, st.availableAt, st.doneAt, st.wrongOrder,
                         st.torqueNm ? nlohmann::json(*st.torqueNm) : nlohmann::json(),
                         st.turns ? nlohmann::json(*st.turns) : nlohmann::json(), st.overTorque});
    }
    for (const EventRecord& e : t.events)
        events.push_back({e.seq, e.time, e.kind, e.step, e.part, e.detail});
    nlohmann::json j{
        {"id", t.id},
        {"trainee_id", t.traineeId},
        {"trainee_name", traineeName},
        {"session", {session.id, session.traineeId, session.startedAt, session.workstation}},
        {"scene", t.scene},
        {"task", t.task},
        {"method", t.method},
        {"trial_number", t.trialNumber},
        {"started_at", t.startedAt},
        {"ended_at", t.endedAt},
        {"completion_time_s", t.completionTime ? nlohmann::json(*t.completionTime) : nullptr},
        {"success", t.success},
        {"steps_completed", t.stepsCompleted},
        {"steps_total", t.stepsTotal},
        {"frame_rate_hz", t.frameRateHz},
        {"frame_ms", {t.frameMsMean, t.frameMsP50, t.frameMsP99}},
        {"frames", t.frames},
        {"drops", t.drops},
        {"flings", t.flings},
        {"wrong_order", t.wrongOrder},
        {"max_penetration_mm", t.maxPenetrationMm},
        {"max_slip_mm", t.maxSlipMm},
        {"app_version", t.appVersion},
        {"workstation", t.workstation},
        {"input",
         {t.input.format, t.input.description,
          QByteArray::fromStdString(t.input.data).toBase64().toStdString()}},
        {"steps", steps},
        {"events", events}};
    if (t.questionnaire) {
        const Questionnaire& a = *t.questionnaire;
        j["questionnaire"] = {a.comprehensibility, a.complexity, a.stability,
                              a.similarity,        a.comment,    a.answeredAt};
    }
    return j;
}

struct Queued {
    TrialRecord trial;
    std::string traineeName;
    Session session;
};

Queued fromJson(const nlohmann::json& j) {
    Queued out;
    TrialRecord& t = out.trial;
    t.id = j.at("id");
    t.traineeId = j.at("trainee_id");
    out.traineeName = j.at("trainee_name");
    const auto& se = j.at("session");
    out.session = Session{se.at(0), se.at(1), se.at(2), se.at(3)};
    t.sessionId = out.session.id;
    t.scene = j.at("scene");
    t.task = j.at("task");
    t.method = j.at("method");
    t.trialNumber = j.at("trial_number");
    t.startedAt = j.at("started_at");
    t.endedAt = j.at("ended_at");
    if (!j.at("completion_time_s").is_null())
        t.completionTime = j.at("completion_time_s").get<double>();
    t.success = j.at("success");
    t.stepsCompleted = j.at("steps_completed");
    t.stepsTotal = j.at("steps_total");
    t.frameRateHz = j.at("frame_rate_hz");
    t.frameMsMean = j.at("frame_ms").at(0);
    t.frameMsP50 = j.at("frame_ms").at(1);
    t.frameMsP99 = j.at("frame_ms").at(2);
    t.frames = j.at("frames");
    t.drops = j.at("drops");
    t.flings = j.at("flings");
    t.wrongOrder = j.at("wrong_order");
    t.maxPenetrationMm = j.at("max_penetration_mm");
    t.maxSlipMm = j.at("max_slip_mm");
    t.appVersion = j.at("app_version");
    t.workstation = j.at("workstation");
    const auto& in = j.at("input");
    t.input.format = in.at(0);
    t.input.description = in.at(1);
    t.input.data = QByteArray::fromBase64(QByteArray::fromStdString(in.at(2).get<std::string>()))
                       .toStdString();
    for (const auto& st : j.at("steps")) {
        StepRecord r{st.at(0), st.at(1),     st.at(2),     st.at(3), st.at(4),
                     st.at(5), std::nullopt, std::nullopt, false};
        // (an outbox written before the fastening fields has six)
        if (st.size() > 6 && !st.at(6).is_null()) r.torqueNm = st.at(6).get<double>();
        if (st.size() > 7 && !st.at(7).is_null()) r.turns = st.at(7).get<double>();
        if (st.size() > 8) r.overTorque = st.at(8).get<bool>();
        t.steps.push_back(std::move(r));
    }
    for (const auto& e : j.at("events"))
        t.events.push_back(EventRecord{e.at(0), e.at(1), e.at(2), e.at(3), e.at(4), e.at(5)});
    if (j.contains("questionnaire")) {
        const auto& a = j.at("questionnaire");
        t.questionnaire = Questionnaire{a.at(0), a.at(1), a.at(2), a.at(3), a.at(4), a.at(5)};
    }
    return out;
}

void checkQuestionnaire(const Questionnaire& a) {
    const std::pair<const char*, int> items[] = {{"comprehensibility", a.comprehensibility},
                                                 {"complexity", a.complexity},
                                                 {"stability", a.stability},
                                                 {"similarity", a.similarity}};
    for (const auto& [name, v] : items) {
        if (v < 0 || v > 10)
            throw std::invalid_argument(std::string("questionnaire: ") + name + " is " +
                                        std::to_string(v) + ", expected 0 to 10");
    }
}

}  // namespace

// --- Records ---------------------------------------------------------------------------------

namespace {
double unixSeconds() {
    return static_cast<double>(QDateTime::currentMSecsSinceEpoch()) / 1000.0;
}
}  // namespace

struct Records::Impl {
    OpenOptions options;
    Connection main;
    std::unique_ptr<Connection> outbox;
    std::string outboxPath;
    bool connected = false;
    int version = 0;
    std::string lastError;
    std::chrono::steady_clock::time_point lastAttempt{};
    std::map<std::string, Session> sessions;          ///< started by this process
    std::map<std::string, std::string> traineeNames;  ///< id -> name, as seen
    std::string standInHash;  ///< checked for unknown trainer names (as costly as a real one)

    Impl(const DatabaseUrl& url, const OpenOptions& o) : options(o), main(url, "records") {
        outboxPath = o.outboxPath.empty() ? outboxDefaultPath(url) : o.outboxPath;
    }

    bool sqlite() const { return main.sqlite(); }

    /// Connects (and migrates) if not connected; false when the server is unreachable.
    bool ensureConnected(bool force) {
        if (connected && main.isOpen()) return true;
        const auto now = std::chrono::steady_clock::now();
        if (!force && lastAttempt.time_since_epoch().count() != 0 &&
            now - lastAttempt < std::chrono::seconds(2))
            return false;
        lastAttempt = now;
        std::string why;
        if (!main.open(&why)) {
            connected = false;
            lastError = why;
            return false;
        }
        try {
            version = migrate(main, options.migrateTo > 0 ? options.migrateTo : kSchemaVersion);
        } catch (const DatabaseError&) {
            if (!sqlite() && !probe()) {
                connected = false;
                lastError = "the connection was lost while migrating";
                return false;
            }
            throw;
        }
        connected = true;
        return true;
    }

    /// Whether the server still answers (after a failed statement: a lost connection, or a
    /// real error).
    bool probe() {
        try {
            main.exec("SELECT 1");
            return true;
        } catch (const DatabaseError&) {
            std::string why;
            if (!main.open(&why)) {
                connected = false;
                lastError = why;
                return false;
            }
            return true;
        }
    }

    void requireConnected() {
        if (!ensureConnected(true)) {
            throw DatabaseError("records database " + main.url().redacted() +
                                " cannot be reached: " + lastError);
        }
    }

    Connection& box() {
        if (!outbox) {
            DatabaseUrl u;
            u.kind = DatabaseUrl::Kind::Sqlite;
            u.path = outboxPath;
            outbox = std::make_unique<Connection>(u, "outbox");
            outbox->open(nullptr);
            outbox->exec(
                "CREATE TABLE IF NOT EXISTS outbox (trial_id TEXT PRIMARY KEY, payload TEXT NOT "
                "NULL, queued_at TEXT NOT NULL, attempts INTEGER NOT NULL DEFAULT 0, last_error "
                "TEXT NOT NULL DEFAULT '')");
            outbox->exec(
                "CREATE TABLE IF NOT EXISTS known_trainees (id TEXT PRIMARY KEY, name TEXT NOT "
                "NULL UNIQUE)");
        }
        return *outbox;
    }
    bool outboxExists() const { return outbox || QFileInfo::exists(q(outboxPath)); }

    void rememberTrainee(const Trainee& t) {
        traineeNames[t.id] = t.name;
        if (connected) return;
        // offline: remembered for later runs of this workstation until the server is back
        box().exec("INSERT OR REPLACE INTO known_trainees (id, name) VALUES (?, ?)",
                   {q(t.id), q(t.name)});
    }

    std::string traineeName(const std::string& id) {
        if (auto it = traineeNames.find(id); it != traineeNames.end()) return it->second;
        if (connected) {
            try {
                QSqlQuery r = main.exec("SELECT name FROM trainees WHERE id = ?", {q(id)});
                if (r.next()) return traineeNames[id] = s(r.value(0));
            } catch (const DatabaseError&) {
            }
        }
        if (connected) throw std::invalid_argument("no trainee with id " + id);
        // offline, and this workstation has not seen the name: the trial goes by the id alone
        // (a trainee made online before), checked when it is sent
        QSqlQuery r = box().exec("SELECT name FROM known_trainees WHERE id = ?", {q(id)});
        return r.next() ? traineeNames[id] = s(r.value(0)) : std::string();
    }

    /// Writes one trial in the open transaction. False when it was already there.
    bool insertTrial(TrialRecord& t, const std::string& traineeName, const Session& session) {
        // the trainee by name: a trainee made offline on this workstation may exist on the
        // server under another id
        if (traineeName.empty()) {
            QSqlQuery who = main.exec("SELECT id FROM trainees WHERE id = ?", {q(t.traineeId)});
            if (!who.next())
                throw DatabaseError("records database " + main.url().redacted() +
                                    ": no trainee with id " + t.traineeId);
        } else {
            main.exec(
                "INSERT INTO trainees (id, name, created_at) VALUES (?, ?, ?) "
                "ON CONFLICT DO NOTHING",
                {q(t.traineeId), q(traineeName), q(utcNow())});
            QSqlQuery who = main.exec("SELECT id FROM trainees WHERE name = ?", {q(traineeName)});
            if (!who.next())
                throw DatabaseError("records database " + main.url().redacted() + ": trainee '" +
                                    traineeName + "' could not be stored");
            t.traineeId = s(who.value(0));
        }
        main.exec(
            "INSERT INTO sessions (id, trainee_id, started_at, workstation) "
            "VALUES (?, ?, ?, ?) ON CONFLICT DO NOTHING",
            {q(session.id), q(t.traineeId), q(session.startedAt), q(session.workstation)});
        if (t.trialNumber <= 0) {
            QSqlQuery n = main.exec(
                "SELECT COALESCE(MAX(trial_number), 0) + 1 FROM trials WHERE trainee_id = ? AND "
                "scene = ? AND task = ? AND method = ?",
                {q(t.traineeId), q(t.scene), q(t.task), q(t.method)});
            t.trialNumber = n.next() ? n.value(0).toInt() : 1;
        }
        QSqlQuery ins = main.exec(
            "INSERT INTO trials (id, session_id, trainee_id, scene, task, method, trial_number, "
            "started_at, ended_at, completion_time_s, success, steps_completed, steps_total, "
            "frame_rate_hz, frame_ms_mean, frame_ms_p50, frame_ms_p99, frames, drops, flings, "
            "wrong_order, max_penetration_mm, max_slip_mm, app_version, workstation, "
            "input_format, input_description, input_data) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
            "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) ON CONFLICT (id) DO NOTHING",
            {q(t.id),
             q(session.id),
             q(t.traineeId),
             q(t.scene),
             q(t.task),
             q(t.method),
             t.trialNumber,
             q(t.startedAt),
             q(t.endedAt),
             optionalDouble(t.completionTime),
             t.success ? 1 : 0,
             t.stepsCompleted,
             t.stepsTotal,
             t.frameRateHz,
             t.frameMsMean,
             t.frameMsP50,
             t.frameMsP99,
             static_cast<qlonglong>(t.frames),
             static_cast<qlonglong>(t.drops),
             static_cast<qlonglong>(t.flings),
             t.wrongOrder,
             t.maxPenetrationMm,
             t.maxSlipMm,
             q(t.appVersion),
             q(t.workstation),
             q(t.input.format),
             q(t.input.description),
             QByteArray::fromStdString(t.input.data)});
        if (ins.numRowsAffected() == 0) return false;  // sent before: nothing twice
        for (const StepRecord& st : t.steps) {
            main.exec(
                "INSERT INTO trial_steps (trial_id, step_index, step, done, available_at_s, "
                "done_at_s, wrong_order, torque_nm, turns, over_torque) VALUES (?, ?, ?, ?, ?, "
                "?, ?, ?, ?, ?)",
                {q(t.id), st.index, q(st.step), st.done ? 1 : 0, st.availableAt, st.doneAt,
                 st.wrongOrder, st.torqueNm ? QVariant(*st.torqueNm) : QVariant(),
                 st.turns ? QVariant(*st.turns) : QVariant(), st.overTorque ? 1 : 0});
        }
        for (const EventRecord& e : t.events) {
            main.exec(
                "INSERT INTO trial_events (trial_id, seq, time_s, kind, step, part, detail) "
                "VALUES (?, ?, ?, ?, ?, ?, ?)",
                {q(t.id), e.seq, e.time, q(e.kind), q(e.step), q(e.part), q(e.detail)});
        }
        if (t.questionnaire) insertQuestionnaire(t.id, *t.questionnaire);
        return true;
    }

    void insertQuestionnaire(const std::string& trialId, const Questionnaire& a) {
        main.exec("DELETE FROM questionnaires WHERE trial_id = ?", {q(trialId)});
        main.exec(
            "INSERT INTO questionnaires (trial_id, comprehensibility, complexity, "
            "stability, similarity, comment, answered_at) VALUES (?, ?, ?, ?, ?, ?, ?)",
            {q(trialId), a.comprehensibility, a.complexity, a.stability, a.similarity, q(a.comment),
             q(a.answeredAt.empty() ? utcNow() : a.answeredAt)});
    }

    /// One trial in its own transaction; throws DatabaseError (rolled back) on failure.
    bool writeTrial(TrialRecord& t, const std::string& name, const Session& session) {
        main.begin();
        try {
            const bool fresh = insertTrial(t, name, session);
            main.commit();
            return fresh;
        } catch (...) {
            main.rollback();
            throw;
        }
    }

    void enqueue(const TrialRecord& t, const std::string& name, const Session& session,
                 const std::string& why) {
        Connection& b = box();
        b.exec(
            "INSERT OR REPLACE INTO outbox (trial_id, payload, queued_at, attempts, "
            "last_error) VALUES (?, ?, ?, 0, ?)",
            {q(t.id), q(toJson(t, name, session).dump()), q(utcNow()), q(why)});
    }
};

Records::Records(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Records::~Records() = default;

std::unique_ptr<Records> Records::open(const std::string& url, const OpenOptions& options) {
    const DatabaseUrl parsed = parseDatabaseUrl(url);
    auto impl = std::make_unique<Impl>(parsed, options);
    impl->ensureConnected(true);
    std::unique_ptr<Records> records(new Records(std::move(impl)));
    if (records->impl_->connected && records->impl_->outboxExists()) records->flushOutbox();
    return records;
}

const DatabaseUrl& Records::url() const {
    return impl_->main.url();
}
bool Records::connected() const {
    return impl_->connected;
}
int Records::schemaVersion() const {
    return impl_->connected ? impl_->version : 0;
}

std::optional<std::string> traineeNameProblem(const std::string& name) {
    if (name.empty()) return "a trainee needs a name (it is empty)";
    if (name.size() > 200) return "a trainee's name has at most 200 bytes";
    for (char ch : name) {
        const auto c = static_cast<unsigned char>(ch);
        if (c < 0x20 || c == 0x7f) {
            return "a trainee's name holds a control character (tab, line break ...): " +
                   quotedPrintable(name);
        }
    }
    if (std::isspace(static_cast<unsigned char>(name.front())) ||
        std::isspace(static_cast<unsigned char>(name.back()))) {
        return "a trainee's name begins or ends with a space: " + quotedPrintable(name) +
               " (names are stored exactly as given, never trimmed)";
    }
    return std::nullopt;
}

Trainee Records::ensureTrainee(const std::string& name) {
    if (const auto problem = traineeNameProblem(name)) throw std::invalid_argument(*problem);
    if (impl_->ensureConnected(false)) {
        try {
            impl_->main.exec(
                "INSERT INTO trainees (id, name, created_at) VALUES (?, ?, ?) ON CONFLICT DO "
                "NOTHING",
                {q(newUuid()), q(name), q(utcNow())});
            QSqlQuery r = impl_->main.exec(
                "SELECT id, name, created_at FROM trainees WHERE name = ?", {q(name)});
            if (r.next()) {
                Trainee t{s(r.value(0)), s(r.value(1)), s(r.value(2))};
                impl_->rememberTrainee(t);
                return t;
            }
        } catch (const DatabaseError&) {
            if (impl_->sqlite() || impl_->probe()) throw;
        }
    }
    // offline: the id this workstation already knows for the name, or a new one that the
    // server adopts (or maps to its own by name) when the trials arrive
    QSqlQuery r = impl_->box().exec("SELECT id FROM known_trainees WHERE name = ?", {q(name)});
    Trainee t{r.next() ? s(r.value(0)) : newUuid(), name, utcNow()};
    impl_->rememberTrainee(t);
    return t;
}

std::vector<Trainee> Records::trainees() {
    impl_->requireConnected();
    std::vector<Trainee> out;
    QSqlQuery r = impl_->main.exec("SELECT id, name, created_at FROM trainees ORDER BY name");
    while (r.next())
        out.push_back(Trainee{s(r.value(0)), s(r.value(1)), s(r.value(2))});
    return out;
}

std::optional<Trainee> Records::traineeByName(const std::string& name) {
    impl_->requireConnected();
    QSqlQuery r =
        impl_->main.exec("SELECT id, name, created_at FROM trainees WHERE name = ?", {q(name)});
    if (!r.next()) return std::nullopt;
    return Trainee{s(r.value(0)), s(r.value(1)), s(r.value(2))};
}

Session Records::startSession(const std::string& traineeId, const std::string& workstation) {
    Session session{newUuid(), traineeId, utcNow(), workstation};
    impl_->sessions[session.id] = session;
    return session;
}

int Records::nextTrialNumber(const std::string& traineeId, const std::string& scene,
                             const std::string& task, const std::string& method) {
    impl_->requireConnected();
    QSqlQuery r = impl_->main.exec(
        "SELECT COALESCE(MAX(trial_number), 0) + 1 FROM trials WHERE trainee_id = ? AND scene = "
        "? AND task = ? AND method = ?",
        {q(traineeId), q(scene), q(task), q(method)});
    return r.next() ? r.value(0).toInt() : 1;
}

std::string trialKey(const std::string& scene, const std::string& task, const std::string& method,
                     int trialNumber) {
    return scene + "/" + task + "/" + method + "/" + std::to_string(trialNumber);
}

MergeResult mergeRecords(Records& from, Records& into) {
    MergeResult result;
    for (const Trainee& source : from.trainees()) {
        ++result.trainees;
        const Trainee target = into.ensureTrainee(source.name);
        std::set<std::string> present;
        for (const auto& [key, id] : into.storedTrialKeys(target.id))
            present.insert(id);
        for (TrialRecord& t : from.trials(from.asTrainee(source.id), {}, true)) {
            if (present.count(t.id)) {
                ++result.present;
                continue;
            }
            t.traineeId = target.id;
            const SaveResult saved = into.saveTrial(std::move(t));
            ++(saved.where == SaveResult::Where::Queued ? result.queued : result.copied);
        }
    }
    return result;
}

std::map<std::string, std::string> Records::storedTrialKeys(const std::string& traineeId) {
    impl_->requireConnected();
    QSqlQuery r = impl_->main.exec(
        "SELECT scene, task, method, trial_number, id FROM trials WHERE trainee_id = ?",
        {q(traineeId)});
    std::map<std::string, std::string> out;
    while (r.next())
        out[trialKey(s(r.value(0)), s(r.value(1)), s(r.value(2)), r.value(3).toInt())] =
            s(r.value(4));
    return out;
}

SaveResult Records::saveTrial(TrialRecord t) {
    if (t.id.empty()) t.id = newUuid();
    if (t.traineeId.empty()) throw std::invalid_argument("a trial needs its trainee");
    if (t.questionnaire) checkQuestionnaire(*t.questionnaire);
    if (t.endedAt.empty()) t.endedAt = utcNow();
    if (t.startedAt.empty()) t.startedAt = t.endedAt;
    Session session;
    if (auto it = impl_->sessions.find(t.sessionId); it != impl_->sessions.end()) {
        session = it->second;
    } else {
        session = Session{t.sessionId.empty() ? newUuid() : t.sessionId, t.traineeId, t.startedAt,
                          t.workstation};
        impl_->sessions[session.id] = session;
    }
    t.sessionId = session.id;
    const std::string name = impl_->traineeName(t.traineeId);

    SaveResult result;
    result.trialId = t.id;
    if (impl_->ensureConnected(false)) {
        if (impl_->outboxExists()) {
            // what waits goes first; if that fails (the outbox unreadable), this trial is
            // still saved or queued below
            try {
                flushOutbox();
            } catch (const DatabaseError&) {
            }
        }
        for (int attempt = 0; attempt < 2; ++attempt) {
            try {
                TrialRecord copy = t;
                impl_->writeTrial(copy, name, session);
                return result;
            } catch (const DatabaseError& e) {
                result.reason = e.what();
                // a lost connection (server restarted) gets one fresh try
                if (impl_->sqlite() || !impl_->probe()) break;
            }
        }
    } else {
        result.reason = "records database " + impl_->main.url().redacted() +
                        " cannot be reached: " + impl_->lastError;
    }
    try {
        impl_->enqueue(t, name, session, result.reason);
    } catch (const DatabaseError& e) {
        // nowhere to keep it (a full disk, say): say so, and why, for both places
        throw DatabaseError("trial " + t.id + " is lost: it could not be stored (" + result.reason +
                            ") nor queued in the outbox " + impl_->outboxPath + " (" + e.what() +
                            ")");
    }
    result.where = SaveResult::Where::Queued;
    result.reason = "queued in the outbox " + impl_->outboxPath +
                    ", to be sent on the next save or start: " + result.reason;
    return result;
}

void Records::saveQuestionnaire(const std::string& trialId, const Questionnaire& answers) {
    checkQuestionnaire(answers);
    impl_->requireConnected();
    impl_->main.begin();
    try {
        QSqlQuery r = impl_->main.exec("SELECT 1 FROM trials WHERE id = ?", {q(trialId)});
        if (!r.next()) throw std::invalid_argument("no trial with id " + trialId);
        impl_->insertQuestionnaire(trialId, answers);
        impl_->main.commit();
    } catch (...) {
        impl_->main.rollback();
        throw;
    }
}

int Records::flushOutbox() {
    if (!impl_->outboxExists()) return 0;
    if (!impl_->ensureConnected(true)) return 0;
    Connection& b = impl_->box();
    std::vector<std::pair<std::string, std::string>> pending;
    {
        QSqlQuery r = b.exec("SELECT trial_id, payload FROM outbox ORDER BY queued_at, trial_id");
        while (r.next())
            pending.emplace_back(s(r.value(0)), s(r.value(1)));
    }
    int sent = 0;
    // the count of attempts is bookkeeping: when even that cannot be written (a full disk),
    // the entry simply stays as it was
    const auto note = [&](const std::string& id, const std::string& why) {
        try {
            b.exec("UPDATE outbox SET attempts = attempts + 1, last_error = ? WHERE trial_id = ?",
                   {q(why), q(id)});
        } catch (const DatabaseError&) {
        }
    };
    for (const auto& [id, payload] : pending) {
        Queued item;
        try {
            item = fromJson(nlohmann::json::parse(payload));
        } catch (const std::exception& e) {
            note(id, std::string("unreadable entry: ") + e.what());
            continue;
        }
        try {
            impl_->writeTrial(item.trial, item.traineeName, item.session);
        } catch (const DatabaseError& e) {
            note(id, e.what());
            if (!impl_->sqlite() && !impl_->probe()) break;  // gone again: later
            continue;
        }
        // committed on the server; if this delete is lost, the next flush skips it by id
        b.exec("DELETE FROM outbox WHERE trial_id = ?", {q(id)});
        ++sent;
    }
    return sent;
}

int Records::outboxSize() const {
    if (!impl_->outboxExists()) return 0;
    QSqlQuery r = impl_->box().exec("SELECT COUNT(*) FROM outbox");
    return r.next() ? r.value(0).toInt() : 0;
}

Viewer Records::asTrainee(const std::string& traineeId) const {
    return Viewer(Viewer::Role::Trainee, traineeId, "");
}

Viewer Records::asTrainer(const std::string& name, const std::string& password) {
    impl_->requireConnected();
    // repeated failures (from any process: they are kept in the database) make the next try
    // wait: kFreeSignInFailures free, then a window that doubles, up to signInBackoffMaxSeconds
    const auto [failures, lastFailure] = signInFailures();
    if (failures >= kFreeSignInFailures) {
        const double window =
            std::min(impl_->options.signInBackoffMaxSeconds,
                     impl_->options.signInBackoffSeconds *
                         std::pow(2.0, static_cast<double>(failures - kFreeSignInFailures)));
        const double wait = lastFailure + window - unixSeconds();
        if (wait > 0.0) {
            char text[160];
            std::snprintf(text, sizeof text,
                          "%d failed trainer sign-ins in a row: try again in %.0f s", failures,
                          std::ceil(wait));
            throw AccessDenied(text);
        }
    }
    QSqlQuery r = impl_->main.exec("SELECT password_hash FROM trainers WHERE name = ?", {q(name)});
    const bool known = r.next();
    // an unknown name costs exactly the check of a wrong password: a stand-in hash with the
    // iterations real ones have, made once
    if (!known && impl_->standInHash.empty())
        impl_->standInHash = hashPassword("", impl_->options.passwordIterations);
    const std::string stored = known ? s(r.value(0)) : impl_->standInHash;
    const bool ok = verifyPassword(password, stored) && known;
    if (!ok) {
        setSignInFailures(failures + 1, unixSeconds());
        throw AccessDenied("trainer '" + name + "': unknown name or wrong password");
    }
    if (failures > 0) setSignInFailures(0, 0.0);
    return Viewer(Viewer::Role::Trainer, "", name);
}

std::pair<int, double> Records::signInFailures() {
    QSqlQuery r = impl_->main.exec("SELECT value FROM settings WHERE key = ?", {"signin_failures"});
    if (!r.next()) return {0, 0.0};
    const QStringList parts = r.value(0).toString().split(' ');
    if (parts.size() != 2) return {0, 0.0};
    return {parts[0].toInt(), parts[1].toDouble()};
}

void Records::setSignInFailures(int failures, double when) {
    const QString value = QString::number(failures) + " " + QString::number(when, 'f', 3);
    impl_->main.exec("DELETE FROM settings WHERE key = ?", {"signin_failures"});
    impl_->main.exec("INSERT INTO settings (key, value) VALUES (?, ?)", {"signin_failures", value});
}

bool Records::hasTrainers() {
    impl_->requireConnected();
    QSqlQuery r = impl_->main.exec("SELECT COUNT(*) FROM trainers");
    return r.next() && r.value(0).toInt() > 0;
}

void Records::addTrainer(const std::string& name, const std::string& password, const Viewer* by) {
    if (name.empty()) throw std::invalid_argument("a trainer needs a name");
    if (password.size() < 8)
        throw std::invalid_argument("a trainer's password needs at least 8 characters");
    impl_->requireConnected();
    if (hasTrainers() && !(by && by->isTrainer()))
        throw AccessDenied("only a trainer may add another trainer");
    impl_->main.exec(
        "INSERT INTO trainers (name, password_hash, created_at) VALUES (?, ?, ?)",
        {q(name), q(hashPassword(password, impl_->options.passwordIterations)), q(utcNow())});
}

void Records::setTrainerPassword(const Viewer& trainer, const std::string& password) {
    if (!trainer.isTrainer()) throw AccessDenied("only a trainer may change a password");
    if (password.size() < 8)
        throw std::invalid_argument("a trainer's password needs at least 8 characters");
    impl_->requireConnected();
    impl_->main.exec(
        "UPDATE trainers SET password_hash = ? WHERE name = ?",
        {q(hashPassword(password, impl_->options.passwordIterations)), q(trainer.trainerName())});
}

std::vector<TrialRecord> Records::trials(const Viewer& viewer, const TrialFilter& filter,
                                         bool withInput) {
    std::string traineeId = filter.traineeId;
    if (!viewer.isTrainer()) {
        if (!traineeId.empty() && traineeId != viewer.traineeId())
            throw AccessDenied("a trainee sees only their own trials");
        traineeId = viewer.traineeId();
    }
    impl_->requireConnected();
    QString where = " WHERE 1 = 1";
    QVariantList binds;
    const std::pair<const char*, const std::string*> fields[] = {{"scene", &filter.scene},
                                                                 {"task", &filter.task},
                                                                 {"method", &filter.method},
                                                                 {"trainee_id", &traineeId}};
    for (const auto& [column, value] : fields) {
        if (value->empty()) continue;
        where += QString(" AND %1 = ?").arg(column);
        binds << q(*value);
    }
    std::vector<TrialRecord> out;
    std::map<std::string, std::size_t> index;
    {
        QSqlQuery r = impl_->main.exec(
            QString("SELECT id, session_id, trainee_id, scene, task, method, trial_number, "
                    "started_at, ended_at, completion_time_s, success, steps_completed, "
                    "steps_total, frame_rate_hz, frame_ms_mean, frame_ms_p50, frame_ms_p99, "
                    "frames, drops, flings, wrong_order, max_penetration_mm, max_slip_mm, "
                    "app_version, workstation, input_format, input_description%1 FROM trials")
                    .arg(withInput ? ", input_data" : "") +
                where + " ORDER BY started_at, id",
            binds);
        while (r.next()) {
            TrialRecord t;
            int c = 0;
            t.id = s(r.value(c++));
            t.sessionId = s(r.value(c++));
            t.traineeId = s(r.value(c++));
            t.scene = s(r.value(c++));
            t.task = s(r.value(c++));
            t.method = s(r.value(c++));
            t.trialNumber = r.value(c++).toInt();
            t.startedAt = s(r.value(c++));
            t.endedAt = s(r.value(c++));
            const QVariant ct = r.value(c++);
            if (!ct.isNull()) t.completionTime = ct.toDouble();
            t.success = r.value(c++).toInt() != 0;
            t.stepsCompleted = r.value(c++).toInt();
            t.stepsTotal = r.value(c++).toInt();
            t.frameRateHz = r.value(c++).toDouble();
            t.frameMsMean = r.value(c++).toDouble();
            t.frameMsP50 = r.value(c++).toDouble();
            t.frameMsP99 = r.value(c++).toDouble();
            t.frames = r.value(c++).toLongLong();
            t.drops = r.value(c++).toLongLong();
            t.flings = r.value(c++).toLongLong();
            t.wrongOrder = r.value(c++).toInt();
            t.maxPenetrationMm = r.value(c++).toDouble();
            t.maxSlipMm = r.value(c++).toDouble();
            t.appVersion = s(r.value(c++));
            t.workstation = s(r.value(c++));
            t.input.format = s(r.value(c++));
            t.input.description = s(r.value(c++));
            if (withInput) t.input.data = r.value(c++).toByteArray().toStdString();
            index[t.id] = out.size();
            out.push_back(std::move(t));
        }
    }
    if (out.empty()) return out;
    const QString subset = "SELECT id FROM trials" + where;
    {
        QSqlQuery r = impl_->main.exec(
            "SELECT trial_id, step_index, step, done, available_at_s, done_at_s, wrong_order, "
            "torque_nm, turns, over_torque FROM trial_steps WHERE trial_id IN (" +
                subset + ") ORDER BY trial_id, step_index",
            binds);
        while (r.next()) {
            auto it = index.find(s(r.value(0)));
            if (it == index.end()) continue;
            StepRecord st{r.value(1).toInt(),    s(r.value(2)),         r.value(3).toInt() != 0,
                          r.value(4).toDouble(), r.value(5).toDouble(), r.value(6).toInt(),
                          std::nullopt,          std::nullopt,          r.value(9).toInt() != 0};
            if (!r.value(7).isNull()) st.torqueNm = r.value(7).toDouble();
            if (!r.value(8).isNull()) st.turns = r.value(8).toDouble();
            out[it->second].steps.push_back(std::move(st));
        }
    }
    {
        QSqlQuery r = impl_->main.exec(
            "SELECT trial_id, seq, time_s, kind, step, part, detail FROM trial_events WHERE "
            "trial_id IN (" +
                subset + ") ORDER BY trial_id, seq",
            binds);
        while (r.next()) {
            auto it = index.find(s(r.value(0)));
            if (it == index.end()) continue;
            out[it->second].events.push_back(EventRecord{r.value(1).toInt(), r.value(2).toDouble(),
                                                         s(r.value(3)), s(r.value(4)),
                                                         s(r.value(5)), s(r.value(6))});
        }
    }
    {
        QSqlQuery r = impl_->main.exec(
            "SELECT trial_id, comprehensibility, complexity, stability, similarity, comment, "
            "answered_at FROM questionnaires WHERE trial_id IN (" +
                subset + ")",
            binds);
        while (r.next()) {
            auto it = index.find(s(r.value(0)));
            if (it == index.end()) continue;
            out[it->second].questionnaire =
                Questionnaire{r.value(1).toInt(), r.value(2).toInt(), r.value(3).toInt(),
                              r.value(4).toInt(), s(r.value(5)),      s(r.value(6))};
        }
    }
    return out;
}

std::optional<TrialRecord> Records::trial(const Viewer& viewer, const std::string& id) {
    impl_->requireConnected();
    QSqlQuery r = impl_->main.exec("SELECT trainee_id FROM trials WHERE id = ?", {q(id)});
    if (!r.next()) return std::nullopt;
    const std::string owner = s(r.value(0));
    if (!viewer.isTrainer() && owner != viewer.traineeId())
        throw AccessDenied("a trainee sees only their own trials");
    TrialFilter f;
    f.traineeId = owner;
    for (TrialRecord& t : trials(viewer, f, true)) {
        if (t.id == id) return std::move(t);
    }
    return std::nullopt;
}

bool Records::deleteTrial(const Viewer& viewer, const std::string& id) {
    if (!viewer.isTrainer()) throw AccessDenied("only a trainer may delete trials");
    impl_->requireConnected();
    impl_->main.begin();
    try {
        for (const char* table : {"questionnaires", "trial_events", "trial_steps"})
            impl_->main.exec(QString("DELETE FROM %1 WHERE trial_id = ?").arg(table), {q(id)});
        QSqlQuery r = impl_->main.exec("DELETE FROM trials WHERE id = ?", {q(id)});
        const bool existed = r.numRowsAffected() > 0;
        impl_->main.commit();
        return existed;
    } catch (...) {
        impl_->main.rollback();
        throw;
    }
}

std::vector<Trainee> Records::allTrainees(const Viewer& viewer) {
    if (!viewer.isTrainer()) throw AccessDenied("only a trainer sees every trainee");
    return trainees();
}

std::string Records::pseudonymSalt(const Viewer& viewer) {
    if (!viewer.isTrainer()) throw AccessDenied("only a trainer may export");
    impl_->requireConnected();
    QSqlQuery r = impl_->main.exec("SELECT value FROM settings WHERE key = ?", {"pseudonym_salt"});
    if (!r.next())
        throw DatabaseError("records database " + impl_->main.url().redacted() +
                            ": no pseudonym salt (schema older than version 2?)");
    return s(r.value(0));
}

std::string Records::pseudonymOf(const std::string& traineeId) {
    impl_->requireConnected();
    QSqlQuery r = impl_->main.exec("SELECT value FROM settings WHERE key = ?", {"pseudonym_salt"});
    if (!r.next())
        throw DatabaseError("records database " + impl_->main.url().redacted() +
                            ": no pseudonym salt (schema older than version 2?)");
    return pseudonym(s(r.value(0)), traineeId);
}

}  // namespace handson::records
