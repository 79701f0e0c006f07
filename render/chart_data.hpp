// The data of the 2-D charts of a run and a study, as small JSON files that reports/charts.py
// draws (the report never reads the run files): render/ computes the curves from the run file
// (the models of Iikawa & Katsuragi, run_views.hpp), reports/ only draws them.
//
//   force_depth (Fig. 3)  {"chart": "force_depth", "title", "material", "phi_paper_deg"|null,
//                          "K_phi"|null, "K_phi_label", "curves": [{"theta_deg", "run",
//                          "z_p": [m], "F_z": [N], "malt": {"z_p", "F_z"}|null,
//                          "modified": {"z_p", "F_z"}|null}]}
//   deviation (Fig. 4)    {"chart": "deviation", "title", "series": [{"material",
//                          "theta_deg": [deg], "D_MALT": [-], "D_TS": [-]}]}
//   sandpiles (Fig. 2)    {"chart": "sandpiles", "title", "x_title", "profiles": [{"label",
//                          "material", "r": [m], "h": [m]}], "fits": [{"label", "material",
//                          "r_from", "r_to" [m], "slope" [-], "intercept" [m], "phi_deg"}]}
//   speed_error           {"chart": "speed_error", "title", "error_title", "log_error",
//                          "points": [{"label", "wall_s", "error"}], "means": [{"label",
//                          "wall_s", "error", "standard_error"}], "points_legend",
//                          "means_legend"}
//   equivalence           {"chart": "equivalence", "title", "z_p": [m] (bin centres),
//                          "panels": [{"title", "series": [{"label", "engine", "mean": [N],
//                          "se": [N]}], "bias", "bias_se"}]}
//   intervals             {"chart": "intervals", "title", "x_title", "y_title", "log_x",
//                          "series": [{"label", "x": [], "y": [], "lo": [], "hi": [],
//                          "material"?}], "references": [{"label", "y", "material"?}],
//                          "curves": [{"label", "x": [], "y": [], "material"?}]}: points with
//                          their intervals (beta against R/d, phi against the pile size),
//                          horizontal lines for what they are measured against, and fitted
//                          curves; a "material" colours its item as that material's (absent
//                          where none is named); units {"x", "y"}
// Values that are not finite are written as null. Every file has "units" naming the unit of
// each array key.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace conepen::render {

struct ForceCurve {
    double theta = 0.0;         // Θ [rad]
    std::vector<double> depth;  // z_p [m]
    std::vector<double> force;  // F_z [N]
};

// F_z(z_p) of one material's (or one run's) cones: the DEM curves and the models.
struct ForceDepthPlot {
    std::string title;                 // e.g. "Type B: phi = 25.0 deg (paper), ..."
    std::string material;              // "B", or empty
    std::vector<std::string> runs;     // one per DEM curve; may be empty
    std::vector<std::string> labels;   // one per DEM curve, in place of its Θ; may be empty
    std::vector<ForceCurve> dem;       // one per cone
    std::vector<ForceCurve> malt;      // Eq. (1), one per cone; may be empty
    std::vector<ForceCurve> modified;  // Eq. (7), one per cone; may be empty
    std::optional<double> phi_paper;   // [rad]
    double k_phi = 0.0;                // [-], 0 when phi is unknown
    std::string k_phi_label;
};

struct DeviationSeries {
    std::string material;        // e.g. "Type A"
    std::vector<double> theta;   // Θ [rad]
    std::vector<double> d_malt;  // D_MALT [-], one per Θ
    std::vector<double> d_ts;    // D_TS [-], one per Θ
};

struct DeviationPlot {
    std::string title;
    std::vector<DeviationSeries> materials;
};

struct SandpileProfile {
    std::string label;      // e.g. "Type B"
    std::string material;   // "B"
    std::vector<double> x;  // distance from the pile's axis [m]
    std::vector<double> h;  // surface height [m]
};

// h = slope x + intercept over [x_from, x_to]
struct FittedLine {
    std::string label;                // e.g. "Type B: fit, phi = 25.0 deg"
    std::string material;             // "B"
    double x_from = 0.0, x_to = 0.0;  // [m]
    double slope = 0.0;               // [-]
    double intercept = 0.0;           // [m]
    double phi = 0.0;                 // [rad]
};

struct SandpilePlot {
    std::string title;
    std::string x_title = "x (mm)";
    std::vector<SandpileProfile> profiles;
    std::vector<FittedLine> fits;
};

struct SpeedErrorPoint {
    std::string label;       // empty: the marker alone
    double wall_time = 0.0;  // [s]
    double error = 0.0;      // in the units of SpeedErrorPlot::error_title
};

struct SpeedErrorMean {
    std::string label;
    double wall_time = 0.0;       // [s], mean over the beds
    double error = 0.0;           // in the units of SpeedErrorPlot::error_title
    double standard_error = 0.0;  // [same], >= 0 (0: no bar)
};

struct SpeedErrorPlot {
    std::string title;
    std::string error_title;
    std::vector<SpeedErrorPoint> points;
    std::vector<SpeedErrorMean> means;
    std::string points_legend = "one run", means_legend = "mean over repeats (bar: 1 SE)";
    bool log_error = false;  // errors span decades: a log axis without the points <= 0
};

// One engine's per-bin means of F_z with their standard errors.
struct EquivalenceSeries {
    std::string label, engine;     // "LIGGGHTS 3.8, epsd3"; "conepen" or "liggghts"
    std::vector<double> mean, se;  // [N]
};
struct EquivalencePanel {
    std::string title;
    std::vector<EquivalenceSeries> series;
    double bias = 0, bias_se = 0;  // mean over bins of the first / second series - 1 [-]
};
struct EquivalencePlot {
    std::string title;
    std::vector<double> z_p;  // bin centres [m]
    std::vector<EquivalencePanel> panels;
};

// Points with an interval [lo, hi] each (NaN: no interval, the point alone).
// `material`, where not empty, colours the item as that material's in the report.
struct IntervalSeries {
    std::string label;
    std::vector<double> x, y, lo, hi;
    std::string material;
};
struct ReferenceLine {
    std::string label;
    double y = 0.0;
    std::string material;
};
struct CurveLine {  // a fitted curve, drawn as a line through its points
    std::string label;
    std::vector<double> x, y;
    std::string material;
};
struct IntervalPlot {
    std::string title, x_title, y_title;
    std::string x_unit = "1", y_unit = "1";
    bool log_x = false;
    std::vector<IntervalSeries> series;
    std::vector<ReferenceLine> references;
    std::vector<CurveLine> curves;
};

// The JSON documents described above. Throw InputError when a DEM curve's or a series' arrays
// differ in length.
nlohmann::json force_depth_json(const ForceDepthPlot& plot);
nlohmann::json deviation_json(const DeviationPlot& plot);
nlohmann::json sandpile_json(const SandpilePlot& plot);
nlohmann::json speed_error_json(const SpeedErrorPlot& plot);
nlohmann::json equivalence_json(const EquivalencePlot& plot);
nlohmann::json intervals_json(const IntervalPlot& plot);

// Writes `chart` to `file` (through a temporary name, so a reader never sees half a file).
void write_chart_json(const nlohmann::json& chart, const std::filesystem::path& file);

}  // namespace conepen::render
