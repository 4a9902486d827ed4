#include "Figure5.h"
#include "Text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace handson::report {
namespace {

using records::SummaryRow;

constexpr double kPanelWidth = 300.0, kPanelHeight = 210.0;  // the plot area
constexpr double kLeft = 60.0, kGap = 50.0, kTop = 86.0, kRowGap = 70.0;

// A round axis top at or above `v`: 1, 2, 2.5 or 5 times a power of ten.
double niceTop(double v) {
    if (!(v > 0.0)) return 1.0;
    const double p = std::pow(10.0, std::floor(std::log10(v)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        if (m * p >= v * (1.0 - 1e-12)) return m * p;
    }
    return 10.0 * p;
}

struct Bar {
    std::string method;
    bool missing = true;
    double value = 0.0, low = 0.0, high = 0.0;
};

struct Panel {
    const char* metric;
    const char* title;
    const char* unit;
};
constexpr Panel kPanels[] = {{"completion_time", "Completion time", "s"},
                             {"frame_rate", "Frame rate", "Hz"},
                             {"success_rate", "Success rate", "%"}};

Bar barOf(const SummaryRow& r, std::size_t panel) {
    Bar b;
    b.method = r.method;
    const records::Stat& s = panel == 0 ? r.completionTime : panel == 1 ? r.frameRate : r.success;
    if (!s.mean) return b;
    b.missing = false;
    if (panel == 2) {
        b.value = 100.0 * *s.mean;
        b.low = 100.0 * r.successLow;
        b.high = 100.0 * r.successHigh;
    } else {
        b.value = *s.mean;
        const double sd = s.sd.value_or(0.0);
        b.low = b.value - sd;
        b.high = b.value + sd;
    }
    return b;
}

}  // namespace

std::string figure5Colour(const std::string& method) {
    if (method == "ours") return "#1f77b4";
    if (method == "controller") return "#ff7f0e";
    if (method == "gesture") return "#8c8c8c";
    if (method == "physics") return "#2ca02c";
    if (method.rfind("ours+", 0) == 0) return "#9ecae1";
    return "#bcbd22";
}

std::string figure5Svg(const std::vector<SummaryRow>& rows) {
    // the rows of the figure: one per scene / task, in the summary's order
    std::vector<std::pair<std::string, std::vector<const SummaryRow*>>> tasks;
    for (const SummaryRow& r : rows) {
        const std::string key = r.scene + " / " + r.task;
        if (tasks.empty() || tasks.back().first != key) tasks.push_back({key, {}});
        tasks.back().second.push_back(&r);
    }
    std::vector<std::string> methods;  // the legend: every method, in first-seen order
    for (const SummaryRow& r : rows) {
        if (std::find(methods.begin(), methods.end(), r.method) == methods.end())
            methods.push_back(r.method);
    }
    const double width = kLeft + 3.0 * kPanelWidth + 2.0 * kGap + 70.0;
    const double height =
        kTop + static_cast<double>(tasks.size()) * (kPanelHeight + kRowGap) + 10.0;
    std::string svg =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg "
        "xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
        fixed(width, 0) + "\" height=\"" + fixed(height, 0) + "\" viewBox=\"0 0 " +
        fixed(width, 0) + " " + fixed(height, 0) +
        "\" font-family=\"sans-serif\" font-size=\"12\">\n"
        "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        "<text x=\"" +
        fixed(kLeft, 0) +
        "\" y=\"22\" font-size=\"15\" font-weight=\"bold\">Comparison of the "
        "methods (the layout of the paper's Fig. 5)</text>\n";
    // legend
    double lx = kLeft;
    for (const std::string& m : methods) {
        svg += "<rect x=\"" + fixed(lx, 1) + "\" y=\"34\" width=\"12\" height=\"12\" fill=\"" +
               figure5Colour(m) + "\"/><text x=\"" + fixed(lx + 16.0, 1) + "\" y=\"45\">" +
               html(m) + "</text>\n";
        lx += 24.0 + 7.5 * static_cast<double>(m.size());
    }
    svg += "<text x=\"" + fixed(width - 10.0, 0) +
           "\" y=\"45\" text-anchor=\"end\" fill=\"#555\">error bars: 1 SD; success: Wilson "
           "95 % CI</text>\n";
    for (std::size_t t = 0; t < tasks.size(); ++t) {
        const double y0 = kTop + static_cast<double>(t) * (kPanelHeight + kRowGap) + 24.0;
        svg += "<text x=\"" + fixed(kLeft - 50.0, 0) + "\" y=\"" + fixed(y0 - 26.0, 1) +
               "\" font-weight=\"bold\">" + html(tasks[t].first) + "</text>\n";
        for (std::size_t p = 0; p < 3; ++p) {
            const double x0 = kLeft + static_cast<double>(p) * (kPanelWidth + kGap);
            std::vector<Bar> bars;
            double top = 0.0;
            for (const SummaryRow* r : tasks[t].second) {
                bars.push_back(barOf(*r, p));
                if (!bars.back().missing)
                    top = std::max(top, std::max(bars.back().value, bars.back().high));
            }
            top = p == 2 ? 100.0 : niceTop(top);
            constexpr double kHeadroom = 16.0;  // over the axis top, for the values' labels
            const auto yOf = [&](double v) {
                return y0 + kPanelHeight -
                       (kPanelHeight - kHeadroom) * std::clamp(v / top, 0.0, 1.0);
            };
            svg += "<g class=\"panel\" data-task=\"" + html(tasks[t].first) + "\" data-metric=\"" +
                   kPanels[p].metric + "\" data-axis-top=\"" + fixed(top, 6) + "\">\n";
            svg += "<text x=\"" + fixed(x0 + 0.5 * kPanelWidth, 1) + "\" y=\"" +
                   fixed(y0 - 4.0, 1) + "\" text-anchor=\"middle\">" + kPanels[p].title + " (" +
                   kPanels[p].unit + ")</text>\n";
            for (int k = 0; k <= 4; ++k) {  // the axis and its ticks
                const double v = top * k / 4.0;
                const double y = yOf(v);
                svg += "<line x1=\"" + fixed(x0, 1) + "\" y1=\"" + fixed(y, 2) + "\" x2=\"" +
                       fixed(x0 + kPanelWidth, 1) + "\" y2=\"" + fixed(y, 2) +
                       "\" stroke=\"#e4e4e4\"/><text x=\"" + fixed(x0 - 4.0, 1) + "\" y=\"" +
                       fixed(y + 4.0, 2) + "\" text-anchor=\"end\" fill=\"#555\">" +
                       fixed(v, std::abs(v - std::round(v)) < 1e-9 ? 0 : 1) + "</text>\n";
            }
            svg += "<line x1=\"" + fixed(x0, 1) + "\" y1=\"" + fixed(y0 + 8.0, 1) + "\" x2=\"" +
                   fixed(x0, 1) + "\" y2=\"" + fixed(y0 + kPanelHeight, 1) +
                   "\" stroke=\"#333\"/><line x1=\"" + fixed(x0, 1) + "\" y1=\"" +
                   fixed(y0 + kPanelHeight, 1) + "\" x2=\"" + fixed(x0 + kPanelWidth, 1) +
                   "\" y2=\"" + fixed(y0 + kPanelHeight, 1) + "\" stroke=\"#333\"/>\n";
            const double slot =
                kPanelWidth / static_cast<double>(std::max<std::size_t>(1, bars.size()));
            const double w = std::min(46.0, 0.7 * slot);
            for (std::size_t b = 0; b < bars.size(); ++b) {
                const Bar& bar = bars[b];
                const double cx = x0 + slot * (static_cast<double>(b) + 0.5);
                svg +=
                    "<text x=\"" + fixed(cx, 1) + "\" y=\"" + fixed(y0 + kPanelHeight + 15.0, 1) +
                    "\" text-anchor=\"middle\" font-size=\"11\">" + html(bar.method) + "</text>\n";
                if (bar.missing) {
                    svg += "<text class=\"missing\" x=\"" + fixed(cx, 1) + "\" y=\"" +
                           fixed(y0 + kPanelHeight - 4.0, 1) +
                           "\" text-anchor=\"middle\" fill=\"#777\" data-method=\"" +
                           html(bar.method) + "\">n/a</text>\n";
                    continue;
                }
                const double yTop = yOf(bar.value);
                svg += "<rect class=\"bar\" data-task=\"" + html(tasks[t].first) +
                       "\" data-method=\"" + html(bar.method) + "\" data-metric=\"" +
                       kPanels[p].metric + "\" data-value=\"" + fixed(bar.value, 6) +
                       "\" data-low=\"" + fixed(bar.low, 6) + "\" data-high=\"" +
                       fixed(bar.high, 6) + "\" x=\"" + fixed(cx - 0.5 * w, 2) + "\" y=\"" +
                       fixed(yTop, 3) + "\" width=\"" + fixed(w, 2) + "\" height=\"" +
                       fixed(y0 + kPanelHeight - yTop, 3) + "\" fill=\"" +
                       figure5Colour(bar.method) + "\"/>\n";
                const double yLow = yOf(bar.low), yHigh = yOf(bar.high);
                if (yLow - yHigh > 0.5) {
                    svg += "<path d=\"M" + fixed(cx, 2) + " " + fixed(yLow, 2) + "V" +
                           fixed(yHigh, 2) + "M" + fixed(cx - 6.0, 2) + " " + fixed(yLow, 2) + "H" +
                           fixed(cx + 6.0, 2) + "M" + fixed(cx - 6.0, 2) + " " + fixed(yHigh, 2) +
                           "H" + fixed(cx + 6.0, 2) + "\" stroke=\"#222\" fill=\"none\"/>\n";
                }
                svg += "<text x=\"" + fixed(cx, 1) + "\" y=\"" +
                       fixed(std::min(yTop, yHigh) - 4.0, 1) +
                       "\" text-anchor=\"middle\" font-size=\"10\" fill=\"#333\">" +
                       fixed(bar.value, p == 2 ? 0 : 1) + "</text>\n";
            }
            svg += "</g>\n";
        }
    }
    svg += "</svg>\n";
    return svg;
}

}  // namespace handson::report
