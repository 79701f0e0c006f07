// A tiny pour in both engines through the command line: a 300-grain Type C pile (2.5x grains,
// rolling = "epsd3", tangential = "liggghts") exported with `export-liggghts`, poured by the
// Debian `liggghts` on one rank (about 10 s), read back with `import-liggghts` and shown by
// `info` like a conepen pile; the same scene poured by `conepen simulate` (about 4 s). Checked:
// counts, a phi the repose fit returns for both, the base unmoved and equal to conepen's. The
// agreement of the two engines' phi is data/reference/make_pile_equivalence.py's business (a
// 300-grain pile is ~3 d high; one pour's phi scatters by ~1 deg). Skipped without `liggghts`.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "io/run_file.hpp"
#include "run_conepen.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;
using testing::Result;
using testing::run;

std::string pile_scene() {
    return "name = \"pile_C_both\"\nkind = \"sandpile\"\n[material]\nfrom = \"" +
           std::string(CONEPEN_SOURCE_DIR) +
           "/data/materials/C.toml\"\n[bed]\ngrain_scale = 2.5\n[sandpile]\ngrains = 300\n"
           "pour_rate = 8\n[contact]\nrolling = \"epsd3\"\ntangential = \"liggghts\"\n"
           "[numerics]\ndt_rayleigh = 0.55\nseed = 1\n";
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

TEST(LiggghtsSandpile, TinyPourRunsInLiggghtsAndImportsAsAConepenPile) {
    if (std::system("command -v liggghts > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "no liggghts on PATH";
    const fs::path dir =
        fs::temp_directory_path() / ("conepen_pile_both_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::ofstream(dir / "pile.toml") << pile_scene();
    const fs::path deck = dir / "deck", imported = dir / "liggghts.h5", own = dir / "conepen.h5";

    Result r = run("export-liggghts " + (dir / "pile.toml").string() + " -o " + deck.string());
    ASSERT_EQ(r.status, 0) << r.output;
    auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(std::system((deck / "run.sh").string().append(" 1").c_str()), 0)
        << "LIGGGHTS failed, see " << (deck / "screen.txt");
    const double liggghts_s = seconds_since(t0);
    r = run("import-liggghts " + deck.string() + " -o " + imported.string());
    ASSERT_EQ(r.status, 0) << r.output;
    std::printf("%s", r.output.c_str());
    t0 = std::chrono::steady_clock::now();
    r = run("--threads 1 -q simulate " + (dir / "pile.toml").string() + " -o " + own.string());
    ASSERT_EQ(r.status, 0) << r.output;
    const double conepen_s = seconds_since(t0);
    std::printf("wall time of the pour: LIGGGHTS %.1f s, conepen %.1f s (one core each)\n",
                liggghts_s, conepen_s);

    r = run("info " + imported.string());
    ASSERT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("300 grains poured onto"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("LIGGGHTS-PUBLIC 3.8"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("phi        "), std::string::npos) << r.output;

    const RunReader li(imported.string()), co(own.string());
    EXPECT_EQ(li.scalar("bed", "grains"), 300.0);
    EXPECT_EQ(li.scalar("bed", "base_grains"), co.scalar("bed", "base_grains"));
    EXPECT_EQ(li.scalar("bed", "settled"), 1.0);
    EXPECT_DOUBLE_EQ(li.scalar("bed", "base_z"), co.scalar("bed", "base_z"));
    const ScalarTable lp = li.scalars("sandpile"), cp = co.scalars("sandpile");
    std::printf("phi: LIGGGHTS %.2f +- %.2f deg, conepen %.2f +- %.2f deg\n",
                lp.at("phi").value * 180 / M_PI, lp.at("se_fit").value * 180 / M_PI,
                cp.at("phi").value * 180 / M_PI, cp.at("se_fit").value * 180 / M_PI);
    for (const ScalarTable* t : {&lp, &cp}) {
        EXPECT_TRUE(std::isfinite(t->at("phi").value));
        EXPECT_GT(t->at("phi").value, 0.0);
        EXPECT_LT(t->at("phi").value, 0.7);  // 40 deg: a fit, not a constraint on the physics
    }

    // The base: conepen's ids 0 .. B - 1, where conepen put them, in both files.
    const Frame fl = li.read_frame(li.frame_names().back()),
                fc = co.read_frame(co.frame_names().back());
    ASSERT_EQ(fl.size(), fc.size());
    const auto base = static_cast<std::size_t>(co.scalar("bed", "base_grains"));
    double worst = 0.0;
    for (std::size_t k = 0; k < base; ++k) {
        ASSERT_EQ(fl.id[k], static_cast<std::int64_t>(k));
        EXPECT_NEAR(fl.radius[k], fc.radius[k], 1e-5 * fc.radius[k]) << "base grain " << k;
        for (int a = 0; a < 3; ++a)
            worst = std::max(worst, std::abs(fl.position[3 * k + a] - fc.position[3 * k + a]));
    }
    EXPECT_LT(worst, 1e-6) << "a base grain moved, or is not conepen's";  // %g in the dump
    fs::remove_all(dir);
}

}  // namespace
}  // namespace conepen
