#include <handson/records/Export.h>

#include <handson/records/TrialData.h>

#include <QByteArray>
#include <QCryptographicHash>
#include <QDir>
#include <QMessageAuthenticationCode>
#include <QSaveFile>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "QtSupport.h"

namespace handson::records {
namespace {

using Cell = Table::Cell;

Cell text(const std::string& v) {
    return Cell(v);
}
Cell number(double v) {
    return Cell(v);
}
Cell integer(long long v) {
    return Cell(v);
}
Cell optional(const std::optional<double>& v) {
    return v ? Cell(*v) : Cell();
}

int methodRank(const std::string& m) {
    static const char* order[] = {"ours", "physics", "gesture", "controller"};
    for (int i = 0; i < 4; ++i) {
        if (m == order[i]) return i;
    }
    return 4;
}

/// The shortest text that reads back to the same double (nlohmann's writer).
std::string numberText(double v) {
    if (!std::isfinite(v)) return "";
    return nlohmann::json(v).dump();
}

std::string cellText(const Cell& c) {
    if (std::holds_alternative<std::string>(c)) return std::get<std::string>(c);
    if (std::holds_alternative<double>(c)) return numberText(std::get<double>(c));
    if (std::holds_alternative<long long>(c)) return std::to_string(std::get<long long>(c));
    return "";
}

nlohmann::json cellJson(const Cell& c) {
    if (std::holds_alternative<std::string>(c)) return std::get<std::string>(c);
    if (std::holds_alternative<double>(c)) {
        const double v = std::get<double>(c);
        return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
    }
    if (std::holds_alternative<long long>(c)) return std::get<long long>(c);
    return nullptr;
}

}  // namespace

Stat statOf(const std::vector<double>& values) {
    Stat s;
    s.n = static_cast<int>(values.size());
    if (values.empty()) return s;
    const double mean =
        std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
    s.mean = mean;
    if (values.size() >= 2) {
        double ss = 0.0;
        for (double v : values)
            ss += (v - mean) * (v - mean);
        s.sd = std::sqrt(ss / static_cast<double>(values.size() - 1));
    }
    return s;
}

std::vector<std::pair<std::string, std::array<Stat, 4>>> questionnairePerMethod(
    const std::vector<TrialRecord>& trials) {
    std::vector<std::string> order;
    std::map<std::string, std::array<std::vector<double>, 4>> answers;
    for (const TrialRecord& t : trials) {
        if (!answers.count(t.method)) order.push_back(t.method);
        auto& a = answers[t.method];
        if (!t.questionnaire) continue;
        a[0].push_back(t.questionnaire->comprehensibility);
        a[1].push_back(t.questionnaire->complexity);
        a[2].push_back(t.questionnaire->stability);
        a[3].push_back(t.questionnaire->similarity);
    }
    std::vector<std::pair<std::string, std::array<Stat, 4>>> out;
    for (const std::string& m : order) {
        std::array<Stat, 4> stats;
        for (std::size_t i = 0; i < 4; ++i)
            stats[i] = statOf(answers[m][i]);
        out.emplace_back(m, stats);
    }
    return out;
}

std::vector<SummaryRow> summarise(const std::vector<TrialRecord>& trials) {
    using Key = std::tuple<std::string, std::string, int, std::string>;
    std::map<Key, std::vector<const TrialRecord*>> groups;
    for (const TrialRecord& t : trials)
        groups[Key{t.scene, t.task, methodRank(t.method), t.method}].push_back(&t);
    std::vector<SummaryRow> out;
    for (const auto& [key, group] : groups) {
        SummaryRow row;
        row.scene = std::get<0>(key);
        row.task = std::get<1>(key);
        row.method = std::get<3>(key);
        row.n = static_cast<int>(group.size());
        std::vector<double> success, completion, rate, drops, flings, wrong, slip, pen;
        std::vector<double> regrasps, replacements, lost, givenUp, turns, steps, rays, reaims;
        std::array<std::vector<double>, 4> answers;
        for (const TrialRecord* t : group) {
            success.push_back(t->success ? 1.0 : 0.0);
            if (t->success) {
                ++row.successes;
                if (t->completionTime) completion.push_back(*t->completionTime);
            }
            rate.push_back(t->frameRateHz);
            drops.push_back(static_cast<double>(t->drops));
            flings.push_back(static_cast<double>(t->flings));
            wrong.push_back(t->wrongOrder);
            slip.push_back(t->maxSlipMm);
            pen.push_back(t->maxPenetrationMm);
            double again = 0.0, placed = 0.0, seconds = 0.0, abandoned = 0.0, turned = 0.0,
                   stepped = 0.0, rayed = 0.0, aimed = 0.0;
            bool closedLoop = t->input.format == "closed-loop-trainee";
            for (const EventRecord& e : t->events) {
                if (e.kind.rfind("trainee_", 0) != 0) continue;
                closedLoop = true;
                again += e.kind == "trainee_regrasp";
                placed += e.kind == "trainee_replace";
                abandoned += e.kind == "trainee_give_up";
                turned += e.kind == "trainee_regrasp_to_turn";
                stepped += e.kind == "trainee_step";
                rayed += e.kind == "trainee_ray_grab";
                aimed += e.kind == "trainee_reaim";
                seconds += std::strtod(e.detail.c_str(), nullptr);  // "1.234 s lost"
            }
            if (closedLoop) {
                regrasps.push_back(again);
                replacements.push_back(placed);
                lost.push_back(seconds);
                givenUp.push_back(abandoned);
                turns.push_back(turned);
                steps.push_back(stepped);
                rays.push_back(rayed);
                reaims.push_back(aimed);
            }
            if (t->questionnaire) {
                const Questionnaire& a = *t->questionnaire;
                answers[0].push_back(a.comprehensibility);
                answers[1].push_back(a.complexity);
                answers[2].push_back(a.stability);
                answers[3].push_back(a.similarity);
            }
        }
        row.success = statOf(success);
        row.completionTime = statOf(completion);
        row.frameRate = statOf(rate);
        row.drops = statOf(drops);
        row.flings = statOf(flings);
        row.wrongOrder = statOf(wrong);
        row.maxSlip = statOf(slip);
        row.maxPenetration = statOf(pen);
        for (std::size_t i = 0; i < 4; ++i)
            row.questionnaire[i] = statOf(answers[i]);
        row.regrasps = statOf(regrasps);
        row.replacements = statOf(replacements);
        row.lostS = statOf(lost);
        row.givenUp = statOf(givenUp);
        row.turnRegrasps = statOf(turns);
        row.steps = statOf(steps);
        row.rayGrabs = statOf(rays);
        row.reaims = statOf(reaims);
        const auto ci = wilsonInterval(row.successes, row.n);
        row.successLow = ci[0];
        row.successHigh = ci[1];
        out.push_back(std::move(row));
    }
    return out;
}

std::array<double, 2> wilsonInterval(int successes, int n) {
    if (n <= 0) return {0.0, 0.0};
    constexpr double z = 1.96;
    const double nn = n, phat = successes / nn;
    const double centre = (phat + z * z / (2.0 * nn)) / (1.0 + z * z / nn);
    const double half =
        z * std::sqrt(phat * (1.0 - phat) / nn + z * z / (4.0 * nn * nn)) / (1.0 + z * z / nn);
    return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

SignedRank wilcoxonSignedRank(const std::vector<double>& differences) {
    SignedRank out;
    if (!differences.empty()) {
        std::vector<double> all = differences;
        std::sort(all.begin(), all.end());
        const std::size_t m = all.size();
        out.medianDifference = m % 2 ? all[m / 2] : 0.5 * (all[m / 2 - 1] + all[m / 2]);
    }
    std::vector<double> d;
    for (double x : differences)
        if (x != 0.0 && std::isfinite(x)) d.push_back(x);
    out.n = static_cast<int>(d.size());
    if (d.empty()) return out;
    std::vector<std::size_t> order(d.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return std::abs(d[a]) < std::abs(d[b]); });
    std::vector<double> rank(d.size());
    double tieTerm = 0.0;  // sum of t^3 - t over the groups of tied |d|
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        while (j + 1 < order.size() && std::abs(d[order[j + 1]]) == std::abs(d[order[i]]))
            ++j;
        const double mean = 0.5 * (static_cast<double>(i + 1) + static_cast<double>(j + 1));
        for (std::size_t k = i; k <= j; ++k)
            rank[order[k]] = mean;
        const double t = static_cast<double>(j - i + 1);
        tieTerm += t * t * t - t;
        i = j + 1;
    }
    for (std::size_t i = 0; i < d.size(); ++i)
        (d[i] > 0.0 ? out.wPlus : out.wMinus) += rank[i];
    const double n = out.n;
    const double mean = n * (n + 1.0) / 4.0;
    const double var = n * (n + 1.0) * (2.0 * n + 1.0) / 24.0 - tieTerm / 48.0;
    const double w = std::min(out.wPlus, out.wMinus);
    if (var > 0.0) {
        const double diff = out.wPlus - mean;
        const double corrected = std::max(0.0, std::abs(diff) - 0.5);
        out.z = (diff < 0.0 ? -1.0 : 1.0) * corrected / std::sqrt(var);
    }
    if (out.n <= 20) {
        // exact: the distribution of W+ over the 2^n sign assignments of these ranks (doubled,
        // so that mean ranks of ties stay whole)
        std::vector<int> twice(d.size());
        int total = 0;
        for (std::size_t i = 0; i < d.size(); ++i) {
            twice[i] = static_cast<int>(std::lround(2.0 * rank[i]));
            total += twice[i];
        }
        std::vector<double> count(static_cast<std::size_t>(total) + 1, 0.0);
        count.at(0) = 1.0;
        for (int r : twice) {
            for (int v = total; v >= r; --v)
                count[static_cast<std::size_t>(v)] += count[static_cast<std::size_t>(v - r)];
        }
        const int observed = static_cast<int>(std::lround(2.0 * w));
        double tail = 0.0;
        for (int v = 0; v <= observed; ++v)
            tail += count[static_cast<std::size_t>(v)];
        out.p = std::min(1.0, 2.0 * tail / std::ldexp(1.0, out.n));
        out.effect = (out.wPlus - out.wMinus) / (out.wPlus + out.wMinus);
    } else {
        out.p = std::erfc(std::abs(out.z) / std::sqrt(2.0));
        out.effect = out.z / std::sqrt(n);
    }
    return out;
}

