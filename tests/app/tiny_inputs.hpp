// The CLI tests' small inputs: a scene of tests/app (tiny_scene.toml by default) with its
// `from` includes made absolute, so that a copy runs from any folder; and a study of Type B
// under the 60 deg cone at the same tiny fidelity (~280 grains, a second or two).
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace conepen::testing {

inline std::string scene_with_absolute_includes(const std::string& name = "tiny_scene.toml") {
    const std::string src = CONEPEN_SOURCE_DIR;
    std::ifstream in(src + "/tests/app/" + name);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    for (std::size_t k; (k = text.find("../../data/")) != std::string::npos;)
        text.replace(k, 11, src + "/data/");
    return text;
}

inline void write_one_run_study(const std::filesystem::path& path,
                                const std::string& speed = "0.1 m/s") {
    std::ofstream(path) << R"(name = "one"
materials = ["B"]
cones = ["cone60"]
[fidelity]
grain_scale = 2.5
cone_scale = 0.19
width = "40 mm"
height = "20 mm"
youngs_modulus = "0.1 GPa"
speed = ")" << speed << R"("
dt_rayleigh = 0.4
frames_per_run = 1
)";
}

}  // namespace conepen::testing
