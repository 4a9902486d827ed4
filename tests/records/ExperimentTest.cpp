// The comparison experiment as a trainer runs it: handson-cli experiment, a real process, into a
// real database; the report's numbers against those computed from the database directly, its
// charts, and a stored trial replayed from its stored input to the same result.

#include <gtest/gtest.h>
#include <handson/records/Export.h>
#include <handson/records/Records.h>
#include <handson/records/TrialData.h>
#include <handson/report/Report.h>
#include <handson/scenes/Resources.h>
#include <handson/scenes/TaskScript.h>
#include <handson/trial/Trainee.h>
#include <handson/trial/TrialRun.h>

#include <QColor>
#include <QImage>
#include <QUrl>

#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <regex>
#include <set>
#include <sstream>

#include <handson/devices/Recording.h>

#include "../support/FasteningScene.h"
#include "../support/Files.h"
#include "../support/Recordings.h"
#include "../support/RecordsBackends.h"
#include "../support/RunCli.h"

namespace handson {
namespace {

using test::Backend;
using test::rawQuery;

class Experiment : public test::BackendTest {};

using test::slurp;

using test::runCli;

struct Column {
    double mean = 0.0, sd = 0.0;
    std::size_t n = 0;
};
Column columnOf(const std::vector<std::vector<std::string>>& rows, std::size_t c) {
    std::vector<double> v;
    for (const auto& r : rows) {
        if (!r[c].empty()) v.push_back(std::stod(r[c]));
    }
    Column out;
    out.n = v.size();
    if (v.empty()) return out;
    out.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
    double ss = 0.0;
    for (double x : v)
        ss += (x - out.mean) * (x - out.mean);
    if (v.size() > 1) out.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
    return out;
}

void expectNear(const nlohmann::json& stat, const Column& db, const std::string& what) {
    EXPECT_EQ(stat.at("n").get<std::size_t>(), db.n) << what;
    if (db.n == 0) {
        EXPECT_TRUE(stat.at("mean").is_null()) << what;
        return;
    }
    EXPECT_NEAR(stat.at("mean").get<double>(), db.mean, 1e-9 * (1.0 + std::abs(db.mean))) << what;
    if (db.n > 1) {
        EXPECT_NEAR(stat.at("sd").get<double>(), db.sd, 1e-9 * (1.0 + db.sd)) << what;
    }
}

// A trial that runs a bolt in: its step record keeps the torque and turns, and the report has a
// fastening table and the numbers in summary.json
TEST(FasteningRecords, ARunInTrialsStepKeepsItsTorqueAndTheReportShowsIt) {
    const SceneDescription scene = parseScene(test::kTappedBlockScene, "tapped-block.json");
    const CompiledScript c = compileTaskScript(
        parseTaskScript(test::runInScript(14), "run-in.json"), scene, InteractionMethod::Ours);
    TrialInput input;
    input.frames = scriptMotionFrames(c);
    const TrialReport report = runTrial(scene, "run-in", input, InteractionMethod::Ours);
    ASSERT_TRUE(report.success);
    records::TrialRecord t = records::recordFromReport(report, "trainee-1", "session-1", {});
    ASSERT_EQ(t.steps.size(), 1u);
    ASSERT_TRUE(t.steps[0].torqueNm.has_value());
    EXPECT_DOUBLE_EQ(*t.steps[0].torqueNm, report.steps[0].torque);
    EXPECT_GE(*t.steps[0].turns, 4.0 - 1e-9);
    EXPECT_FALSE(t.steps[0].overTorque);
    bool seated = false;
    for (const auto& e : t.events)
        seated = seated || e.kind == "seated";
    EXPECT_TRUE(seated) << "the fastening events are in the record";
    records::TrialRecord over = t;
    over.steps[0].torqueNm = 3.0;
    over.steps[0].overTorque = true;
    test::TempDir dir;
    report::ReportInfo info;
    info.generatedAt = "2026-12-24T12:00:00Z";
    report::writeReport(dir.path().string(), {t, over}, info);
    const auto summary = nlohmann::json::parse(slurp(dir.path() / "summary.json"));
    ASSERT_EQ(summary.at("fastening").size(), 1u);
    const auto& f = summary.at("fastening")[0];
    EXPECT_EQ(f.at("step"), "in");
    EXPECT_EQ(f.at("trials"), 2);
    EXPECT_EQ(f.at("over_torque"), 1);
    EXPECT_NEAR(f.at("achieved_torque_nm").at("mean").get<double>(),
                (*t.steps[0].torqueNm + 3.0) / 2.0, 1e-9);
    EXPECT_NE(slurp(dir.path() / "index.html").find("<h2>Fastening</h2>"), std::string::npos);
}

TEST_P(Experiment, TheReportSaysWhatTheDatabaseHolds) {
    const auto report = dir().path() / "report";
    std::string out;
    const int status = runCli(
        "experiment --trainees 2 --trials 1 --tasks workbench --methods "
        "ours,physics,gesture,controller --seed 7 --quiet --db '" +
            url() + "' --report " + report.string(),
        &out, dir().path() / "err.txt");
    ASSERT_EQ(status, 0) << out << slurp(dir().path() / "err.txt");
    EXPECT_EQ(slurp(dir().path() / "err.txt").find(test::PostgresServer::kPassword),
              std::string::npos);
    EXPECT_EQ(out.find(test::PostgresServer::kPassword), std::string::npos);

    // 2 trainees x 1 trial x 1 task x 4 methods
    EXPECT_EQ(rawQuery(url(), "SELECT COUNT(*) FROM trials").at(0).at(0), "8");
    EXPECT_EQ(rawQuery(url(), "SELECT COUNT(DISTINCT trainee_id) FROM trials").at(0).at(0), "2");

    const auto summary = nlohmann::json::parse(slurp(report / "summary.json"));
    EXPECT_EQ(summary.at("seed"), 7);
    EXPECT_EQ(summary.at("trials"), 8);
    EXPECT_NE(summary.at("command").get<std::string>().find("--seed 7"), std::string::npos);
    ASSERT_EQ(summary.at("summary").size(), 4u);
    const std::string html = slurp(report / "index.html");
    for (const auto& row : summary.at("summary")) {
        const std::string method = row.at("method");
        const std::string where = " WHERE method = '" + method + "'";
        const auto all = rawQuery(url(),
                                  "SELECT success, frame_rate_hz, drops, flings, "
                                  "max_slip_mm, max_penetration_mm, wrong_order FROM "
                                  "trials" +
                                      where);
        const auto done =
            rawQuery(url(), "SELECT completion_time_s FROM trials" + where + " AND success = 1");
        ASSERT_EQ(row.at("n").get<std::size_t>(), all.size()) << method;
        EXPECT_EQ(row.at("successes").get<std::size_t>(), done.size()) << method;
        expectNear(row.at("success_rate"), columnOf(all, 0), method + " success rate");
        expectNear(row.at("frame_rate_hz"), columnOf(all, 1), method + " frame rate");
        expectNear(row.at("drops_per_trial"), columnOf(all, 2), method + " drops");
        expectNear(row.at("flings_per_trial"), columnOf(all, 3), method + " flings");
        expectNear(row.at("max_slip_mm"), columnOf(all, 4), method + " slip");
        expectNear(row.at("max_penetration_mm"), columnOf(all, 5), method + " penetration");
        expectNear(row.at("wrong_order_per_trial"), columnOf(all, 6), method + " wrong order");
        const Column time = columnOf(done, 0);
        expectNear(row.at("completion_time_s"), time, method + " completion time");
        // the page shows the same numbers
        if (time.n > 0) {
            char shown[32];
            std::snprintf(shown, sizeof shown, "%.2f", time.mean);
            EXPECT_NE(html.find(shown), std::string::npos) << method << " " << shown;
        }
        // synthetic trainees answer no questionnaire
        EXPECT_EQ(row.at("questionnaire").at("stability").at("n"), 0);
    }
    EXPECT_NE(html.find("seed 7"), std::string::npos);
    EXPECT_NE(html.find("come only from real trainees"), std::string::npos);
    EXPECT_EQ(html.find(test::PostgresServer::kPassword), std::string::npos);

    // the secret, raw or as the URL encodes it, is in no file and no stream
    const std::string encoded =
        QUrl::toPercentEncoding(test::PostgresServer::kPassword).toStdString();
    std::vector<std::pair<std::string, std::string>> outputs = {
        {"stdout", out}, {"stderr", slurp(dir().path() / "err.txt")}};
    for (const auto& e : std::filesystem::recursive_directory_iterator(report)) {
        if (e.is_regular_file()) outputs.emplace_back(e.path().string(), slurp(e.path()));
    }
    EXPECT_GT(outputs.size(), 8u);
    for (const auto& [what, text] : outputs) {
        EXPECT_EQ(text.find(test::PostgresServer::kPassword), std::string::npos) << what;
        EXPECT_EQ(text.find(encoded), std::string::npos) << what;
    }
    if (postgres()) {
        EXPECT_NE(summary.at("command").get<std::string>().find(":***@"), std::string::npos)
            << summary.at("command");
    }
    // every trial of the report names its trainee
    const auto trialRows = records::parseCsv(slurp(report / "trials.csv"));
    ASSERT_EQ(trialRows.size(), 9u);
    const auto nameColumn = static_cast<std::size_t>(
        std::find(trialRows[0].begin(), trialRows[0].end(), "trainee_name") - trialRows[0].begin());
    ASSERT_LT(nameColumn, trialRows[0].size());
    for (std::size_t i = 1; i < trialRows.size(); ++i)
        EXPECT_FALSE(trialRows[i][nameColumn].empty()) << "row " << i;

    // the charts: real images with the methods' colours in them
    for (const char* chart :
         {"completion_time", "success_rate", "frame_rate", "drops", "slip", "penetration"}) {
        const auto png = report / "charts" / (std::string(chart) + ".png");
        ASSERT_TRUE(std::filesystem::exists(png)) << png;
        EXPECT_NE(html.find(std::string("charts/") + chart + ".png"), std::string::npos);
        QImage image(QString::fromStdString(png.string()));
        ASSERT_FALSE(image.isNull()) << png;
        EXPECT_EQ(image.width(), 1100);
        EXPECT_EQ(image.height(), 620);
        std::set<QRgb> colours;
        for (int y = 0; y < image.height(); y += 3) {
            for (int x = 0; x < image.width(); x += 3)
                colours.insert(image.pixel(x, y));
        }
        EXPECT_GT(colours.size(), 8u) << png << " looks blank";
    }
    QImage success(QString::fromStdString((report / "charts" / "success_rate.png").string()));
    bool oursBlue = false;
    for (int y = 0; y < success.height() && !oursBlue; ++y) {
        for (int x = 0; x < success.width() && !oursBlue; ++x) {
            const QColor c = success.pixelColor(x, y);
            oursBlue = std::abs(c.red() - 0) < 8 && std::abs(c.green() - 114) < 8 &&
                       std::abs(c.blue() - 178) < 8;
        }
    }
    EXPECT_TRUE(oursBlue) << "no bar in ours' colour in the success-rate chart";

    // Fig. 5 (SVG): a bar for each method in each of its three panels, its numbers those of
    // summary.json (so of the database), its height in proportion to them on its panel's axis
    const std::string svg = slurp(report / "charts" / "fig5.svg");
    EXPECT_NE(html.find("charts/fig5.svg"), std::string::npos);
    const std::regex panel(R"re(data-metric="(\w+)" data-axis-top="([0-9.]+)")re");
    std::map<std::string, double> axisTop;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), panel);
         it != std::sregex_iterator(); ++it)
        axisTop[(*it)[1]] = std::stod((*it)[2]);
    ASSERT_EQ(axisTop.size(), 3u) << svg.substr(0, 400);
    const std::regex bar(
        R"re(<rect class="bar" data-task="([^"]*)" data-method="(\w+)" data-metric="(\w+)" data-value="([-0-9.]+)" data-low="([-0-9.]+)" data-high="([-0-9.]+)" x="[-0-9.]+" y="[-0-9.]+" width="[-0-9.]+" height="([-0-9.]+)")re");
    std::set<std::string> drawn;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), bar); it != std::sregex_iterator();
         ++it) {
        const std::smatch& m = *it;
        const std::string method = m[2], metric = m[3];
        const double value = std::stod(m[4]), low = std::stod(m[5]), high = std::stod(m[6]);
        const double height = std::stod(m[7]);
        drawn.insert(method + "/" + metric);
        EXPECT_EQ(m[1], "workbench / place-all");
        const auto row = std::find_if(summary.at("summary").begin(), summary.at("summary").end(),
                                      [&](const auto& r) { return r.at("method") == method; });
        ASSERT_NE(row, summary.at("summary").end()) << method;
        if (metric == "success_rate") {
            EXPECT_NEAR(value, 100.0 * row->at("success_rate").at("mean").get<double>(), 1e-5);
            EXPECT_NEAR(low, 100.0 * row->at("success_rate_95ci")[0].get<double>(), 1e-5);
            EXPECT_NEAR(high, 100.0 * row->at("success_rate_95ci")[1].get<double>(), 1e-5);
        } else {
            const auto& stat =
                row->at(metric == "frame_rate" ? "frame_rate_hz" : "completion_time_s");
            EXPECT_NEAR(value, stat.at("mean").get<double>(), 1e-5) << method << " " << metric;
            const double sd = stat.at("sd").is_null() ? 0.0 : stat.at("sd").get<double>();
            EXPECT_NEAR(high - value, sd, 1e-5) << method << " " << metric;
            EXPECT_NEAR(value - low, sd, 1e-5) << method << " " << metric;
        }
        // the plot area is 210 px, 16 of them over the axis top
        EXPECT_NEAR(height, 194.0 * value / axisTop[metric], 0.01) << method << " " << metric;
    }
    for (const auto& row : summary.at("summary")) {
        const std::string method = row.at("method");
        EXPECT_TRUE(drawn.count(method + "/frame_rate")) << method;
        EXPECT_TRUE(drawn.count(method + "/success_rate")) << method;
        // a method with no successful trial has no completion-time bar, but says n/a
        EXPECT_EQ(drawn.count(method + "/completion_time") == 1,
                  !row.at("completion_time_s").at("mean").is_null())
            << method;
    }
    // Table 1: per method, over real trainees' answers only (none here)
    ASSERT_EQ(summary.at("questionnaire_per_method").size(), 4u);
    for (const auto& t : summary.at("questionnaire_per_method"))
        EXPECT_EQ(t.at("answers"), 0) << t.at("method");
    EXPECT_NE(html.find("Table 1"), std::string::npos);

    // a stored trial replays from its stored input to the same result, bit for bit
    auto db = open();
    const auto traineeId = rawQuery(url(),
                                    "SELECT trainee_id FROM trials WHERE method = 'ours' "
                                    "ORDER BY started_at LIMIT 1")
                               .at(0)
                               .at(0);
    const auto trials = db->trials(db->asTrainee(traineeId), {}, true);
    ASSERT_EQ(trials.size(), 4u);
    for (const records::TrialRecord& stored : trials) {
        const SceneDescription scene = findScene(stored.scene);
        const InteractionMethod method = methodFromName(stored.method);
        const TrialInput input = records::restoreInput(stored.input, scene, method);
        const TrialReport again = runTrial(scene, stored.task, input, method);
        EXPECT_EQ(again.success, stored.success) << stored.method;
        if (stored.completionTime) {
            EXPECT_EQ(again.completionTime, *stored.completionTime);
        }
        EXPECT_EQ(again.frames, stored.frames);
        EXPECT_EQ(again.drops, stored.drops);
        EXPECT_EQ(again.flings, stored.flings);
        EXPECT_EQ(again.stepsCompleted, stored.stepsCompleted);
        EXPECT_EQ(again.maxPenetrationMm, stored.maxPenetrationMm);
        EXPECT_EQ(again.maxSlipMm, stored.maxSlipMm);
        // the stored events are the task's and the closed-loop trainee's (trainee_*)
        std::size_t taskEvents = 0, traineeEvents = 0;
        for (const records::EventRecord& e : stored.events)
            (e.kind.rfind("trainee_", 0) == 0 ? traineeEvents : taskEvents) += 1;
        EXPECT_EQ(again.events.size(), taskEvents);
        EXPECT_EQ(stored.input.format, "closed-loop-trainee");
        // physics never holds a part: its trainee tries every move again, and gives each up
        if (stored.method == "physics") {
            EXPECT_GT(traineeEvents, 0u);
        }
    }
}

