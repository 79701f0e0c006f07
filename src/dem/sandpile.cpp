#include "dem/sandpile.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "core/constants.hpp"
#include "core/error.hpp"
#include "core/time_step.hpp"
#include "dem/integrator.hpp"
#include "dem/scene_setup.hpp"
#include "dem/sleep.hpp"

namespace conepen::dem {

namespace {

double d_max_of(const SandpileSpec& spec) {
    const auto d = spec.scaled_diameters();
    return *std::max_element(d.begin(), d.end());
}

[[noreturn]] void bad(const std::string& field, double value, const std::string& problem,
                      const std::string& allowed) {
    throw InputError({"", 0, "sandpile." + field}, fmt::format("{:g}", value), problem, allowed);
}

// The inlet: grains placed at random in a vertical cylinder above the axis, without overlap.
struct Inlet {
    double cx = 0, cy = 0, radius = 0, height = 0;
    std::mt19937_64 rng;
    std::discrete_distribution<int> pick;
    std::vector<double> diameters;

    // Highest top of a resting grain (speed below `slow`) within 2 inlet radii of the axis and
    // below `below`, the inlet's bottom: grains still in the inlet or in flight do not count.
    double pile_top(const System& s, double floor_top, double below, double slow) const {
        const Particles& p = s.particles;
        const Vec3 axis{cx, cy, 0};
        const double reach2 = 4 * radius * radius;
        double top = floor_top;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec3 d = s.box.delta(p.position[i], axis);
            if (d.x * d.x + d.y * d.y < reach2 && p.position[i].z < below &&
                norm2(p.velocity[i]) < slow * slow)
                top = std::max(top, p.position[i].z + p.radius[i]);
        }
        return top;
    }

    // Inserts up to `count` grains with the inlet bottom at z0, moving down at `speed`;
    // returns how many fitted.
    std::int64_t insert(System& s, std::int64_t count, double z0, double speed) {
        Particles& p = s.particles;
        const Vec3 axis{cx, cy, 0};
        const double d_max = *std::max_element(diameters.begin(), diameters.end());
        std::vector<std::pair<Vec3, double>> nearby;  // grains that could overlap a new one
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Vec3 d = s.box.delta(p.position[i], axis);
            if (p.position[i].z > z0 - d_max && d.x * d.x + d.y * d.y < std::pow(radius + d_max, 2))
                nearby.emplace_back(p.position[i], p.radius[i]);
        }
        std::uniform_real_distribution<double> u(0.0, 1.0);
        std::int64_t placed = 0;
        for (std::int64_t k = 0; k < count; ++k) {
            const double r = 0.5 * diameters[pick(rng)];
            bool ok = false;
            for (int attempt = 0; attempt < 20 && !ok; ++attempt) {
                const double rho = (radius - r) * std::sqrt(u(rng)), a = 2 * kPi * u(rng);
                Vec3 x{cx + rho * std::cos(a), cy + rho * std::sin(a),
                       z0 + r + (height - 2 * r) * u(rng)};
                s.box.wrap(x);
                ok = std::none_of(nearby.begin(), nearby.end(), [&](const auto& g) {
                    return norm2(s.box.delta(x, g.first)) < std::pow(r + g.second, 2);
                });
                if (ok) {
                    s.particles.add(r, s.materials.density, x, {0, 0, -speed});
                    nearby.emplace_back(x, r);
                    ++placed;
                }
            }
            if (!ok) break;  // the inlet is full; the rest waits for the next insertion
        }
        return placed;
    }
};

}  // namespace

std::vector<double> SandpileSpec::scaled_diameters() const {
    return conepen::scaled_diameters(material, grain_scale);
}

double SandpileSpec::mean_diameter() const { return conepen::mean_diameter(material, grain_scale); }

SandpileSpec sandpile_spec_for(const MaterialSpec& material, double grain_scale,
                               std::int64_t grains, double phi_min) {
    SandpileSpec spec;
    spec.material = material;
    spec.grain_scale = grain_scale;
    spec.grains = grains;
    const SandpileSceneSpec p = sandpile_defaults(material, grain_scale, grains, phi_min);
    spec.box_width = p.box_width;
    spec.inlet_radius = p.inlet_radius;
    spec.drop_height = p.drop_height;
    spec.pour_rate = p.pour_rate / std::sqrt(spec.mean_diameter() / kGravity);
    spec.kinetic_energy_per_grain = p.kinetic_energy_per_grain;
    return spec;
}

