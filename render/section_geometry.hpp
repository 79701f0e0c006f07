// Geometry drawn over the vertical sections through the cone axis (Fig. 5 of Iikawa &
// Katsuragi): the cone outline and the stagnant zone (SZ) predicted by the paper's virtual-mass
// picture (its Fig. 1(b)).
//
// The cone is a core PlacedCone (core/cone_geometry.hpp), tip at height z_tip. The predicted
// SZ is computed once, by the analysis (core predicted_sz, written to the run file's
// /analysis/sz_pred): a cone of half-angle β on the cone's penetrated base circle (radius R_p
// at z' = base_z) with its apex at z' = apex_z, z' = z - z_tip. Here it is only drawn.
// All lengths [m], angles [rad]; x is measured from the cone axis.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/cone_geometry.hpp"

namespace conepen::render {

using PlanePoint = std::array<double, 2>;  // (x - x_axis, z) [m]

// A zone found on the velocity field (the analysis' rigid_zone: half jump, shear ridge), one
// polyline left top -> apex -> right top in the section plane [m], with its legend text.
struct FieldZoneOverlay {
    std::string label;
    std::vector<PlanePoint> line;
};

struct SectionOverlays {
    PlacedCone cone;
    double surface_z = std::nan("");  // z_s, initial free surface [m]; NaN: not drawn
    double beta = std::nan("");       // β of the predicted SZ [rad]; NaN: no prediction shown
    // Right rim -> apex -> left rim (predicted_sz_outline); empty with a finite β: Θ <= β, no
    // SZ predicted (the legend says so).
    std::vector<PlanePoint> predicted_sz;
    std::vector<PlanePoint> measured_sz;        // measured SZ boundary polyline; may be empty
    double measured_sz_eps = std::nan("");      // the epsilon it was measured at [-]; NaN: unknown
    std::vector<FieldZoneOverlay> field_zones;  // at most two: half jump, shear ridge
};

// The rows of the legend that PlanarFigure::add_overlays writes for `o`: the cone, the free
// surface, the measured SZ, up to two field zones and the predicted SZ, where each is drawn.
int legend_rows(const SectionOverlays& o);

// Closed polygon tip -> right rim -> left rim (three points) of the cone in the section.
std::array<PlanePoint, 3> cone_triangle(const PlacedCone& cone);

// The predicted SZ as the polyline right rim -> apex -> left rim in the section, from its base
// radius R_p, the base and apex heights z' above the tip and the tip height [m]; empty when not
// expected.
std::vector<PlanePoint> predicted_sz_outline(bool expected, double base_radius, double base_z,
                                             double apex_z, double tip_z);

// Splits a polyline into dashes of `dash` length separated by `gap` (same unit as the points).
std::vector<std::array<PlanePoint, 2>> dashes(const std::vector<PlanePoint>& line, double dash,
                                              double gap);

// Checks a placed cone (core validate of its shape, finite axis and tip); throws InputError
// naming `key` ("section.cone" gives "section.cone.half_angle").
void validate(const PlacedCone& cone, const std::string& key);

}  // namespace conepen::render
