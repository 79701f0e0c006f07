#include "io/run_analysis.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include "core/error.hpp"
#include "core/machine_info.hpp"
#include "io/h5.hpp"
#include "io/long_names.hpp"
#include "io/run_file.hpp"

namespace conepen {

namespace fs = std::filesystem;

namespace {

std::string eps_name(double eps) { return fmt::format("eps_{:g}", eps); }

// ------------------------------------------------------------------------------------ write
void write_optional(hid_t g, const std::string& name, const std::optional<double>& v,
                    const char* units) {
    if (v) h5::write_scalar(g, name, *v, units);
}

// A count or a flag, held as a double by the records: an integer dataset in the file.
void write_count(hid_t g, const std::string& name, double n) {
    h5::write_scalar(g, name, static_cast<std::int64_t>(std::llround(n)), "1");
}

void write_boundary(hid_t loc, const std::string& path, const std::vector<double>& r,
                    const std::vector<double>& z, const std::string& file) {
    if (r.size() != z.size())
        throw InputError({file, 0, "/analysis/" + path + "/boundary"},
                         fmt::format("{} r and {} z values", r.size(), z.size()),
                         "a boundary's r and z' differ in length", "equal lengths");
    std::vector<double> rz;
    rz.reserve(2 * r.size());
    for (std::size_t k = 0; k < r.size(); ++k) rz.insert(rz.end(), {r[k], z[k]});
    h5::write_doubles(loc, "boundary", rz, 2, "m");
}

void write_sz(hid_t loc, const std::string& path, const StagnantZoneRecord& s,
              const std::string& file) {
    if (s.boundary_r.size() != s.boundary_z.size())
        throw InputError(
            {file, 0, "/analysis/" + path + "/boundary"},
            fmt::format("{} r and {} z values", s.boundary_r.size(), s.boundary_z.size()),
            "the SZ boundary's r and z' differ in length", "equal lengths");
    h5::Handle g = h5::create_group(loc, path);
    const hid_t id = g.get();
    h5::write_scalar(id, "eps", s.eps, "1");
    write_count(id, "found", s.found ? 1 : 0);
    write_count(id, "grains", s.grains);
    h5::write_scalar(id, "depth", s.depth, "m");
    h5::write_scalar(id, "max_radius", s.max_radius, "m");
    h5::write_scalar(id, "volume", s.volume, "m^3");
    h5::write_scalar(id, "grain_volume", s.grain_volume, "m^3");
    h5::write_scalar(id, "beta_meas", s.beta_meas, "rad");
    h5::write_doubles(id, "beta_ci", {s.beta_ci_lo, s.beta_ci_hi}, 1, "rad");
    write_count(id, "beta_points", s.beta_points);
    write_boundary(id, path, s.boundary_r, s.boundary_z, file);
    h5::write_attr(id, "status", s.status);
    h5::write_attr(id, "region_status", s.region_status);
    h5::write_attr(id, "beta_fit_status", s.beta_fit_status);
}

void write_rigid(hid_t loc, const RigidZoneRecord& z, const AnalysisGridRecord& grid,
                 const std::string& file) {
    h5::Handle g = h5::create_group(loc, "rigid_zone");
    const hid_t id = g.get();
    h5::write_scalar(id, "top_z", z.top_z, "m");
    h5::write_doubles(id, "zone_velocity", {z.zone_v_r, z.zone_v_z}, 1, "m/s");
    h5::write_scalar(id, "slip", z.slip, "1");
    if (z.shear_rate.size() != grid.cells())
        throw InputError({file, 0, "/analysis/rigid_zone/shear_rate"},
                         fmt::format("{} values", z.shear_rate.size()),
                         fmt::format("the axisymmetric grid is {} x {} cells", grid.nu, grid.nz),
                         "nu x nz values");
    h5::write_doubles(id, "shear_rate", z.shear_rate, grid.nu > 0 ? grid.nu : 1, "1/s", true);
    for (const auto& [name, b] :
         {std::pair{"half_jump", &z.half_jump}, std::pair{"shear_ridge", &z.shear_ridge}}) {
        h5::Handle d = h5::create_group(id, name);
        h5::write_scalar(d.get(), "beta_meas", b->beta_meas, "rad");
        h5::write_doubles(d.get(), "beta_ci", {b->beta_ci_lo, b->beta_ci_hi}, 1, "rad");
        write_count(d.get(), "beta_points", b->beta_points);
        write_count(d.get(), "zone", b->zone ? 1 : 0);
        write_boundary(d.get(), std::string("rigid_zone/") + name, b->boundary_r, b->boundary_z,
                       file);
        h5::write_attr(d.get(), "status", b->status);
        h5::write_attr(d.get(), "beta_fit_status", b->beta_fit_status);
    }
}

void write_grid(hid_t loc, const std::string& path, const AnalysisGridRecord& grid,
                const std::string& file) {
    h5::Handle g = h5::create_group(loc, path);
    const hid_t id = g.get();
    h5::write_doubles(id, "origin", {grid.origin_u, grid.origin_z}, 1, "m");
    h5::write_scalar(id, "spacing", grid.spacing, "m");
    h5::write_ints(id, "shape", {grid.nu, grid.nz}, "1");
    const std::pair<const char*, const std::vector<double>*> channels[] = {
        {"v_u", &grid.v_u},
        {"v_z", &grid.v_z},
        {"v_z_rel", &grid.v_z_rel},
        {"speed_rel", &grid.speed_rel},
        {"samples", &grid.samples}};
    for (const auto& [name, values] : channels) {
        if (grid.nu < 0 || grid.nz < 0 || values->size() != grid.cells())
            throw InputError({file, 0, "/analysis/" + path + "/" + name},
                             fmt::format("{} values", values->size()),
                             fmt::format("the grid is {} x {} cells", grid.nu, grid.nz),
                             "nu x nz values");
        h5::write_doubles(id, name, *values, grid.nu > 0 ? grid.nu : 1,
                          std::string(name) == "samples" ? "1" : "m/s", true);
    }
    h5::write_attr(id, "section", grid.section);
    h5::write_attr(id, "u_name", grid.u_name);
    h5::write_attr(id, "status", grid.status);
    h5::write_attr(id, "frames", static_cast<std::int64_t>(grid.frames));
    h5::write_attr(id, "coarse_graining_m", grid.coarse_graining);
}

void write_analysis_group(hid_t file, const RunAnalysis& a, const std::string& path) {
    {
        if (h5::exists(file, "analysis") && H5Ldelete(file, "analysis", H5P_DEFAULT) < 0)
            throw RuntimeFailure("cannot remove the old /analysis of " + path);
    }
    h5::Handle g = h5::create_group(file, "analysis");
    const hid_t id = g.get();
    h5::write_attr(id, "format_version", static_cast<std::int64_t>(kAnalysisFormatVersion));
    h5::write_attr(id, "created", utc_timestamp());
    h5::write_attr(id, "last_frame", a.last_frame);
    h5::write_scalar(id, "theta", a.theta, "rad");
    h5::write_scalar(id, "mean_diameter", a.mean_diameter, "m");
    h5::write_scalar(id, "cone_velocity_z", a.cone_velocity_z, "m/s");
    write_optional(id, "phi_paper", a.phi_paper, "rad");
    write_optional(id, "phi_measured", a.phi_measured, "rad");
    write_optional(id, "beta_pred_paper", a.beta_pred_paper, "rad");
    write_optional(id, "beta_pred_measured", a.beta_pred_measured, "rad");
    {
        h5::Handle w = h5::create_group(id, "window");
        write_count(w.get(), "frames", a.frames);
        h5::write_scalar(w.get(), "time_first", a.time_first, "s");
        h5::write_scalar(w.get(), "time_last", a.time_last, "s");
        h5::write_scalar(w.get(), "tip_travel", a.tip_travel, "m");
        h5::write_scalar(w.get(), "tip_z", a.tip_z, "m");
        h5::write_scalar(w.get(), "tip_depth", a.tip_depth, "m");
    }
    if (a.settings) {
        h5::Handle s = h5::create_group(id, "settings");
        h5::write_scalar(s.get(), "slab_half_width", a.settings->slab_half_width, "m");
        h5::write_scalar(s.get(), "eps", a.settings->eps, "1");
        h5::write_scalar(s.get(), "window_travel", a.settings->window_travel, "m");
    }
    if (a.sz_pred) {
        h5::Handle p = h5::create_group(id, "sz_pred");
        write_count(p.get(), "expected", a.sz_pred->expected ? 1 : 0);
        h5::write_scalar(p.get(), "beta", a.sz_pred->beta, "rad");
        h5::write_scalar(p.get(), "base_radius", a.sz_pred->base_radius, "m");
        h5::write_scalar(p.get(), "base_z", a.sz_pred->base_z, "m");
        h5::write_scalar(p.get(), "apex_z", a.sz_pred->apex_z, "m");
    }
    write_sz(id, "sz", a.sz, path);
    for (const StagnantZoneRecord& s : a.by_eps) write_sz(id, "by_eps/" + eps_name(s.eps), s, path);
    if (a.face_layer) {
        h5::Handle f = h5::create_group(id, "face_layer");
        write_count(f.get(), "grains", a.face_layer->grains);
        h5::write_scalar(f.get(), "speed_min", a.face_layer->speed_min, "1");
        h5::write_scalar(f.get(), "speed_q25", a.face_layer->speed_q25, "1");
        h5::write_scalar(f.get(), "speed_median", a.face_layer->speed_median, "1");
    }
    if (a.rigid_zone) write_rigid(id, *a.rigid_zone, a.axisymmetric, path);
    write_grid(id, "grids/slab", a.slab, path);
    write_grid(id, "grids/axisymmetric", a.axisymmetric, path);
}

// ------------------------------------------------------------------------------------- read
double scalar(hid_t g, const std::string& name) { return h5::read_doubles(g, name).at(0); }

std::optional<double> optional_scalar(hid_t g, const std::string& name) {
    if (!h5::exists(g, name)) return std::nullopt;
    return scalar(g, name);
}

void read_boundary(hid_t loc, std::vector<double>& r, std::vector<double>& z) {
    const std::vector<double> rz = h5::read_doubles(loc, "boundary");
    for (std::size_t k = 0; k + 1 < rz.size(); k += 2) {
        r.push_back(rz[k]);
        z.push_back(rz[k + 1]);
    }
}

StagnantZoneRecord read_sz(hid_t loc, const std::string& path) {
    h5::Handle g = h5::open_group(loc, path);
    const hid_t id = g.get();
    StagnantZoneRecord s;
    s.eps = scalar(id, "eps");
    s.found = scalar(id, "found") != 0.0;
    s.grains = scalar(id, "grains");
    s.depth = scalar(id, "depth");
    s.max_radius = scalar(id, "max_radius");
    s.volume = scalar(id, "volume");
    s.grain_volume = optional_scalar(id, "grain_volume").value_or(std::nan(""));
    s.beta_meas = scalar(id, "beta_meas");
    const std::vector<double> ci = h5::read_doubles(id, "beta_ci");
    if (ci.size() == 2) {
        s.beta_ci_lo = ci[0];
        s.beta_ci_hi = ci[1];
    }
    s.beta_points = scalar(id, "beta_points");
    read_boundary(id, s.boundary_r, s.boundary_z);
    s.status = h5::read_attr_string(id, "status");
    s.region_status = h5::read_attr_string(id, "region_status");
    s.beta_fit_status = h5::read_attr_string(id, "beta_fit_status");
    return s;
}

RigidZoneRecord read_rigid(hid_t loc, std::size_t cells, const std::string& file) {
    h5::Handle g = h5::open_group(loc, "rigid_zone");
    const hid_t id = g.get();
    RigidZoneRecord z;
    z.top_z = scalar(id, "top_z");
    const std::vector<double> v = h5::read_doubles(id, "zone_velocity");
    if (v.size() != 2)
        throw InputError({file, 0, "/analysis/rigid_zone/zone_velocity"},
                         fmt::format("{} values", v.size()), "v_r and v_z", "2 values");
    z.zone_v_r = v[0];
    z.zone_v_z = v[1];
    z.slip = scalar(id, "slip");
    z.shear_rate = h5::read_doubles(id, "shear_rate");
    if (z.shear_rate.size() != cells)
        throw InputError({file, 0, "/analysis/rigid_zone/shear_rate"},
                         fmt::format("{} values", z.shear_rate.size()),
                         "one per cell of grids/axisymmetric", fmt::format("{} values", cells));
    for (const auto& [name, b] :
         {std::pair{"half_jump", &z.half_jump}, std::pair{"shear_ridge", &z.shear_ridge}}) {
        h5::Handle d = h5::open_group(id, name);
        b->beta_meas = scalar(d.get(), "beta_meas");
        const std::vector<double> ci = h5::read_doubles(d.get(), "beta_ci");
        if (ci.size() == 2) {
            b->beta_ci_lo = ci[0];
            b->beta_ci_hi = ci[1];
        }
        b->beta_points = scalar(d.get(), "beta_points");
        b->zone = scalar(d.get(), "zone") != 0.0;
        read_boundary(d.get(), b->boundary_r, b->boundary_z);
        b->status = h5::read_attr_string(d.get(), "status");
        b->beta_fit_status = h5::read_attr_string(d.get(), "beta_fit_status");
    }
    return z;
}

AnalysisGridRecord read_grid(hid_t loc, const std::string& path, const std::string& file) {
    h5::Handle g = h5::open_group(loc, path);
    const hid_t id = g.get();
    AnalysisGridRecord grid;
    const std::vector<double> origin = h5::read_doubles(id, "origin");
    const std::vector<std::int64_t> shape = h5::read_ints(id, "shape");
    if (origin.size() != 2 || shape.size() != 2)
        throw InputError({file, 0, "/analysis/" + path}, "",
                         "origin and shape must hold two values each");
    grid.origin_u = origin[0];
    grid.origin_z = origin[1];
    grid.spacing = scalar(id, "spacing");
    grid.nu = static_cast<int>(shape[0]);
    grid.nz = static_cast<int>(shape[1]);
    grid.v_u = h5::read_doubles(id, "v_u");
    grid.v_z = h5::read_doubles(id, "v_z");
    grid.v_z_rel = h5::read_doubles(id, "v_z_rel");
    grid.speed_rel = h5::read_doubles(id, "speed_rel");
    grid.samples = h5::read_doubles(id, "samples");
    for (const auto* v : {&grid.v_u, &grid.v_z, &grid.v_z_rel, &grid.speed_rel, &grid.samples})
        if (v->size() != grid.cells())
            throw InputError({file, 0, "/analysis/" + path}, fmt::format("{} values", v->size()),
                             fmt::format("the grid is {} x {} cells", grid.nu, grid.nz));
    grid.section = h5::read_attr_string(id, "section");
    grid.u_name = h5::read_attr_string(id, "u_name");
    grid.status = h5::read_attr_string(id, "status");
    grid.frames = static_cast<int>(h5::read_attr_int(id, "frames"));
    grid.coarse_graining = h5::read_attr_double(id, "coarse_graining_m");
    return grid;
}

h5::Handle open_read_only(const std::string& run_path) {
    RunReader check(run_path, /*allow_incomplete=*/true);  // existence, HDF5, conepen format
    return h5::open_read_only(run_path);
}

}  // namespace

std::vector<FrameStamp> frame_stamps(const std::string& run_path) {
    h5::Handle f = open_read_only(run_path);
    std::vector<FrameStamp> out;
    if (!h5::exists(f.get(), "frames")) return out;
    h5::Handle frames = h5::open_group(f.get(), "frames");
    for (const std::string& name : h5::list(frames.get())) {
        h5::Handle g = h5::open_group(frames.get(), name);
        FrameStamp s;
        s.name = name;
        s.step = h5::read_attr_int(g.get(), "step");
        s.time = h5::read_attr_double(g.get(), "time");
        s.tip_z = h5::read_attr_double(g.get(), "tip_z");
        s.tip_depth = h5::read_attr_double(g.get(), "tip_depth");
        out.push_back(std::move(s));
    }
    return out;
}

void write_run_analysis(const std::string& run_path, const RunAnalysis& analysis) {
    {
        // InputError unless a complete conepen run, every checksum intact: a corrupted file is
        // never opened for change (nor its damage copied into the new file).
        RunReader complete(run_path);
        complete.verify();
    }
    // The run's copy in memory gets the new /analysis; the copy then replaces the run file
    // atomically (a full disk leaves the run file as it was).
    h5::MemoryFile f = h5::MemoryFile::copy_of(run_path);
    write_analysis_group(f.get(), analysis, run_path);
    describe_datasets(f.get());
    f.commit_to(run_path);
}

std::optional<RunAnalysis> read_run_analysis(const std::string& run_path) {
    h5::Handle f = open_read_only(run_path);
    if (!h5::exists(f.get(), "analysis")) return std::nullopt;
    h5::Handle g = h5::open_group(f.get(), "analysis");
    const hid_t id = g.get();
    const std::int64_t version = h5::read_attr_int(id, "format_version");
    if (version > kAnalysisFormatVersion)
        throw InputError({run_path, 0, "/analysis"}, std::to_string(version),
                         "the analysis format is newer than this conepen",
                         fmt::format("format_version <= {}", kAnalysisFormatVersion));
    RunAnalysis a;
    a.last_frame = h5::read_attr_string(id, "last_frame");
    a.theta = scalar(id, "theta");
    a.mean_diameter = scalar(id, "mean_diameter");
    a.cone_velocity_z = scalar(id, "cone_velocity_z");
    a.phi_paper = optional_scalar(id, "phi_paper");
    a.phi_measured = optional_scalar(id, "phi_measured");
    a.beta_pred_paper = optional_scalar(id, "beta_pred_paper");
    a.beta_pred_measured = optional_scalar(id, "beta_pred_measured");
    {
        h5::Handle w = h5::open_group(id, "window");
        a.frames = static_cast<int>(scalar(w.get(), "frames"));
        a.time_first = scalar(w.get(), "time_first");
        a.time_last = scalar(w.get(), "time_last");
        a.tip_travel = scalar(w.get(), "tip_travel");
        a.tip_z = scalar(w.get(), "tip_z");
        a.tip_depth = scalar(w.get(), "tip_depth");
    }
    a.sz = read_sz(id, "sz");
    if (h5::exists(id, "by_eps")) {
        h5::Handle b = h5::open_group(id, "by_eps");
        for (const std::string& name : h5::list(b.get()))
            a.by_eps.push_back(read_sz(b.get(), name));
        std::sort(
            a.by_eps.begin(), a.by_eps.end(),
            [](const StagnantZoneRecord& x, const StagnantZoneRecord& y) { return x.eps < y.eps; });
    }
    if (h5::exists(id, "face_layer")) {
        h5::Handle f = h5::open_group(id, "face_layer");
        a.face_layer =
            FaceLayerRecord{scalar(f.get(), "grains"), scalar(f.get(), "speed_min"),
                            scalar(f.get(), "speed_q25"), scalar(f.get(), "speed_median")};
    }
    if (h5::exists(id, "settings")) {
        h5::Handle s = h5::open_group(id, "settings");
        a.settings =
            AnalysisSettingsRecord{scalar(s.get(), "slab_half_width"), scalar(s.get(), "eps"),
                                   scalar(s.get(), "window_travel")};
    }
    if (h5::exists(id, "sz_pred")) {
        h5::Handle p = h5::open_group(id, "sz_pred");
        a.sz_pred = PredictedSzRecord{scalar(p.get(), "expected") != 0.0, scalar(p.get(), "beta"),
                                      scalar(p.get(), "base_radius"), scalar(p.get(), "base_z"),
                                      scalar(p.get(), "apex_z")};
    }
    a.slab = read_grid(id, "grids/slab", run_path);
    a.axisymmetric = read_grid(id, "grids/axisymmetric", run_path);
    if (h5::exists(id, "rigid_zone"))
        a.rigid_zone = read_rigid(id, a.axisymmetric.cells(), run_path);
    return a;
}

}  // namespace conepen