SandpileSpec sandpile_spec_for_scene(const Scene& sc, int threads) {
    CONEPEN_CHECK(sc.kind == "sandpile", "not a sandpile scene");
    SandpileSpec spec;
    spec.material = sc.material;
    spec.contact = sc.contact;
    spec.grain_scale = sc.bed.grain_scale;
    const SandpileSceneSpec& p = sc.sandpile;
    spec.grains = p.grains;
    spec.box_width = p.box_width;
    spec.inlet_radius = p.inlet_radius;
    spec.drop_height = p.drop_height;
    spec.pour_rate = p.pour_rate / std::sqrt(spec.mean_diameter() / kGravity);
    spec.kinetic_energy_per_grain = p.kinetic_energy_per_grain;
    spec.max_settle_time = p.max_settle_time;
    const auto d = spec.scaled_diameters();
    const double t_r = rayleigh_time(sc.material, 0.5 * *std::min_element(d.begin(), d.end()));
    spec.dt_rayleigh = resolved_dt(sc.numerics, t_r) / t_r;
    spec.skin = sc.numerics.skin;
    spec.seed = sc.numerics.seed;
    spec.threads = threads;
    spec.sleep = sc.numerics.sleep;
    spec.sleep_speed = sc.numerics.sleep_speed;
    spec.sleep_load = sc.numerics.sleep_load;
    return spec;
}

void validate(const SandpileSpec& spec) {
    const MaterialSpec& m = spec.material;
    CONEPEN_CHECK(!m.diameters.empty() && m.diameters.size() == m.number_ratio.size(),
                  "material size mix");
    if (!(spec.grain_scale > 0)) bad("grain_scale", spec.grain_scale, "must be positive", "> 0");
    if (spec.grains < 1)
        bad("grains", static_cast<double>(spec.grains), "no grain to pour", ">= 1");
    const double d_max = d_max_of(spec);
    if (!(spec.box_width >= 8 * d_max))
        bad("box_width", spec.box_width, "box narrower than 8 grain diameters",
            fmt::format(">= {:g} m", 8 * d_max));
    if (!(spec.inlet_radius >= d_max) || !(spec.inlet_radius <= 0.25 * spec.box_width))
        bad("inlet_radius", spec.inlet_radius, "inlet cannot hold a grain or exceeds the box",
            fmt::format("[{:g}, {:g}] m", d_max, 0.25 * spec.box_width));
    if (!(spec.drop_height >= 0))
        bad("drop_height", spec.drop_height, "must not be negative", ">= 0 m");
    if (!(spec.pour_rate > 0)) bad("pour_rate", spec.pour_rate, "must be positive", "> 0 /s");
    if (!(spec.dt_rayleigh > 0 && spec.dt_rayleigh <= kMaxDtOverRayleigh))
        bad("dt_rayleigh", spec.dt_rayleigh, "beyond the engine's stability limit",
            fmt::format("(0, {:g}]", kMaxDtOverRayleigh));
    if (!(spec.kinetic_energy_per_grain > 0))
        bad("kinetic_energy_per_grain", spec.kinetic_energy_per_grain, "must be positive", "> 0 J");
    if (!(spec.max_settle_time > 0))
        bad("max_settle_time", spec.max_settle_time, "must be positive", "> 0 s");
    if (!(spec.skin > 0 && spec.skin <= 1)) bad("skin", spec.skin, "out of range", "(0, 1]");
}

