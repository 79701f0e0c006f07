// The force pass runs the rolling law per kind of contact, from that row of the material
// table: where chi = 0 (here the floor, then the grain pairs) the rolling and twisting
// histories stay exactly zero while the other kind, with chi > 0, accumulates them.
#include <gtest/gtest.h>

#include "dem/forces.hpp"
#include "dem_test_util.hpp"

namespace conepen::dem {
namespace {

using testing::TestMaterial;

// Three spinning 2 mm grains in a row on the floor, pressed into it and into each other.
System spinning_row(double chi_grains, double chi_floor) {
    TestMaterial m;
    m.chi = chi_grains;
    System s = testing::make_system(m);
    s.materials.floor = make_pair_material(m.E, m.nu, m.E, m.nu, m.e, m.mu, chi_floor);
    s.gravity = {0, 0, -9.81};
    const double r = 1e-3;
    for (int k = 0; k < 3; ++k) {
        const std::size_t i = s.particles.add(r, m.rho, {0.005 + k * 1.998e-3, 0.01, 0.999e-3});
        s.particles.omega[i] = {20.0 * (k + 1), -30.0 * k, 15.0 * (2 - k)};
    }
    s.dt = 0.05 * testing::rayleigh(m, r);
    prepare_neighbors(s, 0.5 * r);
    initialize(s);
    return s;
}

struct Rolled {
    bool floor = false, pairs = false;  // some history of that kind rolled or twisted
    int floor_contacts = 0, pair_contacts = 0;
};

Rolled rolled(const System& s) {
    Rolled out;
    for (const ContactHistory& h : s.particles.floor_history) {
        out.floor_contacts += h.active();
        out.floor |= norm2(h.roll) != 0.0 || h.twist != 0.0;
    }
    for (const ContactHistory& h : s.neighbors.history_by_slot) {
        out.pair_contacts += h.active();
        out.pairs |= norm2(h.roll) != 0.0 || h.twist != 0.0;
    }
    return out;
}

TEST(ForcesRolling, OnlyContactKindsWithChiAboveZeroRoll) {
    System floor_off = spinning_row(0.5, 0.0);
    advance(floor_off, 20);
    const Rolled a = rolled(floor_off);
    ASSERT_EQ(a.floor_contacts, 3);
    ASSERT_EQ(a.pair_contacts, 2);
    EXPECT_FALSE(a.floor) << "chi = 0 at the floor: no rolling history there";
    EXPECT_TRUE(a.pairs);

    System pairs_off = spinning_row(0.0, 0.5);
    advance(pairs_off, 20);
    const Rolled b = rolled(pairs_off);
    ASSERT_EQ(b.floor_contacts, 3);
    ASSERT_EQ(b.pair_contacts, 2);
    EXPECT_TRUE(b.floor);
    EXPECT_FALSE(b.pairs) << "chi = 0 between grains: no rolling history there";
    for (const System* s : {&floor_off, &pairs_off})
        for (std::size_t i = 0; i < 3; ++i)
            ASSERT_TRUE(finite(s->particles.force[i]) && finite(s->particles.torque[i]));
}

// epsd3 between a moving grain and a frozen one (a sandpile's base): the rolling dashpot takes
// the frozen side's limit, the wall's inertia 1.4 m r^2 of the moving grain, as its contact is
// damped as against a wall. The pair formula gives inf / inf there, and every epsd3 pile
// turned NaN within a few thousand steps.
TEST(ForcesRolling, Epsd3AgainstAFrozenGrainIsDampedAsAgainstAWall) {
    TestMaterial m;
    m.chi = 0.5;
    System s = testing::make_system(m);
    s.materials.grain = make_pair_material(m.E, m.nu, m.E, m.nu, m.e, m.mu, m.chi,
                                           LawChoice{RollingLaw::epsd3, true});
    s.materials.floor = s.materials.grain;
    const double r = 1e-3;
    s.particles.add(r, m.rho, {0.01, 0.01, 0.005});
    s.particles.add(r, m.rho, {0.01, 0.01, 0.005 + 1.998e-3});
    s.particles.freeze(0);
    s.particles.omega[1] = {40.0, -25.0, 10.0};
    s.dt = 0.05 * testing::rayleigh(m, r);
    prepare_neighbors(s, 0.5 * r);
    initialize(s);
    ASSERT_TRUE(finite(s.particles.torque[1])) << "the first evaluation";
    ASSERT_GT(norm(s.particles.torque[1]), 0.0) << "the contact must resist the spin";
    const double spin0 = norm(s.particles.omega[1]);
    advance(s, 2000);
    ASSERT_TRUE(finite(s.particles.torque[1]) && finite(s.particles.omega[1]));
    EXPECT_LT(norm(s.particles.omega[1]), spin0) << "rolling resistance slows the spin";
}

}  // namespace
}  // namespace conepen::dem
