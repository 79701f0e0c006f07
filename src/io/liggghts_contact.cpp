#include "io/liggghts_contact.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"

namespace conepen {

double restitution_beta(double e) {
    CONEPEN_CHECK(e > 0.0 && e <= 1.0, "restitution must lie in (0, 1]");
    return dem::damping_beta(e);
}

LiggghtsMaterial map_liggghts_material(const MaterialSpec& m, double mu_gg, double chi) {
    LiggghtsMaterial out;
    out.youngs_modulus = m.youngs_modulus;
    out.poisson_ratio = m.poisson_ratio;
    out.restitution = m.restitution;
    out.grain_grain = {
        mu_gg, kJiangRollingCap * chi,
        dem::epsd3_damping_for_jiang(m.restitution, chi, kInertiaFactorEqualSpheres)};
    out.grain_object = {m.friction_object_grain, kJiangRollingCap * chi,
                        dem::epsd3_damping_for_jiang(m.restitution, chi, kInertiaFactorWall)};
    return out;
}

}  // namespace conepen
