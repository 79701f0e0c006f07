// Speed-error chart: each point appears at (log wall time, error) with its label beside it.
#include "speed_error_chart.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "png_file.hpp"
#include "render/chart_checks.hpp"
#include "render/test_dir.hpp"

namespace conepen::render {
namespace {

// Dark (text) pixels in the rectangle [x0, x1) x [y0, y1).
std::size_t dark_pixels(const RgbImage& image, int x0, int y0, int x1, int y1) {
    std::size_t n = 0;
    for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y) {
        for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
            const auto p = image.at(x, y);
            n += p[0] < 80 && p[1] < 80 && p[2] < 80;
        }
    }
    return n;
}

// Text pixels where the chart puts a point's label: right of its marker, or left of it for
// points in the right quarter of the plot, within 2.5 font heights (~66 px) vertically.
std::size_t label_pixels(const RgbImage& image, const ChartMapping& m, const SpeedErrorPoint& p) {
    const double col = m.column(p.wall_time), row = m.row(p.error);
    const bool left = col > m.box[0] + 0.75 * (m.box[2] - m.box[0]);
    const int x0 = left ? static_cast<int>(col) - 200 : static_cast<int>(col) + 15;
    return dark_pixels(image, x0, static_cast<int>(row) - 33, x0 + 185, static_cast<int>(row) + 33);
}

TEST(SpeedErrorChart, PointsAndLabelsWhereTheMappingPutsThem) {
    const auto dir = make_test_dir("speed_error");
    SpeedErrorPlot plot;
    plot.title = "Synthetic speed against error";
    plot.points = {{"coarse", 30.0, 12.0}, {"medium", 300.0, 5.0}, {"fine", 3000.0, 1.5}};
    const ChartImage out = render_speed_error_chart(plot, dir / "s.png");
    std::printf("speed-error chart: %.2f s -> %s\n", out.image.seconds, out.image.path.c_str());
    const RgbImage image = read_png(dir / "s.png");
    ASSERT_EQ(image.width, 1800);
    ASSERT_EQ(image.height, 1200);
    const ChartMapping& m = out.mapping;
    EXPECT_TRUE(m.log_x);
    for (const auto& p : plot.points) {
        const double col = m.column(p.wall_time), row = m.row(p.error);
        EXPECT_TRUE(colour_near(image, col, row, material_colour(0), 2)) << p.label;
        EXPECT_GT(label_pixels(image, m, p), 60u) << p.label;
    }
    plot.points = {{"bad", 0.0, 1.0}};
    EXPECT_THROW(render_speed_error_chart(plot, dir / "t.png"), InputError);
}

// A point without a label (a setting's repeat on another bed) gets its marker and no text:
// the band right of it stays as empty as the background (the grid lines give a few dark
// pixels at most), while the labelled point beside it has its text.
TEST(SpeedErrorChart, UnlabelledPointsHaveNoText) {
    const auto dir = make_test_dir("speed_error_unlabelled");
    SpeedErrorPlot plot;
    plot.title = "Synthetic, one repeat";
    plot.points = {{"coarse", 30.0, 12.0}, {"", 300.0, 5.0}, {"fine", 3000.0, 1.5}};
    const ChartImage out = render_speed_error_chart(plot, dir / "u.png");
    const RgbImage image = read_png(dir / "u.png");
    const ChartMapping& m = out.mapping;
    for (const auto& p : plot.points)
        EXPECT_TRUE(
            colour_near(image, m.column(p.wall_time), m.row(p.error), material_colour(0), 2));
    EXPECT_GT(label_pixels(image, m, plot.points[0]), 60u);
    EXPECT_LT(label_pixels(image, m, plot.points[1]), 20u);
}

