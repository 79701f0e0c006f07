// Far-field freezing: the grains outside the cone's zone of influence are held still for the
// whole push. A frozen grain has inv_mass = inv_inertia = 0 and is at rest, so the integrator
// leaves it where it is; it feels no gravity and no floor, and it is a fixed wall for its
// active neighbours (their contact uses the active grain's mass, as against the floor). Pairs
// of two frozen grains are not listed, so their cost is gone; their contact histories are
// dropped, which does not matter while neither moves.
//
// "Until disturbed": with release = numerics.freeze_release > 0, a frozen grain is released
// (its mass restored, its pairs with frozen grains listed again with fresh histories) once the
// load its active neighbours put on it has changed by more than release x its weight since it
// was frozen. A release re-bases the load of the frozen grains around the released one for a
// while (their new active neighbour settling onto its fresh contacts is not a disturbance), so
// the zone grows with the loading front rather than in a cascade. Checked every 10 steps.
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

// After the forces of the frozen state are known (dem::initialize): their loads at freezing.
void record_frozen_loads(System& s);

// Releases the frozen grains whose load changed by more than `release` x their weight (grains
// of density [kg/m^3]); returns how many. A release forces a neighbour-list rebuild at the
// next step. Call between steps, with the forces of the last step in place.
std::int64_t release_disturbed(System& s, double release, double density);

}  // namespace conepen::dem
