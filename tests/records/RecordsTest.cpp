// The records against a real SQLite file and a real PostgreSQL server: the same tests, the same
// behaviour. (Crashes, outages and the export: their own suites.)

#include <gtest/gtest.h>
#include <handson/records/Database.h>
#include <handson/records/Export.h>
#include <handson/records/Password.h>
#include <handson/records/Records.h>

#include <chrono>
#include <set>
#include <thread>

#include "../support/RecordsBackends.h"
#include "../support/SampleTrials.h"

namespace handson {
namespace {

using records::AccessDenied;
using records::DatabaseError;
using test::Backend;
using test::rawQuery;
using test::sampleTrial;

class Records : public test::BackendTest {};

void expectSame(const records::TrialRecord& a, const records::TrialRecord& b, bool withInput) {
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.traineeId, b.traineeId);
    EXPECT_EQ(a.sessionId, b.sessionId);
    EXPECT_EQ(a.scene, b.scene);
    EXPECT_EQ(a.task, b.task);
    EXPECT_EQ(a.method, b.method);
    EXPECT_EQ(a.trialNumber, b.trialNumber);
    EXPECT_EQ(a.startedAt, b.startedAt);
    EXPECT_EQ(a.endedAt, b.endedAt);
    EXPECT_EQ(a.completionTime, b.completionTime);  // doubles: exactly
    EXPECT_EQ(a.success, b.success);
    EXPECT_EQ(a.stepsCompleted, b.stepsCompleted);
    EXPECT_EQ(a.stepsTotal, b.stepsTotal);
    EXPECT_EQ(a.frameRateHz, b.frameRateHz);
    EXPECT_EQ(a.frameMsMean, b.frameMsMean);
    EXPECT_EQ(a.frameMsP50, b.frameMsP50);
    EXPECT_EQ(a.frameMsP99, b.frameMsP99);
    EXPECT_EQ(a.frames, b.frames);
    EXPECT_EQ(a.drops, b.drops);
    EXPECT_EQ(a.flings, b.flings);
    EXPECT_EQ(a.wrongOrder, b.wrongOrder);
    EXPECT_EQ(a.maxPenetrationMm, b.maxPenetrationMm);
    EXPECT_EQ(a.maxSlipMm, b.maxSlipMm);
    EXPECT_EQ(a.appVersion, b.appVersion);
    EXPECT_EQ(a.workstation, b.workstation);
    EXPECT_EQ(a.input.format, b.input.format);
    EXPECT_EQ(a.input.description, b.input.description);
    if (withInput) {
        EXPECT_EQ(a.input.data, b.input.data);
    }
    ASSERT_EQ(a.steps.size(), b.steps.size());
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
        EXPECT_EQ(a.steps[i].index, b.steps[i].index);
        EXPECT_EQ(a.steps[i].step, b.steps[i].step);
        EXPECT_EQ(a.steps[i].done, b.steps[i].done);
        EXPECT_EQ(a.steps[i].availableAt, b.steps[i].availableAt);
        EXPECT_EQ(a.steps[i].doneAt, b.steps[i].doneAt);
        EXPECT_EQ(a.steps[i].wrongOrder, b.steps[i].wrongOrder);
    }
    ASSERT_EQ(a.events.size(), b.events.size());
    for (std::size_t i = 0; i < a.events.size(); ++i) {
        EXPECT_EQ(a.events[i].seq, b.events[i].seq);
        EXPECT_EQ(a.events[i].time, b.events[i].time);
        EXPECT_EQ(a.events[i].kind, b.events[i].kind);
        EXPECT_EQ(a.events[i].step, b.events[i].step);
        EXPECT_EQ(a.events[i].part, b.events[i].part);
        EXPECT_EQ(a.events[i].detail, b.events[i].detail);
    }
    ASSERT_EQ(a.questionnaire.has_value(), b.questionnaire.has_value());
    if (a.questionnaire) {
        EXPECT_EQ(a.questionnaire->comprehensibility, b.questionnaire->comprehensibility);
        EXPECT_EQ(a.questionnaire->complexity, b.questionnaire->complexity);
        EXPECT_EQ(a.questionnaire->stability, b.questionnaire->stability);
        EXPECT_EQ(a.questionnaire->similarity, b.questionnaire->similarity);
        EXPECT_EQ(a.questionnaire->comment, b.questionnaire->comment);
    }
}

