// The poured sandpile protocol (dem/sandpile.hpp): the rough base stays exactly in place, every
// grain is poured and the pile comes to rest, and Type C (mu 0.8, chi 0.6) piles up far
// steeper than Type A (mu 0.1, chi 0.05).
//
// The engine's tests link the engine alone, so the steepness is read here from the pile's
// height and volume, not from the least-squares flank fit (analysis/repose_fit.hpp): a cone of
// bulk volume V and height H has tan(phi_cone) = H / R with V = pi R^2 H / 3, that is
//   tan(phi_cone) = sqrt(pi H^3 / (3 V)),   V = sum(grain volumes) / psi,  psi = 0.6,
// with H the highest grain top above the base within 2 d of the axis. It underestimates the
// flank angle of a small pile (rounded apex, long toe), so the bounds below are what it gave.
#include "dem/sandpile.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <string>

#include "core/config.hpp"
#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/scene.hpp"

namespace conepen::dem {
namespace {

constexpr double kDeg = kPi / 180.0;

MaterialSpec material(const std::string& type) {
    return material_from_table(ConfigTable::load_file(std::string(CONEPEN_SOURCE_DIR) +
                                                      "/data/materials/" + type + ".toml"));
}

struct PileOutcome {
    SandpileReport report;
    double height = 0;          // apex above the base [m]
    double phi_cone = 0;        // [rad]
    double max_base_shift = 0;  // [m]
    double mean_diameter = 0;   // [m]
    double box_width = 0;       // [m]
};

// 500 grains 2.5 x the paper's size, poured at the default 8 grains per sqrt(d/g) (faster
// pours leave flatter, still-flowing piles: at 40, 1000-grain piles came out 6 deg (A) and
// 21 deg (C) against 16 and 28 deg at 8).
PileOutcome pour(const std::string& type, bool sleep = false) {
    SandpileSpec spec = sandpile_spec_for(material(type), 2.5, 500);
    spec.sleep = sleep;
    System s = sandpile_system(spec);
    const std::vector<Vec3> base_home = s.particles.position;  // ids 0..base-1, unsorted yet
    const auto t0 = std::chrono::steady_clock::now();
    PileOutcome out;
    out.report = pour_sandpile(s, spec);
    out.mean_diameter = spec.mean_diameter();
    out.box_width = spec.box_width;
    double volume = 0;
    const Vec3 axis{out.report.centre_x, out.report.centre_y, 0};
    const Particles& p = s.particles;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.id[i] < out.report.base_grains) {
            out.max_base_shift =
                std::max(out.max_base_shift, norm(p.position[i] - base_home[p.id[i]]));
            continue;
        }
        volume += 4.0 / 3.0 * kPi * std::pow(p.radius[i], 3);
        const Vec3 d = s.box.delta(p.position[i], axis);
        if (std::hypot(d.x, d.y) < 2 * out.mean_diameter)
            out.height = std::max(out.height, p.position[i].z + p.radius[i] - out.report.base_z);
    }
    const double bulk = volume / 0.6;
    out.phi_cone = std::atan(std::sqrt(kPi * std::pow(out.height, 3) / (3 * bulk)));
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf(
        "Type %s%s: %lld base + %lld poured grains, %lld steps, pour %.2f s + settle %.2f s "
        "simulated, %.1f s wall; H = %.2f d, phi_cone = %.1f deg; %.3g moving particle-steps, "
        "%.1f %% asleep (mean over %lld checks)\n",
        type.c_str(), sleep ? " (sleeping)" : "", static_cast<long long>(out.report.base_grains),
        static_cast<long long>(out.report.poured), static_cast<long long>(out.report.steps),
        out.report.pour_time, out.report.settle_time, wall, out.height / out.mean_diameter,
        out.phi_cone / kDeg, static_cast<double>(out.report.moving_particle_steps),
        100 * out.report.asleep_share(), static_cast<long long>(out.report.sleep_checks));
    return out;
}

