// Learning records (issue 17): a trial's xAPI statements, and sending them to a real LRS
// (Learning Locker's statements service, tests/support/LrsServer.h) through the offline queue.

#include <handson/records/Records.h>
#include <handson/scenes/Resources.h>
#include <handson/xapi/Lrs.h>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <thread>

#include "../support/Files.h"
#include "../support/LrsServer.h"
#include "../support/RunCli.h"
#include "../support/TempDir.h"
#include "../support/TestCertificates.h"

namespace handson {
namespace {

using nlohmann::json;

// a trial of the workbench's task as the records hold one: two steps done of six
records::TrialRecord workbenchTrial(bool success) {
    records::TrialRecord t;
    t.id =
        success ? "0b9a4c2e-6a51-4c33-9e1a-3f2f5d0c1a01" : "0b9a4c2e-6a51-4c33-9e1a-3f2f5d0c1a02";
    t.traineeId = "7d1e0c55-0d43-4b8b-9a8e-2c4c0e6f9b10";
    t.sessionId = "2f6c1a9e-3b7d-4d12-8e5f-9a0b1c2d3e4f";
    t.scene = "workbench";
    t.task = "place-all";
    t.method = "ours";
    t.trialNumber = 2;
    t.startedAt = "2026-12-24T08:00:00.000Z";
    t.endedAt = success ? "2026-12-24T08:00:41.180Z" : "2026-12-24T08:05:00.000Z";
    t.success = success;
    if (success) t.completionTime = 41.18;
    t.stepsTotal = 6;
    t.stepsCompleted = success ? 6 : 2;
    t.frameRateHz = 89.9;
    t.drops = success ? 0 : 3;
    t.flings = 1;
    t.wrongOrder = 1;
    t.appVersion = "0.16.0";
    t.workstation = "bay 3";
    const SceneDescription scene = findScene("workbench");
    const Task& task = *scene.task("place-all");
    for (std::size_t i = 0; i < task.steps.size(); ++i) {
        records::StepRecord s;
        s.index = static_cast<int>(i);
        s.step = task.steps[i].id;
        s.done = success || i < 2;
        s.doneAt = 6.5 * static_cast<double>(i + 1);
        s.wrongOrder = i == 1 ? 1 : 0;
        t.steps.push_back(s);
    }
    return t;
}

std::vector<json> statementsOf(const records::TrialRecord& t, xapi::ActorOptions actor = {},
                               const std::string& name = "Ada Lovelace") {
    xapi::StatementInput in;
    in.trial = &t;
    in.trainee.id = t.traineeId;
    in.trainee.name = name;
    in.pseudonym = "p-0123456789abcdef";
    in.names = xapi::taskNames(findScene("workbench"), t.task);
    return xapi::trialStatements(in, actor);
}

std::string verbOf(const json& s) {
    const std::string id = s.at("verb").at("id");
    return id.substr(id.rfind('/') + 1);
}

TEST(XapiStatements, ATrialIsAttemptedItsStepsCompletedOrInteractedThenPassedOrFailed) {
    const auto failed = statementsOf(workbenchTrial(false));
    std::vector<std::string> verbs;
    for (const json& s : failed)
        verbs.push_back(verbOf(s));
    EXPECT_EQ(verbs,
              (std::vector<std::string>{"attempted", "completed", "completed", "interacted",
                                        "interacted", "interacted", "interacted", "failed"}));
    const auto passed = statementsOf(workbenchTrial(true));
    ASSERT_EQ(passed.size(), 9u);  // attempted, 6 steps, completed, passed
    EXPECT_EQ(verbOf(passed[7]), "completed");
    EXPECT_EQ(verbOf(passed[8]), "passed");

    const json& end = passed[8];
    EXPECT_EQ(end.at("object").at("id"),
              "https://w3id.org/handson/xapi/activities/task/workbench/place-all");
    EXPECT_EQ(end.at("object").at("definition").at("name").at("en-US"),
              "Put every part on its marked place");
    EXPECT_EQ(end.at("object").at("definition").at("name").at("zh-CN"), "把每个零件放到标记的位置");
    EXPECT_EQ(passed[1].at("object").at("definition").at("name").at("zh-CN"),
              "把木球放到垫子上的位置");
    EXPECT_EQ(passed[1].at("context").at("contextActivities").at("parent")[0].at("id"),
              end.at("object").at("id"));
    const json& result = end.at("result");
    EXPECT_EQ(result.at("success"), true);
    EXPECT_EQ(result.at("completion"), true);
    EXPECT_EQ(result.at("duration"), "PT41.18S");
    EXPECT_EQ(result.at("score").at("scaled"), 1.0);
    const json& ext = result.at("extensions");
    EXPECT_EQ(ext.at("https://w3id.org/handson/xapi/extensions/method"), "ours");
    EXPECT_EQ(ext.at("https://w3id.org/handson/xapi/extensions/drops"), 0);
    EXPECT_EQ(ext.at("https://w3id.org/handson/xapi/extensions/flings"), 1);
    EXPECT_EQ(ext.at("https://w3id.org/handson/xapi/extensions/wrong-order-attempts"), 1);
    EXPECT_DOUBLE_EQ(ext.at("https://w3id.org/handson/xapi/extensions/frame-rate-hz").get<double>(),
                     89.9);
    const json& fail = failed.back().at("result");
    EXPECT_EQ(fail.at("success"), false);
    EXPECT_EQ(fail.at("completion"), false);
    EXPECT_EQ(fail.at("duration"), "PT5M0S");  // the whole trial, to the time limit
    EXPECT_NEAR(fail.at("score").at("scaled").get<double>(), 2.0 / 6.0, 1e-12);
    EXPECT_EQ(failed.front().at("timestamp"), "2026-12-24T08:00:00.000Z");
    EXPECT_EQ(failed[2].at("timestamp"), "2026-12-24T08:00:13.000Z");  // its step done at 13 s
    EXPECT_EQ(failed.front().at("context").at("registration"), workbenchTrial(false).sessionId);
    // the trainee as an account on the workstation's page, with their name
    EXPECT_EQ(end.at("actor").at("account").at("name"), workbenchTrial(true).traineeId);
    EXPECT_EQ(end.at("actor").at("account").at("homePage"),
              "https://w3id.org/handson/xapi/workstation/bay%203");
    EXPECT_EQ(end.at("actor").at("name"), "Ada Lovelace");
}

TEST(XapiStatements, AFasteningStepCarriesItsTorqueTurnsAndOverTorque) {
    records::TrialRecord t = workbenchTrial(true);
    t.steps[0].torqueNm = 24.6;
    t.steps[0].turns = 6.25;
    t.steps[1].torqueNm = 31.5;
    t.steps[1].turns = 6.5;
    t.steps[1].overTorque = true;
    const auto s = statementsOf(t);
    const std::string x = "https://w3id.org/handson/xapi/extensions/";
    const json& first = s[1].at("result").at("extensions");
    EXPECT_DOUBLE_EQ(first.at(x + "achieved-torque-nm").get<double>(), 24.6);
    EXPECT_DOUBLE_EQ(first.at(x + "turns").get<double>(), 6.25);
    EXPECT_FALSE(first.contains(x + "over-torque"));
    const json& second = s[2].at("result").at("extensions");
    EXPECT_EQ(second.at(x + "over-torque"), true);
    // a step that is not fastening carries none of them
    EXPECT_FALSE(s[3].at("result").contains("extensions") &&
                 s[3].at("result").at("extensions").contains(x + "achieved-torque-nm"));
}

TEST(XapiStatements, IdsAreUuidsMadeFromTheTrialSoThatSendingTwiceStoresOnce) {
    const std::regex v5("[0-9a-f]{8}-[0-9a-f]{4}-5[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}");
    const auto a = statementsOf(workbenchTrial(true));
    const auto again = statementsOf(workbenchTrial(true));
    const auto other = statementsOf(workbenchTrial(false));
    std::set<std::string> ids;
    for (std::size_t i = 0; i < a.size(); ++i) {
        const std::string id = a[i].at("id");
        EXPECT_TRUE(std::regex_match(id, v5)) << id;
        EXPECT_EQ(id, again[i].at("id").get<std::string>());
        ids.insert(id);
    }
    for (const json& s : other)
        ids.insert(s.at("id").get<std::string>());
    EXPECT_EQ(ids.size(), a.size() + other.size());  // no two alike
    // RFC 4122's own example of a name-based id is not ours to check; this is: the same name,
    // the same id, a version-5 UUID
    EXPECT_EQ(xapi::statementUuid("x"), xapi::statementUuid("x"));
    EXPECT_NE(xapi::statementUuid("x"), xapi::statementUuid("y"));
}

TEST(XapiStatements, APseudonymReplacesTheTraineeAndAnMboxNeedsAnEmailAddress) {
    xapi::ActorOptions pseudo;
    pseudo.pseudonymise = true;
    for (const json& s : statementsOf(workbenchTrial(true), pseudo)) {
        EXPECT_EQ(s.at("actor").at("account").at("name"), "p-0123456789abcdef");
        EXPECT_FALSE(s.at("actor").contains("name"));
        EXPECT_EQ(s.dump().find("Ada"), std::string::npos);
        EXPECT_EQ(s.dump().find(workbenchTrial(true).traineeId), std::string::npos);
    }
    xapi::ActorOptions mbox;
    mbox.kind = xapi::ActorOptions::Kind::Mbox;
    try {
        statementsOf(workbenchTrial(true), mbox);
        FAIL() << "an mbox actor without an e-mail address";
    } catch (const xapi::StatementError& e) {
        EXPECT_NE(std::string(e.what()).find("Ada Lovelace"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("e-mail"), std::string::npos) << e.what();
    }
    const auto mailed = statementsOf(workbenchTrial(true), mbox, "ada@example.com");
    EXPECT_EQ(mailed[0].at("actor").at("mbox"), "mailto:ada@example.com");
    EXPECT_FALSE(mailed[0].at("actor").contains("account"));
}

TEST(XapiStatements, DurationsAreIso8601ToTheHundredth) {
    EXPECT_EQ(xapi::isoDuration(41.18), "PT41.18S");
    EXPECT_EQ(xapi::isoDuration(41.1), "PT41.1S");
    EXPECT_EQ(xapi::isoDuration(65.5), "PT1M5.5S");
    EXPECT_EQ(xapi::isoDuration(3603.0), "PT1H0M3S");
    EXPECT_EQ(xapi::isoDuration(0.0), "PT0S");
    EXPECT_EQ(xapi::isoDuration(-1.0), "PT0S");
}

// --- against a real LRS --------------------------------------------------------------------------

using test::runCli;

// every statement the LRS holds, by id
std::map<std::string, json> stored(const xapi::LrsClient& client) {
    std::map<std::string, json> out;
    std::string query = "limit=500";
    for (int page = 0; page < 100; ++page) {
        const xapi::LrsReply r = client.getStatements(query);
        if (r.status != 200) throw std::runtime_error("GET statements: " + r.message());
        const json j = json::parse(r.body);
        for (const json& s : j.at("statements"))
            out[s.at("id").get<std::string>()] = s;
        const auto link = j.find("more");
        if (link == j.end() || !link->is_string()) break;
        const std::string more = link->get<std::string>();
        if (more.empty()) break;
        query = more.substr(more.find('?') + 1);
    }
    return out;
}

// what we sent, as the LRS keeps it: the LRS adds who stored it, when, and its version
json asSent(json s) {
    for (const char* added : {"stored", "authority", "version"})
        s.erase(added);
    return s;
}

class Lrs : public ::testing::Test {
  protected:
    void SetUp() override {
        lrs_ = std::make_unique<test::LrsServer>(dir_.path());
        db_ = "sqlite:" + (dir_.path() / "records.sqlite").string();
        // a trainer, to read everyone's trials
        std::string out;
        ASSERT_EQ(runCli("trainer add Grace --db '" + db_ + "'", &out, dir_.path() / "t.err",
                         "HANDSON_NEW_PASSWORD=correct-horse"),
                  0)
            << test::slurp(dir_.path() / "t.err");
    }
    std::string env() const {
        return "HANDSON_XAPI_KEY='" + std::string(test::LrsServer::kKey) +
               "' HANDSON_XAPI_SECRET='" + test::LrsServer::kSecret +
               "' HANDSON_TRAINER=Grace HANDSON_TRAINER_PASSWORD=correct-horse";
    }
    // the statements `xapi preview` gives for a trial
    json preview(const std::string& trial) {
        std::string out;
        EXPECT_EQ(runCli("xapi preview " + trial + " --db '" + db_ + "'", &out,
                         dir_.path() / "p.err", env()),
                  0)
            << test::slurp(dir_.path() / "p.err");
        return json::parse(out);
    }
    std::vector<records::TrialRecord> trials() {
        auto r = records::Records::open(db_);
        return r->trials(r->asTrainer("Grace", "correct-horse"));
    }
    test::TempDir dir_;
    std::unique_ptr<test::LrsServer> lrs_;
    std::string db_;
};

TEST_F(Lrs, AnExperimentsStatementsAreStoredAndReadBackEqualAndPassTheValidator) {
    std::string out;
    const int status = runCli(
        "experiment --trainees 1 --trials 1 --tasks workbench --methods "
        "ours,physics --quiet --xapi --lrs " +
            lrs_->endpoint() + " --db '" + db_ + "' --report " + (dir_.path() / "report").string(),
        &out, dir_.path() / "e.err", env());
    const std::string err = test::slurp(dir_.path() / "e.err");
    ASSERT_EQ(status, 0) << out << err;
    EXPECT_NE(err.find("statements sent, 0 refused, 0 waiting"), std::string::npos) << err;
    // the secret is in no output and no file of the report
    EXPECT_EQ(err.find(test::LrsServer::kSecret), std::string::npos);
    EXPECT_EQ(out.find(test::LrsServer::kSecret), std::string::npos);
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir_.path() / "report")) {
        if (!e.is_regular_file()) continue;
        EXPECT_EQ(test::slurp(e.path()).find(test::LrsServer::kSecret), std::string::npos)
            << e.path();
    }

