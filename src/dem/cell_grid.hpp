// A uniform grid of cells over the box (linked cells), for the searches of grains within a
// distance: the neighbour-list build (dem/neighbor_list.cpp) and the far-field release's
// re-base (dem/far_field.cpp). Cells are at least `cell` wide; x and y tile the box, z spans
// the grains' current extent.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/box.hpp"
#include "dem/particles.hpp"

namespace conepen::dem {

struct CellGrid {
    int nx = 1, ny = 1, nz = 1;
    double sx = 1, sy = 1, sz = 1, z0 = 0;
    std::vector<std::int32_t> cell_of;     // per particle
    std::vector<std::int32_t> cell_start;  // CSR over cells
    std::vector<std::int32_t> members;     // particle indices, grouped by cell

    int index(int ix, int iy, int iz) const { return (iz * ny + iy) * nx + ix; }
};

CellGrid make_grid(const Particles& p, const Box& box, double cell);

// The distinct cells of the 3 x 3 x 3 stencil around cell c (periodic wrap in x, y); returns
// how many it wrote to `out`.
int stencil(const CellGrid& g, const Box& box, int c, int out[27]);

}  // namespace conepen::dem
