#include "Charts.h"

#include <handson/snapshot/WindowPng.h>

#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkDoubleArray.h>
#include <vtkIntArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPen.h>
#include <vtkPlotBar.h>
#include <vtkPlotLine.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace handson::report {
namespace {

// the methods' colours (ours first), colour-blind safe (Okabe-Ito)
constexpr double kColours[5][3] = {{0.000, 0.447, 0.698},
                                   {0.902, 0.624, 0.000},
                                   {0.000, 0.620, 0.451},
                                   {0.800, 0.475, 0.655},
                                   {0.500, 0.500, 0.500}};

}  // namespace

void renderCharts(const std::vector<std::pair<ChartSpec, std::string>>& charts) {
    if (charts.empty()) return;
    vtkNew<vtkContextView> view;
    vtkRenderWindow* window = view->GetRenderWindow();
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);

    vtkNew<vtkLookupTable> lut;
    lut->SetNumberOfTableValues(5);
    for (int i = 0; i < 5; ++i)
        lut->SetTableValue(i, kColours[i][0], kColours[i][1], kColours[i][2], 1.0);
    lut->SetRange(0.0, 4.0);
    lut->Build();

    for (const auto& [spec, file] : charts) {
        window->SetSize(spec.width, spec.height);
        view->GetScene()->ClearItems();
        vtkNew<vtkChartXY> chart;
        view->GetScene()->AddItem(chart);
        chart->SetTitle(spec.title);
        chart->GetTitleProperties()->SetFontSize(18);
        chart->GetTitleProperties()->SetBold(true);
        chart->SetShowLegend(false);
        chart->SetBarWidthFraction(0.75f);

        // x: one slot a bar, a blank slot between groups
        std::vector<double> xs;
        double x = 0.0;
        for (std::size_t i = 0; i < spec.bars.size(); ++i) {
            if (i > 0 && std::find(spec.groupStarts.begin(), spec.groupStarts.end(),
                                   static_cast<int>(i)) != spec.groupStarts.end())
                x += 1.0;
            xs.push_back(x);
            x += 1.0;
        }

        vtkNew<vtkTable> table;
        vtkNew<vtkDoubleArray> xa, ya;
        vtkNew<vtkIntArray> colour;
        xa->SetName("x");
        ya->SetName("value");
        colour->SetName("method");
        table->AddColumn(xa);
        table->AddColumn(ya);
        table->AddColumn(colour);
        // every slot a row, gaps and missing values as zero-height bars: VTK sizes the bars
        // from the spacing of the first two x values
        double top = 0.0;
        int shown = 0;
        for (const ChartBar& b : spec.bars) {
            if (b.missing) continue;
            ++shown;
            top = std::max(top, b.value + b.error);
        }
        const int slotCount = static_cast<int>(std::lround(x));
        table->SetNumberOfRows(slotCount);
        for (int s = 0; s < slotCount; ++s) {
            table->SetValue(s, 0, vtkVariant(static_cast<double>(s)));
            table->SetValue(s, 1, vtkVariant(0.0));
            table->SetValue(s, 2, vtkVariant(4));
        }
        for (std::size_t i = 0; i < spec.bars.size(); ++i) {
            const ChartBar& b = spec.bars[i];
            if (b.missing) continue;
            const auto s = static_cast<vtkIdType>(std::lround(xs[i]));
            table->SetValue(s, 1, vtkVariant(b.value));
            table->SetValue(s, 2, vtkVariant(std::clamp(b.colour, 0, 4)));
        }
        if (shown > 0) {
            vtkPlotBar* bars = vtkPlotBar::SafeDownCast(chart->AddPlot(vtkChart::BAR));
            bars->SetInputData(table, 0, 1);
            bars->SetLookupTable(lut);
            bars->ScalarVisibilityOn();
            bars->SelectColorArray("method");
        }
        // error bars: a line from value - error to value + error, with caps
        for (std::size_t i = 0; i < spec.bars.size(); ++i) {
            const ChartBar& b = spec.bars[i];
            if (b.missing || !(b.error > 0.0)) continue;
            const double lo = std::max(0.0, b.value - b.error), hi = b.value + b.error;
            const double pts[3][4] = {{xs[i], lo, xs[i], hi},
                                      {xs[i] - 0.15, lo, xs[i] + 0.15, lo},
                                      {xs[i] - 0.15, hi, xs[i] + 0.15, hi}};
            for (const auto& p : pts) {
                vtkNew<vtkTable> seg;
                vtkNew<vtkDoubleArray> sx, sy;
                sx->SetName("x");
                sy->SetName("y");
                seg->AddColumn(sx);
                seg->AddColumn(sy);
                seg->SetNumberOfRows(2);
                seg->SetValue(0, 0, vtkVariant(p[0]));
                seg->SetValue(0, 1, vtkVariant(p[1]));
                seg->SetValue(1, 0, vtkVariant(p[2]));
                seg->SetValue(1, 1, vtkVariant(p[3]));
                vtkPlot* line = chart->AddPlot(vtkChart::LINE);
                line->SetInputData(seg, 0, 1);
                line->SetColor(0, 0, 0, 255);
                line->SetWidth(1.5f);
            }
        }

        vtkAxis* bottom = chart->GetAxis(vtkAxis::BOTTOM);
        vtkNew<vtkDoubleArray> ticks;
        vtkNew<vtkStringArray> labels;
        for (std::size_t i = 0; i < spec.bars.size(); ++i) {
            ticks->InsertNextValue(xs[i]);
            labels->InsertNextValue(spec.bars[i].label + (spec.bars[i].missing ? " (n/a)" : ""));
        }
        bottom->SetCustomTickPositions(ticks, labels);
        bottom->SetBehavior(vtkAxis::FIXED);
        bottom->SetRange(-0.7, x - 0.3);
        bottom->SetTitle("");
        bottom->GetLabelProperties()->SetOrientation(90.0);
        bottom->GetLabelProperties()->SetJustificationToRight();
        bottom->GetLabelProperties()->SetVerticalJustificationToCentered();
        bottom->GetLabelProperties()->SetFontSize(12);
        bottom->SetGridVisible(false);
        vtkAxis* left = chart->GetAxis(vtkAxis::LEFT);
        left->SetTitle(spec.yTitle);
        left->SetBehavior(vtkAxis::FIXED);
        left->SetRange(0.0, top > 0.0 ? top * 1.12 : 1.0);
        left->GetTitleProperties()->SetFontSize(14);
        left->GetLabelProperties()->SetFontSize(12);

        window->Render();
        writeWindowPng(window, file, "report: the chart");
    }
}

}  // namespace handson::report
