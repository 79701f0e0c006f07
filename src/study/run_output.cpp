#include "study/run_output.hpp"

#include "core/machine_info.hpp"
#include "core/version.hpp"

namespace conepen::study {

ScalarTable scene_scalars(const Scene& sc, double dt, double rayleigh_time) {
    const MaterialSpec& m = sc.material;
    ScalarTable t;
    auto put = [&t](const std::string& k, double v, const char* u) { t[k] = {v, u}; };
    put("material/density", m.density, "kg/m^3");
    put("material/youngs_modulus", m.youngs_modulus, "Pa");
    put("material/poisson_ratio", m.poisson_ratio, "1");
    put("material/restitution", m.restitution, "1");
    put("material/friction_grain_grain", m.friction_grain_grain, "1");
    put("material/friction_object_grain", m.friction_object_grain, "1");
    put("material/rolling_chi", m.rolling_chi, "1");
    if (m.repose_angle_paper) put("material/repose_angle_paper", *m.repose_angle_paper, "rad");
    if (m.K_phi_paper) put("material/K_phi_paper", *m.K_phi_paper, "1");
    const auto d = sc.scaled_diameters();
    for (std::size_t k = 0; k < d.size(); ++k) {
        put("material/diameter_" + std::to_string(k), d[k], "m");
        put("material/number_ratio_" + std::to_string(k), m.number_ratio[k], "1");
    }
    put("bed/width", sc.bed.width, "m");
    put("bed/depth", sc.bed.depth, "m");
    put("bed/height", sc.bed.height, "m");
    put("bed/packing_fraction_target", sc.bed.packing_fraction, "1");
    put("bed/grain_scale", sc.bed.grain_scale, "1");
    put("bed/preparation_friction", sc.bed.preparation.friction, "1");
    if (sc.kind == "penetration") {
        put("intruder/half_angle", sc.intruder.shape.half_angle, "rad");
        put("intruder/radius", sc.intruder.shape.radius, "m");
        put("intruder/shaft_height", sc.intruder.shape.shaft_height, "m");
        put("intruder/speed", sc.intruder.speed, "m/s");
        put("intruder/final_depth", sc.intruder.final_depth(), "m");
    }
    put("numerics/dt", dt, "s");
    put("numerics/rayleigh_time", rayleigh_time, "s");
    put("numerics/skin", sc.numerics.skin, "1");
    put("numerics/max_overlap", sc.numerics.max_overlap, "1");
    put("numerics/freeze_beyond", sc.numerics.freeze_beyond, "1");
    put("numerics/freeze_release", sc.numerics.freeze_release, "1");
    put("numerics/sleep", sc.numerics.sleep ? 1.0 : 0.0, "1");
    put("numerics/sleep_speed", sc.numerics.sleep_speed, "m/s");
    put("numerics/sleep_load", sc.numerics.sleep_load, "1");
    t["numerics/force_every"] = count_entry(sc.numerics.force_every);
    t["numerics/seed"] = count_entry(static_cast<std::int64_t>(sc.numerics.seed));
    return t;
}

ScalarTable bed_scalars(const dem::BedReport& b) {
    return {{"grains", count_entry(static_cast<std::int64_t>(b.grains))},
            {"mean_diameter", {b.mean_diameter, "m"}},
            {"surface_z", {b.surface_z, "m"}},
            {"psi_bulk", {b.psi_bulk, "1"}},
            {"axis_x", {b.axis_x, "m"}},
            {"axis_y", {b.axis_y, "m"}},
            {"preparation_time", {b.preparation.time, "s"}},
            {"relaxation_time", {b.relaxation.time, "s"}},
            {"kinetic_energy_per_grain", {b.relaxation.kinetic_energy_per_grain, "J"}}};
}

Frame frame_of(const dem::System& s, double surface_z, const OutputSpec& out) {
    Frame f = frame_of(s, surface_z);
    if (!out.stores("position")) f.position.clear();
    if (!out.stores("velocity")) f.velocity.clear();
    if (!out.stores("angular_velocity")) f.angular_velocity.clear();
    return f;
}

Frame frame_of(const dem::System& s, double surface_z) {
    const dem::Particles& p = s.particles;
    const std::size_t n = p.size();
    Frame f;
    f.step = s.step;
    f.time = s.time;
    f.tip_z = s.cone.active ? s.cone.tip_z : std::nan("");
    f.tip_depth = s.cone.active ? surface_z - s.cone.tip_z : std::nan("");
    // Stored in id order, so frames of one run line up grain by grain.
    f.id.resize(n);
    f.radius.resize(n);
    f.position.resize(3 * n);
    f.velocity.resize(3 * n);
    f.angular_velocity.resize(3 * n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto k = static_cast<std::size_t>(p.id[i]);
        f.id[k] = p.id[i];
        f.radius[k] = p.radius[i];
        const dem::Vec3* v[3] = {&p.position[i], &p.velocity[i], &p.omega[i]};
        std::vector<double>* out[3] = {&f.position, &f.velocity, &f.angular_velocity};
        for (int a = 0; a < 3; ++a) {
            (*out[a])[3 * k] = v[a]->x;
            (*out[a])[3 * k + 1] = v[a]->y;
            (*out[a])[3 * k + 2] = v[a]->z;
        }
    }
    return f;
}

Provenance provenance_now(int threads, double wall_s) {
    Provenance p;
    p.conepen_version = kVersion;
    p.git_commit = kGitCommit;
    p.compiler = kCompiler;
    p.host = host_name();
    if (const std::string cpu = cpu_model(); !cpu.empty()) p.host += " (" + cpu + ")";
    p.threads = threads;
    p.wall_s = wall_s;
    return p;
}

}  // namespace conepen::study
