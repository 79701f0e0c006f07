#include "io/long_names.hpp"

#include <utility>

#include "io/h5.hpp"

namespace conepen {

const char* const kRunConventions =
    "SI units, each dataset's in its `units` attribute (\"1\": dimensionless or a count). "
    "z points up, against gravity; the bed's axis is the cone's axis (bed/axis_x, bed/axis_y). "
    "z_s = bed/surface_z is the initial free surface; z_p = series/tip_depth = z_s - tip_z is "
    "the depth of the cone tip below it, positive downwards. force_x/y/z are the force of the "
    "grains on the cone: F_z > 0 points up, resisting the downward push. Theta is the cone's "
    "half angle (the paper's tip angle), beta the tip angle of the stagnant zone (SZ), phi the "
    "angle of repose; angles in rad. Counts, ids, steps and seeds are integers.";

namespace {

// How to add a dataset: one row {path, long_name}; `*` stands for one path component.
const std::pair<const char*, const char*> kLongNames[] = {
    // /scene: the scene as written and as resolved, and its scalars
    {"scene/source_toml", "the scene file (TOML) as written"},
    {"scene/resolved_toml", "the scene (TOML) with every include resolved"},
    {"scene/material/density", "rho, grain material density"},
    {"scene/material/youngs_modulus", "E, Young's modulus of the grains"},
    {"scene/material/poisson_ratio", "nu, Poisson's ratio of the grains"},
    {"scene/material/restitution", "e, coefficient of restitution"},
    {"scene/material/friction_grain_grain", "mu, sliding friction between grains"},
    {"scene/material/friction_object_grain", "mu, sliding friction between cone or wall and grain"},
    {"scene/material/rolling_chi", "chi, rolling and twisting resistance coefficient"},
    {"scene/material/repose_angle_paper", "phi, the paper's internal friction angle"},
    {"scene/material/K_phi_paper", "K_phi, the paper's coefficient of friction-derived forces"},
    {"scene/material/diameter_*", "d, grain diameter of one size class (scaled)"},
    {"scene/material/number_ratio_*", "number fraction of one grain size class"},
    {"scene/bed/width", "bed width (x)"},
    {"scene/bed/depth", "bed depth (y)"},
    {"scene/bed/height", "bed fill height asked for"},
    {"scene/bed/packing_fraction_target", "packing fraction the bed is prepared to"},
    {"scene/bed/grain_scale", "factor on the paper's grain diameters"},
    {"scene/bed/preparation_friction", "mu during bed preparation"},
    {"scene/intruder/half_angle", "Theta, tip angle of the cone (half angle)"},
    {"scene/intruder/radius", "R, radius of the cone"},
    {"scene/intruder/shaft_height", "height of the cone's cylindrical shaft"},
    {"scene/intruder/speed", "v, penetration speed of the cone (downwards)"},
    {"scene/intruder/final_depth", "z_p at which the penetration ends"},
    {"scene/numerics/dt", "dt, time step"},
    {"scene/numerics/rayleigh_time", "Rayleigh time of the smallest grain"},
    {"scene/numerics/skin", "neighbour-list skin, in grain diameters"},
    {"scene/numerics/max_overlap", "largest allowed delta / min(r_i, r_j)"},
    {"scene/numerics/freeze_beyond", "distance beyond which grains are frozen, in R"},
    {"scene/numerics/freeze_release", "distance at which frozen grains are released, in R"},
    {"scene/numerics/sleep", "sleeping grains on (1) or off (0)"},
    {"scene/numerics/sleep_speed", "speed below which a quiet grain falls asleep"},
    {"scene/numerics/sleep_load", "net load that wakes a sleeping grain, in its weight"},
    {"bed/asleep_share", "mean share of the grains asleep during the push"},
    {"scene/numerics/force_every", "steps between two samples of /series"},
    {"scene/numerics/seed", "seed of the random bed preparation"},
    {"scene/sandpile/*", "sandpile scene parameter"},
    {"scene/*/*", "scene parameter (resolved)"},
    // /bed: the bed as measured before the cone moves
    {"bed/grains", "number of grains in the bed"},
    {"bed/mean_diameter", "number-mean grain diameter"},
    {"bed/surface_z", "z_s, height of the initial free surface"},
    {"bed/surface_z_deck", "z_s assumed by the LIGGGHTS deck"},
    {"bed/psi_bulk", "packing fraction of the bulk"},
    {"bed/axis_x", "x of the cone's axis"},
    {"bed/axis_y", "y of the cone's axis"},
    {"bed/preparation_time", "simulated time of bed preparation"},
    {"bed/relaxation_time", "simulated time of relaxation after preparation"},
    {"bed/kinetic_energy_per_grain", "kinetic energy per grain at the end of relaxation"},
    {"bed/*", "measured bed or pile property"},
    // /bed_source: the file a given bed (scene key bed.grains) or an imported bed came from
    {"bed_source/file", "file the bed's grains were read from"},
    {"bed_source/format", "its format: liggghts-dump or conepen-run"},
    {"bed_source/bytes", "its size in bytes"},
    {"bed_source/checksum", "lookup3 checksum of its bytes"},
    {"bed_source/step", "timestep of the grains taken from it"},
    {"bed_source/missing", "per-grain columns it lacked (space-separated; empty: none)"},
    {"bed_source/velocity", "1 when it gave the grains' velocities, 0 when they were zero"},
    {"bed_source/angular_velocity",
     "1 when it gave the grains' angular velocities, 0 when it did not (zero, or not stored)"},
    // /series: one sample per force_every steps
    {"series/step", "time step of the sample"},
    {"series/time", "t, simulated time"},
    {"series/tip_z", "z of the cone tip (z up)"},
    {"series/tip_depth",
     "z_p, depth of the cone tip below the initial free surface z_s (positive downwards)"},
    {"series/force_x", "F_x, force of the grains on the cone along x"},
    {"series/force_y", "F_y, force of the grains on the cone along y"},
    {"series/force_z",
     "F_z, vertical force of the grains on the cone, positive upwards (resisting the push)"},
    {"series/kinetic_energy", "kinetic energy of all grains"},
    {"series/contact_count", "number of grain contacts"},
    {"series/max_overlap", "largest delta / min(r_i, r_j) since the previous sample"},
    // /frames: the grains at chosen depths and times
    {"frames/*/id", "grain id (the same grain in every frame)"},
    {"frames/*/radius", "r_i, grain radius"},
    {"frames/*/position", "x_i, grain centre (x, y, z; z up)"},
    {"frames/*/velocity", "v_i, grain velocity (x, y, z)"},
    {"frames/*/angular_velocity", "omega_i, grain angular velocity (x, y, z)"},
    // /analysis: written by conepen analyze
    {"analysis/theta", "Theta, tip angle of the cone (half angle)"},
    {"analysis/mean_diameter", "number-mean grain diameter"},
    {"analysis/cone_velocity_z", "v_z of the cone (negative: downwards)"},
    {"analysis/phi_paper", "phi, the paper's internal friction angle"},
    {"analysis/phi_measured", "phi, angle of repose measured by a sandpile run"},
    {"analysis/beta_pred_paper", "beta = pi/4 - phi/2 with the paper's phi"},
    {"analysis/beta_pred_measured", "beta = pi/4 - phi/2 with the measured phi"},
    {"analysis/window/frames", "frames averaged"},
    {"analysis/window/time_first", "t of the first frame averaged"},
    {"analysis/window/time_last", "t of the last frame averaged"},
    {"analysis/window/tip_travel", "tip travel spanned by the frames averaged"},
    {"analysis/window/tip_z", "z of the cone tip at the last frame"},
    {"analysis/window/tip_depth", "z_p at the last frame (positive downwards)"},
    {"analysis/settings/slab_half_width", "half width of the axial slab"},
    {"analysis/settings/eps", "eps, relative speed below which grains are stagnant"},
    {"analysis/settings/window_travel", "tip travel the window of frames may span"},
    {"analysis/sz_pred/expected", "1 when the paper predicts a SZ (Theta > beta), else 0"},
    {"analysis/sz_pred/beta", "beta, predicted tip angle of the SZ"},
    {"analysis/sz_pred/base_radius", "radius of the predicted SZ's base"},
    {"analysis/sz_pred/base_z", "z of the predicted SZ's base"},
    {"analysis/sz_pred/apex_z", "z of the predicted SZ's apex"},
    {"analysis/sz/eps", "eps, relative speed below which grains are stagnant"},
    {"analysis/sz/found", "1 when a stagnant zone (SZ) was found, else 0"},
    {"analysis/sz/grains", "grains in the SZ"},
    {"analysis/sz/depth", "depth of the SZ below the cone tip"},
    {"analysis/sz/max_radius", "largest radius of the SZ"},
    {"analysis/sz/volume", "volume of the SZ region"},
    {"analysis/sz/grain_volume", "volume of the SZ's grains"},
    {"analysis/sz/beta_meas", "beta, measured tip angle of the SZ"},
    {"analysis/sz/beta_ci", "confidence interval of the measured beta (low, high)"},
    {"analysis/sz/beta_points", "flank points fitted for beta"},
    {"analysis/sz/boundary", "outer boundary of the SZ (r, z' relative to the tip)"},
    {"analysis/by_eps/*/*", "the SZ (as analysis/sz) at another eps"},
    {"analysis/face_layer/grains", "grains on the cone's face"},
    {"analysis/face_layer/speed_min", "eps*, least |v - v_cone| / |v_cone| on the face"},
    {"analysis/face_layer/speed_q25", "lower quartile of |v - v_cone| / |v_cone| on the face"},
    {"analysis/face_layer/speed_median", "median of |v - v_cone| / |v_cone| on the face"},
    {"analysis/rigid_zone/top_z", "z' of the top of the cone's wetted face"},
    {"analysis/rigid_zone/zone_velocity", "v_zone, velocity of the face layer (v_r, v_z)"},
    {"analysis/rigid_zone/slip", "|v_zone - v_cone| / |v_cone|, the face layer's slip"},
    {"analysis/rigid_zone/shear_rate", "shear-strain rate of the coarse-grained (r, z') field"},
    {"analysis/rigid_zone/*/beta_meas", "beta, tip angle of the zone by this definition"},
    {"analysis/rigid_zone/*/beta_ci", "confidence interval of that beta (low, high)"},
    {"analysis/rigid_zone/*/beta_points", "boundary points fitted for that beta"},
    {"analysis/rigid_zone/*/zone", "1 when the boundary leaves the face as a zone, else 0"},
    {"analysis/rigid_zone/*/boundary", "boundary of the zone (r, z' relative to the tip)"},
    {"analysis/grids/*/origin", "origin of the velocity grid"},
    {"analysis/grids/*/spacing", "spacing of the velocity grid"},
    {"analysis/grids/*/shape", "cells of the velocity grid (nz, nu)"},
    {"analysis/grids/*/v_u", "averaged grain velocity along the grid's u axis"},
    {"analysis/grids/*/v_z", "averaged grain velocity v_z"},
    {"analysis/grids/*/v_z_rel", "v_z relative to the cone, over |v_cone|"},
    {"analysis/grids/*/speed_rel", "|v - v_cone| / |v_cone|, averaged"},
    {"analysis/grids/*/samples", "frames with a value in each cell"},
    {"analysis/grids/*/*", "velocity grid of the averaged frames"},
    {"analysis/*", "result of conepen analyze"},
    {"analysis/*/*", "result of conepen analyze"},
    // /sandpile: the fitted pile of a sandpile run
    {"sandpile/phi", "phi, angle of repose (atan of the flank slope)"},
    {"sandpile/*", "fit of the sandpile's surface"},
};

std::vector<std::string> split(const std::string& path) {
    std::vector<std::string> parts;
    std::size_t at = 0;
    while (at <= path.size()) {
        const std::size_t slash = path.find('/', at);
        parts.push_back(path.substr(at, slash == std::string::npos ? slash : slash - at));
        if (slash == std::string::npos) break;
        at = slash + 1;
    }
    return parts;
}

bool matches(const std::string& pattern, const std::string& path) {
    const auto p = split(pattern), q = split(path);
    if (p.size() != q.size()) return false;
    for (std::size_t k = 0; k < p.size(); ++k) {
        const std::string& a = p[k];
        const bool prefix = !a.empty() && a.back() == '*' && a.size() > 1;
        if (a == "*") continue;
        if (prefix ? q[k].rfind(a.substr(0, a.size() - 1), 0) != 0 : a != q[k]) return false;
    }
    return true;
}

#if H5_VERSION_GE(1, 12, 0)
using ObjectInfo = H5O_info2_t;
#else
using ObjectInfo = H5O_info_t;
#endif

herr_t collect_dataset(hid_t, const char* name, const ObjectInfo* info, void* data) {
    if (info->type == H5O_TYPE_DATASET)
        static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
}

// Writes a text attribute unless it holds that text already: a file analysed again keeps its
// headers and heaps as they are, instead of growing by a copy of every long_name.
void set_text(hid_t obj, const char* name, const std::string& text) {
    if (h5::has_attr(obj, name) && h5::read_attr_string(obj, name) == text) return;
    h5::write_attr(obj, name, text);
}

}  // namespace

std::string long_name_of(const std::string& path) {
    for (const auto& [pattern, name] : kLongNames)  // the first row that matches
        if (matches(pattern, path)) return name;
    return "";
}

std::vector<std::string> describe_datasets(hid_t file) {
    std::vector<std::string> datasets;
#if H5_VERSION_GE(1, 12, 0)
    H5Ovisit3(file, H5_INDEX_NAME, H5_ITER_NATIVE, collect_dataset, &datasets, H5O_INFO_BASIC);
#else
    H5Ovisit(file, H5_INDEX_NAME, H5_ITER_NATIVE, collect_dataset, &datasets);
#endif
    std::vector<std::string> left;
    for (const std::string& path : datasets) {
        const std::string name = long_name_of(path);
        if (name.empty()) {
            left.push_back(path);
            continue;
        }
        h5::Handle ds(H5Oopen(file, path.c_str(), H5P_DEFAULT));
        if (ds.valid()) set_text(ds.get(), "long_name", name);
    }
    set_text(file, "conventions", kRunConventions);
    return left;
}

}  // namespace conepen