std::vector<PairedComparison> pairedComparisons(const std::vector<TrialRecord>& trials) {
    // completion time by scene, task, method, then (trainee, trial number)
    using Task = std::pair<std::string, std::string>;
    std::map<Task,
             std::map<std::pair<int, std::string>, std::map<std::pair<std::string, int>, double>>>
        times;
    for (const TrialRecord& t : trials) {
        if (!t.success || !t.completionTime) continue;
        times[{t.scene, t.task}][{methodRank(t.method), t.method}][{t.traineeId, t.trialNumber}] =
            *t.completionTime;
    }
    std::vector<PairedComparison> out;
    for (const auto& [task, methods] : times) {
        for (auto a = methods.begin(); a != methods.end(); ++a) {
            for (auto b = std::next(a); b != methods.end(); ++b) {
                PairedComparison c;
                c.scene = task.first;
                c.task = task.second;
                c.a = a->first.second;
                c.b = b->first.second;
                std::vector<double> diffs;
                for (const auto& [who, ta] : a->second) {
                    const auto tb = b->second.find(who);
                    if (tb != b->second.end()) diffs.push_back(tb->second - ta);
                }
                c.pairs = static_cast<int>(diffs.size());
                c.test = wilcoxonSignedRank(diffs);
                out.push_back(std::move(c));
            }
        }
    }
    return out;
}

