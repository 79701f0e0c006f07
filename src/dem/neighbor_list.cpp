#include "dem/neighbor_list.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace conepen::dem {

namespace {

// A uniform grid over the box; z spans the grains' current extent.
struct CellGrid {
    int nx = 1, ny = 1, nz = 1;
    double sx = 1, sy = 1, sz = 1, z0 = 0;
    std::vector<std::int32_t> cell_of;     // per particle
    std::vector<std::int32_t> cell_start;  // CSR over cells
    std::vector<std::int32_t> members;     // particle indices, grouped by cell

    int index(int ix, int iy, int iz) const { return (iz * ny + iy) * nx + ix; }
};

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

// The distinct cells of the 3 x 3 x 3 stencil around a cell (periodic wrap in x, y).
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

}  // namespace

std::vector<std::int32_t> sort_by_cell(Particles& p, const Box& box, double cell_size) {
    const CellGrid g = make_grid(p, box, cell_size);
    std::vector<std::int32_t> order(g.members.begin(), g.members.end());
    p.permute(order);
    return order;
}

void build_neighbor_list(NeighborList& nl, const Particles& p, const Box& box, int threads) {
    const std::size_t n = p.size();
    const double skin = nl.skin;
    const CellGrid g = make_grid(p, box, nl.cutoff);

    const std::size_t max_id = n;
    const int nthreads = std::max(1, threads);
    std::vector<std::vector<std::int32_t>> part(nthreads);
    std::vector<std::int32_t> count(n, 0);
#pragma omp parallel num_threads(nthreads)
    {
        const int t = omp_get_thread_num();
        const std::size_t lo = n * t / nthreads, hi = n * (t + 1) / nthreads;
        auto& out = part[t];
        int cells[27];
        for (std::size_t i = lo; i < hi; ++i) {
            const int k = stencil(g, box, g.cell_of[i], cells);
            const std::int32_t idi = p.id[i];
            const bool frozen_i = p.frozen(i);
            const std::size_t before = out.size();
            for (int c = 0; c < k; ++c) {
                for (int m = g.cell_start[cells[c]]; m < g.cell_start[cells[c] + 1]; ++m) {
                    const int j = g.members[m];
                    if (p.id[j] <= idi) continue;
                    if (frozen_i && p.frozen(j)) continue;  // two grains held still
                    // Per pair: r_i + r_j + skin (the grid cell uses the largest pair).
                    const double reach = p.radius[i] + p.radius[j] + skin;
                    const Vec3 d = box.delta(p.position[i], p.position[j]);
                    if (norm2(d) < reach * reach) out.push_back(j);
                }
            }
            // Sort partners of i by index for a reproducible, cache-friendly order.
            std::sort(out.begin() + before, out.end());
            count[i] = static_cast<std::int32_t>(out.size() - before);
        }
    }
    std::vector<std::int32_t> offset(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) offset[i + 1] = offset[i] + count[i];
    std::vector<std::int32_t> partner(offset[n]);
    {
        std::size_t k = 0;
        for (auto& v : part) {
            std::copy(v.begin(), v.end(), partner.begin() + k);
            k += v.size();
        }
    }

    // Carry histories over: old entries are grouped by owner id.
    std::vector<ContactHistory> history(partner.size());
    std::vector<std::int32_t> partner_id(partner.size());
    for (std::size_t k = 0; k < partner.size(); ++k) partner_id[k] = p.id[partner[k]];
    if (!nl.history.empty()) {
        // Old owner ranges keyed by the owner's id (ids are dense in [0, N)).
        std::vector<std::int32_t> start(max_id + 1, 0), cnt(max_id, 0);
        const std::size_t m = nl.offset.size() - 1;
        CONEPEN_CHECK(m == nl.owner_id.size(), "neighbour list owner ids out of date");
        for (std::size_t o = 0; o < m; ++o) {
            start[nl.owner_id[o]] = nl.offset[o];
            cnt[nl.owner_id[o]] = nl.offset[o + 1] - nl.offset[o];
        }
#pragma omp parallel for schedule(static) num_threads(nthreads)
        for (std::size_t i = 0; i < n; ++i) {
            const std::int32_t idi = p.id[i];
            const int s = start[idi], e = s + cnt[idi];
            for (int k = offset[i]; k < offset[i + 1]; ++k) {
                for (int o = s; o < e; ++o) {
                    if (nl.partner_id[o] == partner_id[k]) {
                        history[k] = nl.history[o];
                        break;
                    }
                }
            }
        }
    }
    nl.r_eff.resize(partner.size());
    nl.sqrt_m_eff.resize(partner.size());
    nl.inv_r_min.resize(partner.size());
    for (std::size_t i = 0; i < n; ++i) {
        for (int k = offset[i]; k < offset[i + 1]; ++k) {
            const int j = partner[k];
            const double ri = p.radius[i], rj = p.radius[j];
            nl.r_eff[k] = ri * rj / (ri + rj);
            nl.sqrt_m_eff[k] = std::sqrt(1.0 / (p.inv_mass[i] + p.inv_mass[j]));
            nl.inv_r_min[k] = 1.0 / std::min(ri, rj);
        }
    }
    nl.offset = std::move(offset);
    nl.partner = std::move(partner);
    nl.partner_id = std::move(partner_id);
    nl.history = std::move(history);
    nl.refresh_maybe_active();
    nl.owner_id.assign(p.id.begin(), p.id.end());
    nl.reference_position = p.position;
    ++nl.builds;
}

bool needs_rebuild(const NeighborList& nl, const Particles& p, const Box& box) {
    if (nl.reference_position.size() != p.size()) return true;
    const double lim2 = 0.25 * nl.skin * nl.skin;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (norm2(box.delta(p.position[i], nl.reference_position[i])) > lim2) return true;
    return false;
}

}  // namespace conepen::dem
