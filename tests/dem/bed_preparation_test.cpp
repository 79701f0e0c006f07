// The bed preparation protocol (dem/scene_setup.hpp): deposition under the preparation
// friction, relaxation with the material's own, and the packing fraction it gives.
#include <gtest/gtest.h>

#include <cstdio>

#include "dem/scene_setup.hpp"
#include "small_bed.hpp"

namespace conepen::dem {
namespace {

using testing::SmallBed;

// Types A and D of Table 1 differ only in mu_gg and chi, which do not act while the bed is
// deposited: relaxing a bed deposited as Type A with Type D's values must give exactly the bed
// Type D prepares on its own. This is what lets a study deposit once for all four types.
TEST(BedPreparation, DepositionIsSharedByMaterialsThatDifferInFrictionOnly) {
    SmallBed a, d;
    a.material = "A";
    d.material = "D";
    const Scene sa = a.scene(), sd = d.scene();
    System shared = system_for_scene(sa, 1);
    const SettleResult deposition = deposit_bed(shared, sa);
    const BedReport relaxed = relax_bed(shared, sd, deposition);

    System own = system_for_scene(sd, 1);
    const BedReport prepared = prepare_bed(own, sd);

    ASSERT_EQ(shared.particles.size(), own.particles.size());
    ASSERT_GT(own.particles.size(), 100u);
    for (std::size_t i = 0; i < own.particles.size(); ++i) {
        ASSERT_EQ(shared.particles.position[i].x, own.particles.position[i].x) << "grain " << i;
        ASSERT_EQ(shared.particles.position[i].y, own.particles.position[i].y) << "grain " << i;
        ASSERT_EQ(shared.particles.position[i].z, own.particles.position[i].z) << "grain " << i;
    }
    EXPECT_EQ(relaxed.psi_bulk, prepared.psi_bulk);
    EXPECT_EQ(relaxed.surface_z, prepared.surface_z);
    EXPECT_EQ(shared.step, own.step);
}

}  // namespace
}  // namespace conepen::dem
