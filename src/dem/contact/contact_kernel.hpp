// One contact, all laws of its PairMaterial row together: the normal law (Hertz), the
// tangential spring with its Coulomb cap and the row's rolling law (Jiang's rolling and
// twisting resistance, or LIGGGHTS's epsd3, or none). Pure function: geometry, velocities and
// material in; force, torques and the updated history out. Used for grain-grain, grain-floor
// and grain-cone contacts alike (a wall is a body of infinite radius and mass moving at a
// prescribed velocity).
//
// The contact point lies in the middle of the overlap, at r - delta_n / 2 from a grain's
// centre (as in LIGGGHTS 3.8, src/surface_model_default.h, for pairs and walls alike): that is
// the lever arm of the tangential force and of the rotation in the contact point's velocity.
#pragma once

#include "dem/contact/contact_history.hpp"
#include "dem/contact/contact_patch.hpp"
#include "dem/contact/pair_material.hpp"
#include "dem/vec3.hpp"

namespace conepen::dem {

struct ContactGeometry {
    Vec3 normal;                 // unit normal from body j to grain i
    double overlap;              // delta_n > 0 [m]
    double r_i;                  // radius of grain i [m]
    double r_j;                  // radius of body j (0 for a wall: no lever arm) [m]
    double r_eff;                // R* [m]
    double sqrt_m_eff;           // sqrt(m*) [kg^1/2]
    double rolling_inertia = 0;  // I_r of epsd3_rolling.hpp [kg m^2]; read by epsd3 only
};

struct ContactMotion {
    Vec3 v_i, v_j;          // centre velocities (a wall: its velocity) [m/s]
    Vec3 omega_i, omega_j;  // angular velocities [rad/s]
};

struct ContactResult {
    Vec3 force_i;         // force on grain i; body j receives -force_i [N]
    Vec3 torque_i;        // torque on grain i about its centre [N m]
    Vec3 torque_j;        // torque on body j about its centre [N m]
    double normal_force;  // F_n along the normal [N]
};

// kLaw: the row's rolling law, m.rolling_law (the overload below chooses). A loop over many
// contacts of one row takes the template, so that the choice is made once, outside the loop
// (contact_lanes.cpp).
// kLiggghtsTangential: the row's tangential integration, m.tangential.liggghts, likewise.
template <RollingLaw kLaw, bool kLiggghtsTangential>
[[gnu::always_inline]] inline ContactResult evaluate_contact(const ContactGeometry& g,
                                                             const ContactMotion& v,
                                                             const PairMaterial& m,
                                                             ContactHistory& hist, double dt) {
    const Vec3& n = g.normal;
    // Velocity of i's contact point relative to j's: v_i - v_j - (c_i w_i + c_j w_j) x n, with
    // the lever arms c = r - delta_n / 2 (none on a wall's side).
    const double c_i = g.r_i - 0.5 * g.overlap;
    const double c_j = g.r_j > 0.0 ? g.r_j - 0.5 * g.overlap : 0.0;
    const Vec3 w_lever = c_i * v.omega_i + c_j * v.omega_j;
    const Vec3 v_rel = v.v_i - v.v_j - cross(w_lever, n);
    const double v_n = dot(v_rel, n);
    const Vec3 v_t = v_rel - v_n * n;

    const ContactPatch patch = contact_patch(g.overlap, g.r_eff, g.sqrt_m_eff);
    const NormalContact nc = normal_force(m.normal, patch, g.overlap, v_n);
    const double fn_abs = std::abs(nc.force);
    const TangentialContact tc =
        tangential_force<kLiggghtsTangential>(m.tangential, patch, hist.shear, n, v_t, fn_abs, dt);
    ContactResult r;
    r.normal_force = nc.force;
    r.force_i = nc.force * n + tc.force;
    const Vec3 nxft = cross(n, tc.force);
    r.torque_i = -c_i * nxft;
    r.torque_j = -c_j * nxft;
    if constexpr (kLaw == RollingLaw::jiang) {
        const RollingLoad load{fn_abs,     m.tangential.friction, nc.stiffness,
                               nc.damping, tc.stiffness,          tc.damping};
        const Vec3 mr =
            rolling_twisting_moment(m.jiang, g.r_eff, hist, n, v.omega_i - v.omega_j, load, dt);
        r.torque_i += mr;
        r.torque_j -= mr;
    } else if constexpr (kLaw == RollingLaw::epsd3) {
        const Epsd3Load load{fn_abs, nc.stiffness, g.rolling_inertia};
        // On a wall LIGGGHTS hands epsd3 the rotation c_i omega_i / |x_i - contact point|,
        // c_i = r_i - delta_n / 2 against a distance r_i - delta_n (epsd3_rolling.hpp).
        const double wall_rate = g.r_j > 0.0 ? 1.0 : c_i / (g.r_i - g.overlap);
        const Vec3 w_rel = wall_rate * (v.omega_i - v.omega_j);
        const Vec3 mr = epsd3_moment(m.epsd3, g.r_eff, hist, n, w_rel, load, dt);
        r.torque_i += mr;
        r.torque_j -= mr;
    }
    return r;
}

// One contact: the rolling law runs only where the row has one, so a chi = 0 contact computes
// no rolling terms (none to throw away) and its rolling and twisting histories stay zero.
[[gnu::always_inline]] inline ContactResult evaluate_contact(const ContactGeometry& g,
                                                             const ContactMotion& v,
                                                             const PairMaterial& m,
                                                             ContactHistory& hist, double dt) {
    if (m.tangential.liggghts) {
        switch (m.rolling_law) {
            case RollingLaw::jiang:
                return evaluate_contact<RollingLaw::jiang, true>(g, v, m, hist, dt);
            case RollingLaw::epsd3:
                return evaluate_contact<RollingLaw::epsd3, true>(g, v, m, hist, dt);
            case RollingLaw::none:
                break;
        }
        return evaluate_contact<RollingLaw::none, true>(g, v, m, hist, dt);
    }
    switch (m.rolling_law) {
        case RollingLaw::jiang:
            return evaluate_contact<RollingLaw::jiang, false>(g, v, m, hist, dt);
        case RollingLaw::epsd3:
            return evaluate_contact<RollingLaw::epsd3, false>(g, v, m, hist, dt);
        case RollingLaw::none:
            break;
    }
    return evaluate_contact<RollingLaw::none, false>(g, v, m, hist, dt);
}

}  // namespace conepen::dem
