// What a trainer takes out: CSV and JSON that carry every value unchanged (quotes, commas, line
// breaks, SQL metacharacters, Chinese), the summary's statistics, and the pseudonymised form.

#include <gtest/gtest.h>
#include <handson/records/Export.h>
#include <handson/records/Records.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "../support/Files.h"
#include "../support/RecordsBackends.h"
#include "../support/SampleTrials.h"

namespace handson {
namespace {

using test::Backend;
using test::sampleTrial;

class Export : public test::BackendTest {};

using test::slurp;

/// The CSV's rows as maps column -> value.
std::vector<std::map<std::string, std::string>> csvRows(const std::filesystem::path& p) {
    const auto rows = records::parseCsv(slurp(p));
    std::vector<std::map<std::string, std::string>> out;
    if (rows.empty()) return out;
    for (std::size_t r = 1; r < rows.size(); ++r) {
        EXPECT_EQ(rows[r].size(), rows[0].size()) << p << " row " << r;
        std::map<std::string, std::string> m;
        for (std::size_t c = 0; c < rows[0].size() && c < rows[r].size(); ++c)
            m[rows[0][c]] = rows[r][c];
        out.push_back(std::move(m));
    }
    return out;
}

const std::vector<std::string>& trickyNames() {
    // (names with line breaks or tabs are refused: see Records.TraineeNames...; the comments
    // below carry them)
    static const std::vector<std::string> names = {
        "O'Brien, \"Bob\"",
        "line one, \"line\" two",
        "Robert'); DROP TABLE trainees;--",
        "张伟（王）· 测试",
        "semi;colon % _ \\ back\\slash  two spaces",
    };
    return names;
}

TEST_P(Export, TrickyTextIsStoredAndExportedUnchangedAndTheCsvParsesBack) {
    auto db = open();
    db->addTrainer("Ms Li", "trainer password");
    const auto trainer = db->asTrainer("Ms Li", "trainer password");
    std::map<std::string, std::string> commentOf;  // trainee name -> comment
    for (std::size_t i = 0; i < trickyNames().size(); ++i) {
        const std::string& name = trickyNames()[i];
        const auto t = db->ensureTrainee(name);
        EXPECT_EQ(t.name, name);
        auto trial = sampleTrial(t.id, 0);
        const std::string comment =
            " edge space, " + name + ", \"quoted\"\n' OR 1=1; -- 🔧 \r\nline three\t tab ";
        trial.questionnaire->comment = comment;
        trial.events[2].detail = name;
        db->saveTrial(trial);
        commentOf[name] = comment;
    }
    // stored unchanged
    for (const auto& [name, comment] : commentOf) {
        const auto t = db->traineeByName(name);
        ASSERT_TRUE(t) << name;
        const auto trials = db->trials(db->asTrainee(t->id));
        ASSERT_EQ(trials.size(), 1u);
        EXPECT_EQ(trials[0].questionnaire->comment, comment);
        EXPECT_EQ(trials[0].events[2].detail, name);
    }
    EXPECT_EQ(db->trainees().size(), trickyNames().size());  // the DROP TABLE did nothing

    const auto csvDir = dir().path() / "csv";
    const auto result =
        records::exportRecords(*db, trainer, csvDir.string(), records::ExportFormat::Csv, false);
    EXPECT_EQ(result.trials, static_cast<int>(trickyNames().size()));
    const auto rows = csvRows(csvDir / "trials.csv");
    ASSERT_EQ(rows.size(), trickyNames().size());
    for (const auto& row : rows) {
        const std::string& name = row.at("trainee_name");
        ASSERT_TRUE(commentOf.count(name)) << "a name changed on its way out: " << name;
        EXPECT_EQ(row.at("q_comment"), commentOf[name]);
        EXPECT_EQ(row.at("completion_time_s"), "30.333333333333332");  // reads back exactly
        EXPECT_EQ(std::stod(row.at("completion_time_s")), 30.0 + 1.0 / 3.0);
        EXPECT_EQ(row.at("success"), "1");
    }
    std::set<std::string> details;
    for (const auto& row : csvRows(csvDir / "events.csv"))
        details.insert(row.at("detail"));
    for (const std::string& name : trickyNames())
        EXPECT_TRUE(details.count(name)) << name;
    EXPECT_EQ(csvRows(csvDir / "steps.csv").size(), 4 * trickyNames().size());

    const auto jsonDir = dir().path() / "json";
    records::exportRecords(*db, trainer, jsonDir.string(), records::ExportFormat::Json, false);
    const auto trials = nlohmann::json::parse(slurp(jsonDir / "trials.json"));
    ASSERT_EQ(trials.size(), trickyNames().size());
    for (const auto& t : trials) {
        const std::string name = t.at("trainee_name");
        ASSERT_TRUE(commentOf.count(name)) << name;
        EXPECT_EQ(t.at("q_comment"), commentOf[name]);
        EXPECT_EQ(t.at("completion_time_s").get<double>(), 30.0 + 1.0 / 3.0);
    }
    const auto meta = nlohmann::json::parse(slurp(jsonDir / "export.json"));
    EXPECT_EQ(meta.at("trials"), static_cast<int>(trickyNames().size()));
    // the connection's secret never goes into an export
    for (const char* f :
         {"trials.json", "steps.json", "events.json", "summary.json", "export.json"}) {
        EXPECT_EQ(slurp(jsonDir / f).find(test::PostgresServer::kPassword), std::string::npos) << f;
    }
    if (postgres()) {
        EXPECT_NE(meta.at("database").get<std::string>().find(":***@"), std::string::npos);
    }
}

TEST_P(Export, AFasteningStepsTorqueTurnsAndOverTorqueAreExported) {
    auto db = open();
    db->addTrainer("Ms Li", "trainer password");
    const auto trainer = db->asTrainer("Ms Li", "trainer password");
    auto trial = sampleTrial(db->ensureTrainee("Ada").id, 0);
    trial.steps[1].torqueNm = 24.6;
    trial.steps[1].turns = 6.25;
    trial.steps[2].torqueNm = 31.5;
    trial.steps[2].turns = 6.5;
    trial.steps[2].overTorque = true;
    db->saveTrial(trial);
    const auto csvDir = dir().path() / "csv";
    records::exportRecords(*db, trainer, csvDir.string(), records::ExportFormat::Csv, false);
    const auto rows = csvRows(csvDir / "steps.csv");
    ASSERT_EQ(rows.size(), 4u);
    for (const auto& row : rows) {
        const std::string& step = row.at("step");
        if (step == "step-1") {
            EXPECT_EQ(row.at("torque_nm"), "24.6");
            EXPECT_EQ(row.at("turns"), "6.25");
            EXPECT_EQ(row.at("over_torque"), "0");
        } else if (step == "step-2") {
            EXPECT_EQ(row.at("torque_nm"), "31.5");
            EXPECT_EQ(row.at("over_torque"), "1");
        } else {
            EXPECT_EQ(row.at("torque_nm"), "") << step << ": not a fastening step";
            EXPECT_EQ(row.at("over_torque"), "");
        }
    }
}

TEST_P(Export, APseudonymisedExportCarriesNoNamesAndStablePseudonyms) {
    auto db = open();
    db->addTrainer("Ms Li", "trainer password");
    const auto trainer = db->asTrainer("Ms Li", "trainer password");
    const auto ada = db->ensureTrainee("Ada Lovelace"), wei = db->ensureTrainee("张伟");
    for (int i = 0; i < 2; ++i) {
        auto a = sampleTrial(ada.id, 2 * i);
        a.questionnaire->comment = "Ada's private remark";
        db->saveTrial(a);
        db->saveTrial(sampleTrial(wei.id, 2 * i + 1));
    }
    const auto first = dir().path() / "p1", second = dir().path() / "p2";
    records::exportRecords(*db, trainer, first.string(), records::ExportFormat::Csv, true);
    records::exportRecords(*db, trainer, second.string(), records::ExportFormat::Csv, true);
    const std::string salt = db->pseudonymSalt(trainer);
    for (const char* f : {"trials.csv", "steps.csv", "events.csv", "summary.csv", "export.json"}) {
        const std::string text = slurp(first / f);
        for (const std::string& secret :
             {std::string("Ada Lovelace"), std::string("张伟"), std::string("private remark"),
              ada.id, wei.id, salt, std::string("bench-3"), std::string("Ms Li")})
            EXPECT_EQ(text.find(secret), std::string::npos) << f << " holds " << secret;
        if (std::string(f) != "export.json") {
            EXPECT_EQ(text, slurp(second / f)) << f << ": two exports differ";
        }
    }
    const auto rows = csvRows(first / "trials.csv");
    ASSERT_EQ(rows.size(), 4u);
    std::map<std::string, int> perPseudonym;
    for (const auto& row : rows) {
        EXPECT_EQ(row.count("trainee_name"), 0u);
        EXPECT_EQ(row.count("q_comment"), 0u);
        EXPECT_EQ(row.at("trainee_id").rfind("p-", 0), 0u);
        EXPECT_EQ(row.at("trainee_id").size(), 18u);
        ++perPseudonym[row.at("trainee_id")];
    }
    EXPECT_EQ(perPseudonym.size(), 2u);  // two trainees, told apart
    EXPECT_EQ(perPseudonym[records::pseudonym(salt, ada.id)], 2);
    EXPECT_EQ(perPseudonym[records::pseudonym(salt, wei.id)], 2);
}

INSTANTIATE_TEST_SUITE_P(Backends, Export, ::testing::Values(Backend::Sqlite, Backend::Postgres),
                         test::backendName);

// --- what does not depend on the backend ------------------------------------------------

TEST_P(Export, CellsThatASpreadsheetWouldRunAreNeutralisedInCsvAndExactInJson) {
    auto db = open();
    db->addTrainer("Ms Li", "trainer password");
    const auto trainer = db->asTrainer("Ms Li", "trainer password");
    const std::vector<std::string> formulas = {"=HYPERLINK(\"http://evil\",\"x\")", "+1+1", "-2+3",
                                               "@SUM(A1)"};
    for (const std::string& name : formulas) {
        const auto t = db->ensureTrainee(name);
        auto trial = sampleTrial(t.id, 0);
        trial.questionnaire->comment = "\t=cmd|' /C calc'!A0";
        trial.events[2].detail = "\r=1+1";
        db->saveTrial(trial);
    }
    const auto csvDir = dir().path() / "csv";
    records::exportRecords(*db, trainer, csvDir.string(), records::ExportFormat::Csv, false);
    std::set<std::string> names;
    for (const auto& row : csvRows(csvDir / "trials.csv")) {
        names.insert(row.at("trainee_name"));
        EXPECT_EQ(row.at("q_comment"), "'\t=cmd|' /C calc'!A0");
        EXPECT_EQ(row.at("success"), "1");  // numbers are numbers
    }
    for (const std::string& name : formulas)
        EXPECT_TRUE(names.count("'" + name)) << name;
    for (const auto& row : csvRows(csvDir / "events.csv")) {
        if (row.at("detail").find("=1+1") != std::string::npos) {
            EXPECT_EQ(row.at("detail"), "'\r=1+1");
        }
    }
    EXPECT_TRUE(nlohmann::json::parse(slurp(csvDir / "export.json"))
                    .at("csv_formulas_neutralised")
                    .get<bool>());
    // raw on request, and JSON always exact
    const auto rawDir = dir().path() / "raw";
    records::exportRecords(*db, trainer, rawDir.string(), records::ExportFormat::Csv, false,
                           records::CsvCells::Raw);
    names.clear();
    for (const auto& row : csvRows(rawDir / "trials.csv"))
        names.insert(row.at("trainee_name"));
    for (const std::string& name : formulas)
        EXPECT_TRUE(names.count(name)) << name;
    const auto jsonDir = dir().path() / "json";
    records::exportRecords(*db, trainer, jsonDir.string(), records::ExportFormat::Json, false);
    names.clear();
    for (const auto& t : nlohmann::json::parse(slurp(jsonDir / "trials.json")))
        names.insert(t.at("trainee_name").get<std::string>());
    for (const std::string& name : formulas)
        EXPECT_TRUE(names.count(name)) << name;
}

TEST(Csv, NegativeNumbersStayNumbersAndOnlyTextIsNeutralised) {
    records::Table t;
    t.name = "t";
    t.columns = {"text", "number"};
    t.rows.push_back({std::string("-5"), -5.0});
    t.rows.push_back({std::string("safe"), 1LL});
    const auto rows = records::parseCsv(records::toCsv(t));
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[1], (std::vector<std::string>{"'-5", "-5.0"}));
    EXPECT_EQ(rows[2], (std::vector<std::string>{"safe", "1"}));
    EXPECT_EQ(records::parseCsv(records::toCsv(t, records::CsvCells::Raw))[1],
              (std::vector<std::string>{"-5", "-5.0"}));
}

TEST(Summary, MeansStandardDeviationsAndRatesPerTaskAndMethod) {
    std::vector<records::TrialRecord> trials;
    const auto add = [&](const std::string& method, bool success, double time, long drops,
                         double rate, std::optional<int> stability) {
        records::TrialRecord t;
        t.scene = "workbench";
        t.task = "place-all";
        t.method = method;
        t.success = success;
        if (success) t.completionTime = time;
        t.drops = drops;
        t.frameRateHz = rate;
        if (stability) t.questionnaire = records::Questionnaire{5, 5, *stability, 5, "", ""};
        trials.push_back(t);
    };
    add("gesture", true, 20.0, 0, 90.0, std::nullopt);
    add("ours", true, 10.0, 0, 80.0, 8);
    add("ours", true, 12.0, 2, 90.0, 6);
    add("ours", false, 99.0, 4, 100.0, std::nullopt);
    const auto rows = records::summarise(trials);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].method, "ours");  // ours first, then the others in the paper's order
    const auto& ours = rows[0];
    EXPECT_EQ(ours.n, 3);
    EXPECT_EQ(ours.successes, 2);
    EXPECT_DOUBLE_EQ(*ours.success.mean, 2.0 / 3.0);
    EXPECT_EQ(ours.completionTime.n, 2);  // of the successful trials only
    EXPECT_DOUBLE_EQ(*ours.completionTime.mean, 11.0);
    EXPECT_DOUBLE_EQ(*ours.completionTime.sd, std::sqrt(2.0));
    EXPECT_DOUBLE_EQ(*ours.drops.mean, 2.0);
    EXPECT_DOUBLE_EQ(*ours.drops.sd, 2.0);
    EXPECT_DOUBLE_EQ(*ours.frameRate.mean, 90.0);
    EXPECT_EQ(ours.questionnaire[2].n, 2);
    EXPECT_DOUBLE_EQ(*ours.questionnaire[2].mean, 7.0);
    const auto& gesture = rows[1];
    EXPECT_EQ(gesture.n, 1);
    EXPECT_DOUBLE_EQ(*gesture.completionTime.mean, 20.0);
    EXPECT_FALSE(gesture.completionTime.sd);      // one value: no spread
    EXPECT_FALSE(gesture.questionnaire[0].mean);  // nobody answered

    // Table 1: per method over all its tasks (a second task's answer joins ours')
    add("ours", true, 30.0, 0, 90.0, 10);
    trials.back().task = "other";
    const auto table1 = records::questionnairePerMethod(trials);
    ASSERT_EQ(table1.size(), 2u);
    EXPECT_EQ(table1[0].first, "gesture");  // the order the trials first name them
    EXPECT_EQ(table1[0].second[2].n, 0);
    EXPECT_EQ(table1[1].first, "ours");
    EXPECT_EQ(table1[1].second[2].n, 3);
    EXPECT_DOUBLE_EQ(*table1[1].second[2].mean, 8.0);
    EXPECT_DOUBLE_EQ(*table1[1].second[2].sd, 2.0);
    EXPECT_DOUBLE_EQ(*table1[1].second[0].mean, 5.0);
}

