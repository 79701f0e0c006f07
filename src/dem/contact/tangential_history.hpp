// Tangential spring with history and Coulomb cap, LIGGGHTS `tangential history` / LAMMPS
// `gran/hertz/history` (Cundall & Strack 1979; the paper's Eq. 3, second line):
//   delta_t <- delta_t projected on the current tangent plane, magnitude kept;
//   delta_t += v_t dt;
//   F_t = -k_t delta_t - gamma_t v_t;
//   if |F_t| > mu |F_n|:  F_t <- mu |F_n| F_t / |F_t|  and the spring is rescaled so that
//   -k_t delta_t - gamma_t v_t equals the capped force (sliding keeps the spring at the cap).
#pragma once

#include <cmath>

#include "dem/vec3.hpp"

namespace conepen::dem {

// Rotates a history vector into the plane normal to n, keeping its length: the normal part
// is removed and the rest scaled by 1/sqrt(1 - eps), eps = (h.n)^2 / |h|^2. Between two steps
// n turns by a tiny angle, so eps is ~1e-8 and the series 1 + eps/2 + 3 eps^2/8 (error below
// 0.32 eps^3) replaces the square root; larger eps take the exact form, and a zero or purely
// normal h is left as it is (eps = 0 or 1: factor 1). Branch-free (selects, no jumps), so that
// a loop over contacts runs in SIMD lanes (contact_lanes.hpp); every lane computes both forms
// and keeps one, which gives the same bits as choosing first.
inline void rotate_into_tangent_plane(Vec3& h, const Vec3& n) {
    const double before = norm2(h);
    const double hn = dot(h, n);
    h -= hn * n;
    const double eps = before > 0.0 ? hn * hn / before : 0.0;
    const double series = 1.0 + eps * (0.5 + 0.375 * eps);
    const double exact = 1.0 / std::sqrt(1.0 - eps);
    h *= eps < 1e-4 ? series : (eps < 1.0 ? exact : 1.0);
}

// Returns the tangential force on grain i [N] and updates its spring `shear` [m].
// Branch-free like rotate_into_tangent_plane.
inline Vec3 tangential_history_force(Vec3& shear, const Vec3& n, const Vec3& v_t, double kt,
                                     double gamma_t, double friction, double fn_abs, double dt) {
    rotate_into_tangent_plane(shear, n);
    shear += dt * v_t;
    Vec3 ft = -kt * shear - gamma_t * v_t;
    const double cap = friction * fn_abs;
    const double ft2 = norm2(ft);
    const bool sliding = ft2 > cap * cap;  // implies ft2 > 0
    ft *= sliding ? cap / std::sqrt(ft2) : 1.0;
    const Vec3 at_cap = (-1.0 / kt) * (ft + gamma_t * v_t);
    shear = select(sliding, at_cap, shear);
    return ft;
}

}  // namespace conepen::dem
