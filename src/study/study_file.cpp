#include "study/study_file.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>

#include "core/config.hpp"
#include "core/data_path.hpp"
#include "core/scene.hpp"
#include "study/run_options.hpp"

namespace conepen::study {

namespace fs = std::filesystem;

namespace {

// A path relative to the study file (made absolute), or a name from data/<folder>/ (kept as
// "<folder>/<name>.toml", which a scene's `from` resolves against the data folder wherever
// conepen is installed, so that generated scenes and run files name no folder of this machine).
std::string resolve(const ConfigTable& t, const std::string& key, const std::string& entry,
                    const std::string& folder) {
    const fs::path base = fs::path(t.file()).parent_path();
    for (const fs::path& p : {base / entry, base / (entry + ".toml")})
        if (fs::is_regular_file(p)) return fs::absolute(p).lexically_normal().string();
    if (fs::is_regular_file(fs::path(data_path(folder)) / (entry + ".toml")))
        return folder + "/" + entry + ".toml";
    throw t.error(
        key,
        fmt::format("no file for '{}' (looked next to the study and in data/{}/)", entry, folder),
        "names of files in data/" + folder + "/ or paths");
}

// The file an include name from resolve() stands for.
std::string on_disk(const std::string& include) {
    return fs::path(include).is_absolute() ? include : data_path(include);
}

// A TOML basic string.
std::string toml_string(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '\\' || c == '"') out += '\\';
        out += c;
    }
    return out + "\"";
}

// The E that `material` is simulated with: its [fidelity.by_material.<name>] entry if it has
// one, else the fidelity's (nullopt: Table 1's, from the material file).
std::optional<double> youngs_for(const std::optional<ConfigTable>& by_material,
                                 const std::string& material, std::optional<double> fidelity) {
    if (!by_material || !by_material->has(material)) return fidelity;
    const ConfigTable own = by_material->table(material);
    const auto e = own.optional_quantity("youngs_modulus", dim::pressure, Range::positive());
    own.reject_unknown();
    return e ? e : fidelity;
}

}  // namespace

