// The Hertz contact patch that the normal law (hertz.hpp) and the tangential spring
// (tangential_history.hpp) of LIGGGHTS-PUBLIC 3.8 `model hertz` share (Kloss et al. 2012,
// Prog. Comput. Fluid Dyn. 12:140, doi:10.1504/PCFD.2012.047457, Eq. 3), SI units:
//   a = sqrt(R* delta_n)                  contact radius [m] (both stiffnesses are linear in a),
//   s = sqrt(m* a)                        damping scale [kg^1/2 m^1/2] (gamma = prefactor s),
//   beta = ln e / sqrt(ln^2 e + pi^2)     damping ratio [-] from the restitution e in (0, 1].
// The kernel computes a and s once per contact (two square roots) and hands them to both laws.
#pragma once

#include <cmath>

#include "core/constants.hpp"

namespace conepen::dem {

struct ContactPatch {
    double radius;         // a = sqrt(R* delta_n) [m]
    double damping_scale;  // sqrt(m* a) [kg^1/2 m^1/2]
};

// The pair's reduced radius R* = r_i r_j / (r_i + r_j) [m] and sqrt(m*) = sqrt(1 / (1/m_i +
// 1/m_j)) [kg^1/2] from the grains' radii and inverse masses (a frozen grain's 1/m = 0 gives
// the wall's m* = m_i). The force pass computes them for each touching pair in the SIMD lanes:
// at 10^6 grains a stored value per listed pair cost more in memory traffic than the division.
inline double reduced_radius(double r_i, double r_j) { return r_i * r_j / (r_i + r_j); }
inline double sqrt_reduced_mass(double inv_m_i, double inv_m_j) {
    return std::sqrt(1.0 / (inv_m_i + inv_m_j));
}

// overlap delta_n [m], R* [m], sqrt(m*) [kg^1/2].
inline ContactPatch contact_patch(double overlap, double r_eff, double sqrt_m_eff) {
    const double a = std::sqrt(r_eff * overlap);
    return {a, sqrt_m_eff * std::sqrt(a)};
}

// beta < 0 for e < 1, beta = 0 for e = 1 (no damping).
inline double damping_beta(double restitution) {
    const double ln_e = std::log(restitution);
    return ln_e / std::sqrt(ln_e * ln_e + kPi * kPi);
}

// 2 sqrt(5/6), the factor of LIGGGHTS' damping coefficients gamma = -2 sqrt(5/6) beta sqrt(S m*).
inline constexpr double k2Sqrt56 = 1.8257418583505538;

}  // namespace conepen::dem