// Wilcoxon's signed-rank test against values worked by hand: exact tails from the 2^n sign
// assignments, mean ranks for ties, the normal approximation beyond 20 pairs.
TEST(Statistics, TheSignedRankTestGivesTheTextbookValues) {
    const records::SignedRank all = records::wilcoxonSignedRank({1, 2, 3, 4, 5});
    EXPECT_EQ(all.n, 5);
    EXPECT_DOUBLE_EQ(all.wPlus, 15.0);
    EXPECT_DOUBLE_EQ(all.wMinus, 0.0);
    EXPECT_DOUBLE_EQ(all.p, 2.0 / 32.0);
    EXPECT_DOUBLE_EQ(all.effect, 1.0);
    EXPECT_DOUBLE_EQ(all.medianDifference, 3.0);

    const records::SignedRank one = records::wilcoxonSignedRank({1, -2, 3, 4, 5, 6, 0});
    EXPECT_EQ(one.n, 6);  // the zero is dropped
    EXPECT_DOUBLE_EQ(one.wMinus, 2.0);
    EXPECT_DOUBLE_EQ(one.p, 6.0 / 64.0);  // W+ or W- <= 2: {}, {1}, {2}, on either side

    const records::SignedRank ties = records::wilcoxonSignedRank({1, 1, -1, 2});
    EXPECT_DOUBLE_EQ(ties.wPlus, 8.0);  // the three 1s share rank 2
    EXPECT_DOUBLE_EQ(ties.wMinus, 2.0);
    EXPECT_DOUBLE_EQ(ties.p, 0.5);

    std::vector<double> many;
    for (int i = 1; i <= 25; ++i)
        many.push_back(i * 0.1);
    const records::SignedRank big = records::wilcoxonSignedRank(many);
    EXPECT_NEAR(big.z, 4.358919705, 1e-8);  // (325 - 162.5 - 0.5) / sqrt(1381.25)
    EXPECT_NEAR(big.p, 1.30706e-05, 1e-9);
    EXPECT_NEAR(big.effect, 4.358919705 / 5.0, 1e-8);

    const records::SignedRank none = records::wilcoxonSignedRank({0, 0});
    EXPECT_EQ(none.n, 0);
    EXPECT_DOUBLE_EQ(none.p, 1.0);
}