TEST_P(Records, AnEmptyDatabaseIsCreatedAtTheCurrentSchema) {
    auto db = open();
    EXPECT_TRUE(db->connected());
    EXPECT_EQ(db->schemaVersion(), records::kSchemaVersion);
    db.reset();
    auto again = open();
    EXPECT_EQ(again->schemaVersion(), records::kSchemaVersion);
    const auto versions = rawQuery(url(), "SELECT version FROM schema_version ORDER BY version");
    ASSERT_EQ(versions.size(), 3u);  // one row per migration step, each applied once
    EXPECT_EQ(versions[0][0], "1");
    EXPECT_EQ(versions[1][0], "2");
    EXPECT_EQ(versions[2][0], "3");
    if (!postgres()) {
        EXPECT_EQ(rawQuery(url(), "PRAGMA journal_mode").at(0).at(0), "wal");
    }
}

TEST_P(Records, ATrialComesBackExactlyAsSaved) {
    auto db = open();
    const records::Trainee t = db->ensureTrainee("Ada");
    records::TrialRecord trial = sampleTrial(t.id, 0);
    const records::Session session = db->startSession(t.id, "bench-3");
    trial.sessionId = session.id;
    const records::SaveResult saved = db->saveTrial(trial);
    ASSERT_EQ(saved.where, records::SaveResult::Where::Stored) << saved.reason;
    trial.id = saved.trialId;
    trial.trialNumber = 1;

    const auto got = db->trial(db->asTrainee(t.id), saved.trialId);
    ASSERT_TRUE(got);
    expectSame(trial, *got, true);
    const auto list = db->trials(db->asTrainee(t.id));
    ASSERT_EQ(list.size(), 1u);
    expectSame(trial, list[0], false);
    EXPECT_TRUE(list[0].input.data.empty());  // the input only when asked for
    EXPECT_EQ(db->outboxSize(), 0);
}

TEST_P(Records, TrialNumbersCountPerTraineeTaskAndMethod) {
    auto db = open();
    const auto a = db->ensureTrainee("Ada"), b = db->ensureTrainee("Bo");
    for (int i = 0; i < 3; ++i)
        db->saveTrial(sampleTrial(a.id, i, "ours"));
    db->saveTrial(sampleTrial(a.id, 3, "gesture"));
    db->saveTrial(sampleTrial(b.id, 4, "ours"));
    std::multiset<std::pair<std::string, int>> numbers;
    for (const auto& t : db->trials(db->asTrainee(a.id)))
        numbers.insert({t.method, t.trialNumber});
    EXPECT_EQ(numbers, (std::multiset<std::pair<std::string, int>>{
                           {"ours", 1}, {"ours", 2}, {"ours", 3}, {"gesture", 1}}));
    EXPECT_EQ(db->trials(db->asTrainee(b.id)).at(0).trialNumber, 1);
    EXPECT_EQ(db->nextTrialNumber(a.id, "workbench", "place-all", "ours"), 4);
}

TEST_P(Records, TraineeNamesAreUniqueStoredAsGivenAndNeverEmpty) {
    auto db = open();
    const auto a = db->ensureTrainee("Ada Lovelace");
    EXPECT_EQ(a.name, "Ada Lovelace");
    EXPECT_EQ(db->ensureTrainee("Ada Lovelace").id, a.id);
    EXPECT_NE(db->ensureTrainee("Ada").id, a.id);
    // refused, never trimmed into another name: empty, edge spaces, control characters
    for (const std::string& bad :
         {std::string(""), std::string("   "), std::string("  Ada"), std::string("Ada "),
          std::string("\t=1+1"), std::string("Ada\nLovelace"), std::string("Ada\r")}) {
        EXPECT_THROW(db->ensureTrainee(bad), std::invalid_argument) << bad;
    }
    // a name that looks like a formula is a name (exports neutralise it, see Export)
    EXPECT_EQ(db->ensureTrainee("=Ada").name, "=Ada");
    EXPECT_EQ(db->trainees().size(), 3u);
    EXPECT_EQ(db->traineeByName("Ada Lovelace")->id, a.id);
    EXPECT_FALSE(db->traineeByName("nobody"));
}

