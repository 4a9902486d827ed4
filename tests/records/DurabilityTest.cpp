// Nothing committed is lost: a writer killed with SIGKILL at random moments, a server that goes
// away in the middle of a run and comes back.

#include <gtest/gtest.h>
#include <handson/records/Records.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>
#include <thread>

#include "../support/RecordsBackends.h"
#include "../support/SampleTrials.h"

extern char** environ;

namespace handson {
namespace {

using test::Backend;
using test::rawQuery;

class Durability : public test::BackendTest {};

std::vector<std::string> lines(const std::filesystem::path& file) {
    std::vector<std::string> out;
    std::ifstream in(file);
    for (std::string l; std::getline(in, l);) {
        if (!l.empty()) out.push_back(l);
    }
    return out;
}

TEST_P(Durability, AWriterKilledAtRandomMomentsLosesNoCommittedTrial) {
    const auto log = dir().path() / "committed.log";
    const std::string outbox = (dir().path() / "writer-outbox.sqlite").string();
    std::mt19937 random(20261216);  // the moments are random, and the same on every run
    std::uniform_int_distribution<int> delayMs(20, 400);
    constexpr int kKills = 24;
    int killedWhileRunning = 0;
    for (int k = 0; k < kKills; ++k) {
        pid_t pid = 0;
        const std::string bin = RECORDS_WRITER;
        std::vector<std::string> args = {bin, url(), outbox, log.string()};
        std::vector<char*> argv;
        for (std::string& a : args)
            argv.push_back(a.data());
        argv.push_back(nullptr);
        const std::size_t before = lines(log).size();
        ASSERT_EQ(::posix_spawn(&pid, bin.c_str(), nullptr, nullptr, argv.data(), environ), 0);
        // the kill lands while trials are being written: after this writer's first commit (a
        // loaded machine starts a writer and reaches the database slower than the fixed delays
        // assumed: 12 commits over 24 kills in one CI run), then at a random moment
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
        while (lines(log).size() <= before && std::chrono::steady_clock::now() < deadline)
            std::this_thread::sleep_for(std::chrono::milliseconds(5));
        std::this_thread::sleep_for(std::chrono::milliseconds(delayMs(random)));
        ASSERT_EQ(::kill(pid, SIGKILL), 0);
        int status = 0;
        ASSERT_EQ(::waitpid(pid, &status, 0), pid);
        if (WIFSIGNALED(status)) {
            ++killedWhileRunning;
        } else {
            ADD_FAILURE() << "the writer stopped by itself (status " << WEXITSTATUS(status) << ")";
        }

        // the database opens, and every trial whose commit returned is there, whole
        auto db = open();
        ASSERT_TRUE(db->connected());
        if (!postgres()) {
            EXPECT_EQ(rawQuery(url(), "PRAGMA integrity_check").at(0).at(0), "ok");
        }
        std::set<std::string> stored;
        for (const auto& row : rawQuery(url(), "SELECT id FROM trials"))
            stored.insert(row[0]);
        for (const std::string& id : lines(log))
            ASSERT_TRUE(stored.count(id))
                << "kill " << k << ": committed trial " << id << " is gone";
        const auto partial =
            rawQuery(url(),
                     "SELECT t.id FROM trials t WHERE (SELECT COUNT(*) FROM trial_steps s WHERE "
                     "s.trial_id = t.id) <> 4 OR (SELECT COUNT(*) FROM trial_events e WHERE "
                     "e.trial_id = t.id) <> 3");
        EXPECT_TRUE(partial.empty()) << "kill " << k << ": a trial without all its steps/events";
    }
    EXPECT_EQ(killedWhileRunning, kKills);
    // the kills landed while trials were being written, not before the first
    EXPECT_GT(lines(log).size(), static_cast<std::size_t>(kKills));
    EXPECT_GT(killedWhileRunning, 0);
    std::printf("[ durability ] %d kills, %zu committed trials, all present\n", kKills,
                lines(log).size());
}

INSTANTIATE_TEST_SUITE_P(Backends, Durability,
                         ::testing::Values(Backend::Sqlite, Backend::Postgres), test::backendName);

// --- a full disk ----------------------------------------------------------------------------

bool ownerOnly(const std::filesystem::path& p) {
    using std::filesystem::perms;
    const perms mode = std::filesystem::status(p).permissions();
    return (mode & (perms::group_all | perms::others_all)) == perms::none;
}

TEST(FullDisk, ATrialThatCannotBeStoredSaysWhetherItWasQueuedOrLostAndWhy) {
    // the writer's files may not grow past 512 KiB (as on a disk that is full): the database
    // fills first, then each run queues one trial in the outbox, until that is full too
    test::TempDir dir;
    const auto db = dir.path() / "records.sqlite";
    const auto outbox = dir.path() / "outbox.sqlite";
    const auto log = dir.path() / "committed.log";
    const auto err = dir.path() / "err.txt";
    std::vector<std::string> messages;
    for (int run = 0; run < 40; ++run) {
        const std::string command = "bash -c \"trap '' XFSZ; ulimit -f 512; exec " +
                                    std::string(RECORDS_WRITER) + " sqlite:" + db.string() + " " +
                                    outbox.string() + " " + log.string() + " 'Full Disk'\" 2>" +
                                    err.string();
        const int status = std::system(command.c_str());
        ASSERT_TRUE(WIFEXITED(status)) << command;
        std::string text;
        for (const std::string& l : lines(err))
            text += l + "\n";
        messages.push_back(text);
        if (text.find("is lost") != std::string::npos) break;
        ASSERT_EQ(WEXITSTATUS(status), 4) << text;
    }
    ASSERT_GE(messages.size(), 2u);
    // queued: where, and why the database would not take it
    EXPECT_NE(messages.front().find("records_writer: queued: queued in the outbox " +
                                    outbox.string() + ", to be sent on the next save or start: "),
              std::string::npos)
        << messages.front();
    EXPECT_NE(messages.front().find("records database sqlite:" + db.string()), std::string::npos)
        << messages.front();
    // lost: said so, with both reasons
    const std::string& last = messages.back();
    EXPECT_NE(last.find("is lost: it could not be stored (records database sqlite:" + db.string()),
              std::string::npos)
        << last;
    EXPECT_NE(last.find(") nor queued in the outbox " + outbox.string() + " ("), std::string::npos)
        << last;
    // nothing whose commit returned is lost, and the queued trials wait in the outbox
    auto records = records::Records::open("sqlite:" + db.string(), [&] {
        records::OpenOptions o;
        o.outboxPath = (dir.path() / "other-outbox.sqlite").string();
        return o;
    }());
    std::set<std::string> stored;
    for (const auto& row : rawQuery("sqlite:" + db.string(), "SELECT id FROM trials"))
        stored.insert(row[0]);
    for (const std::string& id : lines(log))
        EXPECT_TRUE(stored.count(id)) << id;
    // every queued trial is in the outbox, or was sent from it by a later run
    const std::size_t waiting = std::stoul(
        rawQuery("sqlite:" + outbox.string(), "SELECT COUNT(*) FROM outbox").at(0).at(0));
    EXPECT_GE(waiting, 1u);
    EXPECT_EQ(stored.size() + waiting, lines(log).size() + messages.size() - 1);
    // personal data: readable by the owner only
    EXPECT_TRUE(ownerOnly(db));
    EXPECT_TRUE(ownerOnly(outbox));
}

// --- a server that goes away -----------------------------------------------------------------

TEST(ServerOutage, EveryTrialOfARunArrivesExactlyOnceWhenTheServerComesBack) {
    test::TempDir dir;
    test::PostgresServer server;  // its own: this test stops it
    const std::string url = server.createDatabase();
    records::OpenOptions options;
    options.outboxPath = (dir.path() / "outbox.sqlite").string();
    auto db = records::Records::open(url, options);
    const auto trainee = db->ensureTrainee("Ada");
    std::vector<std::string> ids;
    std::map<std::string, int> where;  // 0 stored, 1 queued
    const auto save = [&](int i) {
        const records::SaveResult r = db->saveTrial(test::sampleTrial(trainee.id, i));
        ids.push_back(r.trialId);
        where[r.trialId] = r.where == records::SaveResult::Where::Queued ? 1 : 0;
        if (r.where == records::SaveResult::Where::Queued) {
            EXPECT_NE(r.reason.find("127.0.0.1"), std::string::npos) << r.reason;
            EXPECT_EQ(r.reason.find(test::PostgresServer::kPassword), std::string::npos);
        }
        return r.where;
    };
    for (int i = 0; i < 5; ++i)
        EXPECT_EQ(save(i), records::SaveResult::Where::Stored);

    server.stop();  // in the middle of the run
    for (int i = 5; i < 12; ++i)
        EXPECT_EQ(save(i), records::SaveResult::Where::Queued);
    EXPECT_EQ(db->outboxSize(), 7);
    EXPECT_TRUE(ownerOnly(dir.path() / "outbox.sqlite")) << "personal data: the owner only";
    EXPECT_THROW(db->trials(db->asTrainee(trainee.id)), records::DatabaseError);

    // the outbox survives the program: a new process finds it
    db.reset();
    server.start();
    auto back = records::Records::open(url, options);  // sends the outbox on open
    EXPECT_EQ(back->outboxSize(), 0);
    for (int i = 12; i < 15; ++i)
        EXPECT_EQ(back->saveTrial(test::sampleTrial(trainee.id, i)).where,
                  records::SaveResult::Where::Stored);

    std::map<std::string, int> count;
    for (const auto& row : rawQuery(url, "SELECT id FROM trials"))
        ++count[row[0]];
    EXPECT_EQ(count.size(), 15u);
    for (const std::string& id : ids)
        EXPECT_EQ(count[id], 1) << id << (where[id] ? " (queued)" : " (stored)");
    // each trial whole
    EXPECT_EQ(rawQuery(url, "SELECT COUNT(*) FROM trial_steps").at(0).at(0), "60");
}

TEST(ServerOutage, AnOutboxSentTwiceStoresEachTrialOnce) {
    // the server committed, then the program died before it could clear the entry: the next
    // run sends the same trials again, and they are skipped by id
    test::TempDir dir;
    test::PostgresServer& server = test::PostgresServer::shared();
    const std::string url = server.createDatabase();
    const std::string dead = "postgresql://handson:x@127.0.0.1:1/nothing?connect_timeout=1";
    records::OpenOptions options;
    options.outboxPath = (dir.path() / "outbox.sqlite").string();
    std::string traineeId;
    {
        auto offline = records::Records::open(url, options);
        traineeId = offline->ensureTrainee("Ada").id;
    }
    {
        // the same outbox, a server that is not there: trials queue
        auto offline = records::Records::open(dead, options);
        EXPECT_FALSE(offline->connected());
        for (int i = 0; i < 4; ++i) {
            auto t = test::sampleTrial(traineeId, i);
            EXPECT_EQ(offline->saveTrial(t).where, records::SaveResult::Where::Queued);
        }
        EXPECT_EQ(offline->outboxSize(), 4);
    }
    const auto copy = dir.path() / "outbox-copy.sqlite";
    std::filesystem::copy_file(options.outboxPath, copy);
    {
        auto online = records::Records::open(url, options);
        EXPECT_EQ(online->outboxSize(), 0);
    }
    std::filesystem::remove(options.outboxPath);
    for (const char* suffix : {"-wal", "-shm"})
        std::filesystem::remove(options.outboxPath + suffix);
    std::filesystem::copy_file(copy, options.outboxPath);  // the entries again
    {
        auto online = records::Records::open(url, options);
        EXPECT_EQ(online->outboxSize(), 0);
    }
    EXPECT_EQ(rawQuery(url, "SELECT COUNT(*) FROM trials").at(0).at(0), "4");
    EXPECT_EQ(rawQuery(url, "SELECT COUNT(*) FROM trial_events").at(0).at(0), "12");
}

}  // namespace
}  // namespace handson
