#include "dem/cell_grid.hpp"

#include <algorithm>
#include <numeric>

namespace conepen::dem {

CellGrid make_grid(const Particles& p, const Box& box, double cell) {
    CellGrid g;
    double zmin = 0, zmax = cell;
    if (p.size()) {
        zmin = zmax = p.position[0].z;
        for (const auto& x : p.position) zmin = std::min(zmin, x.z), zmax = std::max(zmax, x.z);
    }
    g.z0 = zmin - 1e-9;
    g.nx = std::max(1, static_cast<int>(box.lx / cell));
    g.ny = std::max(1, static_cast<int>(box.ly / cell));
    g.nz = std::max(1, static_cast<int>((zmax - g.z0) / cell) + 1);
    g.sx = box.lx / g.nx;
    g.sy = box.ly / g.ny;
    g.sz = cell;
    const std::size_t n = p.size();
    g.cell_of.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& x = p.position[i];
        const int ix = std::clamp(static_cast<int>(x.x / g.sx), 0, g.nx - 1);
        const int iy = std::clamp(static_cast<int>(x.y / g.sy), 0, g.ny - 1);
        const int iz = std::clamp(static_cast<int>((x.z - g.z0) / g.sz), 0, g.nz - 1);
        g.cell_of[i] = g.index(ix, iy, iz);
    }
    const std::size_t cells = static_cast<std::size_t>(g.nx) * g.ny * g.nz;
    g.cell_start.assign(cells + 1, 0);
    for (auto c : g.cell_of) ++g.cell_start[c + 1];
    std::partial_sum(g.cell_start.begin(), g.cell_start.end(), g.cell_start.begin());
    g.members.resize(n);
    std::vector<std::int32_t> fill(g.cell_start.begin(), g.cell_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) g.members[fill[g.cell_of[i]]++] = static_cast<int>(i);
    return g;
}

int stencil(const CellGrid& g, const Box& box, int c, int out[27]) {
    const int ix = c % g.nx, iy = (c / g.nx) % g.ny, iz = c / (g.nx * g.ny);
    int k = 0;
    for (int dz = -1; dz <= 1; ++dz) {
        const int jz = iz + dz;
        if (jz < 0 || jz >= g.nz) continue;
        for (int dy = -1; dy <= 1; ++dy) {
            int jy = iy + dy;
            if (jy < 0 || jy >= g.ny) {
                if (!box.periodic_y) continue;
                jy = (jy + g.ny) % g.ny;
            }
            for (int dx = -1; dx <= 1; ++dx) {
                int jx = ix + dx;
                if (jx < 0 || jx >= g.nx) {
                    if (!box.periodic_x) continue;
                    jx = (jx + g.nx) % g.nx;
                }
                const int cell = g.index(jx, jy, jz);
                if (std::find(out, out + k, cell) == out + k) out[k++] = cell;
            }
        }
    }
    return k;
}

}  // namespace conepen::dem
