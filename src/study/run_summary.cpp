#include "study/run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "core/scene.hpp"
#include "core/units.hpp"
#include "io/run_analysis.hpp"
#include "io/run_file.hpp"
#include "models/deviation_ratios.hpp"
#include "models/fit_window.hpp"
#include "models/k_phi.hpp"
#include "models/loglog_slope.hpp"
#include "models/penetration_volume.hpp"
#include "models/tip_shape_factor.hpp"
#include "models/virtual_mass.hpp"
#ifdef CONEPEN_HAVE_ANALYSIS
#include "analysis/analyze_run.hpp"
#include "study/analysis_record.hpp"
#endif

namespace conepen::study {

namespace {
nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
}  // namespace

nlohmann::json virtual_mass_keys(double grain_volume, double psi, double theta, double radius,
                                 double tip_depth) {
    nlohmann::json j = {{"sz_virtual_mass_factor", nullptr}, {"beta_eff_deg", nullptr}};
    if (!(tip_depth > 0.0) || !std::isfinite(tip_depth) || !(grain_volume >= 0.0) ||
        !std::isfinite(grain_volume) || !(psi > 0.0 && psi <= 1.0))
        return j;
    const models::VirtualMass v =
        models::sz_virtual_mass(grain_volume / psi, theta, radius, tip_depth);
    j["sz_virtual_mass_factor"] = v.factor;
    j["beta_eff_deg"] = rad_to_deg(v.beta_eff);
    return j;
}

void write_json_file(const std::string& path, const nlohmann::json& j) {
    write_file_atomically(path, j.dump(2) + "\n");
}

nlohmann::json run_summary(const std::string& run_path, const std::string& run_name,
                           const std::string& material, const std::string& cone,
                           std::optional<double> phi_measured) {
    const RunReader r(run_path);
    const Series s = r.series();
    const Provenance prov = r.provenance();
    const double theta = r.scalar("scene", "intruder/half_angle");
    const double radius = r.scalar("scene", "intruder/radius");
    const double phi_paper = r.has_scalar("scene", "material/repose_angle_paper")
                                 ? r.scalar("scene", "material/repose_angle_paper")
                                 : std::nan("");
    // The models use the paper's phi; a measured phi is recorded beside it (with its beta).
    const double phi = phi_paper;
    const double psi = r.scalar("bed", "psi_bulk");
    const double rho = r.scalar("scene", "material/density");

    nlohmann::json j;
    j["run"] = run_name;
    j["material"] = material;
    j["cone"] = cone;
    j["theta_deg"] = rad_to_deg(theta);
    j["R_m"] = radius;
    // The scale of the run: R over the bed's mean grain diameter (the paper's cones: 14.3, 21.5).
    j["r_over_d"] = r.has_scalar("bed", "mean_diameter")
                        ? number(radius / r.scalar("bed", "mean_diameter"))
                        : nlohmann::json();
    j["phi_deg"] = number(rad_to_deg(phi_paper));
    j["phi_measured_deg"] = phi_measured ? number(rad_to_deg(*phi_measured)) : nlohmann::json();
    j["psi_bulk"] = psi;
    j["n_particles"] = r.scalar("bed", "grains");
    j["box_width_m"] = r.has_scalar("scene", "bed/width")
                           ? nlohmann::json(r.scalar("scene", "bed/width"))
                           : nlohmann::json();
    j["frozen_grains"] =
        r.has_scalar("bed", "frozen_grains") ? r.scalar("bed", "frozen_grains") : 0.0;
    j["released_grains"] =
        r.has_scalar("bed", "released_grains") ? r.scalar("bed", "released_grains") : 0.0;
    j["asleep_share"] = r.has_scalar("bed", "asleep_share") ? r.scalar("bed", "asleep_share") : 0.0;
    // The steps this run simulated: its bed's settling (zero for the parts loaded from the
    // bed cache, which store no settling time) and its push. The engine's step counter also
    // counts the cached bed's steps, which would overstate the throughput.
    const double dt = r.has_scalar("scene", "numerics/dt") ? r.scalar("scene", "numerics/dt") : 0;
    const auto settle_steps = [&](const char* key) {
        return dt > 0 && r.has_scalar("bed", key) ? std::llround(r.scalar("bed", key) / dt) : 0LL;
    };
    const std::int64_t steps = (s.size() ? s.step.back() - s.step.front() : 0) +
                               settle_steps("preparation_time") + settle_steps("relaxation_time");
    j["n_steps"] = steps;
    j["wall_s"] = prov.wall_s;
    j["particle_steps_per_s"] =
        prov.wall_s > 0 ? r.scalar("bed", "grains") * static_cast<double>(steps) / prov.wall_s
                        : 0.0;
    j["status"] = r.status();
    // The stiffness check of a softened run: the largest contact overlap of the push.
    double peak = -1;
    for (double v : s.max_overlap)
        if (std::isfinite(v)) peak = std::max(peak, v);
    j["peak_overlap"] = peak >= 0 ? nlohmann::json(peak) : nlohmann::json();

    // The paper's fits end at base burial (its runs stop there); a run pushed on past it (a
    // margin, to let a stagnant zone grow under a blunt cone) is fitted up to burial only.
    const double z_burial = radius / std::tan(theta);
    const models::ForceSamples fit =
        models::samples_up_to_depth(s.tip_depth, s.force_z, z_burial * (1 + 1e-9));
    j["fit_depth_max_m"] = z_burial;

    if (std::isfinite(phi)) {
        MaterialSpec m;  // the run's material, for its K_phi_override; else K_phi from phi
        try {
            m = load_scene_string(r.resolved_toml(), run_path + ":/scene/resolved_toml").material;
        } catch (const std::exception&) {
            // An imported run may carry no scene of conepen's: K_phi from phi.
        }
        const models::KphiChoice k = models::choose_k_phi(m, phi);
        const models::TipShapeFactor tip = models::tip_shape_factor(theta, phi);
        j["K_phi"] = k.K_phi;
        j["K_phi_label"] = std::string(models::k_phi_source_label(k.source));
        j["beta_pred_deg"] = rad_to_deg(tip.beta);
        j["f_theta"] = tip.f;
        j["beta_pred_measured_phi_deg"] =
            phi_measured ? number(rad_to_deg(models::stagnant_zone_half_angle(*phi_measured)))
                         : nlohmann::json();
        models::PenetrationModel pm;
        pm.cone = {theta, radius, r.scalar("scene", "intruder/shaft_height")};
        pm.K_phi = k.K_phi;
        pm.f_theta = tip.f;
        pm.bed.grain_density = rho;
        pm.bed.packing_fraction = psi;
        const auto d = models::deviation_ratios(fit.z_p, fit.F_z, pm);
        j["D_MALT"] = number(d.D_MALT.value);
        j["D_TS"] = number(d.D_TS.value);
        j["K_DEM"] = number(d.K_DEM.value);
        j["D_MALT_se"] = number(d.D_MALT.standard_error);
    }
    const auto slope = models::loglog_slope(fit.z_p, fit.F_z);
    j["loglog_slope"] = number(slope.slope);
    j["loglog_slope_se"] = number(slope.standard_error);

    // The stagnant zone: from /analysis when the run has been analysed, else measured here
    // and read the same way.
    std::optional<RunAnalysis> a = read_run_analysis(run_path);
#ifdef CONEPEN_HAVE_ANALYSIS
    if (!a) {
        analysis::AnalysisOptions opt;
        if (std::isfinite(phi_paper)) opt.phi_paper = phi_paper;
        opt.phi_measured = phi_measured;
        a = record_of(analysis::analyze_run(r, opt), FrameStamp{});
    }
#endif
    if (a) {
        const StagnantZoneRecord& sz = a->sz;
        const bool fitted = sz.found && std::isfinite(sz.beta_meas);  // as analysis_json.cpp
        j["eps"] = sz.eps;
        j["sz_found"] = sz.found;
        j["sz_status"] = sz.status;
        j["sz_depth_m"] = sz.found ? number(sz.depth) : nlohmann::json(0.0);
        j["sz_volume_m3"] = number(sz.volume);
        j["sz_grain_volume_m3"] = number(sz.grain_volume);
        j.update(virtual_mass_keys(sz.grain_volume, r.scalar("bed", "psi_bulk"), theta, radius,
                                   a->tip_depth));
        j["beta_meas_deg"] = fitted ? number(rad_to_deg(sz.beta_meas)) : nlohmann::json();
        j["beta_ci_deg"] =
            fitted && std::isfinite(sz.beta_ci_lo) && std::isfinite(sz.beta_ci_hi)
                ? nlohmann::json::array({rad_to_deg(sz.beta_ci_lo), rad_to_deg(sz.beta_ci_hi)})
                : nlohmann::json();
        if (a->face_layer) {
            j["face_grains"] =
                std::llround(a->face_layer->grains);  // a count, as analyze writes it
            j["face_speed_min"] = number(a->face_layer->speed_min);
            j["face_speed_q25"] = number(a->face_layer->speed_q25);
            j["face_speed_median"] = number(a->face_layer->speed_median);
        }
    }
    return j;
}

}  // namespace conepen::study
