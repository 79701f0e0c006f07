#include "chart_canvas.hpp"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartLegend.h>
#include <vtkChartXY.h>
#include <vtkContextActor.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPen.h>
#include <vtkPlot.h>
#include <vtkRect.h>
#include <vtkRenderer.h>
#include <vtkTable.h>
#include <vtkTextProperty.h>
#include <vtkVector.h>

#include <algorithm>
#include <chrono>
#include <limits>

#include "core/error.hpp"
#include "gl_context.hpp"
#include "image.hpp"
#include "planar_figure.hpp"
#include "png_file.hpp"
#include "text_style.hpp"

namespace conepen::render {

namespace {

double scaled(double v, bool log) { return log ? std::log10(v) : v; }

ChartMapping read_mapping(vtkChartXY& chart) {
    vtkAxis* bottom = chart.GetAxis(vtkAxis::BOTTOM);
    vtkAxis* left = chart.GetAxis(vtkAxis::LEFT);
    ChartMapping m;
    m.log_x = bottom->GetLogScaleActive();
    m.log_y = left->GetLogScaleActive();
    m.x_min = bottom->GetUnscaledMinimum();
    m.x_max = bottom->GetUnscaledMaximum();
    m.y_min = left->GetUnscaledMinimum();
    m.y_max = left->GetUnscaledMaximum();
    m.box[0] = bottom->GetPoint1()[0];
    m.box[1] = bottom->GetPoint1()[1];
    m.box[2] = bottom->GetPoint2()[0];
    m.box[3] = left->GetPoint2()[1];
    return m;
}

}  // namespace

double ChartMapping::column(double x) const {
    const double a = scaled(x_min, log_x), b = scaled(x_max, log_x);
    return box[0] + (scaled(x, log_x) - a) / (b - a) * (box[2] - box[0]);
}

double ChartMapping::row(double y) const {
    const double a = scaled(y_min, log_y), b = scaled(y_max, log_y);
    return box[1] + (scaled(y, log_y) - a) / (b - a) * (box[3] - box[1]);
}

ChartImage render_chart(vtkChartXY& chart, int width, int height, const std::filesystem::path& png,
                        std::string_view what, const LayoutHook& on_layout) {
    const auto start = std::chrono::steady_clock::now();
    OffscreenWindow window(width, height);
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetBackground(1.0, 1.0, 1.0);
    window.window()->AddRenderer(renderer);
    // Fixed plot area, so that titles, tick labels and legends keep clear of the edges.
    chart.SetLayoutStrategy(vtkChart::AXES_TO_RECT);
    chart.SetSize(vtkRectf(0.115f * width, 0.115f * height, 0.845f * width, 0.78f * height));
    vtkChartLegend* legend = chart.GetLegend();
    if (legend->GetHorizontalAlignment() == vtkChartLegend::LEFT &&
        legend->GetVerticalAlignment() == vtkChartLegend::TOP) {
        // Inset the legend from the plot area's top-left corner by 1.5 % of the width. With
        // CUSTOM alignment the anchor is the legend's bottom-left corner; VTK stacks the rows
        // at (label size + padding) px each, plus one padding.
        int rows = 0;
        for (vtkIdType i = 0; i < chart.GetNumberOfPlots(); ++i) {
            vtkPlot* plot = chart.GetPlot(i);
            rows += plot->GetLegendVisibility() && !plot->GetLabel().empty();
        }
        const float inset = 0.015f * width;
        const float legend_h = static_cast<float>(
            rows * (legend->GetLabelSize() + legend->GetPadding()) + legend->GetPadding());
        legend->SetHorizontalAlignment(vtkChartLegend::CUSTOM);
        legend->SetVerticalAlignment(vtkChartLegend::CUSTOM);
        legend->SetPoint(vtkVector2f(0.115f * width + inset, 0.895f * height - inset - legend_h));
    }
    auto actor = vtkSmartPointer<vtkContextActor>::New();
    actor->GetScene()->AddItem(&chart);
    renderer->AddActor(actor);
    window.window()->Render();
    window.window()->Render();  // the chart draws its plots from the second pass on
    ChartMapping mapping = read_mapping(chart);
    if (on_layout && on_layout(chart, *renderer, mapping)) {
        window.window()->Render();
        window.window()->Render();
        mapping = read_mapping(chart);
    }
    const RgbImage image = capture(window);
    require_not_uniform(image, what);
    require_not_uniform(image, static_cast<int>(mapping.box[0]), static_cast<int>(mapping.box[1]),
                        static_cast<int>(mapping.box[2]), static_cast<int>(mapping.box[3]),
                        std::string(what) + " (plot area)");
    write_png(image, png);
    ChartImage out;
    out.mapping = mapping;
    out.image = RenderedImage{
        png, image.width, image.height,
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count()};
    return out;
}

vtkSmartPointer<vtkChartXY> make_chart(const std::string& title, const std::string& x_title,
                                       const std::string& y_title, bool log_x, bool log_y,
                                       int height) {
    auto chart = vtkSmartPointer<vtkChartXY>::New();
    chart->SetTitle(title);
    style_text(chart->GetTitleProperties(), font_px(height, 0.034), true);
    chart->GetBackgroundBrush()->SetColor(255, 255, 255, 255);
    const struct {
        int side;
        const std::string& text;
        bool log;
    } axes[2] = {{vtkAxis::BOTTOM, x_title, log_x}, {vtkAxis::LEFT, y_title, log_y}};
    for (const auto& a : axes) {
        vtkAxis* axis = chart->GetAxis(a.side);
        axis->SetTitle(a.text);
        axis->SetLogScale(a.log);
        style_text(axis->GetTitleProperties(), font_px(height, 0.030), true);
        style_text(axis->GetLabelProperties(), font_px(height, 0.026), false);
        axis->GetPen()->SetWidth(static_cast<float>(std::max(1.5, height / 600.0)));
        axis->GetGridPen()->SetColor(215, 215, 215, 255);
        axis->GetGridPen()->SetWidth(1.0f);
        axis->SetMargins(static_cast<int>(height * 0.015), static_cast<int>(height * 0.015));
    }
    chart->SetShowLegend(true);
    chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::LEFT);
    chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
    vtkChartLegend* legend = chart->GetLegend();
    legend->SetLabelSize(static_cast<int>(font_px(height, 0.024)));
    legend->GetBrush()->SetColor(255, 255, 255, 230);
    legend->SetSymbolWidth(static_cast<int>(height * 0.05));
    return chart;
}

