// A scene: what one run simulates, read from a TOML file and validated once, in SI.
//
// Layout of a scene file (every key is documented in data/README.md, "Scene files"):
//   name, kind                      kind = "penetration" | "bed" (a bed alone) | "sandpile"
//   [material]  from = "../materials/B.toml" + overrides   (Table 1 of the paper)
//   [bed]       width, depth, height (settled bed), packing_fraction, grain_scale, ...
//               (periodic_x/y may only be true: the engine has no side walls); grains = a
//               LIGGGHTS dump or conepen run file to start from instead of preparing a bed;
//               kind = "sandpile": grain_scale only (the box is sized by [sandpile])
//   [bed.preparation]  friction, rolling_chi, kinetic_energy_per_grain, max_time
//   [intruder]  from = "../cones/cone45.toml" + speed, start_gap, margin, shaft_height, axis
//   [sandpile]  kind = "sandpile" only (dem/sandpile.hpp): grains, pour_rate (grains per
//               sqrt(d/g), a bare number), drop_height, inlet_radius, box_width (or phi_min to
//               derive it), kinetic_energy_per_grain, max_settle_time
//   [contact]   rolling = "jiang" | "epsd3" | "none", tangential = "history" | "liggghts"
//   [numerics]  dt | dt_rayleigh, threads, seed, force_every, skin
//   [outputs]   frame_depths, frame_interval (not for kind = "sandpile": it stores the final
//               pile)
//
// Assumption stated here because the paper gives no object stiffness: the cone and the floor
// use the grains' E and nu; the cone uses friction_object_grain, the floor the grains' own
// friction (the paper sets the floor "to the same parameters as the particles").
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/cone_geometry.hpp"

