// The energy watch: its energy is the all-pairs sum, it stays quiet on healthy runs (the
// margins printed here are where its tolerance comes from), it stops a run whose time step is
// far beyond the stability limit and a run that is handed energy from nowhere, and it costs
// far less than 2 % of the step time.
#include "dem/energy_watch.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "core/error.hpp"
#include "core/time_step.hpp"
#include "dem/bed.hpp"
#include "dem/integrator.hpp"
#include "dem/scene_setup.hpp"
#include "dem_test_util.hpp"
#include "small_bed.hpp"

namespace conepen::dem {
namespace {

using testing::Prepared;
using testing::prepared;
using testing::SmallBed;

double rayleigh_of(const Scene& sc) {
    const auto d = sc.scaled_diameters();
    return rayleigh_time(sc.material, 0.5 * *std::min_element(d.begin(), d.end()));
}

TEST(EnergyWatch, EnergyIsTheAllPairsSumOfKineticGravityAndHertz) {
    Prepared p = prepared(SmallBed{});
    System& s = p.system;
    advance(s, 50);  // some motion, and contacts with springs
    // Without tangential springs the watch's energy is exactly the O(N^2) sum of the tests'
    // helper (same formulas, summed in another order: agreement to rounding, 1e-12).
    for (auto& h : s.neighbors.history_by_slot) h.reset();
    for (auto& h : s.particles.floor_history) h.reset();
    const MechanicalEnergy e = mechanical_energy(s);
    const double expected = testing::total_energy(s, s.materials.grain.normal.effective_youngs);
    EXPECT_GT(e.elastic, 0.0);
    EXPECT_NEAR(e.total(), expected, 1e-12 * std::abs(expected));
}

// Healthy runs at the default and at the largest accepted dt: the largest growth any check saw,
// relative to E_kin + E_elastic + |W|, is printed and stays below the tolerance (0.05).
TEST(EnergyWatch, QuietOnHealthyPenetrationAtDefaultAndLargestDt) {
    for (double dtr : {0.4, kMaxDtOverRayleigh}) {
        SmallBed spec;
        spec.dt_rayleigh = dtr;
        Prepared p = prepared(spec);
        EnergyWatchSettings measure;
        measure.check_every = 200;
        measure.relative_tolerance = 1e9;  // record, never fire
        const EnergyWatchStats w =
            run_penetration(p.system, p.scene, p.bed, PenetrationHooks{}, measure).energy;
        std::printf("dt = %.2f T_R: %lld checks, largest relative growth %.4f\n", dtr,
                    static_cast<long long>(w.checks), w.largest_relative_growth);
        EXPECT_GT(w.checks, 5);
        EXPECT_LT(w.largest_relative_growth, EnergyWatchSettings{}.relative_tolerance);
    }
}

// A bed settling from its lattice (no cone, no work): the watch sees no growth beyond 1e-2 of
// its tolerance (measured: 2e-4).
TEST(EnergyWatch, QuietWhileABedSettles) {
    const Scene sc = SmallBed{}.scene();
    System s = system_for_scene(sc, 1);
    const auto d = sc.scaled_diameters();
    insert_lattice(s, d, sc.material.number_ratio,
                   grain_count_for(s.box.lx * s.box.ly, sc.bed.height, sc.bed.packing_fraction,
                                   mean_grain_volume(sc.material, sc.bed.grain_scale)),
                   sc.numerics.seed);
    prepare_neighbors(s, sc.numerics.skin * 5e-3);
    initialize(s);
    EnergyWatch w;
    w.start(s);
    for (int k = 0; k < 10000; ++k) {
        advance(s, 1);
        w.after_step(s);
    }
    std::printf("settling: %lld checks, largest relative growth %.2e\n",
                static_cast<long long>(w.checks()), w.largest_relative_growth());
    EXPECT_EQ(w.checks(), 50);
    EXPECT_LT(w.largest_relative_growth(), 1e-2 * EnergyWatchSettings{}.relative_tolerance);
}

// dt = 2.5 T_R, let through by setting it on the System (the scene parser refuses it), with
// the overlap limit lifted so that only the energy watch can stop the run. (At 4 T_R a grain
// leaves through the floor within the first step, which the integrator's own check reports.)
TEST(EnergyWatch, StopsATimeStepFarBeyondTheLimit) {
    Prepared p = prepared(SmallBed{});
    System& s = p.system;
    s.dt = 2.5 * rayleigh_of(p.scene);
    s.max_overlap_ratio = 1.0;
    // Checked every step: the energy grows by orders of magnitude within a few steps, and a
    // sparser check let a grain pass through the floor first on some round-off of the bed.
    EnergyWatchSettings ws;
    ws.check_every = 1;
    try {
        run_penetration(s, p.scene, p.bed, {}, ws);
        ADD_FAILURE() << "the run at 4 T_R finished";
    } catch (const RuntimeFailure& e) {
        const std::string msg = e.what();
        std::printf("%s\n", msg.c_str());
        EXPECT_NE(msg.find("mechanical energy grew"), std::string::npos) << msg;
        EXPECT_NE(msg.find("unstable at step"), std::string::npos) << msg;
        EXPECT_NE(msg.find("kinetic"), std::string::npos) << msg;
    }
}

// Energy from nowhere: every grain is kicked upwards by 0.1 m/s between two checks of a bed at
// rest. The same run without the kick passes every check.
TEST(EnergyWatch, StopsInjectedEnergyAndPassesTheSameRunWithout) {
    for (bool inject : {false, true}) {
        Prepared p = prepared(SmallBed{});
        System& s = p.system;
        EnergyWatch w;  // the defaults the penetration loop uses
        w.start(s);
        auto run = [&] {
            for (int k = 0; k < 2000; ++k) {
                advance(s, 1);
                if (inject && k == 1000)
                    for (auto& v : s.particles.velocity) v.z += 0.1;
                w.after_step(s);
            }
        };
        if (inject) {
            EXPECT_THROW(run(), RuntimeFailure);
        } else {
            EXPECT_NO_THROW(run());
            EXPECT_GE(w.checks(), 9);
        }
    }
}

// The watch's cost per step: one energy evaluation every check_every steps, against the
// median step time (medians of 7 timings; noisy machine, so a factor 4 of margin below 2 %).
TEST(EnergyWatch, CostsUnderTwoPercentOfTheStepTime) {
    Prepared p = prepared(SmallBed{});
    System& s = p.system;
    using clock = std::chrono::steady_clock;
    std::vector<double> step_s, energy_s;
    volatile double sink = 0;
    for (int r = 0; r < 7; ++r) {
        auto t0 = clock::now();
        advance(s, 200);
        step_s.push_back(std::chrono::duration<double>(clock::now() - t0).count() / 200);
        t0 = clock::now();
        for (int k = 0; k < 20; ++k) sink = sink + mechanical_energy(s).total();
        energy_s.push_back(std::chrono::duration<double>(clock::now() - t0).count() / 20);
    }
    std::nth_element(step_s.begin(), step_s.begin() + 3, step_s.end());
    std::nth_element(energy_s.begin(), energy_s.begin() + 3, energy_s.end());
    const double cost = energy_s[3] / EnergyWatchSettings{}.check_every / step_s[3];
    std::printf("step %.3g s, energy %.3g s (%.2f steps): watch cost %.3f %% of the step time\n",
                step_s[3], energy_s[3], energy_s[3] / step_s[3], 100 * cost);
    EXPECT_LT(cost, 0.005);
}

}  // namespace
}  // namespace conepen::dem
