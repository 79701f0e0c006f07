
#include "study_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <regex>
#include <set>

#include "chart_data.hpp"
#include "core/cone_geometry.hpp"
#include "core/error.hpp"
#include "core/path_inside.hpp"
#include "core/units.hpp"
#include "io/run_file.hpp"
#include "json_values.hpp"
#include "paper_scale_charts.hpp"
#include "paper_scale_maps.hpp"
#include "pile_convergence.hpp"
#include "run_views.hpp"
#include "study/sandpile_summary.hpp"
#include "study/study_json.hpp"

namespace conepen::render {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The run file of an index entry: its `path` relative to DIR, else DIR/<run>/run.h5; never a
// file outside DIR (InputError).
fs::path run_file(const fs::path& dir, const json& entry) {
    return path_inside(dir, text_or(entry, "path", text_or(entry, "run", "") + "/run.h5"),
                       (dir / "study.json").string(), "runs[].path");
}

render::EquivalenceSeries equivalence_series(const json& bins, const std::string& label,
                                             const std::string& engine) {
    return {label, engine, numbers_of(bins, "mean_N"), numbers_of(bins, "se_N")};
}

// The per-bin comparison: one panel per law both engines ran, and one of conepen's Jiang law
// against its epsd3 (what the rolling law does).
json equivalence_plot(const json& eq) {
    render::EquivalencePlot plot;
    plot.title = "F_z by depth bin, mean over the pushes (bar: 1 SE)";
    for (const json& b : eq.value("bins_m", json::array()))
        plot.z_p.push_back(0.5 * (b.at(0).get<double>() + b.at(1).get<double>()));
    const json models = eq.value("models", json::object());
    for (const char* law : {"none", "epsd3"}) {
        if (!models.contains(law)) continue;
        const json& m = models[law];
        const std::string name = std::string(law) == "none" ? "no rolling resistance" : "epsd3";
        render::EquivalencePanel p;
        p.title = "Both engines, " + name;
        p.series.push_back(equivalence_series(m.at("conepen"), "conepen", "conepen"));
        p.series.push_back(equivalence_series(m.at("liggghts"), "LIGGGHTS 3.8", "liggghts"));
        p.bias = number_or_nan(m, "mean_bias");
        p.bias_se = number_or_nan(m, "mean_bias_se");
        plot.panels.push_back(p);
    }
    const json effects = eq.value("law_effects", json::object());
    if (effects.contains("jiang_vs_epsd3") && models.contains("epsd3")) {
        const json& e = effects["jiang_vs_epsd3"];
        render::EquivalencePanel p;
        p.title = "conepen, Jiang (Eq. 4) against epsd3";
        p.series.push_back(equivalence_series(e.at("a"), "conepen, Jiang", "conepen"));
        p.series.push_back(
            equivalence_series(models["epsd3"].at("conepen"), "conepen, epsd3", "conepen"));
        p.bias = number_or_nan(e, "mean_bias");
        p.bias_se = number_or_nan(e, "mean_bias_se");
        plot.panels.push_back(p);
    }
    return render::equivalence_json(plot);
}

// Fig. 3 for one material: every run of it, sorted by Theta.
render::ForceDepthPlot material_force_depth(const fs::path& dir, const json& all_runs,
                                            const std::string& material) {
    std::vector<const json*> runs;
    for (const json& r : all_runs)
        if (text_or(r, "material", "") == material) runs.push_back(&r);
    std::sort(runs.begin(), runs.end(), [](const json* a, const json* b) {
        return number_or_nan(*a, "theta_deg") < number_or_nan(*b, "theta_deg");
    });
    render::ForceDepthPlot plot;
    plot.material = material;
    std::string models = " (no phi: models not drawn)";
    for (const json* r : runs) {
        const RunReader reader(run_file(dir, *r).string());
        RunForceDepth fd = load_force_depth(reader);
        plot.runs.push_back(text_or(*r, "run", fd.run_name));
        for (auto part : {&render::ForceDepthPlot::dem, &render::ForceDepthPlot::malt,
                          &render::ForceDepthPlot::modified})
            for (auto& c : fd.plot.*part) (plot.*part).push_back(std::move(c));
        if (fd.phi_paper) {
            models = "";
            plot.phi_paper = fd.phi_paper;
            plot.k_phi = fd.k_phi;
            plot.k_phi_label = fd.k_phi_label;
        }
    }
    plot.title = type_label(material) + models;
    return plot;
}

}  // namespace

