#include "dem/forces.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "dem/contact/contact_kernel.hpp"
#include "dem/contact_lanes.hpp"
#include "dem/dormant.hpp"
#include "dem/wall_contacts.hpp"

namespace conepen::dem {

namespace {

// Grains screened per chunk: their touching pairs (a few hundred) stay in the L1 cache
// between the screening pass and the contact pass.
constexpr std::size_t kScreenChunk = 64;
// How many listed pairs ahead the screening prefetches a partner's position: a few grains'
// pairs, about the time one fetch from memory takes.
constexpr int kScreenAhead = 32;

// First pass over the pairs of grains [lo, hi): which touch. Branch-free append (about a third
// of the listed pairs touch, so a branch on it would be mispredicted often); a pair that
// stopped touching has its history cleared, and the 56-byte history of the others is not read.
std::size_t screen_pairs(const System& s, NeighborList& nl, std::size_t lo, std::size_t hi,
                         TouchingPair* out) {
    const Particles& p = s.particles;
    const Vec3* const x = p.position.data();
    const double* const radius = p.radius.data();
    const Vec3* const v = p.velocity.data();
    const Vec3* const w = p.omega.data();
    const Vec3* const f = p.force.data();
    const Vec3* const t = p.torque.data();
    const double* const inv_mass = p.inv_mass.data();
    const std::int32_t* const partner = nl.partner.data();
    const auto entries = static_cast<int>(nl.partner.size());
    std::uint8_t* const maybe = nl.maybe_active.data();
    const std::int32_t* const slot = nl.slot.data();
    ContactHistory* const history = nl.history_by_slot.data();
    const std::uint8_t* const state = p.sleeping_on() ? p.sleep_state.data() : nullptr;
    const std::uint8_t* const dormant = dormant_flags(s);  // every pair of theirs is asleep
    std::size_t n = 0;
    for (std::size_t i = next_live(dormant, lo, hi); i < hi; i = next_live(dormant, i + 1, hi)) {
        const Vec3 xi = x[i];
        const double ri = radius[i];
        const bool i_asleep = state && state[i] == kAsleep;
        for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
            const auto j = static_cast<std::size_t>(partner[k]);
            // The position and radius of the partner kScreenAhead entries on, which this loop
            // reads then: a partner across a fold of the storage order (dem/grain_order.hpp)
            // lies far in memory, beyond the caches in a large bed.
            if (k + kScreenAhead < entries) {
                const auto ahead = static_cast<std::size_t>(partner[k + kScreenAhead]);
                __builtin_prefetch(x + ahead);
                __builtin_prefetch(radius + ahead);
            }
            if (i_asleep && state[j] == kAsleep) continue;  // both at rest: in their kept loads
            // The partner's other arrays, which the gather and the scatter read, are fetched
            // while the rest of the chunk is screened.
            __builtin_prefetch(v + j);
            __builtin_prefetch(w + j);
            __builtin_prefetch(f + j, 1);
            __builtin_prefetch(t + j, 1);
            __builtin_prefetch(inv_mass + j);
            const Vec3 d = s.box.delta(xi, x[j]);
            const double rsum = ri + radius[j];
            const double d2 = norm2(d);
            const bool touching = d2 < rsum * rsum;
            if (maybe[k] && !touching) history[slot[k]].reset();
            maybe[k] = touching;
            out[n] = {slot[k], static_cast<std::int32_t>(i), static_cast<std::int32_t>(j), d, d2};
            n += touching;
        }
    }
    return n;
}

// Copies what the law needs of the touching pairs tp[0, n) into the lanes.
void gather_lanes(const System& s, const TouchingPair* tp, std::size_t n, ContactLanes& L) {
    using F = ContactLanes;
    const Particles& p = s.particles;
    const NeighborList& nl = s.neighbors;
    for (std::size_t c = 0; c < n; ++c) {
        const auto i = static_cast<std::size_t>(tp[c].i);
        const auto j = static_cast<std::size_t>(tp[c].j);
        const Vec3 &d = tp[c].d, &vi = p.velocity[i], &vj = p.velocity[j], &wi = p.omega[i],
                   &wj = p.omega[j];
        const ContactHistory& h = nl.history_by_slot[static_cast<std::size_t>(tp[c].slot)];
        L[F::dx][c] = d.x, L[F::dy][c] = d.y, L[F::dz][c] = d.z, L[F::d2][c] = tp[c].d2;
        L[F::r_i][c] = p.radius[i], L[F::r_j][c] = p.radius[j];
        L[F::inv_m_i][c] = p.inv_mass[i], L[F::inv_m_j][c] = p.inv_mass[j];
        L[F::v_ix][c] = vi.x, L[F::v_iy][c] = vi.y, L[F::v_iz][c] = vi.z;
        L[F::v_jx][c] = vj.x, L[F::v_jy][c] = vj.y, L[F::v_jz][c] = vj.z;
        L[F::w_ix][c] = wi.x, L[F::w_iy][c] = wi.y, L[F::w_iz][c] = wi.z;
        L[F::w_jx][c] = wj.x, L[F::w_jy][c] = wj.y, L[F::w_jz][c] = wj.z;
        L[F::shear_x][c] = h.shear.x, L[F::shear_y][c] = h.shear.y, L[F::shear_z][c] = h.shear.z;
        L[F::roll_x][c] = h.roll.x, L[F::roll_y][c] = h.roll.y, L[F::roll_z][c] = h.roll.z;
        L[F::twist][c] = h.twist;
    }
    // epsd3's dashpot needs the pair's rolling inertia. A frozen grain (infinite mass, e.g. a
    // sandpile's base) takes the limit of the pair's, the wall's 1.4 m r^2 of the moving grain,
    // as its contact is damped as against a wall (the pair formula would give inf / inf).
    if (s.materials.grain.rolling_law != RollingLaw::epsd3) return;
    for (std::size_t c = 0; c < n; ++c) {
        const auto i = static_cast<std::size_t>(tp[c].i);
        const auto j = static_cast<std::size_t>(tp[c].j);
        const double a = p.frozen(i) ? 0.0 : p.radius[i] * p.radius[i] / p.inv_mass[i];
        const double b = p.frozen(j) ? 0.0 : p.radius[j] * p.radius[j] / p.inv_mass[j];
        L[F::rolling_inertia][c] = p.frozen(i)   ? epsd3_wall_inertia(b)
                                   : p.frozen(j) ? epsd3_wall_inertia(a)
                                                 : epsd3_pair_inertia(a, b);
    }
}

// The end of the screening chunk that starts at grain a: kScreenChunk grains on, or just past
// the kScreenChunk-th grain that is not dormant (dem/dormant.hpp), or hi.
std::size_t chunk_end(const std::uint8_t* dormant, std::size_t a, std::size_t hi) {
    if (!dormant) return std::min(hi, a + kScreenChunk);
    std::size_t b = a;
    for (std::size_t live = 0; live < kScreenChunk && b < hi; ++live)
        b = next_live(dormant, b, hi) + 1;
    return std::min(b, hi);
}

// The pairs listed under the grains [lo, hi), a screened chunk at a time: gathered into SIMD
// lanes, evaluated together, and scattered back in pair order (so the sums are those of a
// pair-by-pair loop, whatever the chunks). Partners inside the block are written directly,
// the others go to `cross`.
void pair_forces(System& s, std::size_t lo, std::size_t hi, ThreadScratch& me, double dt) {
    using F = ContactLanes;
    Particles& p = s.particles;
    NeighborList& nl = s.neighbors;
    Vec3* const force = p.force.data();
    Vec3* const torque = p.torque.data();
    std::vector<TouchingPair>& buffer = me.touching;
    ContactLanes& L = me.lanes;
    std::int64_t contacts = 0;
    OverlapRecord worst = me.tally.worst;
    const std::uint8_t* const dormant = dormant_flags(s);
    for (std::size_t a = next_live(dormant, lo, hi), b = 0; a < hi; a = next_live(dormant, b, hi)) {
        b = chunk_end(dormant, a, hi);
        const auto listed = static_cast<std::size_t>(nl.offset[b] - nl.offset[a]);
        if (buffer.size() < listed) buffer.resize(listed);
        const std::size_t touching = screen_pairs(s, nl, a, b, buffer.data());
        L.reserve(touching);
        gather_lanes(s, buffer.data(), touching, L);
        evaluate_contact_lanes(L, touching, s.materials.grain, dt);
        for (std::size_t c = 0; c < touching; ++c) {
            const TouchingPair& tp = buffer[c];
            const auto i = static_cast<std::size_t>(tp.i);
            const auto j = static_cast<std::size_t>(tp.j);
            const Vec3 f{L[F::f_x][c], L[F::f_y][c], L[F::f_z][c]};
            const Vec3 tj{L[F::t_jx][c], L[F::t_jy][c], L[F::t_jz][c]};
            ContactHistory& h = nl.history_by_slot[static_cast<std::size_t>(tp.slot)];
            h.shear = {L[F::shear_x][c], L[F::shear_y][c], L[F::shear_z][c]};
            h.roll = {L[F::roll_x][c], L[F::roll_y][c], L[F::roll_z][c]};
            h.twist = L[F::twist][c];
            force[i] += f;
            torque[i] += Vec3{L[F::t_ix][c], L[F::t_iy][c], L[F::t_iz][c]};
            if (j >= lo && j < hi) {
                force[j] -= f;
                torque[j] += tj;
            } else {
                me.cross.push_back({static_cast<std::int32_t>(j), -f, tj});
            }
            keep_worst(worst, L[F::overlap_ratio][c], p.id[i], p.id[j]);
        }
        contacts += static_cast<std::int64_t>(touching);
    }
    me.tally.contacts += contacts;
    me.tally.worst = worst;
}

// Floor and cone contacts of the grains [lo, hi) not dormant (off the floor, out of the cone's
// reach: dem/dormant.hpp).
void wall_forces(System& s, std::size_t lo, std::size_t hi, ForceTally& tally, double dt) {
    const ConeShapeCache shape(s.cone);
    const std::uint8_t* const dormant = dormant_flags(s);
    for (std::size_t i = next_live(dormant, lo, hi); i < hi; i = next_live(dormant, i + 1, hi))
        add_wall_contacts(s, shape, i, tally, dt);
}

}  // namespace

