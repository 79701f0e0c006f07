// `conepen simulate` on a kind = "sandpile" scene (a 300-grain Type C pile, ~10 s on one core):
// the run file has the usual layout plus /sandpile with phi, its SEs and the surface points
// (units on each), `info` prints phi +- SE beside the paper's phi and its --json carries the
// keys of a study's sandpile summary.json, `analyze` refuses the run, and a bad scene writes
// nothing.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "core/constants.hpp"
#include "io/h5.hpp"
#include "io/run_file.hpp"
#include "run_conepen.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kDeg = kPi / 180.0;

std::string pile_scene(int grains) {
    return "name = \"pile_C\"\nkind = \"sandpile\"\n[material]\nfrom = \"" +
           std::string(CONEPEN_SOURCE_DIR) +
           "/data/materials/C.toml\"\n[bed]\ngrain_scale = 2.5\n" +
           "[sandpile]\ngrains = " + std::to_string(grains) +
           "\npour_rate = 8\n[numerics]\ndt_rayleigh = 0.55\nseed = 1\n";
}

class SandpileCli : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = fs::temp_directory_path() / ("conepen_sandpile_" + std::to_string(getpid()));
        fs::create_directories(dir_);
        std::ofstream(dir_ / "pile.toml") << pile_scene(300);
        sim_ = testing::run("--threads 1 --quiet simulate " + (dir_ / "pile.toml").string() +
                            " -o " + run_file().string());
    }
    static void TearDownTestSuite() { fs::remove_all(dir_); }
    static fs::path run_file() { return dir_ / "pile.h5"; }

    static inline fs::path dir_;
    static inline testing::Result sim_;
};

