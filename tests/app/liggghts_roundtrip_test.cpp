// Cross-validation against LIGGGHTS 3.8 through the command line: export the scene of
// tests/liggghts/crossval_scene.toml, run the deck with the Debian `liggghts` on one rank,
// import it, analyse it and write its XDMF sidecar; run the same scene with `conepen simulate`
// at two seeds; compare the depth-binned mean cone force F_z. The imported run also goes through
// `conepen render` and `conepen report` as a folder of one run. About two and a half CPU
// minutes on one core (LIGGGHTS ~55 s, each conepen run ~33 s, the report ~10 s); skipped where
// no `liggghts` is installed.
//
// The band. Each run is one realisation of a chaotic packing: the two conepen seeds measure
// the run-to-run spread. Per bin b, with m_b the mean of the seeds and D_b = F_1 - F_2,
// sigma_rel^2 = mean_b (D_b / m_b)^2 / 2 is the pooled relative variance of one run (B bins,
// B degrees of freedom). LIGGGHTS' bin mean minus the seeds' mean then has a relative standard
// deviation sigma_rel sqrt(1 + 1/2) if the engines agreed in distribution; the test allows
// three of those per bin (measured: sigma_rel = 15-25 %, band 56-90 %). The engines also differ
// beyond chance: LIGGGHTS-PUBLIC has no twisting resistance, none at all at walls, and a 10 %
// stiffer rolling spring, and its bed is poured by insert/pack (psi_bulk 0.623 against
// conepen's 0.626-0.627 here). Its forces came out 1-52 % below conepen's in every bin, a
// mean offset of -23 % to -33 %, 1.5-3 sigma / sqrt(B): a systematic difference of the
// models, printed as a figure rather than asserted, since no closed form predicts its size.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/run_file.hpp"
#include "run_conepen.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;

using testing::Result;
using testing::run;

constexpr int kBins = 4;

// Mean F_z [N] of the samples with z_p in each of kBins equal bins over [0, depth).
std::array<double, kBins> binned_force(const Series& s, double depth) {
    std::array<double, kBins> sum{}, n{};
    for (std::size_t i = 0; i < s.size(); ++i) {
        const double z = s.tip_depth[i];
        if (!(z >= 0.0 && z < depth)) continue;
        const auto b = static_cast<std::size_t>(z / depth * kBins);
        sum[b] += s.force_z[i];
        n[b] += 1;
    }
    for (int b = 0; b < kBins; ++b) {
        EXPECT_GT(n[b], 100) << "bin " << b << " has too few samples";
        sum[b] /= std::max(1.0, n[b]);
    }
    return sum;
}

