// LIGGGHTS and ParaView interop:
//   export-liggghts SCENE.toml -o DIR [--ranks N]   a runnable LIGGGHTS 3.8 deck + run.sh
//   export-liggghts --paper -o DIR [--throughput P] the paper's 5 cones x 4 materials at full
//                                                   size, one deck each, and DIR/COST.md
//   import-liggghts DIR -o RUN.h5                    a finished deck run as a conepen run file
//   export-xdmf RUN.h5                               RUN.xdmf next to it, for ParaView
//
// Cost model of --paper: particle-steps = N (1 + settling + penetration steps) per run, with the
// settling between its least (one criterion check in each settling stage) and its most (both
// stages to max_time); core-hours = particle-steps / (P 3600 eta), P the one-core throughput
// [particle-steps/s] and eta the MPI parallel efficiency (1: ideal strong scaling).
#include "study/liggghts_exchange.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>

#include "core/atomic_file.hpp"
#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/file_lock.hpp"
#include "core/scene.hpp"
#include "core/time_step.hpp"
#include "core/units.hpp"
#include "dem/sandpile.hpp"
#include "dem/scene_setup.hpp"
#include "io/bed_file.hpp"
#include "io/liggghts_deck.hpp"
#include "io/liggghts_import.hpp"
#include "io/liggghts_sandpile_deck.hpp"
#include "io/run_file.hpp"
#include "io/xdmf.hpp"
#include "study/given_bed.hpp"
#include "study/liggghts_sandpile_import.hpp"
#include "study/run_output.hpp"

