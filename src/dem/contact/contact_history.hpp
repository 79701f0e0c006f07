// What a contact remembers between steps (LIGGGHTS `tangential_history`, Jiang et al. 2015):
// the accumulated tangential spring displacement, the accumulated relative rolling rotation
// and the accumulated relative twisting rotation, all as seen by the owning grain i.
// A history that is all zero means "not in contact"; it is reset when the grains separate.
#pragma once

#include <bit>
#include <cstdint>

#include "dem/vec3.hpp"

namespace conepen::dem {

struct ContactHistory {
    Vec3 shear;          // delta_t, tangential spring displacement [m]
    Vec3 roll;           // delta_theta_r, relative rolling rotation [rad]
    double twist = 0.0;  // delta_theta_s, relative twisting rotation about n [rad]

    // Any bit set in the seven numbers: one OR chain instead of seven compare-and-branch
    // (a history of -0.0 counts as active; resetting it changes no value).
    bool active() const {
        const double v[7] = {shear.x, shear.y, shear.z, roll.x, roll.y, roll.z, twist};
        std::uint64_t bits = 0;
        for (double x : v) bits |= std::bit_cast<std::uint64_t>(x);
        return bits != 0;
    }
    void reset() { *this = ContactHistory{}; }
};

}  // namespace conepen::dem
