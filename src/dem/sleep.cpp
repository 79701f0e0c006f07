#include "dem/sleep.hpp"

#include <cmath>

#include "dem/contact/contact_kernel.hpp"
#include "dem/dormant.hpp"
#include "dem/forces.hpp"

namespace conepen::dem {

namespace {

struct PairLoad {
    Vec3 force_owner;  // on the list entry's owner; the partner receives -force_owner [N]
    Vec3 torque_owner, torque_partner;  // [N m]
};

// The law at rest for list entry k (owner o, partner q): both grains still, the springs as
// they are and not advanced (dt = 0); zero where the pair does not touch.
PairLoad frozen_pair_load(const System& s, std::size_t k, std::size_t o, std::size_t q) {
    const Particles& p = s.particles;
    const Vec3 d = s.box.delta(p.position[o], p.position[q]);
    const double d2 = norm2(d), rsum = p.radius[o] + p.radius[q];
    if (!(d2 < rsum * rsum)) return {};
    const double dist = std::sqrt(d2);
    const double ro = p.radius[o], rq = p.radius[q];
    const ContactGeometry g{(1.0 / dist) * d,
                            rsum - dist,
                            ro,
                            rq,
                            reduced_radius(ro, rq),
                            sqrt_reduced_mass(p.inv_mass[o], p.inv_mass[q]),
                            epsd3_pair_inertia(ro * ro / p.inv_mass[o], rq * rq / p.inv_mass[q])};
    const ContactMotion rest{};
    ContactHistory h = s.neighbors.history_of(k);  // a copy: the springs are not touched
    const ContactResult r = evaluate_contact(g, rest, s.materials.grain, h, 0.0);
    return {r.force_i, r.torque_i, r.torque_j};
}

// Calls f(k, other, load on i as force, torque) for every listed pair of grain i.
template <class F>
void for_each_pair_of(const System& s, std::size_t i, F&& f) {
    const NeighborList& nl = s.neighbors;
    for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k) {
        const auto q = static_cast<std::size_t>(nl.partner[k]);
        f(static_cast<std::size_t>(k), q, /*i_owns=*/true);
    }
    for (int e = nl.partner_offset[i]; e < nl.partner_offset[i + 1]; ++e) {
        const auto k = static_cast<std::size_t>(nl.partner_entry[e]);
        std::size_t o = 0;  // the owner: the grain whose row holds entry k
        // Rows are sorted by offset: find the owner by bisection.
        std::size_t lo = 0, hi = nl.offset.size() - 1;
        while (hi - lo > 1) {
            const std::size_t mid = (lo + hi) / 2;
            (static_cast<std::size_t>(nl.offset[mid]) <= k ? lo : hi) = mid;
        }
        o = lo;
        f(k, o, /*i_owns=*/false);
    }
}

double weight(const System& s, std::size_t i) { return norm(s.gravity) / s.particles.inv_mass[i]; }

std::uint8_t load_state(const std::uint8_t& x) { return __atomic_load_n(&x, __ATOMIC_RELAXED); }
void store_state(std::uint8_t& x, std::uint8_t v) { __atomic_store_n(&x, v, __ATOMIC_RELAXED); }

}  // namespace

void ensure_sleep_arrays(System& s) {
    Particles& p = s.particles;
    if (!s.sleep.enabled) {  // e.g. a bed saved by a scene that slept, loaded by one that does not
        if (p.sleeping_on()) {
            flush_wake_corrections(s, false);
            p.sleep_state.clear();
            p.quiet_checks.clear();
            p.sleep_anchor.clear();
            p.kept_force.clear();
            p.kept_torque.clear();
        }
        return;
    }
    const std::size_t n = p.size();
    if (p.sleep_state.size() != n) {
        p.sleep_state.assign(n, kAwake);
        p.quiet_checks.assign(n, 0);
        p.sleep_anchor.assign(n, {});
        p.kept_force.assign(n, {});
        p.kept_torque.assign(n, {});
    }
    NeighborList& nl = s.neighbors;
    if (nl.offset.size() == n + 1 && nl.partner_offset.size() != n + 1) build_partner_index(nl, n);
}

