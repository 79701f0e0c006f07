// One run of a scene into RUN.h5, as `conepen simulate` and each run of a study make it:
// prepare the bed (or take the one bed.grains names, study/given_bed.hpp), push the cone, store
// the run. While it runs, everything needed to continue
// lives in RUN.h5.checkpoint/ (io/checkpoint_file.hpp): a checkpoint every checkpoint_every_s
// of wall time while the bed settles and while the cone moves, one at the end of bed
// preparation, and one on SIGINT/SIGTERM; RUN.h5 is assembled from it at the end and the folder
// removed only once RUN.h5 is on the disk. Before anything is allocated the output path is
// checked (never the scene itself, nor a file that is not a run) and the scene's memory
// estimated; RUN.h5.lock keeps a second writer of the same run out.
#include "study/simulate_run.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/duration_text.hpp"
#include "core/error.hpp"
#include "core/file_lock.hpp"
#include "core/machine_info.hpp"
#include "core/scene.hpp"
#include "core/time_step.hpp"
#include "core/version.hpp"
#include "dem/integrator.hpp"
#include "dem/memory_estimate.hpp"
#include "dem/scene_setup.hpp"
#include "io/bed_file.hpp"
#include "io/checkpoint_file.hpp"
#include "io/grains_source_record.hpp"
#include "study/bed_cache.hpp"
#include "study/checkpoint_policy.hpp"
#include "study/given_bed.hpp"
#include "study/run_output.hpp"
#include "study/simulate_sandpile.hpp"
#include "study/stop_signal.hpp"

namespace conepen::study {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

// RUN.h5 from the checkpoint folder and the final state, written to RUN.h5.partial and
// renamed into place.
void write_run_file(const std::string& out_path, const std::string& dir, const Scene& sc,
                    const dem::System& s, const Checkpoint& ck, double t_r, int threads,
                    double wall) {
    RunWriter w(out_path);
    w.write_scene(sc.source_text, sc.resolved_toml, scene_scalars(sc, s.dt, t_r));
    ScalarTable bed = bed_scalars(ck.bed);
    if (ck.bed.source) {  // a given bed: no preparation; its KE per grain as given
        bed.erase("preparation_time");
        bed.erase("relaxation_time");
        write_grains_source(w.file(), *ck.bed.source);
    }
    bed["frozen_grains"] = {static_cast<double>(ck.penetration.frozen_grains), "1"};
    bed["released_grains"] = {static_cast<double>(ck.penetration.released_grains), "1"};
    if (ck.penetration.sleep_checks > 0)  // sleeping grains: the mean share asleep in the push
        bed["asleep_share"] = {
            ck.penetration.asleep_share_sum / static_cast<double>(ck.penetration.sleep_checks),
            "1"};
    w.write_group_scalars("bed", bed);
    w.write_series(ck.series);
    std::int64_t last_step = -1;
    for (std::int64_t k = 0; k < ck.frames; ++k) {
        const Frame f = load_checkpoint_frame(dir, k);
        last_step = f.step;
        w.write_frame(f);
    }
    // The end state, unless the last frame holds it already (a frame at the final depth).
    if (last_step != s.step) w.write_frame(frame_of(s, ck.bed.surface_z, sc.outputs));
    w.write_provenance(provenance_now(threads, wall));
    w.finish();
}

}  // namespace

int resolve_threads(const RunOptions& g, const Scene& sc) {
    if (g.threads > 0) return g.threads;
    if (sc.numerics.threads > 0) return sc.numerics.threads;
    return std::max(1, omp_get_num_procs());
}

SimulateResult simulate(const std::string& scene_path, const std::string& out_path,
                        const RunOptions& g, CheckpointUse use, const std::string& bed_cache) {
    return simulate_scene(load_scene(scene_path), out_path, g, bed_cache, use);
}

namespace {

// The run file may replace an earlier run file, never the scene or any other file.
void check_output_path(const Scene& sc, const std::string& out_path) {
    const InputLocation where{"", 0, "-o"};
    if (!sc.source_path.empty() && same_file(sc.source_path, out_path))
        throw InputError(where, out_path, "the run file would overwrite the scene it simulates",
                         "a new path, or an earlier run file");
    check_run_output_path(out_path);
}

// Refuses a scene whose estimated memory exceeds what the machine has, before allocating it.
void check_memory(const Scene& sc, const RunOptions& g) {
    const dem::MemoryEstimate e = dem::estimate_memory(sc);
    const std::optional<double> avail = available_memory_bytes();
    constexpr double kGiB = 1024.0 * 1024.0 * 1024.0;
    if (!g.quiet)
        fmt::print(stderr,
                   "conepen: scene '{}': about {} grain(s), {} frame(s): about {:.2f} GiB{}\n",
                   sc.name, e.grains, e.frames, e.bytes / kGiB,
                   avail ? fmt::format(" of the {:.1f} GiB available", *avail / kGiB) : "");
    if (!avail || e.bytes <= *avail || g.ignore_memory_estimate) return;
    throw InputError(
        {sc.source_path, 0, "bed"}, fmt::format("about {} grains", e.grains),
        fmt::format("the scene needs about {:.1f} GiB ({} grains, {} frames), more than the "
                    "{:.1f} GiB this machine has available",
                    e.bytes / kGiB, e.grains, e.frames, *avail / kGiB),
        "a smaller bed or coarser grains (bed.width, bed.depth, bed.height, bed.grain_scale), "
        "or --no-memory-check to try anyway");
}

SimulateResult simulate_penetration(const Scene& sc, const std::string& out_path,
                                    const RunOptions& g, const std::string& bed_cache,
                                    CheckpointUse use);

}  // namespace

