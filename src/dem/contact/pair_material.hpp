// Effective material constants of one kind of contact (grain-grain, grain-floor, grain-cone),
// computed once from E, nu, e, mu and chi of the two bodies (LIGGGHTS `hertz` conventions):
//   Y* = [(1-nu1^2)/E1 + (1-nu2^2)/E2]^-1,  G* = [2(2-nu1)(1+nu1)/E1 + 2(2-nu2)(1+nu2)/E2]^-1,
//   beta = ln e / sqrt(ln^2 e + pi^2)   (so beta < 0 for e < 1 and beta = 0 for e = 1).
#pragma once

#include <cmath>

#include "core/constants.hpp"

namespace conepen::dem {

struct PairMaterial {
    double effective_youngs = 0;  // Y* [Pa]
    double effective_shear = 0;   // G* [Pa]
    double damping_beta = 0;      // beta [-], from the restitution coefficient
    double friction = 0;          // mu: Coulomb cap of the tangential force [-]
    double rolling_chi = 0;       // chi of Jiang et al. (2015); 0 switches rolling off [-]
    // Damping prefactors, so that gamma = prefactor sqrt(m*) (R* delta)^{1/4}:
    // -2 sqrt(5/6) beta sqrt(2 Y*) and -2 sqrt(5/6) beta sqrt(8 G*) [sqrt(Pa)].
    double damping_normal = 0, damping_tangential = 0;
};

inline PairMaterial make_pair_material(double E1, double nu1, double E2, double nu2,
                                       double restitution, double friction, double chi) {
    PairMaterial m;
    m.effective_youngs = 1.0 / ((1 - nu1 * nu1) / E1 + (1 - nu2 * nu2) / E2);
    m.effective_shear = 1.0 / (2 * (2 - nu1) * (1 + nu1) / E1 + 2 * (2 - nu2) * (1 + nu2) / E2);
    const double ln_e = std::log(restitution);
    m.damping_beta = ln_e / std::sqrt(ln_e * ln_e + kPi * kPi);
    m.friction = friction;
    m.rolling_chi = chi;
    constexpr double k2Sqrt56 = 1.8257418583505538;  // 2 sqrt(5/6)
    m.damping_normal = -k2Sqrt56 * m.damping_beta * std::sqrt(2.0 * m.effective_youngs);
    m.damping_tangential = -k2Sqrt56 * m.damping_beta * std::sqrt(8.0 * m.effective_shear);
    return m;
}

}  // namespace conepen::dem
