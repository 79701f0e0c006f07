// Energy watch: stops a run whose mechanical energy grows without work put in.
//
// Every contact in the engine dissipates (viscous normal and tangential dashpots, Coulomb
// sliding, rolling caps), so between two checks k-1 and k the energy balance of the grains is
//   E_k - E_{k-1} = W_cone - D,   D >= 0,
//   E = sum 1/2 m v^2 + 1/2 I w^2            (kinetic, translation and rotation)
//     - sum m g . x                          (gravitational, zero at z = 0)
//     + sum 8/15 Y* sqrt(R*) delta_n^{5/2}   (Hertz normal springs: the integral of
//                                             4/3 Y* sqrt(R* delta) delta d delta)
//     + sum 1/2 k_t |delta_t|^2              (tangential springs, k_t = 8 G* sqrt(R* delta))
//   W_cone = integral of -F_cone . v_cone dt (the prescribed cone's work on the grains,
//            trapezoidal rule over the steps; F_cone is the grains' force on the cone).
// The rolling and twisting springs of Jiang et al. (2015) are left out: their moment is capped
// at 0.525 |F_n| chi r*, so they store at most ~(chi r*)^2 / (k_t r*^2)-scale energy, far
// below the tangential springs. The tangential spring energy is not an exact potential (k_t
// changes with delta), so a healthy run can show small apparent gains; the tolerance below
// absorbs them. An explicit integrator beyond its stability limit gains energy exponentially
// (Verlet on a spring of period T is unstable for dt > T / pi), which the watch catches within
// a few checks, usually before the overlap limit of forces.cpp.
//
// Test: growth G = (E_k - E_{k-1}) - W_cone > tolerance x (E_kin + E_elastic at k-1 + |W_cone|)
//       + absolute floor, where the floor is 1e-3 of the weight times one radius per grain
// (the energy of lifting every grain by a thousandth of its radius).
// Measured on the ~280-grain bed of tests/dem (Types B and D, dt = 0.4 and 0.9 T_R, checks
// every 200 steps): the largest G / (E_kin + E_elastic + |W|) of any check was 5e-4 while a
// bed settles from its lattice or rests, and -0.44 while the cone is pushed (the cone's work
// is mostly dissipated). The tolerance 0.05 is 100x the worst healthy value; an unstable dt
// shows 0.6 (2 T_R) to 9e3 (2.5 T_R) within one check (tests/dem/energy_watch_test.cpp).
#pragma once

#include <cmath>
#include <cstdint>

#include "dem/system.hpp"

namespace conepen::dem {

struct MechanicalEnergy {
    double kinetic = 0;        // translation + rotation [J]
    double gravitational = 0;  // -sum m g . x [J]
    double elastic = 0;        // Hertz normal + tangential springs (grains, floor, cone) [J]
    double total() const { return kinetic + gravitational + elastic; }
};

// The energy of the current state. Serial, O(N + pairs): about half a force evaluation.
MechanicalEnergy mechanical_energy(const System& s);

struct EnergyWatchSettings {
    int check_every = 200;             // steps between checks (0: off)
    double relative_tolerance = 0.05;  // of E_kin + E_elastic + |W| [-]
    double absolute_floor = 1e-3;      // of m g r per grain [-]
};

class EnergyWatch {
  public:
    explicit EnergyWatch(EnergyWatchSettings settings = {}) : settings_(settings) {}

    // Takes the reference energy of the current state (after its forces are evaluated).
    void start(const System& s);
    // After each step: accumulates the cone's work; on check steps (s.step a multiple of
    // check_every) compares the energy with the last check and throws RuntimeFailure, naming
    // the step and the energies, when it grew by more than the tolerance.
    void after_step(const System& s);
    // The first half of after_step: the cone's work of the step just done, no check. Reads
    // s.last, s.cone and s.dt only, so it can run as an advance() StepHook; call start first.
    void accumulate_work(const System& s) noexcept;
    // The steps from s.step to the next check step (check_every when s.step is one; 0: off).
    std::int64_t steps_to_check(const System& s) const;
    // A check now, whatever the step: for loops that advance many steps at a time while the
    // cone does no work (bed settling: `advance(s, n); watch.check(s);`).
    void check(const System& s);

    const MechanicalEnergy& last_energy() const { return last_; }
    double work_since_check() const { return work_; }             // [J]
    double largest_growth_ratio() const { return worst_ratio_; }  // max G / allowed so far [-]
    // max G / (E_kin + E_elastic + |W_cone|) so far, the quantity the tolerance bounds [-]
    double largest_relative_growth() const { return worst_relative_; }
    std::int64_t checks() const { return checks_; }

  private:
    double cone_power(const System& s) const;  // -F_cone . v_cone [W]

    EnergyWatchSettings settings_;
    MechanicalEnergy last_;
    double work_ = 0, power_ = 0, floor_ = 0, worst_ratio_ = -INFINITY, worst_relative_ = -INFINITY;
    std::int64_t checks_ = 0, last_step_ = 0;
    bool started_ = false;
};

}  // namespace conepen::dem
