#include "io/liggghts_deck.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "core/atomic_file.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/time_step.hpp"
#include "core/units.hpp"
#include "io/cone_stl.hpp"
#include "io/liggghts_contact.hpp"
#include "io/liggghts_deck_parts.hpp"

namespace conepen {

namespace fs = std::filesystem;

namespace deck_parts {

// The contact model of every pair style and wall: [contact] rolling = "none" leaves LIGGGHTS's
// rolling resistance out; "epsd3" and "jiang" (which LIGGGHTS-PUBLIC lacks) take epsd3.
std::string model(const Scene& scene) {
    return scene.contact.rolling == ContactSpec::Rolling::none
               ? "model hertz tangential history"
               : "model hertz tangential history rolling_friction epsd3";
}

bool rolls(const Scene& scene) { return scene.contact.rolling != ContactSpec::Rolling::none; }

void check_options(const DeckOptions& o) {
    const auto fail = [](const char* key, double v, const char* allowed) {
        throw InputError({"", 0, key}, fmt::format("{:g}", v), "invalid LIGGGHTS deck option",
                         allowed);
    };
    if (o.ranks < 1) fail("ranks", o.ranks, ">= 1");
    if (o.cone_facets < 3) fail("cone_facets", o.cone_facets, ">= 3");
    if (!(o.insert_fraction > 0.0 && o.insert_fraction <= 0.5))
        fail("insert_fraction", o.insert_fraction, "(0, 0.5]");
    if (!(o.settle_check_interval > 0.0))
        fail("settle_check_interval", o.settle_check_interval, "> 0 s");
    if (!(o.relax_time >= 0.0)) fail("relax_time", o.relax_time, ">= 0 s");
    if (o.box_height && !(*o.box_height > 0.0)) fail("box_height", *o.box_height, "> 0 m");
}

// LIGGGHTS wants seeds that are primes above 10000.
std::uint64_t next_prime(std::uint64_t n) {
    const auto prime = [](std::uint64_t k) {
        if (k < 2) return false;
        for (std::uint64_t d = 2; d * d <= k; ++d)
            if (k % d == 0) return false;
        return true;
    };
    while (!prime(n)) ++n;
    return n;
}

std::int64_t steps_for(double time, double dt) {
    return std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(time / dt - 1e-9)));
}

std::string g(double v) { return fmt::format("{:.10g}", v); }

}  // namespace deck_parts

using namespace deck_parts;

