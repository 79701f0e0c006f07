// Import of a finished LIGGGHTS run of an exported deck (io/liggghts_deck.hpp) into a conepen
// run file with the layout of io/run_file.hpp, so that info, analyze and render read it as they
// read conepen's own runs.
//
//   /scene    the deck's scene.toml (resolved) and its scalars, as the caller builds them
//   /bed      from the deck's bed dump (step 0, settled, before the cone moves), measured by
//             the same code as conepen's own beds (core/bed_levels.hpp), so that z_p means the
//             same in runs of both engines:
//             grains; mean_diameter d = <2 r> by number, of the dump's grains [m];
//             axis_x, axis_y = the scene's intruder.axis (default W / 2, D / 2) [m];
//             psi_bulk, the exact sphere-slab packing in [2 d, max(3 d, z_flat - 2 d)], and
//             surface_z = 2 d + V(z > 2 d) / (psi_bulk pi
//             rc^2) in the cylinder of radius rc = min(W / 2, D / 2, max(R, 10 d)) about the
//             axis [m], both as core/bed_levels.hpp defines them;
//             surface_z_deck = the deck's z_s = 2 <z>_mass, on which it placed the cone [m];
//             and, from screen.txt, preparation_time, relaxation_time [s] and
//             kinetic_energy_per_grain [J] when the deck's markers are there
//   /series   the force file: step, time, force_x/y/z, kinetic_energy
//             (translational + rotational), contact_count (grain pairs only: LIGGGHTS's
//             contact/atom does not count wall contacts, conepen's count does)
//             tip_z = z_s,deck + gap - v dt step and tip_depth = surface_z - tip_z
//   /frames   one per dump the manifest lists, tip_z and tip_depth as in /series,
//             time = dt step
//
// Every inconsistency (wrong manifest, a run that did not finish, a dump of another bed or step)
// throws InputError naming the file (and the line, for text files). The run file is built in
// memory and written by RunWriter::finish() (a partial file, fsync, rename): on any failure
// nothing is left behind. The caller holds the run's lock (core/file_lock.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/scene.hpp"
#include "io/frame.hpp"
#include "io/liggghts_deck.hpp"
#include "io/run_file.hpp"

namespace conepen {

// conepen_deck.json, as written by write_liggghts_deck.
struct DeckManifest {
    std::string path;  // the manifest file, for messages
    std::string scene, kind;
    std::int64_t grains = 0;
    double dt = 0.0;  // [s]
    int ranks = 1;
    double speed = 0.0, start_gap = 0.0;  // [m/s], [m] (penetration only)
    std::int64_t penetration_steps = 0;
    int force_every = 0;
    std::string force_file, bed_file;  // relative to the deck directory
    bool given_bed = false;  // the deck created a given bed; z_s is conepen's measure of it
    std::vector<DeckFrame> frames;
    // kind = "sandpile" (io/liggghts_sandpile_deck.hpp): bed_file is the final pile's dump.
    std::int64_t base_grains = 0;       // ids 1 .. base_grains: conepen's base
    double base_z = 0.0;                // [m]
    double axis_x = 0.0, axis_y = 0.0;  // the inlet axis [m]
    double box_width = 0.0;             // periodic x and y [m]
    double base_density_factor = 1.0;   // [-]
};

DeckManifest read_deck_manifest(const std::string& deck_dir);

// What the deck's `print "conepen: ..."` markers and LIGGGHTS's own lines in screen.txt say.
struct LiggghtsScreenLog {
    std::string version;  // "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, ...)"
    std::optional<std::int64_t> settle_end_step, relax_end_step;  // LIGGGHTS steps from start
    std::optional<double> kinetic_energy_per_grain;               // at the end of relaxing [J]
    std::optional<double> wall_s;                                 // "Total wall time" [s]
    double loop_s = 0.0;  // sum of the "Loop time of T" of every run command [s]
};

// Reads `path` when it exists (an absent file gives an empty log); malformed marker lines throw
// InputError naming file and line.
LiggghtsScreenLog read_liggghts_screen_log(const std::string& path);

// /bed of an imported run (see the top of this file).
ScalarTable imported_bed_scalars(const Frame& bed, const Scene& scene, double surface_z_deck,
                                 const LiggghtsScreenLog& log, double dt);

struct LiggghtsImportInputs {
    Scene scene;                // the deck's scene.toml
    ScalarTable scene_scalars;  // written to /scene
    Provenance provenance;      // written to /provenance
};

struct LiggghtsImportReport {
    std::int64_t grains = 0;
    std::size_t samples = 0, frames = 0;
    double surface_z = 0.0, surface_z_deck = 0.0, psi_bulk = 0.0;  // [m], [m], [-]
};

// Reads deck_dir (manifest, force file, bed dump, frame dumps) into the run file out_path.
LiggghtsImportReport import_liggghts_run(const std::string& deck_dir,
                                         const LiggghtsImportInputs& inputs,
                                         const std::string& out_path);

}  // namespace conepen