TEST_F(SandpileCli, RunFileHoldsThePileAndItsPhi) {
    ASSERT_EQ(sim_.status, 0) << sim_.output;
    // Written under temporary names and renamed: nothing else is left beside the run.
    EXPECT_FALSE(fs::exists(run_file().string() + ".partial"));
    EXPECT_FALSE(fs::exists(run_file().string() + ".sandpile"));
    EXPECT_FALSE(fs::exists(run_file().string() + ".sandpile.partial"));

    const RunReader r(run_file().string());
    EXPECT_EQ(r.scalar("bed", "grains"), 300.0);
    EXPECT_EQ(r.scalar("bed", "settled"), 1.0);
    EXPECT_EQ(r.scalars("scene").at("sandpile/grains").value, 300.0);
    EXPECT_EQ(r.scalars("scene").at("sandpile/box_width").units, "m");
    EXPECT_EQ(r.scalars("scene").count("bed/width"), 0u);  // a pile has no packed bed
    const auto frames = r.frame_names();
    ASSERT_EQ(frames.size(), 1u);
    EXPECT_EQ(static_cast<double>(r.read_frame(frames[0]).size()),
              300.0 + r.scalar("bed", "base_grains"));

    const ScalarTable pile = r.scalars("sandpile");
    for (const char* key : {"phi", "se_fit", "se_sectors", "phi_paper"})
        EXPECT_EQ(pile.at(key).units, "rad") << key;
    for (const char* key : {"r_lo", "r_hi", "apex_h", "toe_r", "height"})
        EXPECT_EQ(pile.at(key).units, "m") << key;
    // Measured with this scene: 12.8 deg (seed 1), 11.5 (seed 2), 13.4 (seed 3), mean 12.6 and
    // sd 1.0 deg, with SE_fit ~0.9 deg each; +-4 deg is four pour-to-pour sd. A 300-grain pile
    // is ~3 d high: far flatter than the material's phi (28-30 deg for 1000-grain C piles), so
    // this checks the pipeline, not the physics.
    const double phi = pile.at("phi").value;
    EXPECT_NEAR(phi / kDeg, 12.6, 4.0) << sim_.output;
    EXPECT_NEAR(pile.at("phi_paper").value / kDeg, 35.6, 1e-9);
    // An SE is a small fraction of the angle, and positive.
    EXPECT_GT(pile.at("se_fit").value, 0.0);
    EXPECT_LT(pile.at("se_fit").value, 0.2 * phi);
    EXPECT_LT(pile.at("r_lo").value, pile.at("r_hi").value);

    h5::Handle f(H5Fopen(run_file().c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    ASSERT_TRUE(f.valid());
    h5::Handle g = h5::open_group(f.get(), "sandpile");
    EXPECT_EQ(h5::read_attr_string(g.get(), "fit_status"), "ok");
    EXPECT_EQ(h5::read_attr_string(g.get(), "material"), "C");
    const auto r_pts = h5::read_doubles(g.get(), "surface_r");
    const auto h_pts = h5::read_doubles(g.get(), "surface_h");
    ASSERT_EQ(r_pts.size(), h_pts.size());
    EXPECT_GE(r_pts.size(), static_cast<std::size_t>(pile.at("points").value));
    h5::Handle ds(H5Dopen2(g.get(), "surface_h", H5P_DEFAULT));
    EXPECT_EQ(h5::read_attr_string(ds.get(), "units"), "m");
    // The points lie on the pile: none higher than its highest grain top.
    for (double h : h_pts) EXPECT_LE(h, pile.at("height").value + 1e-12);
}

TEST_F(SandpileCli, InfoPrintsPhiBesideThePapersAndSummaryKeys) {
    ASSERT_EQ(sim_.status, 0) << sim_.output;
    const auto text = testing::run("info " + run_file().string());
    ASSERT_EQ(text.status, 0) << text.output;
    EXPECT_NE(text.output.find("phi        "), std::string::npos) << text.output;
    EXPECT_NE(text.output.find(" +- "), std::string::npos) << text.output;
    EXPECT_NE(text.output.find("paper 35.6 deg"), std::string::npos) << text.output;
    EXPECT_NE(text.output.find("300 grains poured"), std::string::npos) << text.output;

    const auto js = testing::run("info --json " + run_file().string());
    ASSERT_EQ(js.status, 0) << js.output;
    const json s = json::parse(js.output).at("sandpile");
    for (const char* key :
         {"run", "material", "phi_paper_deg", "phi_measured_deg", "phi_measured_se_deg",
          "fit_status", "n_particles", "n_steps", "wall_s", "particle_steps_per_s"})
        EXPECT_TRUE(s.contains(key)) << key << " missing in " << s.dump();
    EXPECT_EQ(s.at("run"), "pile_C");
    EXPECT_EQ(s.at("material"), "C");
    EXPECT_EQ(s.at("fit_status"), "ok");
    EXPECT_NEAR(s.at("phi_paper_deg").get<double>(), 35.6, 1e-9);
    const RunReader r(run_file().string());
    EXPECT_NEAR(s.at("phi_measured_deg").get<double>(), r.scalar("sandpile", "phi") / kDeg, 1e-9);
    // The SE quoted is the larger of the two estimates.
    EXPECT_NEAR(s.at("phi_measured_se_deg").get<double>(),
                std::max(r.scalar("sandpile", "se_fit"), r.scalar("sandpile", "se_sectors")) / kDeg,
                1e-9);
    EXPECT_EQ(s.at("n_particles").get<double>(), 300.0 + r.scalar("bed", "base_grains"));
    EXPECT_GT(s.at("n_steps").get<double>(), 0.0);
    EXPECT_GT(s.at("particle_steps_per_s").get<double>(), 0.0);
}

TEST_F(SandpileCli, AnalyzeSaysItAnalysesPenetrationRuns) {
    ASSERT_EQ(sim_.status, 0) << sim_.output;
    const auto a = testing::run("analyze " + run_file().string());
    EXPECT_EQ(a.status, 2) << a.output;
    EXPECT_NE(a.output.find("analyses penetration runs"), std::string::npos) << a.output;
}

TEST_F(SandpileCli, BadSandpileSceneWritesNothing) {
    std::ofstream(dir_ / "bad.toml") << pile_scene(50);
    const auto out = dir_ / "bad.h5";
    const auto r = testing::run("simulate " + (dir_ / "bad.toml").string() + " -o " + out.string());
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("sandpile.grains"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("[100, 10000000]"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace conepen