std::int64_t fall_asleep(System& s, double interval) {
    if (!s.sleep.enabled) return 0;
    ensure_sleep_arrays(s);
    flush_wake_corrections(s, /*to_forces=*/false);
    Particles& p = s.particles;
    const double jitter2 = kJitterSpeeds * kJitterSpeeds * s.sleep.speed * s.sleep.speed;
    const double half = 0.5 * s.sleep.load;
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.frozen(i) || p.sleep_state[i] != kAwake) continue;
        const double r = p.radius[i], w = half * weight(s, i);
        const bool still = norm2(p.velocity[i]) < jitter2 && norm2(p.omega[i]) * r * r < jitter2 &&
                           norm2(p.force[i]) < w * w && norm2(p.torque[i]) < w * w * r * r;
        std::uint8_t& streak = p.quiet_checks[i];
        const double allowed = s.sleep.speed * interval * streak;  // [m]
        if (!still || streak == 0 ||
            norm2(s.box.delta(p.position[i], p.sleep_anchor[i])) > allowed * allowed) {
            p.sleep_anchor[i] = p.position[i];  // a new streak starts here (or none)
            streak = still ? 1 : 0;
            continue;
        }
        if (++streak <= kQuietChecks) continue;
        streak = 0;
        p.sleep_state[i] = kAsleep;
        p.velocity[i] = p.omega[i] = {};
        p.kept_force[i] = p.kept_torque[i] = {};
        for_each_pair_of(s, i, [&](std::size_t k, std::size_t other, bool i_owns) {
            if (p.sleep_state[other] != kAsleep || other == i) return;
            const std::size_t o = i_owns ? i : other, q = i_owns ? other : i;
            const PairLoad l = frozen_pair_load(s, k, o, q);
            p.kept_force[o] += l.force_owner;
            p.kept_torque[o] += l.torque_owner;
            p.kept_force[q] -= l.force_owner;
            p.kept_torque[q] += l.torque_partner;
        });
    }
    return asleep_count(s);
}

bool pushed_awake(const System& s, std::size_t j, const Vec3& force, const Vec3& torque) {
    const Particles& p = s.particles;
    const double r = p.radius[j], w = s.sleep.load * weight(s, j);
    return (p.wall_touching[j] & Particles::kConeTouching) || norm2(force) > w * w ||
           norm2(torque) > w * w * r * r;
}

void wake_disturbed(System& s, int t, int nt) {
    ThreadScratch& me = s.scratch[static_cast<std::size_t>(t)];
    me.wake_corrections.clear();
    me.roused.clear();
    if (!s.sleep.enabled) return;
    Particles& p = s.particles;
    const BlockRange b = drift_range(s, t, nt);
    // A dormant grain's load is its constant initial load, below the threshold (dem/dormant.hpp).
    const std::uint8_t* const dormant = dormant_flags(s);
    for (std::size_t j = next_live(dormant, b.first, b.last); j < b.last;
         j = next_live(dormant, j + 1, b.last)) {
        const std::uint8_t st = p.sleep_state[j];
        if (st == kWokenHeld) {
            store_state(p.sleep_state[j], kWokenStarting);
            continue;
        }
        if (st != kAsleep || !pushed_awake(s, j, p.force[j], p.torque[j])) continue;
        store_state(p.sleep_state[j], kWokenHeld);
        p.kept_force[j] = p.kept_torque[j] = {};
        // Take j's share out of its sleeping partners' kept loads. A partner read asleep stays
        // at rest until well after this step (woken now, it is held through the next one), and
        // no spring changes outside the force pass, so the frozen load is the one it holds.
        for_each_pair_of(s, j, [&](std::size_t k, std::size_t other, bool j_owns) {
            if (other == j || load_state(p.sleep_state[other]) != kAsleep) return;
            if (dormant && dormant[other]) me.roused.push_back(static_cast<std::int32_t>(other));
            const std::size_t o = j_owns ? j : other, q = j_owns ? other : j;
            const PairLoad l = frozen_pair_load(s, k, o, q);
            if (j_owns)
                me.wake_corrections.push_back(
                    {static_cast<std::int32_t>(other), l.force_owner, -l.torque_partner});
            else
                me.wake_corrections.push_back(
                    {static_cast<std::int32_t>(other), -l.force_owner, -l.torque_owner});
        });
    }
}

void apply_wake_corrections(System& s, std::size_t lo, std::size_t hi) {
    Particles& p = s.particles;
    for (const ThreadScratch& u : s.scratch) {
        for (const CrossContribution& c : u.wake_corrections) {
            const auto i = static_cast<std::size_t>(c.index);
            if (i < lo || i >= hi || p.sleep_state[i] != kAsleep) continue;
            p.kept_force[i] += c.force;
            p.kept_torque[i] += c.torque;
        }
    }
}

void flush_wake_corrections(System& s, bool to_forces) {
    Particles& p = s.particles;
    for (ThreadScratch& u : s.scratch) {
        for (const CrossContribution& c : u.wake_corrections) {
            const auto i = static_cast<std::size_t>(c.index);
            if (p.sleep_state[i] != kAsleep) continue;
            p.kept_force[i] += c.force;
            p.kept_torque[i] += c.torque;
            if (to_forces) initial_load(s, i, p.force[i], p.torque[i]);
        }
        u.wake_corrections.clear();
    }
}

std::int64_t asleep_count(const System& s) {
    std::int64_t n = 0;
    for (const std::uint8_t st : s.particles.sleep_state) n += st == kAsleep;
    return n;
}

}  // namespace conepen::dem
