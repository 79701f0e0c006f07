// The subcommands of `conepen`. Each returns the process exit status: 0 success; errors are
// thrown (InputError -> 2, anything else -> 1) and reported once, in main.
//
// Adding a subcommand: write cmd_<name>.cpp with a `register_<name>` function that adds the
// subcommand and its options to the CLI and, in the subcommand's callback, stores the action
// to run; then add one row to kCommands in main.cpp.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

namespace conepen {
struct Scene;
}
namespace CLI {
class App;
}

namespace conepen::app {

struct GlobalOptions {
    int threads = 0;  // 0: the scene's value, else all cores
    bool quiet = false;
    // Wall-clock seconds between checkpoints of simulate and study runs [s]; 0: only the one
    // at the end of bed preparation and the one written on SIGINT/SIGTERM.
    double checkpoint_every_s = 300;
    // Set by `study` for its runs: the command that resumes the whole study, which the messages
    // of a stopped run name instead of a `simulate` of its generated scene.
    std::string study_command;
    // Refuse no scene for its estimated memory (core/memory_estimate.hpp).
    bool ignore_memory_estimate = false;
};

// A command stopped by SIGINT or SIGTERM after saving what it could; main prints the message
// (which says how to resume) and exits with status 130.
class Interrupted : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};
inline constexpr int kExitInterrupted = 130;

// What simulate does with an existing checkpoint of the run (RUN.h5.checkpoint/):
//   refuse             stop with an InputError (exit 2) saying to add --resume or delete it;
//   resume             continue from it; InputError when there is none, or when it belongs to
//                      another scene or thread count;
//   resume_or_restart  continue from it when it belongs to this scene and thread count, else
//                      say so, delete it and start over (what a study wants).
enum class CheckpointUse { refuse, resume, resume_or_restart };

struct SimulateResult {
    std::string run_path;
    std::int64_t grains = 0, steps = 0;
    double wall_s = 0, particle_steps_per_s = 0, psi_bulk = 0, surface_z = 0;
};



using CommandAction = std::function<int()>;
using CommandRegistrar = void (*)(CLI::App& cli, const GlobalOptions& g, CommandAction& action);

void register_simulate(CLI::App& cli, const GlobalOptions& g, CommandAction& action);
void register_info(CLI::App& cli, const GlobalOptions& g, CommandAction& action);
void register_kphi(CLI::App& cli, const GlobalOptions& g, CommandAction& action);
void register_bench(CLI::App& cli, const GlobalOptions& g, CommandAction& action);
void register_study(CLI::App& cli, const GlobalOptions& g, CommandAction& action);
void register_analyze(CLI::App& cli, const GlobalOptions& g, CommandAction& action);
void register_render(CLI::App& cli, const GlobalOptions& g, CommandAction& action);
void register_export_liggghts(CLI::App& cli, const GlobalOptions& g, CommandAction& action);
void register_import_liggghts(CLI::App& cli, const GlobalOptions& g, CommandAction& action);
void register_export_xdmf(CLI::App& cli, const GlobalOptions& g, CommandAction& action);
void register_report(CLI::App& cli, const GlobalOptions& g, CommandAction& action);

// "unknown subcommand 'simulat'; did you mean 'simulate'?" when the first word of the command
// line that is not a global option names no subcommand of `cli`; "" otherwise.
std::string unknown_subcommand(const CLI::App& cli, int argc, char** argv);

// Where conepen finds its data/ folder (materials, cones, scenes, studies).
std::string data_path(const std::string& relative);

SimulateResult simulate(const std::string& scene_path, const std::string& out_path,
                        const GlobalOptions& g, CheckpointUse use = CheckpointUse::refuse,
                        const std::string& bed_cache = "");
// With a bed cache folder (empty: none), as used by `study`. Throws Interrupted when a signal
// stopped it (a checkpoint is then saved, unless the bed was still being prepared).
SimulateResult simulate_scene(const Scene& sc, const std::string& out_path,
                              const GlobalOptions& g, const std::string& bed_cache,
                              CheckpointUse use = CheckpointUse::resume_or_restart);
// `conepen analyze`: /analysis into the run file, its keys merged into summary.json beside it
// (also run by `study` on each new run).
struct AnalyzeArgs {
    std::string run;
    double eps = 0.10;              // [1]
    double phi_measured_deg = NAN;  // [deg]; NaN: not given
    double window_depth_mm = NAN;   // tip travel of the window [mm]; NaN: the default
    bool print_result = true;       // the result lines on stdout (a quiet study: none)
};
int analyze(const AnalyzeArgs& args, const GlobalOptions& g);
int info(const std::string& run_path, bool json, int series_rows = 0);
int kphi(double phi_deg, const std::string& cones_dir, bool json);
int bench(const std::string& scene_path, int steps, double skin, const std::string& cache_dir,
          const GlobalOptions& g);

}  // namespace conepen::app
