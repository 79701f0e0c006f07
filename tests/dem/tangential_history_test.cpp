// tangential_history.hpp against its closed forms: Mindlin's stiffness k_t = 8 G* sqrt(R* delta),
// the spring-dashpot force below the Coulomb cap, the cap |F_t| <= mu |F_n| while sliding with
// the spring held at the cap, and the spring kept in the tangent plane, with its length, when
// the contact normal rotates.
//
// Tolerances: as in hertz_test.cpp, law and closed form are chains of at most about ten
// correctly rounded operations each (2^-53 = 1.1e-16 relative apiece), so they agree to a few
// 1e-15 of the magnitudes involved; 1e-14 relative keeps a margin and catches any wrong factor.
#include "dem/contact/tangential_history.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace conepen::dem {
namespace {

constexpr double kRel = 1e-14;  // see the top of the file

constexpr double kE = 1e9, kNu = 0.25, kREff = 0.5e-3, kMEff = 4.2e-6, kDelta = 1e-6;
constexpr double kDt = 1e-6;
const Vec3 kN{0, 0, 1};

ContactPatch patch() { return contact_patch(kDelta, kREff, std::sqrt(kMEff)); }

// G* = [2(2-nu)(1+nu)/E] / 2 for equal materials: E / (4 (2-nu)(1+nu)) = 1.142857e8 Pa here;
// for 1 GPa, 0.25 against 70 GPa, 0.33: 1 / (4.375e-9 + 6.6689e-11) = 2.253033710e8 Pa (by hand).
TEST(TangentialHistory, MindlinStiffnessIsEightGStarSqrtRStarDelta) {
    const TangentialHistoryParams p = make_tangential_history_params(kE, kNu, kE, kNu, 0.9, 0.5);
    const double g_star = kE / (4 * (2 - kNu) * (1 + kNu));
    EXPECT_NEAR(p.effective_shear, g_star, kRel * g_star);
    EXPECT_NEAR(make_tangential_history_params(1e9, 0.25, 70e9, 0.33, 0.9, 0.5).effective_shear,
                2.253033710e8, 1e-9 * 2.25e8);
    Vec3 shear{};
    const TangentialContact c = tangential_force(p, patch(), shear, kN, {}, 1.0, kDt);
    const double kt = 8 * g_star * std::sqrt(kREff * kDelta);
    EXPECT_NEAR(c.stiffness, kt, kRel * kt);
    // gamma_t = -2 sqrt(5/6) beta sqrt(k_t m*), beta from e = 0.9.
    const double beta = std::log(0.9) / std::sqrt(std::log(0.9) * std::log(0.9) + kPi * kPi);
    const double gamma_t = -2 * std::sqrt(5.0 / 6.0) * beta * std::sqrt(kt * kMEff);
    EXPECT_NEAR(c.damping, gamma_t, kRel * gamma_t);
}

// A sticking contact: the spring grows by v_t dt and F_t = -k_t delta_t - gamma_t v_t.
TEST(TangentialHistory, BelowTheCapTheForceIsSpringPlusDashpot) {
    const TangentialHistoryParams p = make_tangential_history_params(kE, kNu, kE, kNu, 0.9, 0.5);
    const Vec3 start{2e-8, -1e-8, 0}, v_t{0.01, 0.02, 0};
    Vec3 shear = start;
    const TangentialContact c = tangential_force(p, patch(), shear, kN, v_t, 10.0, kDt);
    const Vec3 spring = start + kDt * v_t;
    const Vec3 want = -c.stiffness * spring - c.damping * v_t;
    ASSERT_LT(norm(want), 0.5 * 10.0) << "the case must stick";
    EXPECT_NEAR(norm(c.force - want), 0.0, kRel * norm(want));
    EXPECT_NEAR(norm(shear - spring), 0.0, kRel * norm(spring));
}

// Sliding: |F_t| = mu |F_n| along the trial force, and the spring is set back to where
// -k_t delta_t - gamma_t v_t is the capped force, so that a next step that slips on the same
// way stays at the cap.
TEST(TangentialHistory, CoulombCapHoldsWhileSliding) {
    const double mu = 0.4, fn = 0.05;  // [-], [N]
    const TangentialHistoryParams p = make_tangential_history_params(kE, kNu, kE, kNu, 0.9, mu);
    const Vec3 v_t{0.02, 0.01, 0};
    Vec3 shear{3e-6, 1e-6, 0};  // k_t |delta_t| ~ 0.06 N, past the cap of 0.02 N
    const Vec3 trial_spring = shear + kDt * v_t;
    const TangentialContact c = tangential_force(p, patch(), shear, kN, v_t, fn, kDt);
    const Vec3 trial = -c.stiffness * trial_spring - c.damping * v_t;
    EXPECT_NEAR(norm(c.force), mu * fn, kRel * mu * fn);
    EXPECT_NEAR(dot(c.force, trial) / (norm(c.force) * norm(trial)), 1.0, kRel);  // same way
    const Vec3 held = -c.stiffness * shear - c.damping * v_t;
    EXPECT_NEAR(norm(held - c.force), 0.0, kRel * mu * fn);
    const TangentialContact next = tangential_force(p, patch(), shear, kN, v_t, fn, kDt);
    EXPECT_NEAR(norm(next.force), mu * fn, kRel * mu * fn);

    // Over random springs, velocities and loads the cap is never exceeded (by more than the
    // rounding of the rescale and of the test's norm).
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
    for (int k = 0; k < 1000; ++k) {
        Vec3 s{1e-5 * u(rng), 1e-5 * u(rng), 0};
        const Vec3 v{0.1 * u(rng), 0.1 * u(rng), 0};
        const double load = 0.1 * pos(rng);
        const Vec3 f = tangential_force(p, patch(), s, kN, v, load, kDt).force;
        ASSERT_LE(norm(f), mu * load * (1 + kRel)) << "case " << k;
    }
}

// The normal turns by theta between two steps; the spring is projected into the new tangent
// plane and rescaled to its old length: it ends along the projection of the old spring, normal
// to the new n, as long as before. For theta = 1e-4 the law takes its series, whose error is
// below 0.32 eps^3 = 3e-25 (eps = sin^2 theta); for 0.3 rad the exact square root; both leave
// only rounding, 1e-14 of |delta_t|.
TEST(TangentialHistory, SpringStaysInTheTangentPlaneWhenTheNormalRotates) {
    const TangentialHistoryParams p = make_tangential_history_params(kE, kNu, kE, kNu, 0.9, 1e3);
    for (double theta : {1e-4, 0.3}) {
        const Vec3 n{std::sin(theta), 0, std::cos(theta)};  // kN turned about y
        const Vec3 old_spring{2e-7, 1e-7, 0};
        Vec3 shear = old_spring;
        tangential_force(p, patch(), shear, n, {}, 1.0, kDt);  // v_t = 0: no growth
        const Vec3 projected = old_spring - dot(old_spring, n) * n;
        const double len = norm(old_spring);
        EXPECT_NEAR(dot(shear, n), 0.0, kRel * len) << "theta = " << theta;
        EXPECT_NEAR(norm(shear), len, kRel * len) << "theta = " << theta;
        EXPECT_NEAR(norm(shear - (len / norm(projected)) * projected), 0.0, kRel * len);
        ASSERT_GT(std::abs(dot(old_spring, n)), 1e-5 * len) << "the rotation must matter";
    }
    // A zero spring (a fresh contact) stays zero.
    Vec3 zero{};
    rotate_into_tangent_plane(zero, {0.6, 0, 0.8});
    EXPECT_EQ(norm2(zero), 0.0);
}

TEST(TangentialHistory, LiggghtsProjectsWithoutRestoringTheLength) {
    TangentialHistoryParams p = make_tangential_history_params(kE, kNu, kE, kNu, 0.9, 1e3);
    p.liggghts = true;
    const Vec3 n{std::sin(0.3), 0, std::cos(0.3)};
    const Vec3 old_spring{2e-7, 1e-7, 0};
    Vec3 shear = old_spring;
    tangential_force(p, patch(), shear, n, {}, 1.0, kDt);
    const Vec3 projected = old_spring - dot(old_spring, n) * n;
    EXPECT_NEAR(norm(shear - projected), 0.0, kRel * norm(old_spring));
    ASSERT_LT(norm(projected), 0.99 * norm(old_spring)) << "the rotation must shorten it";
}

TEST(TangentialHistory, LiggghtsCapsTheSpringAloneAndDropsTheDashpotWhileSliding) {
    TangentialHistoryParams p = make_tangential_history_params(kE, kNu, kE, kNu, 0.9, 0.5);
    p.liggghts = true;
    const ContactPatch pa = patch();
    const double kt = 8.0 * p.effective_shear * pa.radius;
    const double gamma_t = p.damping * pa.damping_scale;
    const double fn = 1e-2, cap = 0.5 * fn;
    const Vec3 v_t{0.1, 0, 0};
    // Sticking: the spring alone is below the cap, spring plus dashpot above it. LIGGGHTS
    // keeps both (the force exceeds mu |F_n|); conepen's own integration caps the sum.
    const double spring_len = 0.9 * cap / kt;
    ASSERT_GT(kt * spring_len + gamma_t * norm(v_t), cap) << "the dashpot must cross the cap";
    Vec3 shear{spring_len - kDt * v_t.x, 0, 0};  // spring and dashpot both along -x
    Vec3 want_shear = shear + kDt * v_t;
    TangentialContact c = tangential_force(p, pa, shear, kN, v_t, fn, kDt);
    const Vec3 want = -kt * want_shear - gamma_t * v_t;
    EXPECT_NEAR(norm(c.force - want), 0.0, kRel * norm(want));
    EXPECT_GT(norm(c.force), cap);
    EXPECT_NEAR(norm(shear - want_shear), 0.0, kRel * norm(want_shear));
    TangentialHistoryParams own = p;
    own.liggghts = false;
    Vec3 own_shear{spring_len - kDt * v_t.x, 0, 0};
    EXPECT_NEAR(norm(tangential_force(own, pa, own_shear, kN, v_t, fn, kDt).force), cap,
                kRel * cap);
    // Sliding: the spring beyond the cap is set back to it and the force is the spring's.
    Vec3 far{3.0 * cap / kt, -1.0 * cap / kt, 0};
    const Vec3 trial = -kt * (far + kDt * v_t);
    c = tangential_force(p, pa, far, kN, v_t, fn, kDt);
    EXPECT_NEAR(norm(c.force), cap, kRel * cap);
    EXPECT_NEAR(norm(c.force - (cap / norm(trial)) * trial), 0.0, kRel * cap);
    EXPECT_NEAR(norm(far + (1.0 / kt) * c.force), 0.0, kRel * norm(far));
}

}  // namespace
}  // namespace conepen::dem