// --ablations and --protocol: an ablation is a method of its own in the records
// ("ours+no-bind"), and its stored trial replays with the ablation's settings; the paper's
// protocol names its plan, and what the command line gives besides it wins.
TEST(ExperimentAblations, AnAblationIsStoredAsItsOwnMethodAndReplaysWithItsSettings) {
    test::TempDir dir;
    const std::string url = "sqlite:" + (dir.path() / "a.sqlite").string();
    std::string out;
    ASSERT_EQ(runCli("experiment --protocol paper --trainees 1 --trials 1 --tasks workbench "
                     "--methods ours --ablations eq2-undamped --seed 3 --quiet --jobs 2 --db '" +
                         url + "' --report " + (dir.path() / "r").string(),
                     &out, dir.path() / "err.txt"),
              0)
        << out << slurp(dir.path() / "err.txt");
    const auto methods = rawQuery(url, "SELECT method, success FROM trials ORDER BY method");
    ASSERT_EQ(methods.size(), 2u);
    EXPECT_EQ(methods[0][0], "ours");
    EXPECT_EQ(methods[1][0], "ours+eq2-undamped");
    EXPECT_NE(methods[0][1], methods[1][1]);  // the damped form succeeds, the printed one not
    EXPECT_NE(out.find("ours+eq2-undamped"), std::string::npos);
    auto db = records::Records::open(url);
    const auto trainee = rawQuery(url, "SELECT trainee_id FROM trials LIMIT 1").at(0).at(0);
    for (const records::TrialRecord& stored : db->trials(db->asTrainee(trainee), {}, true)) {
        const MethodVariant v = methodVariantFromName(stored.method);
        const TrialInput input =
            records::restoreInput(stored.input, findScene(stored.scene), v.method);
        const TrialReport again =
            runTrial(findScene(stored.scene), stored.task, input, v.method, {}, v.settings());
        EXPECT_EQ(again.success, stored.success) << stored.method;
        EXPECT_EQ(again.frames, stored.frames) << stored.method;
        EXPECT_EQ(again.maxPenetrationMm, stored.maxPenetrationMm) << stored.method;
    }
    EXPECT_EQ(runCli("experiment --ablations no-such --report " + (dir.path() / "r2").string(),
                     &out, dir.path() / "err.txt"),
              2);
    EXPECT_NE(slurp(dir.path() / "err.txt").find("no ablation 'no-such'"), std::string::npos);
    EXPECT_EQ(runCli("experiment --protocol short --report " + (dir.path() / "r3").string(), &out,
                     dir.path() / "err.txt"),
              2);
}

