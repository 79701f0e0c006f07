#include "analysis/analysis_json.hpp"

#include <cmath>

#include "core/units.hpp"

namespace conepen::analysis {

namespace {

using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json values(const std::vector<double>& v) {
    json a = json::array();
    for (double x : v) a.push_back(number_or_null(x));
    return a;
}

template <class T>
json optional_or_null(const std::optional<T>& v) {
    return v ? json(*v) : json(nullptr);
}

json optional_deg(const std::optional<double>& rad) {
    return rad ? json(rad_to_deg(*rad)) : json(nullptr);
}

}  // namespace

json to_json(const GridField& f) {
    json j;
    j["section"] = f.section;
    j["status"] = to_string(f.status);
    j["frames"] = f.frames;
    j["points"] = f.points;
    j["filled_cells"] = f.filled_cells();
    j["u_name"] = f.u_name;
    j["origin_m"] = {f.grid.origin_u, f.grid.origin_z};
    j["spacing_m"] = f.grid.spacing;
    j["shape"] = {f.grid.nu, f.grid.nz};
    j["layout"] =
        "cell (i, j) centre at origin + (i, j) spacing, value index j * nu + i; "
        "z is z - tip_z";
    j["units"] = {{"coordinates", "m"}, {"values", "m/s"}};
    j["coarse_graining_m"] = f.coarse_graining;
    j["values"] = {{"v_u", values(f.v_u)},
                   {"v_z", values(f.v_z)},
                   {"v_z_rel", values(f.v_z_rel)},
                   {"speed_rel", values(f.speed_rel)}};
    j["samples"] = f.samples;
    return j;
}

json to_json(const StagnantZone& sz) {
    json j;
    j["eps"] = sz.eps;
    j["sz_found"] = sz.found;
    j["sz_status"] = sz.found ? "attached SZ" : "no attached SZ";
    j["sz_candidates"] = sz.candidates;
    j["sz_seeds"] = sz.seeds;
    j["sz_grains"] = sz.grains;
    j["sz_depth_m"] = sz.found ? sz.depth : 0.0;
    j["sz_max_radius_m"] = sz.found ? sz.max_radius : 0.0;
    j["sz_volume_m3"] = sz.volume;
    j["sz_grain_volume_m3"] = sz.grain_volume;
    j["sz_region_status"] = sz.found ? to_string(sz.region) : "no SZ grains";
    const bool fitted = sz.found && sz.beta.status == BetaFitStatus::ok;
    j["beta_fit_status"] = sz.found ? to_string(sz.beta.status) : "no SZ grains";
    j["beta_fit_points"] = sz.found ? sz.beta.points : 0;
    j["beta_meas_deg"] = fitted ? json(rad_to_deg(sz.beta.beta)) : json(nullptr);
    j["beta_ci_deg"] = fitted ? json::array({rad_to_deg(sz.beta.ci_lo), rad_to_deg(sz.beta.ci_hi)})
                              : json(nullptr);
    j["sz_apex_depth_m"] = fitted ? json(-sz.beta.apex_z) : json(nullptr);
    j["beta_fit_rms_m"] = fitted ? json(sz.beta.rms_residual) : json(nullptr);
    json boundary = json::array();
    for (std::size_t k = 0; k < sz.boundary_r.size(); ++k)
        boundary.push_back({sz.boundary_r[k], sz.boundary_z[k]});
    j["sz_boundary_rz_m"] = boundary;
    return j;
}

json to_json(const RigidZone& z) {
    json j;
    j["status"] = to_string(z.status);
    const bool fitted = z.status == RigidZoneStatus::ok && z.beta.status == BetaFitStatus::ok;
    j["beta_fit_status"] =
        z.status == RigidZoneStatus::ok ? to_string(z.beta.status) : to_string(z.status);
    j["beta_fit_points"] = z.status == RigidZoneStatus::ok ? z.beta.points : 0;
    j["beta_meas_deg"] = fitted ? json(rad_to_deg(z.beta.beta)) : json(nullptr);
    j["beta_ci_deg"] =
        fitted ? json::array({rad_to_deg(z.beta.ci_lo), rad_to_deg(z.beta.ci_hi)}) : json(nullptr);
    j["apex_depth_m"] = fitted ? json(-z.beta.apex_z) : json(nullptr);
    j["zone"] = z.zone;
    json boundary = json::array();
    for (std::size_t k = 0; k < z.boundary_r.size(); ++k)
        boundary.push_back({z.boundary_r[k], z.boundary_z[k]});
    j["boundary_rz_m"] = boundary;
    return j;
}

json to_json(const RigidZones& z, const GridSpec& grid, bool with_grid) {
    json j;
    j["top_z_m"] = z.top_z;
    j["zone_velocity_m_per_s"] = {z.zone_v_r, z.zone_v_z};
    j["slip"] = z.slip;
    j[to_string(RigidZoneMethod::half_jump)] = to_json(z.half_jump);
    j[to_string(RigidZoneMethod::shear_ridge)] = to_json(z.shear_ridge);
    if (with_grid && z.shear_rate.size() == grid.cells()) {
        j["grid"] = {{"origin_m", {grid.origin_u, grid.origin_z}},
                     {"spacing_m", grid.spacing},
                     {"shape", {grid.nu, grid.nz}},
                     {"units", {{"v_r", "m/s"}, {"v_z", "m/s"}, {"shear_rate", "1/s"}}},
                     {"values",
                      {{"v_r", values(z.v_r)},
                       {"v_z", values(z.v_z)},
                       {"shear_rate", values(z.shear_rate)}}}};
    }
    return j;
}

json to_json(const AnalysisResult& r, bool with_grids) {
    json j = to_json(r.sz);
    j["theta_deg"] = rad_to_deg(r.theta);
    j["mean_diameter_m"] = r.mean_diameter;
    j["cone_velocity_z_m_per_s"] = r.cone_velocity_z;
    j["phi_deg"] = {{"measured", optional_deg(r.measured_phi.phi)},
                    {"paper", optional_deg(r.paper_phi.phi)}};
    j["beta_pred_deg"] = {{"measured_phi", optional_deg(r.measured_phi.beta_pred)},
                          {"paper_phi", optional_deg(r.paper_phi.beta_pred)}};
    j["sz_expected"] = {{"measured_phi", optional_or_null(r.measured_phi.sz_expected)},
                        {"paper_phi", optional_or_null(r.paper_phi.sz_expected)}};
    json by_eps = json::array();
    by_eps.push_back(to_json(r.sz));
    for (const StagnantZone& v : r.sz_variants) by_eps.push_back(to_json(v));
    for (json& e : by_eps) e.erase("sz_boundary_rz_m");
    j["by_eps"] = by_eps;
    j["face_layer"] = {{"grains", r.face.grains},
                       {"speed_min", number_or_null(r.face.speed_min)},
                       {"speed_q25", number_or_null(r.face.speed_q25)},
                       {"speed_median", number_or_null(r.face.speed_median)}};
    j["window"] = {{"frames", r.frames},
                   {"time_first_s", r.time_first},
                   {"time_last_s", r.time_last},
                   {"tip_travel_m", r.tip_travel},
                   {"tip_depth_m", number_or_null(r.tip_depth)}};
    j["rigid_zone"] = to_json(r.rigid, r.axisymmetric.grid, with_grids);
    if (with_grids)
        j["grids"] = {{"slab", to_json(r.slab)}, {"axisymmetric", to_json(r.axisymmetric)}};
    return j;
}

}  // namespace conepen::analysis