TEST_P(Records, QuestionnairesAreCheckedAndCanBeAnsweredAfterTheTrial) {
    auto db = open();
    const auto a = db->ensureTrainee("Ada");
    auto trial = sampleTrial(a.id, 1);  // odd: no questionnaire
    const std::string id = db->saveTrial(trial).trialId;
    EXPECT_THROW(db->saveQuestionnaire(id, records::Questionnaire{11, 0, 0, 0, "", ""}),
                 std::invalid_argument);
    EXPECT_THROW(db->saveQuestionnaire(id, records::Questionnaire{0, -1, 0, 0, "", ""}),
                 std::invalid_argument);
    EXPECT_THROW(db->saveQuestionnaire("no-such-trial", records::Questionnaire{}),
                 std::invalid_argument);
    db->saveQuestionnaire(id, records::Questionnaire{1, 2, 3, 4, "first", ""});
    db->saveQuestionnaire(id, records::Questionnaire{10, 9, 8, 7, "second thoughts", ""});
    const auto got = db->trial(db->asTrainee(a.id), id);
    ASSERT_TRUE(got && got->questionnaire);
    EXPECT_EQ(got->questionnaire->comprehensibility, 10);
    EXPECT_EQ(got->questionnaire->similarity, 7);
    EXPECT_EQ(got->questionnaire->comment, "second thoughts");
    EXPECT_FALSE(got->questionnaire->answeredAt.empty());
    auto bad = sampleTrial(a.id, 2);
    bad.questionnaire = records::Questionnaire{5, 5, 5, 42, "", ""};
    EXPECT_THROW(db->saveTrial(bad), std::invalid_argument);
}

TEST_P(Records, ATraineeSeesOnlyTheirOwnTrialsAndCannotExport) {
    auto db = open();
    const auto a = db->ensureTrainee("Ada"), b = db->ensureTrainee("Bo");
    const std::string mine = db->saveTrial(sampleTrial(a.id, 0)).trialId;
    const std::string theirs = db->saveTrial(sampleTrial(b.id, 1)).trialId;
    const records::Viewer ada = db->asTrainee(a.id);
    const auto list = db->trials(ada);
    ASSERT_EQ(list.size(), 1u);
    EXPECT_EQ(list[0].id, mine);
    records::TrialFilter other;
    other.traineeId = b.id;
    EXPECT_THROW(db->trials(ada, other), AccessDenied);
    EXPECT_THROW(db->trial(ada, theirs), AccessDenied);
    EXPECT_THROW(db->deleteTrial(ada, theirs), AccessDenied);
    EXPECT_THROW(db->allTrainees(ada), AccessDenied);
    EXPECT_THROW(db->pseudonymSalt(ada), AccessDenied);
    EXPECT_THROW(records::exportRecords(*db, ada, (dir().path() / "out").string(),
                                        records::ExportFormat::Csv, false),
                 AccessDenied);
    EXPECT_FALSE(std::filesystem::exists(dir().path() / "out"));
    EXPECT_EQ(db->trials(db->asTrainee(b.id)).size(), 1u);  // nothing was deleted
}

TEST_P(Records, TrainerPasswordsAreSaltedHashedAndChecked) {
    auto db = open();
    const std::string password = "correct horse battery";
    EXPECT_FALSE(db->hasTrainers());
    EXPECT_THROW(db->addTrainer("Ms Li", "short"), std::invalid_argument);
    db->addTrainer("Ms Li", password);  // the first: by anyone
    EXPECT_TRUE(db->hasTrainers());
    EXPECT_THROW(db->addTrainer("Mr Wu", "another password"), AccessDenied);
    EXPECT_THROW(db->asTrainer("Ms Li", "wrong password"), AccessDenied);
    EXPECT_THROW(db->asTrainer("Ms Li", ""), AccessDenied);
    try {
        db->asTrainer("nobody", password);
        FAIL() << "an unknown trainer was let in";
    } catch (const AccessDenied& e) {
        EXPECT_EQ(std::string(e.what()).find(password), std::string::npos);
    }
    const records::Viewer li = db->asTrainer("Ms Li", password);
    EXPECT_TRUE(li.isTrainer());
    db->addTrainer("Mr Wu", "another password", &li);
    EXPECT_TRUE(db->asTrainer("Mr Wu", "another password").isTrainer());

    const auto stored = rawQuery(url(), "SELECT name, password_hash FROM trainers ORDER BY name");
    ASSERT_EQ(stored.size(), 2u);
    std::set<std::string> salts;
    for (const auto& row : stored) {
        EXPECT_EQ(row[1].rfind("pbkdf2-sha256$2000$", 0), 0u) << row[1];
        EXPECT_EQ(row[1].find(password), std::string::npos);
        EXPECT_EQ(row[1].find("another password"), std::string::npos);
        salts.insert(row[1].substr(0, row[1].rfind('$')));
    }
    EXPECT_EQ(salts.size(), 2u);  // each its own salt

    db->setTrainerPassword(li, "a new long password");
    EXPECT_THROW(db->asTrainer("Ms Li", password), AccessDenied);
    EXPECT_TRUE(db->asTrainer("Ms Li", "a new long password").isTrainer());
    EXPECT_THROW(db->setTrainerPassword(db->asTrainee("x"), "whatever long"), AccessDenied);
}

