#pragma once
// What a trainer takes out of the records: trials, steps and events as tables (CSV or JSON),
// the summary per task and method (the paper's Table 1 and Figure 5 from our own data), and a
// pseudonymised form for sharing outside the company (trainee ids replaced by salted hashes,
// names, comments and workstation names left out).

#include <handson/records/Records.h>

#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace handson::records {

/// Writes `content` to `path` whole or not at all (a temporary file renamed into place). Throws
/// std::runtime_error "`what`: cannot write PATH: REASON". The export's and the report's writer.
void writeFileWhole(const char* what, const std::string& path, const std::string& content);

/// Mean and sample standard deviation (n - 1) of what was measured; sd is empty below 2 values
/// and mean below 1.
struct Stat {
    int n = 0;
    std::optional<double> mean, sd;
};
Stat statOf(const std::vector<double>& values);

constexpr std::array<const char*, 4> kQuestionnaireItems = {"comprehensibility", "complexity",
                                                            "stability", "similarity"};

struct SummaryRow {
    std::string scene, task, method;
    int n = 0;                          ///< trials
    int successes = 0;                  ///< of them
    Stat success;                       ///< of 1 (success) and 0: its mean is the success rate
    Stat completionTime;                ///< s, of the successful trials
    Stat frameRate;                     ///< Hz
    Stat drops, flings, wrongOrder;     ///< per trial
    Stat maxSlip, maxPenetration;       ///< mm
    std::array<Stat, 4> questionnaire;  ///< kQuestionnaireItems, of the trials answered
    /// what closed-loop trainees did, per trial (their trainee_* events): grasps made again, parts
    /// placed again, the seconds of the attempts that failed, and moves given up
    Stat regrasps, replacements, lostS, givenUp;
    Stat turnRegrasps, steps, rayGrabs;  ///< the motor model's: regrasps to turn, steps, rays
    Stat reaims;  ///< carries aimed anew for a part the grasp moved (trainee_reaim)
    /// Wilson's 95 % interval of the success rate (of 1)
    double successLow = 0.0, successHigh = 0.0;
};

/// Wilson's score interval for `successes` of `n` at 95 % (z = 1.96), of 1: {0, 0} for n = 0.
std::array<double, 2> wilsonInterval(int successes, int n);

/// The Wilcoxon signed-rank test of paired differences (zeros dropped, ties given mean ranks):
/// W+ (the sum of the positive differences' ranks), the two-sided p-value (exact for up to 20
/// pairs, else the normal approximation with tie and continuity corrections), and the effect
/// size r = z / sqrt(n) (the matched-pairs rank-biserial correlation for n <= 20 instead:
/// (W+ - W-) / (W+ + W-)). n counts the non-zero differences.
struct SignedRank {
    int n = 0;
    double wPlus = 0.0, wMinus = 0.0;
    double z = 0.0;
    double p = 1.0;
    double effect = 0.0;
    double medianDifference = 0.0;  ///< of all the pairs given, zeros included
};
SignedRank wilcoxonSignedRank(const std::vector<double>& differences);

/// For each scene, task and pair of methods: the completion times of the trials both methods'
/// trials succeeded in, paired by trainee and trial number (b - a), and their signed-rank test.
struct PairedComparison {
    std::string scene, task, a, b;
    int pairs = 0;  ///< trials both succeeded in
    SignedRank test;
};
std::vector<PairedComparison> pairedComparisons(const std::vector<TrialRecord>& trials);

/// One row per scene, task and method, in the order scene, task, then ours, physics, gesture,
/// controller (other methods after, by name).
std::vector<SummaryRow> summarise(const std::vector<TrialRecord>& trials);

/// The paper's Table 1: per method (in the order the trials first name them), each
/// questionnaire item over every answered trial with the method, all tasks together. Only real
/// trainees answer: a method with synthetic trials only has n = 0.
std::vector<std::pair<std::string, std::array<Stat, 4>>> questionnairePerMethod(
    const std::vector<TrialRecord>& trials);

/// A table as exported: named columns (units in the names), cells empty, text or numbers.
struct Table {
    using Cell = std::variant<std::monostate, std::string, double, long long>;
    std::string name;  ///< the file's stem: trials, steps, events, summary
    std::vector<std::string> columns;
    std::vector<std::vector<Cell>> rows;
};

struct ExportOptions {
    bool pseudonymise = false;
    std::string salt;  ///< the database's pseudonym salt (Records::pseudonymSalt)
};

/// The trainee's pseudonym: "p-" and 16 hex digits of HMAC-SHA256(salt, trainee id). The same
/// trainee gets the same pseudonym in every export of one database.
std::string pseudonym(const std::string& salt, const std::string& traineeId);

/// The trials, steps, events and summary tables of `trials`. `names` maps trainee id to name
/// (left out when pseudonymising).
std::vector<Table> exportTables(const std::vector<TrialRecord>& trials,
                                const std::vector<Trainee>& trainees, const ExportOptions& options);
Table summaryTable(const std::vector<SummaryRow>& rows);

/// How text cells that begin like a spreadsheet formula are written.
enum class CsvCells {
    Safe,  ///< a text beginning with = + - @ tab or CR gets a leading ' (no formula runs)
    Raw,   ///< exactly as stored
};
/// Whether a spreadsheet would take `text` for a formula (its first character is = + - @ tab CR).
bool formulaLike(const std::string& text);

/// RFC 4180: fields with commas, quotes, line breaks or edge spaces quoted, quotes doubled,
/// CRLF between records; numbers written so that they read back to the same doubles. Text
/// cells per `cells` (numbers are never changed).
std::string toCsv(const Table& table, CsvCells cells = CsvCells::Safe);
/// An array of objects, one per row, keys the column names.
std::string toJson(const Table& table);
/// Parses RFC 4180 CSV (the inverse of toCsv, as text). Throws std::runtime_error naming the
/// line of an unterminated quote or a stray character after a closing quote.
std::vector<std::vector<std::string>> parseCsv(const std::string& text);

enum class ExportFormat { Csv, Json };
ExportFormat exportFormatFromName(const std::string& name);  ///< "csv" or "json"

struct ExportResult {
    std::vector<std::string> files;
    int trials = 0;
    int trainees = 0;
};

/// Writes trials, steps, events, summary (and export.json saying what, when, from where) into
/// `dir`, each file replaced whole or not at all. Trainer only: AccessDenied otherwise.
ExportResult exportRecords(Records& records, const Viewer& viewer, const std::string& dir,
                           ExportFormat format, bool pseudonymise, CsvCells cells = CsvCells::Safe);

}  // namespace handson::records