// --jobs: trials simulated on two threads give the records one thread gives, trial for trial
// (every measure, the stored input, the events), saved in the plan's order; only the clock
// times differ (and the export lists trials by when they began).
TEST(ExperimentJobs, TwoThreadsStoreWhatOneStores) {
    test::TempDir dir;
    std::map<int, std::vector<std::vector<std::string>>> trials, events;
    for (int jobs : {1, 2}) {
        const std::string url =
            "sqlite:" + (dir.path() / ("j" + std::to_string(jobs) + ".sqlite")).string();
        std::string out;
        const int status = runCli(
            "experiment --trainees 2 --tasks workbench,fasteners --methods "
            "ours,controller --seed 5 --quiet --jobs " +
                std::to_string(jobs) + " --db '" + url + "' --report " +
                (dir.path() / ("r" + std::to_string(jobs))).string(),
            &out, dir.path() / "err.txt");
        ASSERT_EQ(status, 0) << out << slurp(dir.path() / "err.txt");
        // in the order they were saved (rowid), not by their ids
        trials[jobs] = rawQuery(
            url,
            "SELECT t.name, r.scene, r.task, r.method, r.trial_number, r.completion_time_s, "
            "r.success, r.steps_completed, r.frame_rate_hz, r.frames, r.drops, r.flings, "
            "r.wrong_order, r.max_penetration_mm, r.max_slip_mm, r.input_format, "
            "r.input_description, r.input_data FROM trials r JOIN trainees t ON t.id = "
            "r.trainee_id ORDER BY r.rowid");
        events[jobs] = rawQuery(url,
                                "SELECT r.rowid, e.seq, e.time_s, e.kind, e.step, e.part, "
                                "e.detail FROM trial_events e JOIN trials r ON r.id = "
                                "e.trial_id ORDER BY r.rowid, e.seq");
    }
    ASSERT_EQ(trials[1].size(), 8u);  // 2 trainees x 2 tasks x 2 methods
    EXPECT_EQ(trials[1], trials[2]);
    EXPECT_GT(events[1].size(), 40u);
    EXPECT_EQ(events[1], events[2]);
    // and a count it cannot use is refused
    std::string out;
    EXPECT_EQ(runCli("experiment --jobs 0 --report " + (dir.path() / "r0").string(), &out,
                     dir.path() / "err.txt"),
              2);
    EXPECT_NE(slurp(dir.path() / "err.txt").find("--jobs needs 1 to 256"), std::string::npos);
}

