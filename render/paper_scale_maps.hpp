// Fig. 5 of Iikawa & Katsuragi at the paper's own scale: the axisymmetric (r, z') map of v_z of a
// stored push (data/reference/paper_scale/<name>/maps.json, written by
// data/reference/export_paper_scale.py), mirrored about the axis, with the cone at its analysed
// depth, the free surface, the grains' zone at eps, the zones by the half jump and the shear
// ridge (zone.json) and the SZ predicted with the paper's phi (beta_pred). Drawn from the stored
// files alone, as render_axisymmetric_map draws a run's.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "axisymmetric_map_render.hpp"

namespace conepen::render {

// `run`: one entry of study.json's paper_scale.runs (its folder, theta_deg, R_m,
// shaft_height_m, r_over_d, beta_pred_deg, analysed_tip_depth_m and the keys of its beta).
// InputError naming the file and key for a folder outside data/reference/paper_scale/, a
// missing or malformed maps.json or zone.json, or a grid without values.
// The image's mapping places (x = +-r, z') with the tip at z' = 0.
AxisymmetricImage render_paper_scale_map(const nlohmann::json& run,
                                         const std::filesystem::path& png);

}  // namespace conepen::render
