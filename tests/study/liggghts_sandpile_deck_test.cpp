// The LIGGGHTS deck of a kind = "sandpile" scene (io/liggghts_sandpile_deck.hpp): it creates
// conepen's base grain for grain, holds it with fix freeze, pours through conepen's inlet at
// conepen's rate in conepen's insertion interval, runs the scene's epsd3 law, and settles by
// conepen's test; the manifest says what the importer needs; bad inputs write nothing.
#include "io/liggghts_sandpile_deck.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/error.hpp"
#include "core/scene.hpp"
#include "dem/sandpile.hpp"
#include "io/liggghts_import.hpp"
#include "study/liggghts_exchange.hpp"

namespace conepen::study {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

Scene pile_scene(const std::string& extra = "") {
    return load_scene_string(std::string("name = \"pile_deck\"\nkind = \"sandpile\"\n") +
                                 "[material]\nfrom = \"" + CONEPEN_SOURCE_DIR +
                                 "/data/materials/C.toml\"\n[bed]\ngrain_scale = 2.5\n"
                                 "[sandpile]\ngrains = 200\npour_rate = 8\n" +
                                 extra +
                                 "[contact]\nrolling = \"epsd3\"\ntangential = \"liggghts\"\n"
                                 "[numerics]\ndt_rayleigh = 0.55\nseed = 3\n",
                             "pile_deck.toml");
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

bool has_line(const std::string& text, const std::string& line) {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);)
        if (l == line) return true;
    return false;
}

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / (name + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

TEST(LiggghtsSandpileDeck, CreatesConepensBaseAndPoursThroughConepensInlet) {
    const Scene sc = pile_scene();
    const SandpileDeckInputs in = sandpile_deck_inputs(sc);
    // The base is conepen's: the system pour_sandpile starts from, grain for grain.
    const dem::SandpileSpec spec = dem::sandpile_spec_for_scene(sc, 1);
    const dem::System s = dem::sandpile_system(spec);
    ASSERT_EQ(in.base_radius.size(), s.particles.size());
    const dem::SandpileProtocol p = dem::sandpile_protocol(spec, s);

    const fs::path dir = fresh_dir("conepen_pile_deck_");
    const fs::path deck = dir / "deck";
    const SandpileDeckPlan plan = write_liggghts_sandpile_deck(sc, deck.string(), {}, in);
    const std::string script = read(deck / "in.cone"), base = read(deck / "base.in");
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const auto k = static_cast<std::size_t>(s.particles.id[i]);
        const dem::Vec3 x = s.particles.position[i];
        EXPECT_TRUE(has_line(base, fmt::format("create_atoms 1 single {:.17g} {:.17g} {:.17g} "
                                               "units box",
                                               x.x, x.y, x.z)))
            << "base grain " << k;
        EXPECT_TRUE(has_line(
            base, fmt::format("set atom {} diameter {:.17g} density {:.17g}", k + 1,
                              2 * s.particles.radius[i], sc.material.density * kBaseDensityFactor)))
            << "base grain " << k;
    }
    const auto n = static_cast<std::int64_t>(s.particles.size());
    EXPECT_TRUE(has_line(script, "include base.in"));
    EXPECT_TRUE(has_line(script, fmt::format("group base id <= {}", n)));
    EXPECT_TRUE(has_line(script, "fix hold base freeze"));
    // The freeze acts after gravity (fixes act in the order defined): else the base falls.
    EXPECT_LT(script.find("fix gravity"), script.find("fix hold base freeze"));
    // epsd3 with torsion for pairs, epsd3 at the floor, the scene's rolling parameters.
    EXPECT_TRUE(has_line(script,
                         "pair_style gran model hertz tangential history rolling_friction epsd3 "
                         "torsionTorque on"));
    EXPECT_TRUE(has_line(script,
                         "fix floor all wall/gran model hertz tangential history rolling_friction "
                         "epsd3 primitive type 1 zplane 0.0"));
    EXPECT_THAT(script, HasSubstr("coefficientRollingFriction peratomtypepair 2 0.315 "));
    EXPECT_TRUE(has_line(script, fmt::format("timestep {:.17g}", s.dt)));
    // The inlet: conepen's radius, height, axis, entry speed and rate, its interval as chunk.
    EXPECT_TRUE(has_line(script, fmt::format("region inlet cylinder z {:.17g} {:.17g} {:.17g} "
                                             "${{z0}} ${{z0_top}} units box",
                                             p.centre_x, p.centre_y, spec.inlet_radius)));
    EXPECT_TRUE(
        has_line(script, fmt::format("variable z0_top equal v_z0+{:.17g}", p.inlet_height)));
    EXPECT_DOUBLE_EQ(p.inlet_height, 2 * 0.00575);  // 2 d_max of C at 2.5x
    EXPECT_THAT(script, HasSubstr(fmt::format("insert_every {} maxattempt 20 overlapcheck yes "
                                              "all_in yes vel constant 0.0 0.0 {:.17g}",
                                              p.insert_every, -p.entry_speed)));
    EXPECT_NEAR(p.entry_speed, std::sqrt(2 * 9.81 * p.inlet_height), 1e-12);
    EXPECT_TRUE(
        has_line(script, fmt::format("variable due_rate equal floor({:.17g}*step*{:.17g})+1",
                                     spec.pour_rate, s.dt)));
    EXPECT_NEAR(spec.pour_rate, 8 / std::sqrt(spec.mean_diameter() / 9.81), 1e-9);
    EXPECT_TRUE(has_line(script, fmt::format("run {} post no", p.insert_every)));
    EXPECT_EQ(p.insert_every, std::llround(1e-3 / s.dt));
    EXPECT_TRUE(
        has_line(script, fmt::format("variable z0 equal {:.17g}", p.base_z + spec.drop_height)));
    // The size mix by number and the settling test.
    EXPECT_THAT(script, HasSubstr("particledistribution/discrete/numberbased"));
    EXPECT_THAT(script, HasSubstr(" grain1 0.25 grain2 0.5 grain3 0.25"));
    EXPECT_THAT(script,
                HasSubstr(fmt::format("*(v_ke_grain<{:.17g})", spec.kinetic_energy_per_grain)));
    EXPECT_TRUE(has_line(script, fmt::format("run {} post no", p.check_every)));
    EXPECT_THAT(script, HasSubstr("write_dump all custom pile.txt "));
    // One insertion seed per chunk, distinct primes.
    std::istringstream seeds(read(deck / "seeds.txt"));
    std::int64_t count = 0, last = 0;
    for (std::int64_t q; seeds >> q; ++count) {
        EXPECT_GT(q, last);
        last = q;
    }
    EXPECT_EQ(count, plan.max_pour_chunks + 1);

    const DeckManifest m = read_deck_manifest(deck.string());
    EXPECT_EQ(m.kind, "sandpile");
    EXPECT_EQ(m.grains, 200);
    EXPECT_EQ(m.base_grains, n);
    EXPECT_DOUBLE_EQ(m.base_z, p.base_z);
    EXPECT_DOUBLE_EQ(m.axis_x, p.centre_x);
    EXPECT_DOUBLE_EQ(m.dt, s.dt);
    EXPECT_EQ(m.bed_file, "pile.txt");
    fs::remove_all(dir);
}

