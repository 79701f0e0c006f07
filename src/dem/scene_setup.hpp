// From a validated Scene to a running system: materials, box, time step, the prepared bed and
// the cone penetration protocol of the paper (Section 2.2).
//
// Bed preparation protocol: N = psi_target W D h / <V_grain> grains are inserted on a jittered
// lattice and settle under gravity with the temporary preparation friction and rolling chi
// (bed.preparation), until the kinetic energy per grain falls below the threshold; then the
// material's own mu and chi are restored and the bed relaxes again to the same threshold.
// Lower preparation friction gives a denser bed; the measured bulk packing fraction (between
// 2 d_mean above the floor and 2 d_mean below the surface) is reported, not assumed.
//
// Penetration protocol: the cone axis stands at the scene's intruder.axis (by default the
// centre of the box); the tip starts start_gap above the free surface z_s there, and at least
// above the highest grain under the cone, and moves down at the scene's speed until
// z_p = z_s - z_tip reaches the final depth.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "core/grains_source.hpp"
#include "core/scene.hpp"
#include "dem/bed.hpp"
#include "dem/energy_watch.hpp"
#include "dem/system.hpp"

namespace conepen::dem {

// The material table of a scene's laws, with grain-grain friction mu_gg and width ratio chi
// (bed preparation passes its own lower values; the cone keeps mu_og throughout).
Materials materials_for(const MaterialSpec& m, double friction_gg, double chi,
                        const ContactSpec& laws);

// Box, materials, gravity, dt and skin for a scene; no grains yet, cone inactive.
System system_for_scene(const Scene& sc, int threads);

struct BedReport {
    std::int64_t grains = 0;
    double mean_diameter = 0;  // number mean of the scaled diameters [m]
    double surface_z = 0;      // free surface at the axis [m]
    double psi_bulk = 0;       // bulk packing fraction [-]
    double axis_x = 0, axis_y = 0;
    SettleResult preparation, relaxation;
    std::optional<GrainsSource> source;  // a given bed's file (scene key bed.grains)
};

// Where a bed preparation stands after one of its settling checks: with the System of that
// moment, enough to finish the preparation exactly as if it had never stopped (a checkpoint of
// `conepen simulate` saves both while a bed settles).
enum class BedStage { deposition, relaxation };
struct BedPreparationState {
    BedStage stage = BedStage::deposition;
    SettleState settle;       // the stage's settling so far
    SettleResult deposition;  // the finished deposition, in the relaxation stage
};
const char* bed_stage_name(BedStage stage);  // "deposition", "relaxation"

// Called after every settling check of the preparation; it may throw to stop the preparation,
// and the state it saw continues it later (the `resume` arguments below).
using BedProgress = std::function<void(const BedPreparationState&)>;
// The whole protocol: deposit_bed, then relax_bed; from `resume` on when given.
BedReport prepare_bed(System& s, const Scene& sc, const BedProgress& progress = {},
                      const BedPreparationState* resume = nullptr);

// Insertion and settling under the preparation friction and chi. Of the material only E, nu,
// e and the density act here (mu_gg, mu_og and chi do not: the cone is not in the box yet),
// so Types A-D of Table 1 share one deposited bed; `deposit_key_text` lists what it depends on.
// With `resume` (its stage the deposition, `s` restored to it) the grains are not inserted
// again and the settling goes on.
SettleResult deposit_bed(System& s, const Scene& sc, const BedProgress& progress = {},
                         const BedPreparationState* resume = nullptr);
// The material's own mu and chi restored, settled again (from `resume` on when given: its
// stage the relaxation, `s` restored to it), measured.
BedReport relax_bed(System& s, const Scene& sc, const SettleResult& deposition,
                    const BedProgress& progress = {}, const BedPreparationState* resume = nullptr);

// The bed measurements, for an already settled system: psi_bulk and z_s at the box centre as
// core/bed_levels.hpp defines them (the LIGGGHTS import measures its beds with the same code),
// for the scene's mean diameter, packing target and cone radius.
BedReport measure_bed(const System& s, const Scene& sc);

struct PenetrationSample {
    std::int64_t step;
    double time, tip_z, tip_depth;  // [s], [m], [m]
    Vec3 force;                     // grains on the cone [N]
    double kinetic_energy;          // [J]
    std::int64_t contacts;
    double max_overlap;  // largest delta / min(r_i, r_j) since the last sample [-]
};

struct PenetrationHooks {
    std::function<void(const PenetrationSample&)> sample;        // every force_every steps
    std::function<void(const System&, double tip_depth)> frame;  // at the frame depths
    std::function<void(double fraction_done)> progress;          // now and then
    // After each run of steps the loop advances in one call (at most 200 steps, ending at every
    // sample, frame, release and energy check), once its sample and frames are out: false
    // stops the loop at this step boundary (continue_penetration then returns with the state
    // ready to be saved).
    std::function<bool(const System&)> keep_going;
};

// What the energy watch of a push saw (dem/energy_watch.hpp).
struct EnergyWatchStats {
    std::int64_t checks = 0;
    double largest_relative_growth = -INFINITY;  // growth / (E_kin + E_elastic + |W|) [-]
};

struct PenetrationReport {
    std::int64_t steps = 0;
    double start_tip_z = 0, final_depth = 0;
    EnergyWatchStats energy;
};

// What the penetration loop carries from step to step besides the System: with it and the
// System saved at a step boundary, continue_penetration goes on exactly as if never stopped.
// The frame depths and times are the scene's, sorted; next_* index into them.
struct PenetrationState {
    double start_tip_z = 0;        // tip height when the push started [m]
    double final_depth = 0;        // z_p at which the push stops [m]
    double start_time = 0;         // System::time when the push started [s]
    std::int64_t total_steps = 0;  // steps of the whole push
    std::int64_t steps_done = 0;
    std::int64_t next_frame = 0;       // next frame depth to write
    std::int64_t next_time = 0;        // next frame time to write
    double overlap_since_sample = 0;   // peak delta / r_min since the last sample [-]
    std::int64_t frozen_grains = 0;    // held still by far-field freezing (dem/far_field.hpp)
    std::int64_t released_grains = 0;  // of those, released when disturbed
    std::int64_t sleep_checks = 0;     // sleeping grains (dem/sleep.hpp): checks so far
    double asleep_share_sum = 0;       // and the sum over them of the share of grains asleep
    bool finished() const { return steps_done >= total_steps; }
};

// Places the cone (start_gap above z_s, raised until it touches no grain), evaluates the forces
// with it in place and emits the first sample.
PenetrationState begin_penetration(System& s, const Scene& sc, const BedReport& bed,
                                   const PenetrationHooks& hooks);
// Pushes until the final depth or until hooks.keep_going says stop; returns st.finished().
// An EnergyWatch with `watch` runs alongside (started afresh on each call); what it saw goes
// to `stats` when given.
bool continue_penetration(System& s, const Scene& sc, const BedReport& bed, PenetrationState& st,
                          const PenetrationHooks& hooks, const EnergyWatchSettings& watch = {},
                          EnergyWatchStats* stats = nullptr);
// begin_penetration, then continue_penetration to the end.
PenetrationReport run_penetration(System& s, const Scene& sc, const BedReport& bed,
                                  const PenetrationHooks& hooks,
                                  const EnergyWatchSettings& watch = {});

}  // namespace conepen::dem
