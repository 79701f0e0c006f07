// Reader of a cone-force file: the one the exported LIGGGHTS deck writes with `fix print`,
//   # step time tip_z tip_depth fx fy fz        (header; any column order)
//   100 0.001 0.0612 -0.001 0 0 0               (one line every force_every steps)
// and those of LIGGGHTS runs conepen did not write (`fix print`, `fix ave/time`):
//   # Time-averaged data for fix fcone
//   # TimeStep f_cone[1] f_cone[2] f_cone[3]
//   1000 0.0012 -0.0003 0.41
// Lines starting with `#` are headers or comments, never data; the column names are the last
// `#` line before the first data line that has as many words (after the `#`) as that data line
// has values (in a file without data: its last `#` line). Names it recognises: step (TimeStep,
// timestep, v_step), time (v_time), fx fy fz (v_fx v_fy v_fz), tip_z, tip_depth, ke, contacts;
// any other, and files without a header, through a ForceColumns map (`--force-columns
// step=1,fx=f_cone[1],...`: a 1-based column number or a header name per quantity).
// fx fy fz [N] must be the grains' force on the cone (+z resists the push; LIGGGHTS `fix
// mesh/surface/stress` f_ID[1..3]), time [s], tip_z [m] the tip height, tip_depth [m] z_p,
// ke [J] the grains' kinetic energy, contacts the grain-pair contact count. Required: fx fy fz
// and step or time; absent optional columns leave their vectors empty. Malformed lines, NaN/Inf
// values, a step that goes backwards, a header without a required column (and no map for it)
// throw InputError naming the file and line.
#pragma once

#include <cstdint>
#include <istream>
#include <map>
#include <string>
#include <vector>

namespace conepen {

struct ConeForceTrace {
    std::vector<std::int64_t> step;
    std::vector<double> time;                       // [s]
    std::vector<double> tip_z;                      // [m]
    std::vector<double> tip_depth;                  // [m]
    std::vector<double> force_x, force_y, force_z;  // [N]
    std::vector<double> kinetic_energy;             // [J]
    std::vector<std::int64_t> contacts;             // [1]
    std::size_t size() const { return force_z.size(); }
};

// Quantity ("step", "time", "fx", "fy", "fz", "tip_z", "tip_depth", "ke", "contacts") -> a
// 1-based column number or a header name, as written ("4", "f_cone[3]").
using ForceColumns = std::map<std::string, std::string>;

// "step=1,fz=4" -> {step: 1, fz: 4}; InputError (key `option`) on a malformed map or an
// unknown quantity.
ForceColumns parse_force_columns(const std::string& text, const std::string& option);

ConeForceTrace read_liggghts_force(const std::string& path, const ForceColumns& columns = {});
ConeForceTrace parse_liggghts_force(std::istream& in, const std::string& name,
                                    const ForceColumns& columns = {});

}  // namespace conepen
