#include "dem/particles.hpp"

#include <cmath>

namespace conepen::dem {

std::size_t Particles::add(double r, double rho, const Vec3& x, const Vec3& v) {
    const double m = sphere_mass(r, rho);
    id.push_back(static_cast<std::int32_t>(id.size()));
    radius.push_back(r);
    inv_mass.push_back(1.0 / m);
    inv_inertia.push_back(sphere_inv_inertia(m, r));
    position.push_back(x);
    velocity.push_back(v);
    omega.push_back({});
    force.push_back({});
    torque.push_back({});
    floor_history.push_back({});
    cone_history.push_back({});
    wall_touching.push_back(0);
    if (!sleep_state.empty()) {
        sleep_state.push_back(0);
        quiet_checks.push_back(0);
        sleep_anchor.push_back(x);
        kept_force.push_back({});
        kept_torque.push_back({});
    }
    return id.size() - 1;
}

void Particles::refresh_wall_touching() {
    wall_touching.resize(size());
    for (std::size_t i = 0; i < size(); ++i)
        wall_touching[i] =
            static_cast<std::uint8_t>((floor_history[i].active() ? kFloorTouching : 0) |
                                      (cone_history[i].active() ? kConeTouching : 0));
}

namespace {
template <class T>
void apply(std::vector<T>& v, const std::vector<std::int32_t>& order) {
    std::vector<T> out(v.size());
    for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
    v.swap(out);
}
}  // namespace

void Particles::permute(const std::vector<std::int32_t>& order) {
    apply(id, order);
    apply(radius, order);
    apply(inv_mass, order);
    apply(inv_inertia, order);
    apply(position, order);
    apply(velocity, order);
    apply(omega, order);
    apply(force, order);
    apply(torque, order);
    apply(floor_history, order);
    apply(cone_history, order);
    if (wall_touching.size() == order.size())
        apply(wall_touching, order);
    else
        refresh_wall_touching();
    if (sleep_state.size() == order.size()) {
        apply(sleep_state, order);
        apply(quiet_checks, order);
        apply(sleep_anchor, order);
        apply(kept_force, order);
        apply(kept_torque, order);
    }
}

}  // namespace conepen::dem