std::string pseudonym(const std::string& salt, const std::string& traineeId) {
    const QByteArray mac = QMessageAuthenticationCode::hash(QByteArray::fromStdString(traineeId),
                                                            QByteArray::fromStdString(salt),
                                                            QCryptographicHash::Sha256);
    return "p-" + mac.toHex().left(16).toStdString();
}

Table summaryTable(const std::vector<SummaryRow>& rows) {
    Table t;
    t.name = "summary";
    t.columns = {"scene",
                 "task",
                 "method",
                 "n_trials",
                 "n_success",
                 "success_rate",
                 "success_rate_sd",
                 "completion_time_mean_s",
                 "completion_time_sd_s",
                 "frame_rate_mean_hz",
                 "frame_rate_sd_hz",
                 "drops_per_trial",
                 "drops_sd",
                 "flings_per_trial",
                 "flings_sd",
                 "wrong_order_per_trial",
                 "max_slip_mean_mm",
                 "max_slip_sd_mm",
                 "max_penetration_mean_mm",
                 "max_penetration_sd_mm",
                 "n_questionnaires"};
    for (const char* item : kQuestionnaireItems) {
        t.columns.push_back(std::string("q_") + item + "_mean_0_10");
        t.columns.push_back(std::string("q_") + item + "_sd_0_10");
    }
    for (const SummaryRow& r : rows) {
        std::vector<Cell> row{text(r.scene),
                              text(r.task),
                              text(r.method),
                              integer(r.n),
                              integer(r.successes),
                              optional(r.success.mean),
                              optional(r.success.sd),
                              optional(r.completionTime.mean),
                              optional(r.completionTime.sd),
                              optional(r.frameRate.mean),
                              optional(r.frameRate.sd),
                              optional(r.drops.mean),
                              optional(r.drops.sd),
                              optional(r.flings.mean),
                              optional(r.flings.sd),
                              optional(r.wrongOrder.mean),
                              optional(r.maxSlip.mean),
                              optional(r.maxSlip.sd),
                              optional(r.maxPenetration.mean),
                              optional(r.maxPenetration.sd),
                              integer(r.questionnaire[0].n)};
        for (const Stat& q : r.questionnaire) {
            row.push_back(optional(q.mean));
            row.push_back(optional(q.sd));
        }
        t.rows.push_back(std::move(row));
    }
    return t;
}