DeckPlan plan_liggghts_deck(const Scene& scene, const DeckOptions& o, const DeckBed* bed) {
    check_options(o);
    const auto& m = scene.material;
    const auto& b = scene.bed;
    const auto d = scene.scaled_diameters();
    DeckPlan p;
    p.mean_grain_volume = mean_grain_volume(m, b.grain_scale);
    p.mean_diameter = scene.mean_diameter();
    p.grains =
        bed ? static_cast<std::int64_t>(bed->size())
            : std::llround(b.packing_fraction * b.width * b.depth * b.height / p.mean_grain_volume);
    p.dt = resolved_dt(scene.numerics, scene_rayleigh_time(scene));
    p.skin = scene.numerics.skin * p.mean_diameter;
    p.insert_height = p.grains * p.mean_grain_volume / (b.width * b.depth * o.insert_fraction);
    const double d_max = *std::max_element(d.begin(), d.end());
    double needed = p.insert_height;
    const bool penetration = scene.kind == "penetration";
    double surface = b.height;
    if (bed) {
        double top = 0.0;
        for (std::size_t i = 0; i < bed->size(); ++i)
            top = std::max(top, bed->position[3 * i + 2] + bed->radius[i]);
        needed = top;
        surface = bed->surface_z;
    }
    if (penetration) {
        const auto& c = scene.intruder;
        needed = std::max(needed, surface + c.start_gap + c.shape.height() + c.shape.shaft_height);
    }
    if (o.box_height) {
        if (*o.box_height < needed)
            throw InputError({"", 0, "box_height"}, fmt::format("{:g} m", *o.box_height),
                             "box too low for the insertion region and the cone",
                             fmt::format(">= {:g} m", needed));
        p.box_height = *o.box_height;
    } else {
        p.box_height = needed + 2.0 * d_max + 0.1 * b.height;
    }
    p.fall_steps = steps_for(std::sqrt(2.0 * p.insert_height / kGravity), p.dt);
    p.check_steps = steps_for(o.settle_check_interval, p.dt);
    const double left = std::max(0.0, b.preparation.max_time - p.fall_steps * p.dt);
    p.max_settle_checks = std::max<std::int64_t>(1, steps_for(left, p.dt) / p.check_steps);
    p.relax_steps = steps_for(std::max(o.relax_time, p.dt), p.dt);

    if (!penetration) {
        p.frames.push_back({0, std::nan(""), p.bed_file});
        return p;
    }
    const auto& c = scene.intruder;
    const double per_step = c.speed * p.dt;  // tip travel per step [m]
    p.penetration_steps = std::llround((c.start_gap + c.final_depth()) / per_step);
    std::vector<std::int64_t> steps;
    for (const double z : scene.outputs.frame_depths) {
        const auto s = std::llround((c.start_gap + z) / per_step);
        if (s <= p.penetration_steps) steps.push_back(s);  // deeper frames are never reached
    }
    for (const double z : window_frame_depths(scene, c.final_depth()))
        steps.push_back(std::llround((c.start_gap + z) / per_step));
    const int n = scene.outputs.frames_per_run;
    for (int k = 1; k <= n; ++k) steps.push_back(p.penetration_steps * k / n);
    std::sort(steps.begin(), steps.end());
    steps.erase(std::unique(steps.begin(), steps.end()), steps.end());
    for (const auto s : steps)
        p.frames.push_back(
            {s, s * per_step - c.start_gap, fmt::format("frames/frame_{:08d}.txt", s)});
    return p;
}

