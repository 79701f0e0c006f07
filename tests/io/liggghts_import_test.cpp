// Import of a LIGGGHTS deck run into a run file: a real deck (write_liggghts_deck) whose run
// outputs are written by the test from a known grain lattice, so that every /bed, /series and
// /frames value has a closed form; and malformed or unfinished runs, which must fail naming the
// file (and line) and leave nothing behind.
#include "io/liggghts_import.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "core/error.hpp"
#include "core/scene.hpp"
#include "core/units.hpp"
#include "io/run_file.hpp"

namespace conepen {
namespace {

namespace fs = std::filesystem;

// 20 x 20 mm periodic box, one grain size (1.5 mm), a 45 deg cone of R = 5 mm at 0.1 m/s.
constexpr const char* kScene = R"(name = "import_lattice"
[material]
from = "../materials/B.toml"
diameters = ["1.5 mm"]
number_ratio = [1]
[bed]
width = "20 mm"
depth = "20 mm"
height = "12 mm"
packing_fraction = 0.2208932
[intruder]
from = "../cones/cone45.toml"
radius = "5 mm"
speed = "100 mm/s"
start_gap = "1 mm"
margin = "1 mm"
[numerics]
dt_rayleigh = 0.5
force_every = 100
[outputs]
frame_depths = ["2 mm", "4 mm"]
)";

constexpr double kSpacing = 2e-3;    // lattice spacing a [m]
constexpr double kRadius = 0.75e-3;  // grain radius r [m]
constexpr int kColumns = 10, kLayers = 6;

// Simple cubic lattice, centres at a/2 + k a: 10 x 10 columns fill the 20 mm box, 6 layers.
Frame lattice(std::int64_t step) {
    Frame f;
    f.step = step;
    std::int64_t id = 1;
    for (int k = 0; k < kLayers; ++k)
        for (int j = 0; j < kColumns; ++j)
            for (int i = 0; i < kColumns; ++i) {
                f.id.push_back(id);
                f.radius.push_back(kRadius);
                f.position.insert(f.position.end(), {kSpacing * (i + 0.5), kSpacing * (j + 0.5),
                                                     kSpacing * (k + 0.5)});
                const double v = 1e-4 * static_cast<double>(id);
                f.velocity.insert(f.velocity.end(), {v, -v, 2 * v});
                f.angular_velocity.insert(f.angular_velocity.end(), {3 * v, 0.0, -v});
                ++id;
            }
    return f;
}

// A LIGGGHTS text dump with its columns in another order than the deck's and trailing spaces.
void write_dump(const fs::path& path, const Frame& f) {
    std::ofstream o(path);
    o << "ITEM: TIMESTEP\n" << f.step << "\nITEM: NUMBER OF ATOMS\n" << f.size() << "\n";
    o << "ITEM: BOX BOUNDS pp pp ff\n0 0.02 \n0 0.02 \n0 0.05 \n";
    o << "ITEM: ATOMS x y z id type radius omegax omegay omegaz vx vy vz \n";
    for (std::size_t i = 0; i < f.size(); ++i) {
        const auto* p = &f.position[3 * i];
        const auto* v = &f.velocity[3 * i];
        const auto* w = &f.angular_velocity[3 * i];
        o << fmt::format("{:g} {:g} {:g} {} 1 {:g} {:g} {:g} {:g} {:g} {:g} {:g} \n", p[0], p[1],
                         p[2], f.id[i], f.radius[i], w[0], w[1], w[2], v[0], v[1], v[2]);
    }
}

class LiggghtsImport : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("conepen_import_test_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        in_.scene =
            load_scene_string(kScene, std::string(CONEPEN_SOURCE_DIR) + "/data/scenes/x.toml");
        in_.scene_scalars = {{"bed/width", {0.02, "m"}}, {"intruder/radius", {0.005, "m"}}};
        in_.provenance.compiler = "LIGGGHTS (test)";
        in_.provenance.threads = 1;
        plan_ = write_liggghts_deck(in_.scene, deck().string(), {});
        write_dump(deck() / plan_.bed_file, lattice(0));
        for (const auto& fr : plan_.frames) write_dump(deck() / fr.file, lattice(fr.step));
        write_force(plan_.penetration_steps);
    }
    void TearDown() override { fs::remove_all(dir_); }

