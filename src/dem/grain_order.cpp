#include "dem/grain_order.hpp"

#include <algorithm>
#include <numeric>

namespace conepen::dem {

std::vector<std::int32_t> column_ranks(int nx, int ny) {
    const int width = std::min(nx, kStripColumns);
    std::vector<std::int32_t> rank(static_cast<std::size_t>(nx) * ny);
    for (int ix = 0; ix < nx; ++ix) {
        const int strip = ix / width, across = ix % width;
        // The last strip may be narrower than the others.
        const int strip_width = std::min(width, nx - strip * width);
        for (int iy = 0; iy < ny; ++iy) {
            const int along = strip % 2 ? ny - 1 - iy : iy;
            rank[static_cast<std::size_t>(ix) * ny + iy] =
                (strip * width) * ny + along * strip_width + across;
        }
    }
    return rank;
}

std::vector<std::int32_t> sort_for_locality(Particles& p, const Box& box, double cell) {
    const std::size_t n = p.size();
    const int nx = std::max(1, static_cast<int>(box.lx / cell));
    const int ny = std::max(1, static_cast<int>(box.ly / cell));
    double zmin = 0, zmax = 0;
    if (n) zmin = zmax = p.position[0].z;
    for (const Vec3& x : p.position) zmin = std::min(zmin, x.z), zmax = std::max(zmax, x.z);
    const int nz = std::max(1, static_cast<int>((zmax - zmin) / cell) + 1);
    const std::vector<std::int32_t> rank = column_ranks(nx, ny);
    // Counting sort by (column rank, height cell), stable in the old order.
    const double sx = box.lx / nx, sy = box.ly / ny;
    std::vector<std::int64_t> key(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& x = p.position[i];
        const int ix = std::clamp(static_cast<int>(x.x / sx), 0, nx - 1);
        const int iy = std::clamp(static_cast<int>(x.y / sy), 0, ny - 1);
        const int iz = std::clamp(static_cast<int>((x.z - zmin) / cell), 0, nz - 1);
        key[i] = static_cast<std::int64_t>(rank[static_cast<std::size_t>(ix) * ny + iy]) * nz + iz;
    }
    std::vector<std::int64_t> start(rank.size() * static_cast<std::size_t>(nz) + 1, 0);
    for (std::int64_t k : key) ++start[static_cast<std::size_t>(k) + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<std::int32_t> order(n);
    for (std::size_t i = 0; i < n; ++i)
        order[static_cast<std::size_t>(start[static_cast<std::size_t>(key[i])]++)] =
            static_cast<std::int32_t>(i);
    p.permute(order);
    return order;
}

}  // namespace conepen::dem