namespace deck_parts {

std::string pair_matrix(double gg, double go) {
    return fmt::format("peratomtypepair 2 {} {} {} {}", g(gg), g(go), g(go), g(go));
}

std::string material_fixes(const LiggghtsMaterial& mat, bool friction_only, bool rolling) {
    std::string s;
    if (!friction_only) {
        s += fmt::format("fix mat_E all property/global youngsModulus peratomtype {0} {0}\n",
                         g(mat.youngs_modulus));
        s += fmt::format("fix mat_nu all property/global poissonsRatio peratomtype {0} {0}\n",
                         g(mat.poisson_ratio));
        s += fmt::format("fix mat_e all property/global coefficientRestitution {}\n",
                         pair_matrix(mat.restitution, mat.restitution));
        if (rolling)
            s += fmt::format("fix mat_c all property/global rollingStiffness scalar {}\n",
                             g(mat.rolling_stiffness));
    }
    s += fmt::format("fix mat_mu all property/global coefficientFriction {}\n",
                     pair_matrix(mat.grain_grain.friction, mat.grain_object.friction));
    if (!rolling) return s;
    s += fmt::format(
        "fix mat_rmu all property/global coefficientRollingFriction {}\n",
        pair_matrix(mat.grain_grain.rolling_friction, mat.grain_object.rolling_friction));
    s +=
        fmt::format("fix mat_eta all property/global coefficientRollingViscousDamping {}\n",
                    pair_matrix(mat.grain_grain.rolling_damping, mat.grain_object.rolling_damping));
    return s;
}

// Runs chunks of `chunk` steps until the mean translational KE per grain drops below the
// threshold, at most `max_chunks` times.
std::string settle_loop(const std::string& name, std::int64_t chunk, std::int64_t max_chunks,
                        double ke_threshold) {
    return fmt::format(
        "variable {0} loop {1}\n"
        "label {0}_loop\n"
        "run {2}\n"
        "if \"${{ke_grain}} < {3}\" then \"jump SELF {0}_done\"\n"
        "next {0}\n"
        "jump SELF {0}_loop\n"
        "label {0}_done\n"
        "print \"conepen: {0} ended at step ${{step_now}}, KE per grain ${{ke_grain}} J\"\n",
        name, max_chunks, chunk, g(ke_threshold));
}

std::string contact_mapping_comment(const Scene& scene, const LiggghtsMaterial& fin) {
    const auto& m = scene.material;
    return fmt::format(
        "# Parameter mapping (conepen -> LIGGGHTS):\n"
        "#   E = {} Pa, nu = {}, e = {} for both types and every pair.\n"
        "#   coefficientFriction: mu_gg = {} (pair 1-1), mu_og = {} (pairs 1-2, 2-2).\n"
        "#   Normal/tangential: hertz + tangential history, as in the paper (Section 2.1).\n"
        "#   Rolling (Jiang et al. 2015 -> epsd3), chi = {}:\n"
        "#     coefficientRollingFriction rmu = 0.525 chi = {}: Jiang's cap 0.525 chi r*|Fn|\n"
        "#       exactly (r_eff = r_i r_j / (r_i + r_j) = r*; r_i at walls).\n"
        "#     rollingStiffness c = {}: k_r = c k_n rmu^2 r*^2. Jiang's 0.25 (chi r*)^2 k_n\n"
        "#       needs c = 0.907, below the minimum of 1 that 3.8.0 accepts, so this rolling\n"
        "#       spring is 10 % stiffer than Jiang's.\n"
        "#     coefficientRollingViscousDamping eta = {} (pair 1-1),\n"
        "#       {} (pair 1-2): the dashpot 0.25 (chi r*)^2 gamma_n for equal spheres\n"
        "#       and for a sphere on the cone;\n"
        "#       for unequal sizes it differs by the inertia ratio; the floor (a type-1 wall)\n"
        "#       gets the pair value, half of the wall-consistent one.\n"
        "#   Twisting: LIGGGHTS-PUBLIC has no separate twisting resistance. `torsionTorque on`\n"
        "#     feeds the twist of grain pairs into the rolling spring and cap above (3.8.0's\n"
        "#     wall/gran does not accept the keyword, so floor and cone contacts run without\n"
        "#     it); Jiang's twisting cap is 0.65 mu chi r*|Fn| and his twisting stiffness\n"
        "#     0.5 (chi r*)^2 k_t, about 2.3x that spring. Keep this in mind wherever results\n"
        "#     are compared.\n"
        "#   The scene's [contact]: rolling = \"{}\" (\"none\": no rolling_friction below),\n"
        "#     tangential = \"{}\"; LIGGGHTS runs its own integration of the tangential spring,\n"
        "#     which conepen runs for tangential = \"liggghts\".\n",
        g(m.youngs_modulus), g(m.poisson_ratio), g(m.restitution), g(m.friction_grain_grain),
        g(m.friction_object_grain), g(m.rolling_chi), g(fin.grain_grain.rolling_friction),
        g(fin.rolling_stiffness), g(fin.grain_grain.rolling_damping),
        g(fin.grain_object.rolling_damping), rolling_name(scene.contact.rolling),
        tangential_name(scene.contact.tangential));
}

}  // namespace deck_parts

