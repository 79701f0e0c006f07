// JSON form of an analysis, for summary.json and the /analysis group of a run file.
//
// Summary keys (SI, angles in degrees): eps, sz_found, sz_status ("attached SZ" or
// "no attached SZ"), sz_grains, sz_depth_m, sz_volume_m3 (both 0 when no SZ is found),
// beta_meas_deg and beta_ci_deg [lo, hi] (null unless the fit succeeded, see beta_fit_status),
// beta_pred_deg {measured_phi, paper_phi}, phi_deg {measured, paper}, sz_expected
// {measured_phi, paper_phi} (Theta > beta_pred; null without that phi), theta_deg, by_eps
// (the same SZ keys for each eps variant), face_layer {grains, speed_min (eps*), speed_q25,
// speed_median} (relative speeds |v - v_cone| / |v_cone| of the grains on the face, null
// without any; face_layer.hpp), window and, unless left out, grids {slab,
// axisymmetric}. A grid gives its section, status, origin and spacing [m], shape, layout
// (index = j nu + i, z' rows) and channels v_u, v_z, v_z_rel, speed_rel [m/s], empty cells null.
// rigid_zone (rigid_zone.hpp): top_z_m, zone_velocity_m_per_s [v_r, v_z], slip, and per
// definition (half_jump, shear_ridge) its status, beta_fit_status, beta_fit_points,
// beta_meas_deg, beta_ci_deg, apex_depth_m, zone and boundary_rz_m; with the grids, also the
// coarse-grained v_r, v_z and the shear rate [1/s] it was found on (grid as above).
#pragma once

#include <nlohmann/json.hpp>

#include "analysis/frame_analysis.hpp"

namespace conepen::analysis {

nlohmann::json to_json(const GridField& field);
nlohmann::json to_json(const StagnantZone& sz);
nlohmann::json to_json(const RigidZone& zone);
nlohmann::json to_json(const RigidZones& zones, const GridSpec& grid, bool with_grid);
nlohmann::json to_json(const AnalysisResult& result, bool with_grids = true);

}  // namespace conepen::analysis
