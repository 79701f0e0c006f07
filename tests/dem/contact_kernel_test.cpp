// contact_kernel.hpp: the laws of a PairMaterial row put together. The force on grain i is
// F_n n + F_t and the lever arms give the torques -(r - delta/2) n x F_t; a pair with chi = 0 does
// no rolling work at all (the rolling and twisting torques are exactly zero, its rolling history
// stays zero, and nothing on the way is a NaN or a division by zero), while the same contact
// with chi > 0 gets Jiang's moment on top of the same force.
#include "dem/contact/contact_kernel.hpp"

#include <gtest/gtest.h>

#include <cfenv>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace conepen::dem {
namespace {

bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(&a, &b, sizeof a) == 0; }

struct Case {
    ContactGeometry g;
    ContactMotion mo;
    ContactHistory h;
};

// Contacts of 2 mm grains with overlaps up to 1 % of R*, velocities up to 0.5 m/s, relative
// spins up to 300 rad/s and a tangential spring already loaded (some past the Coulomb cap).
std::vector<Case> spinning_contacts(std::size_t n) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    auto vec = [&](double s) { return Vec3{s * u(rng), s * u(rng), s * u(rng)}; };
    std::vector<Case> out(n);
    for (Case& k : out) {
        Vec3 n_ij = vec(1.0);
        n_ij *= 1.0 / norm(n_ij);
        const double r = 1e-3, m = 2500 * 4.18879 * r * r * r;
        k.g = {n_ij, 5e-6 * (0.01 + pos(rng)), r, r, r / 2, std::sqrt(m / 2)};
        k.mo = {vec(0.5), vec(0.5), vec(300.0), vec(300.0)};
        const Vec3 s = vec(1e-5);
        k.h.shear = s - dot(s, n_ij) * n_ij;  // in the tangent plane, some past the cap
    }
    return out;
}

// Kept out of line, so that every operation of the law has run when the caller reads the
// floating-point flags.
[[gnu::noinline]] ContactResult evaluate_out_of_line(const Case& k, const PairMaterial& m,
                                                     ContactHistory& h, double dt) {
    return evaluate_contact(k.g, k.mo, m, h, dt);
}

TEST(ContactKernel, ForceIsNormalPlusTangentialAndTorquesAreLeverArmsTimesIt) {
    const PairMaterial m = make_pair_material(1e9, 0.25, 1e9, 0.25, 0.9, 0.5, 0.0);
    for (Case k : spinning_contacts(50)) {
        ContactHistory h = k.h;
        const ContactResult r = evaluate_contact(k.g, k.mo, m, h, 1e-6);
        const Vec3 ft = r.force_i - r.normal_force * k.g.normal;
        const double scale = norm(r.force_i);
        EXPECT_NEAR(dot(ft, k.g.normal), 0.0, 1e-14 * scale);
        EXPECT_LE(norm(ft), m.tangential.friction * std::abs(r.normal_force) * (1 + 1e-12));
        // The lever arms reach the middle of the overlap: r - delta_n / 2.
        const double c_i = k.g.r_i - 0.5 * k.g.overlap, c_j = k.g.r_j - 0.5 * k.g.overlap;
        const Vec3 lever = -c_i * cross(k.g.normal, ft);
        EXPECT_NEAR(norm(r.torque_i - lever), 0.0, 1e-14 * k.g.r_i * scale);
        EXPECT_NEAR(norm(r.torque_j - (c_j / c_i) * r.torque_i), 0.0, 1e-14 * k.g.r_i * scale);
    }
}

// chi = 0: the rolling law is left out, not evaluated and thrown away. The torques are those of
// the tangential force alone, bit for bit, and the rolling and twisting histories stay exactly
// 0 (run with chi = 0, the law would accumulate them). The floating-point flags must show no
// NaN made and no division by zero; a scalar build may drop a select's unused side, so that
// check bites hardest in the lanes (contact_lanes_test.cpp), which compute both sides.
TEST(ContactKernel, ChiZeroContactDoesNoRollingWorkAndRaisesNoNaN) {
    volatile double zero = 0.0;  // chi unknown to the compiler, so nothing is folded away
    const PairMaterial none = make_pair_material(1e9, 0.25, 1e9, 0.25, 0.9, 0.5, zero);
    const PairMaterial rolls = make_pair_material(1e9, 0.25, 1e9, 0.25, 0.9, 0.5, 0.6);
    int differ = 0;
    for (const Case& k : spinning_contacts(200)) {
        ContactHistory h = k.h, h_plain = k.h, h_rolls = k.h;
        std::feclearexcept(FE_ALL_EXCEPT);
        const ContactResult r = evaluate_out_of_line(k, none, h, 1e-6);
        ASSERT_FALSE(std::fetestexcept(FE_INVALID | FE_DIVBYZERO))
            << "a NaN or a division by zero in a chi = 0 contact";
        const ContactResult plain =
            evaluate_contact<RollingLaw::none, false>(k.g, k.mo, none, h_plain, 1e-6);
        ASSERT_TRUE(same_bits(r.torque_i, plain.torque_i));
        ASSERT_TRUE(same_bits(r.torque_j, plain.torque_j));
        ASSERT_TRUE(same_bits(r.force_i, plain.force_i));
        ASSERT_EQ(norm2(h.roll), 0.0);
        ASSERT_EQ(h.twist, 0.0);
        ASSERT_TRUE(same_bits(h.shear, h_plain.shear));
        // The same contact with chi = 0.6: same force, a rolling moment on top.
        const ContactResult with = evaluate_contact(k.g, k.mo, rolls, h_rolls, 1e-6);
        ASSERT_TRUE(same_bits(with.force_i, r.force_i));
        differ += norm(with.torque_i - r.torque_i) > 1e-6 * norm(r.torque_i);
        ASSERT_GT(norm2(h_rolls.roll), 0.0);
    }
    EXPECT_EQ(differ, 200) << "the spins are large enough for rolling resistance to show";
}

}  // namespace
}  // namespace conepen::dem