namespace conepen::study {

namespace fs = std::filesystem;

namespace {

constexpr const char* kPaperCones[] = {"cone15", "cone30", "cone45", "cone60", "cone75"};
constexpr const char* kPaperMaterials[] = {"A", "B", "C", "D"};

// The paper's set-up (Section 2.2, Table 1): 300 x 300 mm periodic, 180 mm deep bed of the
// 1.7/2.0/2.3 mm 1:2:1 mix at psi = 0.60, dt = 4 us, cone at 50 mm/s until the base is buried.
// Frames: the bed and four depths, a quarter of the base depth apart.
Scene paper_scene(const std::string& cone, const std::string& material) {
    const std::string text = fmt::format(
        "name = \"paper_{0}_{1}\"\n"
        "description = \"Iikawa & Katsuragi full size: {0}, Type {1}\"\n"
        "kind = \"penetration\"\n"
        "[material]\nfrom = \"../materials/{1}.toml\"\n"
        "[bed]\nwidth = \"300 mm\"\ndepth = \"300 mm\"\nheight = \"180 mm\"\n"
        "packing_fraction = 0.60\n"
        "[intruder]\nfrom = \"../cones/{0}.toml\"\nspeed = \"50 mm/s\"\nstart_gap = \"1 mm\"\n"
        "[numerics]\ndt = \"4 us\"\nforce_every = 250\n"
        "[outputs]\nframes_per_run = 4\n",
        cone, material);
    return load_scene_string(text, data_path("scenes/paper_full_size.toml"));
}

struct RunCost {
    std::string name;
    std::int64_t grains = 0, penetration_steps = 0, settle_min = 0, settle_max = 0;
    double particle_steps_min() const {
        return static_cast<double>(grains) * (1 + settle_min + penetration_steps);
    }
    double particle_steps_max() const {
        return static_cast<double>(grains) * (1 + settle_max + penetration_steps);
    }
};

RunCost cost_of(const std::string& name, const DeckPlan& p) {
    RunCost c;
    c.name = name;
    c.grains = p.grains;
    c.penetration_steps = p.penetration_steps;
    c.settle_min = p.fall_steps + p.check_steps + p.relax_steps + p.check_steps;
    c.settle_max = p.fall_steps + 2 * p.max_settle_checks * p.check_steps + p.relax_steps;
    return c;
}

std::string cost_report(const std::vector<RunCost>& runs, double dt, double throughput,
                        double efficiency, int ranks) {
    const double per_h = throughput * 3600.0 * efficiency;  // particle-steps per core-hour
    std::string s = fmt::format(
        "# Cost of the paper's full-size runs in LIGGGHTS 3.8\n\n"
        "Five cones x four materials (Iikawa & Katsuragi, Section 2.2 and Table 1): a 300 x 300 "
        "mm periodic bed, 180 mm deep, of 1.7/2.0/2.3 mm grains (1:2:1 by number) at psi = "
        "0.60, dt = {:g} s, the cone at 50 mm/s from 1 mm above the surface until its base is "
        "buried.\n\n"
        "- particle-steps per run = grains x (1 + settling steps + penetration steps); settling "
        "runs until the kinetic energy per grain drops below the scene's threshold, so it is "
        "given between its least (one criterion check per settling stage) and its most (both "
        "stages to max_time).\n"
        "- core-hours = particle-steps / (P x 3600 x eta), with P = {:.3g} particle-steps/s on "
        "one core{} and eta = {:g} the MPI parallel efficiency.\n"
        "- MPI scaling assumption: eta = {:g} means the one-core throughput holds on every "
        "rank{}. The only scaling figures measured here are of 2 ranks on 4 655 grains, 1.33x and "
        "1.95x one rank in two alternated pairs of runs on a shared 2-core machine "
        "(tests/liggghts/bench_liggghts.sh BUILD WORK 2; eta = 0.67-0.98); with another "
        "efficiency divide the core-hours by it. Wall-clock hours "
        "= core-hours / ranks; run.sh is written for {} rank(s) (./run.sh N overrides).\n"
        "- Disk: each frame dump is a text file of about 130 bytes per grain (about 0.3 GB at "
        "this size); each run writes the bed and 4 frames.\n\n"
        "| run | grains | penetration steps | settling steps | particle-steps | core-hours |\n"
        "|---|---:|---:|---:|---:|---:|\n",
        dt, throughput,
        throughput == kLiggghtsThroughput
            ? " (LIGGGHTS 3.8.0 on one core, hertz + tangential history + epsd3, the lower of "
              "the medians of two runs of five, 3.90e6 and 4.01e6, at 4 655 grains on one core "
              "of a 2-core x86-64 machine; "
              "data/reference/make_bench.py, data/reference/bench.json)"
            : " (given with --throughput)",
        efficiency, efficiency, efficiency == 1.0 ? " (ideal strong scaling)" : "", ranks);
    double total_min = 0, total_max = 0;
    for (const auto& r : runs) {
        s += fmt::format("| {} | {} | {} | {}-{} | {:.3g}-{:.3g} | {:.0f}-{:.0f} |\n", r.name,
                         r.grains, r.penetration_steps, r.settle_min, r.settle_max,
                         r.particle_steps_min(), r.particle_steps_max(),
                         r.particle_steps_min() / per_h, r.particle_steps_max() / per_h);
        total_min += r.particle_steps_min();
        total_max += r.particle_steps_max();
    }
    s += fmt::format("| **all {}** | | | | {:.3g}-{:.3g} | {:.0f}-{:.0f} |\n", runs.size(),
                     total_min, total_max, total_min / per_h, total_max / per_h);
    return s;
}

}  // namespace

int export_paper(const std::string& dir, const DeckOptions& o, double throughput,
                 double efficiency) {
    std::vector<std::pair<std::string, Scene>> scenes;
    for (const char* cone : kPaperCones)
        for (const char* mat : kPaperMaterials)
            scenes.emplace_back(fmt::format("{}_{}", cone, mat), paper_scene(cone, mat));
    // Refuse before writing anything, so that a refusal leaves no half-exported set.
    if (!o.overwrite)
        for (const auto& [name, sc] : scenes)
            if (fs::exists(fs::path(dir) / name))
                throw InputError({dir, 0, ""}, (fs::path(dir) / name).string(),
                                 "a deck directory exists already",
                                 "a new directory, or --overwrite");
    fs::create_directories(dir);
    std::vector<RunCost> costs;
    double dt = 0;
    for (const auto& [name, sc] : scenes) {
        const DeckPlan p = write_liggghts_deck(sc, (fs::path(dir) / name).string(), o);
        costs.push_back(cost_of(name, p));
        dt = p.dt;
    }
    const std::string report = cost_report(costs, dt, throughput, efficiency, o.ranks);
    write_file_atomically((fs::path(dir) / "COST.md").string(), report);
    fmt::print("{}\nwrote {} decks and COST.md to {}\n", report, costs.size(), dir);
    return 0;
}

namespace {

// A scene's given bed (bed.grains) as the deck creates it: checked and placed as simulate places
// it, so that the deck gets the same grains and the surface z_s conepen measures on them.
DeckBed deck_bed_of(const Scene& sc) {
    dem::System s = dem::system_for_scene(sc, 1);
    const dem::BedReport rep = place_bed_file(s, read_bed_file(sc.bed.grains), sc);
    const dem::Particles& p = s.particles;
    DeckBed bed;
    bed.surface_z = rep.surface_z;
    const std::size_t n = p.size();
    bed.radius.resize(n);
    bed.position.resize(3 * n);
    bed.velocity.resize(3 * n);
    bed.angular_velocity.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(p.id[i]);
        bed.radius[k] = p.radius[i];
        const dem::Vec3 *x = &p.position[i], *v = &p.velocity[i], *w = &p.omega[i];
        for (const auto& [out, in] :
             {std::pair{&bed.position, x}, {&bed.velocity, v}, {&bed.angular_velocity, w}}) {
            (*out)[3 * k] = in->x;
            (*out)[3 * k + 1] = in->y;
            (*out)[3 * k + 2] = in->z;
        }
    }
    return bed;
}

}  // namespace

