// phi against the pile's size (render/pile_convergence.hpp): the pours' means with 95 %
// intervals per mode, the fitted phi(N) through its own closed form, the paper's phi in the
// material's colour, and the entries that cannot be drawn left out.
#include "pile_convergence.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace conepen::render {
namespace {

using nlohmann::json;

json pile_mean(double phi, const json& se, int pours) {
    return {{"phi_mean_deg", phi}, {"phi_se_deg", se}, {"pours", pours}};
}

// Type C at three sizes as make_piles.py summarises it, the awake pours at the smallest only.
json three_sizes() {
    json sizes = {
        {"1000", {{"sleep", pile_mean(29.7, 0.4, 3)}, {"awake", pile_mean(29.9, 0.5, 3)}}},
        {"16000", {{"sleep", pile_mean(33.0, 0.3, 1)}}},
        {"4000", {{"sleep", pile_mean(31.9, nullptr, 1)}}},
        {"many", {{"sleep", pile_mean(1.0, 0.1, 1)}}}};
    json fit = {{"phi_inf_deg", 34.5}, {"phi_inf_se_deg", 0.4}, {"a_deg", 48.0},
                {"a_se_deg", 4.0},     {"reduced_chi2", 0.7},   {"sizes", {1000, 4000, 16000}}};
    return {
        {"materials", {{"C", {{"paper_phi_deg", 35.6}, {"sizes", sizes}, {"convergence", fit}}}}}};
}

TEST(PileConvergence, EachModeIsASeriesOfMeansWithTheirIntervalsInOrderOfSize) {
    const IntervalPlot plot = pile_convergence_plot(three_sizes());
    ASSERT_EQ(plot.series.size(), 2u);
    const IntervalSeries& sleep = plot.series[0];
    EXPECT_EQ(sleep.material, "C");
    EXPECT_NE(sleep.label.find("sleeping"), std::string::npos) << sleep.label;
    // "many" is no size; the others ascend whatever the order of the keys.
    ASSERT_EQ(sleep.x.size(), 3u);
    EXPECT_EQ(sleep.x[0], 1000.0);
    EXPECT_EQ(sleep.x[1], 4000.0);
    EXPECT_EQ(sleep.x[2], 16000.0);
    EXPECT_DOUBLE_EQ(sleep.lo[0], 29.7 - 1.96 * 0.4);
    EXPECT_DOUBLE_EQ(sleep.hi[2], 33.0 + 1.96 * 0.3);
    EXPECT_TRUE(std::isnan(sleep.lo[1]));  // no standard error: the point alone
    ASSERT_EQ(plot.series[1].x.size(), 1u);
    EXPECT_NE(plot.series[1].label.find("awake"), std::string::npos);
    EXPECT_TRUE(plot.log_x);
    EXPECT_EQ(plot.y_unit, "deg");
}

TEST(PileConvergence, TheFitIsDrawnFromItsClosedFormAndThePapersPhiAsALine) {
    const IntervalPlot plot = pile_convergence_plot(three_sizes());
    ASSERT_EQ(plot.curves.size(), 1u);
    const CurveLine& c = plot.curves[0];
    EXPECT_EQ(c.material, "C");
    EXPECT_DOUBLE_EQ(c.x.front(), 1000.0);
    EXPECT_NEAR(c.x.back(), 64000.0, 1e-6);
    for (std::size_t k = 0; k < c.x.size(); ++k)
        EXPECT_NEAR(c.y[k], 34.5 - 48.0 / std::cbrt(c.x[k]), 1e-12) << k;
    ASSERT_EQ(plot.references.size(), 1u);
    EXPECT_EQ(plot.references[0].y, 35.6);
    EXPECT_EQ(plot.references[0].material, "C");
}

// Softer grains: one series per divisor after the two modes, in ascending order of the divisor
// whatever the keys' order, and each divisor's own fit beside the awake pours' fit.
TEST(PileConvergence, SoftenedPoursAreASeriesAndAFitPerDivisor) {
    json piles = three_sizes();
    json& c = piles["materials"]["C"];
    c["sizes"]["1000"]["softened"] = {{"30", pile_mean(30.1, 0.5, 3)},
                                      {"10", pile_mean(29.8, 0.4, 3)}};
    c["sizes"]["32000"]["softened"] = {{"30", pile_mean(34.0, 0.2, 3)}};
    c["convergence_softened"] = {{"30", {{"phi_inf_deg", 35.5}, {"a_deg", 50.0}}}, {"10", nullptr}};
    const IntervalPlot plot = pile_convergence_plot(piles);
    ASSERT_EQ(plot.series.size(), 4u);
    EXPECT_NE(plot.series[2].label.find("E / 10"), std::string::npos) << plot.series[2].label;
    ASSERT_EQ(plot.series[3].x.size(), 2u);
    EXPECT_EQ(plot.series[3].x[1], 32000.0);
    EXPECT_DOUBLE_EQ(plot.series[3].hi[1], 34.0 + 1.96 * 0.2);
    ASSERT_EQ(plot.curves.size(), 2u);  // the awake fit and E / 30's; E / 10 has none
    const CurveLine& soft = plot.curves[1];
    EXPECT_NE(soft.label.find("E / 30"), std::string::npos) << soft.label;
    EXPECT_NEAR(soft.x.back(), 4 * 32000.0, 1e-6);
    for (std::size_t k = 0; k < soft.x.size(); ++k)
        EXPECT_NEAR(soft.y[k], 35.5 - 50.0 / std::cbrt(soft.x[k]), 1e-12) << k;
}

TEST(PileConvergence, NothingToDrawGivesAnEmptyPlot) {
    EXPECT_TRUE(pile_convergence_plot(json::object()).series.empty());
    EXPECT_TRUE(pile_convergence_plot({{"materials", json::array()}}).series.empty());
    json no_fit = three_sizes();
    no_fit["materials"]["C"]["convergence"] = nullptr;
    no_fit["materials"]["C"]["sizes"] = {{"1000", {{"sleep", pile_mean(1, 1, 1)}}}};
    no_fit["materials"]["C"]["sizes"]["1000"]["sleep"]["phi_mean_deg"] = nullptr;
    const IntervalPlot plot = pile_convergence_plot(no_fit);
    EXPECT_TRUE(plot.series.empty());
    EXPECT_TRUE(plot.curves.empty());
}

}  // namespace
}  // namespace conepen::render