void ensure_scratch(System& s, int nt) {
    if (s.scratch.size() < static_cast<std::size_t>(nt)) s.scratch.resize(nt);
    // Grains assembled field by field (a tiled bed, a test) get their flags here.
    if (s.particles.wall_touching.size() != s.particles.size()) s.particles.refresh_wall_touching();
}

void force_pass_local(System& s, int t, int nt, bool advance_histories, bool walls_done) {
    const double dt = advance_histories ? s.dt : 0.0;
    Particles& p = s.particles;
    const BlockRange b = thread_block(s, t, nt);
    const std::size_t lo = b.first, hi = b.last;
    ThreadScratch& me = s.scratch[static_cast<std::size_t>(t)];
    me.cross.clear();
    if (!walls_done) {
        me.tally = ForceTally{};
        for (std::size_t i = lo; i < hi; ++i) initial_load(s, i, p.force[i], p.torque[i]);
        wall_forces(s, lo, hi, me.tally, dt);
    }
    pair_forces(s, lo, hi, me, dt);
}

void force_pass_apply_cross(System& s, int t, int nt) {
    if (nt == 1) return;
    Particles& p = s.particles;
    const BlockRange b = drift_range(s, t, nt);
    const auto lo = static_cast<std::int32_t>(b.first);
    const auto hi = static_cast<std::int32_t>(b.last);
    // Thread u's buffer holds no grain of u's own force block, so a grain receives exactly the
    // contributions of the other blocks, in thread order, whichever thread applies them.
    for (int u = 0; u < nt; ++u) {
        for (const CrossContribution& c : s.scratch[static_cast<std::size_t>(u)].cross) {
            if (c.index < lo || c.index >= hi) continue;
            p.force[c.index] += c.force;
            p.torque[c.index] += c.torque;
        }
    }
}

