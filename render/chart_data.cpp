#include "chart_data.hpp"

#include <fmt/format.h>

#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"
#include "study/run_summary.hpp"

namespace conepen::render {

namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(); }

json numbers(const std::vector<double>& v, double scale = 1.0) {
    json a = json::array();
    for (double x : v) a.push_back(number(scale * x));
    return a;
}

void same_length(std::size_t a, std::size_t b, const std::string& what) {
    if (a != b)
        throw InputError({"chart data", 0, what}, fmt::format("{} against {}", a, b),
                         "arrays of different lengths");
}

json curve(const ForceCurve& c) {
    same_length(c.depth.size(), c.force.size(), "z_p, F_z");
    return {{"z_p", numbers(c.depth)}, {"F_z", numbers(c.force)}};
}

// The model curve of the cone with Θ = theta, or null.
json model_of(const std::vector<ForceCurve>& curves, double theta) {
    for (const ForceCurve& c : curves)
        if (c.theta == theta) return curve(c);
    return nullptr;
}

}  // namespace

json force_depth_json(const ForceDepthPlot& plot) {
    json curves = json::array();
    for (std::size_t k = 0; k < plot.dem.size(); ++k) {
        const ForceCurve& c = plot.dem[k];
        json entry = curve(c);
        entry["theta_deg"] = number(rad_to_deg(c.theta));
        entry["run"] = k < plot.runs.size() ? json(plot.runs[k]) : json();
        if (k < plot.labels.size()) entry["label"] = plot.labels[k];
        entry["malt"] = model_of(plot.malt, c.theta);
        entry["modified"] = model_of(plot.modified, c.theta);
        curves.push_back(std::move(entry));
    }
    return {{"chart", "force_depth"},
            {"title", plot.title},
            {"material", plot.material},
            {"phi_paper_deg", plot.phi_paper ? number(rad_to_deg(*plot.phi_paper)) : json()},
            {"K_phi", plot.phi_paper ? number(plot.k_phi) : json()},
            {"K_phi_label", plot.k_phi_label},
            {"units", {{"z_p", "m"}, {"F_z", "N"}, {"theta_deg", "deg"}}},
            {"curves", curves}};
}

json deviation_json(const DeviationPlot& plot) {
    json series = json::array();
    for (const DeviationSeries& s : plot.materials) {
        same_length(s.theta.size(), s.d_malt.size(), s.material + ": theta, D_MALT");
        same_length(s.theta.size(), s.d_ts.size(), s.material + ": theta, D_TS");
        series.push_back({{"material", s.material},
                          {"theta_deg", numbers(s.theta, rad_to_deg(1.0))},
                          {"D_MALT", numbers(s.d_malt)},
                          {"D_TS", numbers(s.d_ts)}});
    }
    return {{"chart", "deviation"},
            {"title", plot.title},
            {"units", {{"theta_deg", "deg"}, {"D_MALT", "1"}, {"D_TS", "1"}}},
            {"series", series}};
}

json sandpile_json(const SandpilePlot& plot) {
    json profiles = json::array(), fits = json::array();
    for (const SandpileProfile& p : plot.profiles) {
        same_length(p.x.size(), p.h.size(), p.label + ": r, h");
        profiles.push_back({{"label", p.label},
                            {"material", p.material},
                            {"r", numbers(p.x)},
                            {"h", numbers(p.h)}});
    }
    for (const FittedLine& f : plot.fits)
        fits.push_back({{"label", f.label},
                        {"material", f.material},
                        {"r_from", number(f.x_from)},
                        {"r_to", number(f.x_to)},
                        {"slope", number(f.slope)},
                        {"intercept", number(f.intercept)},
                        {"phi_deg", number(rad_to_deg(f.phi))}});
    return {{"chart", "sandpiles"},
            {"title", plot.title},
            {"x_title", plot.x_title},
            {"units", {{"r", "m"}, {"h", "m"}, {"r_from", "m"}, {"r_to", "m"}, {"intercept", "m"}}},
            {"profiles", profiles},
            {"fits", fits}};
}

