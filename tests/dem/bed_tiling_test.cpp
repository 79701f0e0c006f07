// Beds made of copies of a settled tile (dem/bed_tiling.hpp, bed.preparation.tiles): the copies
// carry the tile's state, and a bed poured in a tile and copied packs as a bed poured whole.
#include "dem/bed_tiling.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/error.hpp"
#include "small_bed.hpp"

namespace conepen::dem {
namespace {

TEST(BedTiling, CopiesCarryTheTilesStateShiftedByWholeTiles) {
    Particles t;
    const Box tile{0.01, 0.02, true, true, true, 1.0};
    t.add(1e-3, 2500, {0.002, 0.003, 0.001}, {0.1, 0, 0});
    t.add(2e-3, 2500, {0.009, 0.019, 0.004});
    t.floor_history[0].shear = {1e-6, 0, 0};
    const Particles p = tiled_particles(t, tile, 3, 2);
    ASSERT_EQ(p.size(), 12u);
    for (std::size_t k = 0; k < p.size(); ++k) {
        EXPECT_EQ(p.id[k], static_cast<std::int32_t>(k));
        const std::size_t copy = k / 2, i = k % 2;
        const double a = static_cast<double>(copy / 2), b = static_cast<double>(copy % 2);
        EXPECT_DOUBLE_EQ(p.position[k].x, t.position[i].x + a * tile.lx);
        EXPECT_DOUBLE_EQ(p.position[k].y, t.position[i].y + b * tile.ly);
        EXPECT_EQ(p.position[k].z, t.position[i].z);
        EXPECT_EQ(p.velocity[k].x, t.velocity[i].x);
        EXPECT_EQ(p.radius[k], t.radius[i]);
        EXPECT_EQ(p.floor_history[k].shear.x, t.floor_history[i].shear.x);
        EXPECT_EQ(p.wall_touching[k] != 0, i == 0);  // the spring's flag comes with it
    }
}

TEST(BedTiling, SceneTakesWholeTilesNoSmallerThanFourGrains) {
    testing::SmallBed spec;
    spec.width = "60 mm";
    spec.bed_extra = "depth = \"90 mm\"";
    spec.preparation_extra = "tiles = [2, 3]";  // tiles of 30 mm
    const Scene sc = spec.scene();
    EXPECT_EQ(sc.bed.preparation.tiles_x, 2);
    EXPECT_EQ(sc.bed.preparation.tiles_y, 3);
    spec.preparation_extra = "tiles = [2, 2.5]";
    EXPECT_THROW(spec.scene(), InputError);
    spec.preparation_extra = "tiles = [4, 4]";  // 15 mm tiles of 5.75 mm grains
    try {
        spec.scene();
        ADD_FAILURE() << "a tile of 2.6 grains was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("bed.preparation.tiles"), std::string::npos)
            << e.what();
    }
}

// A bed 60 x 60 x 40 mm (about 1300 grains of 4.25 to 5.75 mm), poured whole with two seeds and
// poured in 2 x 2 tiles of 30 mm (six grains) then copied: grain count, bulk packing and surface
// height. Measured: the poured beds differ by 0.003 in psi_bulk and 0.2 mm in z_s; the tiled bed
// is denser by 0.007 and 0.66 mm lower (a tile of six grains orders a little at its periodic
// sides). The bands (0.015 in psi, half a mean diameter in z_s) hold those; a tiled bed that kept
// loose seams or lost or doubled grains there (each seam column is 1/6 of the tile) would be off
// by more. data/reference/tiling/ measures tiles of 20 grains against their poured beds.
TEST(BedTiling, TiledBedPacksAsABedPouredWhole) {
    auto bed = [](int seed, bool tiled) {
        testing::SmallBed spec;
        spec.width = "60 mm";
        spec.height = "40 mm";
        if (tiled) spec.preparation_extra = "tiles = [2, 2]";
        spec.numerics_extra = fmt::format("seed = {}", seed);
        return testing::prepared(spec).bed;
    };
    const BedReport a = bed(1, false), b = bed(2, false), t = bed(1, true);
    std::printf(
        "psi_bulk %.4f %.4f, tiled %.4f; z_s %.3f %.3f, tiled %.3f mm; grains %lld %lld %lld\n",
        a.psi_bulk, b.psi_bulk, t.psi_bulk, 1e3 * a.surface_z, 1e3 * b.surface_z, 1e3 * t.surface_z,
        static_cast<long long>(a.grains), static_cast<long long>(b.grains),
        static_cast<long long>(t.grains));
    EXPECT_EQ(t.grains % 4, 0);
    EXPECT_NEAR(static_cast<double>(t.grains), 0.5 * (a.grains + b.grains), 0.02 * a.grains);
    EXPECT_NEAR(t.psi_bulk, 0.5 * (a.psi_bulk + b.psi_bulk), 0.015);
    EXPECT_NEAR(t.surface_z, 0.5 * (a.surface_z + b.surface_z), 0.5 * a.mean_diameter);
}

}  // namespace
}  // namespace conepen::dem
