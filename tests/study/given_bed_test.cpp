// `conepen simulate` from a given bed (scene key bed.grains): the push starts from exactly the
// grains of a conepen run file, or of a LIGGGHTS dump to its print precision, skipping the bed
// preparation; grains outside the box, overlapping grains and a box of another size are refused
// with the file, line, grain id, value and allowed range.
#include "study/given_bed.hpp"

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "../input_error_message.hpp"
#include "core/scene.hpp"
#include "io/grains_source_record.hpp"
#include "io/h5.hpp"
#include "io/run_file.hpp"
#include "study/simulate_run.hpp"

namespace conepen::study {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

// One folder per test process: ctest runs the tests of this file side by side, and each
// process makes its own bed run.
fs::path fresh_dir(const std::string& name) {
    const fs::path dir = fs::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir;
}

// The tiny scene's material and box (~280 grains of Type B scaled 2.5x in 40 x 40 mm).
std::string material_and_bed(const std::string& grains) {
    const std::string src = CONEPEN_SOURCE_DIR;
    return fmt::format(R"([material]
from = "{}/data/materials/B.toml"
youngs_modulus = "0.1 GPa"
[bed]
width = "40 mm"
height = "20 mm"
grain_scale = 2.5
{}
[bed.preparation]
kinetic_energy_per_grain = "1e-8 J"
[numerics]
dt_rayleigh = 0.4
force_every = 20
threads = 1
)",
                       src, grains.empty() ? "" : fmt::format("grains = \"{}\"", grains));
}

// A push from 3 mm above z_s to z_p = 0.5 mm at 0.3 m/s (a few hundred steps) from the bed in
// `grains`, about an axis off the box centre.
std::string push_scene(const std::string& grains) {
    const std::string src = CONEPEN_SOURCE_DIR;
    return "name = \"given\"\n" + material_and_bed(grains) +
           fmt::format(R"([intruder]
from = "{}/data/cones/cone60.toml"
radius = "8 mm"
speed = "0.3 m/s"
start_gap = "3 mm"
stop_depth = "0.5 mm"
axis = ["17 mm", "22 mm"]
)",
                       src);
}

RunOptions quiet_one_thread() {
    RunOptions o;
    o.threads = 1;
    o.quiet = true;
    o.checkpoint_every_s = 0;
    return o;
}

// A settled bed of the tiny scene as a run of kind = "bed", made once per test program.
const fs::path& bed_run() {
    static const fs::path path = [] {
        const fs::path dir = fresh_dir("given_bed_source");
        const Scene sc = load_scene_string(
            "name = \"bed\"\nkind = \"bed\"\n" + material_and_bed(""), (dir / "bed.toml").string());
        simulate_scene(sc, (dir / "bed.h5").string(), quiet_one_thread(), "",
                       CheckpointUse::refuse);
        return dir / "bed.h5";
    }();
    return path;
}

Frame bed_frame() {
    const RunReader run(bed_run().string());
    return run.read_frame(run.frame_names().front());
}

// The frame as a LIGGGHTS dump: ids from 1, in reverse order, positions shifted by the box's
// lower bounds (-20 mm, -20 mm), %g numbers, no angular velocity columns.
std::string dump_of(const Frame& f, double width = 0.04) {
    std::string s = fmt::format(
        "ITEM: TIMESTEP\n4000\nITEM: NUMBER OF ATOMS\n{}\nITEM: BOX BOUNDS pp pp ff\n"
        "-2.0000000000000000e-02 {:.16e}\n-2.0000000000000000e-02 2.0000000000000000e-02\n"
        "0.0000000000000000e+00 1.0000000000000000e-01\nITEM: ATOMS id type x y z vx vy vz "
        "radius \n",
        f.size(), width - 0.02);
    for (std::size_t k = f.size(); k-- > 0;)
        s += fmt::format("{} 1 {:g} {:g} {:g} {:g} {:g} {:g} {:g} \n", f.id[k] + 1,
                         f.position[3 * k] - 0.02, f.position[3 * k + 1] - 0.02,
                         f.position[3 * k + 2], f.velocity[3 * k], f.velocity[3 * k + 1],
                         f.velocity[3 * k + 2], f.radius[k]);
    return s;
}

