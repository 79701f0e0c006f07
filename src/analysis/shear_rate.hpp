// The shear-strain rate of an axisymmetric velocity field (v_r, v_z) on the (r, z') grid.
//
//   D_rr = dv_r/dr,  D_zz = dv_z/dz',  D_tt = v_r / r,  D_rz = (dv_r/dz' + dv_z/dr) / 2,
//   gamma_dot = sqrt(2 D':D'),  D' = D - tr(D) / 3 I,
// the magnitude of the deviatoric strain rate in cylindrical coordinates (e.g. Bird, Stewart &
// Lightfoot, Transport Phenomena, 2nd ed., Table B.3): a rigid translation along z and a
// uniform dilation give 0, a simple shear v_z(r) gives |dv_z/dr|. Derivatives are central
// differences between a cell's two neighbours, one-sided where one of them is empty (NaN); a
// cell with no filled neighbour along r or z', or empty itself, is NaN. Cell centres sit at
// r >= h / 2 (section_field.hpp), so v_r / r is finite.
#pragma once

#include <vector>

#include "analysis/grid.hpp"

namespace conepen::analysis {

// v_r, v_z [m/s] with grid.cells() entries each (NaN: empty); returns gamma_dot [1/s].
std::vector<double> shear_strain_rate(const std::vector<double>& v_r,
                                      const std::vector<double>& v_z, const GridSpec& grid);

}  // namespace conepen::analysis