std::vector<Table> exportTables(const std::vector<TrialRecord>& trials,
                                const std::vector<Trainee>& trainees,
                                const ExportOptions& options) {
    std::map<std::string, std::string> names;
    for (const Trainee& t : trainees)
        names[t.id] = t.name;
    const bool pseudo = options.pseudonymise;
    if (pseudo && options.salt.empty())
        throw std::invalid_argument("a pseudonymised export needs the database's salt");
    const auto who = [&](const std::string& id) {
        return pseudo ? pseudonym(options.salt, id) : id;
    };

    Table tr;
    tr.name = "trials";
    tr.columns = {"trial_id", "trainee_id"};
    if (!pseudo) tr.columns.push_back("trainee_name");
    for (const char* c : {"session_id",    "scene",           "task",         "method",
                          "trial_number",  "started_at",      "ended_at",     "completion_time_s",
                          "success",       "steps_completed", "steps_total",  "frame_rate_hz",
                          "frame_ms_mean", "frame_ms_p50",    "frame_ms_p99", "frames",
                          "drops",         "flings",          "wrong_order",  "max_penetration_mm",
                          "max_slip_mm"})
        tr.columns.push_back(c);
    for (const char* item : kQuestionnaireItems)
        tr.columns.push_back(std::string("q_") + item + "_0_10");
    if (!pseudo) tr.columns.insert(tr.columns.end(), {"q_comment", "workstation"});
    tr.columns.insert(tr.columns.end(),
                      {"q_answered_at", "app_version", "input_format", "input_description"});

    Table st;
    st.name = "steps";
    st.columns = {"trial_id",  "step_index",  "step",      "done",  "available_at_s",
                  "done_at_s", "wrong_order", "torque_nm", "turns", "over_torque"};
    Table ev;
    ev.name = "events";
    ev.columns = {"trial_id", "seq", "time_s", "kind", "step", "part", "detail"};

    for (const TrialRecord& t : trials) {
        std::vector<Cell> row{text(t.id), text(who(t.traineeId))};
        if (!pseudo) {
            const auto it = names.find(t.traineeId);
            row.push_back(text(it == names.end() ? "" : it->second));
        }
        row.insert(row.end(), {text(t.sessionId),
                               text(t.scene),
                               text(t.task),
                               text(t.method),
                               integer(t.trialNumber),
                               text(t.startedAt),
                               text(t.endedAt),
                               optional(t.completionTime),
                               integer(t.success ? 1 : 0),
                               integer(t.stepsCompleted),
                               integer(t.stepsTotal),
                               number(t.frameRateHz),
                               number(t.frameMsMean),
                               number(t.frameMsP50),
                               number(t.frameMsP99),
                               integer(t.frames),
                               integer(t.drops),
                               integer(t.flings),
                               integer(t.wrongOrder),
                               number(t.maxPenetrationMm),
                               number(t.maxSlipMm)});
        const Questionnaire* a = t.questionnaire ? &*t.questionnaire : nullptr;
        for (int v : {a ? a->comprehensibility : -1, a ? a->complexity : -1, a ? a->stability : -1,
                      a ? a->similarity : -1})
            row.push_back(a ? integer(v) : Cell());
        if (!pseudo) {
            row.push_back(a ? text(a->comment) : Cell());
            row.push_back(text(t.workstation));
        }
        row.insert(row.end(), {a ? text(a->answeredAt) : Cell(), text(t.appVersion),
                               text(t.input.format), text(pseudo ? "" : t.input.description)});
        tr.rows.push_back(std::move(row));
        for (const StepRecord& s : t.steps) {
            st.rows.push_back({text(t.id), integer(s.index), text(s.step), integer(s.done ? 1 : 0),
                               s.availableAt >= 0.0 ? number(s.availableAt) : Cell(),
                               s.done ? number(s.doneAt) : Cell(), integer(s.wrongOrder),
                               optional(s.torqueNm), optional(s.turns),
                               s.torqueNm ? integer(s.overTorque ? 1 : 0) : Cell()});
        }
        for (const EventRecord& e : t.events) {
            ev.rows.push_back({text(t.id), integer(e.seq), number(e.time), text(e.kind),
                               text(e.step), text(e.part), text(e.detail)});
        }
    }
    return {tr, st, ev, summaryTable(summarise(trials))};
}