std::string write(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

Scene scene_in(const fs::path& dir, const std::string& grains) {
    return load_scene_string(push_scene(grains), (dir / "push.toml").string());
}

TEST(GivenBed, PushStartsFromExactlyTheGrainsOfAConepenRunFile) {
    const fs::path dir = fresh_dir("given_bed_run");
    fs::copy_file(bed_run(), dir / "bed.h5");
    const Scene sc = scene_in(dir, "bed.h5");
    ASSERT_EQ(sc.bed.grains, (dir / "bed.h5").string());

    dem::System s = dem::system_for_scene(sc, 1);
    const dem::BedReport rep = place_bed_file(s, read_bed_file(sc.bed.grains), sc);
    const Frame f = bed_frame();
    ASSERT_EQ(s.particles.size(), f.size());
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const auto k = static_cast<std::size_t>(s.particles.id[i]);
        const dem::Vec3 &x = s.particles.position[i], &v = s.particles.velocity[i],
                        &w = s.particles.omega[i];
        EXPECT_EQ(s.particles.radius[i], f.radius[k]);
        EXPECT_EQ((std::array{x.x, x.y, x.z}),
                  (std::array{f.position[3 * k], f.position[3 * k + 1], f.position[3 * k + 2]}));
        EXPECT_EQ((std::array{v.x, v.y, v.z}),
                  (std::array{f.velocity[3 * k], f.velocity[3 * k + 1], f.velocity[3 * k + 2]}));
        EXPECT_EQ((std::array{w.x, w.y, w.z}),
                  (std::array{f.angular_velocity[3 * k], f.angular_velocity[3 * k + 1],
                              f.angular_velocity[3 * k + 2]}));
        EXPECT_DOUBLE_EQ(s.particles.mass(i),
                         sc.material.density * 4.0 / 3.0 * kPi * std::pow(f.radius[k], 3));
    }
    // Measured by the code that measures conepen's own beds, about the scene's axis.
    EXPECT_DOUBLE_EQ(rep.axis_x, 0.017);
    EXPECT_DOUBLE_EQ(rep.axis_y, 0.022);
    EXPECT_GT(rep.surface_z, 0.01);
    EXPECT_LT(rep.surface_z, 0.03);

    const std::string out = (dir / "push.h5").string();
    simulate_scene(sc, out, quiet_one_thread(), "", CheckpointUse::refuse);
    const RunReader run(out);
    EXPECT_EQ(run.scalar("bed", "surface_z"), rep.surface_z);
    EXPECT_DOUBLE_EQ(run.scalar("bed", "axis_x"), 0.017);
    EXPECT_FALSE(run.has_scalar("bed", "preparation_time"));
    const Series series = run.series();
    ASSERT_GT(series.size(), 5u);
    EXPECT_NEAR(series.tip_z.front(), rep.surface_z + 0.003, 1e-12);
    EXPECT_NEAR(series.tip_depth.back(), 0.0005, 1e-4);
    const h5::Handle h = h5::open_read_only(out);
    const auto src = read_grains_source(h.get());
    ASSERT_TRUE(src.has_value());
    EXPECT_EQ(src->format, "conepen-run");
    EXPECT_EQ(src->file, (dir / "bed.h5").string());
    EXPECT_EQ(src->bytes, static_cast<std::int64_t>(fs::file_size(dir / "bed.h5")));
    EXPECT_EQ(src->missing(), "");
    EXPECT_THAT(src->checksum, HasSubstr("lookup3:"));
}

