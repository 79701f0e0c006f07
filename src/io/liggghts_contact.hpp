// conepen's contact parameters mapped onto LIGGGHTS 3.8's
// `hertz tangential history rolling_friction epsd3` (LIGGGHTS-PUBLIC has no Jiang model).
//
// The law itself and the mapping from Jiang's chi are dem/contact/epsd3_rolling.hpp's (the
// engine runs the same law for [contact] rolling = "epsd3"); this file gives them the names
// of LIGGGHTS's fix property/global.
//
// Twisting: Jiang's M_s (cap 0.65 mu chi r* |F_n|, stiffness 0.5 (chi r*)^2 k_t) has no
// LIGGGHTS-PUBLIC counterpart; `torsionTorque on` feeds the twist into the rolling spring and
// cap for grain pairs only (3.8.0's wall/gran rejects the keyword).
#pragma once

#include "core/scene.hpp"
#include "dem/contact/epsd3_rolling.hpp"

namespace conepen {

using dem::kEpsd3StiffnessFactor;
using dem::kInertiaFactorEqualSpheres;
using dem::kInertiaFactorWall;
using dem::kJiangRollingCap;

struct LiggghtsPairCoefficients {
    double friction = 0.0;          // coefficientFriction [-]
    double rolling_friction = 0.0;  // coefficientRollingFriction rmu [-]
    double rolling_damping = 0.0;   // coefficientRollingViscousDamping eta [-]
};

// Atom type 1 = grains (and the floor, a type-1 primitive wall), type 2 = the cone mesh.
struct LiggghtsMaterial {
    double youngs_modulus = 0.0;                       // [Pa], both types
    double poisson_ratio = 0.0;                        // [-], both types
    double restitution = 0.0;                          // [-], every type pair
    LiggghtsPairCoefficients grain_grain;              // pair 1-1 (also the floor)
    LiggghtsPairCoefficients grain_object;             // pairs 1-2, 2-2
    double rolling_stiffness = kEpsd3StiffnessFactor;  // rollingStiffness c [-]
};

// LIGGGHTS's beta = ln e / sqrt(ln^2 e + pi^2) for restitution e in (0, 1].
double restitution_beta(double restitution);

// The mapping for the scene's material with grain-grain friction mu_gg and shape parameter chi
// (the preparation stage passes its own lower values; the cone keeps mu_og throughout).
LiggghtsMaterial map_liggghts_material(const MaterialSpec& m, double friction_grain_grain,
                                       double chi);

}  // namespace conepen
