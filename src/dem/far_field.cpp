#include "dem/far_field.hpp"

#include <cmath>
#include <vector>

#include "dem/cell_grid.hpp"

namespace conepen::dem {

namespace {
// Checks during which a frozen grain next to a released one takes its current load as its
// baseline: the released grain settles onto its fresh contacts meanwhile.
constexpr std::uint8_t kRebaseChecks = 20;

// Marks for re-basing every frozen grain within `reach` of a released one. The grains are
// binned in cells no smaller than the reach, and each frozen grain looks at the released
// grains in the 27 cells around its own, so the cost grows with the grains, not with
// frozen x released.
void rebase_neighbours(System& s, const std::vector<std::size_t>& released, double reach) {
    const Particles& p = s.particles;
    std::vector<char> is_released(p.size(), 0);
    for (std::size_t k : released) is_released[k] = 1;
    const CellGrid g = make_grid(p, s.box, reach);
    int cells[27];
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (!p.frozen(i)) continue;
        const int nc = stencil(g, s.box, g.cell_of[i], cells);
        bool near = false;
        for (int c = 0; c < nc && !near; ++c)
            for (int m = g.cell_start[cells[c]]; m < g.cell_start[cells[c] + 1] && !near; ++m) {
                const auto k = static_cast<std::size_t>(g.members[m]);
                near = is_released[k] &&
                       norm2(s.box.delta(p.position[i], p.position[k])) < reach * reach;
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
        p.freeze(i);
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
