#include "speed_error_chart.hpp"

#include <fmt/format.h>
#include <vtkActor2D.h>
#include <vtkAxis.h>
#include <vtkCellArray.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkPlotPoints.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkVariant.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/error.hpp"
#include "label_placement.hpp"
#include "planar_figure.hpp"

namespace conepen::render {

namespace {

bool drawable(double wall_time, double error, bool log_error) {
    return wall_time > 0.0 && std::isfinite(wall_time) && std::isfinite(error) &&
           (!log_error || error > 0.0);
}

void add_markers(vtkChartXY& chart, const std::vector<double>& t, const std::vector<double>& e,
                 bool log_error, std::size_t colour, int style, float size,
                 const std::string& legend) {
    auto* dots = vtkPlotPoints::SafeDownCast(chart.AddPlot(vtkChart::POINTS));
    dots->SetInputData(xy_table("error", t, e, 1.0, 1.0, true, log_error), 0, 1);
    const Rgb c = material_colour(colour);
    dots->SetColor(static_cast<unsigned char>(255 * c[0]), static_cast<unsigned char>(255 * c[1]),
                   static_cast<unsigned char>(255 * c[2]), 255);
    dots->SetMarkerStyle(style);
    dots->SetMarkerSize(size);
    dots->SetLabel(legend);
}

// A vertical bar from `lo` to `hi` (display px) at column `col` with end caps, but none at the
// lower end when the axis cuts the bar there.
void add_bar(vtkRenderer& renderer, double col, double lo, double hi, double cap, bool lo_cut,
             const Rgb& colour, double width) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    for (auto [x, y] : {std::pair{col, lo},
                        {col, hi},
                        {col - cap, hi},
                        {col + cap, hi},
                        {col - cap, lo},
                        {col + cap, lo}})
        points->InsertNextPoint(x, y, 0.0);
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    for (vtkIdType k = 0; k < (lo_cut ? 4 : 6); k += 2) {
        const vtkIdType ids[2] = {k, k + 1};
        lines->InsertNextCell(2, ids);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetLines(lines);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
    mapper->SetInputData(poly);
    auto actor = vtkSmartPointer<vtkActor2D>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->GetProperty()->SetLineWidth(static_cast<float>(width));
    renderer.AddActor2D(actor);
}

}  // namespace

ChartImage render_speed_error_chart(const SpeedErrorPlot& plot, const std::filesystem::path& png) {
    auto chart = make_chart(plot.title, "wall time (s)", plot.error_title, true, plot.log_error,
                            plot.height);
    std::vector<double> t, e;
    std::vector<std::string> labels;
    for (const auto& p : plot.points) {
        if (!drawable(p.wall_time, p.error, plot.log_error)) continue;
        t.push_back(p.wall_time);
        e.push_back(p.error);
        labels.push_back(p.label);
    }
    std::vector<double> mt, me, mse;
    std::vector<std::string> mlabels;
    for (const auto& p : plot.means) {
        if (!drawable(p.wall_time, p.error, plot.log_error)) continue;
        mt.push_back(p.wall_time);
        me.push_back(p.error);
        mse.push_back(std::isfinite(p.standard_error) ? std::max(0.0, p.standard_error) : 0.0);
        mlabels.push_back(p.label);
    }
    if (t.empty() && mt.empty()) {
        throw InputError(
            {"", 0, "speed_error_plot.points"}, fmt::format("{} points", plot.points.size()),
            "no point with a positive wall time and a finite error", "wall_time > 0 s");
    }
    // Every marker carries its own label; a legend only tells the two kinds apart.
    chart->SetShowLegend(!mt.empty());
    // Top right, where the slowest and most accurate settings leave room.
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    const float size = static_cast<float>(std::max(8.0, plot.height / 60.0));
    if (!t.empty())
        add_markers(*chart, t, e, plot.log_error, 0, vtkPlotPoints::CIRCLE, size,
                    plot.points_legend);
    if (!mt.empty())
        add_markers(*chart, mt, me, plot.log_error, 1, vtkPlotPoints::SQUARE, 1.2f * size,
                    plot.means_legend);
    // The ranges hold every marker and the bars' ends; on a log axis a bar's lower end does
    // not stretch the axis (an end near 0 would take decades): the axis cuts the bar.
    std::vector<double> all_t = t, all_e = e;
    for (std::size_t k = 0; k < mt.size(); ++k) {
        all_t.push_back(mt[k]);
        all_e.push_back(me[k]);
        all_e.push_back(me[k] + mse[k]);
        if (!plot.log_error) all_e.push_back(me[k] - mse[k]);
    }
    const auto [t_lo, t_hi] = std::minmax_element(all_t.begin(), all_t.end());
    const auto [e_lo, e_hi] = std::minmax_element(all_e.begin(), all_e.end());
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
        // Labels beside their markers, the means' first, moved where two would overlap
        // (label_placement.hpp).
        std::vector<vtkSmartPointer<vtkTextActor>> texts;
        std::vector<LabelRequest> requests;
        std::vector<PixelBox> obstacles;  // every marker, then the means' bars
        auto request = [&](const std::string& what, double x, double y, double marker) {
            const double col = m.column(x), row = m.row(y), half = 0.5 * marker;
            obstacles.push_back({col - half, row - half, col + half, row + half});
            const int own = static_cast<int>(obstacles.size()) - 1;
            if (what.empty()) return;
            auto text = vtkSmartPointer<vtkTextActor>::New();
            text->SetInput(what.c_str());
            vtkTextProperty* p = text->GetTextProperty();
            p->SetFontFamilyToArial();
            p->SetFontSize(static_cast<int>(std::lround(font)));
            p->SetColor(0.0, 0.0, 0.0);
            p->ShadowOff();
            p->BoldOff();
            double bb[4] = {0, 0, 0, 0};
            text->GetBoundingBox(&renderer, bb);
            const double w = bb[1] > bb[0] ? bb[1] - bb[0] : 0.56 * font * what.size();
            const double h = bb[3] > bb[2] ? bb[3] - bb[2] : font;
            texts.push_back(text);
            requests.push_back({col, row, w, h, own});
        };
        for (std::size_t i = 0; i < mt.size(); ++i) request(mlabels[i], mt[i], me[i], 1.2 * size);
        for (std::size_t i = 0; i < t.size(); ++i) request(labels[i], t[i], e[i], size);
        // Each mean's bar of +- one standard error, drawn now and kept clear of the labels; on a
        // log axis the axis may cut its lower end.
        for (std::size_t i = 0; i < mt.size(); ++i) {
            if (!(mse[i] > 0.0)) continue;
            const double lo = me[i] - mse[i];
            const bool cut = plot.log_error && !(lo > m.y_min);
            const double col = m.column(mt[i]), lo_px = cut ? m.box[1] : m.row(lo),
                         hi_px = m.row(me[i] + mse[i]);
            add_bar(renderer, col, lo_px, hi_px, 0.5 * size, cut, material_colour(1),
                    std::max(2.0, plot.height / 500.0));
            const double half = 0.25 * size + 2.0;  // [px], the line with a margin
            obstacles.push_back({col - half, lo_px, col + half, hi_px});
        }
        const PixelBox plot_box{m.box[0], m.box[1], m.box[2], m.box[3]};
        const double gap = 0.9 * font;  // [px], clear of the marker
        const std::vector<PlacedLabel> placed = place_labels(requests, obstacles, plot_box, gap);
        for (std::size_t k = 0; k < texts.size(); ++k) {
            vtkTextProperty* p = texts[k]->GetTextProperty();
            const PixelBox& b = placed[k].box;
            // The text's anchor: its near edge, centred on the marker across.
            const LabelSide side = placed[k].side;
            const bool beside = side == LabelSide::right || side == LabelSide::left;
            const double x = side == LabelSide::right  ? b.x0
                             : side == LabelSide::left ? b.x1
                                                       : requests[k].x;
            const double y = beside ? requests[k].y : side == LabelSide::above ? b.y0 : b.y1;
            p->SetJustification(side == LabelSide::right  ? VTK_TEXT_LEFT
                                : side == LabelSide::left ? VTK_TEXT_RIGHT
                                                          : VTK_TEXT_CENTERED);
            p->SetVerticalJustification(beside                     ? VTK_TEXT_CENTERED
                                        : side == LabelSide::above ? VTK_TEXT_BOTTOM
                                                                   : VTK_TEXT_TOP);
            texts[k]->SetDisplayPosition(static_cast<int>(std::lround(x)),
                                         static_cast<int>(std::lround(y)));
            renderer.AddActor2D(texts[k]);
        }
        return true;
    };
    return render_chart(*chart, plot.width, plot.height, png, "speed-error chart",
                        labels_at_points);
}

}  // namespace conepen::render
