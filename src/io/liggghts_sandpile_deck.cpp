#include "io/liggghts_sandpile_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/units.hpp"
#include "io/liggghts_contact.hpp"
#include "io/liggghts_deck_parts.hpp"

namespace conepen {

namespace fs = std::filesystem;
using namespace deck_parts;

namespace {

[[noreturn]] void bad(const std::string& key, double value, const std::string& problem,
                      const std::string& allowed) {
    throw InputError({"", 0, "sandpile deck: " + key}, fmt::format("{:g}", value), problem,
                     allowed);
}

void check_inputs(const SandpileDeckInputs& in) {
    const dem::SandpileProtocol& p = in.protocol;
    if (in.grains < 1) bad("grains", static_cast<double>(in.grains), "no grain to pour", ">= 1");
    if (!(p.dt > 0)) bad("dt", p.dt, "must be positive", "> 0 s");
    if (!(in.box_width > 0)) bad("box_width", in.box_width, "must be positive", "> 0 m");
    if (!(in.box_height > p.z_limit))
        bad("box_height", in.box_height, "below the inlet limit",
            fmt::format("> {:g} m", p.z_limit));
    if (!(p.pour_rate > 0)) bad("pour_rate", p.pour_rate, "must be positive", "> 0 /s");
    if (p.insert_every < 1 || p.check_every < 1)
        bad("insert_every", static_cast<double>(std::min(p.insert_every, p.check_every)),
            "chunks of no steps", ">= 1");
    if (in.base_position.size() != 3 * in.base_radius.size() || in.base_radius.empty())
        bad("base", static_cast<double>(in.base_radius.size()),
            "no base grains, or positions and radii of different counts", ">= 1 grain, N x 3");
    if (!(in.max_settle_time > 0))
        bad("max_settle_time", in.max_settle_time, "must be positive", "> 0 s");
    if (!(in.kinetic_energy_per_grain > 0))
        bad("kinetic_energy_per_grain", in.kinetic_energy_per_grain, "must be positive", "> 0 J");
}

// `count` primes from `from` on (a segmented sieve: the insertion seeds of a long pour).
std::vector<std::uint64_t> primes_from(std::uint64_t from, std::size_t count) {
    std::vector<std::uint64_t> out;
    std::uint64_t lo = std::max<std::uint64_t>(from, 2);
    while (out.size() < count) {
        const std::uint64_t span = 1 << 20, hi = lo + span;
        std::vector<char> composite(span, 0);
        for (std::uint64_t d = 2; d * d < hi; ++d)
            for (std::uint64_t k = std::max(d * d, (lo + d - 1) / d * d); k < hi; k += d)
                composite[k - lo] = 1;
        for (std::uint64_t k = lo; k < hi && out.size() < count; ++k)
            if (!composite[k - lo]) out.push_back(k);
        lo = hi;
    }
    return out;
}

std::string x17(double v) { return fmt::format("{:.17g}", v); }

// base.in: the base grains, one `create_atoms single` and one `set atom` each.
std::string base_atoms(const SandpileDeckInputs& in, double density) {
    std::string s = fmt::format(
        "# conepen's rough base: {} grains (ids 1..{} = conepen's 0..{}), density x {:g}.\n",
        in.base_radius.size(), in.base_radius.size(), in.base_radius.size() - 1,
        kBaseDensityFactor);
    for (std::size_t i = 0; i < in.base_radius.size(); ++i) {
        const double* r = &in.base_position[3 * i];
        s += fmt::format("create_atoms 1 single {} {} {} units box\n", x17(r[0]), x17(r[1]),
                         x17(r[2]));
        s += fmt::format("set atom {} diameter {} density {}\n", i + 1, x17(2 * in.base_radius[i]),
                         x17(density * kBaseDensityFactor));
    }
    return s;
}

std::string header(const Scene& scene, const SandpileDeckInputs& in, const SandpileDeckPlan& pl,
                   const LiggghtsMaterial& fin) {
    const dem::SandpileProtocol& p = in.protocol;
    const auto& m = scene.material;
    std::string s = fmt::format(
        "# LIGGGHTS 3.8 deck exported by conepen from scene '{}' (sandpile): the pile poured\n"
        "# with conepen's protocol (dem/sandpile.hpp). Units SI. Atom type 1: grains, base and\n"
        "# floor; type 2 is unused (the cone's type in conepen's other decks).\n#\n",
        scene.name);
    s += contact_mapping_comment(scene, fin);
    s += "#   No preparation stage: the pile is poured with the scene's own values.\n#\n";
    s += fmt::format("# Pour: {} grains; diameters by number:", in.grains);
    const auto d = scene.scaled_diameters();
    for (std::size_t i = 0; i < d.size(); ++i)
        s += fmt::format(" {} m ({:.4g})", g(d[i]), m.number_ratio[i]);
    s += fmt::format(
        "; rho = {} kg/m^3.\n"
        "#   Box {} x {} x {} m, periodic in x and y, a floor at z = 0; dt = {} s.\n"
        "#   Base: {} grains of the mix on conepen's square lattice (its seed), centres at "
        "d_max/2,\n"
        "#     base_z = {} m (their mean top). Held by fix freeze (never moved; no base-base\n"
        "#     pairs: neigh_modify exclude). Damping of a contact with a base grain: LIGGGHTS's\n"
        "#     pair style takes m_eff = the moving grain's mass for a frozen partner, as conepen\n"
        "#     does for its frozen grains (damped as against a wall). epsd3's rolling dashpot\n"
        "#     takes the pair's 1.4 (m_i r_i^2)(m_j r_j^2)/(m_i r_i^2 + m_j r_j^2) with the real\n"
        "#     masses, where conepen takes the wall's 1.4 m_i r_i^2: for equal grains that is\n"
        "#     half, a rolling dashpot 1/sqrt(2) of conepen's. The base grains' density is\n"
        "#     therefore {:g} x rho: frozen, their mass enters nothing else, and the dashpot\n"
        "#     comes within a relative 1e-6 of conepen's.\n"
        "#   Inlet: a cylinder of radius {} m and height {} m on the axis ({}, {}), grains\n"
        "#     without overlap (overlapcheck, all_in, 20 attempts each as in conepen), moving\n"
        "#     down at {} m/s; {} grains/s: at each chunk start floor(rate t) + 1 - poured are\n"
        "#     due. Its bottom follows the pile: z0 = max(z0, top + {} m), top = the highest\n"
        "#     grain top within {} m of the axis, below z0, slower than {} m/s (or base_z).\n"
        "#   Chunks: LIGGGHTS cannot move an insertion region during a run, so the pour runs in\n"
        "#     chunks of {} steps ({} s), conepen's own insertion interval: each chunk measures\n"
        "#     the top, lifts z0, re-creates the region and fix insert/rate/region (a new seed\n"
        "#     from {}) and inserts the due grains at its first step (conepen: before its first\n"
        "#     step, one dt earlier). The inlet is lifted at the same instants as conepen's, so\n"
        "#     the drop height follows the same staircase: between two lifts it shrinks by the\n"
        "#     rise of the pile top in one chunk in both engines alike; the only difference is\n"
        "#     the dt by which insertion lags. At most {} chunks ({:.4g} x the nominal pour).\n"
        "#   Settling: chunks of {} steps until the mean kinetic energy (translational +\n"
        "#     rotational) per poured grain < {} J, not before {} s, at most {} s ({} checks).\n"
        "#   Output: {} (dump custom of all grains, sorted by id) and the markers\n"
        "#     `conepen: pour ended ...`, `conepen: settling ended ...`, `conepen: done`.\n\n",
        g(m.density), g(in.box_width), g(in.box_width), g(in.box_height), g(p.dt),
        in.base_radius.size(), g(p.base_z), kBaseDensityFactor, g(p.inlet_radius),
        g(p.inlet_height), g(p.centre_x), g(p.centre_y), g(p.entry_speed), g(p.pour_rate),
        g(p.drop_height), g(p.top_reach), g(p.slow), p.insert_every, g(p.insert_every * p.dt),
        pl.seeds_file, pl.max_pour_chunks,
        static_cast<double>(pl.max_pour_chunks) * p.insert_every * p.dt /
            (static_cast<double>(in.grains) / p.pour_rate),
        p.check_every, g(in.kinetic_energy_per_grain), g(p.min_settle_time), g(in.max_settle_time),
        pl.max_settle_checks, pl.pile_file);
    return s;
}

}  // namespace

SandpileDeckPlan plan_liggghts_sandpile_deck(const SandpileDeckInputs& in) {
    check_inputs(in);
    const dem::SandpileProtocol& p = in.protocol;
    SandpileDeckPlan pl;
    const double chunk = static_cast<double>(p.insert_every) * p.dt;
    const double nominal = static_cast<double>(in.grains) / p.pour_rate;  // [s]
    pl.max_pour_chunks = 4 * static_cast<std::int64_t>(std::ceil(nominal / chunk)) + 1000;
    // conepen: a check runs while (checks so far) x chunk < max_settle_time.
    const double check = static_cast<double>(p.check_every) * p.dt;
    while (static_cast<double>(pl.max_settle_checks) * check < in.max_settle_time)
        ++pl.max_settle_checks;
    return pl;
}

std::string liggghts_sandpile_script(const Scene& scene, const DeckOptions& o,
                                     const SandpileDeckInputs& in, const SandpileDeckPlan& pl) {
    const dem::SandpileProtocol& p = in.protocol;
    const auto& m = scene.material;
    const auto fin = map_liggghts_material(m, m.friction_grain_grain, m.rolling_chi);
    std::uint64_t seed = 10007 + 1000 * (scene.numerics.seed % 100000);
    const auto prime = [&seed] { return seed = next_prime(seed + 1); };
    const std::int64_t base = static_cast<std::int64_t>(in.base_radius.size());
    const std::int64_t k = p.insert_every;

    std::string s = header(scene, in, pl, fin);
    s += "atom_style granular\natom_modify map array\nboundary p p f\n";
    s += "newton off\ncommunicate single vel yes\nunits si\nprocessors * * 1\n\n";
    s += fmt::format("region domain block 0 {0} 0 {0} 0 {1} units box\ncreate_box 2 domain\n",
                     g(in.box_width), g(in.box_height));
    s += fmt::format("neighbor {} bin\nneigh_modify delay 0\n\n", g(in.skin));
    s += material_fixes(fin, false, rolls(scene));
    s += fmt::format("\npair_style gran {}{}\npair_coeff * *\n", model(scene),
                     rolls(scene) ? " torsionTorque on" : "");
    s += fmt::format("timestep {}\n\n", x17(p.dt));
    s += fmt::format("fix floor all wall/gran {} primitive type 1 zplane 0.0\n\n", model(scene));
    s += "include base.in\n";
    s += fmt::format("group base id <= {}\ngroup poured subtract all base\n", base);
    s += "neigh_modify exclude group base base\n";

    const auto d = scene.scaled_diameters();
    s += "\n# Size mix by number.\n";
    std::string dist;
    for (std::size_t i = 0; i < d.size(); ++i) {
        s += fmt::format(
            "fix grain{} all particletemplate/sphere {} atom_type 1 density constant {} radius "
            "constant {}\n",
            i + 1, prime(), g(m.density), g(0.5 * d[i]));
        dist += fmt::format(" grain{} {:.12g}", i + 1, m.number_ratio[i]);
    }
    s += fmt::format("fix sizes all particledistribution/discrete/numberbased {} {}{}\n\n", prime(),
                     d.size(), dist);
    s += fmt::format(
        "fix integrate all nve/sphere\nfix gravity all gravity {} vector 0.0 0.0 -1.0\n"
        "# After every fix that adds a force (they act in the order defined): zeroes the base's.\n"
        "fix hold base freeze\n\n",
        g(kGravity));

    const double cx = p.centre_x, cy = p.centre_y, bz = p.base_z;
    s += "# The pile top near the axis, as conepen's Inlet::pile_top measures it.\n";
    s += "compute rad all property/atom radius\n";
    s += fmt::format("variable z0 equal {}\n", x17(bz + p.drop_height));
    s += fmt::format(
        "variable top_of atom {0}+(((x-{1})^2+(y-{2})^2)<{3})*(z<v_z0)*((vx^2+vy^2+vz^2)<{4})*"
        "(z+c_rad-{0})\n",
        x17(bz), x17(cx), x17(cy), x17(p.top_reach * p.top_reach), x17(p.slow * p.slow));
    s += "compute top all reduce max v_top_of\n";
    // 3.8's formulas have no binary min/max (its min()/max() reduce vectors): max(a, b) is
    // written a + (b > a)(b - a).
    s += fmt::format("variable top_dh equal c_top+{}\n", x17(p.drop_height));
    s += "variable z0_next equal v_z0+(v_top_dh>v_z0)*(v_top_dh-v_z0)\n";
    s += fmt::format("variable z0_top equal v_z0+{}\n", x17(p.inlet_height));
    s += "variable poured equal count(poured)\n";
    s += fmt::format("variable due_rate equal floor({}*step*{})+1\n", x17(p.pour_rate), x17(p.dt));
    s +=
        fmt::format("variable due equal v_due_rate+(v_due_rate>{0})*({0}-v_due_rate)\n", in.grains);
    s += "variable n_due equal v_due-v_poured\n";
    s += "compute ke_p poured ke\ncompute rke_p poured erotate/sphere\n";
    s += "variable ke_grain equal (c_ke_p+c_rke_p)/(v_poured+(v_poured<1))\n";
    s += "variable step_now equal step\nvariable mps equal 0\n";
    // Thermo at the end of every run makes c_top and the energies current for the loop.
    s += "thermo_style custom step atoms v_poured c_top v_ke_grain\n"
         "thermo_modify norm no lost error\n";
    s += fmt::format("thermo {}\n\n", std::max<std::int64_t>(k, std::llround(0.05 / p.dt)));

    s += fmt::format("# Pour in chunks of {} steps (see the top).\nreset_timestep 0\nrun 0\n", k);
    s += fmt::format("variable seed file {}\nvariable chunk loop {}\n", pl.seeds_file,
                     pl.max_pour_chunks);
    s += fmt::format(
        "label pour_loop\n"
        "if \"${{poured}} >= {0}\" then \"jump SELF pour_done\"\n"
        "if \"${{n_due}} <= 0\" then \"jump SELF pour_run\"\n"
        "variable z0 equal ${{z0_next}}\n"
        "if \"${{z0_top}} > {1}\" then &\n"
        "  \"print 'conepen: failed: the pile reached z = ${{z0}} m, near the box top'\" quit\n"
        "variable n_in equal ${{n_due}}\n"
        "variable rate_in equal (v_n_in+0.5)/{2}\n"
        "region inlet cylinder z {3} {4} {5} ${{z0}} ${{z0_top}} units box\n"
        "fix ins poured insert/rate/region seed ${{seed}} distributiontemplate sizes nparticles "
        "${{n_in}} particlerate ${{rate_in}} insert_every {6} maxattempt 20 overlapcheck yes "
        "all_in yes vel constant 0.0 0.0 {7} verbose no region inlet\n"
        "next seed\n"
        "run {6} post no\n"
        "unfix ins\n"
        "region inlet delete\n"
        "jump SELF pour_count\n"
        "label pour_run\n"
        "run {6} post no\n"
        "label pour_count\n"
        "variable mps equal ${{mps}}+{6}*${{poured}}\n"
        "next chunk\n"
        "jump SELF pour_loop\n"
        "label pour_done\n"
        "variable pour_end equal ${{step_now}}\n"
        "print \"conepen: pour ended at step ${{step_now}}, ${{poured}} grains\"\n\n",
        in.grains, x17(p.z_limit), x17(static_cast<double>(k) * p.dt), x17(cx), x17(cy),
        x17(p.inlet_radius), k, x17(-p.entry_speed));

    const std::int64_t c = p.check_every;
    s += fmt::format(
        "# Settle in chunks of {0} steps.\n"
        "variable settle_ok equal ((step-v_pour_end)*{2}>={3})*(v_ke_grain<{4})\n"
        "variable settled equal 0\n"
        "variable settle loop {1}\n"
        "label settle_loop\n"
        "run {0} post no\n"
        "variable mps equal ${{mps}}+{0}*${{poured}}\n"
        "if \"${{settle_ok}} > 0\" then &\n"
        "  \"variable settled equal 1\" \"jump SELF settle_done\"\n"
        "next settle\n"
        "jump SELF settle_loop\n"
        "label settle_done\n"
        "print \"conepen: settling ended at step ${{step_now}}, KE per grain ${{ke_grain}} J, "
        "settled ${{settled}}\"\n"
        "print \"conepen: moving particle-steps ${{mps}}\"\n",
        c, pl.max_settle_checks, x17(p.dt), x17(p.min_settle_time),
        x17(in.kinetic_energy_per_grain));
    s += fmt::format("write_dump all custom {} {} modify sort id\n", pl.pile_file, kDumpColumns);
    (void)o;
    return s + "print \"conepen: done\"\n";
}

namespace {

std::string manifest(const Scene& scene, const DeckOptions& o, const SandpileDeckInputs& in,
                     const SandpileDeckPlan& pl) {
    const dem::SandpileProtocol& p = in.protocol;
    nlohmann::json j;
    j["format"] = "conepen-liggghts-deck";
    j["format_version"] = 1;
    j["scene"] = scene.name;
    j["kind"] = scene.kind;
    j["grains"] = in.grains;
    j["dt"] = {{"value", p.dt}, {"units", "s"}};
    j["box_height"] = {{"value", in.box_height}, {"units", "m"}};
    j["bed_file"] = pl.pile_file;
    j["given_bed"] = false;
    j["ranks"] = o.ranks;
    j["frames"] = nlohmann::json::array();  // the pile's step is known only after the run
    j["sandpile"] = {{"base_grains", in.base_radius.size()},
                     {"base_z", {{"value", p.base_z}, {"units", "m"}}},
                     {"axis_x", {{"value", p.centre_x}, {"units", "m"}}},
                     {"axis_y", {{"value", p.centre_y}, {"units", "m"}}},
                     {"box_width", {{"value", in.box_width}, {"units", "m"}}},
                     {"base_density_factor", kBaseDensityFactor},
                     {"insert_every", p.insert_every},
                     {"max_pour_chunks", pl.max_pour_chunks}};
    return j.dump(2) + "\n";
}

}  // namespace

SandpileDeckPlan write_liggghts_sandpile_deck(const Scene& scene, const std::string& dir,
                                              const DeckOptions& o, const SandpileDeckInputs& in) {
    check_options(o);
    const SandpileDeckPlan pl = plan_liggghts_sandpile_deck(in);
    const std::string script = liggghts_sandpile_script(scene, o, in, pl);
    const std::string base = base_atoms(in, scene.material.density);
    // Insertion seeds above every template seed of the script (they must all differ).
    const std::uint64_t first = 10007 + 1000 * (scene.numerics.seed % 100000) + 1000;
    std::string seeds;
    for (const std::uint64_t q :
         primes_from(first, static_cast<std::size_t>(pl.max_pour_chunks) + 1))
        seeds += fmt::format("{}\n", q);
    write_deck_folder(dir, o.overwrite, [&](const fs::path& tmp) {
        write_text(tmp / "in.cone", script);
        write_text(tmp / "base.in", base);
        write_text(tmp / pl.seeds_file, seeds);
        write_text(tmp / "run.sh", run_script(o));
        fs::permissions(tmp / "run.sh",
                        fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                        fs::perm_options::add);
        write_text(tmp / "scene.toml", scene.resolved_toml);
        write_text(tmp / "conepen_deck.json", manifest(scene, o, in, pl));
    });
    return pl;
}

}  // namespace conepen
