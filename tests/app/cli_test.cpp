// The `conepen` command line: exit status 0 on success, 2 on bad input (with nothing written),
// 1 on runtime failure; `simulate` writes a complete, readable run file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <utility>
#include <vector>

#include "core/constants.hpp"
#include "io/run_file.hpp"
#include "run_conepen.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;

using testing::Result;
using testing::run;

fs::path temp_dir(const std::string& name) {
    const fs::path d =
        fs::temp_directory_path() / ("conepen_cli_" + name + "_" + std::to_string(getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

const std::string kTests = std::string(CONEPEN_SOURCE_DIR) + "/tests/app/";

TEST(Cli, HelpAndVersionExitZero) {
    EXPECT_EQ(run("--help").status, 0);
    EXPECT_EQ(run("simulate --help").status, 0);
    const Result v = run("--version");
    EXPECT_EQ(v.status, 0);
    EXPECT_NE(v.output.find("0.1.0"), std::string::npos);
}

TEST(Cli, VersionNamesTheProgramAndAMistypedSubcommandItsClosestMatch) {
    const Result v = run("--version");
    EXPECT_EQ(v.output.rfind("conepen 0.1.0 (", 0), 0u) << v.output;
    const Result typo = run("--threads 1 simulat x.toml -o x.h5");
    EXPECT_EQ(typo.status, 2);
    EXPECT_NE(typo.output.find("unknown subcommand 'simulat'; did you mean 'simulate'?"),
              std::string::npos)
        << typo.output;
    const Result far = run("frobnicate");
    EXPECT_NE(far.output.find("unknown subcommand 'frobnicate'"), std::string::npos);
    EXPECT_EQ(far.output.find("did you mean"), std::string::npos) << far.output;
    // A missing file is named once.
    const Result missing = run("simulate nope.toml -o nope.h5");
    EXPECT_EQ(missing.status, 2);
    EXPECT_EQ(missing.output.find("nope.toml: nope.toml"), std::string::npos) << missing.output;
    EXPECT_NE(missing.output.find("nope.toml: file not found"), std::string::npos)
        << missing.output;
    // One spelling of the output option across the subcommands.
    EXPECT_NE(run("render --help").output.find("-o,--output"), std::string::npos);
}

TEST(Cli, UsageErrorsExitTwo) {
    EXPECT_EQ(run("").status, 2);            // no subcommand
    EXPECT_EQ(run("frobnicate").status, 2);  // unknown subcommand
    EXPECT_EQ(run("simulate").status, 2);    // missing arguments
    EXPECT_EQ(run("kphi --phi abc").status, 2);
    EXPECT_EQ(run("--threads -3 info x.h5").status, 2);
}

TEST(Cli, KphiPrintsThePapersValueWithItsLabel) {
    const Result r = run("kphi --phi 25");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.output.find("20.0196"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("calibration"), std::string::npos);
    const Result bad = run("kphi --phi 95");
    EXPECT_EQ(bad.status, 2) << bad.output;
    EXPECT_NE(bad.output.find("phi"), std::string::npos) << bad.output;
}

TEST(Cli, BadSceneExitsTwoNamesTheKeyAndWritesNothing) {
    const fs::path d = temp_dir("bad");
    std::ifstream in(kTests + "tiny_scene.toml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text.replace(text.find("dt_rayleigh = 0.4"), 17, "dt_rayleigh = 4.0");
    const fs::path scene = fs::path(kTests) / ("bad_scene_" + std::to_string(getpid()) + ".toml");
    std::ofstream(scene) << text;
    const fs::path out = d / "run.h5";
    const Result r = run("simulate " + scene.string() + " -o " + out.string());
    fs::remove(scene);
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("numerics.dt_rayleigh"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out.string() + ".partial"));
    EXPECT_EQ(run("simulate no_such.toml -o " + out.string()).status, 2);
    EXPECT_FALSE(fs::exists(out));
    fs::remove_all(d);
}

TEST(Cli, InfoOnMissingOrForeignFilesExitsTwo) {
    const fs::path d = temp_dir("info");
    EXPECT_EQ(run("info " + (d / "none.h5").string()).status, 2);
    std::ofstream(d / "text.h5") << "not hdf5";
    const Result r = run("info " + (d / "text.h5").string());
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.output.find("not an HDF5 file"), std::string::npos) << r.output;
    fs::remove_all(d);
}

TEST(Cli, SimulateWritesACompleteRunWithSeriesAndFrames) {
    const fs::path d = temp_dir("sim");
    const fs::path out = d / "run.h5";
    const Result r = run("--quiet simulate " + kTests + "tiny_scene.toml -o " + out.string());
    ASSERT_EQ(r.status, 0) << r.output;
    RunReader rr(out.string());
    const Series s = rr.series();
    ASSERT_GT(s.size(), 10u);
    // The cone ends at base burial + margin: z_b = 8 mm / tan 60 deg = 4.62 mm, + 2 mm.
    EXPECT_NEAR(s.tip_depth.back(), 8e-3 / std::tan(60 * kPi / 180) + 2e-3, 1e-4);
    EXPECT_GT(s.force_z.back(), 0.0);        // the bed resists the push
    EXPECT_EQ(rr.frame_names().size(), 3u);  // two frame depths + the end state
    EXPECT_GT(rr.scalar("bed", "grains"), 200);
    const Result i = run("info " + out.string());
    EXPECT_EQ(i.status, 0);
    EXPECT_NE(i.output.find("complete"), std::string::npos) << i.output;
    fs::remove_all(d);
}

// --bed-cache: the first run prepares the bed and stores it, the second loads it and pushes
// the cone through the same grains, sample for sample.
TEST(Cli, SimulateWithABedCacheReusesTheSettledBed) {
    const fs::path d = temp_dir("bedcache");
    const std::string cache = (d / "beds").string();
    const auto simulate = [&](const std::string& name) {
        return run("simulate " + kTests + "tiny_scene.toml -o " + (d / name).string() +
                   " --bed-cache " + cache);
    };
    const Result first = simulate("first.h5");
    ASSERT_EQ(first.status, 0) << first.output;
    EXPECT_EQ(first.output.find("loaded from the cache"), std::string::npos) << first.output;
    ASSERT_TRUE(fs::exists(cache));
    EXPECT_FALSE(fs::is_empty(cache));
    const Result second = simulate("second.h5");
    ASSERT_EQ(second.status, 0) << second.output;
    EXPECT_NE(second.output.find("loaded from the cache"), std::string::npos) << second.output;
    const Series a = RunReader((d / "first.h5").string()).series();
    const Series b = RunReader((d / "second.h5").string()).series();
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.tip_depth, b.tip_depth);
    EXPECT_EQ(a.force_z, b.force_z);
    fs::remove_all(d);
}

// The bench's paired measurement pushes the same cone through the whole push in segments of
// 2000 steps, one thread count after the other: it must cover exactly the steps of a whole
// push (none lost or repeated at a switch) and count only full-length pairs. The tiny bed
// runs both counts on one thread (too few grains for two), so the ratios stay near 1.
TEST(Cli, BenchAlternatesThreadCountsOverTheWholePush) {
    const Result r = run("bench --scene " + kTests + "tiny_scene.toml --steps 5000");
    ASSERT_EQ(r.status, 0) << r.output;
    std::smatch whole, paired;
    ASSERT_TRUE(std::regex_search(r.output, whole, std::regex(R"(threads 1: (\d+) steps)")))
        << r.output;
    ASSERT_TRUE(std::regex_search(
        r.output, paired,
        std::regex(R"(alternating: (\d+) steps in segments of 2000 on 1 and 2 threads )"
                   R"(\((\d+) and (\d+) steps\): .* paired speed-up ([0-9.]+)x \((\d+) pairs)")))
        << r.output;
    const long steps = std::stol(whole[1]), on1 = std::stol(paired[2]), on2 = std::stol(paired[3]);
    EXPECT_EQ(std::stol(paired[1]), steps);
    EXPECT_EQ(on1 + on2, steps);
    // Segments 1, 2, 1, 2, ... of 2000 steps (a segment ends at the first sample at or after
    // its 2000th step, less than 200 later), the last one short: the counts differ by less
    // than a segment, and every 2-thread segment but a short last one makes a pair.
    EXPECT_LT(std::abs(on1 - on2), 2200);
    const long pairs = std::stol(paired[5]);
    EXPECT_GE(pairs, on2 / 2200);
    EXPECT_LE(pairs, (on2 + 1000) / 2000);
    EXPECT_GT(std::stod(paired[4]), 0.5);
    EXPECT_LT(std::stod(paired[4]), 2.0);
}

// bench --scaling ends with the per-thread cost per particle-step at its largest bed over that at
// its smallest, which the throughput goal reads: the ratio of the two costs it printed above,
// whatever the order of --sizes (here the largest first).
TEST(Cli, BenchScalingStatesTheCostOfTheLargestBedOverTheSmallest) {
    const Result r = run("--threads 1 bench --scaling --scene " + kTests +
                         "tiny_scene.toml --sizes 1000 1 --steps 40");
    ASSERT_EQ(r.status, 0) << r.output;
    const std::regex point(
        R"(N = +(\d+) .*?1 thread\(s\): [0-9.]+ s, ([0-9.e+-]+) s per particle)");
    std::vector<std::pair<long, double>> points;
    for (auto it = std::sregex_iterator(r.output.begin(), r.output.end(), point);
         it != std::sregex_iterator(); ++it)
        points.emplace_back(std::stol((*it)[1]), std::stod((*it)[2]));
    ASSERT_EQ(points.size(), 2u) << r.output;
    // 2 x 2 tiles of about 280 grains for 1000, then 1 tile.
    const auto [large, small] = std::pair{points[0], points[1]};
    EXPECT_EQ(large.first, 4 * small.first);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(
        r.output, m,
        std::regex(R"(per-thread cost per particle-step at N = (\d+) over N = (\d+): ([0-9.]+)x)")))
        << r.output;
    EXPECT_EQ(std::stol(m[1]), large.first);
    EXPECT_EQ(std::stol(m[2]), small.first);
    // The costs are printed to four significant digits (each within 5e-4 of itself, so their
    // ratio within about 1e-3 of itself), the ratio to two decimals (0.005): with some slack.
    const double ratio = large.second / small.second;
    EXPECT_NEAR(std::stod(m[3]), ratio, 0.006 + 2e-3 * ratio) << r.output;
}

}  // namespace
}  // namespace conepen
