// The contact laws of one kind of contact (grain-grain, grain-floor, grain-cone): one row of
// the engine's material table (system.hpp, Materials), one parameter struct per law, built
// once from E, nu, e, mu and chi of the two bodies and the scene's choice of laws.
//
// To add a law: write its header in this folder (formula and source on top, a parameter
// struct, a make_ function and the evaluate function for its role: normal_force,
// tangential_force or a moment), give the row a line for it below and make_pair_material a
// line that builds it. A rolling law is also a RollingLaw value, on which the kernel
// (contact_kernel.hpp) chooses its loop once per row.
#pragma once

#include "dem/contact/epsd3_rolling.hpp"
#include "dem/contact/hertz.hpp"
#include "dem/contact/jiang_rolling.hpp"
#include "dem/contact/tangential_history.hpp"

namespace conepen::dem {

// Which rolling law a row runs. `none` also for a law whose coefficient is zero: such a row
// does no rolling work at all.
enum class RollingLaw { none, jiang, epsd3 };

struct PairMaterial {
    HertzParams normal;                  // hertz.hpp
    TangentialHistoryParams tangential;  // tangential_history.hpp
    RollingLaw rolling_law = RollingLaw::none;
    JiangParams jiang;  // jiang_rolling.hpp, when rolling_law == jiang
    Epsd3Params epsd3;  // epsd3_rolling.hpp, when rolling_law == epsd3
};

// The scene's choice of laws.
struct LawChoice {
    RollingLaw rolling = RollingLaw::jiang;  // the law a chi > 0 row runs
    bool liggghts_tangential = false;        // TangentialHistoryParams::liggghts
};

// The row's kind of contact, which sets what epsd3 does as LIGGGHTS does it.
enum class ContactKind { grain_pair, floor, cone };

// Young's moduli E1, E2 [Pa], Poisson ratios nu1, nu2 [-], restitution e [-], friction mu [-]
// and contact-width ratio chi [-] of the pair. epsd3 takes its coefficients from chi
// (epsd3_params_for_jiang), with the dashpot matched as the LIGGGHTS deck matches it: for
// equal spheres on grain pairs and the floor (which the deck gives the grains' own type), for
// a sphere on a wall on the cone; the twist enters its spring on grain pairs only.
inline PairMaterial make_pair_material(double E1, double nu1, double E2, double nu2,
                                       double restitution, double friction, double chi,
                                       const LawChoice& laws = {},
                                       ContactKind kind = ContactKind::grain_pair) {
    PairMaterial m;
    m.normal = make_hertz_params(E1, nu1, E2, nu2, restitution);
    m.tangential = make_tangential_history_params(E1, nu1, E2, nu2, restitution, friction);
    m.tangential.liggghts = laws.liggghts_tangential;
    m.jiang = JiangParams{chi};
    const double s = kind == ContactKind::cone ? kInertiaFactorWall : kInertiaFactorEqualSpheres;
    m.epsd3 = epsd3_params_for_jiang(restitution, chi, s, kind == ContactKind::grain_pair);
    m.rolling_law = chi > 0 ? laws.rolling : RollingLaw::none;
    return m;
}

}  // namespace conepen::dem