    fs::path deck() const { return dir_ / "deck"; }
    std::string out() const { return (dir_ / "run.h5").string(); }
    double per_step() const { return in_.scene.intruder.speed * plan_.dt; }

    // fz = 1e3 N/m^2 z_p^2 once the tip is in the bed, fx = step * 1e-6 N, ke, contacts.
    void write_force(std::int64_t last_step) {
        std::ofstream o(deck() / "force.txt");
        o << "# step time tip_z tip_depth fx fy fz ke contacts\n";
        for (std::int64_t s = 100; s <= last_step; s += 100) {
            const double depth = s * per_step() - in_.scene.intruder.start_gap;
            o << fmt::format("{} {:.15g} {:.15g} {:.15g} {:.15g} 0 {:.15g} {:.15g} {}\n", s,
                             s * plan_.dt, kZs - depth, depth, 1e-6 * s,
                             1e3 * std::max(0.0, depth) * std::max(0.0, depth), 1e-7 * s, s / 10);
        }
    }

    // The deck's surface: twice the mean height of the 6-layer lattice = 6 a = 12 mm.
    static constexpr double kZs = kLayers * kSpacing;
    fs::path dir_;
    LiggghtsImportInputs in_;
    DeckPlan plan_;
};

TEST_F(LiggghtsImport, LatticeBedSeriesAndFramesHaveTheirClosedForms) {
    const LiggghtsImportReport rep = import_liggghts_run(deck().string(), in_, out());
    EXPECT_FALSE(fs::exists(out() + ".partial"));
    const RunReader r(out());
    EXPECT_EQ(r.status(), "complete");
    EXPECT_EQ(r.resolved_toml(), in_.scene.resolved_toml);
    EXPECT_DOUBLE_EQ(r.scalar("scene", "bed/width"), 0.02);

    // /bed: d = 1.5 mm. The scene's psi is the lattice's own, 4/3 pi r^3 / a^3 = 0.2208932, so
    // the flat-bed height is 6 a = 12 mm and the slab [2d, 12 mm - 2d] = [3, 9] mm spans three
    // lattice periods: the exact sphere-slab sum gives that packing again, and the second pass
    // too. The %g positions carry 6 digits (1e-6 relative), hence 1e-5.
    EXPECT_EQ(rep.grains, kColumns * kColumns * kLayers);
    EXPECT_DOUBLE_EQ(r.scalar("bed", "grains"), 600.0);
    EXPECT_NEAR(r.scalar("bed", "mean_diameter"), 1.5e-3, 1e-12);
    EXPECT_NEAR(r.scalar("bed", "surface_z_deck"), kZs, 1e-12);
    const double psi_lattice = 4.0 / 3.0 * kPi * std::pow(kRadius / kSpacing, 3);
    EXPECT_NEAR(psi_lattice, 0.2208932, 1e-7);
    EXPECT_NEAR(r.scalar("bed", "psi_bulk"), psi_lattice, 1e-5);
    EXPECT_DOUBLE_EQ(r.scalar("bed", "axis_x"), 0.01);
    EXPECT_DOUBLE_EQ(r.scalar("bed", "axis_y"), 0.01);
    // conepen's surface at the axis: columns inside rc = max(R, 10 d) = 15 mm, capped at half
    // the box (10 mm), counted by hand above the plane 2 d = 3 mm, which cuts the second layer
    // (centres at 3 mm) in half: 3 mm + n_col columns x 4.5 grains of 4/3 pi r^3 / (psi pi rc^2).
    int n_col = 0;
    for (int i = 0; i < kColumns; ++i)
        for (int j = 0; j < kColumns; ++j) {
            const double dx = kSpacing * (i + 0.5) - 0.01, dy = kSpacing * (j + 0.5) - 0.01;
            n_col += dx * dx + dy * dy < 1e-4;
        }
    EXPECT_EQ(n_col, 80);  // odd-mm offsets with dx^2 + dy^2 < 100 mm^2
    const double z_s = 3e-3 + n_col * (kLayers - 1.5) * 4.0 / 3.0 * kPi * std::pow(kRadius, 3) /
                                  (psi_lattice * kPi * 1e-4);
    EXPECT_NEAR(z_s, 3e-3 + 9e-3 * 80 / (kPi * 25), 1e-12);  // 80 of 100 columns on pi 25 a^2
    EXPECT_NEAR(r.scalar("bed", "surface_z"), z_s, 1e-5 * z_s);
    EXPECT_NEAR(rep.surface_z, r.scalar("bed", "surface_z"), 0.0);

    // /series: every sample of the force file, depths from the step.
    const Series s = r.series();
    ASSERT_EQ(s.size(), static_cast<std::size_t>(plan_.penetration_steps / 100));
    for (std::size_t i = 0; i < s.size(); ++i) {
        const std::int64_t step = 100 * static_cast<std::int64_t>(i + 1);
        ASSERT_EQ(s.step[i], step);
        // The deck's depth below its 12 mm surface, and conepen's below z_s.
        const double depth = step * per_step() - 1e-3;
        EXPECT_NEAR(s.tip_z[i], kZs - depth, 1e-12);
        EXPECT_NEAR(s.tip_depth[i], rep.surface_z - s.tip_z[i], 1e-12);
        EXPECT_NEAR(s.time[i], step * plan_.dt, 1e-15);
        EXPECT_NEAR(s.force_x[i], 1e-6 * step, 1e-15);
        EXPECT_NEAR(s.force_z[i], 1e3 * std::max(0.0, depth) * std::max(0.0, depth), 1e-15);
        EXPECT_NEAR(s.kinetic_energy[i], 1e-7 * step, 1e-18);
        EXPECT_EQ(s.contact_count[i], step / 10);
    }

    // /frames: the two frame depths; tip from the manifest; grains as dumped (column order of
    // the dump differs from the deck's).
    const auto names = r.frame_names();
    ASSERT_EQ(names.size(), 2u);
    ASSERT_EQ(rep.frames, 2u);
    for (std::size_t k = 0; k < names.size(); ++k) {
        const Frame f = r.read_frame(names[k]);
        EXPECT_EQ(f.step, plan_.frames[k].step);
        EXPECT_NEAR(f.tip_z, kZs + 1e-3 - f.step * per_step(), 1e-12);
        // The frame depths, below the deck's surface.
        EXPECT_NEAR(kZs - f.tip_z, (k + 1) * 2e-3, 0.5 * per_step());
        EXPECT_NEAR(f.tip_depth, rep.surface_z - f.tip_z, 1e-12);
        EXPECT_NEAR(f.time, f.step * plan_.dt, 1e-15);
        const Frame want = lattice(f.step);
        ASSERT_EQ(f.id, want.id);
        for (std::size_t i = 0; i < 3 * f.size(); ++i) {
            ASSERT_NEAR(f.position[i], want.position[i], 1e-6 * 0.012);
            ASSERT_NEAR(f.velocity[i], want.velocity[i], 1e-5 * std::abs(want.velocity[i]));
            ASSERT_NEAR(f.angular_velocity[i], want.angular_velocity[i],
                        1e-5 * std::abs(want.angular_velocity[i]));
        }
    }
    EXPECT_EQ(r.provenance().compiler, "LIGGGHTS (test)");
}

