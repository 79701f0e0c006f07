// Numerically hard scenes on a small bed (tests/dem/small_bed.hpp): the sharpest and bluntest
// cones, frictionless and Type D grains, one grain, no grain, the fastest pushes. Each either
// runs to its final depth with finite, resisting forces and a quiet energy watch, or is
// refused with a message that says why; none may end in NaN or a crash.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <string>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "dem/bed.hpp"
#include "dem/scene_setup.hpp"
#include "small_bed.hpp"

namespace conepen::dem {
namespace {

using testing::SmallBed;

struct Outcome {
    bool finished = false;
    std::string failure;  // RuntimeFailure message when it did not finish
    BedReport bed;
    double final_depth = 0;    // z_p reached [m]
    double peak_force_z = 0;   // largest F_z over the push [N]
    double final_force_z = 0;  // F_z of the last sample [N]
    double peak_overlap = 0;   // largest sampled delta / r_min over the push [-]
    bool all_finite = true;    // every sample's force and KE finite
    std::int64_t samples = 0, steps = 0;
};

Outcome push(const SmallBed& spec) {
    const Scene sc = spec.scene();
    System s = system_for_scene(sc, 1);
    Outcome o;
    o.bed = prepare_bed(s, sc);
    PenetrationHooks hooks;
    hooks.sample = [&](const PenetrationSample& p) {
        ++o.samples;
        o.all_finite = o.all_finite && std::isfinite(p.force.x) && std::isfinite(p.force.y) &&
                       std::isfinite(p.force.z) && std::isfinite(p.kinetic_energy);
        o.peak_force_z = std::max(o.peak_force_z, p.force.z);
        o.final_force_z = p.force.z;
        o.final_depth = p.tip_depth;
        o.peak_overlap = std::max(o.peak_overlap, p.max_overlap);
    };
    try {
        o.steps = run_penetration(s, sc, o.bed, hooks).steps;
        o.finished = true;
    } catch (const RuntimeFailure& e) {
        o.failure = e.what();
    }
    std::printf(
        "%d grains, psi %.3f: %s at z_p = %.2f mm after %lld steps, peak F_z = %.4g N, "
        "final F_z = %.4g N%s%s\n",
        static_cast<int>(o.bed.grains), o.bed.psi_bulk, o.finished ? "finished" : "stopped",
        1e3 * o.final_depth, static_cast<long long>(o.steps), o.peak_force_z, o.final_force_z,
        o.failure.empty() ? "" : ": ", o.failure.c_str());
    return o;
}

// A finished push reached its final depth with finite forces that resist it.
void expect_healthy(const Outcome& o, double final_depth) {
    ASSERT_TRUE(o.finished) << o.failure;
    EXPECT_TRUE(o.all_finite);
    // The last sample is taken on the step that reaches the final depth: within one step.
    EXPECT_NEAR(o.final_depth, final_depth, 1e-4);
    EXPECT_GT(o.peak_force_z, 0.0);
}

TEST(HardCases, FiveDegreeConeRunsIntoASmallBed) {
    SmallBed b;
    b.intruder_extra = "half_angle = \"5 deg\"";
    b.radius = "3 mm";  // H = R / tan 5 deg = 34 mm: the tip goes 8 mm deep
    b.depth = "stop_depth = \"8 mm\"";
    expect_healthy(push(b), 8e-3);
}

TEST(HardCases, EightyFiveDegreeConeRunsIntoASmallBed) {
    SmallBed b;
    b.intruder_extra = "half_angle = \"85 deg\"";  // H = 0.7 mm: almost a flat punch
    const Outcome o = push(b);
    expect_healthy(o, 8e-3 / std::tan(85 * kPi / 180) + 2e-3);
}

TEST(HardCases, FrictionlessGrainsWithoutRollingResistance) {
    SmallBed b;
    b.material_extra = "friction_grain_grain = 0.0\nfriction_object_grain = 0.0\nrolling_chi = 0.0";
    expect_healthy(push(b), 8e-3 / std::tan(kPi / 3) + 2e-3);
}

// Type D (mu_gg = 1, chi = 1) jams this coarse bed (R / d = 1.6, four grain layers): measured
// here, the cone stops near z_p = 0.6 mm at F_z ~ 7 N, 15x the bed's weight, when a grain's
// overlap with the cone reaches the 5 % limit, at any dt (0.1 and 0.4 T_R) and speed (10 and
// 50 mm/s). What must hold is that it runs or stops with that message, never with NaN; and
// that each of its two frictions alone (mu = 1 with chi = 0, chi = 1 with mu = 0.2) runs.
TEST(HardCases, TypeDFrictionRunsOrStopsAtTheOverlapLimitAndEachHalfRuns) {
    SmallBed d;
    d.material = "D";
    const Outcome o = push(d);
    EXPECT_TRUE(o.all_finite);
    if (!o.finished) {
        EXPECT_NE(o.failure.find("overlap of grain"), std::string::npos) << o.failure;
        EXPECT_NE(o.failure.find("limit 5 %"), std::string::npos) << o.failure;
    }
    SmallBed sliding = d, rolling = d;
    sliding.material_extra = "rolling_chi = 0.0";
    rolling.material_extra = "friction_grain_grain = 0.2";
    const double final_depth = 8e-3 / std::tan(kPi / 3) + 2e-3;
    expect_healthy(push(sliding), final_depth);
    expect_healthy(push(rolling), final_depth);
}

// The samples carry the largest overlap of every step since the one before (not just the
// overlap at the sampled step), and the scene's numerics.max_overlap is the guard: the same
// push with the guard set below its measured peak stops, naming the limit.
TEST(HardCases, SampledPeakOverlapIsTheGuardsMeasure) {
    SmallBed b;
    const Outcome free_run = push(b);
    expect_healthy(free_run, 8e-3 / std::tan(kPi / 3) + 2e-3);
    EXPECT_GT(free_run.peak_overlap, 0.0);
    EXPECT_LE(free_run.peak_overlap, 0.05);

    SmallBed guarded = b;
    const double limit = 0.5 * free_run.peak_overlap;
    guarded.numerics_extra = fmt::format("max_overlap = {}", limit);
    const Scene sc = guarded.scene();
    System s = system_for_scene(sc, 1);
    EXPECT_EQ(s.max_overlap_ratio, limit);
    // The same bed (the deposition's own overlaps are not the point here), then the guard.
    s.max_overlap_ratio = 0.05;
    const BedReport bed = prepare_bed(s, sc);
    s.max_overlap_ratio = limit;
    double sampled = 0;
    PenetrationHooks hooks;
    hooks.sample = [&](const PenetrationSample& p) { sampled = std::max(sampled, p.max_overlap); };
    try {
        run_penetration(s, sc, bed, hooks);
        ADD_FAILURE() << "the push did not stop at the overlap limit " << limit;
    } catch (const RuntimeFailure& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("overlap of grain"), std::string::npos) << msg;
        EXPECT_NE(msg.find(fmt::format("limit {:.3g} %", 100 * limit)), std::string::npos) << msg;
        // It says where the grain is: in the bed (20 mm of grains on the floor, so under
        // 22 mm), within the 40 mm box's half diagonal of the axis, and with the tip between
        // the surface and its final depth, 4.6 + 2 mm below it (height and depth add up to the
        // tip's height above the floor).
        std::smatch m;
        ASSERT_TRUE(
            std::regex_search(msg, m,
                              std::regex(R"(\(([-0-9.e+]+) mm above the floor, ([-0-9.e+]+) mm )"
                                         R"(from the cone axis, ([-0-9.e+]+) mm below the tip\))")))
            << msg;
        const double above_floor = std::stod(m[1]), off_axis = std::stod(m[2]),
                     below_tip = std::stod(m[3]);
        EXPECT_GT(above_floor, 0.0);
        EXPECT_LT(above_floor, 22.0);
        EXPECT_GE(off_axis, 0.0);
        EXPECT_LE(off_axis, 20.0 * std::sqrt(2.0));
        EXPECT_GT(above_floor + below_tip, 20.0 - 8.0 / std::tan(kPi / 3) - 2.0 - 1.0);
        EXPECT_LT(above_floor + below_tip, 22.0);
    }
    // Before it stopped, no sample exceeded the guard.
    EXPECT_LE(sampled, limit);
}

// One grain (packing_fraction sized for a single grain in the box): it settles on the floor;
// the cone, which has no bed surface to start from, is refused with the reason.
TEST(HardCases, SingleGrainSettlesAndItsPushIsRefused) {
    SmallBed b;
    b.bed_extra = "packing_fraction = 0.0021";  // 0.0021 x 32 cm^3 / 0.0676 cm^3 = 1 grain
    const Scene sc = b.scene();
    System s = system_for_scene(sc, 1);
    const BedReport bed = prepare_bed(s, sc);
    ASSERT_EQ(bed.grains, 1);
    // At rest on the floor: z = r - delta with the Hertz overlap under its own weight
    // (delta / r ~ 1e-4 here); 1e-3 r covers it.
    EXPECT_NEAR(s.particles.position[0].z, s.particles.radius[0], 1e-3 * s.particles.radius[0]);
    try {
        run_penetration(s, sc, bed, {});
        ADD_FAILURE() << "a push into one grain ran";
    } catch (const RuntimeFailure& e) {
        std::printf("%s\n", e.what());
        EXPECT_NE(std::string(e.what()).find("free surface"), std::string::npos) << e.what();
    }
}

TEST(HardCases, EmptyBedIsRefused) {
    SmallBed b;
    b.bed_extra = "packing_fraction = 0.0005";  // rounds to 0 grains
    const Scene sc = b.scene();
    System s = system_for_scene(sc, 1);
    try {
        prepare_bed(s, sc);
        ADD_FAILURE() << "an empty bed was prepared";
    } catch (const RuntimeFailure& e) {
        EXPECT_NE(std::string(e.what()).find("no grain"), std::string::npos) << e.what();
    }
}

// Speed: the scene parser accepts any positive speed. Measured on this bed (E = 0.1 GPa):
// 0.5 m/s runs (peak overlap 3.5 %), 1 m/s stops at z_p = 2 mm at the overlap limit, 20 m/s at
// the first contact. Fast pushes must run or stop with the overlap or cone message, no NaN.
TEST(HardCases, FastPushesRunOrStopWithAClearMessage) {
    SmallBed fast;
    fast.intruder_extra = "speed = \"0.5 m/s\"";
    expect_healthy(push(fast), 8e-3 / std::tan(kPi / 3) + 2e-3);
    SmallBed faster;
    faster.intruder_extra = "speed = \"20 m/s\"";
    const Outcome o = push(faster);
    EXPECT_TRUE(o.all_finite);
    ASSERT_FALSE(o.finished);
    EXPECT_NE(o.failure.find("unstable at step"), std::string::npos) << o.failure;
    EXPECT_TRUE(o.failure.find("overlap") != std::string::npos ||
                o.failure.find("inside the cone") != std::string::npos)
        << o.failure;
}

TEST(HardCases, LargestAcceptedDtOnTheDenseBed) {
    SmallBed b;
    b.dt_rayleigh = 0.9;
    expect_healthy(push(b), 8e-3 / std::tan(kPi / 3) + 2e-3);
}

}  // namespace
}  // namespace conepen::dem
