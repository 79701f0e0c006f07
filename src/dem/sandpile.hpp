// A poured sandpile for the angle of repose phi (Iikawa & Katsuragi, Sec. 2.2 and Fig. 2).
//
// Protocol (pouring onto a rough base):
//   1. The whole periodic box floor is covered by one layer of fixed grains of the material's
//      size mix on a square lattice of spacing d_max (no two touch), centres at z = d_max / 2:
//      the rough base. They are held still as frozen grains (infinite mass: inv_mass =
//      inv_inertia = 0, as far-field freezing holds grains, dem/far_field.hpp): never moved, no
//      pairs among them, and a contact with one is damped as against a wall (effective mass
//      that of the poured grain). The poured grains see a wall of spheres at rest.
//   2. Grains are inserted at `pour_rate` into a vertical inlet cylinder of radius
//      `inlet_radius` and height 2 d_max above the box centre, without overlap, moving down at
//      sqrt(2 g 2 d_max) (as if fallen through the inlet). The inlet's bottom follows the pile:
//      it stays `drop_height` above the highest resting grain top near the axis, so every grain
//      lands with about the same speed (a funnel lifted with the pile).
//   3. After the last grain is in, the pile relaxes until the mean kinetic energy of the poured
//      grains falls below `kinetic_energy_per_grain` (or `max_settle_time` elapses).
// With `sleep` (the scene's numerics.sleep) the grains that have come to rest in the pile fall
// asleep (dem/sleep.hpp) after every insertion interval and wake when a landing or flowing
// grain loads them: a large pile then costs about its flowing surface layer per step, not all
// its grains. Its effect on phi is measured against the same pours awake.
// phi is then fitted to the final surface by analysis/repose_fit.hpp.
//
// Scale: with E fixed and every length scaled, phi depends on grain_scale only through the
// stiffness number rho g d / E (about 1e-4 at d = 5 mm: the grains stay rigid), provided the
// pile size in grains, the rate in grains per sqrt(d/g) and the drop height in d are kept.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "dem/system.hpp"

namespace conepen::dem {

struct SandpileSpec {
    MaterialSpec material;                   // Table 1 values as they are; diameters before scaling
    ContactSpec contact;                     // the contact laws (core/scene.hpp)
    double grain_scale = 1.0;                // diameters multiplied by this [-]
    std::int64_t grains = 3000;              // grains poured [-]
    double box_width = 0.2;                  // periodic box, x and y [m]
    double inlet_radius = 0.01;              // [m]
    double drop_height = 0.01;               // inlet bottom above the pile top near the axis [m]
    double pour_rate = 2000;                 // [grains/s]
    double dt_rayleigh = 0.55;               // dt / T_R (the paper's 4 us for 1.7 mm grains) [-]
    double kinetic_energy_per_grain = 1e-9;  // settled below this mean KE [J]
    double max_settle_time = 2.0;            // give up settling after this [s]
    double skin = 0.25;                      // Verlet skin as a fraction of the mean diameter [-]
    std::uint64_t seed = 1;
    int threads = 1;
    bool sleep = false;         // grains at rest fall asleep (dem/sleep.hpp) [-]
    double sleep_speed = 5e-4;  // v_s of dem/sleep.hpp [m/s]
    double sleep_load = 1.0;    // L of dem/sleep.hpp [-]

