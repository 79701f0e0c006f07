// Import of a LIGGGHTS run that conepen did not write: the committed outputs of
// data/liggghts/foreign_example/in.cone (tests/liggghts/foreign/, regenerate.sh) read into a run
// file with the scene's material, box and off-centre cone; and each refusal with its message.
#include "study/liggghts_foreign_import.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../input_error_message.hpp"
#include "io/grains_source_record.hpp"
#include "io/h5.hpp"
#include "io/liggghts_dump.hpp"
#include "io/run_file.hpp"

namespace conepen::study {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSrc = CONEPEN_SOURCE_DIR;
const std::string kData = kSrc + "/tests/liggghts/foreign/";
const std::string kScene = kSrc + "/data/liggghts/foreign_example/scene.toml";
const ForceColumns kCone = {{"fx", "f_cone[1]"}, {"fy", "f_cone[2]"}, {"fz", "f_cone[3]"}};

fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

std::string slurp(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

std::string write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
    const auto k = s.find(from);
    EXPECT_NE(k, std::string::npos) << from;
    return s.replace(k, from.size(), to);
}

ForeignImport committed() {
    ForeignImport in;
    in.scene_path = kScene;
    for (const char* step : {"2000", "0", "3000", "1000"})  // any order: sorted by timestep
        in.dumps.push_back(kData + "dump." + step + ".txt");
    in.force_file = kData + "force.txt";
    in.force_columns = kCone;
    in.tip_start_z = 0.014;
    return in;
}

TEST(LiggghtsForeignImport, ReadsTheRunOfADeckConepenDidNotWrite) {
    const fs::path dir = fresh_dir("foreign_import");
    const std::string out = (dir / "run.h5").string();
    const ForeignImportReport rep = import_foreign_liggghts_run(committed(), out);
    EXPECT_EQ(rep.grains, 400);
    EXPECT_EQ(rep.frames, 4u);
    EXPECT_EQ(rep.samples, 31u);
    EXPECT_FALSE(rep.angular_velocity);
    EXPECT_TRUE(rep.velocity);

    const RunReader run(out);
    EXPECT_EQ(run.scalar("bed", "grains"), 400);
    EXPECT_DOUBLE_EQ(run.scalar("bed", "axis_x"), 0.018);
    EXPECT_DOUBLE_EQ(run.scalar("bed", "axis_y"), 0.013);
    EXPECT_EQ(run.scalar("scene", "numerics/dt"), 2e-5);
    EXPECT_FALSE(run.has_scalar("bed", "surface_z_deck"));
    const double z_s = run.scalar("bed", "surface_z");
    EXPECT_GT(z_s, 0.009);
    EXPECT_LT(z_s, 0.013);

    // The series holds the file's forces as written, and the tip from --tip-start-z.
    const ConeForceTrace tr = read_liggghts_force(kData + "force.txt", kCone);
    const Series s = run.series();
    ASSERT_EQ(s.size(), tr.size());
    EXPECT_EQ(s.step, tr.step);
    EXPECT_EQ(s.force_x, tr.force_x);
    EXPECT_EQ(s.force_y, tr.force_y);
    EXPECT_EQ(s.force_z, tr.force_z);
    EXPECT_EQ(s.force_z[13], 0.0384344);  // "1300 0.0033891 -0.00696647 0.0384344"
    EXPECT_EQ(s.tip_z.front(), 0.014);
    EXPECT_NEAR(s.tip_z.back(), 0.014 - 0.1 * 2e-5 * 3000, 1e-15);
    EXPECT_NEAR(s.tip_depth.back(), z_s - s.tip_z.back(), 1e-15);

    // Frames by timestep, the dumps' grains shifted into conepen's box; no angular velocities.
    const auto names = run.frame_names();
    ASSERT_EQ(names.size(), 4u);
    const auto dump0 = read_liggghts_dump(kData + "dump.0.txt", {.require_motion = false});
    for (std::size_t k = 0; k < names.size(); ++k) {
        const Frame f = run.read_frame(names[k]);
        EXPECT_EQ(f.step, static_cast<std::int64_t>(1000 * k));
        EXPECT_EQ(f.size(), 400u);
        EXPECT_TRUE(f.angular_velocity.empty());
        EXPECT_EQ(f.velocity.size(), 3 * f.size());
        EXPECT_NEAR(f.tip_z, 0.014 - 0.1 * 2e-5 * f.step, 1e-15);
        for (const double x : f.position) EXPECT_GE(x, 0.0);
    }
    const Frame bed = run.read_frame(names.front());
    const Frame& d = dump0.front().frame;
    for (std::size_t i = 0; i < 400; ++i) {
        EXPECT_EQ(bed.id[i], d.id[i]);  // the deck sorts by id
        EXPECT_NEAR(bed.position[3 * i], d.position[3 * i] + 0.015, 1e-15);
        EXPECT_NEAR(bed.position[3 * i + 1], d.position[3 * i + 1] + 0.015, 1e-15);
        EXPECT_EQ(bed.position[3 * i + 2], d.position[3 * i + 2]);
    }
    const h5::Handle h = h5::open_read_only(out);
    const auto src = read_grains_source(h.get());
    ASSERT_TRUE(src.has_value());
    EXPECT_EQ(src->file, kData + "dump.0.txt");
    EXPECT_FALSE(src->angular_velocity);
    EXPECT_EQ(h5::read_string(h.get(), "bed_source/missing"), "omegax omegay omegaz");
    EXPECT_EQ(src->bytes, static_cast<std::int64_t>(fs::file_size(kData + "dump.0.txt")));
}

TEST(LiggghtsForeignImport, AHeaderlessForceFileReadsThroughAColumnMap) {
    const fs::path dir = fresh_dir("foreign_headerless");
    std::string text = slurp(kData + "force.txt");
    text = text.substr(text.find("\n0 0 0 0") + 1);  // the two # lines dropped
    ForeignImport in = committed();
    in.force_file = write(dir / "bare.txt", text);
    in.force_columns = {{"step", "1"}, {"fx", "2"}, {"fy", "3"}, {"fz", "4"}};
    import_foreign_liggghts_run(in, (dir / "run.h5").string());
    EXPECT_EQ(RunReader((dir / "run.h5").string()).series().force_z[13], 0.0384344);
    in.force_columns.erase("fz");
    EXPECT_THAT(test::input_error_message(
                    [&] { import_foreign_liggghts_run(in, (dir / "run2.h5").string()); }),
                HasSubstr("bare.txt:1: a file without header lacks required column(s) fz"));
}

// The message of the import of `in` into a fresh folder, which must hold no run file after.
std::string refusal(const ForeignImport& in, const fs::path& dir) {
    const std::string out = (dir / "run.h5").string();
    const std::string m = test::input_error_message([&] { import_foreign_liggghts_run(in, out); });
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out + ".partial"));
    return m;
}