namespace {

std::string header(const Scene& scene, const DeckPlan& p, const LiggghtsMaterial& fin) {
    const auto& m = scene.material;
    std::string s = fmt::format(
        "# LIGGGHTS 3.8 deck exported by conepen from scene '{}' ({}).\n"
        "# Units SI. Atom type 1: grains (and the floor); type 2: the cone mesh.\n"
        "#\n",
        scene.name, scene.kind);
    s += contact_mapping_comment(scene, fin);
    s += fmt::format(
        "#   Preparation: mu_gg = {}, chi = {} while the bed settles, then the values above.\n"
        "#\n"
        "# Bed: {} grains; diameters by number:",
        g(scene.bed.preparation.friction), g(scene.bed.preparation.rolling_chi), p.grains);
    const auto d = scene.scaled_diameters();
    for (std::size_t i = 0; i < d.size(); ++i)
        s += fmt::format(" {} m ({:.4g})", g(d[i]), m.number_ratio[i]);
    s += fmt::format("\n# rho = {} kg/m^3, psi = {}, box {} x {} x {} m.\n", g(m.density),
                     g(scene.bed.packing_fraction), g(scene.bed.width), g(scene.bed.depth),
                     g(p.box_height));
    s += fmt::format("# dt = {} s; surface z_s = 2 <z> after settling.\n", g(p.dt));
    if (scene.kind == "penetration") {
        const auto& c = scene.intruder;
        s += fmt::format(
            "# Cone: Theta = {:.6g} deg, R = {} m, shaft {} m, at {} m/s from {} m above z_s for\n"
            "#   {} steps to z_p = {} m. force.txt: step time[s] tip_z[m] tip_depth[m] fx fy "
            "fz[N],\n"
            "#   the grains' force on the cone (+z resists the push). Step 0 = penetration "
            "start.\n",
            rad_to_deg(c.shape.half_angle), g(c.shape.radius), g(c.shape.shaft_height), g(c.speed),
            g(c.start_gap), p.penetration_steps, g(c.final_depth()));
    }
    return s + "\n";
}

}  // namespace

namespace {

// The given bed's grains, one `create_atoms single` and one `set atom` each (ids 1..N in order).
std::string given_bed_atoms(const Scene& scene, const DeckBed& bed) {
    const auto x = [](double v) { return fmt::format("{:.17g}", v); };
    std::string s =
        fmt::format("# The given bed: {} grains from {}.\n", bed.size(), scene.bed.grains);
    const bool moving = !bed.velocity.empty(), spinning = !bed.angular_velocity.empty();
    for (std::size_t i = 0; i < bed.size(); ++i) {
        const double* r = &bed.position[3 * i];
        s += fmt::format("create_atoms 1 single {} {} {} units box\n", x(r[0]), x(r[1]), x(r[2]));
        s += fmt::format("set atom {} diameter {} density {}", i + 1, x(2 * bed.radius[i]),
                         x(scene.material.density));
        if (moving) {
            const double* v = &bed.velocity[3 * i];
            s += fmt::format(" vx {} vy {} vz {}", x(v[0]), x(v[1]), x(v[2]));
        }
        if (spinning) {
            const double* w = &bed.angular_velocity[3 * i];
            s += fmt::format(" omegax {} omegay {} omegaz {}", x(w[0]), x(w[1]), x(w[2]));
        }
        s += "\n";
    }
    return s;
}

}  // namespace

