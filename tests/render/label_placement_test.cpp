// Label placement: beside the marker where there is room, moved where labels would overlap.
#include "label_placement.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace conepen::render {
namespace {

const PixelBox kPlot{0, 0, 1000, 600};
constexpr double kGap = 10;

PixelBox marker_at(double x, double y) { return {x - 5, y - 5, x + 5, y + 5}; }

TEST(LabelPlacement, AloneALabelSitsRightOfItsMarkerOrLeftInTheRightQuarter) {
    const std::vector<LabelRequest> l{{100, 300, 120, 20, 0}, {900, 300, 120, 20, 1}};
    const auto p = place_labels(l, {marker_at(100, 300), marker_at(900, 300)}, kPlot, kGap);
    ASSERT_EQ(p.size(), 2u);
    EXPECT_EQ(p[0].side, LabelSide::right);
    EXPECT_DOUBLE_EQ(p[0].box.x0, 110);  // gap from the marker's centre
    EXPECT_DOUBLE_EQ(p[0].box.y0, 290);  // centred on it
    EXPECT_EQ(p[1].side, LabelSide::left);
    EXPECT_DOUBLE_EQ(p[1].box.x1, 890);
}

TEST(LabelPlacement, TwoLabelsThatWouldOverlapDoNot) {
    // Two markers 60 px apart on one row, labels 120 px wide: right of the first, its label
    // would cover the second marker, so it goes left; the second's goes right. Neither label
    // covers the other's marker, and they do not meet.
    const std::vector<LabelRequest> l{{300, 300, 120, 20, 0}, {360, 300, 120, 20, 1}};
    const std::vector<PixelBox> m{marker_at(300, 300), marker_at(360, 300)};
    const auto p = place_labels(l, m, kPlot, kGap);
    EXPECT_EQ(p[0].side, LabelSide::left);
    EXPECT_EQ(p[1].side, LabelSide::right);
    EXPECT_EQ(overlap_area(p[0].box, p[1].box), 0.0);
    for (std::size_t k = 0; k < 2; ++k) EXPECT_EQ(overlap_area(p[k].box, m[1 - k]), 0.0) << k;
    // A third marker between the two, on the same row: its label finds a place clear of both.
    const std::vector<LabelRequest> l3{l[0], l[1], {330, 300, 120, 20, 2}};
    std::vector<PixelBox> m3 = m;
    m3.push_back(marker_at(330, 300));
    const auto p3 = place_labels(l3, m3, kPlot, kGap);
    for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t b = a + 1; b < 3; ++b)
            EXPECT_EQ(overlap_area(p3[a].box, p3[b].box), 0.0) << a << " " << b;
}

TEST(LabelPlacement, ALabelThatWouldLeaveThePlotTurnsInside) {
    // Near the right edge but left of the right quarter: right would cross x = 1000.
    const auto p = place_labels({{740, 300, 300, 20, 0}}, {marker_at(740, 300)}, kPlot, kGap);
    EXPECT_EQ(p[0].side, LabelSide::left);
    EXPECT_GE(p[0].box.x0, kPlot.x0);
}

TEST(LabelPlacement, WhereEveryPositionIsTakenTheLeastOverlapWins) {
    // A 100 x 20 label at (500, 300): obstacles cover the whole of its right, left and above
    // positions (2000 px^2 each) and half of its below one (1000 px^2): below wins.
    const std::vector<PixelBox> obstacles{{510, 290, 610, 310},
                                          {390, 290, 490, 310},
                                          {450, 310, 550, 330},
                                          {450, 270, 500, 290},
                                          marker_at(500, 300)};
    const auto p = place_labels({{500, 300, 100, 20, 4}}, obstacles, kPlot, kGap);
    EXPECT_EQ(p[0].side, LabelSide::below);
    EXPECT_DOUBLE_EQ(p[0].box.y1, 290);
}

TEST(LabelPlacement, OverlapAreaIsTheSharedRectangle) {
    EXPECT_DOUBLE_EQ(overlap_area({0, 0, 10, 10}, {5, 5, 20, 20}), 25.0);
    EXPECT_DOUBLE_EQ(overlap_area({0, 0, 10, 10}, {10, 0, 20, 10}), 0.0);  // touching edges
    EXPECT_DOUBLE_EQ(overlap_area({0, 0, 10, 10}, {20, 20, 30, 30}), 0.0);
}

}  // namespace
}  // namespace conepen::render
