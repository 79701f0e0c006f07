#include "deviation_chart.hpp"

#include <fmt/format.h>
#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <algorithm>
#include <limits>

#include "core/error.hpp"
#include "core/units.hpp"

namespace conepen::render {

ChartImage render_deviation_chart(const DeviationPlot& plot, const std::filesystem::path& png) {
    constexpr double kDeg = 180.0 / kPi;  // [deg/rad]
    auto chart = make_chart(plot.title, "Theta (deg)", "D_MALT (hollow), D_TS (solid)", false, true,
                            plot.height);
    const double marker = std::max(8.0, plot.height / 55.0);  // [px]
    constexpr int kShapes[4] = {vtkPlotPoints::CIRCLE, vtkPlotPoints::SQUARE,
                                vtkPlotPoints::DIAMOND, vtkPlotPoints::CIRCLE};
    double y_lo = std::numeric_limits<double>::infinity(), y_hi = 0.0;
    std::size_t points = 0;
    const auto add_points = [&](const std::string& name, const std::vector<double>& theta,
                                const std::vector<double>& d, const Rgb& colour, int shape,
                                double size, bool in_legend, const std::string& label) {
        auto table = xy_table(name, theta, d, kDeg, 1.0, false, true);
        for (vtkIdType i = 0; i < table->GetNumberOfRows(); ++i) {
            y_lo = std::min(y_lo, table->GetValue(i, 1).ToDouble());
            y_hi = std::max(y_hi, table->GetValue(i, 1).ToDouble());
        }
        points += table->GetNumberOfRows();
        auto* p = vtkPlotPoints::SafeDownCast(chart->AddPlot(vtkChart::POINTS));
        p->SetInputData(table, 0, 1);
        p->SetColor(static_cast<unsigned char>(255 * colour[0]),
                    static_cast<unsigned char>(255 * colour[1]),
                    static_cast<unsigned char>(255 * colour[2]), 255);
        p->SetMarkerStyle(shape);
        p->SetMarkerSize(static_cast<float>(size));
        p->SetLabel(label);
        p->SetLegendVisibility(in_legend);
    };
    for (std::size_t m = 0; m < plot.materials.size(); ++m) {
        const DeviationSeries& s = plot.materials[m];
        if (s.d_malt.size() != s.theta.size() || s.d_ts.size() != s.theta.size()) {
            throw InputError({"", 0, fmt::format("deviation_plot.materials[{}]", m)},
                             fmt::format("{} angles, {} D_MALT, {} D_TS", s.theta.size(),
                                         s.d_malt.size(), s.d_ts.size()),
                             "series arrays differ in length", "one D_MALT and one D_TS per angle");
        }
        const std::size_t c = s.colour_index >= 0 ? static_cast<std::size_t>(s.colour_index) : m;
        const Rgb colour = material_colour(c);
        const int shape = kShapes[c % 4];
        // Hollow marker: the marker in colour with a smaller white one on top.
        add_points(s.material + " D_MALT", s.theta, s.d_malt, colour, shape, marker, false, "");
        add_points(s.material + " D_MALT hole", s.theta, s.d_malt, {1.0, 1.0, 1.0}, shape,
                   0.55 * marker, false, "");
        add_points(s.material + " D_TS", s.theta, s.d_ts, colour, shape, marker, true, s.material);
    }
    if (points == 0) {
        throw InputError({"", 0, "deviation_plot.materials"}, "no positive D", "nothing to plot",
                         "D_MALT or D_TS > 0");
    }
    // The reference D = 1 across the Θ range.
    auto line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(xy_table("D = 1", {0.0, 90.0 / kDeg}, {1.0, 1.0}, kDeg, 1.0, false, true), 0,
                       1);
    style_line(*line, {0.45, 0.45, 0.45}, std::max(2.0, plot.height / 500.0), true);
    line->SetLabel("D = 1");
    line->SetLegendVisibility(true);

    vtkAxis* x = chart->GetAxis(vtkAxis::BOTTOM);
    x->SetBehavior(vtkAxis::FIXED);
    x->SetUnscaledRange(0.0, 90.0);
    auto ticks = vtkSmartPointer<vtkDoubleArray>::New();
    for (double t = 0.0; t <= 90.0; t += 15.0) ticks->InsertNextValue(t);
    x->SetCustomTickPositions(ticks);
    set_range(*chart->GetAxis(vtkAxis::LEFT), std::min(y_lo, 1.0), std::max(y_hi, 1.0), true);
    return render_chart(*chart, plot.width, plot.height, png, "deviation chart");
}

}  // namespace conepen::render