StudySpec load_study(const std::string& path) {
    const ConfigTable t = ConfigTable::load_file(path);
    StudySpec st;
    st.source_path = path;
    st.name = t.string_or("name", fs::path(path).stem().string());
    st.description = t.string_or("description", "");
    const auto materials = t.string_array("materials", 1, 64);
    const auto cones = t.string_array("cones", 1, 64);
    const ConfigTable f = t.table("fidelity");
    st.fidelity_name = f.string_or("name", "custom");
    const double grain_scale =
        f.quantity_or("grain_scale", dim::none, Range::closed(0.1, 100), 1.0);
    const double cone_scale =
        f.quantity_or("cone_scale", dim::none, Range::left_open(0.0, 10.0), 1.0);
    const double width = f.quantity("width", dim::length, Range::positive());
    const double min_box_over_2r =
        f.quantity_or("min_box_over_2R", dim::none, Range::closed(0.0, 100.0), 0.0);
    const double height = f.quantity("height", dim::length, Range::positive());
    const auto youngs = f.optional_quantity("youngs_modulus", dim::pressure, Range::positive());
    const double speed = f.quantity_or("speed", dim::speed, Range::positive(), 0.05);
    const double dt_r = f.quantity_or("dt_rayleigh", dim::none, Range::positive(), 0.35);
    const double margin = f.quantity_or("margin", dim::length, Range::non_negative(), 0.0);
    const double shaft = f.quantity_or("shaft_height", dim::length, Range::non_negative(), 0.0);
    const double max_overlap = f.quantity_or("max_overlap", dim::none, Range::left_open(0.0, 0.25),
                                             NumericsSpec{}.max_overlap);
    const double freeze = f.quantity_or("freeze_beyond", dim::none, Range::closed(0.0, 100.0), 0.0);
    const double release = f.quantity_or("freeze_release", dim::none, Range::closed(0.0, 1e6), 0.0);
    const bool sleep = f.boolean_or("sleep", false);
    const auto sleep_speed = f.optional_quantity("sleep_speed", dim::speed, Range::left_open(0, 1));
    const auto sleep_load = f.optional_quantity("sleep_load", dim::none, Range::left_open(0, 10));
    const auto tiles = f.optional_quantity_array("tiles", dim::none, Range::closed(1, 64), 2, 2);
    // The cone's axis in the box (a second push into the same bed elsewhere); the scene checks
    // that it lies inside the box.
    const auto axis = f.optional_quantity_array("axis", dim::length, Range::non_negative(), 2, 2);
    const auto force_every = f.integer_or("force_every", 1, 1000000, 25);
    const auto frames = f.integer_or("frames_per_run", 0, 1000, 3);
    const auto window_frames = f.integer_or("window_frames", 0, 1000, 0);
    const double skin = f.quantity_or("skin", dim::none, Range::left_open(0.0, 2.0), 0.25);
    const auto seed = f.integer_or("seed", 0, INT64_MAX, 1);
    const double prep = f.quantity_or("preparation_friction", dim::none, Range::non_negative(),
                                      PreparationSpec{}.friction);
    const auto pile_grains = f.integer_or("sandpile_grains", 0, 10000000, 0);
    if (pile_grains > 0 && pile_grains < 100)
        throw f.error("sandpile_grains", "too few grains for a pile with a flank to fit",
                      "0 (no sandpiles) or 100 .. 10000000");
    const double pile_scale =
        f.quantity_or("sandpile_grain_scale", dim::none, Range::closed(0.1, 100), grain_scale);
    const double pile_rate =
        f.quantity_or("sandpile_pour_rate", dim::none, Range::left_open(0.0, 1000.0), 8.0);
    f.string_or("notes", "");
    const std::optional<ConfigTable> by_material = f.optional_table("by_material");
    f.reject_unknown();
    t.reject_unknown();
    st.fidelity_toml = f.dump();

    for (const auto& m : materials) {
        const std::string mfile = resolve(t, "materials", m, "materials");
        const std::optional<double> material_youngs =
            youngs_for(by_material, fs::path(mfile).stem().string(), youngs);
        if (pile_grains > 0) {
            StudyRun pile;
            pile.material = fs::path(mfile).stem().string();
            pile.name = "sandpile_" + pile.material;
            std::string s;
            s += fmt::format("# Generated by `conepen study` from {} (fidelity '{}').\n", path,
                             st.fidelity_name);
            s += fmt::format("name = {}\nkind = \"sandpile\"\n\n[material]\nfrom = {}\n",
                             toml_string(pile.name), toml_string(mfile));
            if (material_youngs) s += fmt::format("youngs_modulus = {:.17g}\n", *material_youngs);
            s += fmt::format("\n[bed]\ngrain_scale = {:.17g}\n", pile_scale);
            s += fmt::format("\n[sandpile]\ngrains = {}\npour_rate = {:.17g}\n", pile_grains,
                             pile_rate);
            s += fmt::format("\n[numerics]\ndt_rayleigh = {:.17g}\nskin = {:.17g}\nseed = {}\n",
                             dt_r, skin, seed);
            pile.scene_toml = s;
            st.sandpiles.push_back(std::move(pile));
        }
        for (const auto& c : cones) {
            const std::string cfile = resolve(t, "cones", c, "cones");
            const ConfigTable cone = ConfigTable::load_file(on_disk(cfile));
            const double radius =
                cone_scale * cone.quantity("radius", dim::length, Range::positive());
            // The box may grow with the cone, box >= min_box_over_2R x 2R (data/reference/box/
            // holds the studies that measure what a wider box changes under the blunt cones).
            const double box = std::max(width, min_box_over_2r * 2 * radius);
            StudyRun run;
            run.material = fs::path(mfile).stem().string();
            run.cone = fs::path(cfile).stem().string();
            run.name = run.material + "_" + run.cone;
            std::string s;
            s += fmt::format("# Generated by `conepen study` from {} (fidelity '{}').\n", path,
                             st.fidelity_name);
            s += fmt::format("name = {}\nkind = \"penetration\"\n\n[material]\nfrom = {}\n",
                             toml_string(run.name), toml_string(mfile));
            if (material_youngs) s += fmt::format("youngs_modulus = {:.17g}\n", *material_youngs);
            s += fmt::format("\n[bed]\nwidth = {:.17g}\nheight = {:.17g}\ngrain_scale = {:.17g}\n",
                             box, height, grain_scale);
            s += fmt::format("\n[bed.preparation]\nfriction = {:.17g}\n", prep);
            if (tiles) s += fmt::format("tiles = [{:.17g}, {:.17g}]\n", (*tiles)[0], (*tiles)[1]);
            s += fmt::format(
                "\n[intruder]\nfrom = {}\nradius = {:.17g}\nspeed = {:.17g}\n"
                "margin = {:.17g}\nshaft_height = {:.17g}\n",
                toml_string(cfile), radius, speed, margin, shaft);
            if (axis) s += fmt::format("axis = [{:.17g}, {:.17g}]\n", (*axis)[0], (*axis)[1]);
            s += fmt::format(
                "\n[numerics]\ndt_rayleigh = {:.17g}\nforce_every = {}\nskin = {:.17g}\n"
                "seed = {}\nmax_overlap = {:.17g}\nfreeze_beyond = {:.17g}\n"
                "freeze_release = {:.17g}\n",
                dt_r, force_every, skin, seed, max_overlap, freeze, release);
            // Sleeping grains only when asked for (older studies' scenes stay as they were).
            if (sleep) s += "sleep = true\n";
            if (sleep_speed) s += fmt::format("sleep_speed = {:.17g}\n", *sleep_speed);
            if (sleep_load) s += fmt::format("sleep_load = {:.17g}\n", *sleep_load);
            s += fmt::format("\n[outputs]\nframes_per_run = {}\n", frames);
            // Only when asked for, so that the scenes of older studies stay as they were.
            if (window_frames > 0) s += fmt::format("window_frames = {}\n", window_frames);
            run.scene_toml = s;
            st.runs.push_back(std::move(run));
        }
    }
    // An entry for a material the study does not run is a typo, not a no-op.
    if (by_material) by_material->reject_unknown();
    return st;
}

}  // namespace conepen::study
