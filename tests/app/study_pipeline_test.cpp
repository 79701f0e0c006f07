// The study -> render -> report pipeline through the command line, with no display. First a
// study of Type B with two cones at a tiny fidelity (~280 grains per bed, a few seconds) and a
// sandpile of 500 grains (~8 s), its renders and its HTML/PDF report (~10 s, WeasyPrint):
// study.json meets data/schema/study.schema.json after each step (and the report, which reads
// it against the same schema, is written with exit status 0), the renders it lists exist and are
// not one colour, the chart data it lists (figures/*.json, <run>/force_depth.json) holds the
// series, report.html shows the charts as SVG, report.html and the text of report.pdf hold every
// section title, no PDF page is blank, and a second `study` keeps the finished runs. Then a folder
// of one run without a study.json: `report` indexes it from the run file; bad input exits 2, an
// index without a required key named by its JSON pointer.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/json_schema.hpp"
#include "io/run_analysis.hpp"
#include "png_pixels.hpp"
#include "run_conepen.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::Result;

// The report's section titles as plain text (reports/make_report.py, SECTIONS).
constexpr const char* kSectionTitles[] = {
    "Summary",         "Scene and materials", "Angle of repose",   "Coefficient Kφ",
    "Resistive force", "DMALT and DTS",       "Stagnant zone",     "Speed against error",
    "Run costs",       "Provenance",          "Appendix: the runs"};

const char kStudy[] = R"(name = "tiny <pipeline> & co"
description = "Type B, two cones, tiny"
materials = ["B"]
cones = ["cone30", "cone60"]
[fidelity]
name = "tiny"
grain_scale = 2.5
cone_scale = 0.19
width = "40 mm"
min_box_over_2R = 3
height = "20 mm"
youngs_modulus = "0.1 GPa"
speed = "0.1 m/s"
dt_rayleigh = 0.4
margin = "2 mm"
force_every = 20
frames_per_run = 2
window_frames = 3
notes = "the CLI test's study"
sandpile_grains = 500
)";

