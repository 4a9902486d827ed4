#pragma once
// The paper's Fig. 5 as the report draws it (charts/fig5.svg): for each task a row of three
// panels, completion time, frame rate and success rate per method, bars with error bars (one
// sample standard deviation; for the success rate its Wilson 95 % interval), the paper's
// colours (ours blue, the controller orange, gesture binding grey). Plain SVG, no VTK: every bar
// carries its numbers (data-task, data-method, data-metric, data-value, data-low, data-high), so
// a reader or a test can check it against summary.json.

#include <handson/records/Export.h>

#include <string>
#include <vector>

namespace handson::report {

std::string figure5Svg(const std::vector<records::SummaryRow>& rows);

/// The paper's colour of a method (an ablation "ours+x" a lighter blue).
std::string figure5Colour(const std::string& method);

}  // namespace handson::report
