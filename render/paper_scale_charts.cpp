#include "paper_scale_charts.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/cone_geometry.hpp"
#include "core/units.hpp"
#include "json_values.hpp"
#include "models/resistive_force.hpp"
#include "run_views.hpp"

namespace conepen::render {

using nlohmann::json;

bool at_own_size(const json& run) {
    const auto it = run.find("cone_scale");
    return it == run.end() || !it->is_number() || std::abs(it->get<double>() - 1.0) < 1e-9;
}

ForceDepthPlot paper_scale_force_depth(const json& ps) {
    render::ForceDepthPlot plot;
    plot.title = "At the paper's scale: Type B, the cones at their own size";
    for (const json& r : ps.value("runs", json::array())) {
        if (!at_own_size(r)) continue;  // the beta(R/d) series has its own chart
        render::RunForceDepth v;
        v.run_name = text_or(r, "name", "");
        v.theta = deg_to_rad(number_or_nan(r, "theta_deg"));
        const double phi = number_or_nan(r, "phi_paper_deg"), k = number_or_nan(r, "K_phi");
        if (std::isfinite(phi) && std::isfinite(k)) {
            v.phi_paper = deg_to_rad(phi);
            v.k_phi = k;
            v.k_phi_label = text_or(r, "K_phi_label", "");
        }
        const ConeGeometry cone{v.theta, number_or_nan(r, "R_m"), r.value("shaft_height_m", 0.0)};
        models::BedProperties bed;
        bed.grain_density = number_or_nan(r, "grain_density_kg_m3");
        bed.packing_fraction = number_or_nan(r, "psi_bulk");
        const json force = r.value("force", json::object());
        render::add_force_depth(v, numbers_of(force, "tip_depth_m"), numbers_of(force, "force_z_N"),
                                cone, bed);
        const std::string name = v.run_name;
        const auto box_end = name.find("mm_");
        plot.labels.push_back(
            fmt::format("\u0398 = {:.0f}\u00b0, {}", number_or_nan(r, "theta_deg"),
                        box_end == std::string::npos ? name : name.substr(box_end + 3)));
        plot.runs.push_back(name);
        for (auto part : {&render::ForceDepthPlot::dem, &render::ForceDepthPlot::malt,
                          &render::ForceDepthPlot::modified})
            for (auto& c : v.plot.*part) (plot.*part).push_back(std::move(c));
        if (v.phi_paper) {
            plot.phi_paper = v.phi_paper;
            plot.k_phi = v.k_phi;
            plot.k_phi_label = v.k_phi_label;
        }
        plot.material = text_or(r, "material", plot.material);
    }
    return plot;
}

IntervalPlot paper_scale_beta(const json& ps) {
    render::IntervalPlot plot;
    plot.title = "beta_meas against R/d, Type B (Table 1's grains)";
    plot.x_title = "R / d, cone radius in mean grain diameters (-)";
    plot.y_title = "beta_meas (deg)";
    plot.y_unit = "deg";
    plot.log_x = true;
    std::map<std::pair<long, std::string>, render::IntervalSeries> series;
    std::map<std::pair<long, std::string>, int> left_out;
    std::set<long> beta_pred;  // in 0.1 deg
    for (const json& r : ps.value("runs", json::array())) {
        const double theta = number_or_nan(r, "theta_deg"), x = number_or_nan(r, "r_over_d");
        if (!std::isfinite(theta) || !std::isfinite(x)) continue;
        const double pred = number_or_nan(r, "beta_pred_deg");
        if (std::isfinite(pred)) beta_pred.insert(std::lround(10 * pred));
        const json betas = r.value("beta", json::object());  // items() must not outlive it
        for (const auto& [definition, b] : betas.items()) {
            const auto key = std::pair{std::lround(theta), definition};
            const double y = number_or_nan(b, "deg");
            if (!std::isfinite(y)) continue;
            if (!b.value("zone", json()).is_boolean() || !b["zone"].get<bool>()) {
                ++left_out[key];
                continue;
            }
            render::IntervalSeries& s = series[key];
            const json ci = b.value("ci_deg", json());
            const bool has_ci =
                ci.is_array() && ci.size() == 2 && ci[0].is_number() && ci[1].is_number();
            s.x.push_back(x);
            s.y.push_back(y);
            s.lo.push_back(has_ci ? ci[0].get<double>() : std::nan(""));
            s.hi.push_back(has_ci ? ci[1].get<double>() : std::nan(""));
        }
    }
    for (auto& [key, s] : series) {
        std::string name = key.second;
        if (name.rfind("eps_", 0) == 0) name = "eps = " + name.substr(4);
        std::replace(name.begin(), name.end(), '_', ' ');
        s.label = fmt::format("\u0398 = {}\u00b0, {}", key.first, name);
        if (const auto it = left_out.find(key); it != left_out.end())
            s.label += fmt::format(" ({} without a zone left out)", it->second);
        plot.series.push_back(std::move(s));
    }
    for (long b : beta_pred)
        plot.references.push_back(
            {fmt::format("beta_pred = pi/4 - phi/2 = {:.1f} deg (the paper's phi)", 0.1 * b),
             0.1 * b, ""});
    return plot;
}

DeviationPlot paper_scale_deviation(const json& ps, const json& study_runs) {
    DeviationPlot plot;
    plot.title = "D_MALT and D_TS at the paper's scale, against this study's runs";
    // {material: {Theta in 0.1 deg: (D_MALT values, D_TS values)}} of the reference pushes.
    using Values = std::pair<std::vector<double>, std::vector<double>>;
    std::map<std::string, std::map<long, Values>> awake, all;
    for (const json& r : ps.value("runs", json::array())) {
        if (!at_own_size(r)) continue;
        const double theta = number_or_nan(r, "theta_deg");
        if (!std::isfinite(theta)) continue;
        const std::string material = text_or(r, "material", "");
        const bool is_awake = !(number_or_nan(r, "asleep_share") > 0.0);
        for (auto* group : {&all, &awake}) {
            if (group == &awake && !is_awake) continue;
            Values& v = (*group)[material][std::lround(10 * theta)];
            v.first.push_back(number_or_nan(r, "D_MALT"));
            v.second.push_back(number_or_nan(r, "D_TS"));
        }
    }
    const auto mean = [](const std::vector<double>& v) {
        double sum = 0;
        int n = 0;
        for (double x : v)
            if (std::isfinite(x)) sum += x, ++n;
        return n ? sum / n : std::nan("");
    };
    for (const auto& [material, by_theta] : all) {
        const auto& use = awake.count(material) ? awake.at(material) : by_theta;
        DeviationSeries s;
        s.material = type_label(material) + (awake.count(material)
                                                 ? " at the paper's scale"
                                                 : " at the paper's scale (sleeping grains)");
        for (const auto& [theta, v] : use) {
            s.theta.push_back(deg_to_rad(0.1 * static_cast<double>(theta)));
            s.d_malt.push_back(mean(v.first));
            s.d_ts.push_back(mean(v.second));
        }
        plot.materials.push_back(std::move(s));
        // The study's runs of the material, in order of Theta.
        std::vector<std::pair<double, const json*>> mine;
        for (const json& r : study_runs)
            if (text_or(r, "material", "") == material &&
                std::isfinite(number_or_nan(r, "theta_deg")))
                mine.emplace_back(number_or_nan(r, "theta_deg"), &r);
        std::sort(mine.begin(), mine.end(),
                  [](const auto& a, const auto& b) { return a.first < b.first; });
        if (mine.empty()) continue;
        DeviationSeries study;
        study.material = type_label(material) + ", this study";
        for (const auto& [theta, r] : mine) {
            study.theta.push_back(deg_to_rad(theta));
            study.d_malt.push_back(number_or_nan(*r, "D_MALT"));
            study.d_ts.push_back(number_or_nan(*r, "D_TS"));
        }
        plot.materials.push_back(std::move(study));
    }
    return plot;
}

}  // namespace conepen::render
