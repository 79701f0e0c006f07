// The LIGGGHTS deck writer: the commands a small scene produces, the numbers derived from the
// scene, atomic writing, and that every paper scene (5 cones x 4 materials) is exportable.
#include "io/liggghts_deck.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "core/scene.hpp"
#include "io/cone_stl.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;

class TempDir {
  public:
    TempDir()
        : path_(fs::temp_directory_path() / ("conepen_deck_test_" + std::to_string(::getpid()))) {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() { fs::remove_all(path_); }
    std::string operator/(const std::string& name) const { return (path_ / name).string(); }
    const fs::path& path() const { return path_; }

  private:
    fs::path path_;
};

std::string read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool has_line(const std::string& text, const std::string& line) {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        if (l == line) return true;
    return false;
}

// 2 mm grains of one size make the counts easy to check by hand.
const char* kSmall = R"(
name = "deck_test"
[material]
from = "../../data/materials/C.toml"
diameters = ["2 mm"]
number_ratio = [1]
[bed]
width = "40 mm"
height = "20 mm"
[intruder]
from = "../../data/cones/cone45.toml"
radius = "10 mm"
start_gap = "2 mm"
margin = "1 mm"
[numerics]
dt = "4 us"
force_every = 50
[outputs]
frame_depths = ["0 mm", "5 mm", "30 mm"]
)";

Scene small_scene() {
    return load_scene_string(kSmall,
                             std::string(CONEPEN_SOURCE_DIR) + "/tests/liggghts/inline.toml");
}

TEST(LiggghtsDeck, PlanFollowsFromTheScene) {
    const DeckPlan p = plan_liggghts_deck(small_scene(), {});
    // N = psi W D h / (pi d^3 / 6) = 0.6 * 0.04^2 * 0.02 / 4.18879e-9 = 4583.66 -> 4584.
    EXPECT_EQ(p.grains, 4584);
    EXPECT_DOUBLE_EQ(p.dt, 4e-6);
    EXPECT_DOUBLE_EQ(p.skin, 0.25 * 0.002);
    // (gap + R / tan 45 + margin) / (v dt) = (2 + 10 + 1) mm / (0.05 m/s * 4 us) = 65000.
    EXPECT_EQ(p.penetration_steps, 65000);
    // Frames at z_p = 0 and 5 mm: (2 + z_p) mm / 0.2 um per step; 30 mm is never reached.
    ASSERT_EQ(p.frames.size(), 2u);
    EXPECT_EQ(p.frames[0].step, 10000);
    EXPECT_EQ(p.frames[1].step, 35000);
    EXPECT_NEAR(p.frames[1].tip_depth, 0.005, 1e-12);
    EXPECT_EQ(p.frames[1].file, "frames/frame_00035000.txt");
    // Insertion at psi = 0.3 fills twice the settled height.
    EXPECT_NEAR(p.insert_height, 0.04, 1e-4);
    EXPECT_GE(p.box_height, p.insert_height);

    // Window frames over the last 1.5 d = 3 mm of the push, z_p = 8, 9.5, 11 mm: steps 50000,
    // 57500 and the last, 65000.
    Scene w = small_scene();
    w.outputs.window_frames = 3;
    const DeckPlan q = plan_liggghts_deck(w, {});
    ASSERT_EQ(q.frames.size(), 5u);
    EXPECT_EQ(q.frames[2].step, 50000);
    EXPECT_EQ(q.frames[3].step, 57500);
    EXPECT_EQ(q.frames[4].step, 65000);
    EXPECT_NEAR(q.frames[4].tip_depth, 0.011, 1e-12);
}