bool force_pass_failed(const System& s, int nt) {
    for (int t = 0; t < nt; ++t) {
        const ForceTally& f = s.scratch[static_cast<std::size_t>(t)].tally;
        if (f.inside_id >= 0 || f.frozen_hit_id >= 0 || f.worst.ratio > s.max_overlap_ratio)
            return true;
    }
    return false;
}

OverlapRecord publish_observables(System& s, int nt) noexcept {
    StepObservables obs;
    OverlapRecord w;
    for (int t = 0; t < nt; ++t) {
        const ForceTally& f = s.scratch[static_cast<std::size_t>(t)].tally;
        obs.cone_force += f.cone_force;
        obs.floor_force += f.floor_force;
        obs.contact_count += f.contacts;
        if (f.worst.ratio > w.ratio) w = f.worst;
    }
    obs.max_overlap_ratio = w.ratio;
    s.last = obs;
    return w;
}

// Where grain `id` is, for a failure message: its height above the floor and, while the cone
// is in the bed, its distance from the axis and its depth below the tip (millimetres).
std::string where_grain(const System& s, std::int32_t id) {
    const Particles& p = s.particles;
    const auto it = std::find(p.id.begin(), p.id.end(), id);
    if (it == p.id.end()) return {};
    const Vec3 x = p.position[static_cast<std::size_t>(it - p.id.begin())];
    std::string out = fmt::format(" ({:.3g} mm above the floor", 1e3 * x.z);
    if (s.cone.active) {
        const Vec3 d = s.box.delta(x, {s.cone.axis_x, s.cone.axis_y, x.z});
        out += fmt::format(", {:.3g} mm from the cone axis, {:.3g} mm below the tip",
                           1e3 * std::hypot(d.x, d.y), 1e3 * (s.cone.tip_z - x.z));
    }
    return out + ")";
}

