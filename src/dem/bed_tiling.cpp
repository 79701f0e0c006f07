#include "dem/bed_tiling.hpp"

namespace conepen::dem {

Particles tiled_particles(const Particles& t, const Box& tile_box, int kx, int ky) {
    Particles p;
    const std::size_t n = t.size() * static_cast<std::size_t>(kx) * static_cast<std::size_t>(ky);
    auto reserve = [n](auto&... v) { (v.reserve(n), ...); };
    reserve(p.id, p.radius, p.inv_mass, p.inv_inertia, p.position, p.velocity, p.omega, p.force,
            p.torque, p.floor_history, p.cone_history);
    for (int a = 0; a < kx; ++a) {
        for (int b = 0; b < ky; ++b) {
            const Vec3 shift{a * tile_box.lx, b * tile_box.ly, 0};
            for (std::size_t i = 0; i < t.size(); ++i) {
                p.id.push_back(static_cast<std::int32_t>(p.id.size()));
                p.radius.push_back(t.radius[i]);
                p.inv_mass.push_back(t.inv_mass[i]);
                p.inv_inertia.push_back(t.inv_inertia[i]);
                p.position.push_back(t.position[i] + shift);
                p.velocity.push_back(t.velocity[i]);
                p.omega.push_back(t.omega[i]);
                p.force.push_back(t.force[i]);
                p.torque.push_back(t.torque[i]);
                p.floor_history.push_back(t.floor_history[i]);
                p.cone_history.push_back(t.cone_history[i]);
            }
        }
    }
    p.refresh_wall_touching();
    return p;
}

}  // namespace conepen::dem
