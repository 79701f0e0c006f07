// A run file turned into the inputs of the renders (render/): the Fig. 5 section and the 3D view
// of one frame, the axisymmetric (r, z) v_z grid of /analysis, and F_z(z_p) with the paper's
// models (Iikawa & Katsuragi, Eq. 1 MALT: F = K_phi rho_g psi g V_p; Eq. 7: F = f(Theta) MALT,
// f = tan Theta / tan beta for Theta > beta = pi/4 - phi/2, else 1).
//
//   frame:     the window's last frame of /analysis when present, else the last frame with a
//              cone tip
//   cone:      /bed/axis_x, axis_y [m]; /scene/intruder/half_angle [rad], radius [m],
//              shaft_height [m] (0 when absent)
//   surface:   /bed/surface_z [m]
//   slab, SZ:  the slab half-width and the predicted SZ (beta, base circle, apex) of
//              /analysis/settings and /analysis/sz_pred (render/analysed_section.hpp). A run
//              not analysed, or analysed before those were written, falls back on the
//              analysis's defaults: slab half-width kSlabHalfWidthDiameters (1.5) x
//              /bed/mean_diameter, beta = pi/4 - phi/2 with the paper's phi
//              (/scene/material/repose_angle_paper [rad]) and core predicted_sz at the frame
//   models:    K_phi from the calibration of models/k_phi.hpp at that phi (or the material's
//              K_phi_override), rho_g = /scene/material/density, psi = /bed/psi_bulk,
//              g = 9.81 m/s^2, V_p with /scene/intruder/shaft_height; drawn over the fit
//              window of D_MALT and D_TS (models/fit_window.hpp); the DEM curve from a quarter
//              of that window's shallowest depth
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "axisymmetric_map_render.hpp"
#include "chart_data.hpp"
#include "io/frame.hpp"
#include "io/run_analysis.hpp"
#include "models/resistive_force.hpp"
#include "section_geometry.hpp"

namespace conepen {
class RunReader;
}

namespace conepen::render {

// F_z(z_p) of one run with MALT and the modified model, and what they were evaluated with.
struct RunForceDepth {
    std::string run_name;             // the scene's name, else the run file's folder
    std::string material_name;        // "B", or empty when the scene does not say
    std::optional<double> phi_paper;  // [rad]
    std::string k_phi_label;          // where K_phi came from: "calibration", ...
    double k_phi = 0.0;               // [-]
    double theta = 0.0;               // [rad]
    render::ForceDepthPlot plot;      // one DEM curve, and the model curves when phi is known
};

// Reads only the scene, the bed and the series of the run file (no frame); phi_fallback [rad]
// stands in where the scene gives no phi (an imported run analysed with one).
RunForceDepth load_force_depth(const RunReader& run,
                               std::optional<double> phi_fallback = std::nullopt);

// Adds to v.plot the DEM curve of F_z(z_p) (from a quarter of the fit window's shallowest
// depth) and, when v.phi_paper is set, Eqs. 1 and 7 over the fit window with v.k_phi: what
// load_force_depth draws of a run file's series, for depths and forces from elsewhere (the
// stored paper-scale runs). InputError when the two lengths differ.
void add_force_depth(RunForceDepth& v, const std::vector<double>& depth,
                     const std::vector<double>& force, const ConeGeometry& cone,
                     const models::BedProperties& bed);

struct RunViews {
    std::string run_name;       // the scene's name, else the run file's folder
    std::string material_name;  // "B", or empty when the scene does not say
    std::string frame_name;     // in /frames
    Frame frame;
    double tip_depth = 0.0;           // z_p of the frame [m]
    double slab_half_width = 0.0;     // [m]
    std::optional<double> phi_paper;  // [rad]
    std::string k_phi_label;          // where K_phi came from: "calibration", ...
    double k_phi = 0.0;               // [-]
    render::SectionOverlays overlays;
    std::optional<RunAnalysis> analysis;
    std::optional<render::AxisymmetricField> axisymmetric;  // absent: not analysed or empty
    render::ForceDepthPlot force_depth;
};

// Throws InputError when the run file is missing, incomplete, or lacks what the views need.
RunViews load_run_views(const std::string& run_path);

// The measured SZ boundary (r >= 0, z' = z - tip_z [m], in the order of its loop) as one
// polyline of the section plane in absolute z [m], with its mirror image at r < 0. Where two
// neighbours lie farther apart than max_edge [m] (the longest edge the alpha shape can have),
// the loop had crossed the axis: the arc and its mirror join there. A loop that stays at r >= 0
// and its mirror join through the cone tip.
std::vector<render::PlanePoint> sz_outline(const std::vector<double>& boundary_r,
                                           const std::vector<double>& boundary_z, double tip_z,
                                           double max_edge);

// A boundary of the field's zone (r >= 0, z' [m], one point per row from the top down) as one
// polyline of the section plane in absolute z: its mirror image from the top down to the
// apex, then the boundary itself back up.
std::vector<render::PlanePoint> field_zone_outline(const std::vector<double>& boundary_r,
                                                   const std::vector<double>& boundary_z,
                                                   double tip_z);

// The axisymmetric grid's v_z as bins in absolute z; columns whose cells reach r < 0 are
// dropped. Nothing when the grid has no finite value.
std::optional<render::AxisymmetricField> axisymmetric_field(const AnalysisGridRecord& grid,
                                                            double tip_z);

}  // namespace conepen::render
