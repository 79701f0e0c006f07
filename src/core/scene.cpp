#include "core/scene.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numeric>
#include <sstream>

#include "core/config.hpp"
#include "core/constants.hpp"
#include "core/time_step.hpp"

namespace conepen {

bool OutputSpec::stores(const std::string& field) const {
    return std::find(fields.begin(), fields.end(), field) != fields.end();
}

double IntruderSpec::final_depth() const {
    return stop_depth.value_or(shape.base_burial_depth() + margin);
}

std::vector<double> scaled_diameters(const MaterialSpec& m, double grain_scale) {
    std::vector<double> d = m.diameters;
    for (double& x : d) x *= grain_scale;
    return d;
}

double mean_diameter(const MaterialSpec& m, double grain_scale) {
    const std::vector<double> d = scaled_diameters(m, grain_scale);
    double sum = 0, weight = 0;
    for (std::size_t k = 0; k < d.size(); ++k) {
        sum += m.number_ratio[k] * d[k];
        weight += m.number_ratio[k];
    }
    return sum / weight;
}

double mean_grain_volume(const MaterialSpec& m, double grain_scale) {
    const std::vector<double> d = scaled_diameters(m, grain_scale);
    double sum = 0, weight = 0;
    for (std::size_t k = 0; k < d.size(); ++k) {
        sum += m.number_ratio[k] * kPi / 6.0 * d[k] * d[k] * d[k];
        weight += m.number_ratio[k];
    }
    return sum / weight;
}

std::vector<double> Scene::scaled_diameters() const {
    return conepen::scaled_diameters(material, bed.grain_scale);
}

double Scene::mean_diameter() const { return conepen::mean_diameter(material, bed.grain_scale); }

std::array<double, 2> Scene::cone_axis() const {
    return intruder.axis.value_or(std::array<double, 2>{0.5 * bed.width, 0.5 * bed.depth});
}

std::vector<double> window_frame_depths(const Scene& sc, double final_depth) {
    const int n = sc.outputs.window_frames;
    const double travel = sc.outputs.window_travel > 0
                              ? sc.outputs.window_travel
                              : kWindowTravelDiameters * sc.mean_diameter();
    std::vector<double> depths;
    for (int k = n - 1; k >= 0; --k) {
        const double z = n > 1 ? final_depth - travel * k / (n - 1) : final_depth;
        if (z > 0) depths.push_back(z);
    }
    return depths;
}

namespace {}  // namespace

SandpileSceneSpec sandpile_defaults(const MaterialSpec& material, double grain_scale,
                                    std::int64_t grains, double phi_min) {
    SandpileSceneSpec p;
    p.grains = grains;
    p.phi_min = phi_min;
    const double d = mean_diameter(material, grain_scale);                 // [m]
    const double v = mean_grain_volume(material, grain_scale);             // [m^3]
    const double volume = static_cast<double>(grains) * v / 0.6;           // pile bulk [m^3]
    const double toe = std::cbrt(3 * volume / (kPi * std::tan(phi_min)));  // [m]
    p.box_width = 3 * toe;
    p.inlet_radius = 3 * d;
    p.drop_height = 2 * d;
    p.kinetic_energy_per_grain = 1e-4 * material.density * v * kGravity * d;
    return p;
}

MaterialSpec material_from_table(const ConfigTable& t) {
    MaterialSpec m;
    m.name = t.string_or("name", "unnamed");
    const auto n_sizes = [&] {
        return t.quantity_array("diameters", dim::length, Range::positive(), 1, 16).size();
    }();
    m.diameters = t.quantity_array("diameters", dim::length, Range::positive(), 1, 16);
    m.number_ratio = t.optional_quantity_array("number_ratio", dim::none, Range::non_negative(),
                                               n_sizes, n_sizes)
                         .value_or(std::vector<double>(n_sizes, 1.0));
    const double sum = std::accumulate(m.number_ratio.begin(), m.number_ratio.end(), 0.0);
    if (!(sum > 0.0))
        throw t.error("number_ratio", "the ratios must sum to a positive number",
                      "non-negative numbers with a positive sum");
    if (!std::isfinite(sum))
        throw t.error("number_ratio", "the ratios sum to more than the largest double",
                      "non-negative numbers with a finite sum");
    for (double& r : m.number_ratio) r /= sum;
    m.density = t.quantity("density", dim::density, Range::positive());
    m.youngs_modulus = t.quantity("youngs_modulus", dim::pressure, Range::positive());
    m.poisson_ratio = t.quantity("poisson_ratio", dim::none, Range::right_open(0.0, 0.5));
    m.restitution = t.quantity("restitution", dim::none, Range::left_open(0.0, 1.0));
    m.friction_grain_grain = t.quantity("friction_grain_grain", dim::none, Range::non_negative());
    m.friction_object_grain = t.quantity("friction_object_grain", dim::none, Range::non_negative());
    m.rolling_chi = t.quantity_or("rolling_chi", dim::none, Range::non_negative(), 0.0);
    m.object_density = t.quantity_or("object_density", dim::density, Range::positive(), 2700.0);
    m.K_phi_override = t.optional_quantity("K_phi_override", dim::none, Range::positive());
    if (auto paper = t.optional_table("paper")) {
        m.repose_angle_paper =
            paper->optional_quantity("repose_angle", dim::angle, Range::open(0.0, kPi / 2));
        m.K_phi_paper = paper->optional_quantity("K_phi", dim::none, Range::positive());
        paper->optional_quantity("dt", dim::time, Range::positive());  // documented, not used
        paper->string_or("source", "");
        paper->reject_unknown();
    }
    t.string_or("description", "");
    t.reject_unknown();
    return m;
}

IntruderSpec intruder_from_table(const ConfigTable& t) {
    IntruderSpec c;
    c.name = t.string_or("name", "cone");
    c.shape.half_angle = t.quantity("half_angle", dim::angle, Range::open(0.0, kPi / 2));
    c.shape.radius = t.quantity("radius", dim::length, Range::positive());
    c.shape.shaft_height = t.quantity_or("shaft_height", dim::length, Range::non_negative(), 0.0);
    c.speed = t.quantity_or("speed", dim::speed, Range::positive(), 0.05);
    c.start_gap = t.quantity_or("start_gap", dim::length, Range::non_negative(), 0.0);
    c.margin = t.quantity_or("margin", dim::length, Range::non_negative(), 0.0);
    c.stop_depth = t.optional_quantity("stop_depth", dim::length, Range::positive());
    if (t.has("axis")) {
        const auto a = t.quantity_array("axis", dim::length, Range::non_negative(), 2, 2);
        c.axis = std::array<double, 2>{a[0], a[1]};
    }
    if (c.stop_depth && t.has("margin"))
        throw t.error("margin", "contradictory settings: both stop_depth and margin are given",
                      "either stop_depth or margin");
    t.string_or("description", "");
    t.reject_unknown();
    return c;
}

namespace {

BedSpec bed_from_table(const ConfigTable& t) {
    BedSpec b;
    b.width = t.quantity("width", dim::length, Range::positive());
    b.depth = t.quantity_or("depth", dim::length, Range::positive(), b.width);
    b.height = t.quantity("height", dim::length, Range::positive());
    b.packing_fraction =
        t.quantity_or("packing_fraction", dim::none, Range::open(0.0, 0.74048), 0.60);
    b.grain_scale = t.quantity_or("grain_scale", dim::none, Range::closed(0.1, 100.0), 1.0);
    for (const char* key : {"periodic_x", "periodic_y"})
        if (t.has(key) && !t.boolean_or(key, true))
            throw t.error(key, "the engine has no side walls: the box is periodic in x and y",
                          "true");
    b.grains = t.path_or_empty("grains");
    if (auto p = t.optional_table("preparation")) {
        b.preparation.friction =
            p->quantity_or("friction", dim::none, Range::non_negative(), b.preparation.friction);
        b.preparation.rolling_chi =
            p->quantity_or("rolling_chi", dim::none, Range::non_negative(), 0.0);
        b.preparation.kinetic_energy_per_grain =
            p->quantity_or("kinetic_energy_per_grain", dim::energy, Range::positive(),
                           b.preparation.kinetic_energy_per_grain);
        b.preparation.max_time =
            p->quantity_or("max_time", dim::time, Range::positive(), b.preparation.max_time);
        if (p->has("tiles")) {
            const auto k = p->quantity_array("tiles", dim::none, Range::closed(1.0, 64.0), 2, 2);
            if (k[0] != std::floor(k[0]) || k[1] != std::floor(k[1]))
                throw p->error("tiles", "a bed is made of whole tiles",
                               "two whole numbers 1 .. 64: [tiles in x, tiles in y]");
            b.preparation.tiles_x = static_cast<int>(k[0]);
            b.preparation.tiles_y = static_cast<int>(k[1]);
        }
        p->reject_unknown();
    }
    t.reject_unknown();
    return b;
}

NumericsSpec numerics_from_table(const ConfigTable& t) {
    NumericsSpec n;
    n.dt = t.optional_quantity("dt", dim::time, Range::positive());
    n.dt_rayleigh = t.optional_quantity("dt_rayleigh", dim::none, Range::positive());
    if (n.dt && n.dt_rayleigh)
        throw t.error("dt_rayleigh", "contradictory settings: both dt and dt_rayleigh are given",
                      "either dt [s] or dt_rayleigh [fraction of the Rayleigh time]");
    n.threads = static_cast<int>(t.integer_or("threads", 0, 1024, 0));
    n.seed = static_cast<std::uint64_t>(t.integer_or("seed", 0, INT64_MAX, 1));
    n.force_every = static_cast<int>(t.integer_or("force_every", 1, 1000000, 25));
    n.skin = t.quantity_or("skin", dim::none, Range::left_open(0.0, 2.0), 0.25);
    n.max_overlap = t.quantity_or("max_overlap", dim::none, Range::left_open(0.0, 0.25), 0.05);
    n.freeze_beyond = t.quantity_or("freeze_beyond", dim::none, Range::closed(0.0, 100.0), 0.0);
    n.freeze_release = t.quantity_or("freeze_release", dim::none, Range::closed(0.0, 1e6), 0.0);
    if (n.freeze_beyond > 0 && n.freeze_beyond < 1)
        throw t.error("freeze_beyond", "the active zone would not hold the cone itself",
                      "0 (no freezing) or 1 .. 100 (x R)");
    n.sleep = t.boolean_or("sleep", false);
    n.sleep_speed = t.quantity_or("sleep_speed", dim::speed, Range::left_open(0.0, 1.0), 0.5e-3);
    n.sleep_load = t.quantity_or("sleep_load", dim::none, Range::left_open(0.0, 10.0), 1.0);
    if (n.sleep && n.freeze_beyond > 0)
        throw t.error("sleep", "sleeping grains and far-field freezing both hold grains still",
                      "one of them: sleep = false, or freeze_beyond = 0");
    t.reject_unknown();
    return n;
}

// [bed] of a sandpile scene: grain_scale only.
double sandpile_grain_scale(const ConfigTable& t) {
    for (const char* key : {"width", "depth", "height", "packing_fraction", "preparation",
                            "periodic_x", "periodic_y"})
        if (t.has(key))
            throw t.error(key,
                          "kind = \"sandpile\" has no packed bed: its box is sized by "
                          "[sandpile]",
                          "only grain_scale in [bed] (box_width, grains in [sandpile])");
    const double g = t.quantity_or("grain_scale", dim::none, Range::closed(0.1, 100.0), 1.0);
    t.reject_unknown();
    return g;
}

SandpileSceneSpec sandpile_from_table(const ConfigTable& t, const MaterialSpec& m,
                                      double grain_scale) {
    const auto grains = t.integer_or("grains", 100, 10000000, 1000);
    const double phi_min =
        t.quantity_or("phi_min", dim::angle, Range::closed(deg_to_rad(5), deg_to_rad(60)), 0.26);
    SandpileSceneSpec p = sandpile_defaults(m, grain_scale, grains, phi_min);
    if (t.has("box_width") && t.has("phi_min"))
        throw t.error("phi_min", "contradictory settings: both box_width and phi_min are given",
                      "either box_width or phi_min (which derives the box width)");
    p.pour_rate = t.quantity_or("pour_rate", dim::none, Range::left_open(0.0, 1000.0), 8.0);
    p.box_width = t.quantity_or("box_width", dim::length, Range::positive(), p.box_width);
    p.inlet_radius = t.quantity_or("inlet_radius", dim::length, Range::positive(), p.inlet_radius);
    p.drop_height = t.quantity_or("drop_height", dim::length, Range::non_negative(), p.drop_height);
    p.kinetic_energy_per_grain = t.quantity_or("kinetic_energy_per_grain", dim::energy,
                                               Range::positive(), p.kinetic_energy_per_grain);
    p.max_settle_time =
        t.quantity_or("max_settle_time", dim::time, Range::positive(), p.max_settle_time);
    t.string_or("notes", "");
    t.reject_unknown();

    const double d_max =
        grain_scale * *std::max_element(m.diameters.begin(), m.diameters.end());  // [m]
    if (p.box_width < 8 * d_max)
        throw t.error(
            t.has("box_width") ? "box_width"
            : t.has("phi_min") ? "phi_min"
                               : "grains",
            fmt::format("box {:g} m wide is narrower than 8 grain diameters", p.box_width),
            fmt::format("box_width >= {:g} m", 8 * d_max));
    if (p.inlet_radius < d_max || p.inlet_radius > 0.25 * p.box_width)
        throw t.error("inlet_radius",
                      fmt::format("inlet radius {:g} m cannot hold a grain or exceeds a quarter "
                                  "of the box ({:g} m)",
                                  p.inlet_radius, p.box_width),
                      fmt::format("[{:g}, {:g}] m", d_max, 0.25 * p.box_width));
    if (p.drop_height > 0.25 * p.box_width)
        throw t.error("drop_height",
                      fmt::format("drop height {:g} m: grains would land far faster than a pour "
                                  "(a quarter of the box is {:g} m)",
                                  p.drop_height, 0.25 * p.box_width),
                      fmt::format("[0, {:g}] m", 0.25 * p.box_width));
    return p;
}

OutputSpec outputs_from_table(const ConfigTable& t) {
    OutputSpec o;
    o.frame_depths =
        t.optional_quantity_array("frame_depths", dim::length, Range::non_negative(), 0, 10000)
            .value_or(std::vector<double>{});
    o.frame_times =
        t.optional_quantity_array("frame_times", dim::time, Range::non_negative(), 0, 10000)
            .value_or(std::vector<double>{});
    o.frames_per_run = static_cast<int>(t.integer_or("frames_per_run", 0, 100000, 0));
    o.window_frames = static_cast<int>(t.integer_or("window_frames", 0, 1000, 0));
    o.window_travel =
        t.optional_quantity("window_travel", dim::length, Range::positive()).value_or(0.0);
    if (t.has("fields")) {
        const std::vector<std::string> allowed = {"position", "velocity", "angular_velocity"};
        o.fields = t.string_array("fields", 0, 3);
        for (const auto& f : o.fields)
            if (std::find(allowed.begin(), allowed.end(), f) == allowed.end())
                throw t.error("fields", fmt::format("unknown field \"{}\"", f),
                              "any of \"position\", \"velocity\", \"angular_velocity\"");
    }
    t.reject_unknown();
    return o;
}

}  // namespace

const char* rolling_name(ContactSpec::Rolling r) {
    switch (r) {
        case ContactSpec::Rolling::jiang:
            return "jiang";
        case ContactSpec::Rolling::epsd3:
            return "epsd3";
        case ContactSpec::Rolling::none:
            return "none";
    }
    return "?";
}

const char* tangential_name(ContactSpec::Tangential t) {
    return t == ContactSpec::Tangential::history ? "history" : "liggghts";
}

namespace {

ContactSpec contact_from_table(const ConfigTable& t) {
    ContactSpec c;
    const std::string r = t.choice_or("rolling", {"jiang", "epsd3", "none"}, "jiang");
    c.rolling = r == "jiang"   ? ContactSpec::Rolling::jiang
                : r == "epsd3" ? ContactSpec::Rolling::epsd3
                               : ContactSpec::Rolling::none;
    const std::string tg = t.choice_or("tangential", {"history", "liggghts"}, "history");
    c.tangential =
        tg == "history" ? ContactSpec::Tangential::history : ContactSpec::Tangential::liggghts;
    t.reject_unknown();
    return c;
}

}  // namespace

Scene scene_from_table(const ConfigTable& t) {
    Scene s;
    s.name = t.string_or("name", "scene");
    s.kind = t.choice_or("kind", {"penetration", "bed", "sandpile"}, "penetration");
    s.material = material_from_table(t.table("material"));
    const bool sandpile = s.kind == "sandpile";
    if (sandpile) {
        if (auto b = t.optional_table("bed")) s.bed.grain_scale = sandpile_grain_scale(*b);
        s.sandpile = sandpile_from_table(t.table("sandpile"), s.material, s.bed.grain_scale);
        s.bed.width = s.bed.depth = s.sandpile.box_width;
        s.bed.height = 0.0;
    } else {
        s.bed = bed_from_table(t.table("bed"));
        if (t.has("sandpile"))
            throw t.error(
                "sandpile",
                fmt::format("contradictory settings: kind = \"{}\" has no [sandpile]", s.kind),
                "remove [sandpile] or set kind = \"sandpile\"");
    }
    if (s.kind == "penetration") {
        s.intruder = intruder_from_table(t.table("intruder"));
    } else if (t.has("intruder")) {
        throw t.error("intruder",
                      fmt::format("contradictory settings: kind = \"{}\" has no intruder", s.kind),
                      "remove [intruder] or set kind = \"penetration\"");
    }
    if (auto c = t.optional_table("contact")) s.contact = contact_from_table(*c);
    if (auto n = t.optional_table("numerics")) s.numerics = numerics_from_table(*n);
    if (sandpile && t.has("outputs"))
        throw t.error("outputs", "kind = \"sandpile\" stores the final pile only",
                      "no [outputs] in a sandpile scene");
    if (auto o = t.optional_table("outputs")) s.outputs = outputs_from_table(*o);
    t.string_or("description", "");
    t.reject_unknown();
    s.resolved_toml = t.dump();

    // Cross-field checks.
    const auto d = s.scaled_diameters();
    const double d_max = *std::max_element(d.begin(), d.end());
    if (!sandpile) {
        const ConfigTable bed = t.table("bed");
        if (s.bed.width < 4 * d_max || s.bed.depth < 4 * d_max)
            throw bed.error("width",
                            fmt::format("box narrower than 4 grain diameters ({:g} m)", 4 * d_max),
                            fmt::format(">= {:g} m", 4 * d_max));
        if (s.bed.height < 2 * d_max)
            throw bed.error("height", "bed thinner than 2 grain diameters",
                            fmt::format(">= {:g} m", 2 * d_max));
        const PreparationSpec& prep = s.bed.preparation;
        const double tile_x = s.bed.width / prep.tiles_x, tile_y = s.bed.depth / prep.tiles_y;
        if (tile_x < 4 * d_max || tile_y < 4 * d_max)
            throw bed.table("preparation")
                .error("tiles",
                       fmt::format("a tile of {:g} m x {:g} m is narrower than 4 grain "
                                   "diameters ({:g} m)",
                                   tile_x, tile_y, 4 * d_max),
                       fmt::format("at most [{}, {}] tiles for this box",
                                   static_cast<int>(s.bed.width / (4 * d_max)),
                                   static_cast<int>(s.bed.depth / (4 * d_max))));
        if ((prep.tiles_x > 1 || prep.tiles_y > 1) && !s.bed.grains.empty())
            throw bed.error("grains", "a given bed is not poured, so it is not tiled either",
                            "bed.grains or bed.preparation.tiles, not both");
    }
    if (s.kind == "penetration") {
        const ConfigTable cone = t.table("intruder");
        const double span = 2.0 * s.intruder.shape.radius;
        if (span >= std::min(s.bed.width, s.bed.depth))
            throw cone.error("radius",
                             fmt::format("cone wider than the box: 2R = {:g} m but the box is "
                                         "{:g} m x {:g} m",
                                         span, s.bed.width, s.bed.depth),
                             fmt::format("R < {:g} m", 0.5 * std::min(s.bed.width, s.bed.depth)));
        if (const auto& a = s.intruder.axis;
            a && ((*a)[0] >= s.bed.width || (*a)[1] >= s.bed.depth))
            throw cone.error(
                "axis",
                fmt::format("the cone's axis ({:g}, {:g}) m is outside the box", (*a)[0], (*a)[1]),
                fmt::format("[0, {:g}) m x [0, {:g}) m", s.bed.width, s.bed.depth));
        if (s.intruder.final_depth() >= s.bed.height)
            throw cone.error(s.intruder.stop_depth ? "stop_depth" : "radius",
                             fmt::format("final tip depth {:g} m reaches the floor (bed height "
                                         "{:g} m)",
                                         s.intruder.final_depth(), s.bed.height),
                             fmt::format("final depth < {:g} m", s.bed.height));
    }
    const double t_r = rayleigh_time(s.material, 0.5 * *std::min_element(d.begin(), d.end()));
    if (!(std::isnormal(t_r) && t_r > 0.0)) {
        // Each input is finite, but extreme ones (rho = 1e300 kg/m^3 with E = 1e-300 Pa) can
        // still overflow or underflow T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766); a normal
        // (not subnormal) T_R keeps the default dt = 0.35 T_R above 0.
        const ConfigTable mat = t.table("material");
        throw mat.error("density",
                        fmt::format("density, Young's modulus and the smallest diameter give a "
                                    "Rayleigh time of {:g} s",
                                    t_r),
                        "values whose Rayleigh time is a positive, finite, normal number");
    }
    const double dt = resolved_dt(s.numerics, t_r);
    if (!(dt > 0.0))
        throw t.table("numerics")
            .error("dt_rayleigh",
                   fmt::format("time step dt_rayleigh x T_R (T_R = {:g} s) "
                               "underflows to 0 s",
                               t_r),
                   "dt_rayleigh x T_R > 0 s");
    if (!(dt <= kMaxDtOverRayleigh * t_r)) {
        const ConfigTable num = t.table("numerics");
        throw num.error(
            s.numerics.dt ? "dt" : "dt_rayleigh",
            fmt::format("time step {:g} s is {:.3g} Rayleigh times (T_R = {:g} s), "
                        "beyond the engine's stability limit",
                        dt, dt / t_r, t_r),
            fmt::format("dt <= {:g} T_R = {:g} s", kMaxDtOverRayleigh, kMaxDtOverRayleigh * t_r));
    }
    return s;
}

Scene load_scene(const std::string& path) {
    const ConfigTable t = ConfigTable::load_file(path);
    Scene s = scene_from_table(t);
    s.source_path = path;
    std::ifstream in(path, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    s.source_text = ss.str();
    return s;
}

Scene load_scene_string(const std::string& text, const std::string& name) {
    Scene s = scene_from_table(ConfigTable::load_string(text, name));
    s.source_path = name;
    s.source_text = text;
    return s;
}

}  // namespace conepen
