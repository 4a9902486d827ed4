#include "Schema.h"

#include <handson/records/Records.h>

#include <QByteArray>
#include <QRandomGenerator>
#include <QSqlQuery>
#include <QStringList>

#include "Connection.h"

namespace handson::records {
namespace {

/// The same statements on SQLite and PostgreSQL, but for the binary column's type.
QStringList version1(bool sqlite) {
    const QString blob = sqlite ? "BLOB" : "BYTEA";
    return {
        "CREATE TABLE trainees (id TEXT PRIMARY KEY, name TEXT NOT NULL UNIQUE, "
        "created_at TEXT NOT NULL)",
        "CREATE TABLE trainers (name TEXT PRIMARY KEY, password_hash TEXT NOT NULL, "
        "created_at TEXT NOT NULL)",
        "CREATE TABLE sessions (id TEXT PRIMARY KEY, trainee_id TEXT NOT NULL REFERENCES "
        "trainees(id), started_at TEXT NOT NULL, workstation TEXT NOT NULL DEFAULT '')",
        "CREATE TABLE trials (id TEXT PRIMARY KEY, session_id TEXT NOT NULL REFERENCES "
        "sessions(id), trainee_id TEXT NOT NULL REFERENCES trainees(id), scene TEXT NOT NULL, "
        "task TEXT NOT NULL, method TEXT NOT NULL, trial_number INTEGER NOT NULL, started_at "
        "TEXT NOT NULL, ended_at TEXT NOT NULL, completion_time_s DOUBLE PRECISION, success "
        "INTEGER NOT NULL CHECK (success IN (0, 1)), steps_completed INTEGER NOT NULL, "
        "steps_total INTEGER NOT NULL, frame_rate_hz DOUBLE PRECISION NOT NULL, frame_ms_mean "
        "DOUBLE PRECISION NOT NULL, frame_ms_p50 DOUBLE PRECISION NOT NULL, frame_ms_p99 DOUBLE "
        "PRECISION NOT NULL, frames BIGINT NOT NULL, drops BIGINT NOT NULL, flings BIGINT NOT "
        "NULL, wrong_order INTEGER NOT NULL, max_penetration_mm DOUBLE PRECISION NOT NULL, "
        "max_slip_mm DOUBLE PRECISION NOT NULL, app_version TEXT NOT NULL, workstation TEXT NOT "
        "NULL, input_format TEXT NOT NULL, input_description TEXT NOT NULL, input_data " +
            blob + ")",
        "CREATE TABLE trial_steps (trial_id TEXT NOT NULL REFERENCES trials(id), step_index "
        "INTEGER NOT NULL, step TEXT NOT NULL, done INTEGER NOT NULL, available_at_s DOUBLE "
        "PRECISION NOT NULL, done_at_s DOUBLE PRECISION NOT NULL, wrong_order INTEGER NOT NULL, "
        "PRIMARY KEY (trial_id, step_index))",
        "CREATE TABLE trial_events (trial_id TEXT NOT NULL REFERENCES trials(id), seq INTEGER "
        "NOT NULL, time_s DOUBLE PRECISION NOT NULL, kind TEXT NOT NULL, step TEXT NOT NULL, "
        "part TEXT NOT NULL, detail TEXT NOT NULL, PRIMARY KEY (trial_id, seq))",
        "CREATE TABLE questionnaires (trial_id TEXT PRIMARY KEY REFERENCES trials(id), "
        "comprehensibility INTEGER NOT NULL CHECK (comprehensibility BETWEEN 0 AND 10), "
        "complexity INTEGER NOT NULL CHECK (complexity BETWEEN 0 AND 10), stability INTEGER NOT "
        "NULL CHECK (stability BETWEEN 0 AND 10), similarity INTEGER NOT NULL CHECK (similarity "
        "BETWEEN 0 AND 10), comment TEXT NOT NULL, answered_at TEXT NOT NULL)",
    };
}

/// Version 2: the secret salt of pseudonymised exports, and an index for per-trainee reads.
QStringList version2() {
    return {
        "CREATE TABLE settings (key TEXT PRIMARY KEY, value TEXT NOT NULL)",
        "CREATE INDEX trials_by_trainee ON trials (trainee_id, scene, task, method)",
    };
}

/// Version 3: a fastening step's achieved torque, turns and over-torque (issue 36).
QStringList version3() {
    return {
        "ALTER TABLE trial_steps ADD COLUMN torque_nm DOUBLE PRECISION",
        "ALTER TABLE trial_steps ADD COLUMN turns DOUBLE PRECISION",
        "ALTER TABLE trial_steps ADD COLUMN over_torque INTEGER NOT NULL DEFAULT 0",
    };
}

std::string randomHex(int bytes) {
    QByteArray raw(bytes, '\0');
    for (char& c : raw)
        c = static_cast<char>(QRandomGenerator::system()->bounded(256));
    return raw.toHex().toStdString();
}

int currentVersion(Connection& db) {
    QSqlQuery r = db.exec("SELECT MAX(version) FROM schema_version");
    return r.next() ? r.value(0).toInt() : 0;
}

bool hasTable(Connection& db, const char* table) {
    QSqlQuery r = db.sqlite() ? db.exec(
                                    "SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND "
                                    "name = ?",
                                    {QString(table)})
                              : db.exec(
                                    "SELECT COUNT(*) FROM information_schema.tables WHERE "
                                    "table_schema = current_schema() AND table_name = ?",
                                    {QString(table)});
    return r.next() && r.value(0).toInt() > 0;
}

int tableCount(Connection& db) {
    QSqlQuery r = db.sqlite() ? db.exec("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table'")
                              : db.exec(
                                    "SELECT COUNT(*) FROM information_schema.tables WHERE "
                                    "table_schema = current_schema()");
    return r.next() ? r.value(0).toInt() : 0;
}

}  // namespace

int migrate(Connection& db, int target) {
    if (target < 1 || target > kSchemaVersion)
        throw DatabaseError("records: cannot migrate to schema version " + std::to_string(target));
    const auto fail = [&](const std::string& what) {
        throw DatabaseError("records database " + db.url().redacted() + ": " + what);
    };
    for (;;) {
        db.begin();
        try {
            // one migrator at a time: SQLite's BEGIN IMMEDIATE holds the write lock already
            if (!db.sqlite()) db.exec("SELECT pg_advisory_xact_lock(7351842)");
            int version = 0;
            if (hasTable(db, "schema_version")) {
                version = currentVersion(db);
            } else if (tableCount(db) > 0) {
                fail("holds tables but is not a HandsOn records database (no schema_version)");
            } else {
                db.exec(
                    "CREATE TABLE schema_version (version INTEGER NOT NULL, applied_at TEXT "
                    "NOT NULL)");
            }
            if (version > kSchemaVersion) {
                fail("was written by a newer HandsOn (schema version " + std::to_string(version) +
                     "; this program knows up to " + std::to_string(kSchemaVersion) +
                     "); it is left untouched");
            }
            if (version >= target) {
                db.commit();
                return version;
            }
            const int next = version + 1;
            const QStringList steps = next == 1   ? version1(db.sqlite())
                                      : next == 2 ? version2()
                                                  : version3();
            for (const QString& sql : steps)
                db.exec(sql);
            if (next == 2) {
                db.exec("INSERT INTO settings (key, value) VALUES (?, ?)",
                        {QString("pseudonym_salt"), q(randomHex(32))});
            }
            db.exec("INSERT INTO schema_version (version, applied_at) VALUES (?, ?)",
                    {next, q(utcNow())});
            db.commit();
        } catch (...) {
            db.rollback();
            throw;
        }
    }
}

}  // namespace handson::records