SandpileDeckInputs sandpile_deck_inputs(const Scene& sc) {
    const dem::SandpileSpec spec = dem::sandpile_spec_for_scene(sc, 1);
    const dem::System s = dem::sandpile_system(spec);  // the base, ids 0 .. B - 1
    SandpileDeckInputs in;
    in.protocol = dem::sandpile_protocol(spec, s);
    in.grains = spec.grains;
    in.box_width = spec.box_width;
    in.box_height = s.box.z_max;
    in.skin = spec.skin * spec.mean_diameter();
    in.kinetic_energy_per_grain = spec.kinetic_energy_per_grain;
    in.max_settle_time = spec.max_settle_time;
    const dem::Particles& p = s.particles;
    in.base_radius.resize(p.size());
    in.base_position.resize(3 * p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        const auto k = static_cast<std::size_t>(p.id[i]);
        in.base_radius[k] = p.radius[i];
        in.base_position[3 * k] = p.position[i].x;
        in.base_position[3 * k + 1] = p.position[i].y;
        in.base_position[3 * k + 2] = p.position[i].z;
    }
    return in;
}

int export_one(const std::string& scene_path, const std::string& dir, const DeckOptions& o) {
    const Scene sc = load_scene(scene_path);
    if (sc.kind == "sandpile") {
        const SandpileDeckInputs in = sandpile_deck_inputs(sc);
        const SandpileDeckPlan p = write_liggghts_sandpile_deck(sc, dir, o, in);
        fmt::print(
            "deck {}: a pile of {} grains poured onto {} base grains in chunks of {} steps "
            "(dt = {:.4g} s, at most {} chunks); run it with {}/run.sh [RANKS] (written for "
            "{})\n",
            dir, in.grains, in.base_radius.size(), in.protocol.insert_every, in.protocol.dt,
            p.max_pour_chunks, dir, o.ranks);
        return 0;
    }
    std::optional<DeckBed> bed;
    if (!sc.bed.grains.empty()) bed = deck_bed_of(sc);
    const DeckPlan p = write_liggghts_deck(sc, dir, o, bed ? &*bed : nullptr);
    fmt::print(
        "deck {}: {} grains, dt = {:.4g} s, {} penetration steps, {} frames; run it with "
        "{}/run.sh [RANKS] (written for {})\n",
        dir, p.grains, p.dt, p.penetration_steps, p.frames.size(), dir, o.ranks);
    return 0;
}

