// The stagnant zone as the rigid region ahead of the cone, found on the axisymmetric velocity
// field (r, z') of a window, beside the grain threshold of sz_grains.hpp.
//
// The threshold |v - v_cone| < eps |v_cone| picks a contour inside the shear band that bounds
// the zone (a small eps its inner edge), and it finds nothing where the zone slides along the
// face instead of riding with the cone. Two definitions that need no eps:
//
//   half_jump:   the zone moves with the velocity v_zone of the grains on the face (the median
//                of the cells within face_band of the face, over the middle half of the wetted
//                height); the bed far from the cone is at rest, so the velocity jumps by
//                |v_zone| across the band. The boundary is where |v - v_zone| = |v_zone| / 2,
//                found on each row z' by walking out from the face (from the axis below the
//                tip) and interpolating linearly between the last cell inside and the first
//                outside. Rows are taken from the top of the wetted face down to the first row
//                below the tip with no zone (the apex). The centre of a shear band at half the
//                velocity jump across it is how Fenistein & van Hecke (2003), Nature 425, 256,
//                locate theirs.
//   shear_ridge: the zone is bounded by the ridge of the shear-strain rate gamma_dot
//                (shear_rate.hpp), traced from the rim (or the waterline of a cone not yet
//                buried) downward: on each row the largest gamma_dot within ridge_window of the
//                last row's ridge (on the top row: of the face), climbing on to the row's local
//                top when the window's edge still rises, refined by a parabola through it and
//                its neighbours; the trace stops at the axis or where the ridge falls below
//                ridge_floor times the median of the ridge so far.
//
// Both fields are coarse-grained first (coarse_graining.hpp, width coarse_graining). beta is
// fitted to the boundary points as for the grain SZ (beta_fit.hpp: flank selection, weighted
// orthogonal fit, block bootstrap). A zone needs a flank that leaves the face: `zone` is true
// when the fit succeeded, its interval lies inside (0, Theta) and, over the flank's height H,
// the fitted line opens away from the face by H (tan Theta - tan beta) >= min_opening. A layer
// sheared along the face gives beta = Theta (a boundary parallel to the face), a band that
// never leaves the face no flank points at all, and a trace that runs outward below the rim
// (beta <= 0: the boundary widens downward, which bounds no wedge) is no zone either.
#pragma once

#include <vector>

#include "analysis/beta_fit.hpp"
#include "analysis/cone_frame.hpp"
#include "analysis/grid.hpp"

namespace conepen::analysis {

enum class RigidZoneMethod { half_jump, shear_ridge };
const char* to_string(RigidZoneMethod m);

enum class RigidZoneStatus {
    ok,           // boundary points found and beta fitted (see BetaFit::status)
    no_field,     // the section has no filled cell
    no_face,      // no filled cell along the wetted face: the zone's velocity is unknown
    no_jump,      // the face moves slower than min_jump |v_cone|: nothing to bound
    no_boundary,  // no row gave a boundary point
    on_face,      // every boundary point lies within the face clearance: no flank to fit
};
const char* to_string(RigidZoneStatus s);

struct RigidZoneOptions {
    double coarse_graining = 0.0;  // Gaussian width applied to v_r and v_z first, 0: none [m]
    double face_band = 0.0;        // cells within this of the face give v_zone [m]
    double ridge_window = 0.0;     // search of the ridge about the last row's [m]
    double ridge_floor = 0.25;     // the ridge ends below this fraction of its median [1]
    double min_jump = 0.2;         // |v_zone| below this fraction of |v_cone|: no_jump [1]
    double min_opening = 0.0;      // a zone's flank leaves the face by at least this [m]
    BetaFitOptions fit;
};

struct RigidZone {
    RigidZoneMethod method = RigidZoneMethod::half_jump;
    RigidZoneStatus status = RigidZoneStatus::no_field;
    std::vector<double> boundary_r, boundary_z;  // one point per row, top down [m]
    BetaFit beta;                                // valid when status == ok
    bool zone = false;                           // a fitted flank that leaves the face
};

struct RigidZones {
    double top_z = 0.0;              // top of the wetted face, z' [m]
    double zone_v_r = 0.0;           // v_zone, the face layer's velocity [m/s]
    double zone_v_z = 0.0;           // [m/s]
    double slip = 0.0;               // |v_zone - v_cone| / |v_cone|: 0 when riding [1]
    std::vector<double> v_r, v_z;    // the coarse-grained field [m/s]
    std::vector<double> shear_rate;  // gamma_dot on the same grid [1/s]
    RigidZone half_jump, shear_ridge;
};

// field_v_r, field_v_z: the axisymmetric section's window average on `grid` (r = u > 0),
// NaN where empty; surface_z: the free surface in the cone frame, z_p (NaN: unknown, the
// whole face counts as wetted).
RigidZones find_rigid_zones(const std::vector<double>& field_v_r,
                            const std::vector<double>& field_v_z, const GridSpec& grid,
                            const PlacedCone& cone, double surface_z,
                            const RigidZoneOptions& options);

}  // namespace conepen::analysis
