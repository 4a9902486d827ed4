#include <handson/report/Report.h>

#include <handson/display/Display.h>
#include <handson/records/Database.h>
#include <handson/records/Export.h>

#include <QDir>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>

#include "Charts.h"
#include "Figure5.h"
#include "Text.h"

namespace handson::report {

using namespace records;

namespace {

QString q(const std::string& text) {
    return QString::fromStdString(text);
}

void writeWhole(const char* what, const QString& path, const std::string& content) {
    writeFileWhole(what, path.toStdString(), content);
}

struct Metric {
    const char* name;
    const char* title;
    const char* unit;
    const char* axis;
    std::function<const Stat&(const SummaryRow&)> stat;
    double scale = 1.0;  ///< shown = stored * scale (success rate in %)
};

const std::vector<Metric>& metrics() {
    static const std::vector<Metric> m = {
        {"completion_time", "Completion time (successful trials)", "s", "completion time",
         [](const SummaryRow& r) -> const Stat& { return r.completionTime; }},
        {"success_rate", "Success rate", "%", "success rate",
         [](const SummaryRow& r) -> const Stat& { return r.success; }, 100.0},
        {"frame_rate", "Frame rate", "Hz", "frame rate",
         [](const SummaryRow& r) -> const Stat& { return r.frameRate; }},
        {"drops", "Drops per trial", "count", "drops per trial",
         [](const SummaryRow& r) -> const Stat& { return r.drops; }},
        {"slip", "Largest slip of a held part relative to the hand", "mm", "slip",
         [](const SummaryRow& r) -> const Stat& { return r.maxSlip; }},
        {"penetration", "Largest penetration of the hand into parts", "mm", "penetration",
         [](const SummaryRow& r) -> const Stat& { return r.maxPenetration; }},
    };
    return m;
}

int colourOf(const std::string& method) {
    static const char* order[] = {"ours", "physics", "gesture", "controller"};
    for (int i = 0; i < 4; ++i) {
        if (method == order[i]) return i;
    }
    return 4;
}

/// "12.34 ± 1.20", "12.34" (one value), or "—" (none).
std::string meanSd(const Stat& s, int digits, double scale = 1.0) {
    if (!s.mean) return "—";
    std::string out = fixed(*s.mean * scale, digits);
    if (s.sd) out += " ± " + fixed(*s.sd * scale, digits);
    return out;
}

nlohmann::json statJson(const Stat& s) {
    return {{"n", s.n},
            {"mean", s.mean ? nlohmann::json(*s.mean) : nlohmann::json(nullptr)},
            {"sd", s.sd ? nlohmann::json(*s.sd) : nlohmann::json(nullptr)}};
}

// A summary row's first cells: its scene / task and its method.
std::string rowHead(const SummaryRow& r) {
    return "<tr><td class=\"l\">" + html(r.scene + " / " + r.task) + "</td><td class=\"l\">" +
           html(r.method) + "</td>";
}

}  // namespace

// A fastening step per scene, task, method and step: its achieved torque and turns over the
// trials, and how often it went past its tolerance (docs/fastening.md)
struct FasteningRow {
    std::string scene, task, method, step;
    std::vector<double> torque, turns;
    int overTorque = 0;
};

std::vector<FasteningRow> fasteningRows(const std::vector<TrialRecord>& trials) {
    std::map<std::array<std::string, 4>, FasteningRow> rows;
    for (const TrialRecord& t : trials) {
        for (const StepRecord& s : t.steps) {
            if (!s.torqueNm) continue;
            FasteningRow& r = rows[{t.scene, t.task, t.method, s.step}];
            r.scene = t.scene;
            r.task = t.task;
            r.method = t.method;
            r.step = s.step;
            r.torque.push_back(*s.torqueNm);
            if (s.turns) r.turns.push_back(*s.turns);
            r.overTorque += s.overTorque ? 1 : 0;
        }
    }
    std::vector<FasteningRow> out;
    for (auto& [key, r] : rows)
        out.push_back(std::move(r));
    return out;
}

std::vector<std::string> reportChartNames() {
    std::vector<std::string> out;
    for (const Metric& m : metrics())
        out.push_back(m.name);
    return out;
}

ReportResult writeReport(const std::string& dir, const std::vector<TrialRecord>& trials,
                         const ReportInfo& info) {
    if (!QDir().mkpath(q(dir + "/charts")))
        throw std::runtime_error("report: cannot create the folder " + dir);
    const QDir out(q(dir));
    const std::string generatedAt = info.generatedAt.empty() ? utcNow() : info.generatedAt;
    const std::vector<SummaryRow> rows = summarise(trials);
    ReportResult result;

    // --- the numbers -------------------------------------------------------------------
    nlohmann::json summary = nlohmann::json::array();
    for (const SummaryRow& r : rows) {
        nlohmann::json q = nlohmann::json::object();
        for (std::size_t i = 0; i < kQuestionnaireItems.size(); ++i)
            q[kQuestionnaireItems[i]] = statJson(r.questionnaire[i]);
        summary.push_back({{"scene", r.scene},
                           {"task", r.task},
                           {"method", r.method},
                           {"n", r.n},
                           {"successes", r.successes},
                           {"success_rate", statJson(r.success)},
                           {"completion_time_s", statJson(r.completionTime)},
                           {"frame_rate_hz", statJson(r.frameRate)},
                           {"drops_per_trial", statJson(r.drops)},
                           {"flings_per_trial", statJson(r.flings)},
                           {"wrong_order_per_trial", statJson(r.wrongOrder)},
                           {"max_slip_mm", statJson(r.maxSlip)},
                           {"max_penetration_mm", statJson(r.maxPenetration)},
                           {"success_rate_95ci", {r.successLow, r.successHigh}},
                           {"trainee",
                            {{"regrasps_per_trial", statJson(r.regrasps)},
                             {"replacements_per_trial", statJson(r.replacements)},
                             {"lost_s_per_trial", statJson(r.lostS)},
                             {"given_up_per_trial", statJson(r.givenUp)},
                             {"regrasps_to_turn_per_trial", statJson(r.turnRegrasps)},
                             {"steps_per_trial", statJson(r.steps)},
                             {"ray_grabs_per_trial", statJson(r.rayGrabs)},
                             {"reaims_per_trial", statJson(r.reaims)}}},
                           {"questionnaire", q}});
    }
    const std::vector<PairedComparison> pairs = pairedComparisons(trials);
    nlohmann::json paired = nlohmann::json::array();
    for (const PairedComparison& c : pairs) {
        paired.push_back({{"scene", c.scene},
                          {"task", c.task},
                          {"a", c.a},
                          {"b", c.b},
                          {"pairs", c.pairs},
                          {"median_difference_s", c.test.medianDifference},
                          {"nonzero", c.test.n},
                          {"w_plus", c.test.wPlus},
                          {"w_minus", c.test.wMinus},
                          {"z", c.test.z},
                          {"p", c.test.p},
                          {"effect_size", c.test.effect}});
    }
    // Table 1 of the paper: the questionnaire per method over all its tasks
    const auto table1 = questionnairePerMethod(trials);
    nlohmann::json table1Json = nlohmann::json::array();
    for (const auto& [method, stats] : table1) {
        nlohmann::json items = nlohmann::json::object();
        for (std::size_t i = 0; i < 4; ++i)
            items[kQuestionnaireItems[i]] = statJson(stats[i]);
        table1Json.push_back({{"method", method}, {"answers", stats[0].n}, {"items", items}});
    }
    const std::vector<FasteningRow> fastening = fasteningRows(trials);
    nlohmann::json fasteningJson = nlohmann::json::array();
    for (const FasteningRow& f : fastening) {
        fasteningJson.push_back({{"scene", f.scene},
                                 {"task", f.task},
                                 {"method", f.method},
                                 {"step", f.step},
                                 {"trials", f.torque.size()},
                                 {"achieved_torque_nm", statJson(statOf(f.torque))},
                                 {"turns", statJson(statOf(f.turns))},
                                 {"over_torque", f.overTorque}});
    }
    const nlohmann::json doc{{"generated_at", generatedAt},
                             {"command", redactSecrets(info.command)},
                             {"seed", info.seed},
                             {"plan", info.plan},
                             {"database", info.database},
                             {"version", info.version},
                             {"trials", trials.size()},
                             {"summary", summary},
                             {"paired_completion_time", paired},
                             {"questionnaire_per_method", table1Json},
                             {"fastening", fasteningJson}};
    writeWhole("report", out.filePath("summary.json"), doc.dump(2) + "\n");
    result.files.push_back(out.filePath("summary.json").toStdString());
    writeWhole("report", out.filePath("summary.csv"), toCsv(summaryTable(rows)));
    result.files.push_back(out.filePath("summary.csv").toStdString());
    ExportOptions pseudo;
    pseudo.pseudonymise = false;
    const std::vector<Table> tables = exportTables(trials, info.trainees, pseudo);
    writeWhole("report", out.filePath("trials.csv"), toCsv(tables.front()));
    result.files.push_back(out.filePath("trials.csv").toStdString());

    // --- the charts ----------------------------------------------------------------------
    if (!rows.empty()) {  // Fig. 5: SVG, no X server needed
        writeWhole("report", out.filePath("charts/fig5.svg"), figure5Svg(rows));
        result.files.push_back(out.filePath("charts/fig5.svg").toStdString());
    }
    std::vector<std::pair<ChartSpec, std::string>> charts;
    for (const Metric& m : metrics()) {
        ChartSpec spec;
        spec.title = m.title;
        spec.yTitle = std::string(m.axis) + " (" + m.unit + ")";
        std::string group;
        for (const SummaryRow& r : rows) {
            const std::string g = r.scene + "/" + r.task;
            if (g != group) {
                spec.groupStarts.push_back(static_cast<int>(spec.bars.size()));
                group = g;
            }
            const Stat& s = m.stat(r);
            ChartBar b;
            b.label = r.task + " · " + r.method;
            b.colour = colourOf(r.method);
            b.missing = !s.mean;
            b.value = s.mean ? *s.mean * m.scale : 0.0;
            b.error = s.sd ? *s.sd * m.scale : 0.0;
            spec.bars.push_back(b);
        }
        charts.emplace_back(
            spec, out.filePath(q("charts/" + std::string(m.name) + ".png")).toStdString());
    }
    std::string why;
    if (rows.empty()) {
        result.chartsNote = "no trials, no charts";
    } else if (ensureDisplay(&why)) {
        renderCharts(charts);
        result.charts = true;
        for (const auto& c : charts)
            result.files.push_back(c.second);
    } else {
        result.chartsNote = why;
    }

    // --- the page --------------------------------------------------------------------------
    std::string page =
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
        "<title>HandsOn experiment report</title>\n<style>\n"
        "body{font-family:sans-serif;margin:2em;max-width:1200px;color:#222}\n"
        "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:4px "
        "8px;text-align:right}th{background:#eee}td.l,th.l{text-align:left}\n"
        ".note{background:#f6f6e8;border-left:4px solid #cc6;padding:0.5em 1em}\n"
        "code{background:#f2f2f2;padding:1px 4px}img{max-width:100%;border:1px solid #ddd}\n"
        ".sw{display:inline-block;width:1em;height:1em;vertical-align:middle;margin:0 4px}\n"
        "</style></head><body>\n<h1>HandsOn experiment report</h1>\n";
    page += "<p>Produced by <code>" + html(redactSecrets(info.command)) + "</code> (HandsOn " +
            html(info.version) + ", seed " + std::to_string(info.seed) + ") at " +
            html(generatedAt) + ".<br>Plan: " + html(info.plan) + ".<br>Records: <code>" +
            html(info.database) + "</code>, " + std::to_string(trials.size()) + " trials.</p>\n";
    page +=
        "<p class=\"note\">The trainees of this experiment are synthetic: each follows a task's "
        "reference hand script with a seed for its pace, wandering, reaction time and the tremor "
        "measured in real Leap Motion recordings; a closed-loop trainee watches the scene and "
        "grasps again a part it dropped, places again what missed, and each method adds its "
        "motor model (docs/experiment.md); trial <i>k</i> of a trainee has the same seed with "
        "every method. "
        "The questionnaire columns come only from real trainees who answered after a trial; "
        "synthetic trainees do not answer, so they are empty (—) here unless real trials are "
        "included. Frame rate is the rate the headless trial ran at: the input's, or less when "
        "the simulation could not keep up (it depends on this machine). Completion time is of "
        "the successful trials; ± is one sample standard deviation, as are the error "
        "bars.</p>\n";
    page += "<p>Methods: ";
    static const char* swatch[] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7", "#808080"};
    for (const char* m : {"ours", "physics", "gesture", "controller"})
        page += std::string("<span class=\"sw\" style=\"background:") + swatch[colourOf(m)] +
                "\"></span>" + m + " ";
    page +=
        "</p>\n<h2>Summary per task and method</h2>\n<table>\n<tr><th class=\"l\">scene / "
        "task</th><th class=\"l\">method</th><th>n</th><th>success rate (%)</th>"
        "<th>95 % CI (%)</th>"
        "<th>completion time (s)</th><th>frame rate (Hz)</th><th>drops / trial</th>"
        "<th>flings / trial</th><th>wrong order / trial</th><th>max slip (mm)</th>"
        "<th>max penetration (mm)</th></tr>\n";
    for (const SummaryRow& r : rows) {
        page += rowHead(r) + "<td>" + std::to_string(r.n) + "</td><td>" +
                meanSd(r.success, 1, 100.0) + "</td><td>" + fixed(100.0 * r.successLow, 1) + "–" +
                fixed(100.0 * r.successHigh, 1) + "</td><td>" + meanSd(r.completionTime, 2) +
                " <small>(" + std::to_string(r.completionTime.n) + ")</small></td><td>" +
                meanSd(r.frameRate, 1) + "</td><td>" + meanSd(r.drops, 2) + "</td><td>" +
                meanSd(r.flings, 2) + "</td><td>" + meanSd(r.wrongOrder, 2) + "</td><td>" +
                meanSd(r.maxSlip, 2) + "</td><td>" + meanSd(r.maxPenetration, 2) + "</td></tr>\n";
    }
    page +=
        "</table>\n<h2>What the trainees did (closed-loop trainees)</h2>\n<p>Per trial: grasps "
        "made again after the trainee saw the part left behind, parts placed again after a "
        "release that did not do the step, parts set down turned as far as one grasp turns "
        "them to be taken again (a method that cannot turn a part in the fingers), the seconds "
        "of all those attempts, moves given up after four tries; and what the motor model did "
        "without a failure: steps towards a part or target out of reach (and back), and parts "
        "out of reach taken by the controller's ray, and carries aimed anew for a part the grasp "
        "had moved in the hand (so that the part, not the hand, lands on the "
        "goal).</p>\n<table>\n<tr><th class=\"l\">scene / "
        "task</th><th class=\"l\">method</th><th>trials</th><th>regrasps</th><th>placed "
        "again</th><th>regrasps to turn</th><th>time lost (s)</th><th>given up</th><th>steps</"
        "th><th>ray grabs</th><th>re-aims</th></tr>\n";
    for (const SummaryRow& r : rows) {
        page += rowHead(r) + "<td>" + std::to_string(r.regrasps.n) + "</td><td>" +
                meanSd(r.regrasps, 2) + "</td><td>" + meanSd(r.replacements, 2) + "</td><td>" +
                meanSd(r.turnRegrasps, 2) + "</td><td>" + meanSd(r.lostS, 2) + "</td><td>" +
                meanSd(r.givenUp, 2) + "</td><td>" + meanSd(r.steps, 2) + "</td><td>" +
                meanSd(r.rayGrabs, 2) + "</td><td>" + meanSd(r.reaims, 2) + "</td></tr>\n";
    }
    page +=
        "</table>\n<h2>Completion time, method against method</h2>\n<p>For each pair of "
        "methods, the trials both succeeded in, paired by trainee and trial number; the "
        "difference is the second method's time minus the first's. Wilcoxon signed-rank test, "
        "two-sided (exact up to 20 non-zero differences, else the normal approximation); effect "
        "size: the matched-pairs rank-biserial correlation (exact) or r = z / &radic;n. With "
        "synthetic trainees a trainee's trials differ between methods only by the methods' "
        "mechanics and motor models, so a tiny p says the difference is consistent, not that "
        "people would show it: repeat the study with real trainees for that.</p>\n"
        "<table>\n<tr><th class=\"l\">scene / task</th><th class=\"l\">methods</th><th>pairs"
        "</th><th>median difference (s)</th><th>W+</th><th>W&minus;</th><th>p</th><th>effect "
        "size</th></tr>\n";
    for (const PairedComparison& c : pairs) {
        char p[32];
        std::snprintf(p, sizeof p, c.test.p < 0.001 ? "%.1e" : "%.3f", c.test.p);
        page += "<tr><td class=\"l\">" + html(c.scene + " / " + c.task) + "</td><td class=\"l\">" +
                html(c.b + " vs " + c.a) + "</td><td>" + std::to_string(c.pairs) + "</td><td>" +
                fixed(c.test.medianDifference, 2) + "</td><td>" + fixed(c.test.wPlus, 1) +
                "</td><td>" + fixed(c.test.wMinus, 1) + "</td><td>" + (c.pairs ? p : "—") +
                "</td><td>" + (c.pairs ? fixed(c.test.effect, 2) : "—") + "</td></tr>\n";
    }
    page +=
        "</table>\n<h2>Questionnaire (0–10, real trainees only)</h2>\n<table>\n<tr><th "
        "class=\"l\">scene / task</th><th class=\"l\">method</th><th>answers</th>";
    for (const char* item : kQuestionnaireItems)
        page += std::string("<th>") + item + "</th>";
    page += "</tr>\n";
    for (const SummaryRow& r : rows) {
        page += rowHead(r) + "<td>" + std::to_string(r.questionnaire[0].n) + "</td>";
        for (const Stat& s : r.questionnaire)
            page += "<td>" + meanSd(s, 1) + "</td>";
        page += "</tr>\n";
    }
    page +=
        "</table>\n<h2>Table 1: the questionnaire per method (0–10, real trainees only)</h2>\n"
        "<p>As the paper's Table 1: each item's mean ± standard deviation over every answer "
        "given after a trial with the method, all tasks together.</p>\n<table>\n<tr><th "
        "class=\"l\">method</th><th>answers</th>";
    for (const char* item : kQuestionnaireItems)
        page += std::string("<th>") + item + "</th>";
    page += "</tr>\n";
    for (const auto& [method, stats] : table1) {
        page += "<tr><td class=\"l\">" + html(method) + "</td><td>" + std::to_string(stats[0].n) +
                "</td>";
        for (const Stat& st : stats)
            page += "<td>" + meanSd(st, 1) + "</td>";
        page += "</tr>\n";
    }
    page += "</table>\n";
    if (!fastening.empty()) {
        page +=
            "<h2>Fastening</h2>\n<p>Each fastening step (thread in, tighten, loosen: "
            "docs/fastening.md): the torque it was tightened to (N·m, mean ± sd over the trials), "
            "the turns, and the trials in which it went past the step's tolerance.</p>\n<table>\n"
            "<tr><th class=\"l\">scene / task</th><th class=\"l\">method</th><th "
            "class=\"l\">step</th><th>trials</th><th>torque (N·m)</th><th>turns</th><th>over "
            "torque</th></tr>\n";
        for (const FasteningRow& f : fastening) {
            page += "<tr><td class=\"l\">" + html(f.scene + " / " + f.task) +
                    "</td><td class=\"l\">" + html(f.method) + "</td><td class=\"l\">" +
                    html(f.step) + "</td><td>" + std::to_string(f.torque.size()) + "</td><td>" +
                    meanSd(statOf(f.torque), 2) + "</td><td>" + meanSd(statOf(f.turns), 2) +
                    "</td><td>" + std::to_string(f.overTorque) + "</td></tr>\n";
        }
        page += "</table>\n";
    }
    page += "<h2>Fig. 5: completion time, frame rate and success rate</h2>\n";
    if (!rows.empty()) {
        page +=
            "<p>The layout of the paper's Fig. 5, a row per task, in its colours (ours blue, the "
            "controller orange, gesture binding grey); error bars one standard deviation, for "
            "the success rate its Wilson 95 % interval.</p>\n<img src=\"charts/fig5.svg\" "
            "alt=\"Completion time, frame rate and success rate per method and task\">\n";
    }
    page += "<h2>Charts</h2>\n";
    if (result.charts) {
        for (const Metric& m : metrics()) {
            page += std::string("<h3>") + m.title + "</h3>\n<img src=\"charts/" + m.name +
                    ".png\" alt=\"" + m.title + " per task and method\">\n";
        }
    } else {
        page += "<p class=\"note\">No charts: " + html(result.chartsNote) + ".</p>\n";
    }
    page +=
        "<h2>Files</h2>\n<p><a href=\"summary.json\">summary.json</a> (the exact numbers), "
        "<a href=\"summary.csv\">summary.csv</a>, <a href=\"trials.csv\">trials.csv</a> (one "
        "row a trial).</p>\n</body></html>\n";
    writeWhole("report", out.filePath("index.html"), page);
    result.files.insert(result.files.begin(), out.filePath("index.html").toStdString());
    return result;
}

}  // namespace handson::report
