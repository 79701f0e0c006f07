// Rolling resistance `rolling_friction epsd3` of LIGGGHTS-PUBLIC 3.8 (src/rolling_model_epsd3.h,
// after Iwashita & Oda 1998, J. Eng. Mech. 124:285, and Ai et al. 2011, Powder Technol.
// 206:269, "EPSD"), as that source integrates it, SI:
//   k_r = c k_n rmu^2 r*^2 [N m/rad],   c >= 1 (LIGGGHTS's rollingStiffness) [-],
//   M_s <- M_s - k_r w dt   (accumulated in the global frame: not rotated with the contact,
//                            not rescaled when k_n changes) [N m],
//   |M_s| <= rmu r* |F_n|   (the cap acts on the spring; at the cap M = M_s, no dashpot),
//   below the cap  M = M_s - eta 2 sqrt(I_r k_r) w   [N m],
//   I_r = 1.4 m_i r_i^2 m_j r_j^2 / (m_i r_i^2 + m_j r_j^2), or 1.4 m r^2 on a wall [kg m^2].
// w is omega_i - omega_j with `torsionTorque on` (grain pairs: the twist about n enters the
// same spring and cap) and its part normal to n otherwise (walls: 3.8's wall/gran does not
// accept torsionTorque). On a wall LIGGGHTS computes w as (r - delta_n / 2) omega_i /
// (r - delta_n), its contact lever over the distance from the centre to the wall
// (src/surface_model_default.h), a factor 1 + delta_n / (2 r) that the kernel
// (contact_kernel.hpp) applies as well. M is the moment on grain i; body j receives -M. k_n is the
// Hertz stiffness of the step (hertz.hpp), F_n the Hertz force including its dashpot, r* = R*.
//
// Mapping from Jiang's chi (jiang_rolling.hpp), as the LIGGGHTS deck writes it:
// rmu = 0.525 chi gives Jiang's rolling cap exactly; Jiang's stiffness 0.25 (chi r*)^2 k_n
// would need c = 0.25 / 0.525^2 = 0.907 < 1, so c = 1 and the spring is 10 % stiffer;
// eta = 0.25 sqrt(1.25) |beta| chi / (0.525 sqrt(s c)) reproduces Jiang's dashpot for
// I_r = s m* r*^2 (s = 5.6 two equal spheres, 1.4 a sphere on a wall), beta = ln e /
// sqrt(ln^2 e + pi^2).
#pragma once

#include <cmath>

#include "dem/contact/contact_history.hpp"
#include "dem/contact/contact_patch.hpp"
#include "dem/vec3.hpp"

namespace conepen::dem {

inline constexpr double kJiangRollingCap = 0.525;          // Jiang's cap coefficient [-]
inline constexpr double kJiangRollingStiffness = 0.25;     // Jiang's 0.25 (chi r*)^2 [-]
inline constexpr double kEpsd3StiffnessFactor = 1.0;       // c, the least LIGGGHTS accepts
inline constexpr double kInertiaFactorEqualSpheres = 5.6;  // I_r / (m* r*^2), equal spheres
inline constexpr double kInertiaFactorWall = 1.4;          // I_r / (m r^2), sphere on a wall

struct Epsd3Params {
    double rolling_friction = 0;               // rmu [-]; 0: no rolling resistance
    double damping = 0;                        // eta, coefficientRollingViscousDamping [-]
    double stiffness = kEpsd3StiffnessFactor;  // c, rollingStiffness [-]
    bool torsion = true;                       // torsionTorque: the twist enters the spring
    bool resists() const { return rolling_friction > 0; }
};

// eta that reproduces Jiang's dashpot for inertia factor s (see the top of this file).
inline double epsd3_damping_for_jiang(double restitution, double chi, double inertia_factor) {
    if (chi <= 0.0) return 0.0;  // rmu = 0: no spring, nothing to damp
    return kJiangRollingStiffness * std::sqrt(1.25) * std::abs(damping_beta(restitution)) * chi /
           (kJiangRollingCap * std::sqrt(inertia_factor * kEpsd3StiffnessFactor));
}

// The epsd3 parameters closest to Jiang's law of width ratio chi, with the dashpot matched for
// inertia factor s; torsion as LIGGGHTS allows it for the contact's kind.
inline Epsd3Params epsd3_params_for_jiang(double restitution, double chi, double inertia_factor,
                                          bool torsion) {
    return {kJiangRollingCap * chi, epsd3_damping_for_jiang(restitution, chi, inertia_factor),
            kEpsd3StiffnessFactor, torsion};
}

// I_r of a pair from a = m_i r_i^2 and b = m_j r_j^2, and of a grain on a wall [kg m^2].
inline double epsd3_pair_inertia(double a, double b) { return 1.4 * a * b / (a + b); }
inline double epsd3_wall_inertia(double m_r2) { return 1.4 * m_r2; }

// What the normal law gives the rolling law, and the pair's rolling inertia.
struct Epsd3Load {
    double fn_abs;           // |F_n| [N]
    double kn;               // k_n [N/m]
    double rolling_inertia;  // I_r [kg m^2]
};

// Returns the moment on grain i [N m] and updates the accumulated spring moment hist.roll
// [N m] (hist.twist is not used). r_eff: R* [m]; omega_rel = omega_i - omega_j [rad/s]. Requires
// p.resists(). Branch-free (selects), like the other laws.
inline Vec3 epsd3_moment(const Epsd3Params& p, double r_eff, ContactHistory& hist, const Vec3& n,
                         const Vec3& omega_rel, const Epsd3Load& in, double dt) {
    // Without torsion (walls) the part along n is taken out. A factor 0 or 1 rather than a
    // select on p.torsion: GCC 12 leaves a loop scalar rather than vectorise a select on a
    // loop-invariant flag (contact_lanes.cpp). Same bits: x - 0 * y = x for finite y.
    const double drop_twist = p.torsion ? 0.0 : 1.0;
    const Vec3 w = omega_rel - (drop_twist * dot(omega_rel, n)) * n;
    const double kr = p.stiffness * in.kn * p.rolling_friction * p.rolling_friction * r_eff * r_eff;
    Vec3 spring = hist.roll - (dt * kr) * w;
    const double cap = in.fn_abs * r_eff * p.rolling_friction;
    const double s2 = norm2(spring);
    const bool capped = s2 > cap * cap;  // implies s2 > 0
    spring *= capped ? cap / std::sqrt(s2) : 1.0;
    hist.roll = spring;
    const double eta = capped ? 0.0 : p.damping * 2.0 * std::sqrt(in.rolling_inertia * kr);
    return spring - eta * w;
}

}  // namespace conepen::dem
