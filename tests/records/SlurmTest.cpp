// The experiment's shards as a Slurm job array on a real single-node Slurm that the test starts
// (issue 37), with the recipe of docs/records.md (scripts/slurm/shards.sbatch, then
// scripts/slurm/report.sbatch after it): merged, the records and the summary equal those of
// one local run of the same plan.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <filesystem>
#include <string>

#include "../support/Files.h"
#include "../support/RecordsBackends.h"
#include "../support/RunCli.h"
#include "../support/SlurmCluster.h"
#include "../support/TempDir.h"

namespace handson {
namespace {

using test::rawQuery;
using test::runCli;
using test::slurp;

std::string trim(std::string s) {
    while (!s.empty() && (s.back() == '\n' || s.back() == ' '))
        s.pop_back();
    return s;
}

TEST(ExperimentSlurm, AJobArrayOfShardsMergedStoresAndReportsWhatOneRunDoes) {
    test::TempDir dir;
    test::SlurmCluster slurm(dir.path() / "slurm");
    const std::string plan =
        "--trainees 2 --tasks workbench,fasteners --methods ours,controller --seed 5";
    const std::filesystem::path study = dir.path() / "study";
    const std::string scripts = std::string(HANDSON_SOURCE_DIR) + "/scripts/slurm/";
    const std::string env = "HANDSON_CLI='" + std::string(HANDSON_CLI) + "' ";

    // the shards: a job array of three, one core each
    std::string out;
    ASSERT_EQ(slurm.run(env + "sbatch --parsable --array=1-3 --cpus-per-task=1 --chdir '" +
                            dir.path().string() + "' " + scripts + "shards.sbatch 3 '" +
                            study.string() + "' " + plan,
                        &out),
              0)
        << out;
    const std::string array = trim(out);
    ASSERT_FALSE(array.empty());
    // the merge and the report once every shard is done; --wait: until it ends
    // (a job that cannot start is held and --wait would wait for ever: 10 minutes at most)
    ASSERT_EQ(
        slurm.run(env + "timeout 600 sbatch --parsable --wait --dependency=afterok:" + array +
                      " --chdir '" + dir.path().string() + "' " + scripts + "report.sbatch '" +
                      study.string() + "' '" + (dir.path() / "r-slurm").string() + "' " + plan,
                  &out),
        0)
        << out << "\n"
        << slurp(dir.path() / ("slurm-" + trim(out) + ".out")) << "\nslurmd's log:\n"
        << slurp(slurm.dir() / "log" / "slurmd.log");
    // every shard ran as a task of the array and wrote its own file
    for (int k = 1; k <= 3; ++k) {
        const auto file = study / ("shard-" + std::to_string(k) + ".db");
        EXPECT_TRUE(std::filesystem::exists(file)) << file;
        EXPECT_TRUE(std::filesystem::exists(dir.path() /
                                            ("slurm-" + array + "_" + std::to_string(k) + ".out")));
    }
    ASSERT_EQ(slurm.run("squeue -h -j " + array, &out), 0);
    EXPECT_TRUE(trim(out).empty()) << out;  // nothing of the array is left queued

    // the same plan run once, here
    const std::string one = "sqlite:" + (dir.path() / "one.sqlite").string();
    ASSERT_EQ(runCli("experiment " + plan + " --quiet --jobs 2 --db '" + one + "' --report " +
                         (dir.path() / "r-one").string(),
                     &out, dir.path() / "err.txt"),
              0)
        << slurp(dir.path() / "err.txt");

    const std::string merged = "sqlite:" + (study / "study.db").string();
    const std::string trials = test::kComparableTrials;
    const std::string events = test::kComparableEvents;
    const auto local = rawQuery(one, trials);
    ASSERT_EQ(local.size(), 8u);
    EXPECT_EQ(rawQuery(merged, trials), local);
    EXPECT_EQ(rawQuery(merged, events), rawQuery(one, events));

    const auto r1 = nlohmann::json::parse(slurp(dir.path() / "r-one" / "summary.json"));
    const auto r2 = nlohmann::json::parse(slurp(dir.path() / "r-slurm" / "summary.json"));
    EXPECT_EQ(r2.at("trials"), 8);
    EXPECT_EQ(r2.at("plan"), r1.at("plan"));
    EXPECT_EQ(r2.at("summary"), r1.at("summary"));
    EXPECT_EQ(slurp(dir.path() / "r-slurm" / "summary.csv"),
              slurp(dir.path() / "r-one" / "summary.csv"));
}

}  // namespace
}  // namespace handson
