// `conepen import-liggghts --scene --dump --force`: a LIGGGHTS run conepen did not write (the
// committed outputs of data/liggghts/foreign_example/in.cone) through the command line, and
// the refusals of a mixed or incomplete command (exit 2, nothing written).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "run_conepen.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSrc = CONEPEN_SOURCE_DIR;
const std::string kArgs = "import-liggghts --scene " + kSrc +
                          "/data/liggghts/foreign_example/scene.toml --dump " + kSrc +
                          "/tests/liggghts/foreign/dump.*.txt --force " + kSrc +
                          "/tests/liggghts/foreign/force.txt --tip-start-z 0.014 ";

TEST(LiggghtsForeignCli, ImportsAForeignRunAndRefusesMixedOrIncompleteForms) {
    const fs::path dir = fs::path(::testing::TempDir()) / "foreign_cli";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::string out = (dir / "run.h5").string();
    const auto ok =
        testing::run(kArgs + "--force-columns 'fx=f_cone[1],fy=f_cone[2],fz=f_cone[3]' -o " + out);
    EXPECT_EQ(ok.status, 0) << ok.output;
    EXPECT_THAT(ok.output, HasSubstr("400 grains, bed at timestep 0, 31 force samples, 4 frames "
                                     "(the dumps have no angular velocities: not stored)"));
    EXPECT_EQ(testing::run("info " + out).status, 0);

    const std::string bad = (dir / "bad.h5").string();
    const auto no_map = testing::run(kArgs + "-o " + bad);
    EXPECT_EQ(no_map.status, 2);
    EXPECT_THAT(no_map.output, HasSubstr("lacks required column(s) fx, fy, fz"));
    const auto mixed = testing::run(kArgs + dir.string() + " -o " + bad);
    EXPECT_EQ(mixed.status, 2);
    EXPECT_THAT(mixed.output,
                HasSubstr("give either a deck directory or --scene, --dump and --force"));
    const auto no_force = testing::run("import-liggghts --scene " + kSrc +
                                       "/data/liggghts/foreign_example/scene.toml --dump " + kSrc +
                                       "/tests/liggghts/foreign/dump.0.txt -o " + bad);
    EXPECT_EQ(no_force.status, 2);
    EXPECT_THAT(no_force.output, HasSubstr("key '--force'"));
    const auto bad_map = testing::run(kArgs + "--force-columns fq=3 -o " + bad);
    EXPECT_EQ(bad_map.status, 2);
    EXPECT_THAT(bad_map.output, HasSubstr("key '--force-columns' = fq: unknown quantity"));
    EXPECT_FALSE(fs::exists(bad));
}

}  // namespace
}  // namespace conepen
