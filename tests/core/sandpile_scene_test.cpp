// Scene files of kind = "sandpile" ([sandpile] table, [bed] grain_scale only) and the periodic
// box: a valid file resolves every derived default, and each bad value is an InputError whose
// message names file, line, key, value and the allowed range.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "core/scene.hpp"
#include "core/units.hpp"
#include "scene_test_util.hpp"

namespace conepen {
namespace {

using testing::error_of;
using testing::expect_contains;
using testing::kScenes;
using testing::load;
using testing::replace;

// Type B (1.7 / 2.0 / 2.3 mm, 1:2:1) at grain scale 2.5: d = 5 mm, d_max = 5.75 mm.
std::string pile_scene() {
    return R"(name = "pile"
kind = "sandpile"
[material]
from = "../materials/B.toml"
[bed]
grain_scale = 2.5
[sandpile]
grains = 1000
[numerics]
dt_rayleigh = 0.55
)";
}

std::string penetration_scene() {
    return R"(name = "t"
[material]
from = "../materials/B.toml"
[bed]
width = "100 mm"
height = "50 mm"
[intruder]
from = "../cones/cone60.toml"
radius = "15 mm"
)";
}

// Adds lines to the [sandpile] table.
std::string with_pile(const std::string& lines) {
    return replace(pile_scene(), "grains = 1000\n", "grains = 1000\n" + lines + "\n");
}

TEST(SandpileScene, ValidFileDerivesTheDefaults) {
    const Scene s = load(pile_scene());
    EXPECT_EQ(s.kind, "sandpile");
    EXPECT_EQ(s.material.name, "B");
    EXPECT_DOUBLE_EQ(s.bed.grain_scale, 2.5);
    EXPECT_EQ(s.sandpile.grains, 1000);
    EXPECT_DOUBLE_EQ(s.sandpile.pour_rate, 8.0);
    // Mean grain volume of the scaled mix, the bulk of 1000 grains at psi 0.6 and the toe of
    // a 0.26 rad cone holding it; the box is 3 toes wide.
    const double v =
        kPi / 6 * (std::pow(4.25e-3, 3) + 2 * std::pow(5e-3, 3) + std::pow(5.75e-3, 3)) / 4;
    const double toe = std::cbrt(3 * 1000 * v / 0.6 / (kPi * std::tan(0.26)));
    // Every term is a few roundings of doubles: 1e-12 m is 1e-10 of the 0.1 m box.
    EXPECT_NEAR(s.sandpile.box_width, 3 * toe, 1e-12);
    EXPECT_DOUBLE_EQ(s.bed.width, s.sandpile.box_width);
    EXPECT_NEAR(s.sandpile.inlet_radius, 3 * 5e-3, 1e-15);  // 3 d
    EXPECT_NEAR(s.sandpile.drop_height, 2 * 5e-3, 1e-15);   // 2 d
    EXPECT_NEAR(s.sandpile.kinetic_energy_per_grain, 1e-4 * 2500 * v * 9.81 * 5e-3, 1e-18);
    EXPECT_DOUBLE_EQ(s.sandpile.max_settle_time, 2.0);
}

TEST(SandpileScene, ExplicitValuesWithUnitsReplaceTheDefaults) {
    const Scene s =
        load(with_pile("pour_rate = 20\nbox_width = \"0.2 m\"\ninlet_radius = "
                       "\"12 mm\"\ndrop_height = \"0 mm\"\nmax_settle_time = \"1.5 s\""
                       "\nkinetic_energy_per_grain = \"2e-9 J\""));
    EXPECT_DOUBLE_EQ(s.sandpile.pour_rate, 20.0);
    EXPECT_DOUBLE_EQ(s.sandpile.box_width, 0.2);
    EXPECT_DOUBLE_EQ(s.sandpile.inlet_radius, 0.012);
    EXPECT_DOUBLE_EQ(s.sandpile.drop_height, 0.0);
    EXPECT_DOUBLE_EQ(s.sandpile.max_settle_time, 1.5);
    EXPECT_DOUBLE_EQ(s.sandpile.kinetic_energy_per_grain, 2e-9);
    // phi_min derives a wider box for a flatter pile: toe ~ tan(phi_min)^(-1/3).
    const Scene flat = load(with_pile("phi_min = \"10 deg\""));
    const Scene base = load(pile_scene());
    EXPECT_NEAR(flat.sandpile.box_width / base.sandpile.box_width,
                std::cbrt(std::tan(0.26) / std::tan(deg_to_rad(10))), 1e-12);
}