std::string liggghts_input_script(const Scene& scene, const DeckOptions& o, const DeckPlan& p,
                                  const DeckBed* bed) {
    const auto& m = scene.material;
    const auto& b = scene.bed;
    const auto prep = map_liggghts_material(m, b.preparation.friction, b.preparation.rolling_chi);
    const auto fin = map_liggghts_material(m, m.friction_grain_grain, m.rolling_chi);
    std::uint64_t seed = 10007 + 1000 * (scene.numerics.seed % 100000);
    const auto prime = [&seed] { return seed = next_prime(seed + 1); };

    std::string s = header(scene, p, fin);
    s += "atom_style granular\natom_modify map array\n";
    s += fmt::format("boundary {} {} f\n", b.periodic_x ? "p" : "f", b.periodic_y ? "p" : "f");
    s += "newton off\ncommunicate single vel yes\nunits si\nprocessors * * 1\n\n";
    s += fmt::format("region domain block 0 {} 0 {} 0 {} units box\ncreate_box 2 domain\n",
                     g(b.width), g(b.depth), g(p.box_height));
    s += fmt::format("neighbor {} bin\nneigh_modify delay 0\n\n", g(p.skin));
    if (bed) {
        s += "# The scene's own materials: the bed is given, not prepared.\n";
        s += material_fixes(fin, false, rolls(scene));
    } else {
        s += "# Materials for the preparation (lower friction); restored below.\n";
        s += material_fixes(prep, false, rolls(scene));
    }
    s += fmt::format("\npair_style gran {}{}\npair_coeff * *\n", model(scene),
                     rolls(scene) ? " torsionTorque on" : "");
    s += fmt::format("timestep {}\n\n", g(p.dt));
    const std::string wall_model = model(scene);
    s += fmt::format("fix floor all wall/gran {} primitive type 1 zplane 0.0\n", wall_model);
    if (!b.periodic_x)
        s += fmt::format(
            "fix wall_x0 all wall/gran {0} primitive type 1 xplane 0.0\n"
            "fix wall_x1 all wall/gran {0} primitive type 1 xplane {1}\n",
            wall_model, g(b.width));
    if (!b.periodic_y)
        s += fmt::format(
            "fix wall_y0 all wall/gran {0} primitive type 1 yplane 0.0\n"
            "fix wall_y1 all wall/gran {0} primitive type 1 yplane {1}\n",
            wall_model, g(b.depth));

    if (bed) {
        s += "\n" + given_bed_atoms(scene, *bed) + "\n";
    } else {
        const auto d = scene.scaled_diameters();
        s += "\n# Size mix by number.\n";
        std::string dist;
        for (std::size_t i = 0; i < d.size(); ++i) {
            s += fmt::format(
                "fix grain{} all particletemplate/sphere {} atom_type 1 density constant "
                "{} radius constant {}\n",
                i + 1, prime(), g(m.density), g(0.5 * d[i]));
            dist += fmt::format(" grain{} {:.12g}", i + 1, m.number_ratio[i]);
        }
        s += fmt::format("fix sizes all particledistribution/discrete/numberbased {} {}{}\n",
                         prime(), d.size(), dist);
        s += fmt::format("region fill block 0 {} 0 {} 0 {} units box\n", g(b.width), g(b.depth),
                         g(p.insert_height));
        s += fmt::format(
            "fix fill all insert/pack seed {} distributiontemplate sizes maxattempt 1000 "
            "insert_every once overlapcheck yes all_in yes particles_in_region {} "
            "region fill\n\n",
            prime(), p.grains);
    }
    s += fmt::format(
        "fix integrate all nve/sphere\nfix gravity all gravity {} vector 0.0 0.0 "
        "-1.0\n",
        g(kGravity));
    s += "compute kin all ke\nvariable ke_grain equal c_kin/atoms\nvariable step_now equal step\n"
         "variable grains equal atoms\n";
    s += fmt::format("thermo_style custom step atoms c_kin\nthermo_modify norm no\nthermo {}\n\n",
                     p.check_steps);
    if (bed) {
        s += fmt::format("variable zs equal {:.17g}\n", bed->surface_z);
        s += "print \"conepen: surface z_s = ${zs} m (measured by conepen on the given bed)\"\n\n";
    } else {
        s += "# Insert, fall, settle with the preparation friction.\nrun 1\nunfix fill\n";
        s += fmt::format("print \"conepen: inserted ${{grains}} of {} grains\"\n", p.grains);
        s += fmt::format("run {}\n", p.fall_steps);
        const double ke = b.preparation.kinetic_energy_per_grain;
        s += settle_loop("settle", p.check_steps, p.max_settle_checks, ke);
        s += "\n# The scene's own friction and rolling resistance from here on.\n";
        s += material_fixes(fin, true, rolls(scene));
        s += fmt::format("run {}\n", p.relax_steps);
        s += settle_loop("relax", p.check_steps, p.max_settle_checks, ke);
        s += "variable zs_now equal 2.0*xcm(all,z)\nvariable zs equal ${zs_now}\n"
             "print \"conepen: surface z_s = ${zs} m\"\n\nreset_timestep 0\n";
    }
    s += "# The settled bed before the cone moves: the importer measures /bed from it.\n";
    s += fmt::format("write_dump all custom {} {} modify sort id\n", p.bed_file, kDumpColumns);

    if (scene.kind != "penetration") return s + "print \"conepen: done\"\n";
    const auto& c = scene.intruder;
    const double per_step = c.speed * p.dt;
    const auto [cx, cy] = scene.cone_axis();
    s += "\n# The cone, apex at the origin in cone.stl, placed on the axis above the surface.\n";
    s += fmt::format("variable tip0 equal ${{zs}}+{}\n", g(c.start_gap));
    s += fmt::format(
        "fix cone all mesh/surface/stress file cone.stl type 2 move {0} {1} ${{tip0}} "
        "reference_point {0} {1} ${{tip0}}\n",
        g(cx), g(cy));
    s += fmt::format("fix cone_wall all wall/gran {} mesh n_meshes 1 meshes cone\n", wall_model);
    s += fmt::format("fix cone_move all move/mesh mesh cone linear 0.0 0.0 {}\n", g(-c.speed));
    s += fmt::format("variable time equal {}*step\n", g(p.dt));
    s += fmt::format("variable tip_z equal ${{tip0}}-{}*step\n", g(per_step));
    s += fmt::format("variable tip_depth equal {}*step-{}\n", g(per_step), g(c.start_gap));
    s += "variable fx equal f_cone[1]\nvariable fy equal f_cone[2]\nvariable fz equal f_cone[3]\n";
    // Kinetic energy with rotation, as conepen's; contacts: grain pairs only (contact/atom
    // counts overlapping neighbours, each pair twice; wall contacts are not in it).
    s += "compute rke all erotate/sphere\nvariable ke equal c_kin+c_rke\n"
         "compute contacts all contact/atom\ncompute contacts_sum all reduce sum c_contacts\n"
         "variable contacts equal round(c_contacts_sum/2)\n";
    s += fmt::format(
        "fix force_out all print {} \"${{step_now}} ${{time}} ${{tip_z}} "
        "${{tip_depth}} ${{fx}} ${{fy}} ${{fz}} ${{ke}} ${{contacts}}\" file force.txt screen no "
        "title \"# step time tip_z tip_depth fx fy fz ke contacts\"\n",
        scene.numerics.force_every);
    s += "\nprint \"conepen: penetration start\"\n";
    std::int64_t at = 0;
    for (const auto& f : p.frames) {
        if (f.step > at) s += fmt::format("run {}\n", f.step - at);
        at = f.step;
        s += fmt::format("write_dump all custom {} {} modify sort id\n", f.file, kDumpColumns);
    }
    if (p.penetration_steps > at) s += fmt::format("run {}\n", p.penetration_steps - at);
    return s + "print \"conepen: penetration end\"\n";
}

