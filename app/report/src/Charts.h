#pragma once
// Bar charts with error bars, drawn offscreen with VTK's charts into PNG files. Private to the
// report library; VTK's headers stay in Charts.cpp.

#include <string>
#include <vector>

namespace handson::report {

struct ChartBar {
    std::string label;  ///< under the bar
    int colour = 0;     ///< 0..3: ours, physics, gesture, controller; 4: other
    double value = 0.0;
    double error = 0.0;    ///< half the error bar; 0: none
    bool missing = false;  ///< nothing to show (no bar, the label says "n/a")
};

struct ChartSpec {
    std::string title;
    std::string yTitle;
    std::vector<ChartBar> bars;
    std::vector<int> groupStarts;  ///< indices of bars that begin a group (a gap before them)
    int width = 1100, height = 620;
};

/// Renders the charts (one render window for all: DESIGN.md §5). Throws std::runtime_error when
/// a PNG cannot be written.
void renderCharts(const std::vector<std::pair<ChartSpec, std::string>>& charts);

}  // namespace handson::report
