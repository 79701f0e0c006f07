// Fig. 4 at the paper's scale (render/paper_scale_charts.hpp): the mean D's per cone over the
// pushes at their own size with every grain awake, the sleeping pushes only where no awake
// one exists, the smaller cones of the beta(R/d) series left out, and the study's runs beside.
#include "paper_scale_charts.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/units.hpp"

namespace conepen::render {
namespace {

using nlohmann::json;

json push(double theta, double d_malt, double d_ts, double asleep, double cone_scale = 1.0) {
    return {{"material", "B"}, {"theta_deg", theta},     {"D_MALT", d_malt},
            {"D_TS", d_ts},    {"asleep_share", asleep}, {"cone_scale", cone_scale}};
}

TEST(PaperScaleCharts, Fig4AveragesTheAwakePushesPerConeBesideTheStudysRuns) {
    const json ps = {{"runs",
                      {push(75, 3.338, 0.570, 0.0), push(75, 3.319, 0.566, 0.0),
                       push(75, 3.353, 0.572, 0.64), push(60, 1.5, 0.9, 0.0, 0.6667)}}};
    const json study = {
        {{"material", "B"}, {"theta_deg", 75.0}, {"D_MALT", 9.86}, {"D_TS", 1.68}},
        {{"material", "B"}, {"theta_deg", 15.0}, {"D_MALT", 2.0}, {"D_TS", nullptr}},
        {{"material", "A"}, {"theta_deg", 45.0}, {"D_MALT", 1.0}, {"D_TS", 1.0}}};
    const DeviationPlot plot = paper_scale_deviation(ps, study);
    ASSERT_EQ(plot.materials.size(), 2u);
    const DeviationSeries& paper = plot.materials[0];
    EXPECT_EQ(paper.material, "Type B at the paper's scale");
    ASSERT_EQ(paper.theta.size(), 1u);  // the 60 deg cone at 2/3 of its size is not Fig. 4's
    EXPECT_NEAR(paper.theta[0], deg_to_rad(75.0), 1e-12);
    EXPECT_NEAR(paper.d_malt[0], 0.5 * (3.338 + 3.319), 1e-12);  // the sleeping push left out
    EXPECT_NEAR(paper.d_ts[0], 0.5 * (0.570 + 0.566), 1e-12);
    const DeviationSeries& mine = plot.materials[1];
    EXPECT_EQ(mine.material, "Type B, this study");
    ASSERT_EQ(mine.theta.size(), 2u);  // Type B's runs only, in order of Theta
    EXPECT_NEAR(mine.theta[0], deg_to_rad(15.0), 1e-12);
    EXPECT_EQ(mine.d_malt[1], 9.86);
    EXPECT_TRUE(std::isnan(mine.d_ts[0]));
}

TEST(PaperScaleCharts, Fig4TakesTheSleepingPushesWhereNoneIsAwake) {
    const json ps = {{"runs", {push(75, 3.353, 0.572, 0.64), push(75, 3.354, 0.573, 0.63)}}};
    const DeviationPlot plot = paper_scale_deviation(ps, json::array());
    ASSERT_EQ(plot.materials.size(), 1u);
    EXPECT_EQ(plot.materials[0].material, "Type B at the paper's scale (sleeping grains)");
    EXPECT_NEAR(plot.materials[0].d_malt[0], 3.3535, 1e-12);
}

TEST(PaperScaleCharts, OwnSizeIsAConeScaleOfOneOrNone) {
    EXPECT_TRUE(at_own_size(json::object()));
    EXPECT_TRUE(at_own_size({{"cone_scale", 1.0}}));
    EXPECT_FALSE(at_own_size({{"cone_scale", 0.4662}}));
}

}  // namespace
}  // namespace conepen::render
