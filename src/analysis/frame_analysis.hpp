// One analysis of a window of frames: velocity fields on the slab and axisymmetric sections,
// the stagnant zone at eps and its variants, the face layer's relative speeds (the eps* at which
// an SZ first attaches, face_layer.hpp), with the fields the zone as the rigid region of the
// axisymmetric field by two definitions free of eps (rigid_zone.hpp), and beta_meas against
// beta_pred = pi/4 - phi/2 (Iikawa & Katsuragi, Sec. 3.2). An SZ is expected when
// Theta > beta_pred (their Eq. 7).
// Works on frames in memory, so conepen's and imported LIGGGHTS runs are treated alike.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "analysis/cone_frame.hpp"
#include "analysis/face_layer.hpp"
#include "analysis/grid.hpp"
#include "analysis/rigid_zone.hpp"
#include "analysis/stagnant_zone.hpp"
#include "core/scene.hpp"
#include "io/frame.hpp"

namespace conepen::analysis {

// Lengths in units of the mean grain diameter d unless stated.
struct AnalysisOptions {
    double slab_half_width_d = kSlabHalfWidthDiameters;  // w of the slab |y - y_axis| < w [d]
    double grid_spacing_d = 0.5;                         // h [d]
    double max_edge_d = 3.0;         // longer triangle edges leave cells empty [d]
    double coarse_graining_d = 0.0;  // Gaussian width after interpolation, 0: none [d]
    std::optional<GridSpec> slab_grid, axisymmetric_grid;  // replace default_grid [m]
    bool compute_fields = true;

    double eps = 0.10;  // SZ threshold on |v - v_cone| / |v_cone| [1]
    std::vector<double> eps_variants = {0.05, 0.20};
    double seed_gap_d = 0.5;         // grain surface to face for an SZ seed [d]
    double link_gap_d = 0.25;        // surface gap that still links two SZ grains [d]
    double alpha_radius_d = 1.0;     // alpha-shape probing disk [d]
    double face_clearance_d = 1.0;   // flank points lie farther from the face [d]
    double interface_reach_d = 1.0;  // outside grain paired with a flank point, within [d]
    double flank_height_fraction = 0.8;
    int bootstrap_resamples = 200;
    std::uint64_t bootstrap_seed = 20240601;
    double confidence = 0.95;
    // The zone as the rigid region of the axisymmetric field (rigid_zone.hpp), with fields.
    double rigid_coarse_graining_d = 1.0;  // Gaussian width of the field it is found on [d]
    double rigid_face_band_d = 1.0;        // cells this close to the face give v_zone [d]
    double rigid_ridge_window_d = 1.5;     // ridge search about the last row's ridge [d]
    double rigid_ridge_floor = 0.25;       // the ridge ends below this share of its median
    double rigid_min_opening_d = 1.0;      // a zone's flank leaves the face by at least [d]

    std::optional<double> phi_measured;  // angle of repose measured for this material [rad]
    std::optional<double> phi_paper;     // the paper's angle of repose [rad]
    // Tip travel of the averaging window [d] (run files); a scene's window_frames fill it.
    double window_travel_d = kWindowTravelDiameters;
    // Grain velocities of a window of frames: its displacement over the window (true) or the
    // mean of the frames' instantaneous velocities (false); see frame_window.hpp.
    bool displacement_velocity = true;
};

struct BetaPrediction {
    std::optional<double> phi;        // [rad]
    std::optional<double> beta_pred;  // pi/4 - phi/2 [rad]
    std::optional<bool> sz_expected;  // Theta > beta_pred
};

struct AnalysisResult {
    double theta = 0.0;            // cone half-angle [rad]
    double mean_diameter = 0.0;    // [m]
    double cone_velocity_z = 0.0;  // [m/s]
    int frames = 0;
    double time_first = 0.0, time_last = 0.0;  // [s]
    double tip_travel = 0.0;                   // |tip_z(first) - tip_z(last)| [m]
    double tip_depth = 0.0;                    // z_p of the last frame [m] (NaN unknown)
    GridField slab, axisymmetric;
    StagnantZone sz;                        // at options.eps
    std::vector<StagnantZone> sz_variants;  // at options.eps_variants
    FaceLayer face;                         // the grains the SZ would be seeded from
    RigidZones rigid;                       // half-jump and shear-ridge zones (with fields)
    BetaPrediction measured_phi, paper_phi;
    // The settings in SI that the sections and the SZ were found with, for the renders.
    double slab_half_width = 0.0;  // w of the slab |y - y_axis| < w [m]
    double eps = 0.0;              // SZ threshold of `sz` [1]
    double window_travel = 0.0;    // the tip travel the window of frames may span [m]
    // The SZ predicted with the paper's phi at the last frame's tip depth (core/cone_geometry.hpp);
    // absent without that phi.
    std::optional<PredictedSz> paper_sz;
};

// Options in SI for one eps (used by analyze_frames; exposed for tests and callers).
SzOptions sz_options(const AnalysisOptions& options, double eps, double mean_diameter);

// frames: the window, oldest first. Throws InputError on bad cone, box, diameter or frames.
AnalysisResult analyze_frames(std::span<const Frame> frames, const PlacedCone& cone,
                              const PeriodicBox& box, double mean_diameter,
                              const AnalysisOptions& options = {});

}  // namespace conepen::analysis