System sandpile_system(const SandpileSpec& spec) {
    validate(spec);
    const MaterialSpec& m = spec.material;
    System s;
    s.box.lx = s.box.ly = spec.box_width;
    s.box.periodic_x = s.box.periodic_y = true;
    s.box.floor = true;
    s.materials = materials_for(m, m.friction_grain_grain, m.rolling_chi, spec.contact);
    s.gravity = {0, 0, -kGravity};
    const auto d = spec.scaled_diameters();
    const double r_min = 0.5 * *std::min_element(d.begin(), d.end());
    s.dt = spec.dt_rayleigh * rayleigh_time(m, r_min);
    s.threads = spec.threads;
    s.sleep = {spec.sleep, spec.sleep_speed, spec.sleep_load};

    // The rough base: a square lattice of spacing d_max, sizes drawn from the mix.
    const double d_max = d_max_of(spec);
    const int n = std::max(1, static_cast<int>(spec.box_width / d_max));
    const double a = spec.box_width / n;
    std::mt19937_64 rng(spec.seed ^ 0x5a17d11eULL);
    std::discrete_distribution<int> pick(m.number_ratio.begin(), m.number_ratio.end());
    for (int iy = 0; iy < n; ++iy)
        for (int ix = 0; ix < n; ++ix)
            s.particles.add(0.5 * d[pick(rng)], m.density,
                            {(ix + 0.5) * a, (iy + 0.5) * a, 0.5 * d_max});
    // Room above the pile for the inlet: a cone of the poured volume at 80 deg is far taller
    // than any pile; grains above z_max are a run error.
    const double volume = static_cast<double>(spec.grains) *
                          conepen::mean_grain_volume(spec.material, spec.grain_scale) / 0.5;
    s.box.z_max = 4 * std::cbrt(3 * volume * std::pow(std::tan(1.4), 2) / kPi) + 20 * d_max;
    prepare_neighbors(s, spec.skin * spec.mean_diameter());
    ensure_sleep_arrays(s);  // grains added later extend them (Particles::add)
    return s;
}

SandpileProtocol sandpile_protocol(const SandpileSpec& spec, const System& s) {
    SandpileProtocol p;
    const double d_max = d_max_of(spec);
    p.dt = s.dt;
    p.centre_x = 0.5 * s.box.lx;
    p.centre_y = 0.5 * s.box.ly;
    double r_sum = 0;  // the grains present are the base, centres at d_max / 2
    for (double r : s.particles.radius) r_sum += r;
    p.base_z =
        0.5 * d_max + r_sum / static_cast<double>(std::max<std::size_t>(1, s.particles.size()));
    p.inlet_radius = spec.inlet_radius;
    p.inlet_height = 2 * d_max;
    // Grains enter as if they had fallen through the inlet's height from rest: the inlet then
    // passes far more than the default rate (at rest they would clog it at a few hundred /s).
    p.entry_speed = std::sqrt(2 * kGravity * p.inlet_height);
    p.drop_height = spec.drop_height;
    p.pour_rate = spec.pour_rate;
    // Insertions every ~1 ms: the inlet holds far more than the grains due in that time.
    p.insert_every = std::max<std::int64_t>(1, std::llround(1e-3 / s.dt));
    p.check_every = std::max<std::int64_t>(1, std::llround(0.002 / s.dt));
    p.slow = 0.1 * std::sqrt(kGravity * spec.mean_diameter());
    p.top_reach = 2 * spec.inlet_radius;
    // Never stop before the last grains have fallen from the inlet to the pile.
    p.min_settle_time = 2 * std::sqrt(2 * (spec.drop_height + 2 * d_max) / kGravity);
    p.z_limit = 0.9 * s.box.z_max;
    return p;
}

namespace {
std::string generator_text(const std::mt19937_64& g) {
    std::ostringstream out;
    out << g;
    return out.str();
}
std::mt19937_64 generator_from(const std::string& text) {
    std::mt19937_64 g;
    std::istringstream in(text);
    in >> g;
    if (!in)
        throw RuntimeFailure("sandpile: the saved state of the inlet's generator is unreadable");
    return g;
}
}  // namespace

