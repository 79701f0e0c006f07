// Force evaluation: gravity, grain-grain contacts over the Verlet list, the floor and the
// cone. Stops the run (RuntimeFailure naming step and grain ids) when an overlap exceeds
// System::max_overlap_ratio of the smaller radius or a grain enters the cone.
//
// Threads: thread t of nt owns the grains of block t (system.hpp, thread_block) and the pairs
// listed under them. It writes the forces of its own grains directly and puts those on other
// blocks' grains into its ThreadScratch::cross buffer; after a barrier each thread adds the
// buffered contributions to the grains of its drift range (system.hpp, drift_range) in thread
// order. Every sum is therefore grouped the same way for a given thread count: runs are
// bitwise reproducible for it.
#pragma once

#include "dem/sleep.hpp"
#include "dem/system.hpp"

namespace conepen::dem {

// The whole evaluation, in its own parallel region of worker_threads(s) threads.
// advance_histories = false evaluates the forces of the present state without adding the
// step's relative motion to the contact springs (the evaluation before the first step, as
// LIGGGHTS's setup does it): otherwise the first step would count its motion twice.
void compute_forces(System& s, bool advance_histories = true);

// The two halves of the evaluation for thread t of nt, to be called inside a parallel region
// (integrator.cpp fuses them with the drift and the kick): between them every thread of the
// team must have finished force_pass_local (a barrier). s.scratch must hold nt entries.
// Every grain's sum starts from its initial load, then its floor and cone contacts
// (dem/wall_contacts.hpp), then its pairs. With walls_done, the drift has written the first
// two for every grain behind the barrier before this pass, and started the thread's tally
// with the walls' part (integrator.cpp), so the pass adds the pairs only; otherwise it writes
// all three for its block.
void force_pass_local(System& s, int t, int nt, bool advance_histories = true,
                      bool walls_done = false);

// What a force pass starts from for grain i: its weight (none for a frozen grain) and no
// torque, plus, for a sleeping grain, the load its sleeping partners put on it (dem/sleep.hpp).
// The drift writes it once it has used the last forces, so that the force pass does not
// stream the force and torque arrays once more.
inline void initial_load(const System& s, std::size_t i, Vec3& force, Vec3& torque) {
    const Particles& p = s.particles;
    force = p.frozen(i) ? Vec3{} : (1.0 / p.inv_mass[i]) * s.gravity;
    torque = {};
    if (p.sleeping_on() && p.sleep_state[i] == kAsleep) {
        force += p.kept_force[i];
        torque = p.kept_torque[i];
    }
}
void force_pass_apply_cross(System& s, int t, int nt);

// True when some thread's tally holds a failure (overlap above the limit, grain in the cone).
bool force_pass_failed(const System& s, int nt);
// Combines the tallies into s.last; throws RuntimeFailure on a failure.
void force_pass_publish(System& s, int nt);
// Combines the tallies into s.last and returns the worst overlap (no checks, never throws; for
// a thread inside a parallel region, where an exception cannot leave).
OverlapRecord publish_observables(System& s, int nt) noexcept;

// Sizes s.scratch for nt threads (no allocation when it already has them).
void ensure_scratch(System& s, int nt);

}  // namespace conepen::dem