TEST(Sandpile, SlowTypeCPilesFarSteeperThanTypeA) {
    const PileOutcome c = pour("C");
    const PileOutcome a = pour("A");
    for (const PileOutcome* o : {&c, &a}) {
        EXPECT_EQ(o->report.poured, 500);
        EXPECT_TRUE(o->report.settled);
        // The base is held still as frozen grains: not a bit of drift.
        EXPECT_EQ(o->max_base_shift, 0.0);
    }
    // Measured (seed 1, 13 s on one core for both): C 20.2 deg, H = 3.88 d; A 7.3 deg,
    // H = 1.93 d. With the base held by restoring it after every step (its contacts damped with
    // the pair's reduced mass instead of the poured grain's own) the same pours gave C 22.0 deg,
    // A 3.9 deg. The flank fit of a 500-grain C pile gave 24 deg, of 1000-grain piles
    // 30.5-33.9 deg over three pours: a band of +-4 deg holds that pour-to-pour scatter of ~2 deg
    // twice over. A 500-grain A pile is one or two grains high (H = 1.10 d and 3.2 deg after the
    // lever arms moved to the middle of the overlap, which changed only the round-off of this
    // pour): its height is whether a grain sits on the top, so A is held to what holds for one
    // or two layers, H in [1, 2.5] d, and the comparison to C.
    EXPECT_NEAR(c.phi_cone / kDeg, 20.2, 4.0);
    EXPECT_GT(a.height, 1.0 * a.mean_diameter);
    EXPECT_LT(a.height, 2.5 * a.mean_diameter);
    EXPECT_GT(c.phi_cone - a.phi_cone, 10 * kDeg);
    EXPECT_GT(c.height, 1.5 * a.height);
}

// The same Type C pour with the grains at rest asleep (dem/sleep.hpp): every grain poured, the
// pile at rest, the base untouched, and its steepness that of the awake pour within the band
// of the test above (pour-to-pour scatter about 2 deg, a band of 4: the sleeping pour is
// another realisation of the same chaotic pour, not a copy), while the grains asleep leave
// fewer grains to move per step (measured, seed 1: 16 % asleep over the pour's checks, 0.71
// of the awake pour's moving particle-steps, phi_cone 23.1 against 20.7 deg; at 500 grains most
// of the pile is still flowing while it is poured).
TEST(Sandpile, SleepingGrainsPileAsSteepWithFewerGrainsMoved) {
    const PileOutcome awake = pour("C");
    const PileOutcome asleep = pour("C", true);
    EXPECT_EQ(asleep.report.poured, 500);
    EXPECT_TRUE(asleep.report.settled);
    EXPECT_EQ(asleep.max_base_shift, 0.0);
    EXPECT_GT(asleep.report.sleep_checks, 0);
    EXPECT_EQ(awake.report.sleep_checks, 0);
    EXPECT_GT(asleep.report.asleep_share(), 0.08);
    EXPECT_LT(asleep.report.moving_particle_steps, awake.report.moving_particle_steps);
    EXPECT_NEAR(asleep.phi_cone / kDeg, awake.phi_cone / kDeg, 4.0);
}

struct Stopped {};  // thrown by the chunk hook to stop a pour

