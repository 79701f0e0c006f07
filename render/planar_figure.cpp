#include "planar_figure.hpp"

#include <fmt/format.h>
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkLookupTable.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"
#include "image.hpp"
#include "png_file.hpp"
#include "text_style.hpp"

namespace conepen::render {

namespace {

double now_s() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

constexpr double kBlack[3] = {0.0, 0.0, 0.0};
constexpr double kSurfaceGrey[3] = {0.45, 0.45, 0.45};
constexpr double kMeasuredSz[3] = {0.0, 0.62, 0.0};
constexpr double kConeFill[3] = {0.72, 0.72, 0.72};
constexpr double kFieldZone[2][3] = {{0.90, 0.45, 0.0}, {0.55, 0.20, 0.75}};

// Line segments (pairs of plane points [m]) as one actor at depth z_mm.
vtkSmartPointer<vtkActor> segments_actor(const std::vector<std::array<PlanePoint, 2>>& segments,
                                         double z_mm, const double rgb[3], double width_px) {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    for (const auto& s : segments) {
        const vtkIdType a = points->InsertNextPoint(s[0][0] * 1e3, s[0][1] * 1e3, z_mm);
        const vtkIdType b = points->InsertNextPoint(s[1][0] * 1e3, s[1][1] * 1e3, z_mm);
        const vtkIdType ids[2] = {a, b};
        lines->InsertNextCell(2, ids);
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetLines(lines);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
    actor->GetProperty()->SetLineWidth(static_cast<float>(width_px));
    actor->GetProperty()->LightingOff();
    return actor;
}

std::vector<std::array<PlanePoint, 2>> polyline_segments(const std::vector<PlanePoint>& line) {
    std::vector<std::array<PlanePoint, 2>> out;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) out.push_back({line[i], line[i + 1]});
    return out;
}

}  // namespace

double font_px(int image_height, double fraction) {
    return std::max(10.0, image_height * fraction);
}

PlanarFigure::PlanarFigure(int width, int height, const PlaneWindow& view, std::string title)
    : window_(width, height), start_(now_s()) {
    if (!(view.x_max > view.x_min) || !(view.z_max > view.z_min)) {
        throw InputError(
            {"", 0, "section.view"},
            fmt::format("x {}..{} m, z {}..{} m", view.x_min, view.x_max, view.z_min, view.z_max),
            "empty view window", "x_min < x_max and z_min < z_max");
    }
    vtkGenericOpenGLRenderWindow* rw = window_.window();
    rw->SetNumberOfLayers(4);
    background_ = vtkSmartPointer<vtkRenderer>::New();
    background_->SetBackground(1.0, 1.0, 1.0);
    background_->SetLayer(0);
    data_ = vtkSmartPointer<vtkRenderer>::New();
    data_->SetLayer(1);
    annotation_ = vtkSmartPointer<vtkRenderer>::New();
    annotation_->SetLayer(2);
    annotation_->InteractiveOff();
    rw->AddRenderer(background_);
    rw->AddRenderer(data_);
    legend_layer_ = vtkSmartPointer<vtkRenderer>::New();
    legend_layer_->SetLayer(3);
    legend_layer_->InteractiveOff();
    rw->AddRenderer(annotation_);
    rw->AddRenderer(legend_layer_);

    // Data area: left 84 % below an 8 % title strip; the view window fills it at 1:1 aspect.
    const double box_x0 = 0.02 * width, box_x1 = 0.84 * width;
    const double box_y0 = 0.03 * height, box_y1 = 0.91 * height;
    const double span_x = view.x_max - view.x_min, span_z = view.z_max - view.z_min;  // [m]
    const double ppm = std::min((box_x1 - box_x0) / span_x, (box_y1 - box_y0) / span_z);
    const double vx0 = 0.5 * (box_x0 + box_x1) - 0.5 * span_x * ppm;
    const double vy0 = 0.5 * (box_y0 + box_y1) - 0.5 * span_z * ppm;
    mapping_.px_per_m = ppm;
    mapping_.viewport[0] = static_cast<int>(std::lround(vx0));
    mapping_.viewport[1] = static_cast<int>(std::lround(vy0));
    mapping_.viewport[2] = static_cast<int>(std::lround(vx0 + span_x * ppm));
    mapping_.viewport[3] = static_cast<int>(std::lround(vy0 + span_z * ppm));
    // Pixel rounding of the viewport shifts the mapping by under a pixel; use the rounded box.
    const double vh = mapping_.viewport[3] - mapping_.viewport[1];
    mapping_.px_per_m = vh / span_z;
    mapping_.axis_px = mapping_.viewport[0] - view.x_min * mapping_.px_per_m;
    mapping_.floor_px = mapping_.viewport[1] - view.z_min * mapping_.px_per_m;
    data_->SetViewport(mapping_.viewport[0] / double(width), mapping_.viewport[1] / double(height),
                       mapping_.viewport[2] / double(width), mapping_.viewport[3] / double(height));
    vtkCamera* camera = data_->GetActiveCamera();
    camera->ParallelProjectionOn();
    const double cx = 0.5 * (view.x_min + view.x_max) * 1e3,
                 cz = 0.5 * (view.z_min + view.z_max) * 1e3;
    camera->SetFocalPoint(cx, cz, 0.0);
    camera->SetPosition(cx, cz, 1e4);  // [mm], far in front of any content
    camera->SetViewUp(0.0, 1.0, 0.0);
    camera->SetParallelScale(0.5 * vh / mapping_.px_per_m * 1e3);
    camera->SetClippingRange(1.0, 2e4);

    auto title_actor = vtkSmartPointer<vtkTextActor>::New();
    title_actor->SetInput(title.c_str());
    style_text(title_actor->GetTextProperty(), font_px(height, 0.036), true);
    fit_text_width(title_actor->GetTextProperty(), title, 0.96 * width);
    title_actor->GetTextProperty()->SetJustificationToCentered();
    title_actor->GetTextProperty()->SetVerticalJustificationToTop();
    title_actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    title_actor->SetPosition(0.5, 0.985);
    annotation_->AddActor2D(title_actor);
}

void PlanarFigure::add_legend_entry(const std::string& label, const double rgb[3], bool dashed) {
    legend_.push_back({label, {rgb[0], rgb[1], rgb[2]}, dashed});
}

void PlanarFigure::add_overlays(const SectionOverlays& overlays, double front_mm) {
    validate(overlays.cone, "section.cone");
    const double width_px = std::max(2.0, window_.height() / 400.0);
    const double dash_m = 10.0 / mapping_.px_per_m * width_px;  // dashes ~10 line widths long
    const auto tri = cone_triangle(overlays.cone);

    // The cone: a filled triangle with a black outline (tip, rims, base).
    auto points = vtkSmartPointer<vtkPoints>::New();
    for (const auto& p : tri) points->InsertNextPoint(p[0] * 1e3, p[1] * 1e3, front_mm);
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    const vtkIdType ids[3] = {0, 1, 2};
    polys->InsertNextCell(3, ids);
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(polys);
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(poly);
    auto fill = vtkSmartPointer<vtkActor>::New();
    fill->SetMapper(mapper);
    fill->GetProperty()->SetColor(kConeFill[0], kConeFill[1], kConeFill[2]);
    fill->GetProperty()->LightingOff();
    data_->AddActor(fill);
    data_->AddActor(segments_actor(polyline_segments({tri[0], tri[1], tri[2], tri[0]}),
                                   front_mm + 0.2, kBlack, width_px));
    add_legend_entry(
        fmt::format("cone, Theta = {:.0f} deg, R = {:.1f} mm",
                    overlays.cone.shape.half_angle * 180.0 / kPi, overlays.cone.shape.radius * 1e3),
        kBlack, false);

    if (std::isfinite(overlays.surface_z)) {
        const double far = 1.0;  // [m], wider than any view window
        data_->AddActor(segments_actor(
            dashes({{-far, overlays.surface_z}, {far, overlays.surface_z}}, dash_m, dash_m),
            front_mm + 0.1, kSurfaceGrey, width_px));
        add_legend_entry("initial free surface", kSurfaceGrey, true);
    }
    if (overlays.measured_sz.size() >= 2) {
        data_->AddActor(segments_actor(polyline_segments(overlays.measured_sz), front_mm + 0.3,
                                       kMeasuredSz, width_px * 1.3));
        add_legend_entry(
            std::isfinite(overlays.measured_sz_eps)
                ? fmt::format("measured SZ boundary, eps = {:g}", overlays.measured_sz_eps)
                : std::string("measured SZ boundary"),
            kMeasuredSz, false);
    }
    for (std::size_t k = 0; k < overlays.field_zones.size() && k < 2; ++k) {
        const FieldZoneOverlay& z = overlays.field_zones[k];
        if (z.line.size() < 2) continue;
        data_->AddActor(
            segments_actor(polyline_segments(z.line), front_mm + 0.35, kFieldZone[k], width_px));
        add_legend_entry(z.label, kFieldZone[k], false);
    }
    if (std::isfinite(overlays.beta)) {
        const auto& sz = overlays.predicted_sz;
        const double beta_deg = overlays.beta * 180.0 / kPi;
        if (!sz.empty()) {
            data_->AddActor(
                segments_actor(dashes(sz, dash_m, 0.6 * dash_m), front_mm + 0.4, kBlack, width_px));
            add_legend_entry(fmt::format("predicted SZ, beta = {:.1f} deg", beta_deg), kBlack,
                             true);
        } else {
            add_legend_entry(fmt::format("no SZ predicted (Theta <= beta = {:.1f} deg)", beta_deg),
                             kBlack, true);
        }
    }
}

void PlanarFigure::add_scale_bar(double length_m, double front_mm) {
    CONEPEN_CHECK(length_m > 0.0, "scale bar needs a positive length");
    const double ppm = mapping_.px_per_m;
    const double x0 = (mapping_.viewport[0] + 0.04 * (mapping_.viewport[2] - mapping_.viewport[0]) -
                       mapping_.axis_px) /
                      ppm;  // [m]
    const double z0 = (mapping_.viewport[1] + 0.05 * (mapping_.viewport[3] - mapping_.viewport[1]) -
                       mapping_.floor_px) /
                      ppm;          // [m]
    const double tick = 6.0 / ppm;  // [m], 6 px
    const double width_px = std::max(3.0, window_.height() / 300.0);
    data_->AddActor(segments_actor(
        {{PlanePoint{x0, z0}, PlanePoint{x0 + length_m, z0}},
         {PlanePoint{x0, z0 - tick}, PlanePoint{x0, z0 + tick}},
         {PlanePoint{x0 + length_m, z0 - tick}, PlanePoint{x0 + length_m, z0 + tick}}},
        front_mm + 0.5, kBlack, width_px));
    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->SetInput(fmt::format("{:g} mm", length_m * 1e3).c_str());
    style_text(label->GetTextProperty(), font_px(window_.height(), 0.030), true);
    label->GetTextProperty()->SetJustificationToCentered();
    label->GetTextProperty()->SetVerticalJustificationToBottom();
    label->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
    label->GetTextProperty()->SetBackgroundOpacity(0.8);
    label->GetPositionCoordinate()->SetCoordinateSystemToWorld();
    label->GetPositionCoordinate()->SetValue((x0 + 0.5 * length_m) * 1e3, (z0 + 3 * tick) * 1e3,
                                             front_mm + 0.5);
    data_->AddActor2D(label);
}

void PlanarFigure::add_colour_bar(vtkLookupTable* table, const std::string& title) {
    auto bar = vtkSmartPointer<vtkScalarBarActor>::New();
    bar->SetLookupTable(table);
    bar->SetTitle(title.c_str());
    bar->SetNumberOfLabels(5);
    const double limit = std::max(std::abs(table->GetRange()[0]), std::abs(table->GetRange()[1]));
    bar->SetLabelFormat(limit >= 10.0 ? "%.0f" : (limit >= 1.0 ? "%.1f" : "%.2f"));
    bar->UnconstrainedFontSizeOn();
    bar->SetDrawTickLabels(true);
    style_text(bar->GetTitleTextProperty(), font_px(window_.height(), 0.032), true);
    style_text(bar->GetLabelTextProperty(), font_px(window_.height(), 0.030));
    bar->SetTextPositionToSucceedScalarBar();
    bar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    bar->SetPosition(0.86, 0.10);
    bar->SetWidth(0.12);
    bar->SetHeight(0.74);
    bar->SetBarRatio(0.3);
    bar->SetVerticalTitleSeparation(static_cast<int>(window_.height() * 0.02));
    annotation_->AddActor2D(bar);
}

void PlanarFigure::add_legend() {
    // Rows of [line symbol, label] in the top-left corner of the data area, on a white box.
    // 0.030 of the height: 8.5 pt where the report prints the figure 100 mm tall.
    const double font = font_px(window_.height(), 0.030);                      // [px]
    const double row_h = 1.6 * font, symbol_w = 3.0 * font, pad = 0.6 * font;  // [px]
    std::size_t longest = 0;
    for (const auto& e : legend_) longest = std::max(longest, e.label.size());
    const double box_w = 3 * pad + symbol_w + 0.56 * font * longest;  // Arial: ~0.56 em/char
    const double box_h = 2 * pad + row_h * legend_.size();
    const double x0 = mapping_.viewport[0] + 0.01 * window_.width();
    const double y1 = mapping_.viewport[3] - 0.01 * window_.height();

    auto box_points = vtkSmartPointer<vtkPoints>::New();
    for (auto [x, y] : {std::pair{0.0, 0.0}, {box_w, 0.0}, {box_w, box_h}, {0.0, box_h}}) {
        box_points->InsertNextPoint(x0 + x, y1 - box_h + y, 0.0);
    }
    auto box_poly = vtkSmartPointer<vtkPolyData>::New();
    box_poly->SetPoints(box_points);
    auto quad = vtkSmartPointer<vtkCellArray>::New();
    const vtkIdType quad_ids[4] = {0, 1, 2, 3};
    quad->InsertNextCell(4, quad_ids);
    box_poly->SetPolys(quad);
    auto frame_lines = vtkSmartPointer<vtkCellArray>::New();
    const vtkIdType frame_ids[5] = {0, 1, 2, 3, 0};
    frame_lines->InsertNextCell(5, frame_ids);
    auto frame_poly = vtkSmartPointer<vtkPolyData>::New();
    frame_poly->SetPoints(box_points);
    frame_poly->SetLines(frame_lines);
    // Box in the annotation layer, entries in the layer above: within one renderer VTK draws
    // 2D polygons after text, which would hide the labels.
    auto add_2d = [&](vtkPolyData* poly, const double rgb[3], double opacity, double width,
                      vtkRenderer* layer) {
        auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
        mapper->SetInputData(poly);
        auto actor = vtkSmartPointer<vtkActor2D>::New();
        actor->SetMapper(mapper);
        actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
        actor->GetProperty()->SetOpacity(opacity);
        actor->GetProperty()->SetLineWidth(static_cast<float>(width));
        layer->AddActor2D(actor);
    };
    const double white[3] = {1.0, 1.0, 1.0};
    add_2d(box_poly, white, 0.85, 1.0, annotation_);
    add_2d(frame_poly, kSurfaceGrey, 1.0, 1.0, legend_layer_);

    const double line_w = std::max(2.0, window_.height() / 400.0);
    for (std::size_t i = 0; i < legend_.size(); ++i) {
        const LegendEntry& e = legend_[i];
        const double yc = y1 - pad - row_h * (i + 0.5);
        auto points = vtkSmartPointer<vtkPoints>::New();
        auto lines = vtkSmartPointer<vtkCellArray>::New();
        const int pieces = e.dashed ? 3 : 1;
        const double piece = e.dashed ? symbol_w / 4.2 : symbol_w;
        for (int k = 0; k < pieces; ++k) {
            const double a = x0 + pad + k * 1.6 * piece;
            const vtkIdType ids[2] = {points->InsertNextPoint(a, yc, 0.0),
                                      points->InsertNextPoint(a + piece, yc, 0.0)};
            lines->InsertNextCell(2, ids);
        }
        auto symbol = vtkSmartPointer<vtkPolyData>::New();
        symbol->SetPoints(points);
        symbol->SetLines(lines);
        add_2d(symbol, e.rgb, 1.0, line_w * 1.3, legend_layer_);
        auto text = vtkSmartPointer<vtkTextActor>::New();
        text->SetInput(e.label.c_str());
        style_text(text->GetTextProperty(), font);
        text->GetTextProperty()->SetVerticalJustificationToCentered();
        text->SetDisplayPosition(static_cast<int>(x0 + 2 * pad + symbol_w), static_cast<int>(yc));
        legend_layer_->AddActor2D(text);
    }
}

RenderedImage PlanarFigure::finish(const std::filesystem::path& path, std::string_view what) {
    if (!legend_.empty()) add_legend();
    window_.window()->Render();
    const RgbImage image = capture(window_);
    require_not_uniform(image, what);
    require_not_uniform(image, mapping_.viewport[0], mapping_.viewport[1], mapping_.viewport[2],
                        mapping_.viewport[3], std::string(what) + " (data area)");
    write_png(image, path);
    return RenderedImage{path, image.width, image.height, now_s() - start_};
}

}  // namespace conepen::render