TEST(SandpileScene, EachBadValueIsRefusedWithItsRange) {
    expect_contains(error_of(replace(pile_scene(), "grains = 1000", "grains = 50")),
                    {"test.toml:8:", "sandpile.grains", "= 50", "[100, 10000000]"});
    expect_contains(error_of(with_pile("pour_rate = 0")),
                    {"test.toml:9:", "sandpile.pour_rate", "= 0", "(0, 1000]"});
    expect_contains(error_of(with_pile("pour_rate = \"8 /s\"")),
                    {"sandpile.pour_rate", "expects 1"});
    // 8 d_max = 46 mm.
    expect_contains(error_of(with_pile("box_width = \"40 mm\"")),
                    {"sandpile.box_width", "\"40 mm\"", "narrower than 8 grain diameters",
                     "box_width >= 0.046 m"});
    expect_contains(error_of(with_pile("inlet_radius = \"5 mm\"")),
                    {"sandpile.inlet_radius", "\"5 mm\"", "[0.00575, "});
    expect_contains(error_of(with_pile("inlet_radius = \"60 mm\"")),
                    {"sandpile.inlet_radius", "exceeds a quarter of the box"});
    expect_contains(error_of(with_pile("drop_height = \"-1 mm\"")),
                    {"sandpile.drop_height", ">= 0 m"});
    expect_contains(error_of(with_pile("drop_height = \"1 m\"")),
                    {"sandpile.drop_height", "\"1 m\"", "[0, "});
    expect_contains(error_of(with_pile("phi_min = \"70 deg\"")),
                    {"sandpile.phi_min", "[5, 60] deg"});
    expect_contains(error_of(with_pile("max_settle_time = \"0 s\"")),
                    {"sandpile.max_settle_time", "> 0 s"});
    expect_contains(error_of(with_pile("kinetic_energy_per_grain = \"1 mm\"")),
                    {"sandpile.kinetic_energy_per_grain", "expects"});
    expect_contains(error_of(with_pile("box_width = \"0.2 m\"\nphi_min = \"10 deg\"")),
                    {"sandpile.phi_min", "contradictory settings"});
    expect_contains(error_of(with_pile("grain = 5")),
                    {"test.toml:9:", "sandpile.grain", "did you mean 'sandpile.grains'"});
}

TEST(SandpileScene, TablesOfOtherKindsAreRefused) {
    expect_contains(error_of(replace(pile_scene(), "grain_scale = 2.5", "width = \"100 mm\"")),
                    {"test.toml:6:", "bed.width", "has no packed bed", "only grain_scale"});
    expect_contains(error_of(pile_scene() + "[intruder]\nfrom = \"../cones/cone60.toml\"\n"),
                    {"intruder", "kind = \"sandpile\" has no intruder"});
    expect_contains(error_of(pile_scene() + "[outputs]\nframes_per_run = 3\n"),
                    {"outputs", "stores the final pile only"});
    expect_contains(error_of(replace(pile_scene(), "[sandpile]\ngrains = 1000\n", "")),
                    {"sandpile", "missing required key"});
    expect_contains(error_of(penetration_scene() + "[sandpile]\ngrains = 1000\n"),
                    {"sandpile", "kind = \"penetration\" has no [sandpile]"});
    expect_contains(error_of(replace(pile_scene(), "\"sandpile\"", "\"pile\"")),
                    {"test.toml:2:", "kind", "one of: penetration, bed, sandpile"});
}

TEST(SandpileScene, ShippedSandpileScenesLoad) {
    for (const char* m : {"A", "B", "C", "D"}) {
        const Scene s = load_scene(kScenes + "sandpile_" + m + ".toml");
        EXPECT_EQ(s.kind, "sandpile");
        EXPECT_EQ(s.material.name, m);
    }
}

TEST(Scene, NonPeriodicBoxIsRefused) {
    for (const char* key : {"periodic_x", "periodic_y"}) {
        const std::string s = replace(penetration_scene(), "height = \"50 mm\"",
                                      "height = \"50 mm\"\n" + std::string(key) + " = false");
        expect_contains(error_of(s), {"test.toml:7:", std::string("bed.") + key, "= false",
                                      "no side walls", "(allowed: true)"});
    }
    const Scene ok = load(replace(penetration_scene(), "height = \"50 mm\"",
                                  "height = \"50 mm\"\nperiodic_x = true\nperiodic_y = true"));
    EXPECT_TRUE(ok.bed.periodic_x);
    EXPECT_TRUE(ok.bed.periodic_y);
}

}  // namespace
}  // namespace conepen
