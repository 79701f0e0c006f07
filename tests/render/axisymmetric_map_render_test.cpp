// The axisymmetric (r, z) map: a field rising near the axis and sinking further out must come
// out mirrored about the axis, red inside, blue outside, with empty bins left white.
#include "axisymmetric_map_render.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.hpp"
#include "png_file.hpp"
#include "render/synthetic_bed.hpp"
#include "render/test_dir.hpp"

namespace conepen::render {
namespace {

// 1 mm bins over r in [0, 60) mm, z in [0, 100) mm: v_z = +30 mm/s for r < 30 mm, -30 mm/s
// beyond; bins above z = 90 mm are empty (NaN).
AxisymmetricField synthetic_field() {
    AxisymmetricField f;
    f.dr = f.dz = 0.001;
    f.nr = 60;
    f.nz = 100;
    f.values.resize(static_cast<std::size_t>(f.nr) * f.nz);
    for (int k = 0; k < f.nz; ++k) {
        for (int i = 0; i < f.nr; ++i) {
            const double r = (i + 0.5) * f.dr, z = (k + 0.5) * f.dz;  // bin centre [m]
            f.values[static_cast<std::size_t>(k) * f.nr + i] =
                z > 0.09 ? std::nan("") : (r < 0.03 ? 0.03 : -0.03);
        }
    }
    return f;
}

SectionOverlays overlays_at_origin() {
    SectionOverlays o;
    o.cone = synthetic_cone();
    o.cone.axis_x = o.cone.axis_y = 0.0;
    o.surface_z = 0.09;
    o.beta = 32.5 * 3.14159265358979323846 / 180.0;
    const PredictedSz sz = predicted_sz(o.cone.shape, o.surface_z - o.cone.tip_z, o.beta);
    o.predicted_sz =
        predicted_sz_outline(sz.expected, sz.base_radius, sz.base_z, sz.apex_z, o.cone.tip_z);
    return o;
}

TEST(AxisymmetricMapRender, MirroredRedCoreBlueRimEmptyBinsWhite) {
    const auto dir = make_test_dir("axisymmetric");
    AxisymmetricFigure figure;
    figure.title = "Synthetic axisymmetric field";
    figure.width = 1200;
    figure.height = 900;
    const AxisymmetricImage out =
        render_axisymmetric_map(synthetic_field(), overlays_at_origin(), figure, dir / "a.png");
    std::printf("axisymmetric map: %.2f s -> %s\n", out.image.seconds, out.image.path.c_str());
    EXPECT_EQ(out.filled_bins, 60u * 90u);
    EXPECT_DOUBLE_EQ(out.velocity_limit, 0.03);

    const RgbImage image = read_png(dir / "a.png");
    ASSERT_EQ(image.width, 1200);
    ASSERT_EQ(image.height, 900);
    EXPECT_FALSE(is_uniform(image));
    const PlaneMapping& m = out.mapping;
    // Sample bin centres well away from the colour edges and from the cone (tip at 50 mm):
    // z = 20 mm; r = +-15 mm (red), +-45 mm (blue); the empty band at z = 95 mm is white.
    const int row = static_cast<int>(m.row(0.020));
    for (double x : {-0.015, 0.015}) {
        EXPECT_TRUE(is_red(image.at(static_cast<int>(m.column(x)), row))) << x;
    }
    for (double x : {-0.045, 0.045}) {
        EXPECT_TRUE(is_blue(image.at(static_cast<int>(m.column(x)), row))) << x;
    }
    const auto empty = image.at(static_cast<int>(m.column(0.045)), static_cast<int>(m.row(0.095)));
    EXPECT_EQ(empty, (std::array<std::uint8_t, 3>{255, 255, 255}));
    // 1:1 aspect: 120 mm across the data area, 100 mm up it, at one scale.
    EXPECT_NEAR((m.viewport[2] - m.viewport[0]) / m.px_per_m, 0.120, 1.0 / m.px_per_m);
    EXPECT_NEAR((m.viewport[3] - m.viewport[1]) / m.px_per_m, 0.100, 1.0 / m.px_per_m);
}

// The zones found on the velocity field (half jump, shear ridge) are drawn in their own colours:
// here two horizontal lines across the empty (white) band, at z = 93 and 97 mm.
TEST(AxisymmetricMapRender, FieldZonesAreDrawnInTheirOwnColours) {
    const auto dir = make_test_dir("axisymmetric_zones");
    SectionOverlays o = overlays_at_origin();
    o.field_zones.push_back({"zone by the half jump", {{-0.05, 0.093}, {0.05, 0.093}}});
    o.field_zones.push_back({"zone by the shear ridge", {{-0.05, 0.097}, {0.05, 0.097}}});
    AxisymmetricFigure figure;
    figure.width = 1200;
    figure.height = 900;
    const AxisymmetricImage out =
        render_axisymmetric_map(synthetic_field(), o, figure, dir / "z.png");
    const RgbImage image = read_png(dir / "z.png");
    const PlaneMapping& m = out.mapping;
    // The pixel of each line nearest (30 mm, z), within 3 px of it: orange (230, 115, 0) and
    // purple (140, 51, 191), give or take anti-aliasing.
    auto nearest = [&](double z, std::array<int, 3> rgb) {
        int best = 1 << 30;
        const int c = static_cast<int>(m.column(0.03)), r = static_cast<int>(m.row(z));
        for (int y = r - 3; y <= r + 3; ++y) {
            const auto p = image.at(c, y);
            int d = 0;
            for (int k = 0; k < 3; ++k) d += std::abs(int(p[k]) - rgb[k]);
            best = std::min(best, d);
        }
        return best;
    };
    EXPECT_LT(nearest(0.093, {230, 115, 0}), 60);
    EXPECT_LT(nearest(0.097, {140, 51, 191}), 60);
}

TEST(AxisymmetricMapRender, InconsistentGridIsAnInputError) {
    const auto dir = make_test_dir("axisymmetric_errors");
    AxisymmetricField f = synthetic_field();
    f.values.pop_back();
    EXPECT_THROW(render_axisymmetric_map(f, overlays_at_origin(), {}, dir / "a.png"), InputError);
    f = synthetic_field();
    for (double& v : f.values) v = std::nan("");
    EXPECT_THROW(render_axisymmetric_map(f, overlays_at_origin(), {}, dir / "b.png"), InputError);
}

}  // namespace
}  // namespace conepen::render
