// The /analysis group of a run file: every record round-trips with a `units` attribute on each
// dataset, a newer analysis replaces an older one completely, and an update that fails midway
// or meets an incomplete run leaves the original file byte for byte as it was.
#include "io/run_analysis.hpp"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "io/h5.hpp"
#include "io/run_file.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir(const std::string& name) {
    const fs::path d = fs::temp_directory_path() /
                       ("conepen_run_analysis_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

std::string bytes_of(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

// A complete run with two frames, the second with the cone at tip_z = 0.03 m.
void write_run(const fs::path& path, bool complete = true) {
    RunWriter w(path.string());
    w.write_scene("name = \"a\"\n", "name = \"a\"\n", {{"intruder/half_angle", {1.0, "rad"}}});
    Series s;
    s.step = {0, 10};
    s.time = {0.0, 1e-3};
    s.tip_z = {0.031, 0.030};
    s.tip_depth = {0.0, 1e-3};
    s.force_x = s.force_y = {0.0, 0.0};
    s.force_z = {0.0, 0.2};
    s.kinetic_energy = {0.0, 1e-6};
    s.contact_count = {0, 4};
    w.write_series(s);
    for (int k = 0; k < 2; ++k) {
        Frame f;
        f.step = 10 * k;
        f.time = 1e-3 * k;
        f.tip_z = k == 0 ? std::nan("") : 0.030;
        f.tip_depth = k == 0 ? std::nan("") : 1e-3;
        f.id = {0, 1};
        f.radius = {1e-3, 1e-3};
        f.position = {0, 0, 0.01, 0.005, 0, 0.01};
        f.velocity = f.angular_velocity = std::vector<double>(6, 0.0);
        w.write_frame(f);
    }
    w.finish();
    if (!complete) {  // as a run that did not finish would be marked
        h5::MemoryFile f = h5::MemoryFile::copy_of(path.string());
        h5::write_attr(f.get(), "status", std::string("incomplete"));
        f.commit_to(path.string());
    }
}

StagnantZoneRecord sz_record(double eps, double beta) {
    StagnantZoneRecord s;
    s.eps = eps;
    s.found = true;
    s.status = "attached SZ";
    s.region_status = "ok";
    s.beta_fit_status = "ok";
    s.grains = 120;
    s.depth = 0.004;
    s.max_radius = 0.006;
    s.volume = 2.5e-7;
    s.grain_volume = 6.0e-8;
    s.beta_meas = beta;
    s.beta_ci_lo = beta - 0.02;
    s.beta_ci_hi = beta + 0.03;
    s.beta_points = 14;
    s.boundary_r = {0.0, 0.002, 0.004};
    s.boundary_z = {-0.004, -0.003, 0.0};
    return s;
}

AnalysisGridRecord grid_record(const std::string& section, int nu, int nz, double scale) {
    AnalysisGridRecord g;
    g.section = section;
    g.u_name = section == "slab" ? "x - axis_x" : "r";
    g.status = "ok";
    g.origin_u = section == "slab" ? -0.01 : 0.0005;
    g.origin_z = -0.012;
    g.spacing = 0.001;
    g.nu = nu;
    g.nz = nz;
    g.frames = 3;
    g.coarse_graining = 0.0;
    for (std::size_t k = 0; k < g.cells(); ++k) {
        const double v = k % 7 == 0 ? std::nan("") : scale * static_cast<double>(k);
        g.v_u.push_back(v);
        g.v_z.push_back(-v);
        g.v_z_rel.push_back(v + 0.05);
        g.speed_rel.push_back(std::abs(v));
        g.samples.push_back(k % 7 == 0 ? 0.0 : 3.0);
    }
    return g;
}

RunAnalysis analysis_record(double beta, std::vector<double> eps_list, int nu, int nz) {
    RunAnalysis a;
    a.last_frame = "000001";
    a.theta = 1.0;
    a.mean_diameter = 0.002;
    a.cone_velocity_z = -0.05;
    a.frames = 3;
    a.time_first = 0.9e-3;
    a.time_last = 1e-3;
    a.tip_travel = 0.002;
    a.tip_z = 0.030;
    a.tip_depth = 1e-3;
    a.phi_paper = 25.0 * kPi / 180.0;
    a.beta_pred_paper = kPi / 4 - *a.phi_paper / 2;
    a.sz = sz_record(eps_list.front(), beta);
    for (double e : eps_list) a.by_eps.push_back(sz_record(e, beta));
    a.slab = grid_record("slab", nu, nz, 1e-3);
    a.axisymmetric = grid_record("axisymmetric", nu / 2, nz, 2e-3);
    a.face_layer = FaceLayerRecord{42.0, 0.27, 0.41, 0.63};
    a.settings = AnalysisSettingsRecord{0.003, 0.1, 0.0031};
    a.sz_pred = PredictedSzRecord{true, *a.beta_pred_paper, 0.0429, 0.0248, -0.0425};
    RigidZoneRecord z;
    z.top_z = 0.0248;
    z.zone_v_r = 0.004;
    z.zone_v_z = -0.049;
    z.slip = 0.08;
    z.shear_rate.assign(a.axisymmetric.cells(), std::nan(""));
    for (std::size_t k = 1; k < z.shear_rate.size(); k += 2) z.shear_rate[k] = 0.5 * k;
    z.half_jump = {"ok", "ok", 0.52, 0.50, 0.54, 17, true, {0.04, 0.03, 0.02}, {0.02, 0.0, -0.02}};
    z.shear_ridge = {"the boundary stays on the face",
                     "the boundary stays on the face",
                     std::nan(""),
                     std::nan(""),
                     std::nan(""),
                     0,
                     false,
                     {0.04},
                     {0.02}};
    a.rigid_zone = z;
    return a;
}

// Paths of the datasets under /analysis that lack a `units` attribute, and how many it holds.
struct UnitsCheck {
    int datasets = 0;
    std::vector<std::string> missing;
};
herr_t visit(hid_t obj, const char* name, const H5O_info_t* info, void* data) {
    if (info->type != H5O_TYPE_DATASET) return 0;
    auto* c = static_cast<UnitsCheck*>(data);
    ++c->datasets;
    if (H5Aexists_by_name(obj, name, "units", H5P_DEFAULT) <= 0) c->missing.push_back(name);
    return 0;
}
UnitsCheck check_units(const fs::path& run) {
    UnitsCheck c;
    const hid_t f = H5Fopen(run.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    const hid_t g = H5Gopen2(f, "analysis", H5P_DEFAULT);
#if H5_VERSION_GE(1, 12, 0)
    H5Ovisit(g, H5_INDEX_NAME, H5_ITER_NATIVE, visit, &c, H5O_INFO_BASIC);
#else
    H5Ovisit(g, H5_INDEX_NAME, H5_ITER_NATIVE, visit, &c);
#endif
    H5Gclose(g);
    H5Fclose(f);
    return c;
}

TEST(RunAnalysis, RoundTripsEveryRecordWithUnitsOnEveryDataset) {
    const fs::path dir = temp_dir("roundtrip");
    const fs::path run = dir / "run.h5";
    write_run(run);
    EXPECT_FALSE(read_run_analysis(run.string()).has_value());
    const RunAnalysis a = analysis_record(0.55, {0.1, 0.05, 0.2}, 20, 30);
    write_run_analysis(run.string(), a);
    EXPECT_FALSE(fs::exists(run.string() + ".partial"));

    RunReader reader(run.string());  // still a complete run, its other parts intact
    EXPECT_EQ(reader.status(), "complete");
    EXPECT_EQ(reader.series().size(), 2u);
    EXPECT_EQ(reader.frame_names().size(), 2u);

    const auto b = read_run_analysis(run.string());
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(b->last_frame, "000001");
    EXPECT_DOUBLE_EQ(b->tip_z, 0.030);
    EXPECT_DOUBLE_EQ(*b->beta_pred_paper, *a.beta_pred_paper);
    EXPECT_FALSE(b->phi_measured.has_value());
    EXPECT_DOUBLE_EQ(b->sz.beta_meas, 0.55);
    EXPECT_DOUBLE_EQ(b->sz.beta_ci_hi, 0.58);
    EXPECT_EQ(b->sz.status, "attached SZ");
    EXPECT_EQ(b->sz.boundary_z, a.sz.boundary_z);
    EXPECT_DOUBLE_EQ(b->sz.grain_volume, 6.0e-8);
    ASSERT_EQ(b->by_eps.size(), 3u);  // sorted by eps on reading
    EXPECT_DOUBLE_EQ(b->by_eps[0].eps, 0.05);
    EXPECT_DOUBLE_EQ(b->by_eps[2].eps, 0.2);
    EXPECT_EQ(b->slab.nu, 20);
    EXPECT_EQ(b->slab.nz, 30);
    EXPECT_EQ(b->axisymmetric.nu, 10);
    ASSERT_EQ(b->slab.v_z.size(), 600u);
    EXPECT_TRUE(std::isnan(b->slab.v_z[0]));  // empty cells stay NaN
    EXPECT_DOUBLE_EQ(b->slab.v_z[599], -0.599);
    EXPECT_DOUBLE_EQ(b->axisymmetric.v_u[299], 0.598);
    EXPECT_EQ(b->axisymmetric.u_name, "r");
    ASSERT_TRUE(b->face_layer.has_value());
    EXPECT_DOUBLE_EQ(b->face_layer->grains, 42.0);
    EXPECT_DOUBLE_EQ(b->face_layer->speed_min, 0.27);
    EXPECT_DOUBLE_EQ(b->face_layer->speed_q25, 0.41);
    EXPECT_DOUBLE_EQ(b->face_layer->speed_median, 0.63);
    ASSERT_TRUE(b->settings.has_value());
    EXPECT_DOUBLE_EQ(b->settings->slab_half_width, 0.003);
    EXPECT_DOUBLE_EQ(b->settings->eps, 0.1);
    EXPECT_DOUBLE_EQ(b->settings->window_travel, 0.0031);
    ASSERT_TRUE(b->sz_pred.has_value());
    EXPECT_TRUE(b->sz_pred->expected);
    EXPECT_DOUBLE_EQ(b->sz_pred->beta, *a.beta_pred_paper);
    EXPECT_DOUBLE_EQ(b->sz_pred->base_radius, 0.0429);
    EXPECT_DOUBLE_EQ(b->sz_pred->base_z, 0.0248);
    EXPECT_DOUBLE_EQ(b->sz_pred->apex_z, -0.0425);
    ASSERT_TRUE(b->rigid_zone.has_value());
    const RigidZoneRecord& z = *b->rigid_zone;
    EXPECT_DOUBLE_EQ(z.top_z, 0.0248);
    EXPECT_DOUBLE_EQ(z.zone_v_r, 0.004);
    EXPECT_DOUBLE_EQ(z.zone_v_z, -0.049);
    EXPECT_DOUBLE_EQ(z.slip, 0.08);
    ASSERT_EQ(z.shear_rate.size(), b->axisymmetric.cells());
    EXPECT_TRUE(std::isnan(z.shear_rate[0]));
    EXPECT_DOUBLE_EQ(z.shear_rate[299], 149.5);
    EXPECT_DOUBLE_EQ(z.half_jump.beta_meas, 0.52);
    EXPECT_DOUBLE_EQ(z.half_jump.beta_ci_hi, 0.54);
    EXPECT_DOUBLE_EQ(z.half_jump.beta_points, 17.0);
    EXPECT_TRUE(z.half_jump.zone);
    EXPECT_EQ(z.half_jump.boundary_z, a.rigid_zone->half_jump.boundary_z);
    EXPECT_EQ(z.shear_ridge.status, "the boundary stays on the face");
    EXPECT_TRUE(std::isnan(z.shear_ridge.beta_meas));
    EXPECT_FALSE(z.shear_ridge.zone);
    EXPECT_EQ(z.shear_ridge.boundary_r.size(), 1u);

    // 5 top-level scalars (no measured phi) + 6 of the window + 3 settings + 5 of the predicted
    // SZ + 11 per SZ record (sz and three by_eps) + 4 of the face layer + 4 of the rigid zone and
    // 5 per definition (two) + 8 per grid (two).
    const UnitsCheck units = check_units(run);
    EXPECT_EQ(units.datasets, 5 + 6 + 3 + 5 + 11 * 4 + 4 + 4 + 5 * 2 + 8 * 2);
    EXPECT_TRUE(units.missing.empty()) << units.missing.front();

    const auto stamps = frame_stamps(run.string());
    ASSERT_EQ(stamps.size(), 2u);
    EXPECT_TRUE(std::isnan(stamps[0].tip_z));
    EXPECT_DOUBLE_EQ(stamps[1].tip_z, 0.030);
    EXPECT_EQ(stamps[1].step, 10);
    fs::remove_all(dir);
}

TEST(RunAnalysis, ZoneWithoutGrainVolumeReadsAsUnknown) {
    // A file analysed before the zone's grain volume was kept: NaN (unknown), not 0.
    const fs::path dir = temp_dir("no_grain_volume");
    const fs::path run = dir / "run.h5";
    write_run(run);
    write_run_analysis(run.string(), analysis_record(0.55, {0.1, 0.05, 0.2}, 4, 4));
    const hid_t f = H5Fopen(run.string().c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    ASSERT_GE(H5Ldelete(f, "/analysis/sz/grain_volume", H5P_DEFAULT), 0);
    H5Fclose(f);
    const auto a = read_run_analysis(run.string());
    ASSERT_TRUE(a.has_value());
    EXPECT_TRUE(std::isnan(a->sz.grain_volume));
    EXPECT_DOUBLE_EQ(a->by_eps[1].grain_volume, 6.0e-8);  // the records that keep it still do
    fs::remove_all(dir);
}

TEST(RunAnalysis, FileAnalysedBeforeSettingsReadsWithoutThem) {
    // Settings and the predicted SZ are absent from files analysed before they were written:
    // the reader says so (nothing) rather than inventing values; render falls back.
    const fs::path dir = temp_dir("no_settings");
    const fs::path run = dir / "run.h5";
    write_run(run);
    RunAnalysis old = analysis_record(0.55, {0.1}, 4, 4);
    old.settings.reset();
    old.sz_pred.reset();
    old.rigid_zone.reset();
    write_run_analysis(run.string(), old);
    const auto a = read_run_analysis(run.string());
    ASSERT_TRUE(a.has_value());
    EXPECT_FALSE(a->settings.has_value());
    EXPECT_FALSE(a->sz_pred.has_value());
    EXPECT_FALSE(a->rigid_zone.has_value());
    fs::remove_all(dir);
}

TEST(RunAnalysis, ReplacesAnOlderAnalysisCompletely) {
    const fs::path dir = temp_dir("replace");
    const fs::path run = dir / "run.h5";
    write_run(run);
    write_run_analysis(run.string(), analysis_record(0.55, {0.1, 0.05, 0.2}, 40, 60));
    const auto size_once = fs::file_size(run);
    write_run_analysis(run.string(), analysis_record(0.55, {0.1, 0.05, 0.2}, 40, 60));
    // The space of the removed group is reused within the same session, so the same analysis
    // written again must not add another copy of it. Measured (run format 1): the run alone
    // 41 kB, with the analysis 154 kB, after the rewrite 159 kB (+3 %, metadata); a second copy
    // would add the analysis's 113 kB (+73 %). Since run format 2 the removed datasets' texts
    // (units, long_name) stay behind in HDF5's global heap, which does not free them: 115 kB,
    // then 131 kB (+14 %). 25 % separates that from a second copy.
    EXPECT_LT(static_cast<double>(fs::file_size(run)), 1.25 * static_cast<double>(size_once));

    RunAnalysis older = analysis_record(0.70, {0.2}, 8, 6);
    older.face_layer.reset();  // as written before the face layer was measured
    write_run_analysis(run.string(), older);
    const auto b = read_run_analysis(run.string());
    ASSERT_TRUE(b.has_value());
    EXPECT_FALSE(b->face_layer.has_value());  // none survives from the replaced analysis
    EXPECT_DOUBLE_EQ(b->sz.beta_meas, 0.70);
    ASSERT_EQ(b->by_eps.size(), 1u);  // no eps group of the older analysis survives
    EXPECT_DOUBLE_EQ(b->by_eps[0].eps, 0.2);
    EXPECT_EQ(b->slab.nu, 8);
    EXPECT_EQ(b->slab.v_z.size(), 48u);
    fs::remove_all(dir);
}

TEST(RunAnalysis, FailedUpdateLeavesTheOriginalIntact) {
    const fs::path dir = temp_dir("failed");
    const fs::path run = dir / "run.h5";
    write_run(run);
    write_run_analysis(run.string(), analysis_record(0.55, {0.1}, 20, 30));
    const std::string before = bytes_of(run);

    // The axisymmetric grid is written last: its v_z disagrees with its shape, so the update
    // throws after the old /analysis was removed and the new SZ and slab were written.
    RunAnalysis bad = analysis_record(0.70, {0.1}, 20, 30);
    bad.axisymmetric.v_z.pop_back();
    try {
        write_run_analysis(run.string(), bad);
        ADD_FAILURE() << "no InputError for a grid of the wrong size";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("grids/axisymmetric/v_z"), std::string::npos)
            << e.what();
    }
    EXPECT_EQ(bytes_of(run), before);
    EXPECT_FALSE(fs::exists(run.string() + ".partial"));
    const auto kept = read_run_analysis(run.string());
    ASSERT_TRUE(kept.has_value());
    EXPECT_DOUBLE_EQ(kept->sz.beta_meas, 0.55);

    RunAnalysis bad_boundary = analysis_record(0.70, {0.1}, 20, 30);
    bad_boundary.sz.boundary_r.push_back(0.01);
    EXPECT_THROW(write_run_analysis(run.string(), bad_boundary), InputError);
    EXPECT_EQ(bytes_of(run), before);
    fs::remove_all(dir);
}

TEST(RunAnalysis, RefusesIncompleteAndForeignFiles) {
    const fs::path dir = temp_dir("refuse");
    const fs::path run = dir / "run.h5";
    write_run(run, /*complete=*/false);  // a file at the final path, marked incomplete
    const std::string before = bytes_of(run);
    try {
        write_run_analysis(run.string(), analysis_record(0.55, {0.1}, 4, 4));
        ADD_FAILURE() << "no InputError for an incomplete run";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("incomplete"), std::string::npos) << e.what();
    }
    EXPECT_EQ(bytes_of(run), before);
    EXPECT_FALSE(fs::exists(run.string() + ".partial"));

    // A leftover partial file (a write killed before its rename) is overwritten: writers of
    // the run file hold its lock, so no one else is writing it.
    const fs::path done = dir / "done.h5";
    write_run(done);
    std::ofstream(done.string() + ".partial") << "half a copy";
    write_run_analysis(done.string(), analysis_record(0.55, {0.1}, 4, 4));
    EXPECT_TRUE(read_run_analysis(done.string()).has_value());
    EXPECT_FALSE(fs::exists(done.string() + ".partial"));

    std::ofstream(dir / "text.h5") << "not hdf5";
    EXPECT_THROW(write_run_analysis((dir / "text.h5").string(), analysis_record(0.5, {0.1}, 4, 4)),
                 InputError);
    EXPECT_THROW(read_run_analysis((dir / "none.h5").string()), InputError);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace conepen