// A setting's mean over its beds is a labelled square in the second colour with a bar of
// +- one standard error through it: the bar's colour is drawn above and below the square
// (past the marker's half-size of 12 px, at 1 of the bar's 2 units) and not past its ends.
TEST(SpeedErrorChart, MeansOfSeveralBedsCarryTheirStandardErrorAsABar) {
    const auto dir = make_test_dir("speed_error_means");
    SpeedErrorPlot plot;
    plot.title = "Synthetic, one setting on several beds";
    plot.points = {{"", 30.0, 12.0}, {"", 300.0, 5.0}, {"fine", 3000.0, 1.5}};
    plot.means = {{"coarse (4 beds)", 40.0, 6.0, 2.0}};
    const ChartImage out = render_speed_error_chart(plot, dir / "m.png");
    const RgbImage image = read_png(dir / "m.png");
    const ChartMapping& m = out.mapping;
    const SpeedErrorMean& mean = plot.means.front();
    const double col = m.column(mean.wall_time);
    EXPECT_TRUE(colour_near(image, col, m.row(mean.error), material_colour(1), 2));
    ASSERT_GT(m.row(7.0) - m.row(6.0), 30.0);  // one unit is well past the marker
    for (double e : {4.5, 5.0, 7.0, 7.5})
        EXPECT_TRUE(colour_near(image, col, m.row(e), material_colour(1), 1)) << e;
    for (double e : {3.0, 9.0})
        EXPECT_FALSE(colour_near(image, col, m.row(e), material_colour(1), 3)) << e;
    EXPECT_GT(label_pixels(image, m, {mean.label, mean.wall_time, mean.error}), 60u);
    // A mean alone is a chart too; without a finite error it is not drawn.
    plot.points.clear();
    EXPECT_NO_THROW(render_speed_error_chart(plot, dir / "n.png"));
    plot.means = {{"broken", 40.0, std::nan(""), 1.0}};
    EXPECT_THROW(render_speed_error_chart(plot, dir / "o.png"), InputError);
}

TEST(SpeedErrorChart, LogErrorAxisSpreadsDecadesAndLeavesTheReferenceOut) {
    const auto dir = make_test_dir("speed_error_log");
    SpeedErrorPlot plot;
    plot.title = "Synthetic, errors over three decades";
    plot.log_error = true;
    plot.points = {
        {"reference", 400.0, 0.0}, {"a", 10.0, 40.0}, {"b", 60.0, 0.4}, {"c", 100.0, 0.05}};
    const ChartImage out = render_speed_error_chart(plot, dir / "l.png");
    const RgbImage image = read_png(dir / "l.png");
    const ChartMapping& m = out.mapping;
    EXPECT_TRUE(m.log_y);
    // The points a decade apart sit visibly apart, each where the mapping puts it.
    for (std::size_t k = 1; k < plot.points.size(); ++k) {
        const auto& p = plot.points[k];
        EXPECT_TRUE(
            colour_near(image, m.column(p.wall_time), m.row(p.error), material_colour(0), 2))
            << p.label;
    }
    EXPECT_GT(m.row(0.4) - m.row(0.05), 0.2 * (m.box[3] - m.box[1]));
    // The zero-error reference is not drawn (a log axis has no 0) and the axis starts near c.
    EXPECT_GT(m.y_min, 0.0);
    EXPECT_LE(m.y_min, 0.05);
    // A mean whose bar reaches a decade below the lowest marker (0.2 - 0.195 = 0.005) does
    // not stretch the log axis: the axis cuts the bar and still starts near c.
    plot.means = {{"m", 30.0, 0.2, 0.195}};
    const ChartImage cut = render_speed_error_chart(plot, dir / "c.png");
    const RgbImage cut_image = read_png(dir / "c.png");
    EXPECT_GT(cut.mapping.y_min, 0.02) << cut.mapping.y_min;
    EXPECT_LE(cut.mapping.y_min, 0.05);
    EXPECT_TRUE(colour_near(cut_image, cut.mapping.column(30.0), cut.mapping.row(0.06),
                            material_colour(1), 1));
    plot.means.clear();
    plot.points = {{"reference", 400.0, 0.0}};
    EXPECT_THROW(render_speed_error_chart(plot, dir / "z.png"), InputError);
}

}  // namespace
}  // namespace conepen::render