int import_run(const std::string& dir, const std::string& out) {
    check_run_output_path(out);
    const FileLock lock(run_lock_path(out), "run file " + out, /*quiet=*/false);
    LiggghtsImportInputs in;
    const DeckManifest m = read_deck_manifest(dir);
    if (m.kind == "sandpile") {
        const SandpileImportReport r = import_liggghts_sandpile(dir, m, out);
        fmt::print(
            "imported {}: {} grains poured onto {} base grains ({}settled; the base within "
            "{:.2g} m of conepen's), phi = {}\n",
            out, r.poured, r.base_grains, r.settled ? "" : "NOT ", r.max_base_shift,
            r.fit_status == "ok"
                ? fmt::format("{:.2f} +- {:.2f} deg", rad_to_deg(r.phi), rad_to_deg(r.se))
                : "not fitted: " + r.fit_status);
        return 0;
    }
    in.scene = load_scene((fs::path(dir) / "scene.toml").string());
    const double t_r = scene_rayleigh_time(in.scene);
    in.scene_scalars = scene_scalars(in.scene, m.dt, t_r);
    const LiggghtsScreenLog log = read_liggghts_screen_log((fs::path(dir) / "screen.txt").string());
    // Wall time: LIGGGHTS's total where it printed one, else the sum of its run loops.
    in.provenance = provenance_now(m.ranks, log.wall_s.value_or(log.loop_s));
    // The run was made by LIGGGHTS: say so where `conepen info` shows the engine and machine.
    in.provenance.compiler =
        (log.version.empty() ? std::string("LIGGGHTS (version not recorded)") : log.version) +
        "; imported by conepen built with " + in.provenance.compiler;
    in.provenance.host = "LIGGGHTS run of deck '" + m.scene + "', " + std::to_string(m.ranks) +
                         " MPI rank(s); imported on " + in.provenance.host;
    const LiggghtsImportReport r = import_liggghts_run(dir, in, out);
    fmt::print(
        "imported {}: {} grains, {} force samples, {} frames, z_s = {:.3f} mm (the "
        "deck's 2 <z> = {:.3f} mm), psi_bulk = {:.4f}\n",
        out, r.grains, r.samples, r.frames, 1e3 * r.surface_z, 1e3 * r.surface_z_deck, r.psi_bulk);
    return 0;
}

int import_foreign_run(const ForeignImport& in, const std::string& out) {
    check_run_output_path(out);
    const FileLock lock(run_lock_path(out), "run file " + out, /*quiet=*/false);
    const ForeignImportReport r = import_foreign_liggghts_run(in, out);
    const auto missing = [](bool v, bool w) {
        if (v && w) return std::string();
        return fmt::format(" (the dumps have no {}: not stored)",
                           !v && !w ? "velocities and angular velocities"
                           : !v     ? "velocities"
                                    : "angular velocities");
    };
    fmt::print(
        "imported {}: {} grains, bed at timestep {}, {} force samples, {} frames{}, dt = {:.4g} "
        "s, z_s = {:.3f} mm, tip from {:.3f} mm, psi_bulk = {:.4f}\n",
        out, r.grains, r.bed_step, r.samples, r.frames, missing(r.velocity, r.angular_velocity),
        r.dt, 1e3 * r.surface_z, 1e3 * r.tip_start_z, r.psi_bulk);
    return 0;
}

}  // namespace conepen::study
