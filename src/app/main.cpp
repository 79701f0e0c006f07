// conepen: headless DEM workbench for cone penetration into dry granular beds.
// A thin driver: register the subcommands, parse the command line, run the chosen one, and
// map errors to exit codes (0 success, 2 bad input, 1 runtime failure, 130 stopped by
// SIGINT/SIGTERM after saving a checkpoint).
#include <malloc.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>

#include "app/commands.hpp"
#include "app/progress.hpp"
#include "core/error.hpp"
#include "core/version.hpp"

namespace conepen::app {

// One row per subcommand (see commands.hpp).
constexpr CommandRegistrar kCommands[] = {
    register_simulate,        register_info,        register_kphi,   register_bench,
    register_study,           register_analyze,     register_render, register_export_liggghts,
    register_import_liggghts, register_export_xdmf, register_report,
};

}  // namespace conepen::app

int main(int argc, char** argv) {
    using namespace conepen;
    // How OpenMP threads wait at the barriers of a step. Spinning for the runtime's default
    // (about 3 ms) is ruinous on a shared or oversubscribed machine (measured here: 2 threads
    // 10x slower than 1 while other work ran); sleeping at once costs a wake-up of tens of
    // microseconds at every barrier. A spin of 2000 rounds (about 30 us, a tenth of a step of
    // the bench scene) catches most waits: +7.7 % on two threads alone on 2 cores, -12 % with
    // two such runs at once (data/reference/README.md, "Measured figures"). The runtime
    // reads these variables when it loads, before main, so set them and start again; a
    // user's own setting of either is kept (OMP_WAIT_POLICY=PASSIVE alone: no spinning).
    if (!std::getenv("OMP_WAIT_POLICY") && !std::getenv("GOMP_SPINCOUNT")) {
        setenv("OMP_WAIT_POLICY", "PASSIVE", 1);
        setenv("GOMP_SPINCOUNT", "2000", 1);
        execv("/proc/self/exe", argv);  // returns only on failure: then run as we are
    }
    // Freed memory stays with the process for the next allocation. Each list build at 10^6
    // grains allocates its arrays afresh (hundreds of MB, the contact histories most), and
    // glibc hands blocks that large to the kernel and back: every page of them then faults and
    // is zeroed again at every build.
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
    CLI::App cli{"conepen: DEM studies of cone penetration into dry granular beds"};
    cli.set_version_flag("--version", std::string("conepen ") + kVersion + " (" + kGitCommit + ")");
    cli.require_subcommand(1);
    app::GlobalOptions g;
    g.progress = [](const std::string& task) -> std::unique_ptr<conepen::study::ProgressSink> {
        return std::make_unique<app::Progress>(task);
    };
    cli.add_option("--threads", g.threads, "worker threads (default: the scene's, else all cores)")
        ->check(CLI::Range(0, 1024));
    cli.add_flag("-q,--quiet", g.quiet, "no progress output");
    cli.add_option("--checkpoint-every", g.checkpoint_every_s,
                   "seconds of wall time between checkpoints of simulate/study runs (0: only "
                   "after bed preparation and on SIGINT/SIGTERM)")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    cli.add_flag("--no-memory-check", g.ignore_memory_estimate,
                 "run a scene even when its estimated memory exceeds what the machine has");
    app::CommandAction action;
    for (auto reg : app::kCommands) reg(cli, g, action);

    // A first word that is no subcommand is named, with the closest one (CLI11 alone says
    // only that a subcommand is required).
    if (const std::string unknown = app::unknown_subcommand(cli, argc, argv); !unknown.empty()) {
        std::fprintf(stderr, "conepen: error: %s\n", unknown.c_str());
        return 2;
    }
    try {
        cli.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = cli.exit(e);
        return code == 0 ? 0 : 2;
    }
    try {
        return action ? action() : 2;
    } catch (const study::Interrupted& e) {
        std::fprintf(stderr, "conepen: %s\n", e.what());
        return app::kExitInterrupted;
    } catch (const InputError& e) {
        std::fprintf(stderr, "conepen: error: %s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "conepen: failed: %s\n", e.what());
        return 1;
    }
}
