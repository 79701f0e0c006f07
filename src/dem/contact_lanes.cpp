#include "dem/contact_lanes.hpp"

#include <algorithm>

#include "dem/contact/contact_kernel.hpp"

namespace conepen::dem {

namespace {

template <RollingLaw kLaw, bool kLiggghtsTangential>
[[gnu::always_inline]] inline void lanes_impl(ContactLanes& L, std::size_t n, const PairMaterial& m,
                                              double dt) {
    using F = ContactLanes;
    const double* __restrict dx = L[F::dx];
    const double* __restrict dy = L[F::dy];
    const double* __restrict dz = L[F::dz];
    const double* __restrict d2 = L[F::d2];
    const double* __restrict ri = L[F::r_i];
    const double* __restrict rj = L[F::r_j];
    const double* __restrict imi = L[F::inv_m_i];
    const double* __restrict imj = L[F::inv_m_j];
    const double* __restrict inertia = L[F::rolling_inertia];
    const double* __restrict vix = L[F::v_ix];
    const double* __restrict viy = L[F::v_iy];
    const double* __restrict viz = L[F::v_iz];
    const double* __restrict vjx = L[F::v_jx];
    const double* __restrict vjy = L[F::v_jy];
    const double* __restrict vjz = L[F::v_jz];
    const double* __restrict wix = L[F::w_ix];
    const double* __restrict wiy = L[F::w_iy];
    const double* __restrict wiz = L[F::w_iz];
    const double* __restrict wjx = L[F::w_jx];
    const double* __restrict wjy = L[F::w_jy];
    const double* __restrict wjz = L[F::w_jz];
    double* __restrict sx = L[F::shear_x];
    double* __restrict sy = L[F::shear_y];
    double* __restrict sz = L[F::shear_z];
    double* __restrict rx = L[F::roll_x];
    double* __restrict ry = L[F::roll_y];
    double* __restrict rz = L[F::roll_z];
    double* __restrict tw = L[F::twist];
    double* __restrict fx = L[F::f_x];
    double* __restrict fy = L[F::f_y];
    double* __restrict fz = L[F::f_z];
    double* __restrict tix = L[F::t_ix];
    double* __restrict tiy = L[F::t_iy];
    double* __restrict tiz = L[F::t_iz];
    double* __restrict tjx = L[F::t_jx];
    double* __restrict tjy = L[F::t_jy];
    double* __restrict tjz = L[F::t_jz];
    double* __restrict ov = L[F::overlap_ratio];
    // No dependence between contacts; -fno-trapping-math (src/CMakeLists.txt) lets the compiler
    // evaluate both sides of the law's selects, which changes no value.
#pragma GCC ivdep
    for (std::size_t c = 0; c < n; ++c) {
        const double dist = std::sqrt(d2[c]);
        ContactGeometry g;
        g.normal = (1.0 / dist) * Vec3{dx[c], dy[c], dz[c]};
        g.overlap = ri[c] + rj[c] - dist;
        g.r_i = ri[c];
        g.r_j = rj[c];
        g.r_eff = reduced_radius(ri[c], rj[c]);
        g.sqrt_m_eff = sqrt_reduced_mass(imi[c], imj[c]);
        g.rolling_inertia = kLaw == RollingLaw::epsd3 ? inertia[c] : 0.0;
        const ContactMotion mo{{vix[c], viy[c], viz[c]},
                               {vjx[c], vjy[c], vjz[c]},
                               {wix[c], wiy[c], wiz[c]},
                               {wjx[c], wjy[c], wjz[c]}};
        ContactHistory h;
        h.shear = {sx[c], sy[c], sz[c]};
        h.roll = {rx[c], ry[c], rz[c]};
        h.twist = tw[c];
        const ContactResult r = evaluate_contact<kLaw, kLiggghtsTangential>(g, mo, m, h, dt);
        sx[c] = h.shear.x, sy[c] = h.shear.y, sz[c] = h.shear.z;
        rx[c] = h.roll.x, ry[c] = h.roll.y, rz[c] = h.roll.z;
        tw[c] = h.twist;
        fx[c] = r.force_i.x, fy[c] = r.force_i.y, fz[c] = r.force_i.z;
        tix[c] = r.torque_i.x, tiy[c] = r.torque_i.y, tiz[c] = r.torque_i.z;
        tjx[c] = r.torque_j.x, tjy[c] = r.torque_j.y, tjz[c] = r.torque_j.z;
        ov[c] = g.overlap * (1.0 / std::min(ri[c], rj[c]));
    }
}

// One body per rolling law and tangential integration, each compiled three times; the loader
// picks the widest the CPU runs. Separate functions rather than the loops under one `if` on m:
// there GCC 12 left the rolling loop scalar ("control flow in loop"), and a select on a flag of
// m inside the loop left every loop scalar (tangential_history.hpp). GCC reports which loops it
// vectorised with -fopt-info-vec; tests/dem/contact_lanes_vectorised.sh checks that all six do.
#define CONEPEN_LANES(name, law, liggghts)                                           \
    [[gnu::target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")]] void name( \
        ContactLanes& lanes, std::size_t n, const PairMaterial& m, double dt) {      \
        lanes_impl<law, liggghts>(lanes, n, m, dt);                                  \
    }
CONEPEN_LANES(lanes_jiang, RollingLaw::jiang, false)
CONEPEN_LANES(lanes_epsd3, RollingLaw::epsd3, false)
CONEPEN_LANES(lanes_plain, RollingLaw::none, false)
CONEPEN_LANES(lanes_jiang_liggghts, RollingLaw::jiang, true)
CONEPEN_LANES(lanes_epsd3_liggghts, RollingLaw::epsd3, true)
CONEPEN_LANES(lanes_plain_liggghts, RollingLaw::none, true)
#undef CONEPEN_LANES

}  // namespace

// The row's laws choose the loop once: with none (chi = 0) the loop holds no rolling code.
void evaluate_contact_lanes(ContactLanes& lanes, std::size_t n, const PairMaterial& m, double dt) {
    const bool liggghts = m.tangential.liggghts;
    switch (m.rolling_law) {
        case RollingLaw::jiang:
            (liggghts ? lanes_jiang_liggghts : lanes_jiang)(lanes, n, m, dt);
            return;
        case RollingLaw::epsd3:
            (liggghts ? lanes_epsd3_liggghts : lanes_epsd3)(lanes, n, m, dt);
            return;
        case RollingLaw::none:
            (liggghts ? lanes_plain_liggghts : lanes_plain)(lanes, n, m, dt);
            return;
    }
}

}  // namespace conepen::dem
