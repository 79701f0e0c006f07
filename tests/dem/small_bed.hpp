// A small bed for the engine's scenario tests: by default Type B grains scaled 2.5x (d = 4.25
// to 5.75 mm), E softened to 0.1 GPa, a 40 mm x 40 mm periodic box filled 20 mm high (~280
// grains), the 60 deg cone with R = 8 mm pushed 2 mm past burial at 50 mm/s, dt = 0.4 T_R.
// Each test changes only the fields it is about.
#pragma once

#include <fmt/format.h>

#include <string>

#include "core/scene.hpp"
#include "dem/scene_setup.hpp"
#include "dem/system.hpp"

namespace conepen::dem::testing {

struct SmallBed {
    std::string material = "B";  // data/materials/<material>.toml
    std::string youngs_modulus = "0.1 GPa";
    std::string material_extra;  // more [material] lines (overrides)
    std::string width = "40 mm", height = "20 mm";
    double grain_scale = 2.5;
    std::string bed_extra;                 // more [bed] lines
    std::string settled_below = "1e-8 J";  // bed.preparation.kinetic_energy_per_grain
    std::string preparation_extra;         // more [bed.preparation] lines (tiles, ...)
    std::string cone = "cone60";           // data/cones/<cone>.toml
    std::string radius = "8 mm";
    std::string depth = "margin = \"2 mm\"";  // or stop_depth = "..."
    std::string intruder_extra;               // more [intruder] lines (half_angle, speed, ...)
    double dt_rayleigh = 0.4;
    std::string numerics_extra;  // more [numerics] lines (max_overlap, ...)

    std::string text() const {
        return fmt::format(
            "name = \"small\"\n"
            "[material]\nfrom = \"../materials/{}.toml\"\nyoungs_modulus = \"{}\"\n{}\n"
            "[bed]\nwidth = \"{}\"\nheight = \"{}\"\ngrain_scale = {}\n{}\n"
            "[bed.preparation]\nkinetic_energy_per_grain = \"{}\"\n{}\n"
            "[intruder]\nfrom = \"../cones/{}.toml\"\nradius = \"{}\"\n{}\n{}\n"
            "[numerics]\ndt_rayleigh = {}\nforce_every = 20\nthreads = 1\n{}\n",
            material, youngs_modulus, material_extra, width, height, grain_scale, bed_extra,
            settled_below, preparation_extra, cone, radius, depth, intruder_extra, dt_rayleigh,
            numerics_extra);
    }
    // Loaded as if it were data/scenes/test.toml, so the `from` paths resolve.
    Scene scene() const {
        return load_scene_string(text(),
                                 std::string(CONEPEN_SOURCE_DIR) + "/data/scenes/test.toml");
    }
};

// A small bed's scene, its system on one thread and its prepared bed.
struct Prepared {
    Scene scene;
    System system;
    BedReport bed;
};

inline Prepared prepared(const SmallBed& spec) {
    Prepared p{spec.scene(), {}, {}};
    p.system = system_for_scene(p.scene, 1);
    p.bed = prepare_bed(p.system, p.scene);
    return p;
}

}  // namespace conepen::dem::testing
