// Synthetic frames for the analysis tests: grains of diameter d on a jittered face-centred cubic
// lattice (touching neighbours, cubic cell a = sqrt(2) d, packing fraction 0.74), a cone of
// half-angle Theta pushed in at v_cone, and an optional stagnant zone: the grains inside a cone of
// half-angle beta that shares the cone's waterline circle (radius r_s = z_p tan Theta at the free
// surface, as in Iikawa & Katsuragi, Fig. 1(b)) move with the cone, or slide up its face at
// sz_slip |v_cone| relative to it (the radial part fading within one grain of the axis); every
// other grain is at rest.
// Gaussian noise of `noise` per component is added to every velocity. Random numbers come from
// std::mt19937_64 (its output is fixed by the standard) through Box-Muller, so the frames are the
// same everywhere.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include "analysis/cone_frame.hpp"
#include "core/units.hpp"
#include "io/frame.hpp"

namespace conepen::analysis::testing {

struct BedSpec {
    double d = 2e-3;                    // grain diameter = nearest-neighbour distance [m]
    double lx = 0.12, ly = 0.12;        // periodic box, rounded to whole lattice cells [m]
    double height = 0.09;               // bed height, rounded to whole lattice cells [m]
    double jitter = 0.15e-3;            // uniform jitter of each coordinate, +- [m]
    double theta = deg_to_rad(60.0);    // cone half-angle [rad]
    double radius = 0.0429;             // cone base radius R of cone60 [m]
    double velocity_z = -0.05;          // [m/s]
    double tip_depth = 0.02;            // z_p [m]
    double sz_beta = deg_to_rad(30.0);  // stagnant-zone half-angle; 0: no SZ [rad]
    double sz_slip = 0.0;               // the SZ's speed up the face, relative to the cone [1]
    double noise = 0.5e-3;              // velocity noise per component [m/s]
    std::uint64_t seed = 7;
};

struct Bed {
    Frame frame;
    PlacedCone cone;
    PeriodicBox box;
    double surface_z = 0.0;    // free surface: top of the highest grain layer [m]
    double sz_apex_z = 0.0;    // apex of the SZ cone, z - tip_z [m]
    double waterline_r = 0.0;  // r_s [m]
};

class Rng {
  public:
    explicit Rng(std::uint64_t seed) : g_(seed) {}
    double uniform() { return static_cast<double>(g_() >> 11) * 0x1.0p-53; }  // [0, 1)
    double normal() {
        const double u1 = 1.0 - uniform(), u2 = uniform();
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
    }

  private:
    std::mt19937_64 g_;
};

inline Bed make_bed(const BedSpec& s) {
    const double a = std::sqrt(2.0) * s.d;  // cubic cell of the fcc lattice [m]
    const int nx = static_cast<int>(std::round(s.lx / a));
    const int ny = static_cast<int>(std::round(s.ly / a));
    const int nz = static_cast<int>(std::round(s.height / a));
    Bed b;
    b.box = {nx * a, ny * a, true, true};
    b.cone = {{s.theta, s.radius}, 0.5 * b.box.lx, 0.5 * b.box.ly, 0.0, s.velocity_z};
    b.surface_z = nz * a;
    const double tip_z = b.surface_z - s.tip_depth;
    b.frame.tip_z = tip_z;
    b.frame.tip_depth = s.tip_depth;
    b.frame.time = 0.1;
    b.waterline_r = s.tip_depth * std::tan(s.theta);
    b.sz_apex_z = s.sz_beta > 0.0 ? s.tip_depth - b.waterline_r / std::tan(s.sz_beta) : 0.0;
    constexpr double basis[4][3] = {
        {0.25, 0.25, 0.25}, {0.75, 0.75, 0.25}, {0.75, 0.25, 0.75}, {0.25, 0.75, 0.75}};
    Rng rng(s.seed);
    std::int64_t id = 0;
    for (int k = 0; k < nz; ++k)
        for (int j = 0; j < ny; ++j)
            for (int i = 0; i < nx; ++i)
                for (const auto& f : basis) {
                    const double x = (i + f[0]) * a + s.jitter * (2.0 * rng.uniform() - 1.0);
                    const double y = (j + f[1]) * a + s.jitter * (2.0 * rng.uniform() - 1.0);
                    const double z = (k + f[2]) * a + s.jitter * (2.0 * rng.uniform() - 1.0);
                    const AxisOffset o = offset_from_axis(x, y, b.cone, b.box);
                    const double r = std::hypot(o.dx, o.dy), zc = z - tip_z;
                    if (inside_cone(r, zc, b.cone) ||
                        distance_to_cone_face(r, zc, b.cone) < 0.5 * s.d)
                        continue;
                    const bool in_sz =
                        s.sz_beta > 0.0 && r < (zc - b.sz_apex_z) * std::tan(s.sz_beta);
                    b.frame.id.push_back(id++);
                    b.frame.radius.push_back(0.5 * s.d);
                    b.frame.position.insert(b.frame.position.end(), {x, y, z});
                    // Up the face, relative to the cone: (sin Theta r_hat, cos Theta) s |v_cone|.
                    const double slide = in_sz ? s.sz_slip * std::abs(s.velocity_z) : 0.0;
                    const double v_r = slide * std::sin(s.theta) * std::min(1.0, r / s.d);
                    const double ex = r > 0.0 ? o.dx / r : 0.0, ey = r > 0.0 ? o.dy / r : 0.0;
                    b.frame.velocity.insert(
                        b.frame.velocity.end(),
                        {v_r * ex + s.noise * rng.normal(), v_r * ey + s.noise * rng.normal(),
                         (in_sz ? s.velocity_z + slide * std::cos(s.theta) : 0.0) +
                             s.noise * rng.normal()});
                    b.frame.angular_velocity.insert(b.frame.angular_velocity.end(),
                                                    {0.0, 0.0, 0.0});
                }
    return b;
}

}  // namespace conepen::analysis::testing
