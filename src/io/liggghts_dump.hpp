// Reader of LAMMPS/LIGGGHTS text custom dumps (`dump ID all custom N file id type radius x y z
// vx vy vz omegax omegay omegaz`) into conepen::Frame, one per timestep in the file.
//
// Format, per timestep: `ITEM: TIMESTEP` + step; optional `ITEM: TIME` + time [s] and
// `ITEM: UNITS` + name; `ITEM: NUMBER OF ATOMS` + N; `ITEM: BOX BOUNDS [xy xz yz] b b b` + three
// lines `lo hi [tilt]`; `ITEM: ATOMS col...` + N lines. Column order comes from the ATOMS line;
// trailing spaces, CR line ends and blank lines are tolerated. Required columns: id, radius (or
// diameter), x y z (or xu yu zu, or scaled xs ys zs), and, unless DumpReadOptions::require_motion
// is false, vx vy vz, omegax omegay omegaz (each set of three is then optional: an absent set
// leaves its Frame vector empty and its has_* flag false); `type` is optional. Every malformed
// input (bad number, NaN/Inf, wrong token or atom count, duplicate id, missing column, truncated
// file) throws InputError naming the file and the line.
#pragma once

#include <array>
#include <istream>
#include <string>
#include <vector>

#include "io/frame.hpp"

namespace conepen {

struct DumpBox {
    std::array<double, 3> lo{}, hi{};     // bounds as written (bounding box if triclinic) [m]
    double xy = 0.0, xz = 0.0, yz = 0.0;  // tilt factors [m]
    bool triclinic = false;
    std::array<std::string, 3> boundary;  // "pp", "ff", "fm", ... (empty if not written)
};

struct DumpSnapshot {
    Frame frame;  // step, time (ITEM: TIME, else step * dt, else NaN), grains
    DumpBox box;
    std::vector<int> type;  // atom types (1 where the dump has no type column)
    std::vector<int> line;  // the line of each atom in the file
    bool has_velocity = true, has_angular_velocity = true;
    // The largest rounding error of the numbers as written (io/liggghts_text.hpp,
    // print_resolution, with the most significant digits of the file's tokens of that kind):
    // of the atoms' x, y, z / of their radii (positions and radii share one count of digits,
    // as %g writes both) / of the box bounds of each axis (with at least %g's six digits) [m].
    double position_resolution = 0, radius_resolution = 0;
    std::array<double, 3> box_resolution{};
};

struct DumpReadOptions {
    double dt = std::nan("");    // [s]; time = step * dt when the dump has no ITEM: TIME
    bool require_motion = true;  // vx vy vz and omegax omegay omegaz are required
};

std::vector<DumpSnapshot> read_liggghts_dump(const std::string& path,
                                             const DumpReadOptions& options = {});
// Same, from a stream; `name` stands for the file in messages.
std::vector<DumpSnapshot> parse_liggghts_dump(std::istream& in, const std::string& name,
                                              const DumpReadOptions& options = {});

}  // namespace conepen
