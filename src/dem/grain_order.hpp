// The order in which the grains are stored, for memory locality: every few list builds the
// grains are re-sorted so that grains near each other in space are near each other in memory,
// and a grain's partners lie in the cache lines of its own neighbourhood.
//
// The floor of the box is cut into columns of cells (at least `cell` wide). The columns are
// grouped in strips kStripColumns wide in x; a strip is walked along y (the odd strips back,
// so that consecutive strips meet end to end), kStripColumns columns at a time, and in a
// column the grains go bottom to top. A bed is wide and shallow: stored layer by layer, a
// grain's neighbours in the next layer lay a whole layer of the bed away (tens of thousands of
// grains at 10^6), and stored row by row, a row away (about 3000). In strips, nine partners in
// ten are within about 150 grains at any bed size (measured on the bench beds, 10^4 to 10^6)
// and only the pairs across a strip's side, and the periodic seams, lie farther. The thread
// blocks, contiguous in this order, are slabs of whole strips. Only the order changes, never
// which pairs interact.
#pragma once

#include <cstdint>
#include <vector>

#include "dem/box.hpp"
#include "dem/particles.hpp"

namespace conepen::dem {

inline constexpr int kStripColumns = 8;

// The storage rank of each column (ix, iy) of an nx x ny grid, at [ix * ny + iy]: a bijection
// onto [0, nx ny).
std::vector<std::int32_t> column_ranks(int nx, int ny);

// Orders the grains by column rank, then by height (the column's cells bottom to top); returns
// the permutation (new index k holds old index order[k]) after applying it to p. The order
// depends only on the positions and `cell`, and ties keep the old order, so it is
// reproducible.
std::vector<std::int32_t> sort_for_locality(Particles& p, const Box& box, double cell);

}  // namespace conepen::dem
