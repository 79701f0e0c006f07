// Tangential spring with history and Coulomb cap, LIGGGHTS-PUBLIC 3.8 `tangential history` /
// LAMMPS `gran/hertz/history` (Cundall & Strack 1979, Geotechnique 29:47; Kloss et al. 2012,
// doi:10.1504/PCFD.2012.047457, Eq. 3 second line), with Mindlin's (1949, J. Appl. Mech.
// 16:259) no-slip stiffness on the Hertz patch a = sqrt(R* delta_n) (contact_patch.hpp), SI:
//   k_t = 8 G* a [N/m],  gamma_t = -2 sqrt(5/6) beta sqrt(8 G* a m*) [kg/s],
//   G* = [2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2]^-1 [Pa];
//   delta_t <- delta_t rotated into the current tangent plane (length kept), += v_t dt [m];
//   F_t = -k_t delta_t - gamma_t v_t [N];  if |F_t| > mu |F_n|: F_t <- mu |F_n| F_t / |F_t|
//   and the spring is rescaled so that -k_t delta_t - gamma_t v_t equals the capped force.
// LIGGGHTS 3.8 itself (src/tangential_model_history.h) integrates the same law in another way,
// which TangentialHistoryParams::liggghts selects (scene key [contact] tangential = "liggghts"):
//   delta_t <- its tangential part (length not restored), += v_t dt;
//   F_s = -k_t delta_t;  if |F_s| > mu |F_n|: F_t = mu |F_n| F_s / |F_s|, delta_t = -F_t / k_t
//   (no dashpot while sliding); else F_t = F_s - gamma_t v_t (which may exceed mu |F_n|).
#pragma once

#include <cmath>

#include "dem/contact/contact_patch.hpp"
#include "dem/vec3.hpp"

namespace conepen::dem {

struct TangentialHistoryParams {
    double effective_shear = 0;  // G* [Pa]
    double damping = 0;          // -2 sqrt(5/6) beta sqrt(8 G*), so gamma_t = damping s [Pa^1/2]
    double friction = 0;         // mu, the Coulomb cap |F_t| <= mu |F_n| [-]
    bool liggghts = false;       // LIGGGHTS 3.8's integration (see the top of this file)
};

// Young's moduli E1, E2 [Pa], Poisson ratios nu1, nu2 [-], restitution e [-], friction mu [-].
inline TangentialHistoryParams make_tangential_history_params(double E1, double nu1, double E2,
                                                              double nu2, double restitution,
                                                              double friction) {
    TangentialHistoryParams p;
    p.effective_shear = 1.0 / (2 * (2 - nu1) * (1 + nu1) / E1 + 2 * (2 - nu2) * (1 + nu2) / E2);
    p.damping = -k2Sqrt56 * damping_beta(restitution) * std::sqrt(8.0 * p.effective_shear);
    p.friction = friction;
    return p;
}

// Rotates a history vector into the plane normal to n, keeping its length: the normal part
// is removed and the rest scaled by 1/sqrt(1 - eps), eps = (h.n)^2 / |h|^2. Between two steps
// n turns by a tiny angle, so eps is ~1e-8 and the series 1 + eps/2 + 3 eps^2/8 (error below
// 0.32 eps^3) replaces the square root; larger eps take the exact form, and a zero or purely
// normal h is left as it is (eps = 0 or 1: factor 1). Branch-free (selects, no jumps), so that
// a loop over contacts runs in SIMD lanes (contact_lanes.hpp); every lane computes both forms
// and keeps one, which gives the same bits as choosing first.
inline void rotate_into_tangent_plane(Vec3& h, const Vec3& n, bool keep_length = true) {
    const double before = norm2(h);
    const double hn = dot(h, n);
    h -= hn * n;
    const double eps = before > 0.0 ? hn * hn / before : 0.0;
    const double series = 1.0 + eps * (0.5 + 0.375 * eps);
    const double exact = 1.0 / std::sqrt(1.0 - eps);
    const double scale = eps < 1e-4 ? series : (eps < 1.0 ? exact : 1.0);
    h *= keep_length ? scale : 1.0;
}

// What the tangential law gives a contact: the force and the two coefficients that the
// twisting law (jiang_rolling.hpp) scales.
struct TangentialContact {
    Vec3 force;        // F_t on grain i, in the tangent plane [N]
    double stiffness;  // k_t [N/m]
    double damping;    // gamma_t [kg/s]
};

// shear: the spring delta_t [m], updated (the part of it in the plane of n: both integrations
// add v_t, which lies in that plane, after the projection); n: unit normal; v_t: tangential
// relative velocity of i's contact point [m/s]; fn_abs: |F_n| [N]; dt [s]. Branch-free like
// rotate_into_tangent_plane.
// kLiggghts: the integration, fixed at compile time (p.liggghts must agree), so that a loop over
// contacts holds one of them and no select on a flag: GCC 12 leaves a loop scalar rather than
// vectorise a select on a loop-invariant bool ("relevant stmt not supported"), and with it the
// force pass ran 1.8x slower. The overload below chooses from p.liggghts.
template <bool kLiggghts>
inline TangentialContact tangential_force(const TangentialHistoryParams& p,
                                          const ContactPatch& patch, Vec3& shear, const Vec3& n,
                                          const Vec3& v_t, double fn_abs, double dt) {
    const double kt = 8.0 * p.effective_shear * patch.radius;
    const double gamma_t = p.damping * patch.damping_scale;
    rotate_into_tangent_plane(shear, n, !kLiggghts);
    shear += dt * v_t;
    // The capped part: spring and dashpot (conepen), or the spring alone (LIGGGHTS).
    const double gamma_capped = kLiggghts ? 0.0 : gamma_t;
    const Vec3 capped = -kt * shear - gamma_capped * v_t;
    const double cap = p.friction * fn_abs;
    const double c2 = norm2(capped);
    const bool sliding = c2 > cap * cap;  // implies c2 > 0
    const Vec3 sticking = -kt * shear - gamma_t * v_t;
    const double scale = sliding ? cap / std::sqrt(c2) : 1.0;
    // Component by component into the result: built as one Vec3 and copied into it, the
    // force kept GCC 12 from turning the contact loops into SIMD code (contact_lanes.cpp:
    // "more than one data ref in stmt"), which made the force pass 1.8x slower.
    TangentialContact tc;
    tc.force.x = sliding ? scale * capped.x : sticking.x;
    tc.force.y = sliding ? scale * capped.y : sticking.y;
    tc.force.z = sliding ? scale * capped.z : sticking.z;
    tc.stiffness = kt;
    tc.damping = gamma_t;
    const Vec3 at_cap = (-1.0 / kt) * (tc.force + gamma_capped * v_t);
    shear = select(sliding, at_cap, shear);
    return tc;
}

inline TangentialContact tangential_force(const TangentialHistoryParams& p,
                                          const ContactPatch& patch, Vec3& shear, const Vec3& n,
                                          const Vec3& v_t, double fn_abs, double dt) {
    return p.liggghts ? tangential_force<true>(p, patch, shear, n, v_t, fn_abs, dt)
                      : tangential_force<false>(p, patch, shear, n, v_t, fn_abs, dt);
}

// The energy in the spring, 1/2 k_t |delta_t|^2 [J], on a patch of radius a [m].
inline double spring_energy(const TangentialHistoryParams& p, double contact_radius,
                            const Vec3& shear) {
    const double kt = 8.0 * p.effective_shear * contact_radius;
    return 0.5 * kt * norm2(shear);
}

}  // namespace conepen::dem
