// conepen against LIGGGHTS 3.8 (the Debian `liggghts`, one rank) on identical input: a few
// grains, the floor and a static cone, each scenario written as a deck and as a conepen System
// by liggghts_pair_deck.hpp and run by both engines under the same laws, [contact]
// tangential = "liggghts" with rolling = "none" and with rolling = "epsd3". Every grain's
// position, velocity and angular velocity, and the cone force, are compared at every dump.
//
// Tolerance. Both engines integrate with the same velocity Verlet (LAMMPS fix nve/sphere) and
// evaluate the same formulas, so they differ only in the order of floating-point operations:
// a few units of eps = 2^-53 per quantity per step. One or two bodies are not chaotic, so
// these differences grow at most linearly with the number of steps N: the states agree to
// 10 N eps of their scale (positions: the grain radius; velocities and angular velocities:
// the largest value of the run). A wall contact adds the rounding of the distance to the wall,
// eps |x| in a coordinate of size |x|, which the overlap delta (a small difference of large
// numbers) carries as a relative error eps |x| / delta, and the Hertz force (delta^3/2) as
// eps_geom = 1.5 eps |x| / delta; on the cone, whose surface is far from the origin and which
// the deck meshes (facets in the tangent planes of the analytic cone along the grain's plane,
// liggghts_pair_deck.hpp), this is 7e-11 at the grain's resting overlap. Each step's force
// error changes the velocity by at most eps_geom times the contact's acceleration per step,
// so the states get 10 (N eps + eps_geom) and the cone force 10 eps_geom (a factor of ten for
// the constants of the per-operation bound). Any gap beyond that is a difference of the laws
// or a bug in one of the codes: each test also runs conepen's own tangential integration
// (length kept on projection, the cap on spring and dashpot) on the same input and requires
// it to leave the band, so that the comparison is shown to see a law's difference.
//
// Found on the way: conepen's force evaluation before the first step advanced the contact
// springs by the first step's motion, which the first step then added again (now it does not,
// as LIGGGHTS's setup does not: GrainStartingInContact). And LIGGGHTS 3.8's move/mesh sets the
// mesh's velocity to zero in the setup of every run (src/fix_move_mesh.cpp, FixMoveMesh::setup),
// so a grain that touches a moving mesh when a run starts gets its first half kick from a mesh
// at rest; the cone here starts clear of the grain, as the pushes do. LIGGGHTS's epsd3 setup
// evaluation differs as well (GrainStartingInContact).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "liggghts_pair_deck.hpp"