TEST(GivenBed, PushStartsFromTheGrainsOfALiggghtsDumpToItsPrintPrecision) {
    const fs::path dir = fresh_dir("given_bed_dump");
    const Frame f = bed_frame();
    write(dir / "bed.txt", dump_of(f));
    const Scene sc = scene_in(dir, "bed.txt");
    const BedFile b = read_bed_file(sc.bed.grains);
    EXPECT_EQ(b.source.missing(), "omegax omegay omegaz");
    EXPECT_EQ(b.source.step, 4000);
    dem::System s = dem::system_for_scene(sc, 1);
    place_bed_file(s, b, sc);
    ASSERT_EQ(s.particles.size(), f.size());
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
        // Engine id k is the k-th smallest id of the file: here the frame's id k.
        const auto k = static_cast<std::size_t>(s.particles.id[i]);
        const dem::Vec3& x = s.particles.position[i];
        const double xs[3] = {x.x, x.y, x.z};
        for (int a = 0; a < 3; ++a) {
            const double want = f.position[3 * k + a];
            // %g keeps 6 significant digits of the shifted coordinate.
            const double shifted = a < 2 ? want - 0.02 : want;
            EXPECT_NEAR(xs[a], want, 0.5e-5 * std::abs(shifted) + 1e-18) << "grain " << k;
            EXPECT_LE(std::abs(xs[a] - want), b.position_resolution + 1e-17);
        }
        EXPECT_NEAR(s.particles.radius[i], f.radius[k], 0.5e-5 * f.radius[k]);
        EXPECT_EQ(s.particles.omega[i].x, 0.0);
    }

    const std::string out = (dir / "push.h5").string();
    simulate_scene(sc, out, quiet_one_thread(), "", CheckpointUse::refuse);
    const RunReader run(out);
    EXPECT_GT(run.series().size(), 5u);
    const h5::Handle h = h5::open_read_only(out);
    const auto src = read_grains_source(h.get());
    ASSERT_TRUE(src.has_value());
    EXPECT_EQ(src->format, "liggghts-dump");
    EXPECT_EQ(src->step, 4000);
    EXPECT_TRUE(src->velocity);
    EXPECT_FALSE(src->angular_velocity);
    EXPECT_EQ(h5::read_string(h.get(), "bed_source/missing"), "omegax omegay omegaz");
}

// A dump of three grains of radius 2 mm, numbers of 6 significant digits (as %g writes them),
// box bounds as LAMMPS writes them (%.16e).
std::string small_dump(const std::string& rows, double x_hi = 0.04) {
    return fmt::format(
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n3\nITEM: BOX BOUNDS pp pp ff\n{:.16e} {:.16e}\n"
        "{:.16e} {:.16e}\n{:.16e} {:.16e}\nITEM: ATOMS id radius x y z\n{}",
        0.0, x_hi, 0.0, 0.04, 0.0, 0.05, rows);
}
// One atom line: id, radius, x, y, z with 6 significant digits.
std::string row(int id, double x, double y, double z, double r = 0.002) {
    return fmt::format("{} {:.5e} {:.5e} {:.5e} {:.5e}\n", id, r, x, y, z);
}
const std::string kRows =
    row(5, 0.01, 0.01, 0.002) + row(7, 0.02, 0.01, 0.002) + row(9, 0.03, 0.01, 0.002);

std::string refusal(const std::string& dump_text, const std::string& name) {
    const fs::path dir = fresh_dir("given_bed_refusal");
    write(dir / name, dump_text);
    const Scene sc = scene_in(dir, name);
    return conepen::test::input_error_message(
        [&] { check_bed_file(read_bed_file(sc.bed.grains), sc); });
}

TEST(GivenBed, AWellFormedSmallBedPassesTheChecks) {
    EXPECT_EQ(refusal(small_dump(kRows), "ok.txt"), "<no InputError thrown>");
}

