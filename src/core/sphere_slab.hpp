// Volume of the part of a sphere between two horizontal planes, the exact count behind every
// packing fraction and free-surface height of a bed (dem/bed.hpp, io/liggghts_import.hpp):
//
//   V(z, r; a, b) = integral of pi (r^2 - (s - z)^2) ds over [max(a, z - r), min(b, z + r)],
//
// for a sphere of centre height z and radius r between the heights a < b (b may be +infinity).
#pragma once

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"

namespace conepen {

// [m^3]; 0 where the sphere lies wholly outside [a, b].
inline double sphere_slab_volume(double z, double r, double a, double b) {
    const double lo = std::max(a, z - r) - z, hi = std::min(b, z + r) - z;
    if (hi <= lo) return 0.0;
    const auto prim = [r](double u) { return kPi * (r * r * u - u * u * u / 3.0); };
    return prim(hi) - prim(lo);
}

}  // namespace conepen