TEST_P(Records, AnUnknownTrainerCostsTheSameWorkAsAWrongPassword) {
    auto db = open();
    db->addTrainer("Ms Li", "correct horse battery");
    auto work = [&](const std::string& name, const std::string& password) {
        const long long before = records::passwordWork();
        EXPECT_THROW(db->asTrainer(name, password), AccessDenied);
        return records::passwordWork() - before;
    };
    (void)work("warm-up", "x");  // the stand-in hash is made once
    const long long wrong = work("Ms Li", "wrong password");
    const long long unknown = work("nobody", "wrong password");
    EXPECT_EQ(wrong, 2000) << "one PBKDF2 check of the stored hash's iterations";
    EXPECT_EQ(unknown, wrong) << "trainer names cannot be found by timing";
}

TEST_P(Records, RepeatedFailedSignInsMakeTheNextWaitAcrossProcesses) {
    records::OpenOptions o = options();
    o.signInBackoffSeconds = 0.4;
    auto db = records::Records::open(url(), o);
    db->addTrainer("Ms Li", "correct horse battery");
    for (int i = 0; i < records::kFreeSignInFailures; ++i)
        EXPECT_THROW(db->asTrainer("Ms Li", "guess " + std::to_string(i)), AccessDenied);
    // the next try waits, even with the right password, and even from another "process"
    auto other = records::Records::open(url(), o);
    const long long before = records::passwordWork();
    try {
        other->asTrainer("Ms Li", "correct horse battery");
        FAIL() << "no back-off";
    } catch (const AccessDenied& e) {
        EXPECT_NE(std::string(e.what()).find("failed trainer sign-ins in a row: try again in"),
                  std::string::npos)
            << e.what();
    }
    EXPECT_EQ(records::passwordWork(), before) << "no password is checked while waiting";
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    EXPECT_TRUE(other->asTrainer("Ms Li", "correct horse battery").isTrainer());
    // a success starts the count again
    EXPECT_THROW(db->asTrainer("Ms Li", "wrong"), AccessDenied);
    EXPECT_TRUE(db->asTrainer("Ms Li", "correct horse battery").isTrainer());
}

TEST_P(Records, ATrainerSeesEveryoneAndDeletesWholeTrials) {
    auto db = open();
    db->addTrainer("Ms Li", "trainer password");
    const auto trainer = db->asTrainer("Ms Li", "trainer password");
    const auto a = db->ensureTrainee("Ada"), b = db->ensureTrainee("Bo");
    const std::string gone = db->saveTrial(sampleTrial(a.id, 0)).trialId;
    db->saveTrial(sampleTrial(b.id, 1));
    EXPECT_EQ(db->trials(trainer).size(), 2u);
    EXPECT_EQ(db->allTrainees(trainer).size(), 2u);
    records::TrialFilter f;
    f.method = "ours";
    f.traineeId = b.id;
    EXPECT_EQ(db->trials(trainer, f).size(), 1u);
    EXPECT_TRUE(db->deleteTrial(trainer, gone));
    EXPECT_FALSE(db->deleteTrial(trainer, gone));
    EXPECT_EQ(db->trials(trainer).size(), 1u);
    for (const char* table : {"trial_steps", "trial_events", "questionnaires"}) {
        EXPECT_EQ(rawQuery(url(), std::string("SELECT COUNT(*) FROM ") + table +
                                      " WHERE trial_id = '" + gone + "'")
                      .at(0)
                      .at(0),
                  "0")
            << table;
    }
}

