// Sleeping grains (dem/sleep.hpp): the kept loads make a sleeping grain's net force the exact
// one at any time, whatever woke and slept before; a sleeping bed stays where it is and skips
// its pairs; a grain dropped onto it wakes it and lands as on an awake bed; and a team of
// threads gives the bits of one step at a time, sleeping included; skipping the dormant sleepers
// changes no bit.
#include "dem/sleep.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "dem/bed.hpp"
#include "dem/dormant.hpp"
#include "dem/forces.hpp"
#include "dem_test_util.hpp"

namespace conepen::dem {
namespace {

using testing::TestMaterial;

// 2400 grains of 1.7 to 2.3 mm with friction and rolling resistance, poured onto the floor of a
// 30 x 30 mm periodic box and settled: a bed about 8 grains deep.
System settled_bed(int threads) {
    TestMaterial m;
    m.E = 1e7;
    m.mu = 0.5;
    m.chi = 0.3;
    System s = testing::make_system(m, 0.03, 0.03);
    s.gravity = {0, 0, -9.81};
    s.threads = threads;
    insert_lattice(s, {1.7e-3, 2.0e-3, 2.3e-3}, {0.25, 0.5, 0.25}, 2400, 11);
    s.dt = 0.3 * testing::rayleigh(m, 0.85e-3);
    s.max_overlap_ratio = 1.0;
    prepare_neighbors(s, 0.4e-3);
    initialize(s);
    advance(s, 8000);
    return s;
}

// Every grain asleep: thresholds no grain misses, and the checks a streak needs.
void put_everything_to_sleep(System& s) {
    s.sleep = {true, 10.0, 100.0};
    for (int k = 0; k <= kQuietChecks; ++k) fall_asleep(s, s.dt);
}

// A grain of 2 mm above the bed at (x, y), by default its middle, falling at `speed` onto it.
// Returns its id: its index changes whenever the grains are sorted (dem/grain_order.hpp).
std::int32_t drop_grain(System& s, double speed, double x = 0.015, double y = 0.015) {
    double top = 0;
    for (const Vec3& p : s.particles.position) top = std::max(top, p.z);
    const std::size_t i =
        s.particles.add(1e-3, s.materials.density, {x, y, top + 3e-3}, {0, 0, -speed});
    const std::int32_t id = s.particles.id[i];
    prepare_neighbors(s, s.neighbors.skin);
    initialize(s);
    return id;
}

// The index of grain `id`.
std::size_t index_of(const System& s, std::int32_t id) {
    const auto& ids = s.particles.id;
    return static_cast<std::size_t>(std::find(ids.begin(), ids.end(), id) - ids.begin());
}

struct ForceGap {
    double force = 0, torque = 0;  // largest difference over the grains, over the largest value
};

// The forces of `s` with all grains held at rest, once with its sleepers (kept loads) and once
// with every pair evaluated. Each kept load is a sum of at most ~12 frozen pair loads, and it
// went through at most a few hundred additions and removals of such terms; each rounds at
// 1.1e-16 of the largest, so the two agree to ~1e-13 of the largest force. A pair missing from
// a kept load, or counted twice, is an error of the order of a contact force: 1e-3 or more of
// the largest in this bed.
ForceGap kept_load_gap(const System& s) {
    System a = s;
    flush_wake_corrections(a, false);
    for (Vec3& v : a.particles.velocity) v = {};
    for (Vec3& w : a.particles.omega) w = {};
    System b = a;
    b.sleep.enabled = false;
    ensure_sleep_arrays(b);  // drops the sleep arrays: every pair evaluated
    compute_forces(a, false);
    compute_forces(b, false);
    ForceGap g;
    double fmax = 0, tmax = 0;
    for (std::size_t i = 0; i < a.particles.size(); ++i) {
        fmax = std::max(fmax, norm(b.particles.force[i]));
        tmax = std::max(tmax, norm(b.particles.torque[i]));
        g.force = std::max(g.force, norm(a.particles.force[i] - b.particles.force[i]));
        g.torque = std::max(g.torque, norm(a.particles.torque[i] - b.particles.torque[i]));
    }
    g.force /= fmax;
    g.torque /= tmax;
    return g;
}

TEST(Sleep, ASleepingBedStaysPutSkipsItsPairsAndKeepsItsNetForces) {
    System s = settled_bed(1);
    put_everything_to_sleep(s);
    ASSERT_EQ(asleep_count(s), static_cast<std::int64_t>(s.particles.size()));
    const ForceGap g = kept_load_gap(s);
    std::printf("kept loads against the full evaluation: force %.2e, torque %.2e\n", g.force,
                g.torque);
    EXPECT_LT(g.force, 1e-12);
    EXPECT_LT(g.torque, 1e-12);
    const std::vector<Vec3> before = s.particles.position;
    advance(s, 500);
    EXPECT_EQ(asleep_count(s), static_cast<std::int64_t>(s.particles.size()));  // none woke
    EXPECT_TRUE(std::equal(
        before.begin(), before.end(), s.particles.position.begin(),
        [](const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }));
    // Only the floor contacts were evaluated: no pair of two sleeping grains.
    std::int64_t on_floor = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i)
        on_floor += s.particles.position[i].z < s.particles.radius[i];
    EXPECT_EQ(s.last.contact_count, on_floor);
}

// A grain falling at 0.5 m/s onto the sleeping bed wakes the grains it strikes, the wave wakes
// more, and the bed settles back to sleep in the checks that follow; through all of it, on two
// threads (corrections across the blocks), the kept loads stay exact.
TEST(Sleep, KeptLoadsStayExactThroughWakesSleepsAndRebuilds) {
    System s = settled_bed(2);
    put_everything_to_sleep(s);
    drop_grain(s, 0.5);
    s.sleep = {true, 1e-3, 1.0};
    std::int64_t fewest = s.particles.size(), builds0 = s.neighbors.builds;
    for (int check = 0; check < 40; ++check) {
        advance(s, 100);
        fewest = std::min(fewest, fall_asleep(s, 100 * s.dt));
    }
    const std::int64_t at_end = asleep_count(s);
    std::printf("asleep: fewest %lld, at the end %lld of %zu; %lld list builds\n",
                static_cast<long long>(fewest), static_cast<long long>(at_end), s.particles.size(),
                static_cast<long long>(s.neighbors.builds - builds0));
    EXPECT_LT(fewest, static_cast<std::int64_t>(s.particles.size()) - 20);  // the impact woke some
    EXPECT_GT(at_end, fewest);                                              // and they slept again
    EXPECT_GT(s.neighbors.builds, builds0);
    const ForceGap g = kept_load_gap(s);
    std::printf("kept loads against the full evaluation: force %.2e, torque %.2e\n", g.force,
                g.torque);
    EXPECT_LT(g.force, 1e-12);
    EXPECT_LT(g.torque, 1e-12);
}

TEST(Sleep, ManyStepsInOneTeamGiveTheBitsOfOneStepAtATime) {
    System base = settled_bed(2);
    put_everything_to_sleep(base);
    drop_grain(base, 0.5);
    base.sleep = {true, 1e-3, 1.0};
    advance(base, 150);  // the first grains woken
    System whole = base, stepped = base;
    advance(whole, 300);
    for (int k = 0; k < 300; ++k) advance(stepped, 1);
    std::size_t differ = 0;
    auto same = [](const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; };
    for (std::size_t i = 0; i < whole.particles.size(); ++i)
        differ += !same(whole.particles.position[i], stepped.particles.position[i]) ||
                  !same(whole.particles.velocity[i], stepped.particles.velocity[i]) ||
                  !same(whole.particles.kept_force[i], stepped.particles.kept_force[i]);
    EXPECT_EQ(differ, 0u);
    EXPECT_EQ(whole.particles.sleep_state, stepped.particles.sleep_state);
    EXPECT_LT(asleep_count(whole), static_cast<std::int64_t>(whole.particles.size()));
}

// Dormant grains (dem/dormant.hpp): a cone pushed at 0.2 m/s into a sleeping bed, 100 steps
// between sleep checks as in a push, once with the dormant grains skipped and once visiting
// every grain. The skipped passes would only have rewritten the dormant grains' initial loads,
// so every state array and every observable must agree bit for bit, on one thread and on two
// (rousing across the blocks), through wakes, sleeps and list rebuilds.
TEST(Sleep, SkippingTheDormantGrainsChangesNoBit) {
    for (const int threads : {1, 2}) {
        System base = settled_bed(threads);
        put_everything_to_sleep(base);
        base.sleep = {true, 1e-3, 1.0};
        double top = 0;
        for (const Vec3& x : base.particles.position) top = std::max(top, x.z);
        Cone& c = base.cone;
        c.active = true;
        c.shape.half_angle = 30.0 * kPi / 180.0;
        c.shape.radius = 6e-3;
        c.axis_x = c.axis_y = 0.015;
        c.tip_z = top + 1e-3;
        c.velocity = {0, 0, -0.2};
        System skipping = base, visiting = base;
        visiting.dormant.enabled = false;
        const std::int64_t n = static_cast<std::int64_t>(base.particles.size());
        const std::int64_t builds0 = base.neighbors.builds;
        std::int64_t most_marked = 0, fewest_asleep = n, differ = 0;
        auto same = [](const Vec3& a, const Vec3& b) {
            return a.x == b.x && a.y == b.y && a.z == b.z;
        };
        for (int check = 0; check < 12; ++check) {
            for (System* s : {&skipping, &visiting}) {
                advance(*s, 100);
                fall_asleep(*s, 100 * s->dt);
            }
            most_marked = std::max(most_marked, skipping.dormant.marked);
            fewest_asleep = std::min(fewest_asleep, asleep_count(skipping));
            const Particles &a = skipping.particles, &b = visiting.particles;
            for (std::size_t i = 0; i < a.size(); ++i)
                differ += !same(a.position[i], b.position[i]) ||
                          !same(a.velocity[i], b.velocity[i]) || !same(a.omega[i], b.omega[i]) ||
                          !same(a.force[i], b.force[i]) || !same(a.torque[i], b.torque[i]) ||
                          !same(a.kept_force[i], b.kept_force[i]) ||
                          !same(a.kept_torque[i], b.kept_torque[i]);
            differ += a.sleep_state != b.sleep_state;
            differ += !same(skipping.last.cone_force, visiting.last.cone_force) ||
                      !same(skipping.last.floor_force, visiting.last.floor_force) ||
                      skipping.last.contact_count != visiting.last.contact_count ||
                      skipping.last.max_overlap_ratio != visiting.last.max_overlap_ratio;
        }
        std::printf(
            "%d thread(s): %lld of %lld grains dormant at most, %lld asleep at fewest, "
            "%lld list builds, cone force %.4g N\n",
            threads, static_cast<long long>(most_marked), static_cast<long long>(n),
            static_cast<long long>(fewest_asleep),
            static_cast<long long>(skipping.neighbors.builds - builds0),
            skipping.last.cone_force.z);
        EXPECT_EQ(differ, 0) << threads << " thread(s)";
        EXPECT_GT(most_marked, n / 2);     // the skipping was real
        EXPECT_LT(fewest_asleep, n - 50);  // the cone woke grains
        EXPECT_GT(skipping.neighbors.builds, builds0 + 1);
        EXPECT_GT(skipping.last.cone_force.z, 0);    // and was still pushing at the end
        EXPECT_TRUE(skipping.dormant.flag.empty());  // no marks outside advance()
    }
}

// The dropped grain's impact: on the sleeping bed and on the same bed awake, at twelve places.
// The bed is at rest first (1e-13 J a grain, 0.1 mm/s): after settled_bed's 8000 steps its
// grains still move at about 5 mm/s (1.2e-10 J a grain), which alone moved the drops' deepest
// points apart by up to 0.3 mm. The struck grains wake within a step of being loaded beyond their
// weight and are held one more step, in which the grain, at v = 0.5 m/s, moves v dt = 11 um: most
// drops stop within 3 v dt of where they stop on the awake bed. Only down to where the impact first
// stops the grain: it may then roll into one pocket of the surface or another, which the bed's
// ringing decides, not the impact. Even the first stop can differ by a grain's radius where the
// grain strikes a flank: the held grain turns it back where the yielding awake one lets it slide
// on. Measured on two round-offs (the force sums in two orders), at these twelve places: median
// gaps 5.5 and 4.0 um, with 2 and 1 drops beyond 3 v dt (at most 0.40 mm). Hence the band: the
// median gap within 3 v dt, and at most a quarter of the drops beyond it.
TEST(Sleep, AGrainDroppedOnASleepingBedSinksAsIntoAnAwakeOne) {
    System bed = settled_bed(1);
    const SettleResult rest = settle(bed, 1e-13, 0.5, 0.0);
    ASSERT_TRUE(rest.converged) << rest.kinetic_energy_per_grain << " J a grain";
    const double speed = 0.5, band = 3 * speed * bed.dt;  // [m/s], [m]
    auto first_stop = [&](bool sleeping, double x, double y) {
        System s = bed;
        if (sleeping) put_everything_to_sleep(s);
        const std::int32_t id = drop_grain(s, speed, x, y);
        if (sleeping) s.sleep = {true, 1e-3, 1.0};
        double lowest = INFINITY;
        for (int k = 0; k < 4000; ++k) {
            advance(s, 1);
            const std::size_t i = index_of(s, id);
            lowest = std::min(lowest, s.particles.position.at(i).z);
            if (s.particles.velocity[i].z >= 0) return lowest;
        }
        ADD_FAILURE() << "the grain dropped at " << x << ", " << y << " m never stopped";
        return lowest;
    };
    std::vector<double> gaps;
    for (const double x : {0.0075, 0.015, 0.0225}) {
        for (const double y : {0.006, 0.012, 0.018, 0.024}) {
            const double awake = first_stop(false, x, y), asleep = first_stop(true, x, y);
            std::printf("dropped at %4.1f, %4.1f mm: stopped at %.6f mm awake, %.6f mm asleep\n",
                        1e3 * x, 1e3 * y, 1e3 * awake, 1e3 * asleep);
            gaps.push_back(std::abs(asleep - awake));
        }
    }
    std::sort(gaps.begin(), gaps.end());
    const auto beyond = std::count_if(gaps.begin(), gaps.end(), [&](double g) { return g > band; });
    EXPECT_LT(0.5 * (gaps[5] + gaps[6]), band);
    EXPECT_LE(4 * beyond, static_cast<long>(gaps.size())) << beyond << " drops beyond " << band;
}

}  // namespace
}  // namespace conepen::dem