std::string text_of(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

json json_of(const fs::path& p) { return json::parse(text_of(p)); }

// Output of a shell command (stdout only).
std::string capture(const std::string& cmd) {
    FILE* p = popen(cmd.c_str(), "r");
    std::string out;
    char buf[4096];
    while (size_t n = fread(buf, 1, sizeof buf, p)) out.append(buf, n);
    pclose(p);
    return out;
}

std::string without_space(const std::string& s) {
    std::string out;
    for (char c : s)
        if (!std::isspace(static_cast<unsigned char>(c))) out += c;
    return out;
}

// A fresh folder under the temporary directory, removed at the end of the test.
struct TempDir {
    fs::path path;
    explicit TempDir(const std::string& name)
        : path(fs::temp_directory_path() / (name + "_" + std::to_string(getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
        unsetenv("DISPLAY");  // everything here runs without a display
    }
    ~TempDir() { fs::remove_all(path); }
};

const JsonSchema& study_schema() {
    static const JsonSchema s =
        load_json_schema(std::string(CONEPEN_SOURCE_DIR) + "/data/schema/study.schema.json");
    return s;
}

// Every violation of the schema, one per line ("" when none).
std::string schema_violations_of(const json& index) {
    std::string out;
    for (const SchemaViolation& v : schema_violations(study_schema(), index))
        out += to_string(v) + "\n";
    return out;
}

void expect_study_json_meets_the_schema(const fs::path& dir) {
    EXPECT_EQ(schema_violations_of(json_of(dir / "study.json")), "") << dir / "study.json";
}

void expect_study_json_follows_the_contract(const fs::path& dir) {
    expect_study_json_meets_the_schema(dir);
    const json j = json_of(dir / "study.json");
    EXPECT_EQ(j["name"], "tiny <pipeline> & co");
    EXPECT_EQ(j["created"].get<std::string>().size(), 20u);  // 2024-05-01T12:00:00Z
    for (const char* key : {"conepen_version", "git_commit", "compiler", "host", "cpu", "date"})
        EXPECT_TRUE(j["provenance"][key].is_string()) << key;
    EXPECT_EQ(j["provenance"]["threads"], 1);

    // Type B as simulated (data/materials/B.toml, the fidelity's E and grain scale 2.5).
    ASSERT_EQ(j["materials"].size(), 1u);
    const json& m = j["materials"][0];
    EXPECT_EQ(m["name"], "B");
    EXPECT_DOUBLE_EQ(m["friction_grain_grain"].get<double>(), 0.2);
    EXPECT_DOUBLE_EQ(m["rolling_chi"].get<double>(), 0.2);
    EXPECT_DOUBLE_EQ(m["youngs_modulus_Pa"].get<double>(), 1e8);
    ASSERT_EQ(m["diameters_m"].size(), 3u);
    EXPECT_NEAR(m["diameters_m"][1].get<double>(), 2.5 * 2.0e-3, 1e-15);
    // phi = 25.0 deg; beta = 45 - 25/2 deg to rounding; the K_phi calibration reproduces the
    // paper's 20.0 within 0.34 % (src/models/README.md), so 0.5 % holds it.
    EXPECT_NEAR(m["phi_paper_deg"].get<double>(), 25.0, 1e-9);
    EXPECT_NEAR(m["beta_pred_deg"].get<double>(), 32.5, 1e-9);
    EXPECT_NEAR(m["K_phi"].get<double>(), 20.0, 0.1);
    EXPECT_NE(m["K_phi_label"].get<std::string>().find("calibration"), std::string::npos);
    // phi measured on the study's sandpile (a pile of 500 grains: its fit may fail, then null
    // everywhere), in the material and in every run's summary.
    ASSERT_EQ(j["sandpiles"].size(), 1u);
    const json phi = j["sandpiles"][0]["phi_measured_deg"];
    EXPECT_EQ(j["sandpiles"][0]["run"], "sandpile_B");
    EXPECT_EQ(m["phi_measured_deg"], phi);
    for (const json& r : j["runs"]) EXPECT_EQ(r["phi_measured_deg"], phi) << r["run"];

    ASSERT_EQ(j["cones"].size(), 2u);
    EXPECT_NEAR(j["cones"][0]["theta_deg"].get<double>(), 30.0, 1e-9);
    EXPECT_NEAR(j["cones"][1]["R_m"].get<double>(), 0.19 * 42.9e-3, 1e-12);
    EXPECT_EQ(j["fidelity"]["name"], "tiny");
    EXPECT_EQ(j["fidelity"]["notes"], "the CLI test's study");
    EXPECT_DOUBLE_EQ(j["fidelity"]["grain_scale"].get<double>(), 2.5);
    EXPECT_TRUE(j["fidelity"]["dt_s"].is_number());
    EXPECT_EQ(m["dt_s"], j["fidelity"]["dt_s"]);  // the material's own, here the study's
    // min_box_over_2R = 3: the 60 deg cone (2R = 16.3 mm) gets a 48.9 mm box and a bed of its
    // own; the 30 deg cone's 3 x 2R = 32.6 mm is under the width, so it keeps the 40 mm box.
    EXPECT_EQ(j["fidelity"]["domain"],
              "40 x 40 mm periodic, bed 20 mm high (cone30); "
              "48.91 x 48.91 mm periodic, bed 20 mm high (cone60)");

    ASSERT_EQ(j["runs"].size(), 2u);
    for (const json& r : j["runs"]) {
        EXPECT_EQ(r["status"], "complete");
        EXPECT_TRUE(r["D_MALT"].is_number()) << r["run"];
        const double box = r["cone"] == "cone60" ? 3 * 2 * 0.19 * 42.9e-3 : 40e-3;
        EXPECT_NEAR(r["box_width_m"].get<double>(), box, 1e-12) << r["run"];
        // R over the material's mean diameter, 2.0 mm x grain scale 2.5.
        EXPECT_NEAR(r["r_over_d"].get<double>(), r["R_m"].get<double>() / 5e-3, 1e-9) << r["run"];
        // The push's largest overlap, in (0, the 5 % guard]: else the run would have stopped.
        ASSERT_TRUE(r["peak_overlap"].is_number()) << r["run"];
        EXPECT_GT(r["peak_overlap"].get<double>(), 0.0);
        EXPECT_LE(r["peak_overlap"].get<double>(), 0.05);
        EXPECT_TRUE(fs::exists(dir / r["path"].get<std::string>()));
        const json summary = json_of(dir / r["run"].get<std::string>() / "summary.json");
        EXPECT_EQ(summary["D_MALT"], r["D_MALT"]);
        // The window frames fill the analysis window: at least the three of window_frames,
        // within its 1.5 d = 7.5 mm (the 60 deg cone's 6.7 mm push holds two of them).
        const json& w = summary["analysis_window"];
        EXPECT_GE(w["frames"].get<int>(), 3) << r["run"];
        EXPECT_GT(w["tip_travel_m"].get<double>(), 0.003) << r["run"];
        EXPECT_LE(w["tip_travel_m"].get<double>(), 0.0075 * (1 + 1e-3)) << r["run"];
        // The last frame, at the final depth, is the end state: it is not stored twice.
        const auto stamps = frame_stamps((dir / r["path"].get<std::string>()).string());
        for (std::size_t k = 1; k < stamps.size(); ++k)
            EXPECT_LT(stamps[k - 1].step, stamps[k].step) << r["run"] << " frame " << k;
    }
    // speed_error and bench come from data/reference when those files exist.
    const fs::path reference = fs::path(CONEPEN_SOURCE_DIR) / "data" / "reference";
    EXPECT_EQ(j["speed_error"].is_null(), !fs::exists(reference / "speed_error.json"));
    EXPECT_EQ(j["bench"].is_null(), !fs::exists(reference / "bench.json"));
    EXPECT_EQ(j["equivalence"].is_null(), !fs::exists(reference / "equivalence" / "results.json"));
    EXPECT_EQ(j["piles"].is_null(), !fs::exists(reference / "piles" / "results.json"));
    EXPECT_EQ(j["box_series"].is_null(), !fs::exists(reference / "box_series" / "results.json"));
}

// The chart data of `conepen render` (render/chart_data.hpp), which the report draws.
void expect_chart_data(const json& chart, const std::string& kind, const std::string& path) {
    EXPECT_EQ(chart.value("chart", ""), kind) << path;
    EXPECT_TRUE(chart["title"].is_string()) << path;
    EXPECT_TRUE(chart["units"].is_object()) << path;
}

// F_z(z_p) with the models: every curve's arrays of equal length, positive somewhere, and the
// MALT and modified curves present (the runs have the paper's phi) where the fit window is.
void expect_force_depth_data(const json& chart, std::size_t curves, const std::string& path) {
    expect_chart_data(chart, "force_depth", path);
    EXPECT_EQ(chart["material"], "B") << path;
    EXPECT_NEAR(chart["phi_paper_deg"].get<double>(), 25.0, 0.05) << path;
    EXPECT_GT(chart["K_phi"].get<double>(), 0.0) << path;
    ASSERT_EQ(chart["curves"].size(), curves) << path;
    for (const json& c : chart["curves"]) {
        ASSERT_GT(c["z_p"].size(), 3u) << path;
        EXPECT_EQ(c["z_p"].size(), c["F_z"].size()) << path;
        EXPECT_TRUE(std::any_of(c["F_z"].begin(), c["F_z"].end(), [](const json& f) {
            return f.is_number() && f > 0.0;
        })) << path;
        EXPECT_TRUE(c["theta_deg"].is_number()) << path;
        for (const char* model : {"malt", "modified"}) {
            ASSERT_TRUE(c[model].is_object()) << path << " " << model;
            EXPECT_EQ(c[model]["z_p"].size(), c[model]["F_z"].size()) << path;
            EXPECT_GT(c[model]["z_p"].size(), 0u) << path;
        }
    }
}

void expect_figures_listed_and_drawn(const fs::path& dir, const std::string& render_output) {
    const json f = json_of(dir / "study.json")["figures"];
    ASSERT_TRUE(f["force_depth"].contains("B")) << f.dump(1);
    EXPECT_EQ(f["force_depth"]["B"], "figures/force_depth_B.json");
    EXPECT_EQ(f["deviation"], "figures/deviation.json");
    EXPECT_EQ(f["sandpiles"], "figures/sandpiles.json");
    for (const char* group : {"sections", "axisymmetric", "bed_view", "run_force_depth"})
        EXPECT_EQ(f[group].size(), 2u) << group;
    // The renders: PNG images that are not one colour.
    std::vector<std::string> listed;
    for (const char* group : {"sections", "axisymmetric", "bed_view"})
        for (const auto& [name, path] : f[group].items()) listed.push_back(path.get<std::string>());
    for (const std::string& path : listed) {
        const testing::Pixels px = testing::read_png(dir / path);
        EXPECT_GT(px.width, 0) << path;
        // Not one colour: the data, axes and labels of each image leave the background.
        EXPECT_GT(testing::colour_spread(px, 0, px.height, 32).off_background, 0.01) << path;
    }
    EXPECT_EQ(listed.size(), 3u * 2u);
    // The charts: chart data, no bitmaps.
    for (const char* png : {"deviation.png", "sandpiles.png", "force_depth_B.png"})
        EXPECT_FALSE(fs::exists(dir / "figures" / png)) << png;
    expect_force_depth_data(json_of(dir / "figures" / "force_depth_B.json"), 2u,
                            "figures/force_depth_B.json");
    for (const auto& [run, path] : f["run_force_depth"].items()) {
        EXPECT_EQ(path, run + "/force_depth.json");
        expect_force_depth_data(json_of(dir / path.get<std::string>()), 1u, path);
        EXPECT_FALSE(fs::exists(dir / run / "force_depth.png")) << run;
    }
    const json deviation = json_of(dir / "figures" / "deviation.json");
    expect_chart_data(deviation, "deviation", "figures/deviation.json");
    ASSERT_EQ(deviation["series"].size(), 1u);
    const json& b = deviation["series"][0];
    EXPECT_EQ(b["material"], "Type B");
    ASSERT_EQ(b["theta_deg"].size(), 2u);
    EXPECT_EQ(b["D_MALT"].size(), 2u);
    EXPECT_EQ(b["D_TS"].size(), 2u);
    std::vector<double> thetas = {b["theta_deg"][0].get<double>(), b["theta_deg"][1].get<double>()};
    std::sort(thetas.begin(), thetas.end());
    EXPECT_NEAR(thetas[0], 30.0, 1e-9);
    EXPECT_NEAR(thetas[1], 60.0, 1e-9);
    const json sandpiles = json_of(dir / "figures" / "sandpiles.json");
    expect_chart_data(sandpiles, "sandpiles", "figures/sandpiles.json");
    ASSERT_EQ(sandpiles["profiles"].size(), 1u);
    EXPECT_EQ(sandpiles["profiles"][0]["material"], "B");
    EXPECT_GT(sandpiles["profiles"][0]["r"].size(), 10u);
    EXPECT_EQ(sandpiles["profiles"][0]["r"].size(), sandpiles["profiles"][0]["h"].size());
    // Every chart has its data; phi(N) only once data/reference/piles/results.json is stored.
    const bool piles =
        fs::exists(fs::path(CONEPEN_SOURCE_DIR) / "data/reference/piles/results.json");
    EXPECT_EQ(render_output.find("piles.json  skipped") == std::string::npos, piles)
        << render_output;
    EXPECT_EQ(fs::is_regular_file(dir / "figures" / "piles.json"), piles);
    std::string others = render_output;
    if (const auto at = others.find("piles.json  skipped"); at != std::string::npos)
        others.erase(at, others.find('\n', at) - at);
    EXPECT_EQ(others.find("skipped"), std::string::npos) << render_output;
}

void expect_report_with_every_section(const fs::path& dir, const fs::path& scratch,
                                      const std::string& report_output) {
    EXPECT_NE(report_output.find((dir / "report.html").string()), std::string::npos)
        << report_output;
    EXPECT_NE(report_output.find((dir / "report.pdf").string()), std::string::npos)
        << report_output;
    const std::string html = text_of(dir / "report.html");
    for (const char* id :
         {"summary", "scene-and-materials", "angle-of-repose", "k-phi", "resistive-force",
          "d-malt-and-d-ts", "stagnant-zone", "speed-against-error", "run-costs", "provenance"})
        EXPECT_NE(html.find(std::string("<h2 id=\"") + id + "\">"), std::string::npos) << id;
    EXPECT_NE(html.find("tiny &lt;pipeline&gt; &amp; co"), std::string::npos);  // escaped
    // The charts are drawn by the report as SVG (reports/charts.py) from the chart data.
    EXPECT_NE(html.find("src=\"report_files/figures/force_depth_B.svg\""), std::string::npos);
    EXPECT_NE(html.find("src=\"report_files/B_cone30/force_depth.svg\""), std::string::npos);
    EXPECT_TRUE(fs::is_regular_file(dir / "report_files" / "figures" / "deviation.svg"));

    // pdftotext breaks lines where it likes and sets subscripts apart: compare without spaces.
    const std::string text =
        without_space(capture("pdftotext " + (dir / "report.pdf").string() + " - 2>/dev/null"));
    for (const char* title : kSectionTitles)
        EXPECT_NE(text.find(without_space(title)), std::string::npos) << title;

    // Pages at 30 dpi: an A4 page is 248 x 351 px; its margins (18 mm top, 20 mm bottom: 21 and
    // 24 px) hold the running header and the page number, so only the body between them is
    // looked at. One line of 9.5 pt text is ~4 px x 190 px at a third ink, ~0.3 % of the body's
    // 248 x 306 px: a body with under 0.1 % of its pixels off the background counts as blank.
    const fs::path pages = scratch / "pages";
    fs::create_directories(pages);
    ASSERT_EQ(std::system(("pdftoppm -r 30 -png " + (dir / "report.pdf").string() + " " +
                           (pages / "page").string())
                              .c_str()),
              0);
    int n = 0;
    for (const auto& e : fs::directory_iterator(pages)) {
        const testing::Pixels px = testing::read_png(e.path());
        ASSERT_GT(px.height, 100) << e.path();
        const testing::ColourSpread s = testing::colour_spread(px, 21, px.height - 24, 32);
        EXPECT_GT(s.colours, 1u) << e.path();
        EXPECT_GT(s.off_background, 0.001) << e.path();
        ++n;
    }
    EXPECT_GE(n, 3);
}

TEST(StudyPipeline, StudyRenderAndReportOfATinyStudy) {
    const TempDir tmp("conepen_study_pipeline");
    const fs::path dir = tmp.path / "study";
    std::ofstream(tmp.path / "tiny.toml") << kStudy;
    const std::string study =
        "--threads 1 study " + (tmp.path / "tiny.toml").string() + " -o " + dir.string();
    const Result s = testing::run("-q " + study);
    ASSERT_EQ(s.status, 0) << s.output;
    expect_study_json_follows_the_contract(dir);
    // A speed-against-error comparison as data/reference/speed_error.json would give it (two
    // settings with made-up costs and errors: only their drawing is tested), so that render
    // draws its chart and lists it.
    json index = json_of(dir / "study.json");
    index["speed_error"] = {{"reference", "test reference"},
                            {"command", "none"},
                            {"figure", nullptr},
                            {"rows",
                             {{{"setting", "coarse"},
                               {"wall_s", 10.0},
                               {"particle_steps", 1e8},
                               {"err_D_MALT", 0.3},
                               {"err_slope", 0.2},
                               {"err_beta_deg", 2.0}},
                              {{"setting", "fine"},
                               {"wall_s", 100.0},
                               {"particle_steps", 1e9},
                               {"err_D_MALT", 0.1},
                               {"err_slope", 0.05},
                               {"err_beta_deg", 1.0}}}}};
    std::ofstream(dir / "study.json") << index.dump(2);
    const Result r = testing::run("render " + dir.string());
    ASSERT_EQ(r.status, 0) << r.output;
    expect_figures_listed_and_drawn(dir, r.output);
    expect_study_json_meets_the_schema(dir);
    EXPECT_EQ(json_of(dir / "study.json")["speed_error"]["figure"], "figures/speed_error.json");
    {
        const json chart = json_of(dir / "figures" / "speed_error.json");
        expect_chart_data(chart, "speed_error", "figures/speed_error.json");
        ASSERT_EQ(chart["points"].size(), 2u);
        EXPECT_EQ(chart["points"][1]["label"], "fine");
        EXPECT_EQ(chart["points"][1]["wall_s"], 100.0);
    }
    const Result report = testing::run("-q report " + dir.string());
    ASSERT_EQ(report.status, 0) << report.output;
    expect_report_with_every_section(dir, tmp.path, report.output);
    EXPECT_NE(text_of(dir / "report.html").find("src=\"report_files/figures/speed_error.svg\""),
              std::string::npos);

    // Run again: the finished runs are kept as they are.
    const std::string before = text_of(dir / "B_cone30" / "run.h5");
    const Result again = testing::run(study);
    ASSERT_EQ(again.status, 0) << again.output;
    EXPECT_NE(again.output.find("finished earlier with the same inputs: kept"), std::string::npos);
    EXPECT_EQ(text_of(dir / "B_cone30" / "run.h5"), before);
    EXPECT_EQ(json_of(dir / "study.json")["runs"].size(), 2u);
    expect_study_json_meets_the_schema(dir);

    // The same index without a run's required key fails the schema, named by its pointer, here
    // and in the report (exit status 2, nothing written).
    json broken = json_of(dir / "study.json");
    broken["runs"][1].erase("D_MALT");
    EXPECT_EQ(schema_violations_of(broken),
              "/runs/1/D_MALT: required key missing (expected: a value for this key)\n");
    try {
        check_against_schema(study_schema(), broken, "study.json");
        ADD_FAILURE() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().key, "/runs/1/D_MALT");
    }
    const fs::path bad = tmp.path / "broken";
    fs::create_directories(bad);
    std::ofstream(bad / "study.json") << broken.dump(2);
    const Result refused = testing::run("-q report " + bad.string());
    EXPECT_EQ(refused.status, 2) << refused.output;
    EXPECT_NE(refused.output.find("/runs/1/D_MALT"), std::string::npos) << refused.output;
    EXPECT_FALSE(fs::exists(bad / "report.html"));
}

TEST(StudyPipeline, AFolderOfRunsReportsThroughAnIndexBuiltFromItsRuns) {
    const TempDir tmp("conepen_run_folder_report");
    const fs::path folder = tmp.path / "loose";
    fs::create_directories(folder / "one");
    const Result sim =
        testing::run("-q simulate " + std::string(CONEPEN_SOURCE_DIR) +
                     "/tests/app/tiny_scene.toml -o " + (folder / "one" / "run.h5").string());
    ASSERT_EQ(sim.status, 0) << sim.output;
    const Result r = testing::run("-q report " + folder.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const json j = json_of(folder / "study.json");
    EXPECT_EQ(schema_violations_of(j), "");
    ASSERT_EQ(j["runs"].size(), 1u);
    EXPECT_EQ(j["runs"][0]["run"], "one");  // the folder's name: unique within the folder
    EXPECT_EQ(j["runs"][0]["material"], "B");
    EXPECT_EQ(j["runs"][0]["cone"], "cone60");
    EXPECT_EQ(j["materials"][0]["name"], "B");
    EXPECT_TRUE(fs::exists(folder / "report.pdf"));

    // The run had no /analysis, so its stagnant zone was measured for the index; once `analyze`
    // has stored one, the index reads it back: the same keys with the same values.
    const json fresh = j["runs"][0];
    EXPECT_TRUE(fresh["sz_found"].is_boolean());
    EXPECT_EQ(fresh["eps"], 0.1);
    EXPECT_TRUE(fresh["face_grains"].is_number_integer()) << fresh["face_grains"];
    ASSERT_EQ(testing::run("-q analyze " + (folder / "one" / "run.h5").string()).status, 0);
    fs::remove(folder / "study.json");
    ASSERT_EQ(testing::run("-q report " + folder.string()).status, 0);
    const json stored = json_of(folder / "study.json")["runs"][0];
    for (const char* key :
         {"eps", "sz_found", "sz_status", "sz_depth_m", "sz_volume_m3", "beta_meas_deg",
          "beta_ci_deg", "face_grains", "face_speed_min", "face_speed_q25", "face_speed_median",
          "sz_grain_volume_m3", "sz_virtual_mass_factor", "beta_eff_deg"})
        EXPECT_EQ(stored[key], fresh[key]) << key;

    // Bad input exits 2: no folder; a study.json the contract refuses (nothing written).
    EXPECT_EQ(testing::run("-q report " + (tmp.path / "none").string()).status, 2);
    const fs::path bad = tmp.path / "bad";
    fs::create_directories(bad);
    std::ofstream(bad / "study.json") << R"({"name": "no other keys"})";
    const Result refused = testing::run("-q report " + bad.string());
    EXPECT_EQ(refused.status, 2) << refused.output;
    EXPECT_NE(refused.output.find("description"), std::string::npos) << refused.output;
    EXPECT_FALSE(fs::exists(bad / "report.html"));
}

}  // namespace
}  // namespace conepen
