// The /analysis group of a run file: what `conepen analyze` measured (velocity grids, the
// stagnant zone, beta_meas against beta_pred = pi/4 - phi/2), as plain data so that render and
// report read it without the analysis library. Every dataset has a `units` attribute; angles
// are in rad, lengths in m, velocities in m/s, and z' = z - tip_z is measured from the cone tip
// of the window's last frame (tip_z below).
//
//   /analysis                 attrs format_version, created (UTC), last_frame (name in /frames)
//     theta [rad], mean_diameter [m], cone_velocity_z [m/s]
//     phi_paper, phi_measured, beta_pred_paper, beta_pred_measured [rad]   (only when known)
//     window/                 frames [1], time_first, time_last [s], tip_travel, tip_z,
//                             tip_depth [m]
//     settings/               what the analysis was run with, for the renders to read (absent
//                             in files analysed before it): slab_half_width [m] (w of the slab
//                             |y - y_axis| < w), eps [1] (the threshold of sz/), window_travel
//                             [m] (the tip travel the window of frames may span)
//     sz_pred/                the SZ predicted with phi_paper at the window's last frame
//                             (core/cone_geometry.hpp; only with phi_paper, and only in files
//                             that have settings/): expected [1] (0 or 1: Theta > beta),
//                             beta [rad], base_radius [m] (R_p), base_z, apex_z [m] (z' of the
//                             base circle and of the apex)
//     sz/                     the stagnant zone at eps (the layout of one SZ record):
//                               eps [1], found [1] (0 or 1), grains [1], depth [m] (deepest SZ
//                               grain below the tip), max_radius [m], volume [m^3] (of the
//                               region), grain_volume [m^3] (of the SZ grains; absent in
//                               files analysed before it),
//                               beta_meas [rad] (NaN without a fit), beta_ci [rad] (lo, hi),
//                               beta_points [1], boundary [m] (N x 2: r, z', the outer boundary
//                               of the SZ region at r >= 0); attrs status ("attached SZ" or
//                               "no attached SZ"), region_status, beta_fit_status
//     by_eps/eps_<eps>/       one SZ record per eps (the main one and its variants)
//     face_layer/             grains [1] on the face (surface within the SZ seed gap),
//                             speed_min [1] (eps*, the threshold at which an SZ first
//                             attaches), speed_q25, speed_median [1] of their |v - v_cone| /
//                             |v_cone| (NaN without grains); absent in files analysed before it
//     rigid_zone/             the zone as the rigid region of the axisymmetric field
//                             (analysis/rigid_zone.hpp; absent in files analysed before it):
//                             top_z [m] (top of the wetted face, z'), zone_velocity [m/s]
//                             (v_r, v_z of the face layer), slip [1] (|v_zone - v_cone| /
//                             |v_cone|), shear_rate [1/s] (nz x nu on grids/axisymmetric's
//                             cells, NaN: empty), and per definition half_jump/ and
//                             shear_ridge/: beta_meas [rad] (NaN without a fit), beta_ci
//                             [rad] (lo, hi), beta_points [1], zone [1] (0 or 1), boundary [m]
//                             (N x 2: r, z', one point per row, top down); attrs status,
//                             beta_fit_status
//     grids/slab/, grids/axisymmetric/
//                             origin [m] (u, z' of the centre of cell (0, 0)), spacing [m],
//                             shape [1] (nu, nz), v_u, v_z, v_z_rel, speed_rel [m/s] and
//                             samples [1], each nz x nu (row j holds z' = origin_z + j spacing;
//                             NaN: empty cell); attrs section, u_name ("x - axis_x" or "r"),
//                             status, frames, coarse_graining_m
//
// Writing is a safe update of a finished run: the file is read into memory, its old /analysis
// is replaced there, and the copy is written to "<run>.partial", flushed and renamed over the
// original. If anything fails (a full disk), the partial copy is removed and the original
// stays as it was. The caller holds the run's lock (core/file_lock.hpp).
#pragma once

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace conepen {

inline constexpr int kAnalysisFormatVersion = 1;

// One velocity grid (see analysis/grid.hpp for the cell convention).
struct AnalysisGridRecord {
    std::string section;                    // "slab" or "axisymmetric"
    std::string u_name;                     // "x - axis_x" or "r"
    std::string status;                     // "ok", "empty", "single_point", "collinear", "sparse"
    double origin_u = 0.0, origin_z = 0.0;  // centre of cell (0, 0): u, z' [m]
    double spacing = 0.0;                   // [m]
    int nu = 0, nz = 0;                     // cells along u and z'
    int frames = 0;                         // frames averaged
    double coarse_graining = 0.0;           // Gaussian width, 0: none [m]
    std::vector<double> v_u, v_z, v_z_rel, speed_rel;  // nz x nu, row-major in z' [m/s]
    std::vector<double> samples;                       // nz x nu, frames with a value [1]

    std::size_t cells() const { return static_cast<std::size_t>(nu) * nz; }
};

// The grains on the cone's face and their speeds relative to the cone, |v - v_cone| / |v_cone|.
struct FaceLayerRecord {
    double grains = 0.0;                 // [1]
    double speed_min = std::nan("");     // eps* [1]
    double speed_q25 = std::nan("");     // [1]
    double speed_median = std::nan("");  // [1]
};

// One stagnant zone at one threshold eps.
struct StagnantZoneRecord {
    double eps = 0.0;  // [1]
    bool found = false;
    std::string status;  // "attached SZ" or "no attached SZ"
    std::string region_status, beta_fit_status;
    double grains = 0.0;                 // [1]
    double depth = 0.0;                  // deepest SZ grain centre below the tip [m]
    double max_radius = 0.0;             // [m]
    double volume = 0.0;                 // of the region [m^3]
    double grain_volume = std::nan("");  // of the SZ grains [m^3], NaN in older files
    double beta_meas = std::nan("");     // [rad], NaN without a fit
    double beta_ci_lo = std::nan(""), beta_ci_hi = std::nan("");  // [rad]
    double beta_points = 0.0;                                     // flank points fitted [1]
    std::vector<double> boundary_r, boundary_z;                   // r >= 0, z' [m]
};

// One boundary of the zone as the rigid region of the field (half jump or shear ridge).
struct RigidBoundaryRecord {
    std::string status, beta_fit_status;
    double beta_meas = std::nan("");                              // [rad], NaN without a fit
    double beta_ci_lo = std::nan(""), beta_ci_hi = std::nan("");  // [rad]
    double beta_points = 0.0;                                     // flank points fitted [1]
    bool zone = false;                           // the fitted flank leaves the face
    std::vector<double> boundary_r, boundary_z;  // one point per row, top down [m]
};

struct RigidZoneRecord {
    double top_z = 0.0;                     // top of the wetted face, z' [m]
    double zone_v_r = 0.0, zone_v_z = 0.0;  // the face layer's velocity [m/s]
    double slip = 0.0;                      // |v_zone - v_cone| / |v_cone| [1]
    std::vector<double> shear_rate;         // on the axisymmetric grid's cells [1/s]
    RigidBoundaryRecord half_jump, shear_ridge;
};

// The settings of an analysis, in SI.
struct AnalysisSettingsRecord {
    double slab_half_width = 0.0;  // [m]
    double eps = 0.0;              // [1]
    double window_travel = 0.0;    // [m]
};

// The predicted SZ: a cone of half-angle beta on the base circle (R_p at z' = base_z), its apex
// at z' = apex_z; only drawn when expected.
struct PredictedSzRecord {
    bool expected = false;
    double beta = 0.0;         // [rad]
    double base_radius = 0.0;  // [m]
    double base_z = 0.0;       // [m]
    double apex_z = 0.0;       // [m]
};

struct RunAnalysis {
    std::string last_frame;                         // name of the window's last frame in /frames
    double theta = 0.0;                             // cone half-angle [rad]
    double mean_diameter = 0.0;                     // [m]
    double cone_velocity_z = 0.0;                   // [m/s]
    int frames = 0;                                 // frames in the window
    double time_first = 0.0, time_last = 0.0;       // [s]
    double tip_travel = 0.0;                        // [m]
    double tip_z = 0.0;                             // tip height of the last frame [m]
    double tip_depth = std::nan("");                // z_p of the last frame [m]
    std::optional<double> phi_paper, phi_measured;  // [rad]
    std::optional<double> beta_pred_paper, beta_pred_measured;  // [rad]
    StagnantZoneRecord sz;                                      // at the main eps
    std::vector<StagnantZoneRecord> by_eps;                     // every eps, the main one included
    std::optional<FaceLayerRecord> face_layer;                  // absent in older files
    std::optional<AnalysisSettingsRecord> settings;             // absent in older files
    std::optional<PredictedSzRecord> sz_pred;                   // with phi_paper and settings
    std::optional<RigidZoneRecord> rigid_zone;                  // absent in older files
    AnalysisGridRecord slab, axisymmetric;
};

// Step, time and tip of every frame, read from the frames' attributes only (no grain data).
struct FrameStamp {
    std::string name;
    std::int64_t step = 0;
    double time = 0.0;       // [s]
    double tip_z = 0.0;      // [m], NaN for frames without a cone
    double tip_depth = 0.0;  // [m]
};
std::vector<FrameStamp> frame_stamps(const std::string& run_path);

// Writes `analysis` into the complete run file at run_path (see the layout above), replacing an
// older /analysis. Throws InputError when the file is not a complete conepen run, or when
// "<run>.partial" is a run still being written or left unfinished by `simulate` (it is kept);
// anything that fails while writing (RuntimeFailure, or a record whose arrays disagree with its
// shape) leaves the original untouched and no partial file behind.
void write_run_analysis(const std::string& run_path, const RunAnalysis& analysis);

// The /analysis of a run file, or nothing when the run has not been analysed. Throws InputError
// for a file that is not a conepen run, or an /analysis of a newer format.
std::optional<RunAnalysis> read_run_analysis(const std::string& run_path);

}  // namespace conepen
