// Far-field freezing: the grains outside the cone's zone of influence are held still for the
// whole push. A frozen grain has inv_mass = inv_inertia = 0 and is at rest, so the integrator
// leaves it where it is; it feels no gravity and no floor, and it is a fixed wall for its
// active neighbours (their contact uses the active grain's mass, as against the floor). Pairs
// of two frozen grains are not listed, so their cost is gone; their contact histories are
// dropped, which does not matter while neither moves.
//
// The zone kept active, with k = Scene::numerics.freeze_beyond (x R, 0: no freezing):
//   horizontal distance from the cone axis  r_h - r_i <= k R, and
//   depth below the free surface            z_s - z - r_i <= z_final + k R,
// z_final being the push's final tip depth. It is fixed at the start of the push ("until
// disturbed" is the run's guard: a frozen grain touched by the cone stops the run). The
// error this costs is measured by the speed-against-error ladder (data/reference/ladder/).
#pragma once

#include <cstdint>

#include "dem/system.hpp"

namespace conepen::dem {

struct FreezeZone {
    double radius = 0;  // active within this horizontal distance from the axis [m]
    double depth = 0;   // active down to this depth below the free surface [m]
};

// The zone for a cone of base radius R [m] pushed to final_depth [m], k = freeze_beyond.
FreezeZone freeze_zone(double k, double cone_radius, double final_depth);

// Freezes every grain wholly outside the zone (surface_z: the free surface [m]); returns how
// many. Call before the neighbour list is rebuilt (dem::initialize), so that the pairs of two
// frozen grains leave the list.
std::int64_t freeze_far_field(System& s, double surface_z, const FreezeZone& zone);

}  // namespace conepen::dem
