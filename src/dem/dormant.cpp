#include "dem/dormant.hpp"

#include "dem/forces.hpp"
#include "dem/sleep.hpp"

namespace conepen::dem {

void mark_dormant(System& s, std::int64_t steps) {
    DormantGrains& d = s.dormant;
    d.flag.clear();
    Particles& p = s.particles;
    const NeighborList& nl = s.neighbors;
    const std::size_t n = p.size();
    if (!d.enabled || !s.sleep.enabled || steps < kMinDormantSteps || n == 0 ||
        p.sleep_state.size() != n || p.wall_touching.size() != n || nl.offset.size() != n + 1)
        return;
    const std::uint8_t* const state = p.sleep_state.data();
    std::vector<std::uint8_t>& flag = d.flag;
    flag.assign(n, 0);
    // Asleep, touching no wall, and beyond the cone's reach: the cone moves |v| dt a step, and
    // a grain farther than r + reach from it cannot touch it through the horizon. The 1e-12 m
    // keeps a grain whose distance would come out exactly r at the horizon out of the marks.
    const double reach = s.cone.active ? norm(s.cone.velocity) * s.dt * steps + 1e-12 : 0.0;
    const ConeShapeCache shape(s.cone);
    for (std::size_t i = 0; i < n; ++i) {
        if (state[i] != kAsleep || p.wall_touching[i] != 0) continue;
        const Vec3& x = p.position[i];
        const double r = p.radius[i];
        if (s.box.floor && x.z < r) continue;
        if (s.cone.active && cone_contact(s.cone, shape, s.box, x, r + reach).touching) continue;
        flag[i] = 1;
    }
    // A listed partner that is not asleep keeps both grains of the pair out: the owner would
    // be screened against it, the partner would receive the pair's force.
    for (std::size_t o = 0; o < n; ++o) {
        const bool owner_asleep = state[o] == kAsleep;
        for (int k = nl.offset[o]; k < nl.offset[o + 1]; ++k) {
            const auto q = static_cast<std::size_t>(nl.partner[k]);
            if (state[q] != kAsleep) flag[o] = 0;
            if (!owner_asleep) flag[q] = 0;
        }
    }
    // Its initial load is then the whole of its net force, every step: a grain that this load
    // would wake (it fell asleep under other thresholds, say) is left to the wake check.
    std::int64_t marked = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (!flag[i]) continue;
        Vec3 f, t;
        initial_load(s, i, f, t);
        if (pushed_awake(s, i, f, t)) {
            flag[i] = 0;
            continue;
        }
        p.force[i] = f;  // what the skipped passes would leave
        p.torque[i] = t;
        ++marked;
    }
    d.horizon_step = s.step + steps;
    d.marked = marked;
    ++d.markings;
    if (marked == 0) flag.clear();
}

void drop_dormant(System& s) { s.dormant.flag.clear(); }

void rouse_dormant(System& s, int t, int nt) {
    std::vector<std::uint8_t>& flag = s.dormant.flag;
    if (flag.empty()) return;
    const BlockRange b = drift_range(s, t, nt);
    for (int u = 0; u < nt; ++u) {
        for (const std::int32_t i : s.scratch[static_cast<std::size_t>(u)].roused) {
            const auto k = static_cast<std::size_t>(i);
            if (k >= b.first && k < b.last) flag[k] = 0;
        }
    }
}

}  // namespace conepen::dem
