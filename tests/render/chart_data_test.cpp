// The chart data that the report draws (render/chart_data.hpp): each document carries its kind,
// its units and its series in SI, models paired with their cone, non-finite values as null, and
// arrays of different lengths are refused; write_chart_json writes what the report reads.
#include "chart_data.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>

#include "core/error.hpp"
#include "render/test_dir.hpp"

namespace conepen::render {
namespace {

using nlohmann::json;

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

ForceCurve cubic(double theta_deg, double k) {
    ForceCurve c{theta_deg * kDeg, {}, {}};
    for (int i = 1; i <= 5; ++i) {
        const double z = 0.002 * i;  // [m]
        c.depth.push_back(z);
        c.force.push_back(k * z * z * z);
    }
    return c;
}

TEST(ChartData, ForceDepthPairsEachModelWithItsCone) {
    ForceDepthPlot plot;
    plot.title = "Type B";
    plot.material = "B";
    plot.runs = {"B_cone30", "B_cone60"};
    plot.dem = {cubic(30, 1e5), cubic(60, 4e5)};
    plot.malt = {cubic(60, 1e5)};  // the 30 deg cone's models lie outside its fit window
    plot.modified = {cubic(60, 3e5)};
    plot.phi_paper = 25.0 * kDeg;
    plot.k_phi = 20.0;
    plot.k_phi_label = "calibration";
    const json j = force_depth_json(plot);
    EXPECT_EQ(j["chart"], "force_depth");
    EXPECT_EQ(j["material"], "B");
    EXPECT_NEAR(j["phi_paper_deg"].get<double>(), 25.0, 1e-12);
    EXPECT_EQ(j["K_phi"], 20.0);
    EXPECT_EQ(j["units"]["z_p"], "m");
    EXPECT_EQ(j["units"]["F_z"], "N");
    ASSERT_EQ(j["curves"].size(), 2u);
    EXPECT_EQ(j["curves"][0]["run"], "B_cone30");
    EXPECT_NEAR(j["curves"][1]["theta_deg"].get<double>(), 60.0, 1e-12);
    EXPECT_TRUE(j["curves"][0]["malt"].is_null());
    EXPECT_TRUE(j["curves"][0]["modified"].is_null());
    ASSERT_TRUE(j["curves"][1]["malt"].is_object());
    EXPECT_DOUBLE_EQ(j["curves"][1]["modified"]["F_z"][4].get<double>(), 3e5 * 1e-6);
    EXPECT_DOUBLE_EQ(j["curves"][1]["z_p"][4].get<double>(), 0.010);
}

TEST(ChartData, ForceDepthWithoutPhiHasNoModelValues) {
    ForceDepthPlot plot;
    plot.dem = {cubic(45, 1e5)};
    plot.k_phi = 7.0;  // ignored without phi
    const json j = force_depth_json(plot);
    EXPECT_TRUE(j["phi_paper_deg"].is_null());
    EXPECT_TRUE(j["K_phi"].is_null());
    EXPECT_TRUE(j["curves"][0]["run"].is_null());
}

TEST(ChartData, NonFiniteValuesAreNull) {
    DeviationPlot plot;
    plot.materials.push_back({"Type A", {15 * kDeg, 75 * kDeg}, {1.02, kNaN}, {kNaN, 0.71}});
    const json j = deviation_json(plot);
    EXPECT_EQ(j["chart"], "deviation");
    const json& s = j["series"][0];
    EXPECT_EQ(s["material"], "Type A");
    EXPECT_NEAR(s["theta_deg"][1].get<double>(), 75.0, 1e-12);
    EXPECT_EQ(s["D_MALT"][0], 1.02);
    EXPECT_TRUE(s["D_MALT"][1].is_null());
    EXPECT_TRUE(s["D_TS"][0].is_null());
}

TEST(ChartData, ArraysOfDifferentLengthsAreRefused) {
    DeviationPlot d;
    d.materials.push_back({"Type A", {15 * kDeg, 75 * kDeg}, {1.0}, {1.0, 1.0}});
    EXPECT_THROW(deviation_json(d), InputError);
    ForceDepthPlot f;
    f.dem = {ForceCurve{0.5, {0.01, 0.02}, {1.0}}};
    EXPECT_THROW(force_depth_json(f), InputError);
    SandpilePlot s;
    s.profiles.push_back({"Type A", "A", {0.0, 0.001}, {0.02}});
    EXPECT_THROW(sandpile_json(s), InputError);
}

TEST(ChartData, SandpilesKeepTheFitAndItsMaterial) {
    SandpilePlot plot;
    plot.title = "Sandpiles";
    plot.profiles.push_back({"Type C", "C", {0.0, 0.01}, {0.03, 0.023}});
    plot.fits.push_back({"Type C: fit", "C", 0.002, 0.008, -0.7, 0.03, 35.0 * kDeg});
    const json j = sandpile_json(plot);
    EXPECT_EQ(j["profiles"][0]["material"], "C");
    EXPECT_EQ(j["fits"][0]["slope"], -0.7);
    EXPECT_NEAR(j["fits"][0]["phi_deg"].get<double>(), 35.0, 1e-12);
    EXPECT_EQ(j["units"]["h"], "m");
}

TEST(ChartData, SpeedErrorKeepsLabelsAndTheAxisChoice) {
    SpeedErrorPlot plot;
    plot.error_title = "error of D_MALT (-)";
    plot.points = {{"ref", 100.0, 0.0}, {"", 50.0, 0.2}};
    plot.means = {{"quick (4 beds)", 20.0, 0.3, 0.05}};
    plot.log_error = true;
    const json j = speed_error_json(plot);
    EXPECT_EQ(j["log_error"], true);
    EXPECT_EQ(j["points"][1]["label"], "");
    EXPECT_EQ(j["means"][0]["standard_error"], 0.05);
    EXPECT_EQ(j["error_title"], "error of D_MALT (-)");
}

TEST(ChartData, EquivalenceHasAPanelPerComparisonAndRefusesMismatchedBins) {
    EquivalencePlot plot;
    plot.title = "F_z by bin";
    plot.z_p = {1.5e-3, 2.5e-3};
    plot.panels.push_back({"Both engines, epsd3",
                           {{"conepen", "conepen", {1.0, 2.0}, {0.1, 0.2}},
                            {"LIGGGHTS 3.8", "liggghts", {1.1, 2.1}, {0.1, 0.3}}},
                           -0.05,
                           0.02});
    const json j = equivalence_json(plot);
    EXPECT_EQ(j["chart"], "equivalence");
    EXPECT_EQ(j["z_p"][1], 2.5e-3);
    EXPECT_EQ(j["panels"][0]["series"][1]["engine"], "liggghts");
    EXPECT_EQ(j["panels"][0]["series"][1]["se"][1], 0.3);
    EXPECT_EQ(j["panels"][0]["bias"], -0.05);
    EXPECT_EQ(j["units"]["mean"], "N");
    plot.panels[0].series[0].mean.pop_back();
    EXPECT_THROW(equivalence_json(plot), InputError);
}

TEST(ChartData, IntervalsKeepEachPointsIntervalAndTheReferences) {
    IntervalPlot plot;
    plot.title = "beta against R/d";
    plot.x_title = "R / d";
    plot.y_title = "beta (deg)";
    plot.y_unit = "deg";
    plot.series.push_back(
        {"75 deg, half jump", {10.0, 21.45}, {35.0, 33.7}, {31.0, 30.5}, {39.0, std::nan("")}, ""});
    plot.references.push_back({"beta_pred", 32.5, ""});
    const json j = intervals_json(plot);
    EXPECT_EQ(j["chart"], "intervals");
    EXPECT_EQ(j["series"][0]["x"][1], 21.45);
    EXPECT_EQ(j["series"][0]["lo"][1], 30.5);
    EXPECT_TRUE(j["series"][0]["hi"][1].is_null());
    EXPECT_EQ(j["references"][0]["y"], 32.5);
    EXPECT_EQ(j["units"]["y"], "deg");
    EXPECT_FALSE(j["log_x"].get<bool>());
    EXPECT_FALSE(j["series"][0].contains("material"));  // none named: none written
    EXPECT_TRUE(j["curves"].empty());
    plot.series[0].hi.pop_back();
    EXPECT_THROW(intervals_json(plot), InputError);
}

TEST(ChartData, IntervalsCarryMaterialsAndFittedCurves) {
    IntervalPlot plot;
    plot.series.push_back({"Type C", {1000.0}, {29.7}, {29.0}, {30.4}, "C"});
    plot.references.push_back({"the paper's phi of Type C", 35.6, "C"});
    plot.curves.push_back({"fit", {1000.0, 32000.0}, {29.8, 33.1}, "C"});
    const json j = intervals_json(plot);
    EXPECT_EQ(j["series"][0]["material"], "C");
    EXPECT_EQ(j["references"][0]["material"], "C");
    ASSERT_EQ(j["curves"].size(), 1u);
    EXPECT_EQ(j["curves"][0]["x"][1], 32000.0);
    EXPECT_EQ(j["curves"][0]["y"][0], 29.8);
    EXPECT_EQ(j["curves"][0]["material"], "C");
    plot.curves[0].y.pop_back();
    EXPECT_THROW(intervals_json(plot), InputError);
}

TEST(ChartData, WrittenFileReadsBack) {
    const auto dir = make_test_dir("chart_data");
    DeviationPlot plot;
    plot.title = "D";
    plot.materials.push_back({"Type B", {30 * kDeg}, {2.0}, {1.0}});
    write_chart_json(deviation_json(plot), dir / "deviation.json");
    std::ifstream in(dir / "deviation.json");
    const json j = json::parse(in);
    EXPECT_EQ(j, deviation_json(plot));
}

}  // namespace
}  // namespace conepen::render
