// `conepen analyze` and `conepen render` on a real simulated run (tests/app/tiny_scene.toml,
// ~3 s): analyze writes /analysis (units on every dataset) and merges summary.json, refuses an
// incomplete run with exit status 2 and leaves it untouched; render works with DISPLAY unset and
// writes PNGs of the expected size that show red and blue grains, not a uniform (black) image.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "io/h5.hpp"
#include "io/run_analysis.hpp"
#include "io/run_file.hpp"
#include "png_pixels.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Result {
    int status;
    std::string output;  // stdout and stderr together
};

Result run(const std::string& args) {
    const std::string cmd = "env -u DISPLAY " + std::string(CONEPEN_EXE) + " " + args + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    std::array<char, 4096> buf;
    while (size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
    const int st = pclose(p);
    return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

std::string bytes_of(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

json read_json(const fs::path& p) {
    std::ifstream in(p);
    return json::parse(in);
}

// ----------------------------------------------------------------------- PNG pixels (RGB)
using testing::Pixels;

struct ColourCounts {
    std::size_t most_common = 0;  // pixels of the most frequent colour
    std::size_t red = 0, blue = 0, black = 0;
};

// Red and blue as the diverging v_z map draws them away from 0 (its ends are (180, 4, 38) and
// (59, 76, 192)); light tints near v_z = 0 count as neither.
ColourCounts count_colours(const Pixels& px) {
    ColourCounts c;
    std::map<std::uint32_t, std::size_t> histogram;
    for (std::size_t i = 0; i + 2 < px.rgb.size(); i += 3) {
        const int r = px.rgb[i], g = px.rgb[i + 1], b = px.rgb[i + 2];
        ++histogram[(std::uint32_t(r) << 16) | (std::uint32_t(g) << 8) | std::uint32_t(b)];
        c.red += r > g + 80 && r > b + 60;
        c.blue += b > r + 80 && b > g + 60;
        c.black += r + g + b < 30;
    }
    for (const auto& [colour, n] : histogram) c.most_common = std::max(c.most_common, n);
    return c;
}

// Datasets under /analysis and those without a `units` attribute.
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
UnitsCheck check_units(const fs::path& run_file) {
    UnitsCheck c;
    h5::Handle f(H5Fopen(run_file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!h5::exists(f.get(), "analysis")) return c;
    h5::Handle g = h5::open_group(f.get(), "analysis");
#if H5_VERSION_GE(1, 12, 0)
    H5Ovisit(g.get(), H5_INDEX_NAME, H5_ITER_NATIVE, visit, &c, H5O_INFO_BASIC);
#else
    H5Ovisit(g.get(), H5_INDEX_NAME, H5_ITER_NATIVE, visit, &c);
#endif
    return c;
}

// One simulated tiny run per test process; each test works on its own copy.
class AnalyzeRender : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        root_ = fs::temp_directory_path() / ("conepen_analyze_render_" + std::to_string(getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "source");
        const Result r = run("--quiet simulate " + std::string(CONEPEN_SOURCE_DIR) +
                             "/tests/app/tiny_scene.toml -o " + source().string());
        simulated_ = r.status == 0;
        if (!simulated_) std::fprintf(stderr, "simulate failed:\n%s\n", r.output.c_str());
    }
    static void TearDownTestSuite() { fs::remove_all(root_); }
    void SetUp() override { ASSERT_TRUE(simulated_) << "the tiny scene did not simulate"; }

    static fs::path source() { return root_ / "source" / "run.h5"; }
    // A copy of the run at <root>/<name>/run.h5.
    static fs::path copy_run(const std::string& name) {
        fs::create_directories(root_ / name);
        const fs::path p = root_ / name / "run.h5";
        fs::copy_file(source(), p, fs::copy_options::overwrite_existing);
        return p;
    }

    static inline fs::path root_;
    static inline bool simulated_ = false;
};

TEST_F(AnalyzeRender, AnalyzeWritesAnalysisWithUnitsAndMergesSummary) {
    const fs::path run_file = copy_run("analyze");
    const fs::path summary = run_file.parent_path() / "summary.json";
    std::ofstream(summary) << R"({"run": "tiny", "D_MALT": 1.5})";
    const std::size_t frames = RunReader(run_file.string()).frame_names().size();

    const Result r = run("analyze " + run_file.string() + " --phi-measured 27");
    ASSERT_EQ(r.status, 0) << r.output;
    // phi = 25.0 deg (Type B, the paper): beta_pred = 45 - 25/2 = 32.5 deg; measured 27 deg:
    // 31.5 deg. The tiny cone has Theta = 60 deg > both, so an SZ is expected.
    EXPECT_NE(r.output.find("beta_pred  32.5 deg"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("beta_pred  31.5 deg"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("an SZ is expected"), std::string::npos) << r.output;

    const RunReader reader(run_file.string());  // still complete, frames intact
    EXPECT_EQ(reader.status(), "complete");
    EXPECT_EQ(reader.frame_names().size(), frames);
    EXPECT_FALSE(fs::exists(run_file.string() + ".partial"));
    const UnitsCheck units = check_units(run_file);
    // 7 top-level scalars (both phi and both beta_pred), 6 of the window, 3 settings, 5 of the
    // predicted SZ, 11 per SZ record (sz and three eps variants), 4 of the face layer, 4 of the
    // field's rigid zone and 5 per definition (half jump, shear ridge), 8 per grid (slab,
    // axisymmetric).
    EXPECT_EQ(units.datasets, 7 + 6 + 3 + 5 + 11 * 4 + 4 + 4 + 5 * 2 + 8 * 2);
    EXPECT_TRUE(units.missing.empty()) << units.missing.front();
    const auto a = read_run_analysis(run_file.string());
    ASSERT_TRUE(a.has_value());
    ASSERT_EQ(a->by_eps.size(), 3u);
    EXPECT_DOUBLE_EQ(a->by_eps[0].eps, 0.05);
    EXPECT_DOUBLE_EQ(a->by_eps[2].eps, 0.20);
    EXPECT_EQ(a->axisymmetric.status, "ok");
    EXPECT_EQ(a->axisymmetric.v_z.size(), a->axisymmetric.cells());

    json s = read_json(summary);
    EXPECT_EQ(s["run"], "tiny");  // the keys of others survive the merge
    EXPECT_EQ(s["D_MALT"], 1.5);
    // Degrees from radians and back: a few ulps of 32.5.
    ASSERT_TRUE(s["beta_pred_deg"].is_number());
    EXPECT_NEAR(s["beta_pred_deg"].get<double>(), 32.5, 1e-9);
    EXPECT_NEAR(s["beta_pred_measured_phi_deg"].get<double>(), 31.5, 1e-9);
    EXPECT_EQ(s["eps"], 0.1);
    ASSERT_TRUE(s["sz_found"].is_boolean());
    EXPECT_TRUE(s["sz_depth_m"].is_number());
    EXPECT_TRUE(s["sz_volume_m3"].is_number());
    const bool fitted = s["beta_fit_status"] == "ok";
    EXPECT_EQ(s["beta_meas_deg"].is_number(), fitted);
    EXPECT_EQ(s["beta_ci_deg"].is_array(), fitted);
    if (!s["sz_found"].get<bool>()) {
        EXPECT_EQ(s["sz_volume_m3"], 0.0);
    }
    // The zone as virtual mass: f_SZ >= 1 (1 without a zone), beta_eff in (0, Theta]; one
    // value per eps; the printed line gives the main one.
    ASSERT_TRUE(s["sz_virtual_mass_factor"].is_number()) << s.dump();
    const double f_sz = s["sz_virtual_mass_factor"].get<double>();
    EXPECT_GE(f_sz, 1.0);
    EXPECT_EQ(f_sz == 1.0, !s["sz_found"].get<bool>());
    EXPECT_GT(s["beta_eff_deg"].get<double>(), 0.0);
    EXPECT_LE(s["beta_eff_deg"].get<double>(), 60.0 + 1e-9);
    for (const json& e : s["sz_by_eps"]) EXPECT_TRUE(e["sz_virtual_mass_factor"].is_number());
    EXPECT_NE(r.output.find(fmt::format("f_SZ       {:.3f}", f_sz)), std::string::npos) << r.output;
    // The face layer: a pushed cone has grains on its face, and the slowest of them bounds the
    // SZ: one is attached at eps only where some face grain is slower than eps.
    ASSERT_TRUE(a->face_layer.has_value());
    EXPECT_GT(s["face_grains"].get<double>(), 0.0);
    const double eps_star = s["face_speed_min"].get<double>();
    EXPECT_LE(eps_star, s["face_speed_q25"].get<double>());
    EXPECT_LE(s["face_speed_q25"].get<double>(), s["face_speed_median"].get<double>());
    for (const StagnantZoneRecord& z : a->by_eps) EXPECT_EQ(z.found, z.eps > eps_star) << z.eps;

    // Again without a measured phi: the measured-phi keys of the first analysis go.
    ASSERT_EQ(run("analyze " + run_file.string()).status, 0);
    s = read_json(summary);
    EXPECT_FALSE(s.contains("beta_pred_measured_phi_deg"));
    EXPECT_EQ(s["run"], "tiny");
    EXPECT_EQ(check_units(run_file).datasets, 5 + 6 + 3 + 5 + 11 * 4 + 4 + 4 + 5 * 2 + 8 * 2);
}

TEST_F(AnalyzeRender, AnalyzeRefusesAnIncompleteRunWithExitTwo) {
    const fs::path run_file = copy_run("incomplete");
    {
        h5::Handle f(H5Fopen(run_file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT));
        ASSERT_TRUE(f.valid());
        h5::write_attr(f.get(), "status", std::string("incomplete"));
    }
    const std::string before = bytes_of(run_file);
    const Result r = run("analyze " + run_file.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("incomplete"), std::string::npos) << r.output;
    EXPECT_EQ(bytes_of(run_file), before);
    EXPECT_FALSE(fs::exists(run_file.parent_path() / "summary.json"));
    EXPECT_FALSE(fs::exists(run_file.string() + ".partial"));
    EXPECT_EQ(run("render " + run_file.string()).status, 2);

    const fs::path good = copy_run("bad_options");
    EXPECT_EQ(run("analyze " + good.string() + " --eps 1.5").status, 2);
    EXPECT_EQ(run("analyze " + good.string() + " --phi-measured 95").status, 2);
    EXPECT_EQ(run("analyze " + good.string() + " --window-depth -1").status, 2);
    EXPECT_EQ(run("analyze " + (root_ / "none.h5").string()).status, 2);
    EXPECT_FALSE(read_run_analysis(good.string()).has_value());
}

TEST_F(AnalyzeRender, RenderWithoutDisplayWritesThreeImagesAndTheChartData) {
    const fs::path run_file = copy_run("render");
    ASSERT_EQ(run("analyze " + run_file.string()).status, 0);
    const fs::path out = run_file.parent_path() / "png";
    const Result r = run("render " + run_file.string() + " -o " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    // F_z(z_p) is chart data for the report (render/chart_data.hpp): one DEM curve, and the
    // models (the run has phi) at depths inside the DEM curve's range.
    EXPECT_NE(r.output.find((out / "force_depth.json").string()), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out / "force_depth.png"));
    {
        std::ifstream file(out / "force_depth.json");
        const nlohmann::json chart = nlohmann::json::parse(file);
        EXPECT_EQ(chart["chart"], "force_depth");
        ASSERT_EQ(chart["curves"].size(), 1u) << chart.dump(1);
        const nlohmann::json& c = chart["curves"][0];
        ASSERT_GT(c["z_p"].size(), 10u);
        EXPECT_EQ(c["z_p"].size(), c["F_z"].size());
        ASSERT_TRUE(c["malt"].is_object()) << c.dump(1);
        ASSERT_TRUE(c["modified"].is_object());
        EXPECT_EQ(c["malt"]["z_p"].size(), c["malt"]["F_z"].size());
        EXPECT_GE(c["malt"]["z_p"].front().get<double>(), c["z_p"].front().get<double>());
        EXPECT_TRUE(chart["K_phi"].is_number());
        EXPECT_TRUE(chart["phi_paper_deg"].is_number());
    }
    const std::pair<const char*, std::array<int, 2>> images[] = {{"section.png", {1600, 1200}},
                                                                 {"axisymmetric.png", {1600, 1200}},
                                                                 {"bed_view.png", {1600, 1200}}};
    for (const auto& [name, size] : images) {
        EXPECT_NE(r.output.find((out / name).string()), std::string::npos) << r.output;
        const Pixels px = testing::read_png(out / name);
        ASSERT_EQ(px.width, size[0]) << name;
        ASSERT_EQ(px.height, size[1]) << name;
        const ColourCounts c = count_colours(px);
        const std::size_t pixels = px.rgb.size() / 3;
        // Not uniform: a uniform image has no pixel off its one colour; these have up to 37 %
        // (the section), measured. Not the black of a broken GL context: black
        // (text, lines) takes under 1.3 % here.
        EXPECT_GT(pixels - c.most_common, 0.01 * pixels) << name;
        EXPECT_LT(c.black, 0.05 * pixels) << name;
        if (std::string(name) == "section.png") {
            // Grains heaved up (red) and dragged down (blue) both show: measured 6.4 % and 2.2 %
            // of the pixels (seed and thread count fixed); 0.5 % leaves room for changes of the
            // engine that move a few grains.
            EXPECT_GT(c.red, 0.005 * pixels);
            EXPECT_GT(c.blue, 0.005 * pixels);
        }
    }
}

TEST_F(AnalyzeRender, RenderOfAStudyAndOfAnUnanalysedRun) {
    copy_run("study/b_run");
    copy_run("study/a_run");
    fs::create_directories(root_ / "study" / "notes");  // a folder without run.h5 is skipped
    const Result r = run("render " + (root_ / "study").string());
    ASSERT_EQ(r.status, 0) << r.output;
    for (const char* folder : {"a_run", "b_run"}) {
        for (const char* name : {"section.png", "bed_view.png", "force_depth.json"})
            EXPECT_TRUE(fs::exists(root_ / "study" / folder / name)) << folder << "/" << name;
        // Not analysed: no (r, z) grid to draw, which is said, not an error.
        EXPECT_FALSE(fs::exists(root_ / "study" / folder / "axisymmetric.png"));
    }
    EXPECT_NE(r.output.find("run `conepen analyze` first"), std::string::npos) << r.output;
    EXPECT_LT(r.output.find("a_run"), r.output.find("b_run"));  // in sorted order
}

TEST_F(AnalyzeRender, RenderFailuresExitOneWithTheReason) {
    const fs::path run_file = copy_run("fail");
    const fs::path blocker = run_file.parent_path() / "not_a_folder";
    std::ofstream(blocker) << "a file where the output folder should go";
    const Result r = run("render " + run_file.string() + " -o " + blocker.string());
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("cannot create"), std::string::npos) << r.output;
    EXPECT_EQ(run("render " + (root_ / "none.h5").string()).status, 2);
    fs::create_directories(root_ / "empty_study");
    EXPECT_EQ(run("render " + (root_ / "empty_study").string()).status, 2);
}

}  // namespace
}  // namespace conepen
