// `conepen bench [--scaling | --checkpoint DIR]`: the engine's throughput on the reference
// scene, or on a saved push (study/bench.hpp).
#include <CLI/CLI.hpp>
#include <memory>

#include "app/commands.hpp"
#include "core/data_path.hpp"
#include "study/bench.hpp"

namespace conepen::app {

void register_bench(CLI::App& cli, const GlobalOptions& g, CommandAction& action) {
    struct Args {
        std::string scene, cache;  // scene empty: data/scenes/bench_reference.toml
        std::string checkpoint;
        int steps = 0;
        double skin = 0;
        bool scaling = false, phases = false;
        std::vector<double> sizes{1e4, 1e5, 1e6};
    };
    auto a = std::make_shared<Args>();
    auto* sub =
        cli.add_subcommand("bench", "engine throughput on the reference scene, 1 and 2 threads");
    sub->add_option("--scene", a->scene,
                    "reference scene (default: data/scenes/bench_reference.toml)");
    sub->add_option("--steps", a->steps,
                    "penetration steps (default: the scene's full push; --scaling: 200)");
    sub->add_option("--skin", a->skin,
                    "Verlet skin for the push, in mean diameters (default: the scene's)");
    sub->add_option("--bed-cache", a->cache,
                    "folder to keep the settled bed in (reused next time)");
    sub->add_flag("--scaling", a->scaling,
                  "wall time per particle-step at N = --sizes grains (tiles of the reference "
                  "bed) and its exponent in N; 1 and 2 threads in turn (the speed-up at each N) "
                  "unless --threads");
    sub->add_flag("--phases", a->phases,
                  "also the wall time of each thread in each phase of the step");
    sub->add_option("--checkpoint", a->checkpoint,
                    "a push's checkpoint folder (RUN.h5.checkpoint): its next steps with the "
                    "dormant sleeping grains skipped and visited in turn")
        ->check(CLI::ExistingDirectory);
    sub->add_option("--sizes", a->sizes, "grain counts for --scaling")
        ->capture_default_str()
        ->check(CLI::Range(1.0, 1e8));
    sub->callback([a, &g, &action] {
        action = [a, &g] {
            const std::string scene =
                a->scene.empty() ? data_path("scenes/bench_reference.toml") : a->scene;
            if (!a->checkpoint.empty()) return study::bench_checkpoint(a->checkpoint, a->steps, g);
            return a->scaling ? study::bench_scaling(scene, a->steps, a->sizes, a->cache, g)
                              : study::bench(scene, a->steps, a->skin, a->cache, a->phases, g);
        };
    });
}
}  // namespace conepen::app
