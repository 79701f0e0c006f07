// Velocity-Verlet time integration of translation and rotation (spheres, I = 2/5 m r^2),
// in the kick-drift-kick form of LAMMPS `fix nve/sphere`:
//   v += dt/2 F/m,  w += dt/2 T/I,  x += dt v,  (forces at t + dt),  v += dt/2 F/m, ...
// The prescribed cone moves with its velocity. After each drift the grains are checked:
// a NaN/Inf position or velocity, or a grain below the floor or above Box::z_max, stops the
// run with a RuntimeFailure naming step and grain. The neighbour list is rebuilt when a grain
// has moved more than half the skin, and the grains are re-sorted by cell every few builds.
#pragma once

#include <functional>

#include "dem/system.hpp"

namespace conepen::dem {

// Builds the neighbour list and evaluates the forces of the initial state; the contact springs
// keep their values (the first step adds its own motion to them, once).
void initialize(System& s);
// Called after every completed step of advance(). With several threads it runs on one of them
// while the others go on with the next step's drift, so it may read only the observables
// (s.last), the clock (s.step, s.time) and the cone, and must not throw.
using StepHook = std::function<void(const System&)>;

// Advances by `steps` time steps. With several threads the team stays in one parallel region
// across the steps and leaves it only to rebuild the neighbour list; the result is that of
// `steps` single steps, bit for bit (tests/dem/threads_test.cpp).
void advance(System& s, std::int64_t steps, const StepHook& hook = {});
// Total translational + rotational kinetic energy [J].
double kinetic_energy(const System& s);

}  // namespace conepen::dem
