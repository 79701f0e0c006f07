// pair_material.hpp: a row of the material table is the three laws' parameter structs, each
// built by its own header from the same E, nu, e, mu and chi; chi = 0 marks a row without
// rolling resistance.
#include "dem/contact/pair_material.hpp"

#include <gtest/gtest.h>

namespace conepen::dem {
namespace {

TEST(PairMaterial, RowComposesTheParametersOfEachLaw) {
    const PairMaterial m = make_pair_material(1e9, 0.25, 70e9, 0.33, 0.9, 0.3, 0.6);
    const HertzParams n = make_hertz_params(1e9, 0.25, 70e9, 0.33, 0.9);
    const TangentialHistoryParams t =
        make_tangential_history_params(1e9, 0.25, 70e9, 0.33, 0.9, 0.3);
    EXPECT_EQ(m.normal.effective_youngs, n.effective_youngs);
    EXPECT_EQ(m.normal.damping, n.damping);
    EXPECT_EQ(m.tangential.effective_shear, t.effective_shear);
    EXPECT_EQ(m.tangential.damping, t.damping);
    EXPECT_EQ(m.tangential.friction, 0.3);
    EXPECT_EQ(m.jiang.chi, 0.6);
    EXPECT_EQ(m.rolling_law, RollingLaw::jiang);
    EXPECT_EQ(make_pair_material(1e9, 0.25, 1e9, 0.25, 0.9, 0.3, 0.0).rolling_law,
              RollingLaw::none);
}

}  // namespace
}  // namespace conepen::dem