namespace deck_parts {

void write_text(const fs::path& path, const std::string& text) {
    write_file_atomically(path.string(), text);
}

std::string run_script(const DeckOptions& o) {
    return fmt::format(
        "#!/bin/sh\n"
        "# Runs this deck: ./run.sh [RANKS] (default {0}). Screen output goes to screen.txt,\n"
        "# the LIGGGHTS log to log.liggghts. MPIRUN and LIGGGHTS override the programs.\n"
        "set -eu\n"
        "cd \"$(dirname \"$0\")\"\n"
        "ranks=\"${{1:-{0}}}\"\n"
        "root=\"\"\n"
        "if [ \"$(id -u)\" = 0 ]; then root=\"--allow-run-as-root\"; fi\n"
        "mkdir -p frames\n"
        "exec \"${{MPIRUN:-mpirun}}\" $root -np \"$ranks\" \"${{LIGGGHTS:-liggghts}}\" "
        "-in in.cone -log log.liggghts > screen.txt 2>&1\n",
        o.ranks);
}

void write_deck_folder(const std::string& dir, bool overwrite,
                       const std::function<void(const fs::path&)>& fill) {
    const fs::path target = fs::absolute(fs::path(dir)).lexically_normal();
    const fs::path parent = target.parent_path();
    if (fs::exists(target) && !overwrite)
        throw InputError({dir, 0, ""}, dir, "the deck directory exists already",
                         "a new directory, or overwrite");
    if (!fs::is_directory(parent))
        throw InputError({dir, 0, ""}, parent.string(), "parent directory does not exist");
    std::random_device rd;
    const fs::path tmp =
        parent / fmt::format(".{}.partial-{:08x}", target.filename().string(), rd());
    try {
        fs::create_directory(tmp);
        fill(tmp);
        replace_folder(tmp.string(), target.string());
    } catch (const fs::filesystem_error& e) {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        throw RuntimeFailure(fmt::format("cannot write LIGGGHTS deck '{}': {}", dir, e.what()));
    } catch (...) {
        std::error_code ec;
        fs::remove_all(tmp, ec);
        throw;
    }
}

}  // namespace deck_parts

