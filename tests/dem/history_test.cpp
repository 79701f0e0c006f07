// Contact history survives neighbour-list rebuilds, re-sorting and periodic wraps; runs are
// bitwise reproducible for a fixed thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "dem/bed.hpp"
#include "dem_test_util.hpp"

namespace conepen::dem {
namespace {

using testing::TestMaterial;

// A small settled periodic bed with frictional grains on a frictionless floor.
System settled_bed(int n, double width, int threads = 1) {
    TestMaterial m;
    m.E = 1e8;
    m.e = 0.5;
    m.mu = 0.5;
    m.chi = 0.3;
    System s = testing::make_system(m, width, width);
    s.materials.floor.tangential.friction = 0.0;
    s.materials.floor.rolling_law = RollingLaw::none;
    s.gravity = {0, 0, -9.81};
    s.threads = threads;
    insert_lattice(s, {1.7e-3, 2.0e-3, 2.3e-3}, {0.25, 0.5, 0.25}, n, 5);
    s.dt = 0.3 * testing::rayleigh(m, 0.85e-3);
    prepare_neighbors(s, 0.4e-3);
    initialize(s);
    settle(s, 1e-12, 0.3, 0.1);
    return s;
}

// Grain positions ordered by id.
std::vector<Vec3> by_id(const System& s, const std::vector<Vec3>& v) {
    std::vector<Vec3> out(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) out[s.particles.id[i]] = v[i];
    return out;
}

// Galilean invariance across the periodic boundary: the same bed sliding at +u in x on the
// frictionless floor crosses x = L about twice; relative to the sliding frame every grain must
// follow the resting bed's trajectory. A lost or mis-signed history at a wrap would change the
// contact forces by ~mu F_n and move grains by ~1e-6 m within a few steps; round-off alone
// stays below 1e-12 m over these ~3600 steps. Tolerance 1e-10 m.
TEST(History, PeriodicWrapKeepsContactsAndMatchesTheRestingReference) {
    System rest = settled_bed(60, 0.008);
    System slide = rest;
    const double u = 0.5;
    for (auto& v : slide.particles.velocity) v.x += u;
    const double t0 = rest.time;
    const auto steps = static_cast<std::int64_t>(2.5 * rest.box.lx / (u * rest.dt));
    advance(rest, steps);
    advance(slide, steps);
    const double shift = u * (slide.time - t0);
    ASSERT_GT(shift, 1.5 * slide.box.lx);
    const auto a = by_id(rest, rest.particles.position), b = by_id(slide, slide.particles.position);
    double worst = 0;
    for (std::size_t k = 0; k < a.size(); ++k) {
        Vec3 moved = a[k];
        moved.x = std::fmod(moved.x + shift, slide.box.lx);  // back into [0, L)
        worst = std::max(worst, norm(slide.box.delta(b[k], moved)));
    }
    std::printf(
        "periodic wrap: max deviation from the resting reference %.3e m over %.1f box "
        "lengths\n",
        worst, shift / slide.box.lx);
    EXPECT_LT(worst, 1e-10);
    EXPECT_GT(slide.neighbors.builds, rest.neighbors.builds);  // wraps forced rebuilds
}

// Rebuilding the list every step (tiny skin) or rarely (large skin) gives the same run bit for
// bit once the cell re-sort is switched off: histories move with the pairs exactly.
TEST(History, RebuildsCarryHistoriesExactly) {
    System a = settled_bed(60, 0.008);
    a.sort_every_builds = 1 << 30;
    System b = a;
    prepare_neighbors(b, 1e-9);
    initialize(b);
    prepare_neighbors(a, 0.8e-3);
    initialize(a);
    for (auto& v : a.particles.velocity) v.x += 0.01;  // some shear to load the springs
    for (auto& v : b.particles.velocity) v.x += 0.01;
    advance(a, 2000);
    advance(b, 2000);
    std::printf("rebuilds in 2000 steps: %lld with skin 1e-9 m, %lld with skin 0.8 mm\n",
                static_cast<long long>(b.neighbors.builds),
                static_cast<long long>(a.neighbors.builds));
    ASSERT_GT(b.neighbors.builds, 1000);
    EXPECT_LT(a.neighbors.builds, 100);
    const auto pa = by_id(a, a.particles.position), pb = by_id(b, b.particles.position);
    EXPECT_EQ(0, std::memcmp(pa.data(), pb.data(), pa.size() * sizeof(Vec3)));
}

// Two threads, twice, and once more resumed halfway from its state alone: identical to the
// last bit. (1 and 2 threads differ at round-off, since the force sums are grouped
// differently.) 2000 grains, the fewest that get two threads, falling onto the floor and onto
// each other: contacts form and break within 2500 steps.
TEST(History, TwoThreadRunsAreBitwiseReproducible) {
    auto start = [] {
        TestMaterial m;
        m.E = 1e7;
        m.mu = 0.5;
        m.chi = 0.3;
        System s = testing::make_system(m, 0.03, 0.03);
        s.gravity = {0, 0, -9.81};
        s.threads = 2;
        insert_lattice(s, {1.7e-3, 2.0e-3, 2.3e-3}, {0.25, 0.5, 0.25}, 2000, 5);
        s.dt = 0.3 * testing::rayleigh(m, 0.85e-3);
        prepare_neighbors(s, 0.4e-3);
        initialize(s);
        return s;
    };
    System a = start(), b = start();
    advance(a, 1250);
    advance(b, 1250);
    // A resumed run: the state with its thread blocks but no scratch, as a state file holds it.
    System c = b;
    c.scratch.clear();
    for (System* s : {&a, &b, &c}) advance(*s, 1250);
    EXPECT_EQ(worker_threads(a), 2);
    EXPECT_GT(a.last.contact_count, 200);
    ASSERT_EQ(a.block_start.size(), 3u);
    EXPECT_GT(a.block_start[1], 0u);
    EXPECT_LT(a.block_start[1], a.particles.size());
    const auto va = by_id(a, a.particles.velocity), vb = by_id(b, b.particles.velocity),
               vc = by_id(c, c.particles.velocity);
    EXPECT_EQ(0, std::memcmp(va.data(), vb.data(), va.size() * sizeof(Vec3)));
    EXPECT_EQ(0, std::memcmp(va.data(), vc.data(), va.size() * sizeof(Vec3)));
}

// A glancing collision: the grains touch for a few hundred steps with the tangential and
// rolling springs loaded, separate, and meet again after a periodic lap. The force pass reads
// a pair's history only while it touches (NeighborList::maybe_active), so a broken contact
// must be cleared the step it breaks, or the second contact would start pre-loaded. Checked
// every step: a pair not touching has a zero history and a zero flag, and a touching pair has
// its flag set; so each contact starts from a zero history.
TEST(History, ABrokenContactIsClearedTheStepItBreaks) {
    TestMaterial m;
    m.E = 1e7;
    m.e = 0.9;
    m.mu = 0.5;
    m.chi = 0.3;
    System s = testing::make_system(m, 0.012, 0.012);
    s.box.floor = false;
    const double r = 1e-3, v = 0.05;
    // Grain 1 (radius 1.5 r) rests; grain 0 moves in +x at v, offset in y by 1.5 r: a glancing
    // hit that spins the two differently (rolling spring loaded). After the hit both drift
    // apart; the box is 12 r wide, so they meet again after a lap.
    s.particles.add(r, m.rho, {0.002, 0.006 - 0.75 * r, 0.5}, {v, 0, 0});
    s.particles.add(1.5 * r, m.rho, {0.002 + 3 * r, 0.006 + 0.75 * r, 0.5});
    s.dt = 0.05 * testing::rayleigh(m, r);
    prepare_neighbors(s, 0.5 * r);
    initialize(s);
    int contacts_started = 0;
    bool touching_before = false;
    double peak_shear = 0, peak_roll = 0;
    for (int step = 0; step < 200000 && contacts_started < 2; ++step) {
        advance(s, 1);
        const NeighborList& nl = s.neighbors;
        ASSERT_EQ(nl.maybe_active.size(), nl.history_by_slot.size());
        bool touching = false;
        for (std::size_t i = 0; i < s.particles.size(); ++i) {
            for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
                const std::size_t j = nl.partner[k];
                const double rsum = s.particles.radius[i] + s.particles.radius[j];
                const bool t = norm2(s.box.delta(s.particles.position[i],
                                                 s.particles.position[j])) < rsum * rsum;
                touching = touching || t;
                if (t) {
                    EXPECT_EQ(nl.maybe_active[k], 1);
                    peak_shear = std::max(peak_shear, norm(nl.history_of(k).shear));
                    peak_roll = std::max(peak_roll, norm(nl.history_of(k).roll));
                } else {
                    EXPECT_EQ(nl.maybe_active[k], 0);
                    EXPECT_FALSE(nl.history_of(k).active()) << "step " << step;
                }
            }
        }
        if (touching && !touching_before) ++contacts_started;
        touching_before = touching;
    }
    EXPECT_EQ(contacts_started, 2);
    // The springs were loaded: a lost reset would have had something to leave behind.
    EXPECT_GT(peak_shear, 1e-3 * r);
    EXPECT_GT(peak_roll, 0.0);
}

}  // namespace
}  // namespace conepen::dem