TEST(LiggghtsForeignImport, ForceFilesWithoutTheNeededColumnsOrWithBadDataAreRefused) {
    const fs::path dir = fresh_dir("foreign_force_refusals");
    ForeignImport in = committed();
    in.force_columns.clear();
    EXPECT_THAT(refusal(in, dir),
                HasSubstr("force.txt:2: TimeStep f_cone[1] f_cone[2] f_cone[3]: the header lacks "
                          "required column(s) fx, fy, fz"));
    in = committed();
    const std::string text = slurp(kData + "force.txt");
    in.force_file = write(dir / "letters.txt", replace(text, "\n300 0 0 0", "\n300 0 zero 0"));
    EXPECT_THAT(refusal(in, dir), HasSubstr("letters.txt:6: zero: force is not a number"));
    in.force_file = write(dir / "back.txt", replace(text, "\n300 0 0 0", "\n100 0 0 0"));
    EXPECT_THAT(refusal(in, dir),
                HasSubstr("back.txt:6: 100: step does not increase (previous 200)"));
    in.force_file = kData + "force.txt";
    in.force_columns["fz"] = "f_cone[4]";
    EXPECT_THAT(refusal(in, dir), HasSubstr("force.txt:2: fz=f_cone[4]: mapped name is not a "
                                            "column of the header"));
}

TEST(LiggghtsForeignImport, DumpsOfOtherGrainsOrOfAnotherBoxAreRefused) {
    const fs::path dir = fresh_dir("foreign_dump_refusals");
    const std::string d2000 = slurp(kData + "dump.2000.txt");
    ForeignImport in = committed();
    // One grain fewer.
    std::string fewer = replace(d2000, "NUMBER OF ATOMS\n400\n", "NUMBER OF ATOMS\n399\n");
    fewer = fewer.substr(0, fewer.rfind('\n', fewer.size() - 2) + 1);
    in.dumps[0] = write(dir / "dump.2000.txt", fewer);
    EXPECT_THAT(refusal(in, dir), HasSubstr("dump.2000.txt: timestep 2000: 399 grains: the dump "
                                            "holds another number of grains than the bed"));
    // Another id: the first id that differs (sorted) is named, at its line.
    const std::size_t at = d2000.find("\n7 1 ");
    ASSERT_NE(at, std::string::npos);
    in.dumps[0] = write(dir / "dump.2000.txt", std::string(d2000).replace(at, 5, "\n7001 1 "));
    EXPECT_THAT(refusal(in, dir),
                HasSubstr("dump.2000.txt:17: timestep 2000: id 8: the dump holds other grain "
                          "ids than the bed"));
    // Two dumps of one timestep.
    in = committed();
    in.dumps.push_back(write(dir / "again.txt", d2000));
    EXPECT_THAT(refusal(in, dir), HasSubstr("two dumps of one timestep"));
    // A scene whose box is wider than the dumps'.
    in = committed();
    const std::string scene = replace(slurp(kScene), "width = \"30 mm\"", "width = \"31 mm\"");
    in.scene_path = write(dir / "scene.toml", scene);
    EXPECT_THAT(refusal(in, dir),
                HasSubstr("dump.0.txt: key 'box x extent' = 0.03 m: the file's box does not "
                          "match the scene's bed.width = 0.031 m"));
}

}  // namespace
}  // namespace conepen::study
