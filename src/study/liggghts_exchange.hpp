// LIGGGHTS and ParaView interop (io/liggghts_deck.hpp, io/liggghts_import.hpp, io/xdmf.hpp) as
// the command line offers it: a deck of one scene or of the paper's whole matrix with its cost,
// and a finished deck run read back as a run file.
#pragma once

#include <string>

#include "core/scene.hpp"
#include "io/liggghts_deck.hpp"
#include "io/liggghts_sandpile_deck.hpp"
#include "study/liggghts_foreign_import.hpp"

namespace conepen::study {

// LIGGGHTS 3.8.0 (Debian), hertz + tangential history + epsd3 rolling friction, one rank, on the
// reference scene (tests/liggghts/bench_liggghts.sh) on one core of a 2-core x86-64 machine:
// the lower of the medians of two runs of five of data/reference/make_bench.py (3.90e6 and
// 4.01e6 particle-steps/s at 4 655 grains, single runs 3.0-4.1e6; the later one is in
// data/reference/bench.json), so the estimate errs towards more core-hours.
constexpr double kLiggghtsThroughput = 3.9e6;  // [particle-steps/s per core]

// The paper's 5 cones x 4 materials at full size, one deck each under dir, and dir/COST.md
// (the particle-steps and core-hours of each at `throughput` and MPI `efficiency`).
int export_paper(const std::string& dir, const DeckOptions& o, double throughput,
                 double efficiency);
// What the sandpile deck of a kind = "sandpile" scene is built from: conepen's protocol for it
// (dem::sandpile_protocol) and the base dem::sandpile_system lays, grain for grain.
SandpileDeckInputs sandpile_deck_inputs(const Scene& sc);
// A runnable deck of the scene at scene_path in dir (for a sandpile: the pour,
// io/liggghts_sandpile_deck.hpp).
int export_one(const std::string& scene_path, const std::string& dir, const DeckOptions& o);
// The finished deck run in dir as the run file `out`.
int import_run(const std::string& dir, const std::string& out);
// A LIGGGHTS run conepen did not write (study/liggghts_foreign_import.hpp) as the run file `out`.
int import_foreign_run(const ForeignImport& in, const std::string& out);

}  // namespace conepen::study
