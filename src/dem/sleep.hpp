// Sleeping grains: the grains of a bed that have come to rest are taken out of the integration
// and out of the force evaluation of the pairs between them, and come back as soon as
// something pushes on them. Off by default (numerics.sleep); the error it costs is measured
// by tests/dem/sleep_test.cpp, the speed-against-error ladder and, at the paper's scale,
// data/reference/paper_push/results.json's sleep_test (two positions of one bed, awake and
// asleep: the sleeping pushes' offsets against the awake pushes' scatter).
//
// Falling asleep (fall_asleep, between steps, every few steps of a push): an awake grain that
// over kQuietChecks check intervals in a row has moved less than v_s per unit time from where
// the streak began, and at each check had
//   |v| < 4 v_s,  |w| r < 4 v_s,  |F| < L m g / 2,  |T| < L m g r / 2
// (v_s = numerics.sleep_speed, L = numerics.sleep_load, F and T the net force and torque of the
// last step) is put to rest (v = w = 0) and asleep. The test is on the displacement, not on the
// speed alone: a settled bed rings with elastic waves (measured on the bench bed before the
// cone touches it: median |v| 0.24 mm/s, median |F| 0.16 m g) that move no grain anywhere.
//
// Asleep: no kick, no drift; the pairs of two sleeping grains are neither screened nor
// evaluated, and their springs stay as they are. A sleeping grain keeps the load of its
// sleeping partners, K_i = sum of the frozen pair loads (the law at rest, dt = 0: the springs'
// elastic force and moment), so that its net force every step is still the exact one,
//   F_i = m_i g + K_i + (pairs with awake partners) + floor + cone,
// with the floor's contact evaluated at rest too. Invariant: for a sleeping grain, K_i holds
// the frozen loads of exactly its touching sleeping partners. A grain falling asleep adds each
// such pair to both sides; a grain waking takes its share out of its sleeping partners'.
//
// Waking (wake_disturbed, every step, after the force sums): a sleeping grain whose net force
// exceeds L m g, or whose net torque exceeds L m g r, or that the cone touches, wakes. It is
// held at rest one more step (its partners' corrections are applied at that step's drift,
// while nothing it touches has moved), then starts from rest with the velocity-Verlet opening
// half kick. A moving grain therefore wakes a sleeping one within a step of loading it beyond
// L m g. With several threads, the corrections a waking grain makes to other blocks' sleepers
// go through per-thread buffers, applied by each drift range's owner behind the next barrier,
// in thread order: the runs stay bitwise reproducible for a given thread count.
//
// Most sleepers of a bed have only sleeping partners: those, off the floor and out of the
// cone's reach, are dormant (dem/dormant.hpp), and no pass of a step visits them at all.
#pragma once

#include <cstdint>

#include "dem/system.hpp"

namespace conepen::dem {

// Particles::sleep_state.
enum SleepState : std::uint8_t {
    kAwake = 0,
    kAsleep = 1,
    kWokenHeld = 2,      // woken at the last step's end; at rest for one more step
    kWokenStarting = 3,  // its first step from rest: the opening half kick only
};

// Check intervals in a row a grain must stay quiet before it falls asleep; the speed, in v_s,
// that a quiet grain may still ring with.
inline constexpr int kQuietChecks = 3;
inline constexpr double kJitterSpeeds = 4.0;

// Sizes the per-grain sleep arrays and the list's partner index (dem/neighbor_list.hpp) when
// sleeping is on; call between steps.
void ensure_sleep_arrays(System& s);

// The awake grains quiet over kQuietChecks check intervals in a row fall asleep (interval: the
// time since the last check [s]). Call between steps, with the last step's forces in place.
// Returns the number of grains asleep afterwards.
std::int64_t fall_asleep(System& s, double interval);

// Whether sleeping grain j, under the net force and torque given, wakes: beyond L m g or
// L m g r, or touched by the cone.
bool pushed_awake(const System& s, std::size_t j, const Vec3& force, const Vec3& torque);

// Thread t of nt, after its drift range's force sums are complete: wakes the disturbed sleeping
// grains of that range and moves the grains woken a step ago on to their first step.
void wake_disturbed(System& s, int t, int nt);

// The kept-load corrections the waking grains left for their sleeping partners, applied to K
// for the grains [lo, hi) from every thread's buffer (the drift, behind the barrier at the
// step's start, before it writes the initial loads from K; each thread clears its own buffer
// behind the barrier after the drift).
void apply_wake_corrections(System& s, std::size_t lo, std::size_t hi);
// All pending corrections at once, and the buffers cleared (between steps: to K only; after
// the drift wrote the initial loads, the initial loads too).
void flush_wake_corrections(System& s, bool to_forces);

std::int64_t asleep_count(const System& s);

}  // namespace conepen::dem