vtkSmartPointer<vtkTable> xy_table(const std::string& name, const std::vector<double>& x,
                                   const std::vector<double>& y, double x_scale, double y_scale,
                                   bool log_x, bool log_y) {
    CONEPEN_CHECK(x.size() == y.size(), "chart series x and y differ in length");
    auto xs = vtkSmartPointer<vtkDoubleArray>::New();
    xs->SetName((name + " x").c_str());
    auto ys = vtkSmartPointer<vtkDoubleArray>::New();
    ys->SetName(name.c_str());
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double a = x[i] * x_scale, b = y[i] * y_scale;
        if (!std::isfinite(a) || !std::isfinite(b)) continue;
        if ((log_x && a <= 0.0) || (log_y && b <= 0.0)) continue;
        xs->InsertNextValue(a);
        ys->InsertNextValue(b);
    }
    auto table = vtkSmartPointer<vtkTable>::New();
    table->AddColumn(xs);
    table->AddColumn(ys);
    return table;
}

void set_range(vtkAxis& axis, double lo, double hi, bool log) {
    if (!(lo < hi)) {
        const double pad = lo != 0.0 ? 0.5 * std::abs(lo) : 1.0;
        lo -= pad;
        hi += pad;
    }
    if (log) {
        CONEPEN_CHECK(lo > 0.0, "log axis needs positive values");
        // 5 % of the span in decades either side, and at least half a decade in all.
        const double span = std::max(0.5, std::log10(hi / lo));
        lo /= std::pow(10.0, 0.05 * span);
        hi *= std::pow(10.0, 0.05 * span);
    } else {
        const double pad = 0.05 * (hi - lo);
        lo -= pad;
        hi += pad;
    }
    axis.SetBehavior(vtkAxis::FIXED);
    axis.SetUnscaledRange(lo, hi);
}

void style_line(vtkPlot& plot, const Rgb& c, double width_px, bool dashed) {
    plot.SetColor(static_cast<unsigned char>(255 * c[0]), static_cast<unsigned char>(255 * c[1]),
                  static_cast<unsigned char>(255 * c[2]), 255);
    plot.SetWidth(static_cast<float>(width_px));
    plot.GetPen()->SetLineType(dashed ? vtkPen::DASH_LINE : vtkPen::SOLID_LINE);
}

Rgb material_colour(std::size_t index) {
    constexpr Rgb kColours[4] = {Rgb{0.12, 0.38, 0.72}, Rgb{0.10, 0.55, 0.25},
                                 Rgb{0.50, 0.25, 0.65}, Rgb{0.90, 0.50, 0.05}};
    return kColours[index % 4];
}

}  // namespace conepen::render
