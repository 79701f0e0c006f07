// The grain-grain contacts of one screened chunk laid out one array per quantity
// (structure of arrays), so that the contact law runs over them in SIMD lanes: the force
// pass gathers each touching pair's geometry, velocities and history into the lanes,
// evaluate_contact_lanes applies contact_kernel.hpp's law to all of them at once, and the
// force pass scatters forces, torques and histories back in pair order.
//
// The law is the same inline function the walls use, branch-free, so a lane gives the bits a
// scalar call gives; with floating-point contraction off (CMakeLists.txt) the results do not
// depend on which instruction set the kernel was compiled for, only the speed does.
#pragma once

#include <cstddef>
#include <vector>

#include "dem/contact/pair_material.hpp"

namespace conepen::dem {

class ContactLanes {
  public:
    // Inputs: x_i - x_j and its square, radii, inverse masses (R* and sqrt(m*) follow from
    // them, contact_patch.hpp), the rolling inertia I_r (filled for an epsd3 row only),
    // velocities, angular velocities, and the history; outputs: force and torques, and the
    // overlap as a share of the smaller radius, delta / min(r_i, r_j) (the run's guard).
    // The history fields are updated in place.
    // The fields in rows by kind of quantity (clang-format would put one on each line).
    // clang-format off
    enum Field {
        dx, dy, dz, d2, r_i, r_j, inv_m_i, inv_m_j, rolling_inertia,
        v_ix, v_iy, v_iz, v_jx, v_jy, v_jz,
        w_ix, w_iy, w_iz, w_jx, w_jy, w_jz,
        shear_x, shear_y, shear_z, roll_x, roll_y, roll_z, twist,
        f_x, f_y, f_z, t_ix, t_iy, t_iz, t_jx, t_jy, t_jz, overlap_ratio,
        kFields
    };
    // clang-format on

    // Room for n contacts; keeps the storage when it is large enough.
    void reserve(std::size_t n) {
        if (n <= capacity_) return;
        capacity_ = (n + 7) / 8 * 8;
        data_.assign(capacity_ * kFields, 0.0);
    }
    double* operator[](Field f) { return data_.data() + static_cast<std::size_t>(f) * capacity_; }
    std::size_t heap_bytes() const { return data_.capacity() * sizeof(double); }

  private:
    std::vector<double> data_;
    std::size_t capacity_ = 0;
};

// Applies the grain-grain law of `m` to contacts [0, n) of `lanes`, with the row's rolling
// law (none for chi = 0). Compiled for several instruction sets and chosen when the program
// starts (AVX-512, AVX2, or the portable build).
void evaluate_contact_lanes(ContactLanes& lanes, std::size_t n, const PairMaterial& m, double dt);

}  // namespace conepen::dem