    std::vector<double> scaled_diameters() const;  // [m]
    double mean_diameter() const;                  // number mean of the scaled diameters [m]
};

// A spec with geometry derived from the grain count (core/scene.hpp, sandpile_defaults), for a
// pile no flatter than phi_min: the cone holding N grains at packing 0.6 has toe radius
// R = (3 V / (pi tan phi_min))^(1/3); the box is 2 * 1.5 R wide (the toe stays clear of the
// periodic images), the inlet radius 3 d, the drop height 2 d, the rate 8 grains per
// sqrt(d/g), and the settling threshold 1e-4 m g d (an rms speed of 1.4 % of sqrt(g d)); d and
// m are the mean diameter and mass.
SandpileSpec sandpile_spec_for(const MaterialSpec& material, double grain_scale,
                               std::int64_t grains, double phi_min = 0.26);

// The spec of a kind = "sandpile" scene: its [sandpile] table, [bed] grain_scale, and
// [numerics] dt (or dt_rayleigh), skin and seed.
SandpileSpec sandpile_spec_for_scene(const Scene& sc, int threads);

// Checks the spec; throws InputError naming the field, the value and the allowed range.
void validate(const SandpileSpec& spec);

struct SandpileReport {
    std::int64_t base_grains = 0;  // fixed grains of the rough base
    std::int64_t poured = 0;       // grains poured (ids base_grains .. base_grains + poured)
    std::int64_t steps = 0;
    // Steps times the poured grains present at each: the grains the integrator moved (the base
    // is frozen), the count behind a sandpile's particle-steps per second.
    std::int64_t moving_particle_steps = 0;
    double dt = 0;                        // [s]
    double pour_time = 0;                 // [s]
    double settle_time = 0;               // [s]
    double kinetic_energy_per_grain = 0;  // of the poured grains at the end [J]
    bool settled = false;
    double base_z = 0;                  // mean top of the base grains [m]
    double centre_x = 0, centre_y = 0;  // the inlet axis [m]
    double max_toe_radius = 0;          // largest horizontal distance of a poured grain [m]
    // With sleeping grains: the sleep checks made and the sum over them of the share of the
    // poured grains asleep (the mean share is their ratio; 0 checks: sleeping off).
    std::int64_t sleep_checks = 0;
    double asleep_share_sum = 0;
    double asleep_share() const { return sleep_checks ? asleep_share_sum / sleep_checks : 0.0; }
};

// The system before pouring: box, materials, dt, the rough base (ids 0 .. base - 1).
System sandpile_system(const SandpileSpec& spec);

// The numbers of the pouring protocol that pour_sandpile derives from the spec and the system
// (sandpile_system's, before pouring): what a LIGGGHTS deck of the same pour needs
// (io/liggghts_sandpile_deck.hpp).
struct SandpileProtocol {
    double dt = 0;                      // [s]
    double base_z = 0;                  // mean top of the base grains [m]
    double centre_x = 0, centre_y = 0;  // the inlet axis [m]
    double inlet_radius = 0;            // [m]
    double inlet_height = 0;            // 2 d_max [m]
    double entry_speed = 0;             // sqrt(2 g inlet_height), downwards [m/s]
    double drop_height = 0;             // inlet bottom above the pile top near the axis [m]
    double pour_rate = 0;               // [grains/s]
    std::int64_t insert_every = 1;      // steps between insertions (and lifts of the inlet)
    std::int64_t check_every = 1;       // steps between settling checks
    double slow = 0;                    // a grain slower than this rests, for the pile top [m/s]
    double top_reach = 0;               // the pile top is sought within this of the axis [m]
    double min_settle_time = 0;         // never settled before twice the inlet's fall time [s]
    double z_limit = 0;                 // inlet top above this: the pile reached the box top [m]
};
SandpileProtocol sandpile_protocol(const SandpileSpec& spec, const System& s);

// progress(phase, simulated time in the phase [s], poured grains, KE per poured grain [J])
using SandpileProgress = std::function<void(const char*, double, std::int64_t, double)>;

// Where a pour stands after one of its chunks of steps (an insertion interval while pouring, a
// kinetic-energy check while the pile settles): with the System of that moment, enough to
// finish the pile as if it had never stopped (a checkpoint of `conepen simulate` saves both).
struct SandpileState {
    bool settling = false;    // the last grain is in and the pile relaxes
    double pour_start = 0;    // s.time when the pour began [s]
    double settle_start = 0;  // s.time when the relaxation began [s]
    double inlet_z = 0;       // the inlet's bottom [m]
    std::string inlet_rng;    // the inlet's generator (std::mt19937_64 in its text form)
    SandpileReport report;    // so far
};
// Called after every chunk; it may throw to stop the pour, and the state it saw continues it.
using SandpileCheck = std::function<void(const SandpileState&)>;

// Pours and settles the pile in `s` (made by sandpile_system for the same spec). With `resume`
// (a state passed to at_chunk, `s` restored to that moment) the pour goes on from there.
SandpileReport pour_sandpile(System& s, const SandpileSpec& spec,
                             const SandpileProgress& progress = {},
                             const SandpileCheck& at_chunk = {},
                             const SandpileState* resume = nullptr);

// The poured grains as plain arrays: positions N x 3 row-major [m] and radii [m].
struct PileGrains {
    std::vector<double> positions, radii;
};
PileGrains pile_grains(const System& s, const SandpileReport& report);

}  // namespace conepen::dem