namespace conepen::testing {
namespace {

using dem::RollingLaw;
using dem::Vec3;
namespace fs = std::filesystem;

constexpr double kEps = std::numeric_limits<double>::epsilon() / 2;  // 2^-53
constexpr double kC = 0.03;                                          // box centre [m]

FewGrainScene head_on() {
    FewGrainScene sc;
    sc.name = "head_on";
    const double r1 = 1.0e-3, r2 = 1.2e-3, gap = 0.5e-4;
    sc.grains = {{r1, {kC - r1 - gap, kC, kC}, {0.25, 0, 0}, {0, 30, 50}},
                 {r2, {kC + r2 + gap, kC, kC}, {-0.25, 0, 0}, {20, 0, -40}}};
    sc.steps = 600;
    sc.every = 10;
    return sc;
}

// Off-centre by 0.6 of the radii's sum, with spin: sticking, sliding and rolling.
FewGrainScene oblique() {
    FewGrainScene sc = head_on();
    sc.name = "oblique";
    const double rsum = 2.2e-3;
    sc.grains[0].x = {kC, kC, kC};
    sc.grains[1].x = {kC + 0.8 * rsum + 1e-4, kC + 0.6 * rsum, kC};
    sc.grains[0].v = {0.3, 0, 0.05};
    sc.grains[0].omega = {0, 0, 200};
    sc.grains[1].omega = {-100, 50, 0};
    sc.steps = 800;
    return sc;
}

// Launched sliding, with too little spin to roll: friction spins it up until it rolls, then
// the rolling resistance slows it.
FewGrainScene rolling_on_floor() {
    FewGrainScene sc;
    sc.name = "rolling_on_floor";
    const double r = 1.0e-3;
    sc.grains = {{r, {kC, kC, r}, {0.1, 0, 0}, {0, 20, 0}}};
    sc.gravity = {0, 0, -9.81};
    sc.steps = 25000;
    sc.every = 250;
    return sc;
}

FewGrainScene twisting_on_floor() {
    FewGrainScene sc = rolling_on_floor();
    sc.name = "twisting_on_floor";
    sc.grains[0].v = {};
    sc.grains[0].omega = {5, 0, 80};
    sc.steps = 10000;
    sc.every = 100;
    return sc;
}

constexpr double kSlope = 50.0 * kPi / 180;  // the cone's face against gravity

// A grain on the face of a 30 deg cone, gravity tilted so that the face is a 50 deg slope
// (the cone's apex points down, so under plain gravity nothing rests on its face): it slides
// and rolls towards the apex, tan 50 deg > mu_og = 0.3 and > (7/2) mu_og.
FewGrainScene sliding_on_cone() {
    FewGrainScene sc;
    sc.name = "sliding_on_cone";
    FewGrainCone& c = sc.cone;
    c.present = true;
    c.half_angle = kPi / 6;
    c.radius = 0.02;
    c.shaft = 0.005;
    c.axis_x = c.axis_y = kC;
    c.tip_z = 0.01;
    const double phi = kPi / c.facets;  // the centre of facet 0
    const Vec3 e_rho{std::cos(phi), std::sin(phi), 0};
    const Vec3 z{0, 0, 1};
    const Vec3 along = std::sin(c.half_angle) * e_rho + std::cos(c.half_angle) * z;
    const Vec3 n = std::cos(c.half_angle) * e_rho - std::sin(c.half_angle) * z;
    const double r = 1.0e-3;
    const Vec3 apex{c.axis_x, c.axis_y, c.tip_z};
    sc.gravity = 9.81 * (-std::cos(kSlope) * n - std::sin(kSlope) * along);
    sc.grains = {{r, apex + 0.03 * along + r * n, {}, {}}};
    sc.steps = 20000;
    sc.every = 200;
    return sc;
}

// The cone's apex, moving down at 50 mm/s, meets a grain lying on the floor a little off its
// axis (LIGGGHTS moves its mesh, conepen its analytic cone).
FewGrainScene apex_on_grain(double offset) {
    FewGrainScene sc;
    sc.name = "apex_on_grain";
    FewGrainCone& c = sc.cone;
    c.present = true;
    c.half_angle = kPi / 4;
    c.radius = 0.012;
    c.shaft = 0.005;
    c.axis_x = c.axis_y = kC;
    const double r = 1.0e-3;
    c.tip_z = 2 * r + 0.05e-3;
    c.speed = 0.05;
    sc.gravity = {0, 0, -9.81};
    sc.grains = {{r, {kC + offset, kC, r}, {}, {}}};
    sc.steps = 1200;
    sc.every = 20;
    return sc;
}

// A grain already pressed 1 um into the floor at the start, sliding and spinning: the forces
// before the first step must not advance the contact springs (LIGGGHTS's setup does not).
FewGrainScene starting_in_contact() {
    FewGrainScene sc = rolling_on_floor();
    sc.name = "starting_in_contact";
    sc.grains[0].x.z -= 1e-6;
    sc.grains[0].omega = {30, -10, 40};
    sc.steps = 5000;
    sc.every = 50;
    return sc;
}

// eps_geom of the top of the file for a grain of radius r pressed on a wall by a force f, with
// its centre at coordinates of size x.
double geometry_rounding_at(const FewGrainScene& sc, double r, double f, double x) {
    const FewGrainMaterial& m = sc.material;
    const double y_star = m.E / (2 * (1 - m.nu * m.nu));
    const double delta = std::pow(f / (4.0 / 3.0 * y_star * std::sqrt(r)), 2.0 / 3.0);
    return 1.5 * kEps * x / delta;
}

// The same for a grain pressed by its weight's part g_n.
double geometry_rounding(const FewGrainScene& sc, double r, double g_n, double x) {
    const double weight = sc.material.rho * 4.0 / 3.0 * kPi * r * r * r * g_n;
    return geometry_rounding_at(sc, r, weight, x);
}

struct Gap {
    double x = 0, v = 0, w = 0, f = 0;  // largest differences over the dumps, scaled
};

Gap compare(const std::vector<FewGrainFrame>& a, const std::vector<FewGrainFrame>& b,
            double length) {
    double vmax = 0, wmax = 0, fmax = 0;
    for (const auto& fr : b) {
        for (std::size_t i = 0; i < fr.v.size(); ++i) {
            vmax = std::max(vmax, norm(fr.v[i]));
            wmax = std::max(wmax, norm(fr.omega[i]));
        }
        fmax = std::max(fmax, norm(fr.cone_force));
    }
    Gap gp;
    EXPECT_EQ(a.size(), b.size());
    for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k) {
        EXPECT_EQ(a[k].step, b[k].step);
        for (std::size_t i = 0; i < a[k].x.size(); ++i) {
            gp.x = std::max(gp.x, norm(a[k].x[i] - b[k].x[i]) / length);
            gp.v = std::max(gp.v, norm(a[k].v[i] - b[k].v[i]) / vmax);
            gp.w = std::max(gp.w, norm(a[k].omega[i] - b[k].omega[i]) / wmax);
        }
        if (fmax > 0) gp.f = std::max(gp.f, norm(a[k].cone_force - b[k].cone_force) / fmax);
    }
    return gp;
}

// The largest departure of grain 0 from free flight v0 + g t, over its largest speed: the
// scenario's contacts must act.
double contact_effect(const FewGrainScene& sc, const std::vector<FewGrainFrame>& frames) {
    double vmax = 0, off = 0;
    for (const auto& fr : frames) {
        vmax = std::max(vmax, norm(fr.v[0]));
        const Vec3 ballistic = sc.grains[0].v + (sc.dt * fr.step) * sc.gravity;
        off = std::max(off, norm(fr.v[0] - ballistic));
    }
    return off / std::max(vmax, norm(sc.gravity) * sc.dt * sc.steps);
}

void run_both(const FewGrainScene& sc, double eps_geom,
              std::vector<RollingLaw> laws = {RollingLaw::none, RollingLaw::epsd3}) {
    if (std::system("command -v liggghts > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "no liggghts on PATH";
    const double tol_state = 10 * (sc.steps * kEps + eps_geom);
    const double tol_force = 10 * eps_geom;
    const fs::path root = fs::temp_directory_path() /
                          ("conepen_few_grain_" + sc.name + "_" + std::to_string(getpid()));
    for (RollingLaw law : laws) {
        const std::string name = law == RollingLaw::none ? "none" : "epsd3";
        const fs::path dir = root / name;
        fs::create_directories(dir);
        write_liggghts_deck(sc, law, dir.string());
        ASSERT_EQ(run_liggghts(dir.string()), 0) << "see " << (dir / "screen.txt");
        const auto lig = read_liggghts_frames(sc, dir.string());
        ASSERT_EQ(lig.size(), static_cast<std::size_t>(sc.steps / sc.every + 1));
        EXPECT_GT(contact_effect(sc, lig), 0.05) << name << ": the contacts must act";
        const Gap gp = compare(run_conepen(sc, law, true), lig, sc.grains[0].radius);
        std::printf(
            "%s, %s: positions %.2g, velocities %.2g, angular velocities %.2g, cone "
            "force %.2g (bands %.2g, %.2g)\n",
            sc.name.c_str(), name.c_str(), gp.x, gp.v, gp.w, gp.f, tol_state, tol_force);
        EXPECT_LE(gp.x, tol_state) << name;
        EXPECT_LE(gp.v, tol_state) << name;
        EXPECT_LE(gp.w, tol_state) << name;
        EXPECT_LE(gp.f, tol_force) << name;
        // conepen's own tangential integration on the same input leaves the band wherever the
        // tangential spring rotates or sticks with its dashpot at the cap.
        if (sc.name == "oblique" || sc.name == "rolling_on_floor") {
            const Gap own = compare(run_conepen(sc, law, false), lig, sc.grains[0].radius);
            std::printf(
                "  conepen's own tangential integration: velocities %.2g, angular "
                "velocities %.2g\n",
                own.v, own.w);
            EXPECT_GT(std::max(own.v, own.w), 100 * tol_state) << name;
        }
    }
    fs::remove_all(root);
}

TEST(LiggghtsFewGrain, HeadOnImpactWithSpinMatchesToRoundOff) { run_both(head_on(), 0.0); }

TEST(LiggghtsFewGrain, ObliqueImpactWithSpinMatchesToRoundOff) { run_both(oblique(), 0.0); }

// The floor is the plane z = 0 and the grain's height is of the order of r: eps |x| / delta
// with |x| = r.
TEST(LiggghtsFewGrain, GrainRollingOnTheFloorMatchesToRoundOff) {
    const FewGrainScene sc = rolling_on_floor();
    run_both(sc, geometry_rounding(sc, 1e-3, 9.81, 1e-3));
}

TEST(LiggghtsFewGrain, GrainTwistingOnTheFloorMatchesToRoundOff) {
    const FewGrainScene sc = twisting_on_floor();
    run_both(sc, geometry_rounding(sc, 1e-3, 9.81, 1e-3));
}

// Without rolling resistance only: LIGGGHTS's epsd3 adds the step's rotation k_r w dt to the
// moment it applies in the setup evaluation, without storing it (src/rolling_model_epsd3.h:
// r_torque = history + dr_torque before the update_history test), while its tangential spring
// is left alone there; the moment of that one half kick then differs by k_r w dt, which gave
// gaps of 1e-5 in this scenario. conepen adds neither.
TEST(LiggghtsFewGrain, GrainStartingInContactMatchesToRoundOff) {
    const FewGrainScene sc = starting_in_contact();
    run_both(sc, geometry_rounding(sc, 1e-3, 9.81, 1e-3), {RollingLaw::none});
}

// The apex is 0.03 m from the origin and presses the grain with up to 0.05 N: eps_geom =
// 1.5 eps 0.06 m / delta(0.05 N), taken at the largest force the comparison scales by.
TEST(LiggghtsFewGrain, MovingConeMeetingAGrainMatchesToRoundOff) {
    const FewGrainScene sc = apex_on_grain(0.3e-3);
    run_both(sc, geometry_rounding_at(sc, 1e-3, 0.05, 0.06));
}

// The face is 0.06 m from the origin: eps_geom = 1.5 eps 0.06 m / delta.
TEST(LiggghtsFewGrain, GrainSlidingDownTheConesFaceMatchesWithinTheMeshRounding) {
    const FewGrainScene sc = sliding_on_cone();
    run_both(sc, geometry_rounding(sc, 1e-3, 9.81 * std::cos(kSlope), 0.06));
}

}  // namespace
}  // namespace conepen::testing
