#include "dem/integrator.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "dem/dormant.hpp"
#include "dem/forces.hpp"
#include "dem/grain_order.hpp"
#include "dem/wall_contacts.hpp"

namespace conepen::dem {

void prepare_neighbors(System& s, double skin) {
    double r_max = 0;
    for (double r : s.particles.radius) r_max = std::max(r_max, r);
    s.neighbors.skin = skin;
    s.neighbors.cutoff = 2 * r_max + skin;
    s.neighbors.reference_position.clear();
}

void balance_blocks(System& s) {
    const int nt = worker_threads(s);
    const std::size_t n = s.particles.size();
    const NeighborList& nl = s.neighbors;
    s.block_start.resize(static_cast<std::size_t>(nt) + 1);
    for (int t = 0; t <= nt; ++t)
        s.block_start[static_cast<std::size_t>(t)] = block_begin(n, t, nt);
    if (nt == 1 || nl.offset.size() != n + 1 || nl.maybe_active.size() != nl.partner.size())
        return;  // no list for these grains: equal counts
    // Work of grain i in units of one listed pair's screening, from a profile of the bench scene
    // (one thread): a grain's own share of its chunk about 1; a pair that touches (gathered,
    // evaluated in the SIMD lanes, scattered) about 4 more than screening it. The floor and the
    // cone are the drift's (dem/wall_contacts.hpp), which drift_range splits evenly by count: the
    // floor's grains lie at the bottom of every cell column, spread over the whole index range.
    constexpr std::int64_t kPerGrain = 1, kPerTouching = 4;
    std::vector<std::int64_t> done(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
        std::int64_t w = kPerGrain + (nl.offset[i + 1] - nl.offset[i]);
        for (int k = nl.offset[i]; k < nl.offset[i + 1]; ++k)
            w += kPerTouching * nl.maybe_active[k];
        done[i + 1] = done[i] + w;
    }
    int t = 1;
    for (std::size_t i = 0; i < n && t < nt; ++i)
        while (t < nt && done[i + 1] * nt >= done[n] * t)
            s.block_start[static_cast<std::size_t>(t++)] = i + 1;
}

void ensure_blocks(System& s) {
    const auto nt = static_cast<std::size_t>(worker_threads(s));
    if (s.block_start.size() != nt + 1 || s.block_start.back() != s.particles.size())
        balance_blocks(s);
}

namespace {

void rebuild(System& s) {
    NeighborList& nl = s.neighbors;
    if (s.particles.wall_touching.size() != s.particles.size()) s.particles.refresh_wall_touching();
    // The sleepers' kept loads are complete before the grains move in memory (the drift has
    // written the initial loads).
    flush_wake_corrections(s, /*to_forces=*/true);
    // The dormant marks follow the grains' indices and the list: marked again after the build,
    // for the steps left to their horizon.
    const bool marked = dormant_flags(s) != nullptr;
    drop_dormant(s);
    // The sort grid depends on the grains only (not on the skin), so the order of the grains,
    // and with it every floating-point sum, is the same for any skin.
    if (nl.builds % std::max(1, s.sort_every_builds) == 0)
        sort_for_locality(s.particles, s.box, nl.cutoff - nl.skin);
    build_neighbor_list(nl, s.particles, s.box, worker_threads(s));
    if (s.sleep.enabled) build_partner_index(nl, s.particles.size());
    balance_blocks(s);
    if (marked) mark_dormant(s, s.dormant.horizon_step - s.step);
}

[[noreturn]] void report_bad_grain(const System& s, std::size_t i) {
    const Particles& p = s.particles;
    const Vec3& x = p.position[i];
    const Vec3& v = p.velocity[i];
    const char* what = !finite(x) || !finite(v) ? "has a non-finite state"
                       : x.z < 0                ? "fell through the floor"
                                                : "left the box through the top";
    throw RuntimeFailure(
        fmt::format("unstable at step {} (t = {:.6g} s): grain {} {} (x = {:.4g} {:.4g} {:.4g} m, "
                    "v = {:.4g} {:.4g} {:.4g} m/s); reduce dt",
                    s.step, s.time, p.id[i], what, x.x, x.y, x.z, v.x, v.y, v.z));
}

// Half kick and full drift of the grains [lo, hi), with the checks; the block's largest
// squared displacement since the list build and its first bad grain go to `me`. With
// kClosingKick it first applies the previous step's closing half kick, which uses the same
// forces: the same two additions as a separate kick() pass, without reading the grains twice.
// The forces used, it sets each grain's force and torque to what the next force pass starts
// from (initial_load) and adds the grain's floor and cone contacts at its new place
// (dem/wall_contacts.hpp), while the grain is in the cache; the walls' tally starts `me`'s.
template <bool kClosingKick>
void kick_drift_impl(System& s, std::size_t lo, std::size_t hi, ThreadScratch& me) {
    Particles& p = s.particles;
    const double h = 0.5 * s.dt;
    const ConeShapeCache shape(s.cone);  // the cone where this step has moved it (begin_step)
    me.tally = ForceTally{};
    const bool track = p.size() == s.neighbors.reference_position.size();
    double worst = track ? 0.0 : INFINITY;
    std::int64_t bad = -1;
    std::uint8_t* const state = p.sleeping_on() ? p.sleep_state.data() : nullptr;
    const std::uint8_t* const dormant = dormant_flags(s);  // their initial loads are in place
    for (std::size_t i = next_live(dormant, lo, hi); i < hi; i = next_live(dormant, i + 1, hi)) {
        // Sleeping grains (dem/sleep.hpp) stay where they are; a grain starting from rest takes
        // the opening half kick only.
        bool starting = false;
        if (state) {
            if (state[i] == kAsleep || state[i] == kWokenHeld) {
                initial_load(s, i, p.force[i], p.torque[i]);
                add_wall_contacts(s, shape, i, me.tally, s.dt);
                continue;
            }
            starting = state[i] == kWokenStarting;
            if (starting) state[i] = kAwake;
        }
        Vec3& v = p.velocity[i];
        Vec3& w = p.omega[i];
        const Vec3 dv = (h * p.inv_mass[i]) * p.force[i];
        const Vec3 dw = (h * p.inv_inertia[i]) * p.torque[i];
        if constexpr (kClosingKick) {
            if (!starting) {
                v += dv;
                w += dw;
            }
        }
        v += dv;
        w += dw;
        initial_load(s, i, p.force[i], p.torque[i]);
        Vec3& x = p.position[i];
        x += s.dt * v;
        s.box.wrap(x);
        if (!finite(x) || !finite(v) || x.z < -p.radius[i] || x.z > s.box.z_max) {
            if (bad < 0) bad = static_cast<std::int64_t>(i);
        }
        if (track)
            worst = std::max(worst, norm2(s.box.delta(x, s.neighbors.reference_position[i])));
        add_wall_contacts(s, shape, i, me.tally, s.dt);
    }
    me.moved2 = worst;
    me.bad = bad;
}

void kick_drift(System& s, std::size_t lo, std::size_t hi, ThreadScratch& me, bool closing_kick) {
    if (closing_kick)
        kick_drift_impl<true>(s, lo, hi, me);
    else
        kick_drift_impl<false>(s, lo, hi, me);
}

// The closing half kick of the grains [lo, hi) (not of the sleeping and the woken ones, which
// are at rest).
void kick(System& s, std::size_t lo, std::size_t hi) {
    Particles& p = s.particles;
    const double h = 0.5 * s.dt;
    const std::uint8_t* const state = p.sleeping_on() ? p.sleep_state.data() : nullptr;
    for (std::size_t i = lo; i < hi; ++i) {
        if (state && state[i] != kAwake) continue;
        p.velocity[i] += (h * p.inv_mass[i]) * p.force[i];
        p.omega[i] += (h * p.inv_inertia[i]) * p.torque[i];
    }
}

void team_barrier(int nt) {
    if (nt > 1) {
#pragma omp barrier
    }
}

// What the team decided after the drift; every thread reaches the same answer from the
// shared scratch, so no thread has to tell the others.
enum class AfterDrift { forces, rebuild, bad_grain };

AfterDrift after_drift(const System& s, int nt, double lim2, std::int64_t& bad) {
    double moved2 = 0;
    bad = -1;
    for (int u = 0; u < nt; ++u) {
        const ThreadScratch& o = s.scratch[static_cast<std::size_t>(u)];
        moved2 = std::max(moved2, o.moved2);
        if (o.bad >= 0 && bad < 0) bad = o.bad;  // blocks are in index order
    }
    if (bad >= 0) return AfterDrift::bad_grain;
    return moved2 > lim2 ? AfterDrift::rebuild : AfterDrift::forces;
}

// The wall time of one thread's phases (PhaseSeconds), lap by lap; without a clock (the steps
// that rebuild the list) it reads no time.
class PhaseTimer {
  public:
    explicit PhaseTimer(PhaseSeconds* clock) : clock_(clock), mark_(clock ? omp_get_wtime() : 0) {}
    // Adds the seconds since the last lap to `phase`.
    void lap(double PhaseSeconds::*phase) {
        if (!clock_) return;
        const double now = omp_get_wtime();
        clock_->*phase += now - mark_;
        mark_ = now;
    }
    // The step's last lap: its bookkeeping, and the step counted.
    void finish_step() {
        lap(&PhaseSeconds::finish);
        if (clock_) ++clock_->steps;
    }

