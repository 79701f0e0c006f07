// `conepen export-liggghts`, `import-liggghts` and `export-xdmf`: the LIGGGHTS and ParaView
// exchange (study/liggghts_exchange.hpp, io/xdmf.hpp).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <memory>
#include <utility>

#include "app/commands.hpp"
#include "core/error.hpp"
#include "io/liggghts_force.hpp"
#include "io/xdmf.hpp"
#include "study/liggghts_exchange.hpp"

namespace conepen::app {

void register_export_liggghts(CLI::App& cli, const GlobalOptions&, CommandAction& action) {
    struct Args {
        std::string scene, dir;
        bool paper = false;
        double throughput = study::kLiggghtsThroughput, efficiency = 1.0;
        DeckOptions deck;
    };
    auto a = std::make_shared<Args>();
    auto* sub = cli.add_subcommand("export-liggghts", "write a LIGGGHTS 3.8 deck and run.sh");
    sub->add_option("scene", a->scene, "scene file (TOML)");
    sub->add_option("-o,--output", a->dir, "deck directory to write")->required();
    sub->add_option("--ranks", a->deck.ranks, "MPI ranks written into run.sh")
        ->check(CLI::Range(1, 1 << 20));
    sub->add_flag("--paper", a->paper, "the paper's 5 cones x 4 materials at full size");
    sub->add_option("--throughput", a->throughput,
                    "one-core throughput for the cost estimate [particle-steps/s] (default: "
                    "LIGGGHTS 3.8.0 on one core, 3.9e6)")
        ->check(CLI::PositiveNumber);
    sub->add_option("--efficiency", a->efficiency, "MPI parallel efficiency for the estimate")
        ->check(CLI::Range(1e-3, 1.0));
    sub->add_flag("--overwrite", a->deck.overwrite, "replace existing deck directories");
    sub->callback([a, &action] {
        action = [a] {
            if (a->paper == !a->scene.empty())
                throw InputError({"", 0, "scene"}, a->scene, "give either a scene file or --paper",
                                 "exactly one of them");
            return a->paper ? study::export_paper(a->dir, a->deck, a->throughput, a->efficiency)
                            : study::export_one(a->scene, a->dir, a->deck);
        };
    });
}

void register_import_liggghts(CLI::App& cli, const GlobalOptions&, CommandAction& action) {
    struct Args {
        std::string dir, out, force_columns;
        study::ForeignImport foreign;
        double dt = 0, tip_start_z = 0;
    };
    auto a = std::make_shared<Args>();
    auto* sub = cli.add_subcommand(
        "import-liggghts",
        "read a finished LIGGGHTS run into RUN.h5: a deck export-liggghts wrote (DIR), or any "
        "run (--scene, --dump, --force)");
    sub->add_option("deck", a->dir, "deck directory (from export-liggghts, after run.sh)");
    sub->add_option("-o,--output", a->out, "run file to write (HDF5)")->required();
    auto* scene = sub->add_option("--scene", a->foreign.scene_path,
                                  "scene file (TOML): material, bed and cone of the run");
    auto* dumps = sub->add_option("--dump", a->foreign.dumps,
                                  "text dumps (dump custom); the earliest timestep is the bed")
                      ->expected(1, -1);
    auto* force = sub->add_option("--force", a->foreign.force_file,
                                  "cone force file (fix print / fix ave/time) of the grains' "
                                  "force on the cone");
    auto* columns = sub->add_option("--force-columns", a->force_columns,
                                    "quantity=column map, 1-based numbers or header names, e.g. "
                                    "step=1,fx=2,fy=3,fz=4");
    auto* dt = sub->add_option("--dt", a->dt, "time step of the run [s] (default: the scene's)")
                   ->check(CLI::PositiveNumber);
    auto* tip = sub->add_option("--tip-start-z", a->tip_start_z,
                                "tip height at the bed's timestep [m] (default: z_s + start_gap)");
    sub->callback([a, &action, scene, dumps, force, columns, dt, tip] {
        action = [a, scene, dumps, force, columns, dt, tip] {
            const bool foreign = *scene || *dumps || *force || *columns || *dt || *tip;
            if (a->dir.empty() == !foreign)
                throw InputError({"", 0, "deck"}, a->dir,
                                 "give either a deck directory or --scene, --dump and --force",
                                 "exactly one of the two forms");
            if (!foreign) return study::import_run(a->dir, a->out);
            const std::pair<const CLI::Option*, const char*> needed[] = {
                {scene, "--scene"}, {dumps, "--dump"}, {force, "--force"}};
            for (const auto& [opt, name] : needed)
                if (!*opt)
                    throw InputError({"", 0, name}, "", "missing for a run conepen did not write",
                                     "--scene SCENE --dump FILE... --force FILE");
            if (*columns)
                a->foreign.force_columns = parse_force_columns(a->force_columns, "--force-columns");
            if (*dt) a->foreign.dt = a->dt;
            if (*tip) a->foreign.tip_start_z = a->tip_start_z;
            return study::import_foreign_run(a->foreign, a->out);
        };
    });
}

void register_export_xdmf(CLI::App& cli, const GlobalOptions&, CommandAction& action) {
    struct Args {
        std::string run, out;
    };
    auto a = std::make_shared<Args>();
    auto* sub = cli.add_subcommand(
        "export-xdmf", "write an XDMF file of the frames, the cone and the box for ParaView");
    sub->add_option("run", a->run, "run file (HDF5)")->required();
    sub->add_option("-o,--output", a->out, "XDMF file to write (default: RUN.xdmf beside RUN.h5)");
    sub->callback([a, &action] {
        action = [a] {
            fmt::print("wrote {}\n", write_run_xdmf(a->run, a->out));
            return 0;
        };
    });
}

}  // namespace conepen::app