// A 200-grain Type B pile stopped after its `nth` chunk of `settling` (pouring or relaxing;
// nth = 0: the stage's last chunk), then resumed from a copy of the System and the state the hook
// saw there (what a checkpoint carries through a file): the pile equals the uninterrupted one bit
// for bit.
void expect_resumed_pile_equals_uninterrupted(bool settling, int nth) {
    const SandpileSpec spec = sandpile_spec_for(material("B"), 2.5, 200);
    System whole = sandpile_system(spec);
    int chunks = 0;
    const SandpileReport uninterrupted = pour_sandpile(
        whole, spec, {}, [&](const SandpileState& st) { chunks += st.settling == settling; });
    if (nth == 0) nth = chunks;
    ASSERT_GE(chunks, nth);

    System stopped = sandpile_system(spec);
    std::optional<System> saved_system;
    SandpileState saved;
    int seen = 0;
    EXPECT_THROW(pour_sandpile(stopped, spec, {},
                               [&](const SandpileState& st) {
                                   if (st.settling == settling && ++seen == nth) {
                                       saved_system = stopped;
                                       saved = st;
                                       throw Stopped{};
                                   }
                               }),
                 Stopped);
    ASSERT_TRUE(saved_system.has_value());
    System resumed = *saved_system;
    const SandpileReport after = pour_sandpile(resumed, spec, {}, {}, &saved);

    ASSERT_EQ(resumed.particles.size(), whole.particles.size());
    EXPECT_EQ(resumed.step, whole.step);
    for (std::size_t i = 0; i < whole.particles.size(); ++i) {
        ASSERT_EQ(resumed.particles.id[i], whole.particles.id[i]) << i;
        ASSERT_EQ(resumed.particles.position[i].x, whole.particles.position[i].x) << i;
        ASSERT_EQ(resumed.particles.position[i].z, whole.particles.position[i].z) << i;
        ASSERT_EQ(resumed.particles.velocity[i].z, whole.particles.velocity[i].z) << i;
    }
    EXPECT_EQ(after.poured, uninterrupted.poured);
    EXPECT_EQ(after.steps, uninterrupted.steps);
    EXPECT_EQ(after.moving_particle_steps, uninterrupted.moving_particle_steps);
    EXPECT_EQ(after.pour_time, uninterrupted.pour_time);
    EXPECT_EQ(after.settle_time, uninterrupted.settle_time);
    EXPECT_EQ(after.kinetic_energy_per_grain, uninterrupted.kinetic_energy_per_grain);
    EXPECT_EQ(after.settled, uninterrupted.settled);
    EXPECT_EQ(after.base_z, uninterrupted.base_z);
}

// The inlet's generator, its height and the pour's clock travel in the state: the grains
// inserted after the resume are the ones the uninterrupted pour inserted.
TEST(Sandpile, PourStoppedBetweenInsertionsResumesToTheSamePile) {
    expect_resumed_pile_equals_uninterrupted(false, 40);
}

// Stopped while the pile relaxes, it resumes with the relaxation's own clock; stopped at the
// check where it came to rest, it takes that check's test first and stops there.
TEST(Sandpile, PileStoppedWhileItRelaxesResumesToTheSamePile) {
    expect_resumed_pile_equals_uninterrupted(true, 3);
    expect_resumed_pile_equals_uninterrupted(true, 0);
}

TEST(Sandpile, SpecDerivesGeometryAndRejectsBadValues) {
    const SandpileSpec spec = sandpile_spec_for(material("B"), 2.5, 3000);
    const double d = spec.mean_diameter();  // 2.0 mm x 2.5 (1:2:1 mix of 1.7, 2.0, 2.3 mm)
    EXPECT_NEAR(d, 0.005, 1e-12);
    // Toe of a 15 deg cone holding 3000 grains at psi 0.6, times 1.5, both sides.
    const double grain = kPi / 6 *
                         (std::pow(4.25e-3, 3) + 2 * std::pow(5e-3, 3) + std::pow(5.75e-3, 3)) /
                         4;  // [m^3]
    const double toe = std::cbrt(3 * 3000 * grain / 0.6 / (kPi * std::tan(0.26)));
    EXPECT_NEAR(spec.box_width, 3 * toe, 1e-12);
    EXPECT_NEAR(spec.pour_rate, 8 / std::sqrt(d / 9.81), 1e-9);
    SandpileSpec bad = spec;
    bad.dt_rayleigh = 1.2;
    try {
        validate(bad);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_EQ(e.where().key, "sandpile.dt_rayleigh");
        EXPECT_EQ(e.value(), "1.2");
    }
    bad = spec;
    bad.box_width = 0.01;
    EXPECT_THROW(validate(bad), InputError);
}

}  // namespace
}  // namespace conepen::dem
