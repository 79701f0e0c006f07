// The storage order of the grains (dem/grain_order.hpp): a bijection of the columns, whose
// neighbours in space stay neighbours in memory whatever the size of the bed, and a sort that
// moves every grain's state with it.
#include "dem/grain_order.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <set>

namespace conepen::dem {
namespace {

TEST(GrainOrder, ColumnRanksAreABijection) {
    for (const auto& [nx, ny] : {std::pair{1, 1}, {3, 5}, {8, 8}, {13, 7}, {40, 41}}) {
        const std::vector<std::int32_t> r = column_ranks(nx, ny);
        const std::set<std::int32_t> seen(r.begin(), r.end());
        ASSERT_EQ(seen.size(), static_cast<std::size_t>(nx * ny)) << nx << " x " << ny;
        EXPECT_EQ(*seen.begin(), 0);
        EXPECT_EQ(*seen.rbegin(), nx * ny - 1);
    }
}

// Share of the pairs of edge-neighbouring columns whose ranks differ by at most one strip's
// width. In strips of w columns, all pairs along y and the pairs along x inside a strip,
// (1 + (w - 1) / w) / 2 of them, are that close, at any grid size: the memory distance of a
// grain's partners does not grow with the bed.
double near_share(int nx, int ny) {
    const std::vector<std::int32_t> r = column_ranks(nx, ny);
    auto at = [&](int ix, int iy) { return r[static_cast<std::size_t>(ix) * ny + iy]; };
    std::int64_t pairs = 0, near = 0;
    for (int ix = 0; ix < nx; ++ix)
        for (int iy = 0; iy < ny; ++iy) {
            if (ix + 1 < nx)
                ++pairs, near += std::abs(at(ix, iy) - at(ix + 1, iy)) <= kStripColumns;
            if (iy + 1 < ny)
                ++pairs, near += std::abs(at(ix, iy) - at(ix, iy + 1)) <= kStripColumns;
        }
    return static_cast<double>(near) / pairs;
}

TEST(GrainOrder, NeighbouringColumnsStayNearInMemoryAtAnyBedSize) {
    const double want = 0.5 * (1.0 + (kStripColumns - 1.0) / kStripColumns);  // 0.9375 for 8
    for (const int side : {64, 256, 1024}) EXPECT_GT(near_share(side, side), want - 0.01) << side;
}

TEST(GrainOrder, SortMovesEachGrainsStateWithItAndGoesUpEachColumn) {
    Particles p;
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const Box box{0.1, 0.1, true, true, true, 1.0};
    for (int i = 0; i < 2000; ++i) {
        const std::size_t k = p.add(1e-3, 2500, {0.1 * u(rng), 0.1 * u(rng), 0.05 * u(rng)},
                                    {u(rng), u(rng), u(rng)});
        p.omega[k] = {1.0 * i, 0, 0};
    }
    const Particles before = p;
    const std::vector<std::int32_t> order = sort_for_locality(p, box, 0.01);
    ASSERT_EQ(order.size(), before.size());
    std::set<std::int32_t> ids;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const auto o = static_cast<std::size_t>(order[k]);
        ids.insert(p.id[k]);
        EXPECT_EQ(p.id[k], before.id[o]);
        EXPECT_EQ(p.position[k].x, before.position[o].x);
        EXPECT_EQ(p.velocity[k].y, before.velocity[o].y);
        EXPECT_EQ(p.omega[k].x, before.omega[o].x);
    }
    EXPECT_EQ(ids.size(), before.size());
    // Within a column (same cell in x and y), heights never fall by more than a cell.
    for (std::size_t k = 1; k < p.size(); ++k) {
        const bool same_column = static_cast<int>(p.position[k].x / 0.01) ==
                                     static_cast<int>(p.position[k - 1].x / 0.01) &&
                                 static_cast<int>(p.position[k].y / 0.01) ==
                                     static_cast<int>(p.position[k - 1].y / 0.01);
        if (same_column) {
            EXPECT_GT(p.position[k].z, p.position[k - 1].z - 0.01);
        }
    }
}

}  // namespace
}  // namespace conepen::dem