// --shard K/N and merge: a plan run as three shards into three databases, one after another,
// merged into one, gives the records and the report one run gives; merging again copies
// nothing; the experiment over the merged records runs nothing and only writes the report.
TEST(ExperimentShards, ThreeShardsMergedStoreAndReportWhatOneRunDoes) {
    test::TempDir dir;
    const std::string plan =
        "experiment --trainees 2 --tasks workbench,fasteners --methods ours,controller --seed 5 "
        "--quiet --jobs 2 ";
    const auto db = [&](const std::string& name) {
        return "sqlite:" + (dir.path() / (name + ".sqlite")).string();
    };
    const auto cli = [&](const std::string& args, std::string* out) {
        out->clear();
        return runCli(args, out, dir.path() / "err.txt");
    };
    std::string out;
    ASSERT_EQ(cli(plan + "--db '" + db("one") + "' --report " + (dir.path() / "r1").string(), &out),
              0)
        << out << slurp(dir.path() / "err.txt");
    for (int k = 1; k <= 3; ++k) {
        ASSERT_EQ(cli(plan + "--shard " + std::to_string(k) + "/3 --db '" +
                          db("s" + std::to_string(k)) + "'",
                      &out),
                  0)
            << out << slurp(dir.path() / "err.txt");
    }
    // 8 trials in turn over 3 shards: 3, 3 and 2
    EXPECT_EQ(rawQuery(db("s1"), "SELECT COUNT(*) FROM trials").at(0).at(0), "3");
    EXPECT_EQ(rawQuery(db("s3"), "SELECT COUNT(*) FROM trials").at(0).at(0), "2");
    const std::string shards = db("s1") + " " + db("s2") + " " + db("s3");
    ASSERT_EQ(cli("merge --into '" + db("merged") + "' " + shards, &out), 0)
        << slurp(dir.path() / "err.txt");
    EXPECT_NE(out.find("3 trials copied, 0 already there"), std::string::npos) << out;
    ASSERT_EQ(cli("merge --into '" + db("merged") + "' " + shards, &out), 0);
    EXPECT_NE(out.find("0 trials copied, 3 already there"), std::string::npos) << out;

    const std::string trials = test::kComparableTrials;
    const std::string events = test::kComparableEvents;
    const auto one = rawQuery(db("one"), trials);
    ASSERT_EQ(one.size(), 8u);
    EXPECT_EQ(rawQuery(db("merged"), trials), one);
    EXPECT_GT(rawQuery(db("one"), events).size(), 40u);
    EXPECT_EQ(rawQuery(db("merged"), events), rawQuery(db("one"), events));

    // the report over the merged records: nothing run again, the numbers of one run
    ASSERT_EQ(
        cli(plan + "--db '" + db("merged") + "' --report " + (dir.path() / "r2").string(), &out), 0)
        << slurp(dir.path() / "err.txt");
    EXPECT_NE(slurp(dir.path() / "err.txt").find("8 of 8 trials were in the records already"),
              std::string::npos)
        << slurp(dir.path() / "err.txt");
    EXPECT_EQ(rawQuery(db("merged"), "SELECT COUNT(*) FROM trials").at(0).at(0), "8");
    const auto r1 = nlohmann::json::parse(slurp(dir.path() / "r1" / "summary.json"));
    const auto r2 = nlohmann::json::parse(slurp(dir.path() / "r2" / "summary.json"));
    EXPECT_EQ(r1.at("trials"), 8);
    EXPECT_EQ(r2.at("trials"), r1.at("trials"));
    EXPECT_EQ(r2.at("plan"), r1.at("plan"));
    EXPECT_EQ(r2.at("summary"), r1.at("summary"));
    EXPECT_EQ(slurp(dir.path() / "r2" / "summary.csv"), slurp(dir.path() / "r1" / "summary.csv"));

    // a shard outside its count, and merging into a database from itself, are refused
    EXPECT_EQ(cli(plan + "--shard 4/3 --db '" + db("x") + "'", &out), 2);
    EXPECT_NE(slurp(dir.path() / "err.txt").find("--shard needs K/N"), std::string::npos);
    EXPECT_EQ(cli("merge --into '" + db("merged") + "' '" + db("merged") + "'", &out), 2);
    EXPECT_EQ(
        cli("merge --into '" + db("merged") + "' " + (dir.path() / "none.sqlite").string(), &out),
        1);
    EXPECT_NE(slurp(dir.path() / "err.txt").find("no such database file"), std::string::npos);
}