json speed_error_json(const SpeedErrorPlot& plot) {
    json points = json::array(), means = json::array();
    for (const SpeedErrorPoint& p : plot.points)
        points.push_back(
            {{"label", p.label}, {"wall_s", number(p.wall_time)}, {"error", number(p.error)}});
    for (const SpeedErrorMean& m : plot.means)
        means.push_back({{"label", m.label},
                         {"wall_s", number(m.wall_time)},
                         {"error", number(m.error)},
                         {"standard_error", number(m.standard_error)}});
    return {{"chart", "speed_error"},
            {"title", plot.title},
            {"error_title", plot.error_title},
            {"log_error", plot.log_error},
            {"units", {{"wall_s", "s"}}},
            {"points", points},
            {"means", means},
            {"points_legend", plot.points_legend},
            {"means_legend", plot.means_legend}};
}

void write_chart_json(const nlohmann::json& chart, const std::filesystem::path& file) {
    study::write_json_file(file.string(), chart);
}

json equivalence_json(const EquivalencePlot& plot) {
    json panels = json::array();
    for (const EquivalencePanel& p : plot.panels) {
        json series = json::array();
        for (const EquivalenceSeries& e : p.series) {
            if (e.mean.size() != plot.z_p.size() || e.se.size() != plot.z_p.size())
                throw InputError({"", 0, "equivalence"}, e.label,
                                 "a series' bins differ from the depth bins",
                                 fmt::format("{} bins", plot.z_p.size()));
            series.push_back({{"label", e.label},
                              {"engine", e.engine},
                              {"mean", numbers(e.mean)},
                              {"se", numbers(e.se)}});
        }
        panels.push_back({{"title", p.title},
                          {"series", series},
                          {"bias", number(p.bias)},
                          {"bias_se", number(p.bias_se)}});
    }
    return {{"chart", "equivalence"},
            {"title", plot.title},
            {"units", {{"z_p", "m"}, {"mean", "N"}, {"se", "N"}}},
            {"z_p", numbers(plot.z_p)},
            {"panels", panels}};
}

json intervals_json(const IntervalPlot& plot) {
    json series = json::array();
    for (const IntervalSeries& e : plot.series) {
        const std::size_t n = e.x.size();
        if (e.y.size() != n || e.lo.size() != n || e.hi.size() != n)
            throw InputError({"", 0, "intervals"}, e.label, "x, y, lo and hi differ in length",
                             fmt::format("{} values each", n));
        json s = {{"label", e.label},
                  {"x", numbers(e.x)},
                  {"y", numbers(e.y)},
                  {"lo", numbers(e.lo)},
                  {"hi", numbers(e.hi)}};
        if (!e.material.empty()) s["material"] = e.material;
        series.push_back(std::move(s));
    }
    json references = json::array();
    for (const ReferenceLine& r : plot.references) {
        json line = {{"label", r.label}, {"y", number(r.y)}};
        if (!r.material.empty()) line["material"] = r.material;
        references.push_back(std::move(line));
    }
    json curves = json::array();
    for (const CurveLine& c : plot.curves) {
        if (c.y.size() != c.x.size())
            throw InputError({"", 0, "intervals"}, c.label, "a curve's x and y differ in length",
                             fmt::format("{} values each", c.x.size()));
        json curve = {{"label", c.label}, {"x", numbers(c.x)}, {"y", numbers(c.y)}};
        if (!c.material.empty()) curve["material"] = c.material;
        curves.push_back(std::move(curve));
    }
    return {{"chart", "intervals"},    {"title", plot.title},
            {"x_title", plot.x_title}, {"y_title", plot.y_title},
            {"log_x", plot.log_x},     {"units", {{"x", plot.x_unit}, {"y", plot.y_unit}}},
            {"series", series},        {"references", references},
            {"curves", curves}};
}

}  // namespace conepen::render