TEST(Statistics, WilsonsIntervalForSuccessRates) {
    const auto eight = records::wilsonInterval(8, 10);
    EXPECT_NEAR(eight[0], 0.4902, 1e-4);
    EXPECT_NEAR(eight[1], 0.9433, 1e-4);
    const auto none = records::wilsonInterval(0, 10);
    EXPECT_DOUBLE_EQ(none[0], 0.0);
    EXPECT_NEAR(none[1], 0.2775, 1e-4);
    const auto all = records::wilsonInterval(10, 10);
    EXPECT_NEAR(all[0], 0.7225, 1e-4);
    EXPECT_DOUBLE_EQ(all[1], 1.0);
    EXPECT_EQ(records::wilsonInterval(0, 0), (std::array<double, 2>{0.0, 0.0}));
}

// Trials are paired by trainee and trial number, successful ones only; the trainee's events
// give the regrasps per trial.
TEST(Statistics, MethodsArePairedByTraineeAndTrialAndTheTraineesEventsCounted) {
    std::vector<records::TrialRecord> trials;
    const auto add = [&](const std::string& who, int number, const std::string& method,
                         std::optional<double> time, int regrasps) {
        records::TrialRecord t;
        t.scene = "workbench";
        t.task = "place-all";
        t.traineeId = who;
        t.trialNumber = number;
        t.method = method;
        t.success = time.has_value();
        t.completionTime = time;
        t.input.format = "closed-loop-trainee";
        for (int i = 0; i < regrasps; ++i)
            t.events.push_back(
                records::EventRecord{i, 1.0 + i, "trainee_regrasp", "", "cube", "2.500 s lost"});
        if (method == "gesture")  // a carry aimed anew: counted, and no time lost
            t.events.push_back(
                records::EventRecord{regrasps, 9.0, "trainee_reaim", "", "cube", "0.000 s lost"});
        trials.push_back(t);
    };
    add("a", 1, "ours", 10.0, 0);
    add("a", 1, "gesture", 13.0, 1);
    add("b", 1, "ours", 11.0, 0);
    add("b", 1, "gesture", 12.0, 2);
    add("c", 1, "ours", 12.0, 0);
    add("c", 1, "gesture", std::nullopt, 3);  // failed: not paired
    add("c", 2, "gesture", 30.0, 0);          // no ours trial 2: not paired
    const auto pairs = records::pairedComparisons(trials);
    ASSERT_EQ(pairs.size(), 1u);
    EXPECT_EQ(pairs[0].a, "ours");
    EXPECT_EQ(pairs[0].b, "gesture");
    EXPECT_EQ(pairs[0].pairs, 2);
    EXPECT_DOUBLE_EQ(pairs[0].test.medianDifference, 2.0);  // (3 + 1) / 2
    EXPECT_DOUBLE_EQ(pairs[0].test.wPlus, 3.0);
    const auto rows = records::summarise(trials);
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[1].method, "gesture");
    EXPECT_EQ(rows[1].regrasps.n, 4);
    EXPECT_DOUBLE_EQ(*rows[1].regrasps.mean, 6.0 / 4.0);
    EXPECT_DOUBLE_EQ(*rows[1].lostS.mean, 2.5 * 6.0 / 4.0);
    EXPECT_DOUBLE_EQ(*rows[0].regrasps.mean, 0.0);  // closed loop, nothing to do again
    EXPECT_DOUBLE_EQ(*rows[1].reaims.mean, 1.0);
    EXPECT_DOUBLE_EQ(*rows[0].reaims.mean, 0.0);
}