// An experiment stopped part way and started again runs only the trials that are missing.
TEST(ExperimentResume, ARunStartedAgainRunsOnlyWhatIsMissing) {
    test::TempDir dir;
    const std::string url = "sqlite:" + (dir.path() / "r.sqlite").string();
    const std::string plan =
        "experiment --tasks workbench --methods ours,controller --seed 3 "
        "--quiet --jobs 1 --db '" +
        url + "' ";
    std::string out;
    // the first trainee's two trials, as if the run had stopped there
    ASSERT_EQ(runCli(plan + "--trainees 1 --report " + (dir.path() / "a").string(), &out,
                     dir.path() / "err.txt"),
              0);
    const auto first = rawQuery(url, "SELECT id FROM trials ORDER BY rowid");
    ASSERT_EQ(first.size(), 2u);
    out.clear();
    ASSERT_EQ(runCli(plan + "--trainees 2 --report " + (dir.path() / "b").string(), &out,
                     dir.path() / "err.txt"),
              0)
        << slurp(dir.path() / "err.txt");
    EXPECT_NE(slurp(dir.path() / "err.txt").find("2 of 4 trials were in the records already"),
              std::string::npos);
    const auto all = rawQuery(url, "SELECT id FROM trials ORDER BY rowid");
    ASSERT_EQ(all.size(), 4u);
    EXPECT_EQ(all[0], first[0]);
    EXPECT_EQ(all[1], first[1]);
    const auto b = nlohmann::json::parse(slurp(dir.path() / "b" / "summary.json"));
    EXPECT_EQ(b.at("trials"), 4);
}

