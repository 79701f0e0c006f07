// The two levels of a prepared bed that the paper's models need: its bulk packing fraction psi
// (Eq. 1) and its free-surface height z_s at the cone's axis, from which z_p is counted
// (Iikawa & Katsuragi, Fig. 1 (b)). One definition for conepen's own beds (dem/scene_setup.cpp,
// measure_bed) and for imported ones (io/liggghts_import.cpp), so that z_p means the same in
// both. With A the box's area, V the grains' volume and d the mean grain diameter:
//
//   z_flat = V / (psi A)                  a flat bed at packing psi that holds all the grains
//   psi    = V[2 d, b] / (A (b - 2 d)),   b = max(3 d, z_flat - 2 d)
//   r_c    = min(half the smaller side, max(R, 10 d))
//   z_s    = 2 d + V(z > 2 d, within r_c of the axis) / (psi pi r_c^2)
//
// psi takes two passes: z_flat from the target packing first, then from the measured psi. The
// slab leaves out about 2 d at the floor, where the grains order against the wall and pack
// more loosely, and at the surface; z_s counts the volume above the slab's bottom, so that the
// floor's loose layer does not lower it. V[a, b] cuts each sphere exactly at the planes
// (core/sphere_slab.hpp); a grain is in the cylinder by its centre, with the minimum image
// across the periodic sides.
//
// Grains is any view with size(), radius(i), x(i), y(i), z(i) [m].
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "core/constants.hpp"
#include "core/sphere_slab.hpp"

namespace conepen {

// The box and the axis at which the surface is measured [m].
struct BedColumn {
    double lx = 0, ly = 0;
    double axis_x = 0, axis_y = 0;
    bool periodic_x = true, periodic_y = true;  // minimum image across these sides
};

struct BedLevels {
    double psi_bulk = 0;   // [-]
    double surface_z = 0;  // z_s above the floor [m]
};

// Packing fraction between the heights a < b: the grain volume inside the slab over the slab's
// volume, A (b - a).
template <class Grains>
double slab_packing_fraction(const Grains& g, double area, double a, double b) {
    double v = 0;
    for (std::size_t i = 0; i < g.size(); ++i) v += sphere_slab_volume(g.z(i), g.radius(i), a, b);
    return v / (area * (b - a));
}

// z_from + V(z > z_from, within rc of the axis) / (psi pi rc^2).
template <class Grains>
double column_surface_height(const Grains& g, const BedColumn& c, double rc, double psi,
                             double z_from) {
    const auto min_image = [](double d, double l, bool periodic) {
        return !periodic ? d : d > 0.5 * l ? d - l : d < -0.5 * l ? d + l : d;
    };
    const double top = std::numeric_limits<double>::infinity();
    double v = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
        const double dx = min_image(g.x(i) - c.axis_x, c.lx, c.periodic_x);
        const double dy = min_image(g.y(i) - c.axis_y, c.ly, c.periodic_y);
        if (dx * dx + dy * dy < rc * rc) v += sphere_slab_volume(g.z(i), g.radius(i), z_from, top);
    }
    return z_from + v / (psi * kPi * rc * rc);
}

// psi and z_s as defined at the top, for grains of mean diameter d, a target packing
// target_psi (the scene's) and a cone of base radius R.
template <class Grains>
BedLevels measure_bed_levels(const Grains& g, const BedColumn& c, double d, double target_psi,
                             double cone_radius) {
    const double area = c.lx * c.ly;
    double volume = 0;
    for (std::size_t i = 0; i < g.size(); ++i) {
        const double r = g.radius(i);
        volume += 4.0 / 3.0 * kPi * r * r * r;
    }
    const double z_global = volume / (target_psi * area);
    double psi = slab_packing_fraction(g, area, 2 * d, std::max(3 * d, z_global - 2 * d));
    const double z_flat = volume / (psi * area);
    psi = slab_packing_fraction(g, area, 2 * d, std::max(3 * d, z_flat - 2 * d));
    const double rc = std::min(0.5 * std::min(c.lx, c.ly), std::max(cone_radius, 10 * d));
    return {psi, column_surface_height(g, c, rc, psi, 2 * d)};
}

}  // namespace conepen
