// A few grains, a floor and an optional static cone, written once as a LIGGGHTS 3.8 deck and
// once as a conepen System, so that both engines integrate the same initial state under the
// same contact laws (tests/scenario/liggghts_few_grain_test.cpp).
//
// The deck creates each grain with `create_atoms single` and `set atom` (diameter, density,
// velocity, angular velocity), uses the contact model conepen's LawChoice names (hertz,
// tangential history, with or without `rolling_friction epsd3 torsionTorque on`), dumps every
// grain's state with 17 significant digits and prints the cone force (the grains' force on
// the mesh, f_cone[1..3], 15 digits). The cone is an STL mesh of the analytic cone: its facets
// are the tangent planes of the analytic cone along the generators at the facet centres (a
// circumscribed pyramid), so a grain whose centre stays in the vertical plane through a facet
// centre sees the same surface in both engines.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/constants.hpp"
#include "dem/contact/pair_material.hpp"
#include "dem/integrator.hpp"
#include "dem/system.hpp"
#include "dem/vec3.hpp"
#include "io/cone_stl.hpp"

namespace conepen::testing {

struct FewGrain {
    double radius;          // [m]
    dem::Vec3 x, v, omega;  // [m], [m/s], [rad/s]
};

struct FewGrainMaterial {
    double E = 5e7, nu = 0.3, e = 0.5, rho = 2500;  // [Pa], [-], [-], [kg/m^3]
    double mu_gg = 0.4, mu_og = 0.3, chi = 0.4;     // [-]
};

struct FewGrainCone {
    bool present = false;
    double half_angle = 0.0, radius = 0.0, shaft = 0.0;  // Theta [rad], R, S [m]
    double axis_x = 0.0, axis_y = 0.0, tip_z = 0.0;      // apex [m]
    double speed = 0.0;                                  // downward [m/s]
    int facets = 64;
};

struct FewGrainScene {
    std::string name;
    std::vector<FewGrain> grains;
    FewGrainMaterial material;
    FewGrainCone cone;
    dem::Vec3 gravity;       // [m/s^2]
    double box = 0.06;       // periodic x, y and the height [m]
    double dt = 2e-6;        // [s]
    std::int64_t steps = 0;  // steps to run
    int every = 100;         // dump every this many steps
};

// One recorded state: every grain (in id order) after `step` steps.
struct FewGrainFrame {
    std::int64_t step = 0;
    std::vector<dem::Vec3> x, v, omega;
    dem::Vec3 cone_force;  // [N]
};

// conepen's laws for the scene: rolling law (none or epsd3) and, with liggghts_tangential,
// LIGGGHTS's tangential integration, as the deck runs them (few_grain_materials); conepen's run
// (the frames at steps 0, every, 2 every, ..., steps); the deck (in.deck, cone.stl) written into a
// folder, run there by `liggghts -in in.deck` (screen output in screen.txt), and its traj.txt and
// cone.txt read back as frames.
namespace detail {

using dem::Vec3;

inline std::string g(double v) { return fmt::format("{:.17g}", v); }

inline dem::PairMaterial row(const FewGrainMaterial& m, double mu, dem::RollingLaw rolling,
                             dem::ContactKind kind, bool liggghts_tangential) {
    const dem::LawChoice laws{rolling == dem::RollingLaw::none ? dem::RollingLaw::jiang : rolling,
                              liggghts_tangential};
    const double chi = rolling == dem::RollingLaw::none ? 0.0 : m.chi;
    return dem::make_pair_material(m.E, m.nu, m.E, m.nu, m.e, mu, chi, laws, kind);
}

// The facets of the circumscribed pyramid: the analytic cone's tangent planes along the
// generators at azimuths (k + 1/2) 2 pi / n. Its vertices lie on the generators of a cone of
// radius R / cos(pi / n) at the same height, which make_cone_mesh builds (vertex k at
// azimuth 2 pi k / n, so facet k's centre is at (k + 1/2) 2 pi / n).
inline TriangleMesh circumscribed_cone(const FewGrainCone& c) {
    const double h = c.radius / std::tan(c.half_angle);
    const double grow = 1.0 / std::cos(kPi / c.facets);
    ConeMeshSpec spec;
    spec.apex = {c.axis_x, c.axis_y, c.tip_z};
    spec.shape.radius = c.radius * grow;
    spec.shape.half_angle = std::atan(spec.shape.radius / h);
    spec.shape.shaft_height = c.shaft;
    spec.facets = c.facets;
    return make_cone_mesh(spec);
}

inline std::string material_fixes(const FewGrainMaterial& m, dem::RollingLaw rolling) {
    const auto pair = [](double gg, double go) {
        return fmt::format("peratomtypepair 2 {0} {1} {1} {1}", g(gg), g(go));
    };
    std::string s;
    s += fmt::format("fix m_E all property/global youngsModulus peratomtype {0} {0}\n", g(m.E));
    s += fmt::format("fix m_nu all property/global poissonsRatio peratomtype {0} {0}\n", g(m.nu));
    s += fmt::format("fix m_e all property/global coefficientRestitution {}\n", pair(m.e, m.e));
    s += fmt::format("fix m_mu all property/global coefficientFriction {}\n",
                     pair(m.mu_gg, m.mu_og));
    if (rolling == dem::RollingLaw::epsd3) {
        // The coefficients conepen derives from chi (dem/contact/epsd3_rolling.hpp).
        const auto gg =
            dem::epsd3_params_for_jiang(m.e, m.chi, dem::kInertiaFactorEqualSpheres, true);
        const auto go = dem::epsd3_params_for_jiang(m.e, m.chi, dem::kInertiaFactorWall, false);
        s += fmt::format("fix m_rmu all property/global coefficientRollingFriction {}\n",
                         pair(gg.rolling_friction, go.rolling_friction));
        s += fmt::format("fix m_eta all property/global coefficientRollingViscousDamping {}\n",
                         pair(gg.damping, go.damping));
        s += fmt::format("fix m_c all property/global rollingStiffness scalar {}\n",
                         g(gg.stiffness));
    }
    return s;
}

}  // namespace detail

using dem::Vec3;
using detail::g;

inline dem::Materials few_grain_materials(const FewGrainScene& sc, dem::RollingLaw rolling,
                                          bool liggghts_tangential) {
    const FewGrainMaterial& m = sc.material;
    dem::Materials out;
    out.grain = detail::row(m, m.mu_gg, rolling, dem::ContactKind::grain_pair, liggghts_tangential);
    out.floor = detail::row(m, m.mu_gg, rolling, dem::ContactKind::floor, liggghts_tangential);
    out.cone = detail::row(m, m.mu_og, rolling, dem::ContactKind::cone, liggghts_tangential);
    out.density = m.rho;
    return out;
}

inline std::vector<FewGrainFrame> run_conepen(const FewGrainScene& sc, dem::RollingLaw rolling,
                                              bool liggghts_tangential) {
    dem::System s;
    s.box.lx = s.box.ly = sc.box;
    s.box.z_max = sc.box;
    s.materials = few_grain_materials(sc, rolling, liggghts_tangential);
    s.gravity = sc.gravity;
    s.dt = sc.dt;
    for (const FewGrain& gr : sc.grains) {
        const std::size_t i = s.particles.add(gr.radius, sc.material.rho, gr.x, gr.v);
        s.particles.omega[i] = gr.omega;
    }
    if (sc.cone.present) {
        s.cone.active = true;
        s.cone.shape.half_angle = sc.cone.half_angle;
        s.cone.shape.radius = sc.cone.radius;
        s.cone.shape.shaft_height = sc.cone.shaft;
        s.cone.axis_x = sc.cone.axis_x;
        s.cone.axis_y = sc.cone.axis_y;
        s.cone.tip_z = sc.cone.tip_z;
        s.cone.velocity = {0, 0, -sc.cone.speed};
    }
    dem::initialize(s);
    std::vector<FewGrainFrame> frames;
    const auto record = [&] {
        FewGrainFrame f;
        f.step = s.step;
        f.cone_force = s.last.cone_force;
        for (std::size_t id = 0; id < s.particles.size(); ++id) {
            std::size_t i = 0;
            while (s.particles.id[i] != static_cast<std::int32_t>(id)) ++i;
            f.x.push_back(s.particles.position[i]);
            f.v.push_back(s.particles.velocity[i]);
            f.omega.push_back(s.particles.omega[i]);
        }
        frames.push_back(f);
    };
    record();
    while (s.step < sc.steps) {
        dem::advance(s, sc.every);
        record();
    }
    return frames;
}

inline void write_liggghts_deck(const FewGrainScene& sc, dem::RollingLaw rolling,
                                const std::string& dir) {
    const bool rolls = rolling == dem::RollingLaw::epsd3;
    const std::string model =
        fmt::format("model hertz tangential history{}", rolls ? " rolling_friction epsd3" : "");
    std::string s = fmt::format("# {}: a few-grain scenario written by conepen's tests\n", sc.name);
    s += "atom_style granular\natom_modify map array\nboundary p p f\nnewton off\n"
         "communicate single vel yes\nunits si\n";
    s += fmt::format("region domain block 0 {0} 0 {0} 0 {0} units box\ncreate_box 2 domain\n",
                     g(sc.box));
    s += "neighbor 0.0005 bin\nneigh_modify delay 0\n";
    s += detail::material_fixes(sc.material, rolling);
    s += fmt::format("pair_style gran {}{}\npair_coeff * *\n", model,
                     rolls ? " torsionTorque on" : "");
    s += fmt::format("timestep {}\n", g(sc.dt));
    s += fmt::format("fix floor all wall/gran {} primitive type 1 zplane 0.0\n", model);
    for (std::size_t k = 0; k < sc.grains.size(); ++k) {
        const FewGrain& gr = sc.grains[k];
        s += fmt::format("create_atoms 1 single {} {} {} units box\n", g(gr.x.x), g(gr.x.y),
                         g(gr.x.z));
        s += fmt::format(
            "set atom {} diameter {} density {} vx {} vy {} vz {} omegax {} omegay {} "
            "omegaz {}\n",
            k + 1, g(2 * gr.radius), g(sc.material.rho), g(gr.v.x), g(gr.v.y), g(gr.v.z),
            g(gr.omega.x), g(gr.omega.y), g(gr.omega.z));
    }
    s += "fix integrate all nve/sphere\n";
    const double gmag = norm(sc.gravity);
    if (gmag > 0)
        s += fmt::format("fix gravity all gravity {} vector {} {} {}\n", g(gmag),
                         g(sc.gravity.x / gmag), g(sc.gravity.y / gmag), g(sc.gravity.z / gmag));
    if (sc.cone.present) {
        write_stl(detail::circumscribed_cone(sc.cone), dir + "/cone.stl", StlFormat::ascii);
        s += "fix cone all mesh/surface/stress file cone.stl type 2\n";
        s += fmt::format("fix cone_wall all wall/gran {} mesh n_meshes 1 meshes cone\n", model);
        if (sc.cone.speed > 0)
            s += fmt::format("fix cone_move all move/mesh mesh cone linear 0 0 {}\n",
                             g(-sc.cone.speed));
        s += "variable fx equal f_cone[1]\nvariable fy equal f_cone[2]\n"
             "variable fz equal f_cone[3]\n";
    } else {
        s += "variable fx equal 0\nvariable fy equal 0\nvariable fz equal 0\n";
    }
    s += fmt::format("fix out all print {} \"${{fx}} ${{fy}} ${{fz}}\" file cone.txt screen no\n",
                     sc.every);
    std::string fmt_cols = "%d";
    for (int c = 0; c < 9; ++c) fmt_cols += " %.17g";
    s += fmt::format(
        "dump traj all custom {} traj.txt id x y z vx vy vz omegax omegay omegaz\n"
        "dump_modify traj sort id format \"{}\"\n",
        sc.every, fmt_cols);
    s += fmt::format("run {}\n", sc.steps);
    std::ofstream(dir + "/in.deck") << s;
}

inline int run_liggghts(const std::string& dir) {
    const std::string cmd = fmt::format("cd '{}' && liggghts -in in.deck > screen.txt 2>&1", dir);
    return std::system(cmd.c_str());
}

inline std::vector<FewGrainFrame> read_liggghts_frames(const FewGrainScene& sc,
                                                       const std::string& dir) {
    std::ifstream traj(dir + "/traj.txt");
    if (!traj) throw std::runtime_error("no " + dir + "/traj.txt");
    std::vector<FewGrainFrame> frames;
    std::string line;
    while (std::getline(traj, line)) {
        if (line.rfind("ITEM: TIMESTEP", 0) != 0) continue;
        FewGrainFrame f;
        traj >> f.step;
        std::size_t n = 0;
        std::getline(traj, line);
        std::getline(traj, line);  // ITEM: NUMBER OF ATOMS
        traj >> n;
        std::getline(traj, line);
        for (int k = 0; k < 5; ++k) std::getline(traj, line);  // box bounds, ATOMS header
        for (std::size_t a = 0; a < n; ++a) {
            int id = 0;
            Vec3 x, v, w;
            traj >> id >> x.x >> x.y >> x.z >> v.x >> v.y >> v.z >> w.x >> w.y >> w.z;
            f.x.push_back(x);
            f.v.push_back(v);
            f.omega.push_back(w);
        }
        frames.push_back(f);
    }
    // fix print writes from step `every` on (after each run step that is a multiple of it).
    std::ifstream cone(dir + "/cone.txt");
    std::vector<Vec3> forces;
    while (std::getline(cone, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::istringstream in(line);
        Vec3 fc;
        in >> fc.x >> fc.y >> fc.z;
        forces.push_back(fc);
    }
    for (FewGrainFrame& f : frames) {
        const auto k = static_cast<std::size_t>(f.step / sc.every);
        if (f.step > 0 && k - 1 < forces.size()) f.cone_force = forces[k - 1];
    }
    return frames;
}

}  // namespace conepen::testing