TEST_P(Records, Version1IsMigratedToVersion2KeepingEveryTrial) {
    std::string id;
    {
        auto o = options();
        o.migrateTo = 1;
        auto v1 = records::Records::open(url(), o);
        EXPECT_EQ(v1->schemaVersion(), 1);
        const auto a = v1->ensureTrainee("Ada");
        id = v1->saveTrial(sampleTrial(a.id, 0)).trialId;
    }
    EXPECT_EQ(rawQuery(url(), "SELECT MAX(version) FROM schema_version").at(0).at(0), "1");
    auto v2 = open();
    EXPECT_EQ(v2->schemaVersion(), records::kSchemaVersion);
    v2->addTrainer("Ms Li", "trainer password");
    const auto trainer = v2->asTrainer("Ms Li", "trainer password");
    ASSERT_EQ(v2->trials(trainer).size(), 1u);
    EXPECT_EQ(v2->trials(trainer)[0].id, id);
    EXPECT_EQ(v2->pseudonymSalt(trainer).size(), 64u);
}

TEST_P(Records, Version2IsMigratedToVersion3AndFasteningStepsKeepTheirTorque) {
    {
        auto o = options();
        o.migrateTo = 2;
        auto v2 = records::Records::open(url(), o);
        EXPECT_EQ(v2->schemaVersion(), 2);
        v2->saveTrial(sampleTrial(v2->ensureTrainee("Ada").id, 0));
    }
    auto db = open();
    EXPECT_EQ(db->schemaVersion(), 3);
    const auto ada = db->ensureTrainee("Ada");
    auto t = sampleTrial(ada.id, 1);
    t.steps[1].torqueNm = 24.6;
    t.steps[1].turns = 6.25;
    t.steps[2].torqueNm = 31.5;
    t.steps[2].turns = 6.5;
    t.steps[2].overTorque = true;
    const std::string id = db->saveTrial(t).trialId;
    db->addTrainer("Ms Li", "trainer password");
    const auto trials = db->trials(db->asTrainer("Ms Li", "trainer password"));
    ASSERT_EQ(trials.size(), 2u);
    for (const auto& back : trials) {
        if (back.id != id) {
            for (const auto& st : back.steps)  // the trial from version 2: no fastening
                EXPECT_FALSE(st.torqueNm.has_value());
            continue;
        }
        ASSERT_EQ(back.steps.size(), 4u);
        EXPECT_FALSE(back.steps[0].torqueNm.has_value());
        EXPECT_FALSE(back.steps[0].turns.has_value());
        EXPECT_DOUBLE_EQ(*back.steps[1].torqueNm, 24.6);
        EXPECT_DOUBLE_EQ(*back.steps[1].turns, 6.25);
        EXPECT_FALSE(back.steps[1].overTorque);
        EXPECT_DOUBLE_EQ(*back.steps[2].torqueNm, 31.5);
        EXPECT_TRUE(back.steps[2].overTorque);
    }
}

TEST_P(Records, ANewerSchemaIsRefusedAndLeftUntouched) {
    {
        auto db = open();
        db->saveTrial(sampleTrial(db->ensureTrainee("Ada").id, 0));
    }
    rawQuery(url(), "INSERT INTO schema_version (version, applied_at) VALUES (99, 'later')");
    try {
        open();
        FAIL() << "a database from a newer HandsOn was opened";
    } catch (const DatabaseError& e) {
        EXPECT_NE(std::string(e.what()).find("newer"), std::string::npos) << e.what();
    }
    EXPECT_EQ(rawQuery(url(), "SELECT COUNT(*) FROM trials").at(0).at(0), "1");
    EXPECT_EQ(rawQuery(url(), "SELECT MAX(version) FROM schema_version").at(0).at(0), "99");
}

