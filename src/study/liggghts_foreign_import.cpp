#include "study/liggghts_foreign_import.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "core/error.hpp"
#include "core/time_step.hpp"
#include "io/bed_file.hpp"
#include "io/grains_source_record.hpp"
#include "io/liggghts_dump.hpp"
#include "io/liggghts_import.hpp"
#include "study/given_bed.hpp"
#include "study/run_output.hpp"

namespace conepen::study {

namespace fs = std::filesystem;

namespace {

// Every timestep of every dump, ordered by timestep; two of one timestep are refused.
std::vector<BedFile> read_timesteps(const std::vector<std::string>& dumps, double dt) {
    std::vector<BedFile> out;
    for (const std::string& path : dumps)
        for (DumpSnapshot& s : read_liggghts_dump(path, {.dt = dt, .require_motion = false}))
            out.push_back(bed_file_of(std::move(s), path));
    std::stable_sort(out.begin(), out.end(), [](const BedFile& a, const BedFile& b) {
        return a.grains.step < b.grains.step;
    });
    for (std::size_t k = 1; k < out.size(); ++k)
        if (out[k].grains.step == out[k - 1].grains.step)
            throw InputError(
                {out[k].source.file, 0, ""}, fmt::format("timestep {}", out[k].grains.step),
                fmt::format("two dumps of one timestep (the other in {})", out[k - 1].source.file),
                "each timestep once");
    return out;
}

void check_same_grains(const BedFile& bed, const BedFile& f) {
    const std::string where = fmt::format("timestep {}", f.grains.step);
    if (f.grains.size() != bed.grains.size())
        throw InputError({f.source.file, 0, ""},
                         fmt::format("{}: {} grains", where, f.grains.size()),
                         "the dump holds another number of grains than the bed (the earliest "
                         "timestep)",
                         fmt::format("{} grains, as at timestep {} in {}", bed.grains.size(),
                                     bed.grains.step, bed.source.file));
    if (f.grains.id != bed.grains.id) {
        std::size_t k = 0;
        while (f.grains.id[k] == bed.grains.id[k]) ++k;
        throw InputError(
            {f.source.file, f.line.empty() ? 0 : f.line[k], ""},
            fmt::format("{}: id {}", where, f.grains.id[k]),
            "the dump holds other grain ids than the bed",
            fmt::format("the ids of timestep {} in {}", bed.grains.step, bed.source.file));
    }
}

}  // namespace

ForeignImportReport import_foreign_liggghts_run(const ForeignImport& in,
                                                const std::string& out_path) {
    const Scene sc = load_scene(in.scene_path);
    if (sc.kind != "penetration")
        throw InputError({in.scene_path, 0, "kind"}, sc.kind, "an import needs the scene's cone",
                         "kind = \"penetration\"");
    const double t_r = scene_rayleigh_time(sc);
    const double dt = in.dt.value_or(resolved_dt(sc.numerics, t_r));
    if (!(dt > 0 && std::isfinite(dt)))
        throw InputError({"", 0, "--dt"}, fmt::format("{:g}", dt), "not a time step", "> 0 s");
    if (in.dumps.empty())
        throw InputError({"", 0, "--dump"}, "", "no dump given", "one or more dump files");

    std::vector<BedFile> steps = read_timesteps(in.dumps, dt);
    const BedFile& bed = steps.front();
    if (bed.grains.size() == 0)
        throw InputError({bed.source.file, 0, ""}, "0 grains", "the bed dump holds no grains",
                         "the settled bed's grains");
    for (const BedFile& f : steps) check_same_grains(bed, f);

    Frame bed_frame = bed.grains;
    bed_frame.position = positions_in_box(bed, sc);
    ScalarTable bed_scalars = imported_bed_scalars(bed_frame, sc, 0.0, {}, dt);
    bed_scalars.erase("surface_z_deck");
    const double z_s = bed_scalars.at("surface_z").value;
    const double tip0 = in.tip_start_z.value_or(z_s + sc.intruder.start_gap);
    const double v = sc.intruder.speed;
    const std::int64_t step0 = bed.grains.step;
    const auto tip_z_at = [&](std::int64_t step) { return tip0 - v * dt * (step - step0); };

    const ConeForceTrace tr = read_liggghts_force(in.force_file, in.force_columns);
    if (tr.size() == 0)
        throw InputError({in.force_file, 0, ""}, "", "the force file holds no samples",
                         "one line per sample");
    Series s;
    for (std::size_t i = 0; i < tr.size(); ++i) {
        const std::int64_t step = tr.step.empty() ? std::llround(tr.time[i] / dt) : tr.step[i];
        if (step < step0)
            throw InputError({in.force_file, 0, "step"}, std::to_string(step),
                             "a force sample before the bed's timestep (the push starts there)",
                             fmt::format(">= {} (the earliest dump, {})", step0, bed.source.file));
        if (!s.step.empty() && step <= s.step.back())
            throw InputError({in.force_file, 0, "time"}, fmt::format("{:g} s", tr.time[i]),
                             "times do not increase by at least one step", "increasing times");
        s.step.push_back(step);
        s.time.push_back(tr.time.empty() ? dt * step : tr.time[i]);
        s.tip_z.push_back(tip_z_at(step));
        s.tip_depth.push_back(z_s - tip_z_at(step));
        s.force_x.push_back(tr.force_x[i]);
        s.force_y.push_back(tr.force_y[i]);
        s.force_z.push_back(tr.force_z[i]);
        s.kinetic_energy.push_back(tr.kinetic_energy.empty() ? std::nan("") : tr.kinetic_energy[i]);
        s.contact_count.push_back(tr.contacts.empty() ? -1 : tr.contacts[i]);
    }

    ForeignImportReport rep;
    rep.grains = static_cast<std::int64_t>(bed.grains.size());
    rep.bed_step = step0;
    rep.samples = s.size();
    rep.surface_z = z_s;
    rep.psi_bulk = bed_scalars.at("psi_bulk").value;
    rep.dt = dt;
    rep.tip_start_z = tip0;
    rep.velocity = bed.source.velocity;
    rep.angular_velocity = bed.source.angular_velocity;

    const fs::path out(out_path);
    if (out.has_parent_path()) fs::create_directories(out.parent_path());
    RunWriter w(out_path);  // in memory until finish()
    ScalarTable scene = scene_scalars(sc, dt, t_r);
    w.write_scene(sc.source_text, sc.resolved_toml, scene);
    w.write_group_scalars("bed", bed_scalars);
    write_grains_source(w.file(), bed.source);
    w.write_series(s);
    for (const BedFile& f : steps) {
        Frame frame = f.grains;
        frame.position = positions_in_box(f, sc);
        if (!std::isfinite(frame.time)) frame.time = dt * frame.step;
        frame.tip_z = tip_z_at(frame.step);
        frame.tip_depth = z_s - frame.tip_z;
        w.write_frame(frame);
        ++rep.frames;
    }
    Provenance p = provenance_now(1, 0.0);
    p.compiler =
        "LIGGGHTS (a run conepen did not write); imported by conepen built with " + p.compiler;
    p.host = "LIGGGHTS run of " + in.force_file + "; imported on " + p.host;
    w.write_provenance(p);
    w.finish();
    return rep;
}

}  // namespace conepen::study
