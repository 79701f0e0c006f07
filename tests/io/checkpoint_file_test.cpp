// The checkpoint's own fields (everything of a run in progress but the System, which
// engine_state_test.cpp covers) are complete: a Checkpoint whose every field holds a value of
// its own is saved, read back and compared field by field. The structs it carries are
// mirrored here member for member; a field added to one of them changes its size, and the
// static_asserts fail until the field is written in io/checkpoint_file.cpp and listed here.
#include "io/checkpoint_file.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace conepen {
namespace {

namespace fs = std::filesystem;
using dem::SettleResult;

struct SettleResultFields {
    double time;
    std::int64_t steps;
    double kinetic_energy_per_grain;
    bool converged;
};
struct SettleStateFields {
    double start_time, min_time;
    SettleResult result;
};
struct BedReportFields {
    std::int64_t grains;
    double mean_diameter, surface_z, psi_bulk, axis_x, axis_y;
    SettleResult preparation, relaxation;
    std::optional<GrainsSource> source;
};
struct BedPreparationStateFields {
    dem::BedStage stage;
    dem::SettleState settle;
    SettleResult deposition;
};
struct PenetrationStateFields {
    double start_tip_z, final_depth, start_time;
    std::int64_t total_steps, steps_done, next_frame, next_time;
    double overlap_since_sample;
    std::int64_t frozen_grains, released_grains;
    std::int64_t sleep_checks;
    double asleep_share_sum;
};
struct SandpileReportFields {
    std::int64_t base_grains, poured, steps, moving_particle_steps;
    double dt, pour_time, settle_time, kinetic_energy_per_grain;
    bool settled;
    double base_z, centre_x, centre_y, max_toe_radius;
    std::int64_t sleep_checks;
    double asleep_share_sum;
};
struct SandpileStateFields {
    bool settling;
    double pour_start, settle_start, inlet_z;
    std::string inlet_rng;
    dem::SandpileReport report;
};
struct SeriesFields {
    std::vector<std::int64_t> step;
    std::vector<double> time, tip_z, tip_depth, force_x, force_y, force_z, kinetic_energy;
    std::vector<std::int64_t> contact_count;
    std::vector<double> max_overlap;
};
struct CheckpointFields {
    std::string scene_toml;
    int threads;
    std::string conepen_version, git_commit, phase;
    double wall_s;
    dem::BedPreparationState preparation;
    dem::SandpileState sandpile;
    dem::BedReport bed;
    std::int64_t bed_steps_loaded;
    dem::PenetrationState penetration;
    Series series;
    std::int64_t frames;
};

#define CONEPEN_ADDED_CHECKPOINT_FIELD(what)                                             \
    what ": a field was added: write and read it in io/checkpoint_file.cpp, list it in " \
         "tests/io/checkpoint_file_test.cpp and raise kCheckpointFormatVersion"
static_assert(sizeof(SettleResult) == sizeof(SettleResultFields),
              CONEPEN_ADDED_CHECKPOINT_FIELD("SettleResult"));
static_assert(sizeof(dem::SettleState) == sizeof(SettleStateFields),
              CONEPEN_ADDED_CHECKPOINT_FIELD("SettleState"));
static_assert(sizeof(dem::BedReport) == sizeof(BedReportFields),
              CONEPEN_ADDED_CHECKPOINT_FIELD("BedReport"));
static_assert(sizeof(dem::BedPreparationState) == sizeof(BedPreparationStateFields),
              CONEPEN_ADDED_CHECKPOINT_FIELD("BedPreparationState"));
static_assert(sizeof(dem::PenetrationState) == sizeof(PenetrationStateFields),
              CONEPEN_ADDED_CHECKPOINT_FIELD("PenetrationState"));
static_assert(sizeof(dem::SandpileReport) == sizeof(SandpileReportFields),
              CONEPEN_ADDED_CHECKPOINT_FIELD("SandpileReport"));
static_assert(sizeof(dem::SandpileState) == sizeof(SandpileStateFields),
              CONEPEN_ADDED_CHECKPOINT_FIELD("SandpileState"));
static_assert(sizeof(Series) == sizeof(SeriesFields), CONEPEN_ADDED_CHECKPOINT_FIELD("Series"));
static_assert(sizeof(Checkpoint) == sizeof(CheckpointFields),
              CONEPEN_ADDED_CHECKPOINT_FIELD("Checkpoint"));

// Values chosen so that no two fields share one, and none equals its default.
Checkpoint distinctive_checkpoint() {
    double k = 1.0;
    auto next = [&k] { return k += 0.375; };
    std::int64_t n = 100;
    auto count = [&n] { return ++n; };
    auto settle = [&] { return SettleResult{next(), count(), next(), true}; };
    Checkpoint c;
    c.scene_toml = "name = \"distinctive\"\n";
    c.threads = 3;
    c.conepen_version = "9.8.7";
    c.git_commit = "0123456789ab";
    c.phase = "relaxation";
    c.wall_s = next();
    c.preparation.stage = dem::BedStage::relaxation;
    c.preparation.settle = {next(), next(), settle()};
    c.preparation.deposition = settle();
    dem::SandpileState& sp = c.sandpile;
    sp.settling = true;
    sp.pour_start = next();
    sp.settle_start = next();
    sp.inlet_z = next();
    sp.inlet_rng = "5489 1 2 3";
    sp.report = {count(), count(), count(), count(), next(), next(),  next(), next(),
                 true,    next(),  next(),  next(),  next(), count(), next()};
    c.bed = {count(), next(), next(), next(), next(), next(), settle(), settle(), std::nullopt};
    c.bed.source = GrainsSource{"beds/given.txt", "liggghts-dump", count(), "lookup3:0badf00d",
                                count(),          false,           true};
    c.bed_steps_loaded = count();
    c.penetration = {next(),  next(), next(),  count(), count(), count(),
                     count(), next(), count(), count(), count(), next()};
    Series& s = c.series;
    s.step = {count(), count()};
    for (auto* v : {&s.time, &s.tip_z, &s.tip_depth, &s.force_x, &s.force_y, &s.force_z,
                    &s.kinetic_energy, &s.max_overlap})
        *v = {next(), next()};
    s.contact_count = {count(), count()};
    c.frames = 0;  // frame files are checked on load, not by the header
    return c;
}

void expect_same(const SettleResult& a, const SettleResult& b, const char* what) {
    EXPECT_EQ(a.time, b.time) << what;
    EXPECT_EQ(a.steps, b.steps) << what;
    EXPECT_EQ(a.kinetic_energy_per_grain, b.kinetic_energy_per_grain) << what;
    EXPECT_EQ(a.converged, b.converged) << what;
}

TEST(CheckpointFile, EveryFieldOfTheCheckpointRoundTrips) {
    const fs::path dir = fs::path(testing::TempDir()) / "checkpoint_fields.h5.checkpoint";
    fs::remove_all(dir);
    const Checkpoint a = distinctive_checkpoint();
    save_checkpoint(dir.string(), a, dem::System{});
    const Checkpoint b = read_checkpoint_header(dir.string());

    EXPECT_EQ(a.scene_toml, b.scene_toml);
    EXPECT_EQ(a.threads, b.threads);
    EXPECT_EQ(a.conepen_version, b.conepen_version);
    EXPECT_EQ(a.git_commit, b.git_commit);
    EXPECT_EQ(a.phase, b.phase);
    EXPECT_EQ(a.wall_s, b.wall_s);
    EXPECT_EQ(a.preparation.stage, b.preparation.stage);
    EXPECT_EQ(a.preparation.settle.start_time, b.preparation.settle.start_time);
    EXPECT_EQ(a.preparation.settle.min_time, b.preparation.settle.min_time);
    expect_same(a.preparation.settle.result, b.preparation.settle.result, "settle");
    expect_same(a.preparation.deposition, b.preparation.deposition, "deposition");
    const dem::SandpileState &p = a.sandpile, &q = b.sandpile;
    EXPECT_EQ(p.settling, q.settling);
    EXPECT_EQ(p.pour_start, q.pour_start);
    EXPECT_EQ(p.settle_start, q.settle_start);
    EXPECT_EQ(p.inlet_z, q.inlet_z);
    EXPECT_EQ(p.inlet_rng, q.inlet_rng);
    EXPECT_EQ(p.report.base_grains, q.report.base_grains);
    EXPECT_EQ(p.report.poured, q.report.poured);
    EXPECT_EQ(p.report.steps, q.report.steps);
    EXPECT_EQ(p.report.moving_particle_steps, q.report.moving_particle_steps);
    EXPECT_EQ(p.report.dt, q.report.dt);
    EXPECT_EQ(p.report.pour_time, q.report.pour_time);
    EXPECT_EQ(p.report.settle_time, q.report.settle_time);
    EXPECT_EQ(p.report.kinetic_energy_per_grain, q.report.kinetic_energy_per_grain);
    EXPECT_EQ(p.report.settled, q.report.settled);
    EXPECT_EQ(p.report.base_z, q.report.base_z);
    EXPECT_EQ(p.report.centre_x, q.report.centre_x);
    EXPECT_EQ(p.report.centre_y, q.report.centre_y);
    EXPECT_EQ(p.report.max_toe_radius, q.report.max_toe_radius);
    EXPECT_EQ(p.report.sleep_checks, q.report.sleep_checks);
    EXPECT_EQ(p.report.asleep_share_sum, q.report.asleep_share_sum);
    EXPECT_EQ(a.bed.grains, b.bed.grains);
    EXPECT_EQ(a.bed.mean_diameter, b.bed.mean_diameter);
    EXPECT_EQ(a.bed.surface_z, b.bed.surface_z);
    EXPECT_EQ(a.bed.psi_bulk, b.bed.psi_bulk);
    EXPECT_EQ(a.bed.axis_x, b.bed.axis_x);
    EXPECT_EQ(a.bed.axis_y, b.bed.axis_y);
    expect_same(a.bed.preparation, b.bed.preparation, "bed.preparation");
    expect_same(a.bed.relaxation, b.bed.relaxation, "bed.relaxation");
    ASSERT_EQ(a.bed.source.has_value(), b.bed.source.has_value());
    if (a.bed.source) {
        const GrainsSource &x = *a.bed.source, &y = *b.bed.source;
        EXPECT_EQ(x.file, y.file);
        EXPECT_EQ(x.format, y.format);
        EXPECT_EQ(x.bytes, y.bytes);
        EXPECT_EQ(x.checksum, y.checksum);
        EXPECT_EQ(x.step, y.step);
        EXPECT_EQ(x.velocity, y.velocity);
        EXPECT_EQ(x.angular_velocity, y.angular_velocity);
    }
    EXPECT_EQ(a.bed_steps_loaded, b.bed_steps_loaded);
    const dem::PenetrationState &u = a.penetration, &v = b.penetration;
    EXPECT_EQ(u.start_tip_z, v.start_tip_z);
    EXPECT_EQ(u.final_depth, v.final_depth);
    EXPECT_EQ(u.start_time, v.start_time);
    EXPECT_EQ(u.total_steps, v.total_steps);
    EXPECT_EQ(u.steps_done, v.steps_done);
    EXPECT_EQ(u.next_frame, v.next_frame);
    EXPECT_EQ(u.next_time, v.next_time);
    EXPECT_EQ(u.overlap_since_sample, v.overlap_since_sample);
    EXPECT_EQ(u.frozen_grains, v.frozen_grains);
    EXPECT_EQ(u.released_grains, v.released_grains);
    EXPECT_EQ(u.sleep_checks, v.sleep_checks);
    EXPECT_EQ(u.asleep_share_sum, v.asleep_share_sum);
    const Series &s = a.series, &t = b.series;
    EXPECT_EQ(s.step, t.step);
    EXPECT_EQ(s.time, t.time);
    EXPECT_EQ(s.tip_z, t.tip_z);
    EXPECT_EQ(s.tip_depth, t.tip_depth);
    EXPECT_EQ(s.force_x, t.force_x);
    EXPECT_EQ(s.force_y, t.force_y);
    EXPECT_EQ(s.force_z, t.force_z);
    EXPECT_EQ(s.kinetic_energy, t.kinetic_energy);
    EXPECT_EQ(s.contact_count, t.contact_count);
    EXPECT_EQ(s.max_overlap, t.max_overlap);
    EXPECT_EQ(a.frames, b.frames);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace conepen
