#include "study/liggghts_sandpile_import.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include "core/error.hpp"
#include "core/scene.hpp"
#include "core/time_step.hpp"
#include "dem/sandpile.hpp"
#include "io/liggghts_dump.hpp"
#include "io/liggghts_text.hpp"
#include "io/run_file.hpp"
#include "study/liggghts_exchange.hpp"
#include "study/run_output.hpp"
#include "study/simulate_sandpile.hpp"

namespace conepen::study {

namespace fs = std::filesystem;

namespace {

// The deck's markers in screen.txt (liggghts_sandpile_script).
struct PileLog {
    std::optional<std::int64_t> pour_end_step, poured, settle_end_step, moving_particle_steps;
    std::optional<double> kinetic_energy_per_grain;
    std::optional<bool> settled;
    bool done = false;
};

std::string_view trim_comma(std::string_view w) {
    if (!w.empty() && w.back() == ',') w.remove_suffix(1);
    return w;
}

PileLog read_pile_log(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw InputError({path, 0, ""}, "", "no screen output: the deck was not run",
                         "screen.txt of ./run.sh");
    TextLines lines(in, path);
    PileLog log;
    std::string line;
    while (lines.next(line)) {
        if (line.rfind("conepen: ", 0) != 0) continue;
        const auto w = split_whitespace(line);
        if (w.size() >= 2 && w[1] == "failed:")
            throw lines.error(line, "the LIGGGHTS pour failed", "a finished pour");
        if (w.size() == 2 && w[1] == "done") log.done = true;
        // conepen: pour ended at step S, N grains
        if (w.size() == 8 && w[1] == "pour" && w[2] == "ended") {
            log.pour_end_step = parse_integer(trim_comma(w[5]), lines, "step");
            log.poured = parse_integer(w[6], lines, "grains poured");
        }
        // conepen: settling ended at step S, KE per grain X J, settled F
        if (w.size() == 13 && w[1] == "settling" && w[2] == "ended") {
            log.settle_end_step = parse_integer(trim_comma(w[5]), lines, "step");
            log.kinetic_energy_per_grain = parse_finite(w[9], lines, "KE per grain");
            const auto f = parse_integer(w[12], lines, "settled");
            if (f != 0 && f != 1) throw lines.error(std::string(w[12]), "not a flag", "0 or 1");
            log.settled = f == 1;
        }
        // conepen: moving particle-steps M (an equal-style sum: printed as a number)
        if (w.size() == 4 && w[1] == "moving" && w[2] == "particle-steps")
            log.moving_particle_steps = std::llround(parse_finite(w[3], lines, "particle-steps"));
    }
    if (!log.done || !log.pour_end_step || !log.poured || !log.settle_end_step)
        throw InputError({path, lines.line(), ""}, "",
                         "the LIGGGHTS run did not finish (no `conepen: pour ended`, `conepen: "
                         "settling ended` and `conepen: done` markers)",
                         "screen.txt of a finished ./run.sh");
    return log;
}

}  // namespace

SandpileImportReport import_liggghts_sandpile(const std::string& deck_dir, const DeckManifest& m,
                                              const std::string& out_path) {
    const fs::path dir(deck_dir);
    const Scene sc = load_scene((dir / "scene.toml").string());
    if (sc.kind != "sandpile")
        throw InputError({(dir / "scene.toml").string(), 0, "kind"}, sc.kind,
                         "the deck's scene is no sandpile", "sandpile");
    const std::string screen = (dir / "screen.txt").string();
    const PileLog log = read_pile_log(screen);
    if (*log.poured != m.grains)
        throw InputError({screen, 0, "poured"}, std::to_string(*log.poured),
                         "the pour ended before every grain was in (the inlet clogged for "
                         "longer than the deck's chunks allow?)",
                         std::to_string(m.grains));

    // conepen's base for this scene: the deck must have created and held exactly these grains.
    const SandpileDeckInputs own = sandpile_deck_inputs(sc);
    const auto base = static_cast<std::int64_t>(own.base_radius.size());
    if (base != m.base_grains)
        throw InputError({m.path, 0, "sandpile.base_grains"}, std::to_string(m.base_grains),
                         "the manifest's base is not conepen's base of the scene",
                         std::to_string(base));

    const fs::path pile_path = dir / m.bed_file;
    auto snaps = read_liggghts_dump(pile_path.string(), {.dt = m.dt});
    if (snaps.size() != 1)
        throw InputError({pile_path.string(), 0, ""}, fmt::format("{} timesteps", snaps.size()),
                         "the pile dump holds more than one timestep", "one timestep");
    const DumpSnapshot& d = snaps.front();
    const Frame& f = d.frame;
    const std::int64_t total = base + m.grains;
    if (static_cast<std::int64_t>(f.size()) != total)
        throw InputError({pile_path.string(), 4, "NUMBER OF ATOMS"}, std::to_string(f.size()),
                         "the pile dump does not hold the base and every poured grain (grains "
                         "lost from the domain?)",
                         std::to_string(total));
    if (f.step != *log.settle_end_step)
        throw InputError({pile_path.string(), 2, "TIMESTEP"}, std::to_string(f.step),
                         "the pile dump is not of the step the settling ended at",
                         std::to_string(*log.settle_end_step));
    // Tolerance: %g writes 6 significant digits, a rounding of at most 5e-6 relative.
    const auto tol = [](double v) { return 1e-5 * std::abs(v) + 1e-12; };
    Frame out;
    out.step = f.step;
    out.time = static_cast<double>(f.step) * m.dt;
    out.id.resize(f.size());
    out.radius.resize(f.size());
    out.position.resize(3 * f.size());
    out.velocity.assign(3 * f.size(), 0.0);
    out.angular_velocity.assign(3 * f.size(), 0.0);
    std::vector<bool> seen(f.size(), false);
    double max_shift = 0.0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        const std::int64_t id = f.id[i];
        const int at = d.line.empty() ? 0 : d.line[i];
        if (id < 1 || id > total || seen[static_cast<std::size_t>(id - 1)])
            throw InputError({pile_path.string(), at, "id"}, std::to_string(id),
                             "an id out of range or twice", fmt::format("1 .. {}, once", total));
        const auto k = static_cast<std::size_t>(id - 1);  // conepen's id
        seen[k] = true;
        out.id[k] = static_cast<std::int64_t>(k);
        out.radius[k] = f.radius[i];
        for (int a = 0; a < 3; ++a) {
            out.position[3 * k + a] = f.position[3 * i + a];
            if (!f.velocity.empty()) out.velocity[3 * k + a] = f.velocity[3 * i + a];
            if (!f.angular_velocity.empty())
                out.angular_velocity[3 * k + a] = f.angular_velocity[3 * i + a];
        }
        if (id > base) continue;
        const double r0 = own.base_radius[k];
        if (std::abs(f.radius[i] - r0) > tol(r0))
            throw InputError({pile_path.string(), at, "radius"}, fmt::format("{:g} m", f.radius[i]),
                             fmt::format("base grain {} is not conepen's", id),
                             fmt::format("{:g} m", r0));
        double shift2 = 0.0;
        constexpr const char* kAxis[] = {"x", "y", "z"};
        for (int a = 0; a < 3; ++a) {
            const double x0 = own.base_position[3 * k + a], x = f.position[3 * i + a];
            if (std::abs(x - x0) > tol(x0))
                throw InputError({pile_path.string(), at, kAxis[a]}, fmt::format("{:.9g} m", x),
                                 fmt::format("base grain {} moved or is not conepen's", id),
                                 fmt::format("{:.9g} m within {:.2g} m", x0, tol(x0)));
            shift2 += (x - x0) * (x - x0);
        }
        max_shift = std::max(max_shift, std::sqrt(shift2));
    }