TEST_P(Records, ADatabaseOfSomethingElseIsRefused) {
    rawQuery(url(), "CREATE TABLE invoices (id INTEGER PRIMARY KEY, amount INTEGER)");
    try {
        open();
        FAIL() << "a foreign database was taken over";
    } catch (const DatabaseError& e) {
        EXPECT_NE(std::string(e.what()).find("not a HandsOn records database"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(rawQuery(url(), "SELECT COUNT(*) FROM invoices").at(0).at(0), "0");
}

INSTANTIATE_TEST_SUITE_P(Backends, Records, ::testing::Values(Backend::Sqlite, Backend::Postgres),
                         test::backendName);

// --- what does not depend on the backend ------------------------------------------------

TEST(DatabaseUrl, ParsesEveryFormAndNeverShowsThePassword) {
    auto u = records::parseDatabaseUrl("postgresql://trainer:p%40ss%3Aword@db.example:6543/centre");
    EXPECT_EQ(u.kind, records::DatabaseUrl::Kind::Postgres);
    EXPECT_EQ(u.user, "trainer");
    EXPECT_EQ(u.password, "p@ss:word");
    EXPECT_EQ(u.host, "db.example");
    EXPECT_EQ(u.port, 6543);
    EXPECT_EQ(u.database, "centre");
    EXPECT_EQ(u.redacted(), "postgresql://trainer:***@db.example:6543/centre");
    EXPECT_EQ(records::parseDatabaseUrl("postgres://me@host/db").port, 5432);
    EXPECT_EQ(records::parseDatabaseUrl("sqlite:/var/a.sqlite").path, "/var/a.sqlite");
    EXPECT_EQ(records::parseDatabaseUrl("sqlite:///var/a.sqlite").path, "/var/a.sqlite");
    EXPECT_EQ(records::parseDatabaseUrl("rel/a.sqlite").path, "rel/a.sqlite");
    EXPECT_EQ(records::parseDatabaseUrl("postgresql://u:pw@h/db?connect_timeout=5").options,
              "connect_timeout=5");
    for (const char* bad :
         {"", "sqlite:", "mysql://u:topsecret@h/db", "postgresql://u:topsecret@h/",
          "postgresql://u:topsecret@h/db?evil=1"}) {
        try {
            records::parseDatabaseUrl(bad);
            ADD_FAILURE() << "accepted " << bad;
        } catch (const DatabaseError& e) {
            EXPECT_EQ(std::string(e.what()).find("topsecret"), std::string::npos) << e.what();
        }
    }
}

TEST(Password, HashesAreSaltedAndVerifyOnlyTheirPassword) {
    const std::string a = records::hashPassword("open sesame", 1000);
    const std::string b = records::hashPassword("open sesame", 1000);
    EXPECT_NE(a, b);
    EXPECT_TRUE(records::verifyPassword("open sesame", a));
    EXPECT_TRUE(records::verifyPassword("open sesame", b));
    EXPECT_FALSE(records::verifyPassword("open sesamE", a));
    EXPECT_FALSE(records::verifyPassword("", a));
    EXPECT_FALSE(records::verifyPassword("open sesame", "open sesame"));
    EXPECT_FALSE(records::verifyPassword("open sesame", "pbkdf2-sha256$x$y$z"));
    EXPECT_EQ(a.find("open sesame"), std::string::npos);
}

}  // namespace
}  // namespace handson

namespace handson {
namespace {

TEST(RedactSecrets, EveryPasswordInACommandLineIsReplaced) {
    using records::redactSecrets;
    EXPECT_EQ(redactSecrets("experiment --db 'postgresql://alice:pg%40s3cr3t@127.0.0.1:5432/db'"),
              "experiment --db 'postgresql://alice:***@127.0.0.1:5432/db'");
    EXPECT_EQ(redactSecrets("postgres://u:p@ss@h/db"), "postgres://u:***@h/db")
        << "a raw '@' in the password";
    EXPECT_EQ(redactSecrets("postgresql://u@h/db?Password=abc&x=1"),
              "postgresql://u@h/db?Password=***&x=1");
    EXPECT_EQ(redactSecrets("https://key:secret@lrs.example/xAPI/ and http://a:b@c"),
              "https://key:***@lrs.example/xAPI/ and http://a:***@c");
    EXPECT_EQ(redactSecrets("postgresql://u@h:5432/db"), "postgresql://u@h:5432/db");
    EXPECT_EQ(redactSecrets("no url, no secret"), "no url, no secret");
}

}  // namespace
}  // namespace handson
