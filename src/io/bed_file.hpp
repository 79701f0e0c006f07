// The grains of a bed given as a file (scene key bed.grains): a LIGGGHTS text dump of one
// timestep (io/liggghts_dump.hpp: id, radius or diameter, x y z required; vx vy vz and omegax
// omegay omegaz taken where present) or a conepen run file (the first frame in which the cone is
// not yet in the bed: a bed-only run's end state, or a frame with the tip at or above z_s),
// with the periodic cell the file gives and how precisely it wrote its numbers. Checking the
// grains against a scene and placing them in the engine is study/given_bed.hpp.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "core/grains_source.hpp"
#include "io/frame.hpp"

namespace conepen {

struct BedFile {
    Frame grains;           // in ascending id order; velocity, angular_velocity empty if absent
    std::vector<int> line;  // dumps: each grain's line in the file; run files: empty
    GrainsSource source;
    // The cell: lower x, y bounds and extents [m], and the top (infinite when the file gives
    // none: a run file, or a dump whose upper z bound follows the grains).
    double x_lo = 0, y_lo = 0, lx = 0, ly = 0;
    double z_top = std::numeric_limits<double>::infinity();
    std::string boundary_x, boundary_y;  // a dump's "pp", "ff", ... (empty: not written)
    // Half a unit in the last digit written (0 for a run file's doubles) [m].
    double box_resolution_x = 0, box_resolution_y = 0;
    double position_resolution = 0, radius_resolution = 0;
    bool is_dump() const { return source.format == "liggghts-dump"; }
};

// One timestep of a dump read from `path`, as a bed file (grains sorted by id).
struct DumpSnapshot;
BedFile bed_file_of(DumpSnapshot snapshot, const std::string& path);

// Reads `path`: a conepen run file when it is one, else a LIGGGHTS dump. InputError naming the
// file (and the line) on a malformed file, a dump of several timesteps, a run file without a
// frame of the bed before the cone entered it.
BedFile read_bed_file(const std::string& path);

}  // namespace conepen