namespace {

std::string manifest(const Scene& scene, const DeckOptions& o, const DeckPlan& p) {
    nlohmann::json j;
    j["format"] = "conepen-liggghts-deck";
    j["format_version"] = 1;
    j["scene"] = scene.name;
    j["kind"] = scene.kind;
    j["grains"] = p.grains;
    j["dt"] = {{"value", p.dt}, {"units", "s"}};
    j["box_height"] = {{"value", p.box_height}, {"units", "m"}};
    j["bed_file"] = p.bed_file;
    j["given_bed"] = !scene.bed.grains.empty();
    j["ranks"] = o.ranks;
    if (scene.kind == "penetration") {
        j["speed"] = {{"value", scene.intruder.speed}, {"units", "m/s"}};
        j["start_gap"] = {{"value", scene.intruder.start_gap}, {"units", "m"}};
        j["penetration_steps"] = p.penetration_steps;
        j["force_every"] = scene.numerics.force_every;
        j["force_file"] = "force.txt";
    }
    auto frames = nlohmann::json::array();
    for (const auto& f : p.frames) {
        nlohmann::json e{{"step", f.step}, {"file", f.file}};
        if (std::isfinite(f.tip_depth)) e["tip_depth"] = f.tip_depth;
        frames.push_back(e);
    }
    j["frames"] = frames;
    return j.dump(2) + "\n";
}

}  // namespace

DeckPlan write_liggghts_deck(const Scene& scene, const std::string& dir, const DeckOptions& o,
                             const DeckBed* bed) {
    const DeckPlan plan = plan_liggghts_deck(scene, o, bed);
    const std::string script = liggghts_input_script(scene, o, plan, bed);
    write_deck_folder(dir, o.overwrite, [&](const fs::path& tmp) {
        fs::create_directory(tmp / "frames");
        write_text(tmp / "in.cone", script);
        if (scene.kind == "penetration") {
            ConeMeshSpec cone;
            cone.shape = scene.intruder.shape;
            cone.facets = o.cone_facets;
            write_stl(make_cone_mesh(cone), (tmp / "cone.stl").string(), StlFormat::ascii, "cone");
        }
        write_text(tmp / "run.sh", run_script(o));
        fs::permissions(tmp / "run.sh",
                        fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec,
                        fs::perm_options::add);
        write_text(tmp / "scene.toml", scene.resolved_toml);
        write_text(tmp / "conepen_deck.json", manifest(scene, o, plan));
    });
    return plan;
}

}  // namespace conepen
