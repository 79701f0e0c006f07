// A study file becomes one generated scene per (material, cone) and one sandpile per material
// (src/study/study_file.hpp). These tests read the generated scenes back with the scene loader,
// so what they check is what `conepen study` would simulate: the fidelity's E, a material's
// own E from [fidelity.by_material.<name>], and the errors for entries that cannot apply.
#include "study/study_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/data_path.hpp"
#include "core/error.hpp"
#include "core/scene.hpp"
#include "study/bed_cache.hpp"

namespace conepen::study {

namespace {

namespace fs = std::filesystem;

const char kHead[] = R"(name = "by_material"
materials = ["A", "D"]
cones = ["cone30"]
[fidelity]
grain_scale = 1.5
cone_scale = 0.25
width = "64 mm"
height = "40 mm"
youngs_modulus = "0.3 GPa"
sandpile_grains = 1000
)";

// Writes `text` as a study file in a fresh folder and loads it.
StudySpec load_text(const std::string& text, const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / ("conepen_study_file_" + name);
    fs::create_directories(dir);
    const fs::path p = dir / "study.toml";
    std::ofstream(p) << text;
    return load_study(p.string());
}

double youngs_of(const StudyRun& run) {
    return load_scene_string(run.scene_toml, "generated/" + run.name + ".toml")
        .material.youngs_modulus;
}

// The message of the InputError that loading `text` throws ("" if it throws none).
std::string error_of(const std::string& text, const std::string& name) {
    try {
        load_text(text, name);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

// Materials and cones of data/ are named as the data folder knows them, so that a generated
// scene (and the run file that stores it) holds no path of this machine and still loads.
TEST(StudyFile, GeneratedScenesNameTheShippedDataByRelativeNames) {
    const StudySpec st = load_text(kHead, "relative_names");
    ASSERT_FALSE(st.runs.empty());
    for (const StudyRun& run : st.runs) {
        EXPECT_NE(run.scene_toml.find("from = \"materials/" + run.material + ".toml\""),
                  std::string::npos)
            << run.scene_toml;
        EXPECT_NE(run.scene_toml.find("from = \"cones/" + run.cone + ".toml\""), std::string::npos)
            << run.scene_toml;
        EXPECT_EQ(run.scene_toml.find(CONEPEN_SOURCE_DIR), std::string::npos) << run.scene_toml;
        EXPECT_GT(youngs_of(run), 0.0);  // and it loads from a folder of its own
    }
}

TEST(StudyFile, FidelitysYoungsModulusReplacesTableOnesForEveryMaterial) {
    const StudySpec st = load_text(kHead, "fidelity_e");
    ASSERT_EQ(st.runs.size(), 2u);
    ASSERT_EQ(st.sandpiles.size(), 2u);
    for (const auto* runs : {&st.runs, &st.sandpiles})
        for (const StudyRun& r : *runs) EXPECT_DOUBLE_EQ(youngs_of(r), 0.3e9) << r.name;
}

TEST(StudyFile, ByMaterialGivesOneMaterialItsOwnYoungsModulusInPushesAndSandpile) {
    const StudySpec st = load_text(
        std::string(kHead) + "[fidelity.by_material.D]\nyoungs_modulus = \"1 GPa\"\n", "own_e");
    ASSERT_EQ(st.runs.size(), 2u);
    EXPECT_EQ(st.runs[0].name, "A_cone30");
    EXPECT_DOUBLE_EQ(youngs_of(st.runs[0]), 0.3e9);
    EXPECT_EQ(st.runs[1].name, "D_cone30");
    EXPECT_DOUBLE_EQ(youngs_of(st.runs[1]), 1e9);
    EXPECT_EQ(st.sandpiles[0].name, "sandpile_A");
    EXPECT_DOUBLE_EQ(youngs_of(st.sandpiles[0]), 0.3e9);
    EXPECT_EQ(st.sandpiles[1].name, "sandpile_D");
    EXPECT_DOUBLE_EQ(youngs_of(st.sandpiles[1]), 1e9);
    // The report shows the fidelity as written, the override included.
    EXPECT_NE(st.fidelity_toml.find("by_material"), std::string::npos) << st.fidelity_toml;
}

TEST(StudyFile, EmptyByMaterialEntryKeepsTheFidelitysValue) {
    const StudySpec st = load_text(std::string(kHead) + "[fidelity.by_material.D]\n", "empty");
    EXPECT_DOUBLE_EQ(youngs_of(st.runs[1]), 0.3e9);
}

TEST(StudyFile, ByMaterialEntriesThatCannotApplyAreErrors) {
    // A material the study does not run: a typo, named with the nearest material.
    const std::string typo = error_of(
        std::string(kHead) + "[fidelity.by_material.Dx]\nyoungs_modulus = \"1 GPa\"\n", "typo");
    EXPECT_NE(typo.find("fidelity.by_material.Dx"), std::string::npos) << typo;
    EXPECT_NE(typo.find("study.toml"), std::string::npos) << typo;
    // A key that is not overridable per material.
    const std::string key =
        error_of(std::string(kHead) + "[fidelity.by_material.D]\nspeed = \"1 m/s\"\n", "key");
    EXPECT_NE(key.find("fidelity.by_material.D.speed"), std::string::npos) << key;
    // A value where a table is expected, and a value out of range.
    const std::string not_table =
        error_of(std::string(kHead) + "[fidelity.by_material]\nD = \"1 GPa\"\n", "not_table");
    EXPECT_NE(not_table.find("expected a table"), std::string::npos) << not_table;
    const std::string negative = error_of(
        std::string(kHead) + "[fidelity.by_material.D]\nyoungs_modulus = \"-1 GPa\"\n", "neg");
    EXPECT_NE(negative.find("fidelity.by_material.D.youngs_modulus"), std::string::npos)
        << negative;
}

// The fidelity's `axis` moves the cone in the box and leaves the bed as it was: a second push
// into the same cached bed. An axis outside the box is the scene's error, naming the key.
TEST(StudyFile, AxisMovesTheConeAndKeepsTheBed) {
    const StudySpec centre = load_text(kHead, "axis_centre");
    const StudySpec moved =
        load_text(std::string(kHead) + "axis = [\"10 mm\", \"20 mm\"]\n", "axis_moved");
    ASSERT_EQ(moved.runs.size(), centre.runs.size());
    for (std::size_t k = 0; k < moved.runs.size(); ++k) {
        const Scene a = load_scene_string(centre.runs[k].scene_toml, "centre.toml");
        const Scene b = load_scene_string(moved.runs[k].scene_toml, "moved.toml");
        EXPECT_DOUBLE_EQ(a.cone_axis()[0], 0.5 * a.bed.width);
        EXPECT_DOUBLE_EQ(b.cone_axis()[0], 0.010);
        EXPECT_DOUBLE_EQ(b.cone_axis()[1], 0.020);
        EXPECT_EQ(bed_cache_key(a, 1e-5), bed_cache_key(b, 1e-5)) << moved.runs[k].name;
    }
    const StudySpec outside =
        load_text(std::string(kHead) + "axis = [\"70 mm\", \"20 mm\"]\n", "axis_outside");
    try {
        load_scene_string(outside.runs.front().scene_toml, "outside.toml");
        ADD_FAILURE() << "an axis outside the 64 mm box was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("intruder.axis"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace conepen::study