INSTANTIATE_TEST_SUITE_P(Backends, Experiment,
                         ::testing::Values(Backend::Sqlite, Backend::Postgres), test::backendName);

TEST(StoredInput, ARealRecordingIsKeptFrameForFrameAndReplaysTheSame) {
    const auto files = test::recordingFiles();
    ASSERT_FALSE(files.empty());
    auto source = openRecording(files.front().string());
    TrialInput input;
    input.frames = readAllFrames(*source);
    input.description = source->description();
    ASSERT_GT(input.frames.size(), 100u);
    const records::StoredInput stored = records::storeFrames(input);
    EXPECT_EQ(stored.format, "frames");
    EXPECT_EQ(stored.description, input.description);
    const SceneDescription scene = findScene("workbench");
    const TrialInput back = records::restoreInput(stored, scene, InteractionMethod::Ours);
    ASSERT_EQ(back.frames.size(), input.frames.size());
    for (std::size_t i = 0; i < back.frames.size(); ++i)
        ASSERT_EQ(handFrameToJson(back.frames[i]), handFrameToJson(input.frames[i])) << i;
    const TrialReport a = runTrial(scene, "place-all", input, InteractionMethod::Ours);
    const TrialReport b = runTrial(scene, "place-all", back, InteractionMethod::Ours);
    EXPECT_EQ(a.frames, b.frames);
    EXPECT_EQ(a.maxPenetrationMm, b.maxPenetrationMm);
    EXPECT_EQ(a.events.size(), b.events.size());

    records::StoredInput damaged = stored;
    damaged.data = damaged.data.substr(0, damaged.data.size() / 2);
    EXPECT_THROW(records::restoreInput(damaged, scene, InteractionMethod::Ours),
                 std::runtime_error);
    records::StoredInput unknown = stored;
    unknown.format = "mp4";
    EXPECT_THROW(records::restoreInput(unknown, scene, InteractionMethod::Ours),
                 std::runtime_error);
}

