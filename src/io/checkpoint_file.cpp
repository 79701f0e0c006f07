#include "io/checkpoint_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <functional>

#include "core/error.hpp"
#include "io/engine_state.hpp"
#include "io/h5.hpp"

namespace conepen {

namespace fs = std::filesystem;

namespace {

const char* kStateName = "state.h5";

// Builds an HDF5 file through `fill` in memory and writes it to path atomically: readers see
// the old file or the new one, never a half-written one, and a full disk leaves the old one.
void write_atomically(const std::string& path, const std::function<void(hid_t)>& fill) {
    h5::MemoryFile f;
    fill(f.get());
    f.commit_to(path);
}

h5::Handle open_checked(const std::string& path) {
    const InputLocation where{path, 0, ""};
    if (!fs::exists(path)) throw InputError(where, "", "checkpoint file not found");
    if (H5Fis_hdf5(path.c_str()) <= 0)
        throw InputError(where, "", "not an HDF5 file (truncated, corrupted or another format)");
    return h5::open_read_only(path);
}

void write_bed(hid_t g, const dem::BedReport& b) {
    h5::write_attr(g, "grains", b.grains);
    h5::write_attr(g, "mean_diameter", b.mean_diameter);
    h5::write_attr(g, "surface_z", b.surface_z);
    h5::write_attr(g, "psi_bulk", b.psi_bulk);
    h5::write_attr(g, "axis_x", b.axis_x);
    h5::write_attr(g, "axis_y", b.axis_y);
    write_settle(g, "preparation", b.preparation);
    write_settle(g, "relaxation", b.relaxation);
    if (const auto& src = b.source) {  // a given bed: where it came from
        h5::write_attr(g, "source_file", src->file);
        h5::write_attr(g, "source_format", src->format);
        h5::write_attr(g, "source_bytes", src->bytes);
        h5::write_attr(g, "source_checksum", src->checksum);
        h5::write_attr(g, "source_step", src->step);
        h5::write_attr(g, "source_velocity", std::int64_t{src->velocity});
        h5::write_attr(g, "source_angular_velocity", std::int64_t{src->angular_velocity});
    }
}
dem::BedReport read_bed(hid_t g) {
    dem::BedReport b;
    b.grains = h5::read_attr_int(g, "grains");
    b.mean_diameter = h5::read_attr_double(g, "mean_diameter");
    b.surface_z = h5::read_attr_double(g, "surface_z");
    b.psi_bulk = h5::read_attr_double(g, "psi_bulk");
    b.axis_x = h5::read_attr_double(g, "axis_x");
    b.axis_y = h5::read_attr_double(g, "axis_y");
    b.preparation = read_settle(g, "preparation");
    b.relaxation = read_settle(g, "relaxation");
    if (h5::has_attr(g, "source_file")) {
        GrainsSource src;
        src.file = h5::read_attr_string(g, "source_file");
        src.format = h5::read_attr_string(g, "source_format");
        src.bytes = h5::read_attr_int(g, "source_bytes");
        src.checksum = h5::read_attr_string(g, "source_checksum");
        src.step = h5::read_attr_int(g, "source_step");
        src.velocity = h5::read_attr_int(g, "source_velocity") != 0;
        src.angular_velocity = h5::read_attr_int(g, "source_angular_velocity") != 0;
        b.source = src;
    }
    return b;
}

void write_penetration(hid_t g, const dem::PenetrationState& p) {
    h5::write_attr(g, "start_tip_z", p.start_tip_z);
    h5::write_attr(g, "final_depth", p.final_depth);
    h5::write_attr(g, "start_time", p.start_time);
    h5::write_attr(g, "total_steps", p.total_steps);
    h5::write_attr(g, "steps_done", p.steps_done);
    h5::write_attr(g, "next_frame", p.next_frame);
    h5::write_attr(g, "next_time", p.next_time);
    h5::write_attr(g, "overlap_since_sample", p.overlap_since_sample);
    h5::write_attr(g, "frozen_grains", p.frozen_grains);
    h5::write_attr(g, "released_grains", p.released_grains);
    h5::write_attr(g, "sleep_checks", p.sleep_checks);
    h5::write_attr(g, "asleep_share_sum", p.asleep_share_sum);
}
dem::PenetrationState read_penetration(hid_t g) {
    dem::PenetrationState p;
    p.start_tip_z = h5::read_attr_double(g, "start_tip_z");
    p.final_depth = h5::read_attr_double(g, "final_depth");
    p.start_time = h5::read_attr_double(g, "start_time");
    p.total_steps = h5::read_attr_int(g, "total_steps");
    p.steps_done = h5::read_attr_int(g, "steps_done");
    p.next_frame = h5::read_attr_int(g, "next_frame");
    p.next_time = h5::read_attr_int(g, "next_time");
    p.overlap_since_sample = h5::read_attr_double(g, "overlap_since_sample");
    p.frozen_grains = h5::read_attr_int(g, "frozen_grains");
    p.released_grains = h5::read_attr_int(g, "released_grains");
    p.sleep_checks = h5::read_attr_int(g, "sleep_checks");
    p.asleep_share_sum = h5::read_attr_double(g, "asleep_share_sum");
    return p;
}

void write_preparation(hid_t g, const dem::BedPreparationState& b) {
    h5::write_attr(g, "stage", std::string(dem::bed_stage_name(b.stage)));
    h5::write_attr(g, "start_time", b.settle.start_time);
    h5::write_attr(g, "min_time", b.settle.min_time);
    write_settle(g, "settle", b.settle.result);
    write_settle(g, "deposition", b.deposition);
}
dem::BedPreparationState read_preparation(hid_t g, const std::string& path) {
    dem::BedPreparationState b;
    const std::string stage = h5::read_attr_string(g, "stage");
    if (stage != "deposition" && stage != "relaxation")
        throw InputError({path, 0, "preparation/stage"}, stage, "unknown bed preparation stage",
                         "deposition or relaxation");
    b.stage = stage == "deposition" ? dem::BedStage::deposition : dem::BedStage::relaxation;
    b.settle.start_time = h5::read_attr_double(g, "start_time");
    b.settle.min_time = h5::read_attr_double(g, "min_time");
    b.settle.result = read_settle(g, "settle");
    b.deposition = read_settle(g, "deposition");
    return b;
}

void write_sandpile_state(hid_t g, const dem::SandpileState& st) {
    const dem::SandpileReport& r = st.report;
    h5::write_attr(g, "settling", static_cast<std::int64_t>(st.settling));
    h5::write_attr(g, "pour_start", st.pour_start);
    h5::write_attr(g, "settle_start", st.settle_start);
    h5::write_attr(g, "inlet_z", st.inlet_z);
    h5::write_string(g, "inlet_rng", st.inlet_rng);
    h5::write_attr(g, "base_grains", r.base_grains);
    h5::write_attr(g, "poured", r.poured);
    h5::write_attr(g, "steps", r.steps);
    h5::write_attr(g, "moving_particle_steps", r.moving_particle_steps);
    h5::write_attr(g, "dt", r.dt);
    h5::write_attr(g, "pour_time", r.pour_time);
    h5::write_attr(g, "settle_time", r.settle_time);
    h5::write_attr(g, "kinetic_energy_per_grain", r.kinetic_energy_per_grain);
    h5::write_attr(g, "settled", static_cast<std::int64_t>(r.settled));
    h5::write_attr(g, "base_z", r.base_z);
    h5::write_attr(g, "centre_x", r.centre_x);
    h5::write_attr(g, "centre_y", r.centre_y);
    h5::write_attr(g, "max_toe_radius", r.max_toe_radius);
    h5::write_attr(g, "sleep_checks", r.sleep_checks);
    h5::write_attr(g, "asleep_share_sum", r.asleep_share_sum);
}
dem::SandpileState read_sandpile_state(hid_t g) {
    dem::SandpileState st;
    dem::SandpileReport& r = st.report;
    st.settling = h5::read_attr_int(g, "settling") != 0;
    st.pour_start = h5::read_attr_double(g, "pour_start");
    st.settle_start = h5::read_attr_double(g, "settle_start");
    st.inlet_z = h5::read_attr_double(g, "inlet_z");
    st.inlet_rng = h5::read_string(g, "inlet_rng");
    r.base_grains = h5::read_attr_int(g, "base_grains");
    r.poured = h5::read_attr_int(g, "poured");
    r.steps = h5::read_attr_int(g, "steps");
    r.moving_particle_steps = h5::read_attr_int(g, "moving_particle_steps");
    r.dt = h5::read_attr_double(g, "dt");
    r.pour_time = h5::read_attr_double(g, "pour_time");
    r.settle_time = h5::read_attr_double(g, "settle_time");
    r.kinetic_energy_per_grain = h5::read_attr_double(g, "kinetic_energy_per_grain");
    r.settled = h5::read_attr_int(g, "settled") != 0;
    r.base_z = h5::read_attr_double(g, "base_z");
    r.centre_x = h5::read_attr_double(g, "centre_x");
    r.centre_y = h5::read_attr_double(g, "centre_y");
    r.max_toe_radius = h5::read_attr_double(g, "max_toe_radius");
    r.sleep_checks = h5::read_attr_int(g, "sleep_checks");
    r.asleep_share_sum = h5::read_attr_double(g, "asleep_share_sum");
    return st;
}

std::string frame_path(const std::string& dir, std::int64_t index) {
    return (fs::path(dir) / fmt::format("frame_{:06d}.h5", index)).string();
}

}  // namespace

std::string checkpoint_dir(const std::string& run_path) { return run_path + ".checkpoint"; }

bool has_checkpoint(const std::string& dir) { return fs::exists(fs::path(dir) / kStateName); }

void save_checkpoint(const std::string& dir, const Checkpoint& c, const dem::System& s) {
    fs::create_directories(dir);
    write_atomically((fs::path(dir) / kStateName).string(), [&](hid_t f) {
        h5::write_attr(f, "format", std::string("conepen-checkpoint"));
        h5::write_attr(f, "format_version", static_cast<std::int64_t>(kCheckpointFormatVersion));
        h5::write_attr(f, "threads", static_cast<std::int64_t>(c.threads));
        h5::write_attr(f, "conepen_version", c.conepen_version);
        h5::write_attr(f, "git_commit", c.git_commit);
        h5::write_attr(f, "phase", c.phase);
        h5::write_attr(f, "wall_s", c.wall_s);
        h5::write_attr(f, "frames", c.frames);
        h5::write_attr(f, "step", s.step);
        h5::write_string(f, "scene_toml", c.scene_toml);
        write_preparation(h5::create_group(f, "preparation").get(), c.preparation);
        write_sandpile_state(h5::create_group(f, "sandpile").get(), c.sandpile);
        h5::Handle bed = h5::create_group(f, "bed");
        write_bed(bed.get(), c.bed);
        h5::write_attr(bed.get(), "steps_loaded", c.bed_steps_loaded);
        write_penetration(h5::create_group(f, "penetration").get(), c.penetration);
        write_series_to(h5::create_group(f, "series").get(), c.series);
        write_state(h5::create_group(f, "state").get(), s, /*compress=*/false);  // 14x faster
    });
}

namespace {
Checkpoint read_header_fields(hid_t f, const std::string& path);

Checkpoint read_header(hid_t f, const std::string& path) {
    const InputLocation where{path, 0, ""};
    if (!h5::has_attr(f, "format") || h5::read_attr_string(f, "format") != "conepen-checkpoint")
        throw InputError(where, "",
                         "not a conepen checkpoint (no format = \"conepen-checkpoint\")");
    const auto version = h5::read_attr_int(f, "format_version");
    if (version != kCheckpointFormatVersion)
        throw InputError({path, 0, "format_version"}, std::to_string(version),
                         "checkpoint written by another conepen format",
                         fmt::format("format_version = {}", kCheckpointFormatVersion));
    try {
        return read_header_fields(f, path);
    } catch (const RuntimeFailure& e) {  // a field missing or unreadable
        throw InputError(where, "", std::string("damaged or incomplete checkpoint: ") + e.what());
    }
}

Checkpoint read_header_fields(hid_t f, const std::string& path) {
    Checkpoint c;
    c.threads = static_cast<int>(h5::read_attr_int(f, "threads"));
    c.conepen_version = h5::read_attr_string(f, "conepen_version");
    c.git_commit = h5::read_attr_string(f, "git_commit");
    c.phase = h5::read_attr_string(f, "phase");
    if (c.phase != "deposition" && c.phase != "relaxation" && c.phase != "bed" &&
        c.phase != "penetration" && c.phase != "sandpile")
        throw InputError({path, 0, "phase"}, c.phase, "unknown checkpoint phase",
                         "deposition, relaxation, bed, penetration or sandpile");
    c.wall_s = h5::read_attr_double(f, "wall_s");
    c.frames = h5::read_attr_int(f, "frames");
    c.scene_toml = h5::read_string(f, "scene_toml");
    c.preparation = read_preparation(h5::open_group(f, "preparation").get(), path);
    c.sandpile = read_sandpile_state(h5::open_group(f, "sandpile").get());
    {
        h5::Handle bed = h5::open_group(f, "bed");
        c.bed = read_bed(bed.get());
        c.bed_steps_loaded = h5::read_attr_int(bed.get(), "steps_loaded");
    }
    c.penetration = read_penetration(h5::open_group(f, "penetration").get());
    c.series = read_series_from(h5::open_group(f, "series").get(), path);
    return c;
}
}  // namespace

Checkpoint read_checkpoint_header(const std::string& dir) {
    const std::string path = (fs::path(dir) / kStateName).string();
    h5::Handle f = open_checked(path);
    return read_header(f.get(), path);
}

Checkpoint load_checkpoint_state(const std::string& dir, dem::System& s) {
    const std::string path = (fs::path(dir) / kStateName).string();
    h5::Handle f = open_checked(path);
    Checkpoint c = read_header(f.get(), path);
    read_state(h5::open_group(f.get(), "state").get(), s);
    return c;
}

Checkpoint load_checkpoint(const std::string& dir, dem::System& s) {
    Checkpoint c = load_checkpoint_state(dir, s);
    for (std::int64_t k = 0; k < c.frames; ++k)
        if (!fs::exists(frame_path(dir, k)))
            throw InputError({frame_path(dir, k), 0, ""}, "",
                             fmt::format("frame {} of the checkpoint is missing", k));
    return c;
}

void save_checkpoint_frame(const std::string& dir, std::int64_t index, const Frame& fr) {
    fs::create_directories(dir);
    write_atomically(frame_path(dir, index), [&](hid_t f) {
        h5::write_attr(f, "format", std::string("conepen-checkpoint-frame"));
        write_frame_to(h5::create_group(f, "frame").get(), fr);
    });
}

Frame load_checkpoint_frame(const std::string& dir, std::int64_t index) {
    const std::string path = frame_path(dir, index);
    h5::Handle f = open_checked(path);
    return read_frame_from(h5::open_group(f.get(), "frame").get(), path, "/frame");
}

void remove_checkpoint(const std::string& dir) {
    std::error_code ec;
    fs::remove_all(dir, ec);
}

}  // namespace conepen