SandpileReport pour_sandpile(System& s, const SandpileSpec& spec, const SandpileProgress& progress,
                             const SandpileCheck& at_chunk, const SandpileState* resume) {
    validate(spec);
    SandpileState st;
    SandpileReport& rep = st.report;
    const bool resumed_settling = resume && resume->settling;
    // base_z and the axis as the state has them, the constants as the spec and the system give
    // them (the same for a resumed pour: the system is restored to the base it poured on).
    const SandpileProtocol pr = sandpile_protocol(spec, s);
    if (resume) {
        st = *resume;
    } else {
        rep.base_grains = static_cast<std::int64_t>(s.particles.size());
        // The grains present are the rough base, held still for the whole pour (sandpile.hpp).
        for (std::size_t i = 0; i < s.particles.size(); ++i) s.particles.freeze(i);
        rep.dt = s.dt;
        rep.centre_x = pr.centre_x;
        rep.centre_y = pr.centre_y;
        rep.base_z = pr.base_z;
        st.pour_start = s.time;
        st.inlet_z = rep.base_z + spec.drop_height;
    }

    const auto d = spec.scaled_diameters();
    Inlet inlet{rep.centre_x,
                rep.centre_y,
                spec.inlet_radius,
                pr.inlet_height,
                resume ? generator_from(resume->inlet_rng) : std::mt19937_64(spec.seed),
                std::discrete_distribution<int>(spec.material.number_ratio.begin(),
                                                spec.material.number_ratio.end()),
                d};
    if (!resume) initialize(s);
    auto chunk_done = [&] {
        if (!at_chunk) return;
        st.inlet_rng = generator_text(inlet.rng);
        at_chunk(st);
    };

    auto poured = [&] { return static_cast<std::int64_t>(s.particles.size()) - rep.base_grains; };
    auto ke_per_poured = [&] {
        return kinetic_energy(s) / static_cast<double>(std::max<std::int64_t>(1, poured()));
    };
    // The grains the steps move: the poured ones, less those asleep (counted at each check).
    std::int64_t asleep = s.sleep.enabled ? asleep_count(s) : 0;
    auto run_steps = [&](std::int64_t n) {
        advance(s, n);  // one parallel region for the n steps
        rep.steps += n;
        rep.moving_particle_steps += n * (poured() - asleep);
        if (s.sleep.enabled) {
            asleep = fall_asleep(s, static_cast<double>(n) * s.dt);
            ++rep.sleep_checks;
            rep.asleep_share_sum += static_cast<double>(asleep) /
                                    static_cast<double>(std::max<std::int64_t>(1, poured()));
        }
    };
    const auto insert_every = pr.insert_every;
    const auto report_every = std::max<std::int64_t>(1, std::llround(0.05 / s.dt));
    const double t0 = st.pour_start;
    const double slow = pr.slow;                // [m/s]
    double& z0 = st.inlet_z;                    // inlet bottom, rises with the pile [m]
    const double entry_speed = pr.entry_speed;  // [m/s]
    while (!st.settling && poured() < spec.grains) {
        const double t = s.time - t0;
        const auto due = std::min<std::int64_t>(
            spec.grains, static_cast<std::int64_t>(std::floor(spec.pour_rate * t)) + 1);
        if (due > poured()) {
            z0 = std::max(z0, inlet.pile_top(s, rep.base_z, z0, slow) + spec.drop_height);
            inlet.insert(s, due - poured(), z0, entry_speed);
            if (z0 + inlet.height > pr.z_limit)
                throw RuntimeFailure(
                    fmt::format("sandpile: the pile reached z = {:.4g} m, near the box top", z0));
        }
        run_steps(insert_every);
        if (progress && rep.steps % report_every < insert_every)
            progress("pouring", s.time - t0, poured(), ke_per_poured());
        chunk_done();
    }
    if (!st.settling) {
        rep.pour_time = s.time - t0;
        rep.poured = poured();
        st.settling = true;
        st.settle_start = s.time;
    }

    // Relax: never stop before the last grains have fallen from the inlet to the pile. A
    // resumed relaxation first takes the convergence test of the check it stopped at.
    const double t1 = st.settle_start;
    const auto check_every = pr.check_every;
    bool checked = resumed_settling;
    while (checked || s.time - t1 < spec.max_settle_time) {
        if (!checked) {
            run_steps(check_every);
            rep.kinetic_energy_per_grain = ke_per_poured();
            if (progress && rep.steps % report_every < check_every)
                progress("settling", s.time - t1, poured(), rep.kinetic_energy_per_grain);
            chunk_done();
        }
        checked = false;
        if (s.time - t1 >= pr.min_settle_time &&
            rep.kinetic_energy_per_grain < spec.kinetic_energy_per_grain) {
            rep.settled = true;
            break;
        }
    }
    rep.settle_time = s.time - t1;
    const Vec3 axis{rep.centre_x, rep.centre_y, 0};
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        if (s.particles.id[i] < rep.base_grains) continue;
        const Vec3 dd = s.box.delta(s.particles.position[i], axis);
        rep.max_toe_radius = std::max(rep.max_toe_radius, std::hypot(dd.x, dd.y));
    }
    return rep;
}

PileGrains pile_grains(const System& s, const SandpileReport& report) {
    PileGrains out;
    const Particles& p = s.particles;
    out.positions.reserve(3 * p.size());
    out.radii.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
        if (p.id[i] < report.base_grains) continue;
        out.positions.insert(out.positions.end(),
                             {p.position[i].x, p.position[i].y, p.position[i].z});
        out.radii.push_back(p.radius[i]);
    }
    return out;
}

}  // namespace conepen::dem