TEST(GivenBed, GrainsOutsideTheBoxAreRefused) {
    const std::string x =
        refusal(small_dump(row(5, 0.010, 0.010, 0.002) + row(7, 0.0401, 0.010, 0.002) +
                           row(9, 0.030, 0.010, 0.002)),
                "x.txt");
    EXPECT_THAT(x, HasSubstr("x.txt:11: key 'grain id 7' = x - x_lo = 0.0401 m"));
    EXPECT_THAT(x, HasSubstr("outside the periodic cell (allowed: [0, 0.04) m"));
    const std::string floor =
        refusal(small_dump(row(5, 0.010, 0.010, 0.0018) + row(7, 0.020, 0.010, 0.002) +
                           row(9, 0.030, 0.010, 0.002)),
                "floor.txt");
    EXPECT_THAT(floor, HasSubstr("floor.txt:10: key 'grain id 5' = z = 0.0018 m, r = 0.002 m"));
    EXPECT_THAT(floor, HasSubstr("below the floor"));
    EXPECT_THAT(floor, HasSubstr("allowed: z >= r (1 - numerics.max_overlap) = 0.0019 m"));
    const std::string top =
        refusal(small_dump(row(5, 0.010, 0.010, 0.002) + row(7, 0.020, 0.010, 0.002) +
                           row(9, 0.030, 0.010, 0.0495)),
                "top.txt");
    EXPECT_THAT(top, HasSubstr("top.txt:12: key 'grain id 9' = z + r = 0.0515 m"));
    EXPECT_THAT(top, HasSubstr("above the top of the file's box (allowed: <= 0.05 m)"));
}

TEST(GivenBed, OverlappingGrainsAreRefused) {
    // 3.9 mm apart: delta / r = 0.05 is the guard; 3.7 mm gives 0.15.
    const std::string m =
        refusal(small_dump(row(5, 0.010, 0.010, 0.002) + row(7, 0.0137, 0.010, 0.002) +
                           row(9, 0.030, 0.010, 0.002)),
                "overlap.txt");
    EXPECT_THAT(m, HasSubstr("overlap.txt:10: key 'grain id 5' = delta / min(r_i, r_j) = 0.15"));
    EXPECT_THAT(m, HasSubstr("with grain id 7: two grains overlap beyond the scene's overlap "
                             "guard (allowed: <= numerics.max_overlap = 0.05)"));
    // Across the periodic side: x = 1 mm and x = 38.7 mm are 2.3 mm apart.
    const std::string p =
        refusal(small_dump(row(5, 0.001, 0.010, 0.002) + row(7, 0.0387, 0.010, 0.002) +
                           row(9, 0.020, 0.010, 0.002)),
                "periodic.txt");
    EXPECT_THAT(p, HasSubstr("key 'grain id 5' = delta / min(r_i, r_j) = 0.85 with grain id 7"));
}

TEST(GivenBed, ABoxOfAnotherSizeIsRefused) {
    const std::string m = refusal(small_dump(kRows, 0.0401), "wide.txt");
    EXPECT_THAT(m, HasSubstr("wide.txt: key 'box x extent' = 0.0401 m: the file's box does not "
                             "match the scene's bed.width = 0.04 m"));
    const std::string ff = refusal(
        "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n1\nITEM: BOX BOUNDS ff pp ff\n0 0.04\n0 "
        "0.04\n0 0.05\nITEM: ATOMS id radius x y z\n1 0.002 0.01 0.01 0.002\n",
        "walls.txt");
    EXPECT_THAT(ff, HasSubstr("key 'BOX BOUNDS x' = ff: the dump's box is not periodic"));
    // Within the tolerance (1e-6 of the width) the box matches.
    EXPECT_EQ(refusal(small_dump(kRows, 0.04000003), "close.txt"), "<no InputError thrown>");
}

TEST(GivenBed, ARunFileWithoutAFrameOfTheBedIsRefused) {
    const fs::path dir = fresh_dir("given_bed_pushed");
    // The push's own run file: its only frames have the cone in the bed.
    fs::copy_file(bed_run(), dir / "bed.h5");
    const std::string pushed = (dir / "push.h5").string();
    simulate_scene(scene_in(dir, "bed.h5"), pushed, quiet_one_thread(), "", CheckpointUse::refuse);
    const std::string m = conepen::test::input_error_message([&] { read_bed_file(pushed); });
    EXPECT_THAT(m, HasSubstr("push.h5: key 'frames'"));
    EXPECT_THAT(m, HasSubstr("holds no frame of the bed before the cone entered it"));
}

}  // namespace
}  // namespace conepen::study
