// Large beds from a settled tile: a bed of W x D is poured and settled in one tile of
// W / kx x D / ky, which is then copied kx x ky times side by side (bed.preparation.tiles).
// The tile is periodic, so its copies join without a seam and every grain has the contacts of a
// settled bed from the start; the relaxation that follows (dem/scene_setup.hpp, relax_bed)
// settles the whole bed under the material's own friction. The copies are identical, so the
// bed repeats with the tile's period until the push disturbs it: the tile should be wider than
// the zone the cone moves. What tiling changes against a bed poured whole (packing, surface
// height, the force on a test push) is measured: data/reference/tiling/.
#pragma once

#include "dem/box.hpp"
#include "dem/particles.hpp"

namespace conepen::dem {

// kx x ky copies of the grains of `tile` (a periodic box of tile_box.lx x tile_box.ly), shifted
// by whole tile widths; ids dense in copy order (copy (a, b) holds ids from (a ky + b) n), the
// state of each copy that of the tile (velocities and wall springs included).
Particles tiled_particles(const Particles& tile, const Box& tile_box, int kx, int ky);

}  // namespace conepen::dem
