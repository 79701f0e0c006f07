// Small builders for engine tests: a System with one material and no cone.
#pragma once

#include <cmath>

#include "core/constants.hpp"
#include "dem/integrator.hpp"
#include "dem/system.hpp"

namespace conepen::dem::testing {

struct TestMaterial {
    double E = 1e9, nu = 0.25, e = 0.9, mu = 0.5, chi = 0.0, rho = 2500;
};

inline System make_system(const TestMaterial& m, double lx = 0.02, double ly = 0.02) {
    System s;
    s.box.lx = lx;
    s.box.ly = ly;
    s.box.z_max = 10.0;
    s.materials.grain = make_pair_material(m.E, m.nu, m.E, m.nu, m.e, m.mu, m.chi);
    s.materials.floor = s.materials.grain;
    s.materials.cone = s.materials.grain;
    s.materials.density = m.rho;
    s.gravity = {0, 0, 0};
    return s;
}

// Y* for one material against itself, and the Hertz elastic force of a plane contact.
inline double effective_youngs(const TestMaterial& m) {
    return 1.0 / (2 * (1 - m.nu * m.nu) / m.E);
}
inline double wall_youngs(const TestMaterial& m) { return effective_youngs(m); }

inline double rayleigh(const TestMaterial& m, double r) {
    const double G = m.E / (2 * (1 + m.nu));
    return kPi * r * std::sqrt(m.rho / G) / (0.1631 * m.nu + 0.8766);
}

// Total mechanical energy: kinetic + gravitational + the Hertz elastic energy of every contact,
// the integral of 4/3 Y* sqrt(R*) d^1.5, i.e. 8/15 Y* sqrt(R*) d^2.5 (floor: R* = r).
// All pairs are visited (O(N^2)): for the small systems of the tests only.
inline double total_energy(const System& s, double Y) {
    const Particles& p = s.particles;
    double e = kinetic_energy(s);
    for (std::size_t i = 0; i < p.size(); ++i) {
        e -= p.mass(i) * dot(s.gravity, p.position[i]);
        const double d_floor = p.radius[i] - p.position[i].z;
        if (s.box.floor && d_floor > 0)
            e += 8.0 / 15.0 * Y * std::sqrt(p.radius[i]) * std::pow(d_floor, 2.5);
        for (std::size_t j = i + 1; j < p.size(); ++j) {
            const double d =
                p.radius[i] + p.radius[j] - norm(s.box.delta(p.position[i], p.position[j]));
            if (d > 0) {
                const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
                e += 8.0 / 15.0 * Y * std::sqrt(r_eff) * std::pow(d, 2.5);
            }
        }
    }
    return e;
}

}  // namespace conepen::dem::testing
