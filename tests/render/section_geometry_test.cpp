// The overlay geometry: the cone triangle against its closed form, the predicted SZ drawn where
// its record puts it (the apex itself is core's, tests/core/cone_geometry_test.cpp), dashes.
#include "section_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.hpp"
#include "run_views.hpp"

namespace conepen::render {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

PlacedCone cone(double theta_deg) {
    PlacedCone c;
    c.tip_z = 0.10;
    c.shape.radius = 0.0429;
    c.shape.half_angle = theta_deg * kDeg;
    return c;
}

TEST(SectionGeometry, ConeTriangleHasItsBaseOneConeHeightAboveTheTip) {
    const auto t = cone_triangle(cone(60));
    const double h = 0.0429 / std::tan(60 * kDeg);  // 24.77 mm
    EXPECT_DOUBLE_EQ(t[0][1], 0.10);
    EXPECT_NEAR(t[1][1] - 0.10, h, 1e-15);
    EXPECT_DOUBLE_EQ(t[1][0], 0.0429);
    EXPECT_DOUBLE_EQ(t[2][0], -0.0429);
}

TEST(SectionGeometry, PredictedSzIsDrawnAtTheRecordedBaseAndApex) {
    // Base circle R_p = 17 mm at z' = 10 mm, apex at z' = -17 mm, tip at z = 0.10 m.
    const auto sz = predicted_sz_outline(true, 0.017, 0.010, -0.017, 0.10);
    ASSERT_EQ(sz.size(), 3u);
    EXPECT_DOUBLE_EQ(sz[0][0], 0.017);
    EXPECT_DOUBLE_EQ(sz[0][1], 0.11);
    EXPECT_DOUBLE_EQ(sz[1][0], 0.0);
    EXPECT_DOUBLE_EQ(sz[1][1], 0.083);
    EXPECT_DOUBLE_EQ(sz[2][0], -0.017);
    EXPECT_DOUBLE_EQ(sz[2][1], 0.11);
    EXPECT_TRUE(predicted_sz_outline(false, 0.017, 0.010, -0.017, 0.10).empty());  // Θ <= β
}

TEST(SectionGeometry, DashesCoverHalfOfALineWithEqualDashAndGap) {
    // A 10-unit line in dashes of 1 and gaps of 1: 5 dashes, 5 units drawn, across a corner.
    const auto d = dashes({{0.0, 0.0}, {6.0, 0.0}, {6.0, 4.0}}, 1.0, 1.0);
    double drawn = 0.0;
    for (const auto& s : d) drawn += std::hypot(s[1][0] - s[0][0], s[1][1] - s[0][1]);
    EXPECT_NEAR(drawn, 5.0, 1e-12);
    EXPECT_EQ(d.size(), 5u);
}

TEST(SectionGeometry, BadConeIsAnInputErrorNamingTheKey) {
    PlacedCone c = cone(45);
    c.shape.half_angle = 90 * kDeg;
    try {
        validate(c, "section.cone");
        FAIL() << "no exception";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().key, "section.cone.half_angle");
    }
}

// A field zone's boundary (one point per row, top down, r >= 0, z' from the tip) becomes one
// polyline left top -> apex -> right top in absolute z; fewer than two points draw nothing.
TEST(SectionGeometry, FieldZoneOutlineRunsMirrorThenBoundaryThroughTheApex) {
    const auto line = field_zone_outline({0.04, 0.02, 0.0}, {0.02, 0.0, -0.02}, 0.10);
    ASSERT_EQ(line.size(), 6u);
    EXPECT_DOUBLE_EQ(line[0][0], -0.04);
    EXPECT_DOUBLE_EQ(line[0][1], 0.12);
    EXPECT_DOUBLE_EQ(line[2][1], 0.08);  // the apex, mirrored
    EXPECT_DOUBLE_EQ(line[3][0], 0.0);   // and itself
    EXPECT_DOUBLE_EQ(line[5][0], 0.04);
    EXPECT_DOUBLE_EQ(line[5][1], 0.12);
    EXPECT_TRUE(field_zone_outline({0.04}, {0.02}, 0.10).empty());
}

}  // namespace
}  // namespace conepen::render
