// Scene files: the shipped scenes load; each kind of bad input is an InputError (exit status 2
// in the CLI) whose message names file, line, key, value and the allowed range.
#include "core/scene.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/time_step.hpp"
#include "core/units.hpp"
#include "scene_test_util.hpp"

namespace conepen {
namespace {

using testing::error_of;
using testing::expect_contains;
using testing::kScenes;
using testing::load;
using testing::replace;

// A valid scene; tests replace one line to break it. Material and cone come from data/.
std::string base_scene() {
    return R"(name = "t"
[material]
from = "../materials/B.toml"
[bed]
width = "100 mm"
height = "50 mm"
[intruder]
from = "../cones/cone60.toml"
radius = "15 mm"
[numerics]
dt_rayleigh = 0.3
)";
}

TEST(Scene, ValidSceneResolvesIncludesAndUnits) {
    const Scene s = load(base_scene());
    EXPECT_EQ(s.material.name, "B");
    EXPECT_DOUBLE_EQ(s.material.friction_grain_grain, 0.2);
    EXPECT_DOUBLE_EQ(s.material.diameters[1], 2.0e-3);
    EXPECT_DOUBLE_EQ(s.material.number_ratio[1], 0.5);  // 1:2:1 normalised
    EXPECT_DOUBLE_EQ(s.intruder.shape.half_angle, 60 * kPi / 180);
    EXPECT_DOUBLE_EQ(s.intruder.shape.radius, 0.015);  // the scene overrides the cone file
    EXPECT_DOUBLE_EQ(s.bed.depth, 0.1);                // defaults to the width
    EXPECT_NEAR(*s.material.repose_angle_paper, 25.0 * kPi / 180, 1e-15);
    EXPECT_NE(s.resolved_toml.find("friction_grain_grain"), std::string::npos);
}

TEST(Scene, ShippedScenesLoad) {
    for (const auto& e : std::filesystem::directory_iterator(kScenes)) {
        if (e.path().extension() != ".toml") continue;
        EXPECT_NO_THROW(load_scene(e.path().string())) << e.path();
    }
}

TEST(Scene, UnknownKeyIsNamedWithLineAndSuggestion) {
    const std::string msg =
        error_of(replace(base_scene(), "height = \"50 mm\"", "hieght = \"50 mm\""));
    expect_contains(msg,
                    {"test.toml:6:", "bed.hieght", "unknown key", "did you mean 'bed.height'"});
    // Unknown keys are reported also when nothing required is missing.
    const std::string extra =
        replace(base_scene(), "height = \"50 mm\"", "height = \"50 mm\"\nwidht = 1");
    expect_contains(error_of(extra),
                    {"test.toml:7:", "bed.widht", "unknown key", "did you mean 'bed.width'"});
}

TEST(Scene, MissingRequiredKey) {
    expect_contains(error_of(replace(base_scene(), "width = \"100 mm\"\n", "")),
                    {"bed.width", "missing required key"});
    expect_contains(error_of(replace(base_scene(), "[intruder]", "[intruderx]")),
                    {"intruder", "missing required key", "intruderx"});
}

TEST(Scene, WrongType) {
    expect_contains(error_of(replace(base_scene(), "width = \"100 mm\"", "width = true")),
                    {"bed.width", "wrong type"});
    expect_contains(error_of(replace(base_scene(), "dt_rayleigh = 0.3", "dt_rayleigh = [0.3]")),
                    {"numerics.dt_rayleigh", "wrong type"});
}

TEST(Scene, UnknownUnitAndWrongDimension) {
    expect_contains(error_of(replace(base_scene(), "\"100 mm\"", "\"100 mmm\"")),
                    {"test.toml:5:", "bed.width", "unknown unit 'mmm'"});
    expect_contains(error_of(replace(base_scene(), "\"100 mm\"", "\"100 mm/s\"")),
                    {"bed.width", "dimension m/s", "expects m"});
}

TEST(Scene, OutOfRangeValuesSayTheAllowedRange) {
    const std::string with_nu = replace(base_scene(), "[bed]", "poisson_ratio = 0.5\n[bed]");
    expect_contains(error_of(with_nu),
                    {"material.poisson_ratio", "= 0.5", "out of range", "[0, 0.5)"});
    const std::string with_e = replace(base_scene(), "[bed]", "restitution = 1.2\n[bed]");
    expect_contains(error_of(with_e), {"material.restitution", "(0, 1]"});
    const std::string with_mu =
        replace(base_scene(), "[bed]", "friction_grain_grain = -0.1\n[bed]");
    expect_contains(error_of(with_mu), {"material.friction_grain_grain", ">= 0"});
    const std::string with_chi = replace(base_scene(), "[bed]", "rolling_chi = -1\n[bed]");
    expect_contains(error_of(with_chi), {"material.rolling_chi", ">= 0"});
    expect_contains(error_of(replace(base_scene(), "\"100 mm\"", "\"-1 mm\"")),
                    {"bed.width", "> 0 m"});
    expect_contains(error_of(replace(base_scene(), "radius = \"15 mm\"", "radius = \"0 mm\"")),
                    {"intruder.radius", "> 0 m"});
    // The overlap guard: 5 % by default, raised up to 25 % on request, never off.
    EXPECT_DOUBLE_EQ(load(base_scene()).numerics.max_overlap, 0.05);
    EXPECT_DOUBLE_EQ(load(base_scene() + "max_overlap = 0.15\n").numerics.max_overlap, 0.15);
    expect_contains(error_of(base_scene() + "max_overlap = 0.3\n"),
                    {"numerics.max_overlap", "0.3", "(0, 0.25]"});
    expect_contains(error_of(base_scene() + "max_overlap = 0\n"), {"numerics.max_overlap"});
}

// Window frames: evenly spaced over the last 1.5 mean diameters of the push by default (Type B:
// d = 0.25 1.7 + 0.5 2.0 + 0.25 2.3 = 2.0 mm, so 3 mm), or over window_travel; none above the
// surface; one frame is the final depth alone.
TEST(Scene, WindowFramesSpanTheLastTravelOfThePush) {
    const std::string out = base_scene() + "[outputs]\nwindow_frames = 4\n";
    const Scene s = load(out);
    EXPECT_NEAR(s.mean_diameter(), 2.0e-3, 1e-15);
    const std::vector<double> z = window_frame_depths(s, 0.010);
    ASSERT_EQ(z.size(), 4u);
    EXPECT_NEAR(z[0], 0.007, 1e-15);
    EXPECT_NEAR(z[1], 0.008, 1e-15);
    EXPECT_NEAR(z[2], 0.009, 1e-15);
    EXPECT_DOUBLE_EQ(z[3], 0.010);
    const Scene own = load(out + "window_travel = \"6 mm\"\n");
    EXPECT_EQ(window_frame_depths(own, 0.004),
              (std::vector<double>{0.002, 0.004}));  // 0, -2 mm left out
    const Scene one = load(base_scene() + "[outputs]\nwindow_frames = 1\n");
    EXPECT_EQ(window_frame_depths(one, 0.010), std::vector<double>{0.010});
    EXPECT_TRUE(window_frame_depths(load(base_scene()), 0.010).empty());  // off by default
    expect_contains(error_of(base_scene() + "[outputs]\nwindow_frames = -1\n"),
                    {"outputs.window_frames", "-1"});
    expect_contains(error_of(out + "window_travel = \"0 mm\"\n"),
                    {"outputs.window_travel", "> 0 m"});
}

TEST(Scene, HalfAngleOutsideZeroToNinetyDegrees) {
    const std::string s =
        replace(base_scene(), "radius = \"15 mm\"", "radius = \"15 mm\"\nhalf_angle = \"90 deg\"");
    expect_contains(error_of(s), {"intruder.half_angle", "(0, 90) deg"});
    const std::string bare =
        replace(base_scene(), "radius = \"15 mm\"", "radius = \"15 mm\"\nhalf_angle = 45");
    expect_contains(error_of(bare), {"did you mean \"45 deg\""});
}

TEST(Scene, GrainMixMustSumToAPositiveNumber) {
    const std::string s = replace(base_scene(), "[bed]", "number_ratio = [0, 0, 0]\n[bed]");
    expect_contains(error_of(s), {"material.number_ratio", "sum to a positive number"});
    const std::string wrong_len = replace(base_scene(), "[bed]", "number_ratio = [1, 2]\n[bed]");
    expect_contains(error_of(wrong_len), {"material.number_ratio", "array has 2 elements"});
}

TEST(Scene, ConeWiderThanTheBoxIsRefused) {
    const std::string s = replace(base_scene(), "radius = \"15 mm\"", "radius = \"60 mm\"");
    expect_contains(error_of(s), {"intruder.radius", "cone wider than the box"});
}

TEST(Scene, GivenBedIsResolvedBesideTheSceneFileAndTheAxisDefaultsToTheBoxCentre) {
    const Scene s = load(replace(base_scene(), "height = \"50 mm\"",
                                 "height = \"50 mm\"\ngrains = \"../beds/settled.txt\""));
    EXPECT_EQ(s.bed.grains,
              std::filesystem::path(kScenes + "../beds/settled.txt").lexically_normal().string());
    EXPECT_EQ(s.cone_axis(), (std::array<double, 2>{0.05, 0.05}));
    EXPECT_TRUE(load(base_scene()).bed.grains.empty());
    const Scene a = load(replace(base_scene(), "radius = \"15 mm\"",
                                 "radius = \"15 mm\"\naxis = [\"30 mm\", 0.07]"));
    EXPECT_EQ(a.cone_axis(), (std::array<double, 2>{0.03, 0.07}));
}

TEST(Scene, ConeAxisOutsideTheBoxIsRefused) {
    const std::string s = replace(base_scene(), "radius = \"15 mm\"",
                                  "radius = \"15 mm\"\naxis = [\"30 mm\", \"100 mm\"]");
    expect_contains(error_of(s),
                    {"test.toml", "intruder.axis", "outside the box", "[0, 0.1) m x [0, 0.1) m"});
    const std::string neg = replace(base_scene(), "radius = \"15 mm\"",
                                    "radius = \"15 mm\"\naxis = [\"-1 mm\", \"10 mm\"]");
    expect_contains(error_of(neg), {"intruder.axis"});
}

TEST(Scene, TimeStepBeyondTheStabilityLimitIsRefused) {
    const std::string s = replace(base_scene(), "dt_rayleigh = 0.3", "dt_rayleigh = 1.5");
    expect_contains(error_of(s), {"numerics.dt_rayleigh", "beyond the engine's stability limit",
                                  "dt <= 0.9 T_R"});
    const std::string big = replace(base_scene(), "dt_rayleigh = 0.3", "dt = \"1 ms\"");
    expect_contains(error_of(big), {"numerics.dt", "stability limit"});
}

TEST(Scene, ContradictorySettings) {
    const std::string s =
        replace(base_scene(), "dt_rayleigh = 0.3", "dt_rayleigh = 0.3\ndt = \"1 us\"");
    expect_contains(error_of(s), {"contradictory settings", "either dt"});
    const std::string both =
        replace(base_scene(), "radius = \"15 mm\"",
                "radius = \"15 mm\"\nstop_depth = \"10 mm\"\nmargin = \"1 mm\"");
    expect_contains(error_of(both), {"intruder.margin", "contradictory"});
}

TEST(Scene, SleepingGrainsTakeASpeedAndALoadAndNotFreezingBesideThem) {
    const Scene plain = load(base_scene());
    EXPECT_FALSE(plain.numerics.sleep);
    const Scene sc = load(base_scene() + "sleep = true\nsleep_speed = \"2 mm/s\"\n");
    EXPECT_TRUE(sc.numerics.sleep);
    EXPECT_DOUBLE_EQ(sc.numerics.sleep_speed, 2e-3);
    EXPECT_DOUBLE_EQ(sc.numerics.sleep_load, 1.0);
    expect_contains(error_of(base_scene() + "sleep = true\nsleep_speed = \"2 mm\"\n"),
                    {"numerics.sleep_speed"});
    expect_contains(error_of(base_scene() + "sleep = true\nsleep_load = 0\n"),
                    {"numerics.sleep_load", "(0, 10]"});
    expect_contains(error_of(base_scene() + "sleep = true\nfreeze_beyond = 3\n"),
                    {"numerics.sleep", "far-field freezing", "freeze_beyond = 0"});
}

TEST(Scene, FileNotFoundAndSyntaxErrors) {
    try {
        load_scene(kScenes + "no_such_scene.toml");
        FAIL();
    } catch (const InputError& e) {
        expect_contains(e.what(), {"no_such_scene.toml", "not found"});
    }
    expect_contains(error_of(replace(base_scene(), "[material]", "[material")),
                    {"test.toml:2:", "TOML syntax error"});
    expect_contains(error_of(replace(base_scene(), "../materials/B.toml", "../materials/Z.toml")),
                    {"test.toml:3:", "material.from", "Z.toml", "not found"});
}

TEST(TimeStep, RayleighTimeOfThePapersGrainsAndDt) {
    MaterialSpec m;  // E = 1 GPa, nu = 0.25, rho = 2500 (Table 1)
    // T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766) with G = E / 2.5 = 4e8 Pa:
    // pi * 0.85e-3 * 2.5e-3 / 0.917375 = 7.2772e-6 s; the paper's 4 us is 0.55 T_R.
    EXPECT_NEAR(rayleigh_time(m, 0.85e-3), 7.2772e-6, 1e-9);
    EXPECT_NEAR(4e-6 / rayleigh_time(m, 0.85e-3), 0.5497, 1e-3);
}

}  // namespace
}  // namespace conepen

namespace conepen {
namespace {

// The message names what it has: file and line, key and value, the problem, the allowed range;
// a value without a key (a path) is not printed as "= value".
TEST(InputErrorText, NamesFileLineKeyValueAndRange) {
    const InputError keyed({"scene.toml", 12, "numerics.dt"}, "-1 s", "must be positive",
                           "(0, 1e-3] s");
    EXPECT_STREQ(
        keyed.what(),
        "scene.toml:12: key 'numerics.dt' = -1 s: must be positive (allowed: (0, 1e-3] s)");
    const InputError path({"out/deck", 0, ""}, "/no/such", "parent directory does not exist");
    EXPECT_STREQ(path.what(), "out/deck: /no/such: parent directory does not exist");
    const InputError bare({"out/run.h5", 0, ""}, "", "no such run file");
    EXPECT_STREQ(bare.what(), "out/run.h5: no such run file");
}

}  // namespace
}  // namespace conepen
