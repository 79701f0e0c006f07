// A bed given as a file (scene key bed.grains, io/bed_file.hpp): checked against the scene and
// placed in the engine instead of a prepared bed, so that the push starts from exactly those
// grains.
//
// Checks (each an InputError naming the file, the line for a dump, the grain id, the value and
// the allowed range), with tol = the file's print resolution (0 for a run file's doubles):
//   box     the file's x and y extents equal bed.width and bed.depth within
//           max(1e-6 of the side, the resolution of the bounds); a dump's x and y boundaries
//           periodic ("pp") where written
//   inside  x - x_lo, y - y_lo in [-tol, side + tol] (then wrapped into [0, side)); the grain
//           above the floor, z >= r (1 - max_overlap) - tol; its top z + r below the file's
//           box top (a dump's fixed upper z bound) + tol
//   overlap delta = r_i + r_j - |x_i - x_j| (minimum image) over min(r_i, r_j) at most
//           numerics.max_overlap, delta first reduced by 2 (sqrt(3) tol + radius resolution)
//
// Placing: grain k (the k-th smallest id of the file) gets engine id k; radius, position
// (shifted by -x_lo, -y_lo), velocity and angular velocity from the file (zero where it has
// none); masses from the material's density. The box is the scene's; its escape height z_max
// twice the highest grain top or twice bed.height, whichever is higher. The bed is measured by
// dem::measure_bed (core/bed_levels.hpp) at the scene's cone axis, as a prepared bed is.
#pragma once

#include "core/scene.hpp"
#include "dem/scene_setup.hpp"
#include "dem/system.hpp"
#include "io/bed_file.hpp"

namespace conepen::study {

void check_bed_file(const BedFile& b, const Scene& sc);
// The box check alone, and the grains' positions in conepen's box (shifted by -x_lo, -y_lo,
// wrapped into [0, side) however far out), N x 3 [m]: for the frames of an import, since
// LAMMPS and LIGGGHTS wrap a grain that crossed a periodic side only at the next neighbour-list
// build, and dump it outside the cell until then.
std::vector<double> positions_in_box(const BedFile& b, const Scene& sc);

// check_bed_file, then the grains into `s` (from dem::system_for_scene, no grains yet), the
// neighbour list built and the forces evaluated; the bed's report, its source included.
dem::BedReport place_bed_file(dem::System& s, const BedFile& b, const Scene& sc);

}  // namespace conepen::study