// A closed-loop trial replays by running its trainee again; trainees that aim a carry anew
// (a part their grasp moved, "reaim") came later, so a trial stored before them, its input
// without "reaim", replays as the trainee that made it moved: its hands where it planned.
TEST(StoredInput, ATraineeTrialStoredBeforeReaimsReplaysWithoutThem) {
    const SceneDescription scene = findScene("race-car");
    const std::string file = referenceScript("race-car", "front-hubs-and-wing");
    nlohmann::json script = nlohmann::json::parse(slurp(file));
    nlohmann::json actions = nlohmann::json::array();
    const auto isWheel = [](const nlohmann::json& a) {
        const auto part = a.find("part");
        return part != a.end() && *part == "wheel-fl";
    };
    for (const auto& a : script.at("actions")) {
        // the left front wheel's move, with both hands: gesture binding's fingers push it
        if (isWheel(a)) actions.clear();
        actions.push_back(a);
        if (a.at("do") == "release" && isWheel(actions[0])) break;
    }
    ASSERT_EQ(actions.size(), 4u);
    script["actions"] = actions;
    const std::string text = script.dump();
    TraineeOptions options;
    options.seed = 2;
    const TraineeTrial aimed = runTraineeTrial(scene, "front-hubs-and-wing", text, "wheel.json",
                                               InteractionMethod::Gesture, options);
    options.reaim = false;
    const TraineeTrial blind = runTraineeTrial(scene, "front-hubs-and-wing", text, "wheel.json",
                                               InteractionMethod::Gesture, options);
    ASSERT_GE(aimed.stats.reaims, 1);
    // the reaim moved the hands: the two inputs differ (in length, or frame by frame)
    bool differ = aimed.input.frames.size() != blind.input.frames.size();
    for (std::size_t i = 0; !differ && i < aimed.input.frames.size(); ++i)
        differ = handFrameToJson(aimed.input.frames[i]) != handFrameToJson(blind.input.frames[i]);
    ASSERT_TRUE(differ);

    options.reaim = true;
    records::StoredInput stored =
        records::storeTrainee(text, "wheel.json", "front-hubs-and-wing", options);
    nlohmann::json data = nlohmann::json::parse(stored.data);
    EXPECT_EQ(data.at("reaim"), true);
    data.erase("reaim");  // as stored before
    stored.data = data.dump();
    const TrialInput old = records::restoreInput(stored, scene, InteractionMethod::Gesture);
    ASSERT_EQ(old.frames.size(), blind.input.frames.size());
    for (std::size_t i = 0; i < old.frames.size(); ++i)
        ASSERT_EQ(handFrameToJson(old.frames[i]), handFrameToJson(blind.input.frames[i])) << i;
}

}  // namespace
}  // namespace handson