TEST(LiggghtsRoundTrip, SlowForceCurveAgreesWithConepenWithinTheSeedSpread) {
    if (std::system("command -v liggghts > /dev/null 2>&1") != 0)
        GTEST_SKIP() << "no liggghts on PATH";
    const fs::path dir =
        fs::temp_directory_path() / ("conepen_roundtrip_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string scene =
        std::string(CONEPEN_SOURCE_DIR) + "/tests/liggghts/crossval_scene.toml";
    const fs::path deck = dir / "deck";

    Result r = run("export-liggghts " + scene + " -o " + deck.string() + " --ranks 1");
    ASSERT_EQ(r.status, 0) << r.output;
    ASSERT_EQ(std::system((deck / "run.sh").string().append(" 1").c_str()), 0)
        << "LIGGGHTS failed, see " << (deck / "screen.txt");
    const fs::path imported = dir / "liggghts.h5";
    r = run("import-liggghts " + deck.string() + " -o " + imported.string());
    ASSERT_EQ(r.status, 0) << r.output;
    std::printf("%s", r.output.c_str());
    r = run("info " + imported.string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_NE(r.output.find("LIGGGHTS-PUBLIC 3.8"), std::string::npos) << r.output;
    r = run("export-xdmf " + imported.string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(dir / "liggghts.xdmf"));
    if (run("--help").output.find("analyze") != std::string::npos) {
        r = run("analyze " + imported.string());
        EXPECT_EQ(r.status, 0) << r.output;
    } else {
        std::printf("no `conepen analyze` in this build: the analysis step is skipped\n");
    }
    // On through render and report: a folder holding the imported run, which the report
    // indexes from its run file (no study.json; study_json.hpp).
    const fs::path folder = dir / "imported_study";
    fs::create_directories(folder / "liggghts");
    fs::copy_file(imported, folder / "liggghts" / "run.h5");
    r = run("render " + folder.string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(folder / "liggghts" / "section.png")) << r.output;
    EXPECT_TRUE(fs::exists(folder / "figures" / "deviation.json")) << r.output;
    r = run("-q report " + folder.string());
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_TRUE(fs::exists(folder / "report.pdf"));
    {
        std::ifstream index_file(folder / "study.json");
        const nlohmann::json index = nlohmann::json::parse(index_file);
        ASSERT_EQ(index["runs"].size(), 1u);
        EXPECT_EQ(index["runs"][0]["run"], "liggghts");
        EXPECT_TRUE(index["runs"][0]["D_MALT"].is_number()) << index["runs"][0].dump();
        EXPECT_EQ(index["figures"]["sections"]["liggghts"], "liggghts/section.png");
    }

    // conepen's own runs of the very scene the deck holds (resolved, so no `from` paths), at the
    // deck's seed and one more.
    std::ifstream in(deck / "scene.toml");
    std::stringstream text;
    text << in.rdbuf();
    const std::string resolved = text.str();
    const auto at = resolved.find("seed = 7\n");
    ASSERT_NE(at, std::string::npos) << resolved;
    std::vector<fs::path> own;
    for (const int seed : {7, 8}) {
        const fs::path sc = dir / ("seed" + std::to_string(seed) + ".toml");
        std::string t = resolved;
        t.replace(at, 8, "seed = " + std::to_string(seed));
        std::ofstream(sc) << t;
        own.push_back(dir / ("conepen_seed" + std::to_string(seed) + ".h5"));
        r = run("--threads 1 -q simulate " + sc.string() + " -o " + own.back().string());
        ASSERT_EQ(r.status, 0) << r.output;
    }

    const RunReader lr(imported.string()), c1(own[0].string()), c2(own[1].string());
    const Series sl = lr.series(), s1 = c1.series(), s2 = c2.series();
    ASSERT_GT(sl.size(), 0u);
    ASSERT_GT(s1.size(), 0u);
    ASSERT_GT(s2.size(), 0u);
    // The depth all three reached (the LIGGGHTS deck pushes to 13 mm below its own surface
    // estimate, which lies a fraction of a grain above conepen's).
    const double depth = std::min({sl.tip_depth.back(), s1.tip_depth.back(), s2.tip_depth.back()});
    EXPECT_GT(depth, 0.010);
    const auto fl = binned_force(sl, depth), f1 = binned_force(s1, depth),
               f2 = binned_force(s2, depth);
    double var = 0.0;
    std::array<double, kBins> mean{};
    for (int b = 0; b < kBins; ++b) {
        mean[b] = 0.5 * (f1[b] + f2[b]);
        var += std::pow((f1[b] - f2[b]) / mean[b], 2) / (2.0 * kBins);
    }
    const double sigma_rel = std::sqrt(var);
    const double band = 3.0 * sigma_rel * std::sqrt(1.5);
    std::printf(
        "bed: LIGGGHTS psi_bulk = %.4f, z_s = %.2f mm (deck 2<z> = %.2f mm); conepen "
        "psi_bulk = %.4f / %.4f, z_s = %.2f / %.2f mm\n",
        lr.scalar("bed", "psi_bulk"), 1e3 * lr.scalar("bed", "surface_z"),
        1e3 * lr.scalar("bed", "surface_z_deck"), c1.scalar("bed", "psi_bulk"),
        c2.scalar("bed", "psi_bulk"), 1e3 * c1.scalar("bed", "surface_z"),
        1e3 * c2.scalar("bed", "surface_z"));
    std::printf("z_p bin [mm]     conepen s7  conepen s8   LIGGGHTS [N]   LIGGGHTS/mean - 1\n");
    double offset = 0.0;
    for (int b = 0; b < kBins; ++b) {
        const double rel = fl[b] / mean[b] - 1.0;
        offset += rel / kBins;
        std::printf("%5.2f - %5.2f   %10.4f  %10.4f   %10.4f   %+8.1f %%\n",
                    1e3 * depth * b / kBins, 1e3 * depth * (b + 1) / kBins, f1[b], f2[b], fl[b],
                    100 * rel);
        EXPECT_GT(fl[b], 0.0);
        EXPECT_LE(std::abs(rel), band) << "bin " << b;
    }
    std::printf(
        "seed spread sigma_rel = %.1f %% per bin; band 3 sigma sqrt(1.5) = %.1f %%; "
        "mean offset LIGGGHTS - conepen = %+.1f %% (%.1f sigma of a %d-bin mean)\n",
        100 * sigma_rel, 100 * band, 100 * offset,
        std::abs(offset) / (sigma_rel * std::sqrt(1.5 / kBins)), kBins);
    // The two seeds do differ. No upper bound on their spread: the shallow bins of this
    // 2500-grain bed are carried by a few force chains, the measured spread went from under 50
    // to 55 % with a change of the grains' storage order alone, and a spread of two seeds over four
    // bins is itself uncertain by a factor of about two. The sharp comparison of the two engines is
    // the stored ensemble on one bed (data/reference/equivalence, 16 places).
    EXPECT_GT(sigma_rel, 0.01);
    fs::remove_all(dir);
}

}  // namespace
}  // namespace conepen