std::string toCsv(const Table& table, CsvCells cells) {
    std::string out;
    const auto field = [&](const std::string& v) {
        const bool quote = v.find_first_of(",\"\r\n") != std::string::npos ||
                           (!v.empty() && (v.front() == ' ' || v.back() == ' '));
        if (!quote) {
            out += v;
            return;
        }
        out += '"';
        for (char c : v) {
            if (c == '"') out += '"';
            out += c;
        }
        out += '"';
    };
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
        if (i) out += ',';
        field(table.columns[i]);
    }
    out += "\r\n";
    for (const auto& row : table.rows) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            if (i) out += ',';
            std::string text = cellText(row[i]);
            // a text a spreadsheet would run as a formula gets a leading apostrophe (numbers,
            // negative ones too, are numbers and stay as they are)
            if (cells == CsvCells::Safe && std::holds_alternative<std::string>(row[i]) &&
                formulaLike(text)) {
                text.insert(text.begin(), '\'');
            }
            field(text);
        }
        out += "\r\n";
    }
    return out;
}

bool formulaLike(const std::string& text) {
    return !text.empty() && std::string_view("=+-@\t\r").find(text.front()) != std::string::npos;
}

std::string toJson(const Table& table) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& row : table.rows) {
        nlohmann::json o = nlohmann::json::object();
        for (std::size_t i = 0; i < row.size() && i < table.columns.size(); ++i)
            o[table.columns[i]] = cellJson(row[i]);
        out.push_back(std::move(o));
    }
    return out.dump(2) + "\n";
}

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
    std::vector<std::vector<std::string>> rows;
    std::vector<std::string> row;
    std::string field;
    int line = 1;
    std::size_t i = 0;
    bool any = false;  // the current record has begun
    const auto endField = [&] {
        row.push_back(std::move(field));
        field.clear();
    };
    const auto endRecord = [&] {
        endField();
        rows.push_back(std::move(row));
        row.clear();
        any = false;
    };
    while (i < text.size()) {
        const char c = text[i];
        if (c == '"' && field.empty()) {
            const int opened = line;
            ++i;
            for (;;) {
                if (i >= text.size())
                    throw std::runtime_error("CSV line " + std::to_string(opened) +
                                             ": a quoted field is not closed");
                if (text[i] == '"') {
                    if (i + 1 < text.size() && text[i + 1] == '"') {
                        field += '"';
                        i += 2;
                        continue;
                    }
                    ++i;
                    break;
                }
                if (text[i] == '\n') ++line;
                field += text[i++];
            }
            any = true;
            if (i < text.size() && text[i] != ',' && text[i] != '\r' && text[i] != '\n')
                throw std::runtime_error("CSV line " + std::to_string(line) +
                                         ": a character after a closing quote");
            continue;
        }
        if (c == ',') {
            endField();
            any = true;
            ++i;
        } else if (c == '\r' || c == '\n') {
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
            ++i;
            ++line;
            endRecord();
        } else {
            field += c;
            any = true;
            ++i;
        }
    }
    if (any || !field.empty() || !row.empty()) endRecord();
    return rows;
}

