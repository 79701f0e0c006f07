// A study file: a matrix of materials x cones at one fidelity (data/studies/*.toml).
//
//   name, description
//   materials = ["A", "B", "C", "D"]          files in data/materials/ (or paths)
//   cones     = ["cone15", ..., "cone75"]     files in data/cones/ (or paths)
//   [fidelity]  name, grain_scale, cone_scale (R multiplied by this), width, height,
//               min_box_over_2R (a cone whose 2R times this exceeds width gets a box that
//               wide, and a bed of its own; default 0: every cone in the same box),
//               youngs_modulus (replaces E; omit to keep Table 1's), speed, dt_rayleigh,
//               margin, force_every, frames_per_run, window_frames (frames over the last
//               1.5 mean diameters of each push, the analysis window), skin, seed,
//               preparation_friction,
//               sandpile_grains (0, the default: no sandpiles), sandpile_grain_scale (default:
//               grain_scale), sandpile_pour_rate (grains per sqrt(d/g), default 8),
//               shaft_height, max_overlap, freeze_beyond, freeze_release, sleep, sleep_speed,
//               sleep_load (numerics.*), tiles (bed.preparation.tiles)
//   [fidelity.by_material.<name>]  youngs_modulus: this material's E instead of the
//               fidelity's (e.g. Table 1's for a material the softening overloads); applies
//               to its pushes and its sandpile. A name the study does not run is an error.
//
// Each (material, cone) becomes an ordinary scene, generated as TOML text that includes the
// material and cone files, so every run file stores exactly what it simulated. With
// sandpile_grains > 0 each material also gets one kind = "sandpile" scene "sandpile_<material>"
// (the fidelity's youngs_modulus, dt_rayleigh, skin and seed apply to it too), for the
// measured phi.
#pragma once

#include <string>
#include <vector>

namespace conepen::study {

struct StudyRun {
    std::string name;  // "<material>_<cone>"
    std::string material, cone;
    std::string scene_toml;  // the generated scene
};

struct StudySpec {
    std::string name, description, fidelity_name, source_path;
    std::vector<StudyRun> runs;
    std::vector<StudyRun> sandpiles;  // one "sandpile" scene per material (cone ""), or none
    std::string fidelity_toml;        // the [fidelity] table as written, for the report
};

StudySpec load_study(const std::string& path);

}  // namespace conepen::study