TEST(LiggghtsSandpileDeck, RollingNoneLeavesRollingOutAndBadOptionsWriteNothing) {
    Scene sc = pile_scene();
    sc.contact.rolling = ContactSpec::Rolling::none;
    const SandpileDeckInputs in = sandpile_deck_inputs(sc);
    const SandpileDeckPlan plan = plan_liggghts_sandpile_deck(in);
    const std::string script = liggghts_sandpile_script(sc, {}, in, plan);
    EXPECT_TRUE(has_line(script, "pair_style gran model hertz tangential history"));
    EXPECT_EQ(script.find("fix mat_c all property/global rollingStiffness"), std::string::npos);

    const fs::path dir = fresh_dir("conepen_pile_deck_bad_");
    DeckOptions o;
    o.ranks = 0;
    EXPECT_THROW(write_liggghts_sandpile_deck(sc, (dir / "deck").string(), o, in), InputError);
    SandpileDeckInputs no_base = in;
    no_base.base_radius.clear();
    try {
        write_liggghts_sandpile_deck(sc, (dir / "deck").string(), {}, no_base);
        ADD_FAILURE() << "no error";
    } catch (const InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("base"));
    }
    EXPECT_TRUE(fs::is_empty(dir));
    fs::remove_all(dir);
}

}  // namespace
}  // namespace conepen::study