std::vector<std::string> render_study_figures(const json& index, const std::string& study_dir,
                                              const std::string& out_dir, bool quiet) {
    const fs::path dir(study_dir), figures = fs::path(out_dir) / "figures";
    std::vector<std::string> failures;
    std::error_code ec;
    fs::create_directories(figures, ec);
    if (ec) return {fmt::format("{}: cannot create: {}", figures.string(), ec.message())};
    const auto attempt = [&](const std::string& name, const std::function<json()>& f) {
        const fs::path file = figures / name;
        try {
            const auto start = std::chrono::steady_clock::now();
            render::write_chart_json(f(), file);
            const std::chrono::duration<double> s = std::chrono::steady_clock::now() - start;
            fmt::print("{}  ({:.1f} s)\n", file.string(), s.count());
        } catch (const std::exception& e) {
            failures.push_back(fmt::format("{}: {}", file.string(), e.what()));
        }
    };
    const auto skip = [&](const std::string& name, const std::string& why) {
        if (!quiet) fmt::print("{}  skipped: {}\n", (figures / name).string(), why);
    };
    const json materials = index.value("materials", json::array());
    const json runs = index.value("runs", json::array());

    // Fig. 3, one chart per material.
    for (std::size_t m = 0; m < materials.size(); ++m) {
        const std::string material = text_or(materials[m], "name", "");
        const std::string name = study::force_depth_figure_name(material);
        const bool has_run = std::any_of(runs.begin(), runs.end(), [&](const json& r) {
            return text_or(r, "material", "") == material;
        });
        if (!has_run) {  // e.g. a material whose runs all failed: only its sandpile exists
            skip(name, "no finished penetration run of material " + material);
            continue;
        }
        attempt(name, [&] {
            return render::force_depth_json(material_force_depth(dir, runs, material));
        });
    }

    // Fig. 4: D_MALT and D_TS against Theta, per material.
    render::DeviationPlot deviation;
    deviation.title = "Deviation from MALT (D_MALT) and from the modified model (D_TS)";
    std::size_t d_values = 0;
    for (std::size_t m = 0; m < materials.size(); ++m) {
        render::DeviationSeries s;
        const std::string material = text_or(materials[m], "name", "");
        s.material = type_label(material);
        for (const json& r : runs) {
            if (text_or(r, "material", "") != material) continue;
            s.theta.push_back(deg_to_rad(number_or_nan(r, "theta_deg")));
            s.d_malt.push_back(number_or_nan(r, "D_MALT"));
            s.d_ts.push_back(number_or_nan(r, "D_TS"));
            d_values += std::isfinite(s.d_malt.back()) + std::isfinite(s.d_ts.back());
        }
        if (!s.theta.empty()) deviation.materials.push_back(std::move(s));
    }
    if (d_values > 0)
        attempt("deviation.json", [&] { return render::deviation_json(deviation); });
    else
        skip("deviation.json", "no run has D_MALT or D_TS");

    // Fig. 2: the sandpiles.
    const json sandpiles = index.value("sandpiles", json::array());
    if (!sandpiles.empty()) {
        attempt("sandpiles.json", [&] {
            render::SandpilePlot plot;
            plot.title = "Sandpiles: surface profiles and the fitted flanks (slope tan phi)";
            plot.x_title = "r, distance from the pile's axis (mm)";
            for (const json& p : sandpiles) {
                const study::SandpileProfileData d =
                    study::read_sandpile_profile(run_file(dir, p).string());
                const std::string material = text_or(p, "material", d.material);
                const std::string label = type_label(material);
                if (!(d.r_to > d.r_from)) {  // no flank fitted: the profile alone, and why
                    plot.profiles.push_back(
                        {fmt::format("{} (no fit: {})", label, text_or(p, "fit_status", "?")),
                         material, d.r, d.h});
                    continue;
                }
                plot.profiles.push_back({label, material, d.r, d.h});
                plot.fits.push_back(
                    {fmt::format("{}: fit, phi = {:.1f} deg", label, rad_to_deg(d.phi)), material,
                     d.r_from, d.r_to, -d.slope, d.intercept, d.phi});
            }
            return render::sandpile_json(plot);
        });
    } else {
        skip("sandpiles.json", "the study has no sandpiles");
    }

    // Speed against error.
    const json speed = index.value("speed_error", json());
    if (speed.is_object()) {
        attempt("speed_error.json", [&] {
            render::SpeedErrorPlot plot;
            // The reference is named in the report's text; a title holds the measure only.
            plot.title = "Speed against error of D_MALT";
            plot.error_title = "error of D_MALT against the reference (-)";
            double lo = INFINITY, hi = 0;
            std::map<std::string, double> wall_of;  // a setting's wall time, by its name
            for (const json& row : speed.value("rows", json::array())) {
                plot.points.push_back({text_or(row, "setting", ""), number_or_nan(row, "wall_s"),
                                       number_or_nan(row, "err_D_MALT")});
                wall_of[plot.points.back().label] = plot.points.back().wall_time;
                const double e = plot.points.back().error;
                if (e > 0 && std::isfinite(e)) lo = std::min(lo, e), hi = std::max(hi, e);
            }
            // Errors over more than a decade: a log axis, on which the reference (0) is left
            // out, as it is the point the others are measured from.
            plot.log_error = hi > 10 * lo;
            // A setting's repeats on other beds ("<setting>_seed<k>") stand beside it without a
            // label of their own, which would only pile up on its label; those of a setting
            // that is not drawn (the reference on a log axis) keep theirs.
            std::set<std::string> drawn;
            for (const auto& p : plot.points)
                if (std::isfinite(p.error) && (!plot.log_error || p.error > 0))
                    drawn.insert(p.label);
            static const std::regex repeat("(.*)_seed[0-9]+");
            for (auto& p : plot.points) {
                std::smatch m;
                if (std::regex_match(p.label, m, repeat) && drawn.count(m[1].str()))
                    p.label.clear();
            }
            // A setting that ran on several beds: its mean error over them against the
            // reference's mean (setting_bias), at the mean wall time of its beds, carries the
            // setting's name; its single beds stand unlabelled around it.
            plot.points_legend = "one bed, against the reference's first";
            plot.means_legend = "a setting's beds averaged, against the reference's (bar: 1 SE)";
            std::set<std::string> averaged;
            for (const json& b : speed.value("setting_bias", json::array())) {
                const json beds = b.value("settings", json::array());
                double wall = 0;
                int n = 0;
                for (const json& bed : beds) {
                    const auto it =
                        bed.is_string() ? wall_of.find(bed.get<std::string>()) : wall_of.end();
                    if (it == wall_of.end() || !std::isfinite(it->second)) continue;
                    wall += it->second;
                    ++n;
                    averaged.insert(it->first);
                }
                if (n == 0) continue;
                plot.means.push_back({fmt::format("{} ({} beds)", text_or(b, "setting", ""), n),
                                      wall / n, number_or_nan(b, "err_D_MALT"),
                                      number_or_nan(b, "bias_se_mean")});
            }
            for (auto& p : plot.points)
                if (averaged.count(p.label)) p.label.clear();
            return render::speed_error_json(plot);
        });
    } else {
        skip("speed_error.json", "the study has no speed-against-error comparison");
    }

    // conepen against LIGGGHTS on one bed (data/reference/equivalence/results.json).
    const json eq = index.value("equivalence", json());
    if (eq.is_object()) {
        attempt("equivalence.json", [&] { return equivalence_plot(eq); });
    } else {
        skip("equivalence.json", "the study has no engine comparison");
    }

    // The runs at the paper's own scale (data/reference/paper_scale/index.json).
    const json ps = index.value("paper_scale", json());
    if (ps.is_object() && !ps.value("runs", json::array()).empty()) {
        attempt("paper_scale.json",
                [&] { return render::force_depth_json(paper_scale_force_depth(ps)); });
        attempt("paper_scale_beta.json",
                [&] { return render::intervals_json(paper_scale_beta(ps)); });
        attempt("paper_scale_deviation.json",
                [&] { return render::deviation_json(paper_scale_deviation(ps, runs)); });
        // Fig. 5 of each push, from its stored maps: figures/paper_scale/<name>.png.
        for (const json& r : ps["runs"]) {
            if (!at_own_size(r)) continue;
            const std::string name = text_or(r, "name", "");
            const fs::path png = figures / "paper_scale" / (name + ".png");
            try {
                if (name.empty() || name.find('/') != std::string::npos || name[0] == '.')
                    throw InputError({"study.json", 0, "paper_scale.runs[].name"}, name,
                                     "not a file name", "the push's folder name");
                fs::create_directories(png.parent_path());
                const double seconds = render::render_paper_scale_map(r, png).image.seconds;
                fmt::print("{}  ({:.1f} s)\n", png.string(), seconds);
            } catch (const std::exception& e) {
                failures.push_back(fmt::format("{}: {}", png.string(), e.what()));
            }
        }
    } else {
        skip("paper_scale.json", "no run at the paper's scale is stored");
    }

    // phi against the pile's size (data/reference/piles/results.json).
    const json piles = index.value("piles", json());
    const render::IntervalPlot phi_of_n =
        piles.is_object() ? render::pile_convergence_plot(piles) : render::IntervalPlot{};
    if (!phi_of_n.series.empty()) {
        attempt("piles.json", [&] { return render::intervals_json(phi_of_n); });
    } else {
        skip("piles.json", "no pile series with a measured phi is stored");
    }
    return failures;
}

}  // namespace conepen::render
