#include "dem/far_field.hpp"

#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace conepen::dem {

namespace {
// Checks during which a frozen grain next to a released one takes its current load as its
// baseline: the released grain settles onto its fresh contacts meanwhile.
constexpr std::uint8_t kRebaseChecks = 20;

// Cells along one axis for the re-base search: `n` cells of `size` >= reach tiling [0, L) and
// wrapping on a periodic axis (one cell when fewer than three fit: every grain is then a
// candidate along it), unbounded cells of side `reach` on an open one (n = 0).
struct AxisCells {
    long n;
    double size;
};

AxisCells axis_cells(double length, bool periodic, double reach) {
    if (!periodic) return {0, reach};
    const auto n = static_cast<long>(std::floor(length / reach));
    return n < 3 ? AxisCells{1, length} : AxisCells{n, length / static_cast<double>(n)};
}

long cell_of(const AxisCells& a, double x) {
    auto c = static_cast<long>(std::floor(x / a.size));
    if (a.n > 0) c = ((c % a.n) + a.n) % a.n;
    return c;
}

// The cells next to c along one axis (c itself included), as many as are distinct.
int neighbours(const AxisCells& a, long c, long out[3]) {
    if (a.n == 1) return out[0] = 0, 1;
    if (a.n == 0) return out[0] = c - 1, out[1] = c, out[2] = c + 1, 3;
    return out[0] = (c + a.n - 1) % a.n, out[1] = c, out[2] = (c + 1) % a.n, 3;
}

std::uint64_t cell_key(long x, long y, long z) {
    constexpr long off = 1L << 20;  // 21 bits an axis, negative cells of open axes included
    return (static_cast<std::uint64_t>(x + off) << 42) |
           (static_cast<std::uint64_t>(y + off) << 21) | static_cast<std::uint64_t>(z + off);
}

// Marks for re-basing every frozen grain within `reach` of a released one: the released grains
// are binned in cells no smaller than the reach, and each frozen grain looks in the 27 cells
// around its own, so the cost grows with the grains, not with frozen x released.
void rebase_neighbours(System& s, const std::vector<std::size_t>& released, double reach) {
    const Particles& p = s.particles;
    const AxisCells ax = axis_cells(s.box.lx, s.box.periodic_x, reach);
    const AxisCells ay = axis_cells(s.box.ly, s.box.periodic_y, reach);
    const AxisCells az{0, reach};
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
    for (std::size_t k : released) {
        const Vec3& x = p.position[k];
        cells[cell_key(cell_of(ax, x.x), cell_of(ay, x.y), cell_of(az, x.z))].push_back(k);
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!p.frozen(i)) continue;
        const Vec3& x = p.position[i];
        long cx[3], cy[3], cz[3];
        const int nx = neighbours(ax, cell_of(ax, x.x), cx);
        const int ny = neighbours(ay, cell_of(ay, x.y), cy);
        const int nz = neighbours(az, cell_of(az, x.z), cz);
        bool near = false;
        for (int a = 0; a < nx && !near; ++a)
            for (int b = 0; b < ny && !near; ++b)
                for (int c = 0; c < nz && !near; ++c) {
                    const auto it = cells.find(cell_key(cx[a], cy[b], cz[c]));
                    if (it == cells.end()) continue;
                    for (std::size_t k : it->second)
                        if (norm2(s.box.delta(x, p.position[k])) < reach * reach) {
                            near = true;
                            break;
                        }
                }
        if (near) s.frozen_rebase[static_cast<std::size_t>(p.id[i])] = kRebaseChecks;
    }
}

}  // namespace

FreezeZone freeze_zone(double k, double cone_radius, double final_depth) {
    return {k * cone_radius, final_depth + k * cone_radius};
}

std::int64_t freeze_far_field(System& s, double surface_z, const FreezeZone& zone) {
    Particles& p = s.particles;
    const Vec3 axis{s.cone.axis_x, s.cone.axis_y, 0.0};
    std::int64_t frozen = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        Vec3 d = s.box.delta(p.position[i], axis);
        const double r_h = std::hypot(d.x, d.y);
        const double depth = surface_z - p.position[i].z;
        const double r = p.radius[i];
        if (r_h - r <= zone.radius && depth - r <= zone.depth) continue;
        p.inv_mass[i] = 0;
        p.inv_inertia[i] = 0;
        p.velocity[i] = {};
        p.omega[i] = {};
        ++frozen;
    }
    return frozen;
}

void record_frozen_loads(System& s) {
    const Particles& p = s.particles;
    s.frozen_load.assign(p.size(), Vec3{});
    s.frozen_rebase.assign(p.size(), 0);
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.frozen(i)) s.frozen_load[static_cast<std::size_t>(p.id[i])] = p.force[i];
}

std::int64_t release_disturbed(System& s, double release, double density) {
    Particles& p = s.particles;
    if (s.frozen_load.size() != p.size()) return 0;
    const double g = norm(s.gravity);
    std::vector<std::size_t> released;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!p.frozen(i)) continue;
        const auto id = static_cast<std::size_t>(p.id[i]);
        if (s.frozen_rebase[id] > 0) {  // a neighbour was released and is settling in
            s.frozen_load[id] = p.force[i];
            --s.frozen_rebase[id];
            continue;
        }
        const double r = p.radius[i];
        const double m = Particles::sphere_mass(r, density);
        if (norm(p.force[i] - s.frozen_load[id]) <= release * m * g) continue;
        p.inv_mass[i] = 1.0 / m;
        p.inv_inertia[i] = Particles::sphere_inv_inertia(m, r);
        released.push_back(i);
    }
    if (released.empty()) return 0;
    // Frozen grains within reach of a released one get a new active neighbour: re-base them.
    rebase_neighbours(s, released, s.neighbors.cutoff);
    s.neighbors.reference_position.clear();  // rebuild at the next step: list the new pairs
    return static_cast<std::int64_t>(released.size());
}

}  // namespace conepen::dem
