#include "study/simulate_sandpile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>

#include "core/duration_text.hpp"
#include "core/error.hpp"
#include "core/scene.hpp"
#include "core/time_step.hpp"
#include "core/units.hpp"
#include "core/version.hpp"
#include "dem/sandpile.hpp"
#include "io/checkpoint_file.hpp"
#include "study/checkpoint_policy.hpp"
#include "study/run_options.hpp"
#include "study/run_output.hpp"
#include "study/stop_signal.hpp"

#ifdef CONEPEN_HAVE_ANALYSIS
#include "analysis/repose_fit.hpp"
#endif

namespace conepen::study {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// /scene scalars: the material and numerics of any run, the sandpile instead of bed and cone.
ScalarTable sandpile_scene_scalars(const Scene& sc, double dt, double t_r) {
    ScalarTable t = scene_scalars(sc, dt, t_r);
    for (auto it = t.begin(); it != t.end();)
        it = it->first.rfind("bed/", 0) == 0 && it->first != "bed/grain_scale" ? t.erase(it)
                                                                               : std::next(it);
    const SandpileSceneSpec& p = sc.sandpile;
    t["sandpile/grains"] = count_entry(static_cast<std::int64_t>(p.grains));
    t["sandpile/pour_rate"] = {p.pour_rate, "1"};  // grains per sqrt(d/g)
    t["sandpile/box_width"] = {p.box_width, "m"};
    t["sandpile/inlet_radius"] = {p.inlet_radius, "m"};
    t["sandpile/drop_height"] = {p.drop_height, "m"};
    t["sandpile/kinetic_energy_per_grain"] = {p.kinetic_energy_per_grain, "J"};
    t["sandpile/max_settle_time"] = {p.max_settle_time, "s"};
    return t;
}

ScalarTable pile_scalars(const dem::SandpileReport& r, double mean_diameter) {
    return {
        {"grains", count_entry(static_cast<std::int64_t>(r.poured))},
        {"base_grains", count_entry(static_cast<std::int64_t>(r.base_grains))},
        {"mean_diameter", {mean_diameter, "m"}},
        {"base_z", {r.base_z, "m"}},
        {"axis_x", {r.centre_x, "m"}},
        {"axis_y", {r.centre_y, "m"}},
        {"pour_time", {r.pour_time, "s"}},
        {"settle_time", {r.settle_time, "s"}},
        {"kinetic_energy_per_grain", {r.kinetic_energy_per_grain, "J"}},
        {"settled", count_entry(r.settled ? 1 : 0)},
        {"moving_particle_steps", count_entry(static_cast<std::int64_t>(r.moving_particle_steps))},
        {"max_toe_radius", {r.max_toe_radius, "m"}},
        // Mean share of the poured grains asleep over the sleep checks (0: sleeping off).
        {"asleep_share", {r.asleep_share(), "1"}}};
}

SandpileRecord fit_sandpile(const dem::System& s, const dem::SandpileReport& report,
                            const Scene& sc) {
    return fit_sandpile_grains(dem::pile_grains(s, report), report, s.box.lx, s.box.ly, sc);
}

SandpileRecord fit_sandpile_grains(const dem::PileGrains& pile, const dem::SandpileReport& report,
                                   double period_x, double period_y, const Scene& sc) {
    SandpileRecord rec;
    rec.material = sc.material.name;
    if (sc.material.repose_angle_paper) rec.phi_paper = *sc.material.repose_angle_paper;
#ifdef CONEPEN_HAVE_ANALYSIS
    analysis::ReposeFitOptions o;
    o.period_x = period_x;
    o.period_y = period_y;
    const analysis::SurfaceProfile prof = analysis::surface_profile(
        pile.positions, pile.radii, report.centre_x, report.centre_y, report.base_z, o);
    const analysis::ReposeFit fit = analysis::fit_repose_angle(
        pile.positions, pile.radii, report.centre_x, report.centre_y, report.base_z, o);
    switch (fit.status) {
        case analysis::ReposeFitStatus::ok:
            rec.fit_status = "ok";
            break;
        case analysis::ReposeFitStatus::too_few_grains:
            rec.fit_status = "too_few_grains";
            break;
        case analysis::ReposeFitStatus::flat:
            rec.fit_status = "flat";
            break;
        case analysis::ReposeFitStatus::too_few_points:
            rec.fit_status = "too_few_points";
            break;
    }
    if (fit.ok()) {
        rec.phi = fit.phi;
        rec.se_fit = fit.se_fit;
        rec.se_sectors = fit.sectors_fitted >= 2 ? fit.se_sectors : std::nan("");
    }
    rec.r_lo = fit.r_lo;
    rec.r_hi = fit.r_hi;
    rec.lower_fraction = o.lower_fraction;
    rec.upper_fraction = o.upper_fraction;
    rec.apex_h = fit.apex_h;
    rec.toe_r = fit.toe_r;
    rec.height = fit.height;
    rec.points = static_cast<double>(fit.points);
    rec.sectors = o.sectors;
    rec.sectors_fitted = fit.sectors_fitted;
    rec.rms_residual = fit.rms_residual;
    rec.sector_phi = fit.sector_phi;
    rec.surface_r = prof.r;
    rec.surface_h = prof.h;
    rec.surface_azimuth = prof.azimuth;
#else
    (void)pile;
    (void)report;
    (void)period_x;
    (void)period_y;
#endif
    return rec;
}

SimulateResult simulate_sandpile(const Scene& sc, const std::string& out_path, const RunOptions& g,
                                 CheckpointUse use) {
    const auto t0 = Clock::now();
    const int threads = resolve_threads(g, sc);
    const std::string resume = resume_command(sc, out_path, threads, "", g);
    const dem::SandpileSpec spec = dem::sandpile_spec_for_scene(sc, threads);
    dem::System s = dem::sandpile_system(spec);
    const double t_r = scene_rayleigh_time(sc);
    if (!g.quiet)
        fmt::print(stderr,
                   "conepen: sandpile '{}': {} grains into a {:.1f} mm box, "
                   "T_R = {:.4g} s, dt = {:.4g} s ({:.3f} T_R), {} thread(s)\n",
                   sc.name, spec.grains, 1e3 * spec.box_width, t_r, s.dt, s.dt / t_r, threads);
    fs::path out(out_path);
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    const std::string dir = checkpoint_dir(out_path);
    const bool resumed = decide_resume(sc, threads, dir, out_path, use, g.quiet);
    StopSignals signals;

    Checkpoint ck;
    ck.scene_toml = sc.resolved_toml;
    ck.threads = threads;
    ck.conepen_version = kVersion;
    ck.git_commit = kGitCommit;
    ck.phase = "sandpile";
    double wall_before = 0;  // wall time of the sessions before this one [s]
    if (resumed) {
        ck = load_checkpoint(dir, s);
        wall_before = ck.wall_s;
        if (ck.phase != "sandpile")
            throw InputError({dir + "/state.h5", 0, "phase"}, ck.phase,
                             "not a checkpoint of a sandpile run", "sandpile");
        if (!g.quiet)
            fmt::print(
                stderr,
                "conepen: resuming from the checkpoint in {} at step {} ({}, {} of {} "
                "grains poured)\n",
                dir, s.step, ck.sandpile.settling ? "settling" : "pouring",
                static_cast<std::int64_t>(s.particles.size()) - ck.sandpile.report.base_grains,
                spec.grains);
    }
    auto save = [&] {
        ck.wall_s = wall_before + std::chrono::duration<double>(Clock::now() - t0).count();
        save_checkpoint(dir, ck, s);
    };
    CheckpointClock clock(g.checkpoint_every_s);

    const std::optional<dem::SandpileState> from =
        resumed ? std::optional(ck.sandpile) : std::nullopt;
    const auto pr = progress_for(g, "sandpile");
    dem::SandpileReport rep;
    try {
        rep = dem::pour_sandpile(
            s, spec,
            [&](const char* phase, double t, std::int64_t poured, double ke) {
                const std::string detail = fmt::format(
                    "{}: t = {:.3f} s, {} grains, KE/grain = "
                    "{:.2e} J",
                    phase, t, poured, ke);
                if (std::string(phase) == "pouring")
                    pr->update(0.9 * static_cast<double>(poured) / static_cast<double>(spec.grains),
                               detail);
                else
                    pr->note(detail);
            },
            [&](const dem::SandpileState& st) {
                ck.sandpile = st;
                if (StopSignals::requested()) {
                    save();
                    throw interrupted_run(StopSignals::signal(), s.step, dir, resume);
                }
                if (clock.due()) {
                    save();
                    clock.restart();
                }
            },
            from ? &*from : nullptr);
    } catch (const WriteFailure& e) {
        if (!has_checkpoint(dir)) throw;
        throw write_failure_keeping_checkpoint(e, dir, resume);
    } catch (const RuntimeFailure& e) {
        if (!has_checkpoint(dir)) throw;
        throw failure_keeping_checkpoint(e, dir, " of the pile");
    }
    const SandpileRecord rec = fit_sandpile(s, rep, sc);
    pr->done(rec.ok() ? fmt::format("phi = {:.1f} +- {:.1f} deg", rad_to_deg(rec.phi),
                                    rad_to_deg(rec.se()))
                      : "phi not fitted: " + rec.fit_status);
    if (!rep.settled && !g.quiet)
        fmt::print(stderr,
                   "conepen: warning: the pile did not settle within {:g} s "
                   "(KE/grain {:.2e} J > {:.2e} J)\n",
                   spec.max_settle_time, rep.kinetic_energy_per_grain,
                   spec.kinetic_energy_per_grain);

    // Built whole in memory, /sandpile included, then written into place; the checkpoint goes
    // only once the run file is on the disk.
    const double wall = wall_before + std::chrono::duration<double>(Clock::now() - t0).count();
    try {
        RunWriter w(out_path);
        w.write_scene(sc.source_text, sc.resolved_toml, sandpile_scene_scalars(sc, s.dt, t_r));
        w.write_group_scalars("bed", pile_scalars(rep, spec.mean_diameter()));
        w.write_frame(frame_of(s, std::nan("")));
        w.write_provenance(provenance_now(threads, wall));
        write_sandpile_record(w.file(), rec);
        w.finish();
    } catch (const WriteFailure& e) {
        throw write_failure_keeping_checkpoint(e, dir, resume);
    }
    remove_checkpoint(dir);

    SimulateResult r;
    r.run_path = out_path;
    r.grains = static_cast<std::int64_t>(s.particles.size());
    r.steps = s.step;
    r.wall_s = wall;
    r.surface_z = std::nan("");
    // The poured grains the steps moved, not the frozen base nor grains not yet poured.
    r.particle_steps_per_s = static_cast<double>(rep.moving_particle_steps) / wall;
    if (!g.quiet)
        fmt::print(stderr,
                   "conepen: wrote {} ({} poured + {} base grains, {} steps, {}, "
                   "{:.3g} particle-steps/s of poured grains)\n",
                   out_path, rep.poured, rep.base_grains, r.steps, format_duration(wall),
                   r.particle_steps_per_s);
    return r;
}

}  // namespace conepen::study