    dem::SandpileReport rep;
    rep.base_grains = base;
    rep.poured = m.grains;
    rep.steps = *log.settle_end_step;
    rep.moving_particle_steps = log.moving_particle_steps.value_or(0);
    rep.dt = m.dt;
    rep.pour_time = static_cast<double>(*log.pour_end_step) * m.dt;
    rep.settle_time = static_cast<double>(*log.settle_end_step - *log.pour_end_step) * m.dt;
    rep.kinetic_energy_per_grain = log.kinetic_energy_per_grain.value_or(std::nan(""));
    rep.settled = log.settled.value_or(false);
    rep.base_z = own.protocol.base_z;
    rep.centre_x = own.protocol.centre_x;
    rep.centre_y = own.protocol.centre_y;
    dem::PileGrains pile;
    for (std::size_t k = static_cast<std::size_t>(base); k < out.size(); ++k) {
        const double* x = &out.position[3 * k];
        pile.positions.insert(pile.positions.end(), {x[0], x[1], x[2]});
        pile.radii.push_back(out.radius[k]);
        // Minimum image about the axis, as conepen's report measures the toe.
        auto wrap = [&](double v) { return v - own.box_width * std::round(v / own.box_width); };
        rep.max_toe_radius = std::max(
            rep.max_toe_radius, std::hypot(wrap(x[0] - rep.centre_x), wrap(x[1] - rep.centre_y)));
    }
    const SandpileRecord rec = fit_sandpile_grains(pile, rep, own.box_width, own.box_width, sc);

    const LiggghtsScreenLog slog = read_liggghts_screen_log(screen);
    Provenance prov = provenance_now(m.ranks, slog.wall_s.value_or(slog.loop_s));
    prov.compiler =
        (slog.version.empty() ? std::string("LIGGGHTS (version not recorded)") : slog.version) +
        "; imported by conepen built with " + prov.compiler;
    prov.host = "LIGGGHTS run of sandpile deck '" + m.scene + "', " + std::to_string(m.ranks) +
                " MPI rank(s); imported on " + prov.host;

    const fs::path o(out_path);
    if (o.has_parent_path()) fs::create_directories(o.parent_path());
    const double t_r = scene_rayleigh_time(sc);
    RunWriter w(out_path);  // in memory until finish()
    w.write_scene(sc.resolved_toml, sc.resolved_toml, sandpile_scene_scalars(sc, m.dt, t_r));
    w.write_group_scalars("bed", pile_scalars(rep, sc.mean_diameter()));
    w.write_frame(out);
    w.write_provenance(prov);
    write_sandpile_record(w.file(), rec);
    w.finish();

    SandpileImportReport r;
    r.base_grains = base;
    r.poured = m.grains;
    r.phi = rec.phi;
    r.se = rec.se();
    r.fit_status = rec.fit_status;
    r.settled = rep.settled;
    r.max_base_shift = max_shift;
    return r;
}

}  // namespace conepen::study