void force_pass_publish(System& s, int nt) {
    for (int t = 0; t < nt; ++t) {
        const ForceTally& f = s.scratch[static_cast<std::size_t>(t)].tally;
        if (f.inside_id >= 0)
            throw RuntimeFailure(fmt::format(
                "unstable at step {} (t = {:.6g} s): grain {} has its centre inside the cone; "
                "reduce dt or the cone speed",
                s.step, s.time, f.inside_id));
        if (f.frozen_hit_id >= 0)
            throw RuntimeFailure(fmt::format(
                "step {} (t = {:.6g} s): the cone touches grain {}, which far-field freezing "
                "holds still; raise numerics.freeze_beyond (or set it to 0)",
                s.step, s.time, f.frozen_hit_id));
    }
    const OverlapRecord w = publish_observables(s, nt);
    if (w.ratio > s.max_overlap_ratio) {
        const std::string other = w.id_j == -1   ? "the floor"
                                  : w.id_j == -2 ? "the cone"
                                                 : fmt::format("grain {}", w.id_j);
        // While the cone moves, its speed is the usual cause: name it and what it does per step.
        const double speed = s.cone.active ? norm(s.cone.velocity) : 0.0;  // [m/s]
        const std::string advice =
            speed > 0.0 ? fmt::format(
                              "lower the cone speed (intruder.speed = {:.3g} m/s moves the cone "
                              "{:.3g} um a step), reduce dt or soften less",
                              speed, 1e6 * speed * s.dt)
                        : std::string("reduce dt or soften less");
        throw RuntimeFailure(fmt::format(
            "unstable at step {} (t = {:.6g} s): overlap of grain {}{} with {} is {:.3g} % of the "
            "smaller radius (limit {:.3g} %); {}",
            s.step, s.time, w.id_i, where_grain(s, w.id_i), other, 100 * w.ratio,
            100 * s.max_overlap_ratio, advice));
    }
}

void compute_forces(System& s, bool advance_histories) {
    const int nt = worker_threads(s);
    ensure_scratch(s, nt);
    ensure_blocks(s);
    if (nt == 1) {
        force_pass_local(s, 0, 1, advance_histories);
    } else {
#pragma omp parallel num_threads(nt)
        {
            const int t = omp_get_thread_num();
            force_pass_local(s, t, nt, advance_histories);
#pragma omp barrier
            force_pass_apply_cross(s, t, nt);
        }
    }
    force_pass_publish(s, nt);
}

}  // namespace conepen::dem