TEST_F(LiggghtsImport, MalformedDumpNamesFileAndLineAndLeavesNothing) {
    const fs::path bad = deck() / plan_.frames[1].file;
    std::ifstream in(bad);
    std::string text((std::istreambuf_iterator<char>(in)), {});
    in.close();
    // Line 12 is the third atom line (9 header lines); spoil its z.
    std::size_t at = 0;
    for (int l = 1; l < 12; ++l) at = text.find('\n', at) + 1;
    const std::size_t z = text.find(' ', text.find(' ', at) + 1) + 1;
    text.replace(z, text.find(' ', z) - z, "0.00x5");
    std::ofstream(bad) << text;
    try {
        import_liggghts_run(deck().string(), in_, out());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(bad.string() + ":12:"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("0.00x5"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out()));
    EXPECT_FALSE(fs::exists(out() + ".partial"));
}

TEST_F(LiggghtsImport, UnfinishedRunIsRefused) {
    write_force(plan_.penetration_steps / 2);  // LIGGGHTS stopped half way
    try {
        import_liggghts_run(deck().string(), in_, out());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("force.txt"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("did not finish"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out()));
    EXPECT_FALSE(fs::exists(out() + ".partial"));
}

TEST_F(LiggghtsImport, DumpOfAnotherBedIsRefused) {
    // A frame that lost a grain: refused while writing frames, the partial file removed.
    Frame f = lattice(plan_.frames[0].step);
    f.id.pop_back();
    f.radius.pop_back();
    for (auto* v : {&f.position, &f.velocity, &f.angular_velocity}) v->resize(v->size() - 3);
    write_dump(deck() / plan_.frames[0].file, f);
    EXPECT_THROW(import_liggghts_run(deck().string(), in_, out()), InputError);
    EXPECT_FALSE(fs::exists(out()));
    EXPECT_FALSE(fs::exists(out() + ".partial"));
    // A bed whose 2 <z> is not the z_s of the force file: raised by one grain diameter.
    Frame bed = lattice(0);
    for (std::size_t i = 0; i < bed.size(); ++i) bed.position[3 * i + 2] += 1.5e-3;
    write_dump(deck() / plan_.bed_file, bed);
    try {
        import_liggghts_run(deck().string(), in_, out());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("not the bed of this force file"), std::string::npos)
            << e.what();
    }
}

TEST_F(LiggghtsImport, BedDumpWithoutGrainsIsRefused) {
    // A bed dump of step 0 with no atoms: no psi_bulk and no z_s can be measured on it.
    Frame empty = lattice(0);
    empty.id.clear();
    empty.radius.clear();
    for (auto* v : {&empty.position, &empty.velocity, &empty.angular_velocity}) v->clear();
    write_dump(deck() / plan_.bed_file, empty);
    try {
        import_liggghts_run(deck().string(), in_, out());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("no grains"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find(plan_.bed_file), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(out()));
    EXPECT_FALSE(fs::exists(out() + ".partial"));
}

TEST_F(LiggghtsImport, ManifestErrorsNameTheKey) {
    std::ofstream(deck() / "conepen_deck.json") << R"({"format": "conepen-liggghts-deck",
        "format_version": 1, "scene": "x", "kind": "penetration", "grains": 600,
        "dt": {"value": 1e-6, "units": "ms"}, "ranks": 1, "bed_file": "frames/bed.txt"})";
    try {
        read_deck_manifest(deck().string());
        FAIL() << "no error";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("conepen_deck.json"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("key 'dt.units' = ms"), std::string::npos) << e.what();
    }
    EXPECT_THROW(read_deck_manifest((dir_ / "nowhere").string()), InputError);
}