TEST(LiggghtsDeck, WritesTheExpectedCommands) {
    TempDir tmp;
    const std::string dir = tmp / "deck";
    write_liggghts_deck(small_scene(), dir, {});
    const std::string in = read(dir + "/in.cone");
    EXPECT_TRUE(has_line(in,
                         "pair_style gran model hertz tangential history rolling_friction "
                         "epsd3 torsionTorque on"));
    EXPECT_TRUE(has_line(in,
                         "fix mat_E all property/global youngsModulus peratomtype 1000000000 "
                         "1000000000"));
    EXPECT_TRUE(has_line(in, "fix mat_nu all property/global poissonsRatio peratomtype 0.25 0.25"));
    EXPECT_TRUE(has_line(in,
                         "fix mat_e all property/global coefficientRestitution "
                         "peratomtypepair 2 0.9 0.9 0.9 0.9"));
    // Preparation friction first, then Type C's own values, in this order.
    const auto prep = in.find("coefficientFriction peratomtypepair 2 0.5 0.3 0.3 0.3");
    const auto fin = in.find("coefficientFriction peratomtypepair 2 0.8 0.3 0.3 0.3");
    ASSERT_NE(prep, std::string::npos);
    ASSERT_NE(fin, std::string::npos);
    EXPECT_LT(prep, fin);
    EXPECT_NE(in.find("coefficientRollingFriction peratomtypepair 2 0.315 0.315 0.315 0.315"),
              std::string::npos);
    EXPECT_TRUE(has_line(in, "fix mat_c all property/global rollingStiffness scalar 1"));
    EXPECT_TRUE(has_line(in, "fix cone_move all move/mesh mesh cone linear 0.0 0.0 -0.05"));
    EXPECT_TRUE(has_line(in,
                         "write_dump all custom frames/frame_00035000.txt id type radius x y z "
                         "vx vy vz omegax omegay omegaz modify sort id"));
    EXPECT_NE(in.find("fix force_out all print 50 "), std::string::npos);
    EXPECT_NE(in.find("particles_in_region 4584 region fill"), std::string::npos);
    EXPECT_NE(in.find("particletemplate/sphere"), std::string::npos);
    EXPECT_NE(in.find("particledistribution/discrete/numberbased"), std::string::npos);
    EXPECT_TRUE(has_line(in, "timestep 4e-06"));
    EXPECT_TRUE(has_line(in, "boundary p p f"));
    // The mapping and its differences are documented in the deck itself.
    EXPECT_NE(in.find("10 % stiffer"), std::string::npos);
    EXPECT_NE(in.find("no separate twisting"), std::string::npos);

    const std::string run = read(dir + "/run.sh");
    EXPECT_NE(run.find("-np \"$ranks\" \"${LIGGGHTS:-liggghts}\" -in in.cone"), std::string::npos);
    EXPECT_NE(run.find("> screen.txt"), std::string::npos);
    EXPECT_EQ(run.find("-screen none"), std::string::npos);
    EXPECT_NE(fs::status(dir + "/run.sh").permissions() & fs::perms::owner_exec, fs::perms::none);

    const auto manifest = nlohmann::json::parse(read(dir + "/conepen_deck.json"));
    EXPECT_EQ(manifest["penetration_steps"], 65000);
    EXPECT_EQ(manifest["frames"].size(), 2u);

    // The STL is the scene's cone: 96 facets around, no shaft -> 192 triangles.
    const std::string stl = read(dir + "/cone.stl");
    std::size_t facets = 0;
    for (auto at = stl.find("facet normal"); at != std::string::npos;
         at = stl.find("facet normal", at + 1))
        ++facets;
    EXPECT_EQ(facets, 192u);
    // Nothing is left behind next to the deck.
    for (const auto& e : fs::directory_iterator(tmp.path()))
        EXPECT_EQ(e.path().filename(), "deck") << e.path();
}

TEST(LiggghtsDeck, ExistingDirectoryNeedsOverwrite) {
    TempDir tmp;
    const std::string dir = tmp / "deck";
    write_liggghts_deck(small_scene(), dir, {});
    EXPECT_THROW(write_liggghts_deck(small_scene(), dir, {}), InputError);
    DeckOptions o;
    o.overwrite = true;
    o.ranks = 4;
    write_liggghts_deck(small_scene(), dir, o);
    EXPECT_NE(read(dir + "/run.sh").find("ranks=\"${1:-4}\""), std::string::npos);
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(tmp.path())) ++entries;
    EXPECT_EQ(entries, 1u);
}

TEST(LiggghtsDeck, BadOptionsWriteNothing) {
    TempDir tmp;
    DeckOptions o;
    o.box_height = 0.01;  // below the 40 mm insertion region
    try {
        write_liggghts_deck(small_scene(), tmp / "deck", o);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("box_height"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::is_empty(tmp.path()));
}

TEST(LiggghtsDeck, EveryPaperSceneIsExportable) {
    // The paper's full-size set-up (Section 2.2): 300 x 300 x 180 mm, psi = 0.60, 50 mm/s,
    // five cones x four materials; plus a bed-only scene with closed side walls.
    TempDir tmp;
    int written = 0;
    for (const char* cone : {"cone15", "cone30", "cone45", "cone60", "cone75"})
        for (const char* mat : {"A", "B", "C", "D"}) {
            const std::string text = fmt::format(
                "name = \"{0}_{1}\"\n[material]\nfrom = \"../materials/{1}.toml\"\n"
                "[bed]\nwidth = \"300 mm\"\nheight = \"180 mm\"\n"
                "[intruder]\nfrom = \"../cones/{0}.toml\"\n[numerics]\ndt = \"4 us\"\n",
                cone, mat);
            const Scene s =
                load_scene_string(text, std::string(CONEPEN_SOURCE_DIR) + "/data/scenes/x.toml");
            const DeckPlan p = write_liggghts_deck(s, tmp / s.name, {});
            // About 2.3e6 grains, as the paper states (psi W D h / <V> with 1:2:1 of 1.7/2/2.3 mm).
            EXPECT_NEAR(p.grains, 2.3e6, 0.1e6);
            ++written;
        }
    EXPECT_EQ(written, 20);
    // Scene files refuse non-periodic boxes (conepen's engine has no side walls), but the deck
    // writer supports LIGGGHTS' walls: a scene changed in code exercises that branch.
    Scene bed = load_scene_string(
        "name = \"bed\"\nkind = \"bed\"\n[material]\nfrom = \"../materials/B.toml\"\n"
        "[bed]\nwidth = \"30 mm\"\nheight = \"10 mm\"\n",
        std::string(CONEPEN_SOURCE_DIR) + "/data/scenes/x.toml");
    bed.bed.periodic_x = false;
    const DeckPlan p = write_liggghts_deck(bed, tmp / "bed", {});
    ASSERT_EQ(p.frames.size(), 1u);
    const std::string in = read(tmp / "bed/in.cone");
    EXPECT_TRUE(has_line(in, "boundary f p f"));
    EXPECT_NE(in.find("xplane 0.03"), std::string::npos);
    EXPECT_EQ(in.find("mesh/surface"), std::string::npos);
    EXPECT_FALSE(fs::exists(tmp / "bed/cone.stl"));
}

}  // namespace
}  // namespace conepen
