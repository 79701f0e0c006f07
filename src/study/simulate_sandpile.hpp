// `conepen simulate SANDPILE.toml -o RUN.h5` for kind = "sandpile": pour the pile
// (dem/sandpile.hpp), fit its angle of repose phi (analysis/repose_fit.hpp) and write the run
// file: /scene, /bed (the pile's grain counts and timings), /frames/000000 (the final pile; ids
// below /bed/base_grains are the fixed rough base) and /provenance, as for other runs, plus the
// /sandpile group (io/sandpile_record.hpp). While it pours, RUN.h5.checkpoint/ holds a
// checkpoint (io/checkpoint_file.hpp, phase "sandpile") every --checkpoint-every seconds and on
// SIGINT/SIGTERM, taken between two chunks of steps, from which `use` resumes it.
#pragma once

#include <string>

#include "io/run_file.hpp"
#include "io/sandpile_record.hpp"
#include "study/simulate_run.hpp"

namespace conepen::dem {
struct System;
struct SandpileReport;
struct PileGrains;
}  // namespace conepen::dem

namespace conepen::study {

SimulateResult simulate_sandpile(const Scene& sc, const std::string& out_path, const RunOptions& g,
                                 CheckpointUse use);

// The phi fit of a poured pile, as stored in /sandpile (fit_status "not fitted" in a build
// without the analysis library).
SandpileRecord fit_sandpile(const dem::System& s, const dem::SandpileReport& report,
                            const Scene& sc);
// The same fit on the poured grains of a pile in a periodic box of period_x x period_y [m]
// (a LIGGGHTS pile read back by import-liggghts).
SandpileRecord fit_sandpile_grains(const dem::PileGrains& pile, const dem::SandpileReport& report,
                                   double period_x, double period_y, const Scene& sc);

// /scene of a sandpile run file: the material and numerics, [sandpile] instead of bed and cone.
ScalarTable sandpile_scene_scalars(const Scene& sc, double dt, double t_r);
// /bed of a sandpile run file: the pile's counts, timings and its base.
ScalarTable pile_scalars(const dem::SandpileReport& r, double mean_diameter);

}  // namespace conepen::study
