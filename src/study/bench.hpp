// `conepen bench`: the engine's throughput on the reference scene (data/scenes/
// bench_reference.toml), as printed figures, never as a timed test.
#pragma once

#include <string>
#include <vector>

#include "study/run_options.hpp"

namespace conepen::study {

// The push of the scene at scene_path on 1 and 2 threads (or RunOptions::threads): particle-
// steps per second, bytes per grain, and the 2-thread speed-up from alternating segments;
// `phases` adds each thread's wall time per phase of the step. steps <= 0: the scene's whole
// push; skin <= 0: the scene's Verlet skin [mean diameters].
int bench(const std::string& scene_path, int steps, double skin, const std::string& cache_dir,
          bool phases, const RunOptions& o);
// The steps of the push saved in the checkpoint folder `dir` (RUN.h5.checkpoint), in
// alternating segments with the dormant grains skipped and visited (dem/dormant.hpp): the
// speed-up of skipping them, paired, and the shares asleep and dormant (bench_checkpoint.cpp).
// steps <= 0: 2000.
int bench_checkpoint(const std::string& dir, int steps, const RunOptions& o);
// Wall time per particle-step at N = sizes grains (tiles of the reference bed) and its exponent
// in N.
int bench_scaling(const std::string& scene_path, int steps, const std::vector<double>& sizes,
                  const std::string& cache_dir, const RunOptions& o);

}  // namespace conepen::study
