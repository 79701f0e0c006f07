// Export of a conepen scene as a runnable LIGGGHTS 3.8 deck (the engine the paper used).
//
// write_liggghts_deck(scene, dir, options) writes into `dir`:
//   in.cone            the input script, with the parameter mapping and its known differences
//                      from conepen's Jiang rolling/twisting model in its comments
//   cone.stl           the cone mesh (ASCII STL), apex at the origin, moved into place at run time
//   run.sh             `mpirun -np N liggghts -in in.cone`, screen output to screen.txt
//   scene.toml         the scene with every `from` resolved
//   conepen_deck.json  what an importer needs: dt, speed, start gap, steps, frame list
//   frames/            filled at run time: frame_<step>.txt (custom dumps, sorted by id)
//   frames/bed.txt     filled at run time: the settled bed at step 0, before the cone moves
//   force.txt          filled at run time: step time tip_z tip_depth fx fy fz [SI], ke [J]
//                      (translational + rotational), contacts (grain pairs)
// The penetration phase starts at LIGGGHTS timestep 0 (reset after settling) with the tip
// `start_gap` above the surface estimate z_s = 2 <z> (the bed's mean grain height doubled), so
// tip_z(step) = z_s + gap - v step dt. A scene whose bed is given (bed.grains) gets a deck that
// creates exactly those grains (create_atoms single, set atom: diameter, density, velocity and
// angular velocity, 17 significant digits) instead of preparing a bed, runs the scene's own
// friction from the start, and places the tip `start_gap` above the z_s conepen measured on
// the same grains (DeckBed), so that both engines push the same bed along the same path.
// The cone stands on the scene's axis (Scene::cone_axis). Files go to a temporary sibling
// directory first and are renamed into place, so a failure leaves nothing half-written.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/scene.hpp"

namespace conepen {

struct DeckOptions {
    int ranks = 1;                        // MPI ranks written into run.sh (overridable there)
    int cone_facets = 96;                 // facets around the cone mesh
    std::optional<double> box_height;     // domain height [m]; default: what insertion and the
                                          // cone need plus two largest diameters
    double insert_fraction = 0.30;        // packing fraction of the insertion region [-]
    double settle_check_interval = 0.01;  // settling criterion checked this often [s]
    double relax_time = 0.02;             // minimum settling with the scene's own friction [s]
    bool overwrite = false;               // replace an existing `dir`
};

struct DeckFrame {
    std::int64_t step = 0;   // LIGGGHTS timestep after the reset (penetration start = 0)
    double tip_depth = 0.0;  // z_p at that step [m]
    std::string file;        // relative to the deck directory
};

// The numbers a deck is built from, derived from the scene alone.
struct DeckPlan {
    std::int64_t grains = 0;                  // N = psi W D h / <V>, <V> number-weighted [-]
    double mean_grain_volume = 0.0;           // [m^3]
    double mean_diameter = 0.0;               // number-weighted [m]
    double dt = 0.0;                          // [s]
    double box_height = 0.0;                  // [m]
    double insert_height = 0.0;               // top of the insertion region [m]
    double skin = 0.0;                        // neighbor skin [m]
    std::int64_t fall_steps = 0;              // first settling chunk: free fall from insert_height
    std::int64_t check_steps = 0;             // settling chunk between criterion checks
    std::int64_t max_settle_checks = 0;       // give up after max_time
    std::int64_t relax_steps = 0;             // chunk with the scene's friction
    std::int64_t penetration_steps = 0;       // (gap + final depth) / (v dt); 0 for kind = "bed"
    std::vector<DeckFrame> frames;            // sorted by step, no duplicates
    std::string bed_file = "frames/bed.txt";  // dump of the settled bed at step 0
};

// A bed the deck starts from instead of preparing one: the grains in conepen's box, in id order.
struct DeckBed {
    std::vector<double> radius;            // [m]
    std::vector<double> position;          // [m], N x 3, inside [0, W) x [0, D)
    std::vector<double> velocity;          // [m/s], N x 3
    std::vector<double> angular_velocity;  // [rad/s], N x 3
    double surface_z = 0.0;                // z_s as conepen measures it (core/bed_levels.hpp)
    std::size_t size() const { return radius.size(); }
};

// bed: the given bed, or null to prepare one.
DeckPlan plan_liggghts_deck(const Scene& scene, const DeckOptions& options,
                            const DeckBed* bed = nullptr);
// The text of in.cone for that plan.
std::string liggghts_input_script(const Scene& scene, const DeckOptions& options,
                                  const DeckPlan& plan, const DeckBed* bed = nullptr);
// Writes the deck; throws InputError for bad options or an existing `dir` without overwrite,
// RuntimeFailure for I/O errors. Returns the plan it used.
DeckPlan write_liggghts_deck(const Scene& scene, const std::string& dir, const DeckOptions& options,
                             const DeckBed* bed = nullptr);

}  // namespace conepen
