#pragma once
// The records suites run every test against a real SQLite file and a real PostgreSQL server
// (PostgresServer.h): a fresh database for each test.

#include <gtest/gtest.h>
#include <handson/records/Records.h>

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QVariant>

#include <string>
#include <vector>

#include "PostgresServer.h"
#include "TempDir.h"

namespace handson::test {

enum class Backend { Sqlite, Postgres };

inline std::string backendName(const ::testing::TestParamInfo<Backend>& info) {
    return info.param == Backend::Sqlite ? "sqlite" : "postgresql";
}

class BackendTest : public ::testing::TestWithParam<Backend> {
  protected:
    void SetUp() override {
        url_ = GetParam() == Backend::Sqlite ? "sqlite:" + (dir_.path() / "records.sqlite").string()
                                             : PostgresServer::shared().createDatabase();
    }
    bool postgres() const { return GetParam() == Backend::Postgres; }
    const std::string& url() const { return url_; }
    records::OpenOptions options() const {
        records::OpenOptions o;
        o.outboxPath = (dir_.path() / "outbox.sqlite").string();
        o.passwordIterations = 2000;  // the default's 200,000 would make the suite slow
        return o;
    }
    std::unique_ptr<records::Records> open() const {
        return records::Records::open(url_, options());
    }
    const TempDir& dir() const { return dir_; }

  private:
    TempDir dir_;
    std::string url_;
};

/// Every stored measure and the stored input of each trial, in a fixed order: what two runs of
/// one plan (sharded, merged, on a cluster) must store alike. Clock times are left out.
inline const char* const kComparableTrials =
    "SELECT t.name, r.scene, r.task, r.method, r.trial_number, r.completion_time_s, "
    "r.success, r.steps_completed, r.frame_rate_hz, r.frames, r.drops, r.flings, "
    "r.wrong_order, r.max_penetration_mm, r.max_slip_mm, r.input_format, "
    "r.input_description, r.input_data FROM trials r JOIN trainees t ON t.id = "
    "r.trainee_id ORDER BY t.name, r.scene, r.task, r.method, r.trial_number";
/// Every event of every trial, in the same order.
inline const char* const kComparableEvents =
    "SELECT t.name, r.scene, r.task, r.method, e.seq, e.time_s, e.kind, e.step, e.part, "
    "e.detail FROM trial_events e JOIN trials r ON r.id = e.trial_id JOIN trainees t ON "
    "t.id = r.trainee_id ORDER BY t.name, r.scene, r.task, r.method, r.trial_number, e.seq";

/// Rows of a statement run on the database directly (not through Records), as text.
inline std::vector<std::vector<std::string>> rawQuery(const std::string& url,
                                                      const std::string& sql) {
    const records::DatabaseUrl u = records::parseDatabaseUrl(url);
    std::vector<std::vector<std::string>> rows;
    const QString name = "raw-test";
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(
            u.kind == records::DatabaseUrl::Kind::Sqlite ? "QSQLITE" : "QPSQL", name);
        if (u.kind == records::DatabaseUrl::Kind::Sqlite) {
            db.setDatabaseName(QString::fromStdString(u.path));
        } else {
            db.setHostName(QString::fromStdString(u.host));
            db.setPort(u.port);
            db.setUserName(QString::fromStdString(u.user));
            db.setPassword(QString::fromStdString(u.password));
            db.setDatabaseName(QString::fromStdString(u.database));
        }
        if (!db.open()) {
            ADD_FAILURE() << "raw connection: " << db.lastError().text().toStdString();
        } else {
            QSqlQuery q(db);
            if (!q.exec(QString::fromStdString(sql)))
                ADD_FAILURE() << sql << ": " << q.lastError().text().toStdString();
            while (q.next()) {
                std::vector<std::string> row;
                for (int i = 0; i < q.record().count(); ++i)
                    row.push_back(q.value(i).toString().toStdString());
                rows.push_back(std::move(row));
            }
        }
        db.close();
    }
    QSqlDatabase::removeDatabase(name);
    return rows;
}

}  // namespace handson::test
