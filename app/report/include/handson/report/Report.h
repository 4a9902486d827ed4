#pragma once
// The experiment's report: an HTML page (index.html) with the summary tables per scene, task and
// method, bar charts with error bars (one standard deviation) rendered with VTK's charts to PNG,
// summary.json with the exact numbers, and the trials as CSV. It says how it was produced.
// VTK renders only with an X server here (DESIGN.md §5): without $DISPLAY, an Xvfb of its own is
// started for the charts; without Xvfb the page is written without charts and says so.
// Its own library (handson::report), so that the records (database, export, accounts) need
// neither VTK nor an X server.

#include <handson/records/Records.h>

#include <string>
#include <vector>

namespace handson::report {

using records::Trainee;
using records::TrialRecord;

struct ReportInfo {
    std::string command;  ///< the command line that produced it (written with secrets redacted)
    std::vector<Trainee> trainees;  ///< the trials' trainees: their names go into trials.csv
    unsigned seed = 0;
    std::string plan;         ///< "2 trainees x 1 trial x workbench/place-all x ours, ..."
    std::string database;     ///< redacted URL
    std::string version;      ///< the program's
    std::string generatedAt;  ///< ISO 8601 UTC; now when empty
};

struct ReportResult {
    std::vector<std::string> files;
    bool charts = false;
    std::string chartsNote;  ///< why there are no charts, when there are none
};

/// The metrics charted, one PNG each: charts/NAME.png.
std::vector<std::string> reportChartNames();

/// Writes the report of `trials` into `dir` (created). Throws std::runtime_error when a file
/// cannot be written.
ReportResult writeReport(const std::string& dir, const std::vector<TrialRecord>& trials,
                         const ReportInfo& info);

}  // namespace handson::report