    const auto held = stored(xapi::LrsClient(lrs_->config()));
    const auto all = trials();
    ASSERT_EQ(all.size(), 2u);
    std::size_t expected = 0;
    json everything = json::array();
    for (const records::TrialRecord& t : all) {
        const json statements = preview(t.id);
        expected += statements.size();
        for (const json& s : statements) {
            everything.push_back(s);
            const auto it = held.find(s.at("id").get<std::string>());
            ASSERT_NE(it, held.end()) << s.dump();
            EXPECT_EQ(asSent(it->second), s) << "stored:\n"
                                             << it->second.dump(2) << "\nsent:\n"
                                             << s.dump(2);
        }
    }
    EXPECT_EQ(held.size(), expected);  // one success (ours) and one failure (physics)
    EXPECT_GE(expected, 2u * 8u);

    // Learning Locker's validator finds nothing wrong with any of them
    const auto file = dir_.path() / "statements.json";
    std::ofstream(file) << everything.dump();
    const std::string check = "node " + std::string(HANDSON_LRS_DIR) + "/validate.js " +
                              file.string() + " > " + (dir_.path() / "v.txt").string() + " 2>&1";
    EXPECT_EQ(std::system(check.c_str()), 0) << test::slurp(dir_.path() / "v.txt");
    EXPECT_NE(test::slurp(dir_.path() / "v.txt").find(" 0 problems"), std::string::npos);
}

TEST_F(Lrs, AWrongKeyIsRefusedWithTheLrsMessageAndNothingLeavesTheQueue) {
    const records::TrialRecord t = workbenchTrial(true);
    records::Trainee ada{t.traineeId, "Ada Lovelace", ""};
    const auto queue = (dir_.path() / "q.sqlite").string();
    {
        xapi::XapiSink wrong(lrs_->config("not-the-secret"), queue);
        const xapi::FlushResult r = wrong.send(t, ada, "", nullptr);
        EXPECT_EQ(r.sent, 0);
        EXPECT_EQ(r.waiting, 9);
        EXPECT_NE(r.error.find("refused the key (HTTP 401)"), std::string::npos) << r.error;
        EXPECT_NE(r.error.find("Unauthorised"), std::string::npos) << r.error;  // the LRS's words
        EXPECT_EQ(r.error.find("not-the-secret"), std::string::npos);
        EXPECT_EQ(wrong.status().lastError, r.error);
    }
    EXPECT_TRUE(stored(xapi::LrsClient(lrs_->config())).empty());
    // the right key: what waited goes, once
    xapi::XapiSink right(lrs_->config(), queue);
    const xapi::FlushResult r = right.flush();
    EXPECT_EQ(r.sent, 9);
    EXPECT_EQ(r.waiting, 0);
    EXPECT_TRUE(r.error.empty()) << r.error;
    EXPECT_EQ(stored(xapi::LrsClient(lrs_->config())).size(), 9u);
    EXPECT_EQ(right.status().trialsSent, 1);
}

// The LRS behind TLS with a certificate authority the test makes (issue 37): trusted only when
// the client is given that authority; an unknown authority, a certificate for another host and
// an authority file that cannot be read are refused with a message that says which, and every
// statement waits in the queue until a good connection takes it.
TEST_F(Lrs, OverHttpsTheLrsIsTrustedThroughItsAuthorityAndForItsHostNameOnly) {
    const test::TestCertificates certs = test::makeTestCertificates(dir_.path() / "tls");
    const records::TrialRecord t = workbenchTrial(true);
    records::Trainee ada{t.traineeId, "Ada Lovelace", ""};
    const auto queue = (dir_.path() / "q.sqlite").string();
    xapi::LrsConfig https = lrs_->config();
    https.endpoint = lrs_->startTls(certs.cert, certs.key);
    ASSERT_EQ(https.endpoint.rfind("https://127.0.0.1:", 0), 0u) << https.endpoint;
    {
        // the system's authorities do not know the test's
        xapi::XapiSink sink(https, queue);
        const xapi::FlushResult r = sink.send(t, ada, "", nullptr);
        EXPECT_EQ(r.sent, 0);
        EXPECT_EQ(r.waiting, 9);
        EXPECT_NE(r.error.find("its certificate is not one to trust"), std::string::npos)
            << r.error;
        EXPECT_NE(r.error.find("HANDSON_XAPI_CA_FILE"), std::string::npos) << r.error;
        EXPECT_EQ(r.error.find(test::LrsServer::kSecret), std::string::npos);
    }
    {
        xapi::LrsConfig missing = https;
        missing.caFile = (dir_.path() / "no-such-ca.pem").string();
        xapi::XapiSink sink(missing, queue);
        const xapi::FlushResult r = sink.flush();
        EXPECT_EQ(r.sent, 0);
        EXPECT_NE(r.error.find(missing.caFile), std::string::npos) << r.error;
    }
    EXPECT_TRUE(stored(xapi::LrsClient(lrs_->config())).empty());
    {
        // given the authority, the same queue goes, once
        xapi::LrsConfig trusted = https;
        trusted.caFile = certs.caCert.string();
        xapi::XapiSink sink(trusted, queue);
        const xapi::FlushResult r = sink.flush();
        EXPECT_TRUE(r.error.empty()) << r.error;
        EXPECT_EQ(r.sent, 9);
        EXPECT_EQ(r.waiting, 0);
        EXPECT_EQ(stored(xapi::LrsClient(trusted)).size(), 9u);  // read back over HTTPS too
    }
    {
        // the same authority's certificate for another host name is refused
        xapi::LrsConfig other = https;
        other.endpoint = lrs_->startTls(certs.otherCert, certs.otherKey);
        other.caFile = certs.caCert.string();
        xapi::XapiSink sink(other, queue);
        const xapi::FlushResult r = sink.send(workbenchTrial(false), ada, "", nullptr);
        EXPECT_EQ(r.sent, 0);
        EXPECT_GT(r.waiting, 0);
        EXPECT_NE(r.error.find("not signed by " + certs.caCert.string() + " for this host name"),
                  std::string::npos)
            << r.error;
    }
    EXPECT_EQ(stored(xapi::LrsClient(lrs_->config())).size(), 9u);
    // the authority from the environment, as the program and the CLI read it
    ::setenv("HANDSON_XAPI_CA_FILE", certs.caCert.c_str(), 1);
    EXPECT_EQ(xapi::lrsConfigFromEnvironment().caFile, certs.caCert.string());
    ::unsetenv("HANDSON_XAPI_CA_FILE");
}

TEST_F(Lrs, SendingTwiceStoresOnceAndARefusedStatementNamesTheLrsMessage) {
    const records::TrialRecord t = workbenchTrial(false);
    records::Trainee ada{t.traineeId, "Ada Lovelace", ""};
    // two queues: the same statements sent twice, as two workstations would
    for (const char* q : {"a.sqlite", "b.sqlite"}) {
        xapi::XapiSink sink(lrs_->config(), (dir_.path() / q).string());
        const xapi::FlushResult r = sink.send(t, ada, "", nullptr);
        EXPECT_EQ(r.sent, 8) << q;
        EXPECT_TRUE(r.error.empty()) << r.error;
        // a trial the LRS has taken is not queued again
        EXPECT_FALSE(xapi::StatementQueue((dir_.path() / q).string())
                         .enqueue(lrs_->endpoint(), t.id, statementsOf(t)));
    }
    EXPECT_EQ(stored(xapi::LrsClient(lrs_->config())).size(), 8u);

    // the same id with other content: the LRS refuses it (409), the rest goes
    std::vector<json> changed = statementsOf(t);
    changed[0]["result"] = {{"completion", true}};
    json fresh = statementsOf(workbenchTrial(true))[0];
    xapi::StatementQueue queue((dir_.path() / "c.sqlite").string());
    ASSERT_TRUE(queue.enqueue(lrs_->endpoint(), "changed", {changed[0], fresh}));
    const xapi::FlushResult r = queue.flush(xapi::LrsClient(lrs_->config()));
    EXPECT_EQ(r.sent, 1);
    EXPECT_EQ(r.refused, 1);
    ASSERT_EQ(r.refusals.size(), 1u);
    EXPECT_NE(r.refusals[0].find(changed[0].at("id").get<std::string>()), std::string::npos);
    EXPECT_NE(r.refusals[0].find("HTTP 409"), std::string::npos) << r.refusals[0];
    EXPECT_EQ(queue.status(lrs_->endpoint()).refused, 1);
    EXPECT_EQ(queue.status(lrs_->endpoint()).waiting, 0);
}

// The LRS goes away in the middle of an experiment and comes back empty-handed (it keeps its
// statements in memory): what it had taken before is what it had; everything it had not is
// sent to it once it is back; no statement is sent to both, none is missing.
TEST_F(Lrs, TheLrsStoppedMidExperimentAndRestartedLosesNothingAndDuplicatesNothing) {
    const std::string command =
        env() + " " + std::string(HANDSON_CLI) +
        " experiment --trainees 3 --trials 2 --tasks workbench/place-all "
        "--methods ours,gesture --jobs 1 --quiet --xapi --lrs " +
        lrs_->endpoint() + " --db '" + db_ + "' --report " + (dir_.path() / "report").string() +
        " > " + (dir_.path() / "x.out").string() + " 2> " + (dir_.path() / "x.err").string();
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        // exec env: the experiment itself gets this process id (what SIGSTOP stops)
        ::execl("/bin/sh", "sh", "-c", ("exec env " + command).c_str(),
                static_cast<char*>(nullptr));
        ::_exit(127);
    }
    const xapi::LrsClient client(lrs_->config());
    // wait for the first trials' statements, then freeze the experiment and stop the LRS
    std::map<std::string, json> before;
    for (int i = 0; i < 600 && before.size() < 12; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        before = stored(client);
    }
    ASSERT_GE(before.size(), 12u) << test::slurp(dir_.path() / "x.err");
    ::kill(child, SIGSTOP);
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    before = stored(client);
    lrs_->stop();
    ::kill(child, SIGCONT);
    // the experiment goes on without it for a while (trials queue), then the LRS is back
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    lrs_->start();
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    const std::string err = test::slurp(dir_.path() / "x.err");
    ASSERT_TRUE(WIFEXITED(status)) << err;
    ASSERT_EQ(WEXITSTATUS(status), 0) << err;
    // statements waiting at the end (the LRS came back after the last trial): sent now
    std::string out;
    runCli("xapi send --db '" + db_ + "' --lrs " + lrs_->endpoint(), &out, dir_.path() / "s.err",
           env());
    const auto after = stored(client);