TEST(Csv, ParsesRfc4180AndNamesTheLineOfAMistake) {
    const auto rows = records::parseCsv("a,b,c\r\n1,\"x, \"\"y\"\"\nz\",\r\n,,\n");
    ASSERT_EQ(rows.size(), 3u);
    EXPECT_EQ(rows[1], (std::vector<std::string>{"1", "x, \"y\"\nz", ""}));
    EXPECT_EQ(rows[2], (std::vector<std::string>{"", "", ""}));
    try {
        records::parseCsv("a,b\n1,2\n3,\"open\n");
        FAIL() << "an unterminated quote was accepted";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("line 3"), std::string::npos) << e.what();
    }
    EXPECT_THROW(records::parseCsv("a,\"b\"c\n"), std::runtime_error);
    records::Table t;
    t.columns = {"text", "number"};
    t.rows = {{std::string("a,\"b\"\r\nc"), 0.1}, {std::monostate{}, 1e-300}};
    const auto back = records::parseCsv(records::toCsv(t));
    ASSERT_EQ(back.size(), 3u);
    EXPECT_EQ(back[1][0], "a,\"b\"\r\nc");
    EXPECT_EQ(std::stod(back[1][1]), 0.1);
    EXPECT_EQ(back[2][0], "");
    EXPECT_EQ(std::stod(back[2][1]), 1e-300);
}

}  // namespace
}  // namespace handson