SimulateResult simulate_scene(const Scene& sc, const std::string& out_path, const RunOptions& g,
                              const std::string& bed_cache, CheckpointUse use) {
    check_output_path(sc, out_path);
    check_memory(sc, g);
    const FileLock lock(run_lock_path(out_path), "run file " + out_path, g.quiet);
    if (sc.kind == "sandpile") return simulate_sandpile(sc, out_path, g, use);
    return simulate_penetration(sc, out_path, g, bed_cache, use);
}

namespace {

SimulateResult simulate_penetration(const Scene& sc, const std::string& out_path,
                                    const RunOptions& g, const std::string& bed_cache,
                                    CheckpointUse use) {
    const auto t0 = Clock::now();
    const int threads = resolve_threads(g, sc);
    dem::System s = dem::system_for_scene(sc, threads);
    const double t_r = scene_rayleigh_time(sc);
    if (!g.quiet)
        fmt::print(stderr,
                   "conepen: scene '{}': Rayleigh time T_R = {:.4g} s, dt = {:.4g} s "
                   "({:.3f} T_R), {} thread(s)\n",
                   sc.name, t_r, s.dt, s.dt / t_r, threads);

    const std::string dir = checkpoint_dir(out_path);
    const std::string resume = resume_command(sc, out_path, threads, bed_cache, g);
    const bool resumed = decide_resume(sc, threads, dir, out_path, use, g.quiet);
    StopSignals signals;

    Checkpoint ck;
    double wall_before = 0;  // wall time of the sessions before this one [s]
    auto save = [&] {
        ck.wall_s = wall_before + seconds_since(t0);
        save_checkpoint(dir, ck, s);
    };
    CheckpointClock clock(g.checkpoint_every_s);
    // A checkpoint when the wall time since the last one reached --checkpoint-every.
    auto checkpoint_when_due = [&] {
        if (clock.due()) {
            save();
            clock.restart();
        }
    };
    auto interrupted = [&] {
        save();
        return interrupted_run(StopSignals::signal(), s.step, dir, resume);
    };
    if (resumed) {
        ck = load_checkpoint(dir, s);
        wall_before = ck.wall_s;
        if (!g.quiet) {
            const bool settling = ck.phase == "deposition" || ck.phase == "relaxation";
            fmt::print(stderr, "conepen: resuming from the checkpoint in {} at step {} ({}, {})\n",
                       dir, s.step, ck.phase,
                       settling
                           ? fmt::format("{:.3f} s of settling", ck.preparation.settle.result.time)
                           : fmt::format("{} of {} push steps", ck.penetration.steps_done,
                                         ck.penetration.total_steps));
        }
    } else {
        ck.scene_toml = sc.resolved_toml;
        ck.threads = threads;
        ck.conepen_version = kVersion;
        ck.git_commit = kGitCommit;
        ck.phase = "deposition";
    }
    if (!resumed && !sc.bed.grains.empty()) {
        // A given bed (bed.grains): read, checked and placed, in place of the preparation.
        ck.bed = place_bed_file(s, read_bed_file(sc.bed.grains), sc);
        ck.bed.relaxation.kinetic_energy_per_grain =
            dem::kinetic_energy(s) /
            static_cast<double>(std::max<std::size_t>(1, s.particles.size()));
        if (!g.quiet)
            fmt::print(stderr, "conepen: bed from {}: {}\n", sc.bed.grains,
                       bed_done_note(ck.bed, false));
    }
    const bool preparing = ck.phase == "deposition" || ck.phase == "relaxation";
    if (preparing && sc.bed.grains.empty()) {
        // The settling's checks (every 0.002 s of simulated time) are where it can stop: a
        // signal there saves the state and ends the run, to be resumed from that check.
        const std::optional<dem::BedPreparationState> from =
            resumed ? std::optional(ck.preparation) : std::nullopt;
        const auto pr = progress_for(g, "bed");
        bool cached = false;
        clock.restart();
        try {
            ck.bed = prepare_or_load_bed(
                s, sc, bed_cache,
                [&](const dem::BedPreparationState& b) {
                    pr->note(bed_progress_note(b));
                    ck.phase = dem::bed_stage_name(b.stage);
                    ck.preparation = b;
                    if (StopSignals::requested()) throw interrupted();
                    checkpoint_when_due();
                },
                &cached, from ? &*from : nullptr, &ck.bed_steps_loaded);
        } catch (const WriteFailure& e) {
            if (!has_checkpoint(dir)) throw;
            throw write_failure_keeping_checkpoint(e, dir, resume);
        } catch (const RuntimeFailure& e) {
            if (!has_checkpoint(dir)) throw;
            throw failure_keeping_checkpoint(e, dir, " (of the settling bed)");
        }
        pr->done(bed_done_note(ck.bed, cached));
    }
    if (preparing) {
        ck.phase = "bed";
        try {
            save();
        } catch (const WriteFailure& e) {
            if (has_checkpoint(dir)) throw write_failure_keeping_checkpoint(e, dir, resume);
            remove_checkpoint(dir);  // the first checkpoint: nothing of it is on the disk
            throw WriteFailure(std::string(e.what()) +
                               "\n  no checkpoint could be kept: the run starts over once the "
                               "cause is fixed");
        }
    }
    const dem::BedReport& bed = ck.bed;
    if (StopSignals::requested()) throw interrupted();

    const std::int64_t steps_before = s.step;
    if (sc.kind == "penetration") {
        const auto pr = progress_for(g, "penetration");
        dem::PenetrationHooks hooks;
        hooks.sample = [&](const dem::PenetrationSample& p) {
            Series& series = ck.series;
            series.step.push_back(p.step);
            series.time.push_back(p.time);
            series.tip_z.push_back(p.tip_z);
            series.tip_depth.push_back(p.tip_depth);
            series.force_x.push_back(p.force.x);
            series.force_y.push_back(p.force.y);
            series.force_z.push_back(p.force.z);
            series.kinetic_energy.push_back(p.kinetic_energy);
            series.contact_count.push_back(p.contacts);
            series.max_overlap.push_back(p.max_overlap);
        };
        hooks.frame = [&](const dem::System& sys, double) {
            save_checkpoint_frame(dir, ck.frames, frame_of(sys, bed.surface_z, sc.outputs));
            ++ck.frames;
        };
        hooks.progress = [&](double f) {
            pr->update(f, fmt::format("z_p = {:.2f} mm, F_z = {:.3g} N",
                                      1e3 * (bed.surface_z - s.cone.tip_z), s.last.cone_force.z));
        };
        clock.restart();
        hooks.keep_going = [&](const dem::System&) {
            if (StopSignals::requested()) return false;
            checkpoint_when_due();
            return true;
        };
        bool finished = false;
        try {
            if (ck.phase == "bed") {
                ck.penetration = dem::begin_penetration(s, sc, bed, hooks);
                ck.phase = "penetration";
            }
            finished = dem::continue_penetration(s, sc, bed, ck.penetration, hooks);
        } catch (const WriteFailure& e) {
            throw write_failure_keeping_checkpoint(e, dir, resume);
        } catch (const RuntimeFailure& e) {
            throw failure_keeping_checkpoint(e, dir);
        }
        if (!finished) throw interrupted();
        pr->done(fmt::format("z_p = {:.2f} mm, F_z = {:.3g} N",
                             1e3 * (bed.surface_z - s.cone.tip_z), s.last.cone_force.z));
    }
    const double wall = wall_before + seconds_since(t0);
    // The finished state is saved first, so that a run file the disk refuses costs a resume no
    // simulation; the checkpoint goes only once the run file is on the disk.
    try {
        save();
        write_run_file(out_path, dir, sc, s, ck, t_r, threads, wall);
    } catch (const WriteFailure& e) {
        throw write_failure_keeping_checkpoint(e, dir, resume);
    }
    remove_checkpoint(dir);

    SimulateResult r;
    r.run_path = out_path;
    r.grains = bed.grains;
    // The steps this run simulated, in all its sessions: the bed's settling (none for the
    // parts loaded from the bed cache) and the push. The engine's step counter also counts a
    // cached bed's steps, which would overstate the throughput against the wall time.
    const std::int64_t push_steps = sc.kind == "penetration" ? ck.penetration.steps_done : 0;
    r.steps = bed.preparation.steps + bed.relaxation.steps - ck.bed_steps_loaded + push_steps;
    r.wall_s = wall;
    r.psi_bulk = bed.psi_bulk;
    r.surface_z = bed.surface_z;
    r.particle_steps_per_s = static_cast<double>(s.particles.size()) * r.steps / wall;
    if (!g.quiet)
        fmt::print(stderr,
                   "conepen: wrote {} ({} grains, {} steps of which {} penetration{}, "
                   "{}, {:.3g} particle-steps/s)\n",
                   out_path, r.grains, r.steps, push_steps,
                   resumed && s.step - steps_before < push_steps
                       ? fmt::format(" ({} in this session)", s.step - steps_before)
                       : "",
                   format_duration(wall), r.particle_steps_per_s);
    return r;
}

}  // namespace

}  // namespace conepen::study
