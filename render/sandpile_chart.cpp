#include "sandpile_chart.hpp"

#include <fmt/format.h>
#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkPlotPoints.h>
#include <vtkTable.h>
#include <vtkVariant.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"

namespace conepen::render {

namespace {

// The 1, 2 or 5 x 10^k nearest above `at_least`.
double tick_step(double at_least) {
    const double decade = std::pow(10.0, std::floor(std::log10(at_least)));
    for (double m : {1.0, 2.0, 5.0})
        if (m * decade >= at_least) return m * decade;
    return 10.0 * decade;
}

}  // namespace

ChartImage render_sandpile_chart(const SandpilePlot& plot, const std::filesystem::path& png) {
    constexpr double kMm = 1e3;  // [mm/m]
    auto chart = make_chart(plot.title, plot.x_title, "h (mm)", false, false, plot.height);
    double lo[2] = {std::numeric_limits<double>::infinity(),
                    std::numeric_limits<double>::infinity()};
    double hi[2] = {-lo[0], -lo[1]};
    const auto extend = [&](vtkTable* t) {
        for (vtkIdType i = 0; i < t->GetNumberOfRows(); ++i) {
            for (int c = 0; c < 2; ++c) {
                lo[c] = std::min(lo[c], t->GetValue(i, c).ToDouble());
                hi[c] = std::max(hi[c], t->GetValue(i, c).ToDouble());
            }
        }
        return t->GetNumberOfRows();
    };
    std::size_t points = 0;
    for (std::size_t k = 0; k < plot.profiles.size(); ++k) {
        const SandpileProfile& p = plot.profiles[k];
        if (p.x.size() != p.h.size()) {
            throw InputError({"", 0, fmt::format("sandpile_plot.profiles[{}]", k)},
                             fmt::format("{} x, {} h", p.x.size(), p.h.size()),
                             "profile arrays differ in length", "one h per x");
        }
        auto table = xy_table(p.label + " profile", p.x, p.h, kMm, kMm, false, false);
        points += extend(table);
        auto* dots = vtkPlotPoints::SafeDownCast(chart->AddPlot(vtkChart::POINTS));
        dots->SetInputData(table, 0, 1);
        const Rgb c = material_colour(k);
        dots->SetColor(static_cast<unsigned char>(255 * c[0]),
                       static_cast<unsigned char>(255 * c[1]),
                       static_cast<unsigned char>(255 * c[2]), 255);
        dots->SetMarkerStyle(vtkPlotPoints::CIRCLE);
        dots->SetMarkerSize(static_cast<float>(std::max(5.0, plot.height / 120.0)));
        dots->SetLabel(p.label);
    }
    if (points == 0) {
        throw InputError({"", 0, "sandpile_plot.profiles"}, "no points", "nothing to plot",
                         "at least one profile point");
    }
    for (std::size_t k = 0; k < plot.fits.size(); ++k) {
        const FittedLine& f = plot.fits[k];
        auto table = xy_table(fmt::format("{} #{}", f.label, k), {f.x_from, f.x_to},
                              {f.slope * f.x_from + f.intercept, f.slope * f.x_to + f.intercept},
                              kMm, kMm, false, false);
        extend(table);
        vtkPlot* line = chart->AddPlot(vtkChart::LINE);
        line->SetInputData(table, 0, 1);
        style_line(*line, {0.0, 0.0, 0.0}, std::max(2.0, plot.height / 350.0), false);
        line->SetLabel(f.label);
        // One legend row per distinct label.
        bool seen = false;
        for (std::size_t j = 0; j < k; ++j) seen = seen || plot.fits[j].label == f.label;
        line->SetLegendVisibility(!seen);
    }
    // 1:1 aspect: the plot area is fixed (see render_chart) at 0.845 W x 0.78 H px; give both
    // axes the same mm per pixel, widening whichever range is the tighter fit.
    const double box_w = 0.845 * plot.width, box_h = 0.78 * plot.height;  // [px]
    const double span_x = std::max(hi[0] - lo[0], 1e-3) * 1.1;            // [mm]
    const double span_h = std::max(hi[1] - lo[1], 1e-3) * 1.1;            // [mm]
    const double mm_per_px = std::max(span_x / box_w, span_h / box_h);
    // x centred on the data; h from just below the lowest point (the ground) upwards.
    const double cx = 0.5 * (lo[0] + hi[0]);  // [mm]
    const double h0 = lo[1] - 0.05 * span_h;  // [mm]
    vtkAxis* x_axis = chart->GetAxis(vtkAxis::BOTTOM);
    x_axis->SetBehavior(vtkAxis::FIXED);
    x_axis->SetUnscaledRange(cx - 0.5 * box_w * mm_per_px, cx + 0.5 * box_w * mm_per_px);
    vtkAxis* h_axis = chart->GetAxis(vtkAxis::LEFT);
    h_axis->SetBehavior(vtkAxis::FIXED);
    h_axis->SetUnscaledRange(h0, h0 + box_h * mm_per_px);
    // One tick step for both axes (1, 2 or 5 x 10^k mm, about 8 ticks across the wider one):
    // VTK's own choice crowds the labels of a wide axis into each other.
    const double step = tick_step(std::max(box_w, box_h) * mm_per_px / 8.0);  // [mm]
    for (vtkAxis* axis : {x_axis, h_axis}) {
        auto ticks = vtkSmartPointer<vtkDoubleArray>::New();
        for (double t = std::ceil(axis->GetUnscaledMinimum() / step) * step;
             t <= axis->GetUnscaledMaximum(); t += step)
            ticks->InsertNextValue(std::abs(t) < 1e-9 * step ? 0.0 : t);
        axis->SetCustomTickPositions(ticks);
    }
    return render_chart(*chart, plot.width, plot.height, png, "sandpile chart");
}

}  // namespace conepen::render