namespace conepen {

class ConfigTable;

struct MaterialSpec {
    std::string name;
    std::vector<double> diameters;             // [m], before grain_scale
    std::vector<double> number_ratio;          // [-], normalised to sum 1
    double density = 2500;                     // grain density rho_g [kg/m^3]
    double youngs_modulus = 1e9;               // E [Pa]
    double poisson_ratio = 0.25;               // nu [-]
    double restitution = 0.9;                  // e [-]
    double friction_grain_grain = 0.5;         // mu_gg [-]
    double friction_object_grain = 0.3;        // mu_og [-]
    double rolling_chi = 0.0;                  // chi of Jiang et al. (2015) [-]
    double object_density = 2700;              // rho_o [kg/m^3] (the cone's motion is prescribed)
    std::optional<double> repose_angle_paper;  // phi reported by the paper [rad]
    std::optional<double> K_phi_paper;         // K_phi reported by the paper [-]
    std::optional<double> K_phi_override;      // user's K_phi, replaces the model value [-]
};

// The material's diameters times grain_scale [m].
std::vector<double> scaled_diameters(const MaterialSpec& m, double grain_scale);

// The mean grain diameter d [m]: the number mean of the scaled diameters,
// sum_k n_k (s d_k) / sum_k n_k. The one d that beds, sandpiles, windows and the analysis
// count lengths in.
double mean_diameter(const MaterialSpec& m, double grain_scale);

// The mean grain volume [m^3]: sum_k n_k pi (s d_k)^3 / 6 / sum_k n_k.
double mean_grain_volume(const MaterialSpec& m, double grain_scale);

struct PreparationSpec {
    // Temporary mu_gg while the bed settles [-]. Measured (1:2:1 mix, 6651 grains, 60 x 60 x
    // 45 mm, E = 0.2 GPa): psi_bulk = 0.628, 0.610, 0.603 at 0.1, 0.3, 0.5; 0.5 meets the
    // paper's 0.60 within 0.01 for every material (only the preparation values act here).
    double friction = 0.5;
    double rolling_chi = 0.0;                // temporary chi while the bed settles [-]
    double kinetic_energy_per_grain = 1e-9;  // settled when mean KE per grain below [J]
    double max_time = 2.0;                   // give up settling after this [s]
    // Poured in one tile of W / tiles_x x D / tiles_y, settled, then copied side by side
    // (dem/bed_tiling.hpp); 1 x 1: poured whole.
    int tiles_x = 1, tiles_y = 1;
};

struct BedSpec {
    double width = 0.1, depth = 0.1;  // periodic box x and y [m]
    double height = 0.06;             // settled bed height to fill [m]
    double packing_fraction = 0.60;   // psi used to size the grain count [-]
    double grain_scale = 1.0;         // coarse graining: diameters multiplied by this [-]
    bool periodic_x = true, periodic_y = true;
    PreparationSpec preparation;
    // A given bed (study/given_bed.hpp): a LIGGGHTS text dump or a conepen run file, resolved
    // against the scene file's folder; empty: the bed is prepared (dem/scene_setup.hpp).
    std::string grains;
};

struct IntruderSpec {
    std::string name;
    ConeGeometry shape;                // Theta, R and shaft height S
    double speed = 0.05;               // downward speed [m/s]
    double start_gap = 0.0;            // tip starts this far above the surface [m]
    double margin = 0.0;               // push on past base burial by this depth [m]
    std::optional<double> stop_depth;  // explicit final z_p [m], replaces burial+margin
    // The cone's vertical axis (x, y) in the box [m]; absent: the box centre (Scene::cone_axis).
    std::optional<std::array<double, 2>> axis;
    double final_depth() const;  // stop_depth, else z_b + margin [m]
};

// A poured sandpile (kind = "sandpile"), resolved: every derived default filled in.
// Defaults (d, d_max, m: the mean and largest scaled diameter and the mean grain mass):
//   box_width = 3 R_toe, R_toe = (3 V / (pi tan phi_min))^(1/3), V = grains * v_mean / 0.6
//   (the toe of the flattest pile expected stays clear of the periodic images),
//   inlet_radius = 3 d, drop_height = 2 d, kinetic_energy_per_grain = 1e-4 m g d.
struct SandpileSceneSpec {
    std::int64_t grains = 1000;             // grains poured [-]
    double pour_rate = 8.0;                 // grains per sqrt(d/g) [-]
    double phi_min = 0.26;                  // flattest pile the derived box holds [rad]
    double box_width = 0.0;                 // periodic box, x and y [m]
    double inlet_radius = 0.0;              // [m]
    double drop_height = 0.0;               // inlet bottom above the pile top [m]
    double kinetic_energy_per_grain = 0.0;  // settled below this mean KE [J]
    double max_settle_time = 2.0;           // [s]
};

// The derived defaults above for a material at a grain scale.
SandpileSceneSpec sandpile_defaults(const MaterialSpec& material, double grain_scale,
                                    std::int64_t grains, double phi_min = 0.26);

// Which contact laws the engine runs (dem/contact/pair_material.hpp). The defaults are the
// paper's Eq. (4) and conepen's tangential spring; "epsd3" and "liggghts" are LIGGGHTS 3.8's
// own integration of its `rolling_friction epsd3 torsionTorque on` and `tangential history`,
// so that a scene can be run by both engines under the same law.
struct ContactSpec {
    enum class Rolling { jiang, epsd3, none };
    enum class Tangential { history, liggghts };
    Rolling rolling = Rolling::jiang;
    Tangential tangential = Tangential::history;
};

// The scene-file names of the choices above.
const char* rolling_name(ContactSpec::Rolling r);
const char* tangential_name(ContactSpec::Tangential t);

struct NumericsSpec {
    std::optional<double> dt;           // [s]
    std::optional<double> dt_rayleigh;  // dt as a fraction of the Rayleigh time [-]
    int threads = 0;                    // 0: all available cores
    std::uint64_t seed = 1;
    int force_every = 25;  // record the cone force every N steps
    double skin = 0.25;    // Verlet skin as a fraction of the mean diameter [-]
    // A contact overlap delta / min(r_i, r_j) beyond this stops the run [-]. Hertz stays a fair
    // law to ~10 %; the default guards against a dt too large for the stiffness.
    double max_overlap = 0.05;
    // Far-field freezing (dem/far_field.hpp): grains farther than this many R from the cone's
    // axis, or deeper than the final tip depth + this many R, are held still during the push.
    // 0: off. At least 1 when on.
    double freeze_beyond = 0.0;
    // Release a frozen grain once its neighbours' load on it changed by more than this many
    // times its weight; 0: the zone stays as it was frozen.
    double freeze_release = 0.0;
    // Sleeping grains during the push and a sandpile's pour (dem/sleep.hpp, dem/sandpile.hpp;
    // not while a bed is prepared): grains that drift by less than
    // sleep_speed [m/s] under a net load below sleep_load / 2 times their weight fall asleep,
    // and wake beyond sleep_load times their weight. Off by default.
    bool sleep = false;
    double sleep_speed = 0.5e-3;
    double sleep_load = 1.0;
};

// The default length of the analysis window: `conepen analyze` averages the frames over the
// last 1.5 mean grain diameters of tip travel (analysis/frame_analysis.hpp), so that the
// intermittent stagnant zone is seen through displacements rather than at one instant.
inline constexpr double kWindowTravelDiameters = 1.5;

// The default half-width of the analysis slab |y - y_axis| < w, in mean grain diameters: the
// slab whose grains the section fields and the section renders show.
inline constexpr double kSlabHalfWidthDiameters = 1.5;

struct OutputSpec {
    std::vector<double> frame_depths;  // write a frame when z_p passes each of these [m]
    std::vector<double> frame_times;   // and at these times after the push started [s]
    int frames_per_run = 0;            // and this many frames evenly spaced in depth
    // And this many frames evenly spaced over the last window_travel of the push, the last at
    // its final depth: the analysis window (window_frame_depths below).
    int window_frames = 0;
    double window_travel = 0.0;  // [m]; 0: kWindowTravelDiameters mean diameters
    // Per-grain fields stored in frames (id and radius always are): any of "position",
    // "velocity", "angular_velocity". All by default.
    std::vector<std::string> fields = {"position", "velocity", "angular_velocity"};
    bool stores(const std::string& field) const;
};

struct Scene {
    std::string name;
    std::string kind = "penetration";
    std::string source_path;    // the file as given
    std::string source_text;    // its text, verbatim
    std::string resolved_toml;  // the whole scene with `from` resolved
    MaterialSpec material;
    BedSpec bed;
    IntruderSpec intruder;
    SandpileSceneSpec sandpile;  // kind = "sandpile" only
    ContactSpec contact;
    NumericsSpec numerics;
    OutputSpec outputs;

    // Grain diameters after grain_scale [m].
    std::vector<double> scaled_diameters() const;
    // Their number mean [m].
    double mean_diameter() const;
    // The cone's axis (x, y) [m]: intruder.axis, else the centre of the box.
    std::array<double, 2> cone_axis() const;
};

// The depths z_p of the window frames of a push that ends at final_depth [m]: window_frames of
// them from final_depth - travel to final_depth, ascending (one frame: final_depth alone),
// those above the surface (z_p <= 0) left out.
std::vector<double> window_frame_depths(const Scene& sc, double final_depth);

// Reads, validates and resolves a scene file. Throws InputError (exit status 2) on bad input.
Scene load_scene(const std::string& path);
Scene load_scene_string(const std::string& text, const std::string& name);
// Builds from an already open table (used by studies, which embed scenes).
Scene scene_from_table(const ConfigTable& t);

MaterialSpec material_from_table(const ConfigTable& t);
IntruderSpec intruder_from_table(const ConfigTable& t);

}  // namespace conepen