TEST(LiggghtsScreenLog, MarkersAndWallTime) {
    const fs::path p =
        fs::temp_directory_path() / ("conepen_screen_" + std::to_string(::getpid()) + ".txt");
    std::ofstream(p) << "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled 2019)\n"
                        "conepen: settle ended at step 25001, KE per grain 9.1e-10 J\n"
                        "conepen: relax ended at step 30001, KE per grain 8.5e-10 J\n"
                        "Loop time of 21.5 on 1 procs for 6871 steps with 1995 atoms\n"
                        "Loop time of 3.25 on 1 procs for 6871 steps with 1995 atoms\n"
                        "Total wall time: 0:01:23\n";
    const LiggghtsScreenLog log = read_liggghts_screen_log(p.string());
    fs::remove(p);
    EXPECT_EQ(log.version, "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled 2019)");
    EXPECT_EQ(log.settle_end_step, 25001);
    EXPECT_EQ(log.relax_end_step, 30001);
    EXPECT_DOUBLE_EQ(*log.kinetic_energy_per_grain, 8.5e-10);
    EXPECT_DOUBLE_EQ(*log.wall_s, 83.0);
    EXPECT_DOUBLE_EQ(log.loop_s, 24.75);
    EXPECT_FALSE(read_liggghts_screen_log(p.string()).wall_s.has_value());  // absent file
}

}  // namespace
}  // namespace conepen
