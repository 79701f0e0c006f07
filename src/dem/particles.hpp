// The grains, stored as a structure of arrays: one contiguous array per quantity, so that each
// loop streams only what it reads. Indices change when the grains are re-sorted by cell for
// locality; `id` never changes and is dense in [0, N), which is how contact histories are kept
// across re-sorts and neighbour-list rebuilds.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/constants.hpp"
#include "dem/contact/contact_history.hpp"
#include "dem/vec3.hpp"

namespace conepen::dem {

struct Particles {
    std::vector<std::int32_t> id;
    std::vector<double> radius;                 // [m]
    std::vector<double> inv_mass;               // [1/kg]
    std::vector<double> inv_inertia;            // 1 / (2/5 m r^2) [1/(kg m^2)]
    std::vector<Vec3> position;                 // [m], x and y wrapped into the periodic box
    std::vector<Vec3> velocity;                 // [m/s]
    std::vector<Vec3> omega;                    // [rad/s]
    std::vector<Vec3> force;                    // [N]
    std::vector<Vec3> torque;                   // [N m]
    std::vector<ContactHistory> floor_history;  // one possible floor contact per grain
    std::vector<ContactHistory> cone_history;   // one possible cone contact (the cone is convex)
    // Bit kFloorTouching (kConeTouching) set where floor_history (cone_history) may be non-zero,
    // clear where it is zero, as NeighborList::maybe_active for the pairs: the force pass reads a
    // grain's 112 bytes of wall histories only while it touches a wall, not for every grain at
    // every step. Whoever writes the histories directly calls refresh_wall_touching().
    std::vector<std::uint8_t> wall_touching;
    static constexpr std::uint8_t kFloorTouching = 1, kConeTouching = 2;
    // Sleeping grains (dem/sleep.hpp), empty while sleeping is off: the SleepState, the quiet
    // checks in a row, where that streak began [m], and the load of the sleeping partners kept
    // for a sleeping grain [N], [N m].
    std::vector<std::uint8_t> sleep_state, quiet_checks;
    std::vector<Vec3> sleep_anchor;
    std::vector<Vec3> kept_force, kept_torque;

    std::size_t size() const { return id.size(); }
    // Mass of a sphere of radius r and density rho, and its 1 / (2/5 m r^2): what add() stores,
    // and what far-field freezing restores on release (bit for bit the same expressions).
    static double sphere_mass(double r, double rho) { return rho * 4.0 / 3.0 * kPi * r * r * r; }
    static double sphere_inv_inertia(double m, double r) { return 1.0 / (0.4 * m * r * r); }
    // Appends a grain of density rho at rest; returns its index.
    std::size_t add(double r, double rho, const Vec3& x, const Vec3& v = {});
    double mass(std::size_t i) const { return 1.0 / inv_mass[i]; }  // inf when frozen
    // Held still (far-field freezing, dem/far_field.hpp; a sandpile's base): inv_mass =
    // inv_inertia = 0, so the kicks leave it at rest and its pairs are damped as against a wall.
    bool frozen(std::size_t i) const { return inv_mass[i] == 0.0; }
    void freeze(std::size_t i) {
        inv_mass[i] = inv_inertia[i] = 0.0;
        velocity[i] = omega[i] = {};
    }
    void refresh_wall_touching();
    bool sleeping_on() const { return !sleep_state.empty(); }
    // Applies a permutation: new index k takes the grain at old index order[k].
    void permute(const std::vector<std::int32_t>& order);
};

}  // namespace conepen::dem
