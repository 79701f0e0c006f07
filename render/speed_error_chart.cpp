#include "speed_error_chart.hpp"

#include <fmt/format.h>
#include <vtkAxis.h>
#include <vtkChartXY.h>
#include <vtkPlotPoints.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkVariant.h>

#include <algorithm>
#include <limits>

#include "core/error.hpp"
#include "planar_figure.hpp"

namespace conepen::render {

ChartImage render_speed_error_chart(const SpeedErrorPlot& plot, const std::filesystem::path& png) {
    auto chart =
        make_chart(plot.title, "wall time (s)", plot.error_title, true, plot.log_error, plot.height);
    chart->SetShowLegend(false);  // every point carries its own label
    std::vector<double> t, e;
    std::vector<std::string> labels;
    for (const auto& p : plot.points) {
        if (!(p.wall_time > 0.0) || !std::isfinite(p.wall_time) || !std::isfinite(p.error)) {
            continue;
        }
        if (plot.log_error && !(p.error > 0.0)) continue;
        t.push_back(p.wall_time);
        e.push_back(p.error);
        labels.push_back(p.label);
    }
    if (t.empty()) {
        throw InputError(
            {"", 0, "speed_error_plot.points"}, fmt::format("{} points", plot.points.size()),
            "no point with a positive wall time and a finite error", "wall_time > 0 s");
    }
    auto* dots = vtkPlotPoints::SafeDownCast(chart->AddPlot(vtkChart::POINTS));
    dots->SetInputData(xy_table("error", t, e, 1.0, 1.0, true, plot.log_error), 0, 1);
    dots->SetColor(static_cast<unsigned char>(255 * material_colour(0)[0]),
                   static_cast<unsigned char>(255 * material_colour(0)[1]),
                   static_cast<unsigned char>(255 * material_colour(0)[2]), 255);
    dots->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    dots->SetMarkerSize(static_cast<float>(std::max(8.0, plot.height / 60.0)));
    const auto [t_lo, t_hi] = std::minmax_element(t.begin(), t.end());
    const auto [e_lo, e_hi] = std::minmax_element(e.begin(), e.end());
    set_range(*chart->GetAxis(vtkAxis::BOTTOM), *t_lo, *t_hi * 1.0, true);
    vtkAxis* e_axis = chart->GetAxis(vtkAxis::LEFT);
    if (plot.log_error) {
        set_range(*e_axis, *e_lo, *e_hi, true);
    } else {
        // From 0 (or the lowest error, if negative) to 10 % above the highest, room for labels.
        const double e_min = std::min(0.0, *e_lo);
        const double e_max = *e_hi > e_min ? *e_hi + 0.1 * (*e_hi - e_min) : e_min + 1.0;
        e_axis->SetBehavior(vtkAxis::FIXED);
        e_axis->SetUnscaledRange(e_min, e_max);
    }

    const double font = font_px(plot.height, 0.022);  // [px]
    const LayoutHook labels_at_points = [&](vtkChartXY&, vtkRenderer& renderer,
                                            const ChartMapping& m) {
        for (std::size_t i = 0; i < t.size(); ++i) {
            if (labels[i].empty()) continue;
            auto text = vtkSmartPointer<vtkTextActor>::New();
            text->SetInput(labels[i].c_str());
            vtkTextProperty* p = text->GetTextProperty();
            p->SetFontFamilyToArial();
            p->SetFontSize(static_cast<int>(std::lround(font)));
            p->SetColor(0.0, 0.0, 0.0);
            p->ShadowOff();
            p->BoldOff();
            // Labels right of the point, or left of it in the right quarter of the plot.
            const double col = m.column(t[i]);
            const bool left = col > m.box[0] + 0.75 * (m.box[2] - m.box[0]);
            p->SetJustification(left ? VTK_TEXT_RIGHT : VTK_TEXT_LEFT);
            p->SetVerticalJustificationToCentered();
            const double offset = 0.9 * font;  // [px], clear of the marker
            text->SetDisplayPosition(static_cast<int>(col + (left ? -offset : offset)),
                                     static_cast<int>(m.row(e[i])));
            renderer.AddActor2D(text);
        }
        return true;
    };
    return render_chart(*chart, plot.width, plot.height, png, "speed-error chart",
                        labels_at_points);
}

}  // namespace conepen::render
