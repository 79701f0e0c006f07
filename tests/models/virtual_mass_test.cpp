#include "models/virtual_mass.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "core/units.hpp"
#include "input_error_message.hpp"
#include "models/tip_shape_factor.hpp"

namespace conepen::models {
namespace {

using test::input_error_message;
using ::testing::HasSubstr;

// The volume between a cone of half-angle theta and the paper's zone, a cone of half-angle beta
// on the same radius R_p (Fig. 1(b)): the two cones' volumes differ by their depths.
double paper_zone_volume(double theta, double beta, double r_p) {
    return kPi * r_p * r_p * r_p * (1.0 / std::tan(beta) - 1.0 / std::tan(theta)) / 3.0;
}

TEST(VirtualMass, ThePapersZoneGivesItsTipShapeFactorAndHalfAngle) {
    // Type B (phi = 25 deg, beta = 32.5 deg) under the cones blunter than beta, buried (z_p
    // past R / tan Theta): f_SZ must be f(Theta) of Eq. 7 and beta_eff = beta, to rounding.
    const double R = 0.010, beta = stagnant_zone_half_angle(deg_to_rad(25.0));
    for (double theta_deg : {45.0, 60.0, 75.0}) {
        const double theta = deg_to_rad(theta_deg);
        const VirtualMass v =
            sz_virtual_mass(paper_zone_volume(theta, beta, R), theta, R, 2 * R / std::tan(theta));
        EXPECT_DOUBLE_EQ(v.wetted_radius, R);
        EXPECT_NEAR(v.factor, tip_shape_factor(theta, deg_to_rad(25.0)).f, 1e-12 * v.factor)
            << theta_deg;
        EXPECT_NEAR(v.beta_eff, beta, 1e-13) << theta_deg;
    }
}

TEST(VirtualMass, NoZoneLeavesTheConeItself) {
    const double theta = deg_to_rad(60.0);
    const VirtualMass v = sz_virtual_mass(0.0, theta, 0.01, 0.02);
    EXPECT_EQ(v.factor, 1.0);
    EXPECT_NEAR(v.beta_eff, theta, 1e-15);
}

TEST(VirtualMass, BeforeBurialTheWettedRadiusIsTheSurfacesSection) {
    // z_p = z_b / 2: R_p = z_p tan Theta = R / 2, and V_c = pi R_p^3 / (3 tan Theta) is Eq. 5's
    // V_p = pi z_p^3 tan^2 Theta / 3 at that depth.
    const double theta = deg_to_rad(45.0), R = 0.01, z_p = 0.5 * R / std::tan(theta);
    const VirtualMass v = sz_virtual_mass(0.0, theta, R, z_p);
    EXPECT_NEAR(v.wetted_radius, 0.5 * R, 1e-17);
    EXPECT_NEAR(v.cone_volume, kPi * std::pow(z_p, 3) * std::pow(std::tan(theta), 2) / 3,
                1e-12 * v.cone_volume);
}

TEST(VirtualMass, StaysFiniteAtTheEdgesOfItsRange) {
    // Theta next to 0 and 90 deg, volumes from nothing to a thousand cubic metres: f_SZ and
    // beta_eff finite, f_SZ >= 1 and beta_eff in (0, Theta].
    for (double theta_deg : {1e-6, 1.0, 45.0, 89.0, 89.999999})
        for (double volume : {0.0, 1e-30, 1e-9, 1e3}) {
            const double theta = deg_to_rad(theta_deg);
            const VirtualMass v = sz_virtual_mass(volume, theta, 0.01, 0.05);
            EXPECT_TRUE(std::isfinite(v.factor) && std::isfinite(v.beta_eff))
                << theta_deg << " deg, " << volume << " m^3";
            EXPECT_GE(v.factor, 1.0);
            EXPECT_GT(v.beta_eff, 0.0);
            EXPECT_LE(v.beta_eff, theta * (1 + 1e-15));
        }
}

TEST(VirtualMass, RefusesInputsOutsideItsRangeNamingThem) {
    const double theta = deg_to_rad(60.0);
    EXPECT_THAT(input_error_message([&] { sz_virtual_mass(-1e-9, theta, 0.01, 0.02); }),
                HasSubstr("sz_volume"));
    EXPECT_THAT(input_error_message([&] { sz_virtual_mass(1e-9, deg_to_rad(90.0), 0.01, 0.02); }),
                HasSubstr("half_angle"));
    EXPECT_THAT(input_error_message([&] { sz_virtual_mass(1e-9, theta, 0.0, 0.02); }),
                HasSubstr("radius"));
    EXPECT_THAT(input_error_message([&] { sz_virtual_mass(1e-9, theta, 0.01, std::nan("")); }),
                HasSubstr("tip_depth"));
    EXPECT_THAT(input_error_message([&] { sz_virtual_mass(1e-9, theta, 0.01, -0.001); }),
                HasSubstr("> 0 m"));
}

}  // namespace
}  // namespace conepen::models
