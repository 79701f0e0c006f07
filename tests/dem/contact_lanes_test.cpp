// The contact law in SIMD lanes gives, contact for contact, the bits of a scalar call of the
// same law: in every regime (elastic, sliding, rolling and twisting at their caps, a fresh
// contact with no history), for a count that leaves a partial vector at the end, with and
// without rolling resistance. This is what lets the force pass batch the grain-grain contacts
// without changing any result.
#include "dem/contact_lanes.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cfenv>
#include <cstring>
#include <random>

#include "dem/contact/contact_kernel.hpp"

namespace conepen::dem {
namespace {

using F = ContactLanes;

struct Case {
    ContactGeometry g;
    ContactMotion mo;
    ContactHistory h;
    Vec3 d;                           // x_i - x_j
    double inv_m_i = 0, inv_m_j = 0;  // [1/kg]
};

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Random contacts of 2 mm grains: overlaps up to 2 % of a radius, velocities up to 0.5 m/s,
// spins up to 300 rad/s; a third with no history, a third with springs far past their caps.
std::vector<Case> random_cases(std::size_t n, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    auto vec = [&](double s) { return Vec3{s * u(rng), s * u(rng), s * u(rng)}; };
    std::vector<Case> out(n);
    for (std::size_t c = 0; c < n; ++c) {
        Case& k = out[c];
        const double ri = 1e-3 * (0.85 + 0.3 * pos(rng)), rj = 1e-3 * (0.85 + 0.3 * pos(rng));
        Vec3 dir = vec(1.0);
        dir *= 1.0 / norm(dir);
        const double dist = (ri + rj) * (1.0 - 0.02 * pos(rng) * std::min(ri, rj) / (ri + rj));
        k.d = dist * dir;
        k.g.r_i = ri;
        k.g.r_j = rj;
        const double mi = 2500 * 4.18879 * ri * ri * ri, mj = 2500 * 4.18879 * rj * rj * rj;
        k.inv_m_i = 1.0 / mi;
        k.inv_m_j = 1.0 / mj;
        k.g.r_eff = reduced_radius(ri, rj);
        k.g.sqrt_m_eff = sqrt_reduced_mass(k.inv_m_i, k.inv_m_j);
        k.g.rolling_inertia = epsd3_pair_inertia(mi * ri * ri, mj * rj * rj);
        k.mo = {vec(0.5), vec(0.5), vec(300.0), vec(300.0)};
        const int kind = static_cast<int>(c % 3);
        if (kind == 1) k.h = {vec(1e-6), vec(1e-4), 1e-4 * u(rng)};
        if (kind == 2) k.h = {vec(1e-3), vec(1.0), u(rng)};
        if (c % 17 == 5) k.h.shear = 1e-5 * dir;  // purely normal spring: nothing to rotate
    }
    return out;
}

// Writes the inputs and histories of `cases` into the lanes.
void fill_lanes(ContactLanes& L, const std::vector<Case>& cases) {
    const std::size_t n = cases.size();
    L.reserve(n);
    for (std::size_t c = 0; c < n; ++c) {
        const Case& k = cases[c];
        const double in[] = {
            k.d.x,          k.d.y,          k.d.z,          norm2(k.d),          k.g.r_i,
            k.g.r_j,        k.inv_m_i,      k.inv_m_j,      k.g.rolling_inertia, k.mo.v_i.x,
            k.mo.v_i.y,     k.mo.v_i.z,     k.mo.v_j.x,     k.mo.v_j.y,          k.mo.v_j.z,
            k.mo.omega_i.x, k.mo.omega_i.y, k.mo.omega_i.z, k.mo.omega_j.x,      k.mo.omega_j.y,
            k.mo.omega_j.z, k.h.shear.x,    k.h.shear.y,    k.h.shear.z,         k.h.roll.x,
            k.h.roll.y,     k.h.roll.z,     k.h.twist};
        for (int f = 0; f <= F::twist; ++f) L[static_cast<F::Field>(f)][c] = in[f];
    }
}

void check_lanes_match_scalar(RollingLaw law, bool liggghts_tangential = false) {
    const bool rolling = law != RollingLaw::none;
    const LawChoice laws{rolling ? law : RollingLaw::jiang, liggghts_tangential};
    const PairMaterial m =
        make_pair_material(1e9, 0.25, 1e9, 0.25, 0.9, 0.8, rolling ? 0.6 : 0, laws);
    ASSERT_EQ(m.rolling_law, law);
    const double dt = 1e-5;
    const std::size_t n = 301;  // not a multiple of any vector width
    const std::vector<Case> cases = random_cases(n, rolling ? 7 : 8);
    ContactLanes L;
    fill_lanes(L, cases);
    evaluate_contact_lanes(L, n, m, dt);

    int sliding = 0, fresh = 0;
    for (std::size_t c = 0; c < n; ++c) {
        Case k = cases[c];
        fresh += !k.h.active();
        const double dist = std::sqrt(norm2(k.d));
        k.g.normal = (1.0 / dist) * k.d;
        k.g.overlap = k.g.r_i + k.g.r_j - dist;
        const ContactResult r = evaluate_contact(k.g, k.mo, m, k.h, dt);
        const Vec3 ft = r.force_i - r.normal_force * k.g.normal;
        sliding += std::abs(norm(ft) - m.tangential.friction * std::abs(r.normal_force)) <
                   1e-9 * std::abs(r.normal_force);
        const double want[] = {r.force_i.x,  r.force_i.y,
                               r.force_i.z,  r.torque_i.x,
                               r.torque_i.y, r.torque_i.z,
                               r.torque_j.x, r.torque_j.y,
                               r.torque_j.z, k.g.overlap * (1.0 / std::min(k.g.r_i, k.g.r_j))};
        for (int f = F::f_x; f <= F::overlap_ratio; ++f)
            ASSERT_TRUE(same_bits(L[static_cast<F::Field>(f)][c], want[f - F::f_x]))
                << "contact " << c << ", output field " << f;
        const double hist[] = {k.h.shear.x, k.h.shear.y, k.h.shear.z, k.h.roll.x,
                               k.h.roll.y,  k.h.roll.z,  k.h.twist};
        for (int f = F::shear_x; f <= F::twist; ++f)
            ASSERT_TRUE(same_bits(L[static_cast<F::Field>(f)][c], hist[f - F::shear_x]))
                << "contact " << c << ", history field " << f;
    }
    // The cases reach the law's branches: fresh contacts and sliding ones among them.
    EXPECT_GE(fresh, 50);
    EXPECT_GE(sliding, 50);
}

TEST(ContactLanes, GiveTheBitsOfTheScalarLawWithJiangRolling) {
    check_lanes_match_scalar(RollingLaw::jiang);
}
TEST(ContactLanes, GiveTheBitsOfTheScalarLawWithEpsd3Rolling) {
    check_lanes_match_scalar(RollingLaw::epsd3);
}
TEST(ContactLanes, GiveTheBitsOfTheScalarLawWithoutRolling) {
    check_lanes_match_scalar(RollingLaw::none);
}
TEST(ContactLanes, GiveTheBitsOfTheScalarLawWithLiggghtsTangentialIntegration) {
    check_lanes_match_scalar(RollingLaw::epsd3, true);
}

// A chi = 0 row in lanes: no rolling code runs, so the rolling and twisting histories stay
// exactly zero and the floating-point flags show no NaN made and no division by zero, even
// though the lanes compute both sides of every select (-fno-trapping-math). The contacts all
// carry a tangential spring off the normal: a zero spring makes the projection's select
// divide 0 by 0 on the side it then drops, which is the tangential law's business, not this
// test's.
TEST(ContactLanes, ChiZeroRowDoesNoRollingWorkAndRaisesNoNaN) {
    const PairMaterial m = make_pair_material(1e9, 0.25, 1e9, 0.25, 0.9, 0.8, 0.0);
    std::vector<Case> cases = random_cases(301, 9);
    std::mt19937_64 rng(10);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (Case& k : cases) {
        const Vec3 n = (1.0 / norm(k.d)) * k.d;
        const Vec3 s{1e-5 * u(rng), 1e-5 * u(rng), 1e-5 * u(rng)};
        k.h = {s - dot(s, n) * n + 1e-7 * n, {}, 0.0};
    }
    ContactLanes L;
    fill_lanes(L, cases);
    std::feclearexcept(FE_ALL_EXCEPT);
    evaluate_contact_lanes(L, cases.size(), m, 1e-5);
    EXPECT_FALSE(std::fetestexcept(FE_INVALID | FE_DIVBYZERO));
    for (std::size_t c = 0; c < cases.size(); ++c) {
        ASSERT_EQ(L[F::roll_x][c], 0.0);
        ASSERT_EQ(L[F::roll_y][c], 0.0);
        ASSERT_EQ(L[F::roll_z][c], 0.0);
        ASSERT_EQ(L[F::twist][c], 0.0);
    }
}

}  // namespace
}  // namespace conepen::dem