    std::set<std::string> expected;
    for (const records::TrialRecord& t : trials()) {
        for (const json& s : preview(t.id))
            expected.insert(s.at("id").get<std::string>());
    }
    EXPECT_GE(expected.size(), 12u * 8u);  // 12 trials, 8 or 9 statements each
    std::set<std::string> seen;
    for (const auto& [id, s] : before) {
        EXPECT_TRUE(expected.count(id)) << id;
        seen.insert(id);
    }
    for (const auto& [id, s] : after) {
        EXPECT_TRUE(expected.count(id)) << id;
        EXPECT_FALSE(before.count(id)) << "sent to both lives of the LRS: " << id;
        seen.insert(id);
    }
    EXPECT_EQ(seen, expected) << "before " << before.size() << ", after " << after.size();
    EXPECT_GT(after.size(), 0u);
    EXPECT_NE(out.find("0 waiting"), std::string::npos)
        << out << test::slurp(dir_.path() / "s.err");
}

// A database that existed before learning records: `xapi send` sends what the LRS never had,
// and nothing twice.
TEST_F(Lrs, XapiSendSendsStoredTrialsOnceAndSinceFilters) {
    std::string out;
    ASSERT_EQ(runCli("experiment --trainees 1 --trials 1 --tasks workbench --methods ours,gesture "
                     "--quiet --db '" +
                         db_ + "' --report " + (dir_.path() / "report").string(),
                     &out, dir_.path() / "e.err"),
              0)
        << test::slurp(dir_.path() / "e.err");
    out.clear();
    ASSERT_EQ(runCli("xapi send --since 2999-01-01 --db '" + db_ + "' --lrs " + lrs_->endpoint(),
                     &out, dir_.path() / "s.err", env()),
              0)
        << test::slurp(dir_.path() / "s.err");
    EXPECT_NE(out.find("0 trials queued"), std::string::npos) << out;
    out.clear();
    ASSERT_EQ(runCli("xapi send --since 2000-01-01 --db '" + db_ + "' --lrs " + lrs_->endpoint(),
                     &out, dir_.path() / "s.err", env()),
              0)
        << test::slurp(dir_.path() / "s.err");
    EXPECT_NE(out.find("2 trials queued"), std::string::npos) << out;
    EXPECT_NE(out.find("18 statements sent, 0 refused, 0 waiting"), std::string::npos) << out;
    out.clear();
    ASSERT_EQ(runCli("xapi send --db '" + db_ + "' --lrs " + lrs_->endpoint(), &out,
                     dir_.path() / "s.err", env()),
              0);
    EXPECT_NE(out.find("0 trials queued for " + lrs_->endpoint() + " (2 taken before)"),
              std::string::npos)
        << out;
    EXPECT_EQ(stored(xapi::LrsClient(lrs_->config())).size(), 18u);
    // the queue's status, and no secret in it
    out.clear();
    EXPECT_EQ(runCli("xapi status --db '" + db_ + "' --lrs " + lrs_->endpoint(), &out,
                     dir_.path() / "st.err", env()),
              0);
    EXPECT_NE(out.find("waiting   0 statements"), std::string::npos) << out;
    EXPECT_EQ(out.find(test::LrsServer::kSecret), std::string::npos);
}

}  // namespace
}  // namespace handson
