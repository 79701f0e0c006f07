// Geometry drawn over the vertical sections through the cone axis (Fig. 5 of Iikawa &
// Katsuragi): the cone outline and the stagnant zone (SZ) predicted by the paper's virtual-mass
// picture (its Fig. 1(b)).
//
// Cone of radius R and tip angle Θ (half-angle from the axis), tip at height z_tip. With the
// free surface at z_s the penetrated radius is R_p = min(R, (z_s - z_tip) tan Θ). The predicted
// SZ is a cone of half-angle β = π/4 - φ/2 (Kang et al. 2018) on the same base circle (radius
// R_p, at z_b = z_tip + R_p / tan Θ): its apex lies R_p / tan β below z_b, i.e. below the tip
// only when Θ > β; for Θ <= β no SZ is predicted (f(Θ) = 1 in Eq. (7)).
// All lengths [m], angles [rad]; x is measured from the cone axis.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace conepen::render {

using PlanePoint = std::array<double, 2>;  // (x - x_axis, z) [m]

struct ConeOutline {
    double axis_x = 0.0;      // [m]
    double axis_y = 0.0;      // [m]
    double tip_z = 0.0;       // height of the tip above the floor [m]
    double radius = 0.0;      // R [m]
    double half_angle = 0.0;  // Θ [rad], in (0, π/2)
};

struct SectionOverlays {
    ConeOutline cone;
    double surface_z = std::nan("");      // z_s, initial free surface [m]; NaN: not drawn
    double beta = std::nan("");           // β [rad]; NaN: no predicted SZ drawn
    std::vector<PlanePoint> measured_sz;  // measured SZ boundary polyline; may be empty
    double measured_sz_eps = std::nan("");  // the epsilon it was measured at [-]; NaN: unknown
};

// Closed polygon tip -> right rim -> left rim (three points) of the cone in the section.
std::array<PlanePoint, 3> cone_triangle(const ConeOutline& cone);

// R_p [m]: the cone radius at the free surface, R when buried or when z_s is NaN.
double penetrated_radius(const ConeOutline& cone, double surface_z);

// The predicted SZ boundary as the polyline right rim -> apex -> left rim; empty when β is NaN
// or Θ <= β (no SZ predicted).
std::vector<PlanePoint> predicted_sz(const ConeOutline& cone, double surface_z, double beta);

// Splits a polyline into dashes of `dash` length separated by `gap` (same unit as the points).
std::vector<std::array<PlanePoint, 2>> dashes(const std::vector<PlanePoint>& line, double dash,
                                              double gap);

// Checks a cone outline (radius > 0, 0 < Θ < π/2, finite tip); throws InputError naming `key`.
void validate(const ConeOutline& cone, const std::string& key);

}  // namespace conepen::render