ExportFormat exportFormatFromName(const std::string& name) {
    if (name == "csv") return ExportFormat::Csv;
    if (name == "json") return ExportFormat::Json;
    throw std::invalid_argument("unknown export format '" + name + "' (csv or json)");
}

ExportResult exportRecords(Records& records, const Viewer& viewer, const std::string& dir,
                           ExportFormat format, bool pseudonymise, CsvCells cells) {
    if (!viewer.isTrainer()) throw AccessDenied("only a trainer may export");
    const std::vector<Trainee> trainees = records.allTrainees(viewer);
    const std::vector<TrialRecord> trials = records.trials(viewer);
    ExportOptions options;
    options.pseudonymise = pseudonymise;
    if (pseudonymise) options.salt = records.pseudonymSalt(viewer);
    const std::vector<Table> tables = exportTables(trials, trainees, options);

    if (!QDir().mkpath(q(dir))) throw std::runtime_error("export: cannot create the folder " + dir);
    const QDir out(q(dir));
    ExportResult result;
    result.trials = static_cast<int>(trials.size());
    std::map<std::string, bool> seen;
    for (const TrialRecord& t : trials)
        seen[t.traineeId] = true;
    result.trainees = static_cast<int>(seen.size());
    nlohmann::json files = nlohmann::json::array();
    for (const Table& t : tables) {
        const std::string file = t.name + (format == ExportFormat::Csv ? ".csv" : ".json");
        writeWhole("export", out.filePath(q(file)),
                   format == ExportFormat::Csv ? toCsv(t, cells) : toJson(t));
        result.files.push_back(out.filePath(q(file)).toStdString());
        files.push_back({{"file", file}, {"rows", t.rows.size()}, {"columns", t.columns}});
    }
    const nlohmann::json meta{
        {"exported_at", utcNow()},
        {"exported_by", pseudonymise ? "" : viewer.trainerName()},
        {"app_version", appVersion()},
        {"database", records.url().redacted()},
        {"schema_version", records.schemaVersion()},
        {"pseudonymised", pseudonymise},
        {"csv_formulas_neutralised", format == ExportFormat::Csv && cells == CsvCells::Safe},
        {"trials", result.trials},
        {"trainees", result.trainees},
        {"files", files},
        {"notes",
         "completion_time is of the successful trials; standard deviations are of the sample "
         "(n - 1); questionnaire items are 0-10 and come only from trainees who answered"}};
    writeWhole("export", out.filePath("export.json"), meta.dump(2) + "\n");
    result.files.push_back(out.filePath("export.json").toStdString());
    return result;
}

void writeFileWhole(const char* what, const std::string& path, const std::string& content) {
    writeWhole(what, q(path), content);
}

}  // namespace handson::records
