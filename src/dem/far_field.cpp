#include "dem/far_field.hpp"

#include <cmath>

namespace conepen::dem {

FreezeZone freeze_zone(double k, double cone_radius, double final_depth) {
    return {k * cone_radius, final_depth + k * cone_radius};
}

std::int64_t freeze_far_field(System& s, double surface_z, const FreezeZone& zone) {
    Particles& p = s.particles;
    const Vec3 axis{s.cone.axis_x, s.cone.axis_y, 0.0};
    std::int64_t frozen = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        Vec3 d = s.box.delta(p.position[i], axis);
        const double r_h = std::hypot(d.x, d.y);
        const double depth = surface_z - p.position[i].z;
        const double r = p.radius[i];
        if (r_h - r <= zone.radius && depth - r <= zone.depth) continue;
        p.inv_mass[i] = 0;
        p.inv_inertia[i] = 0;
        p.velocity[i] = {};
        p.omega[i] = {};
        ++frozen;
    }
    return frozen;
}

}  // namespace conepen::dem
