// epsd3_rolling.hpp against LIGGGHTS-PUBLIC 3.8's src/rolling_model_epsd3.h, written out by
// hand: below the cap the moment is the accumulated spring k_r sum(w dt) plus the dashpot
// eta 2 sqrt(I_r k_r) w, k_r = c k_n rmu^2 r*^2; at the cap rmu r* |F_n| the spring is held at
// the cap and the dashpot is dropped; with torsion the twist about n enters the same spring,
// without (walls) it does not; the spring is accumulated in the global frame (not rotated
// with the contact normal).
//
// Tolerances: law and closed form are chains of about ten correctly rounded operations each
// (1.1e-16 relative apiece): 1e-14 relative keeps a margin of ten and catches any wrong factor.
#include "dem/contact/epsd3_rolling.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace conepen::dem {
namespace {

constexpr double kRel = 1e-14;  // see the top of the file

constexpr double kREff = 0.5e-3, kDt = 1e-6;  // [m], [s]
const Vec3 kN{0, 0, 1};
// Two 2 mm beads at 1 um overlap: |F_n| and k_n of that order, I_r = 1.4 a b / (a + b).
const Epsd3Load kLoad{0.03, 2.4e4, epsd3_pair_inertia(1.05e-5 * 1e-6, 1.05e-5 * 1e-6)};
const Epsd3Params kParams = epsd3_params_for_jiang(0.9, 0.6, kInertiaFactorEqualSpheres, true);

double kr() { return kParams.stiffness * kLoad.kn * std::pow(kParams.rolling_friction * kREff, 2); }

TEST(Epsd3, BelowTheCapTheMomentIsTheAccumulatedSpringPlusDashpot) {
    const Vec3 w{3.0, 1.0, -2.0};  // with a twist about n: torsion on
    ContactHistory h;
    h.roll = {1e-9, -2e-9, 0.5e-9};
    const Vec3 spring = h.roll - (kr() * kDt) * w;
    const Vec3 m = epsd3_moment(kParams, kREff, h, kN, w, kLoad, kDt);
    const double eta = kParams.damping * 2.0 * std::sqrt(kLoad.rolling_inertia * kr());
    const Vec3 want = spring - eta * w;
    ASSERT_LT(norm(spring), kParams.rolling_friction * kREff * kLoad.fn_abs) << "below the cap";
    EXPECT_NEAR(norm(m - want), 0.0, kRel * norm(want));
    EXPECT_NEAR(norm(h.roll - spring), 0.0, kRel * norm(spring)) << "the spring is stored";
    EXPECT_GT(kParams.damping, 0.0);
}

TEST(Epsd3, AtTheCapTheSpringIsHeldThereAndTheDashpotIsDropped) {
    const double cap = kParams.rolling_friction * kREff * kLoad.fn_abs;
    const Vec3 w{0.5, 0, 0};
    ContactHistory h;
    h.roll = {3.0 * cap, -4.0 * cap, 0};
    const Vec3 trial = h.roll - (kr() * kDt) * w;
    const Vec3 m = epsd3_moment(kParams, kREff, h, kN, w, kLoad, kDt);
    EXPECT_NEAR(norm(m), cap, kRel * cap);
    EXPECT_NEAR(norm(m - (cap / norm(trial)) * trial), 0.0, kRel * cap);
    EXPECT_NEAR(norm(h.roll - m), 0.0, kRel * cap);
}

TEST(Epsd3, WallsLeaveTheTwistOutAndTheSpringIsNotRotatedWithTheNormal) {
    Epsd3Params wall = epsd3_params_for_jiang(0.9, 0.6, kInertiaFactorWall, false);
    ContactHistory h;
    h.roll = {2e-9, 0, 1e-9};  // a moment with a part along n stays as it is
    const Vec3 before = h.roll;
    const Vec3 twist_only = 7.0 * kN;
    const Epsd3Load load{kLoad.fn_abs, kLoad.kn, epsd3_wall_inertia(1.05e-5 * 1e-6)};
    const Vec3 m = epsd3_moment(wall, kREff, h, kN, twist_only, load, kDt);
    EXPECT_EQ(norm(h.roll - before), 0.0) << "no twist without torsion, no rotation of the spring";
    EXPECT_EQ(norm(m - before), 0.0);
    // With torsion the twist loads the spring.
    ContactHistory t;
    epsd3_moment(kParams, kREff, t, kN, twist_only, kLoad, kDt);
    EXPECT_NEAR(t.roll.z, -kr() * kDt * 7.0, kRel * kr() * kDt * 7.0);
}

TEST(Epsd3, JiangMappingGivesJiangsCapAndATenPercentStifferSpring) {
    // rmu = 0.525 chi: the cap rmu r* |F_n| is Jiang's 0.525 chi r* |F_n|.
    EXPECT_NEAR(kParams.rolling_friction, 0.525 * 0.6, kRel);
    // k_r / Jiang's 0.25 (chi r*)^2 k_n = c 0.525^2 / 0.25 = 1.1025 with c = 1.
    const double jiang = 0.25 * std::pow(0.6 * kREff, 2) * kLoad.kn;
    EXPECT_NEAR(kr() / jiang, 1.1025, kRel);
    // The dashpot eta 2 sqrt(I_r k_r) equals Jiang's 0.25 (chi r*)^2 gamma_n for equal spheres
    // (I_r = 5.6 m* r*^2 there), gamma_n = 2 sqrt(5/6) |beta| sqrt(1.5 k_n m*) (hertz.hpp).
    const double m_eff = 0.5 * 1.05e-5, r_eff = kREff;
    const double i_r = kInertiaFactorEqualSpheres * m_eff * r_eff * r_eff;
    const double gamma_n =
        k2Sqrt56 * std::abs(damping_beta(0.9)) * std::sqrt(1.5 * kLoad.kn * m_eff);
    const double ours = kParams.damping * 2.0 * std::sqrt(i_r * kr());
    EXPECT_NEAR(ours / (0.25 * std::pow(0.6 * r_eff, 2) * gamma_n), 1.0, 1e-13);
    EXPECT_FALSE(epsd3_params_for_jiang(0.9, 0.0, kInertiaFactorWall, false).resists());
}

}  // namespace
}  // namespace conepen::dem