  private:
    PhaseSeconds* clock_;
    double mark_;
};

// Phase 1 of a step for thread t of nt: kick and drift its range (after the previous step's
// closing kick, when that was left to it), then the team's decision.
AfterDrift drift_phase(System& s, int t, int nt, double lim2, std::int64_t& bad, PhaseTimer& timer,
                       bool closing_kick) {
    const BlockRange b = drift_range(s, t, nt);
    ThreadScratch& me = s.scratch[static_cast<std::size_t>(t)];
    const bool sleeping = s.particles.sleeping_on();
    // The sleepers' kept loads complete before the drift writes their initial loads from them.
    if (sleeping) apply_wake_corrections(s, b.first, b.last);
    kick_drift(s, b.first, b.last, me, closing_kick);
    timer.lap(&PhaseSeconds::drift);
    team_barrier(nt);
    timer.lap(&PhaseSeconds::drift_wait);
    if (sleeping) me.wake_corrections.clear();  // every thread has applied its share of them
    return after_drift(s, nt, lim2, bad);
}

// Phase 2: forces, the cross-block contributions, and the closing half kick unless the next
// step's drift is to apply it (skipped when the force pass failed: the run stops there). False
// when it failed, for every thread alike.
bool force_phase(System& s, int t, int nt, PhaseTimer& timer, bool closing_kick = true) {
    force_pass_local(s, t, nt, /*advance_histories=*/true, /*walls_done=*/true);
    timer.lap(&PhaseSeconds::forces);
    team_barrier(nt);
    timer.lap(&PhaseSeconds::forces_wait);
    force_pass_apply_cross(s, t, nt);
    if (force_pass_failed(s, nt)) return false;
    wake_disturbed(s, t, nt);
    if (dormant_flags(s)) {  // the same answer on every thread: the marks exist for the whole call
        team_barrier(nt);
        rouse_dormant(s, t, nt);
    }
    if (closing_kick) {
        const BlockRange b = drift_range(s, t, nt);
        kick(s, b.first, b.last);
    }
    return true;
}

// The clock and the cone at the start of a step, to undo the step's advance when a grain is
// reported bad (the report names the step that started, the state before its drift).
struct StepStart {
    std::int64_t step;
    double time, tip_z;
};

StepStart begin_step(System& s) {
    const StepStart b{s.step, s.time, s.cone.tip_z};
    if (s.cone.active) s.cone.tip_z += s.dt * s.cone.velocity.z;
    s.time += s.dt;
    ++s.step;
    return b;
}

[[noreturn]] void undo_and_report(System& s, const StepStart& b, std::int64_t bad) {
    s.step = b.step;
    s.time = b.time;
    s.cone.tip_z = b.tip_z;
    report_bad_grain(s, static_cast<std::size_t>(bad));
}

// Finishes a step whose drift asked for a new list: rebuild, then the force pass on the new
// blocks (not timed: PhaseSeconds counts the steps without a rebuild).
void rebuild_and_force(System& s, int nt) {
    rebuild(s);
    if (nt == 1) {
        PhaseTimer untimed(nullptr);
        force_phase(s, 0, 1, untimed);
    } else {
#pragma omp parallel num_threads(nt)
        {
            PhaseTimer untimed(nullptr);
            force_phase(s, omp_get_thread_num(), nt, untimed);
        }
    }
    force_pass_publish(s, nt);
}

// A step's closing half kick is left to the next step's drift while the run of steps goes on
// (the hook reads no grain velocities); the last step, and a step that rebuilds, close their own.
void advance_one_thread(System& s, std::int64_t steps, double lim2, const StepHook& hook) {
    PhaseSeconds* clock = &s.scratch.front().phases;
    bool kick_pending = false;
    for (std::int64_t k = 0; k < steps; ++k) {
        PhaseTimer timer(clock);
        const StepStart b = begin_step(s);
        std::int64_t bad = -1;
        const AfterDrift next = drift_phase(s, 0, 1, lim2, bad, timer, kick_pending);
        kick_pending = false;
        if (next == AfterDrift::bad_grain) undo_and_report(s, b, bad);
        if (next == AfterDrift::rebuild) {
            rebuild_and_force(s, 1);
        } else {
            const bool last = k + 1 == steps;
            force_phase(s, 0, 1, timer, last);
            force_pass_publish(s, 1);  // throws when the pass failed
            kick_pending = !last;
        }
        if (hook) hook(s);
        if (next == AfterDrift::forces) timer.finish_step();
    }
}

// Why a team run of steps ended before its last step was complete.
enum class TeamStop { done, rebuild, bad_grain, force_failed };

struct TeamRun {
    std::int64_t completed = 0;  // steps finished inside the team
    TeamStop stop = TeamStop::done;
    StepStart started{};  // the step that stopped the team (rebuild, bad grain)
    std::int64_t bad = -1;
};

// Up to `steps` steps with the threads in one parallel region: three barriers a step (at its
// start, after the drift, after the blocks' own force sums) and no team start or join. Every
// thread takes the same branch from the shared scratch, so all leave the loop at the same step.
// A step that needs a rebuild or failed leaves the region; the caller finishes or reports it.
// Thread 0 owns the clock, the cone and the published observables: it publishes a step's
// tallies and runs the hook at the step's end, and moves the clock and the cone at the next
// step's start, behind which the drift reads the cone and starts the tallies anew (the walls'
// contacts, dem/wall_contacts.hpp) and applies the sleepers' corrections that every thread's
// wake_disturbed left at the step's end.
TeamRun advance_team(System& s, int nt, std::int64_t steps, double lim2, const StepHook& hook) {
    TeamRun run;
#pragma omp parallel num_threads(nt)
    {
        const int t = omp_get_thread_num();
        PhaseSeconds* clock = &s.scratch[static_cast<std::size_t>(t)].phases;
        bool kick_pending = false;  // as in advance_one_thread
        for (std::int64_t k = 0; k < steps; ++k) {
            PhaseTimer timer(clock);
            if (t == 0) run.started = begin_step(s);
            team_barrier(nt);
            timer.lap(&PhaseSeconds::finish);
            std::int64_t bad = -1;
            const AfterDrift a = drift_phase(s, t, nt, lim2, bad, timer, kick_pending);
            kick_pending = false;
            if (a != AfterDrift::forces) {
                if (t == 0) {
                    run.stop = a == AfterDrift::rebuild ? TeamStop::rebuild : TeamStop::bad_grain;
                    run.bad = bad;
                }
                break;
            }
            const bool last = k + 1 == steps;
            if (!force_phase(s, t, nt, timer, last)) {
                if (t == 0) run.stop = TeamStop::force_failed;
                break;
            }
            kick_pending = !last;
            if (t == 0) {
                publish_observables(s, nt);
                if (hook) hook(s);
                run.completed = k + 1;
            }
            timer.finish_step();
        }
    }
    return run;
}

void advance_threads(System& s, int nt, std::int64_t steps, double lim2, const StepHook& hook) {
    std::int64_t left = steps;
    while (left > 0) {
        const TeamRun run = advance_team(s, nt, left, lim2, hook);
        left -= run.completed;
        switch (run.stop) {
            case TeamStop::done:
                return;
            case TeamStop::bad_grain:
                undo_and_report(s, run.started, run.bad);
            case TeamStop::force_failed:
                force_pass_publish(s, nt);  // throws the failure's report
                throw RuntimeFailure("force pass failed without a reason");  // unreachable
            case TeamStop::rebuild:
                rebuild_and_force(s, nt);
                if (hook) hook(s);
                --left;
                break;
        }
    }
}

}  // namespace

void initialize(System& s) {
    if (s.neighbors.cutoff <= 0) prepare_neighbors(s, s.neighbors.skin);
    s.neighbors.builds = 0;
    rebuild(s);
    compute_forces(s, /*advance_histories=*/false);
}

void advance(System& s, std::int64_t steps, const StepHook& hook) {
    const double lim2 = 0.25 * s.neighbors.skin * s.neighbors.skin;
    const int nt = worker_threads(s);
    ensure_scratch(s, nt);
    ensure_sleep_arrays(s);
    ensure_blocks(s);
    mark_dormant(s, steps);
    // The marks live inside this call only, also when a step fails and throws.
    struct DropMarks {
        System& s;
        ~DropMarks() { drop_dormant(s); }
    } drop{s};
    if (nt == 1)
        advance_one_thread(s, steps, lim2, hook);
    else
        advance_threads(s, nt, steps, lim2, hook);
    // Between steps the sleepers' kept loads are complete (the last step's force sums had the
    // partners that woke at its end still at rest).
    flush_wake_corrections(s, /*to_forces=*/false);
}

double kinetic_energy(const System& s) {
    const Particles& p = s.particles;
    double e = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
        if (!p.frozen(i))
            e +=
                0.5 * (norm2(p.velocity[i]) / p.inv_mass[i] + norm2(p.omega[i]) / p.inv_inertia[i]);
    return e;
}

}  // namespace conepen::dem
