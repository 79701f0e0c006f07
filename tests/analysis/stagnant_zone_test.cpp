// The stagnant zone of synthetic frames whose SZ is known: a cone of half-angle 30 deg under a
// Theta = 60 deg cone (synthetic_bed.hpp), none at all, and one detached from the face.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/analysis_json.hpp"
#include "analysis/frame_analysis.hpp"
#include "analysis/synthetic_bed.hpp"
#include "core/units.hpp"
#include "models/virtual_mass.hpp"

namespace conepen::analysis {
namespace {

using testing::Bed;
using testing::BedSpec;
using testing::make_bed;

AnalysisOptions sz_only() {
    AnalysisOptions o;
    o.compute_fields = false;
    o.phi_paper = deg_to_rad(25.0);  // Type B: beta_pred = 32.5 deg
    return o;
}

TEST(StagnantZone, KnownSzConeGivesItsHalfAngle) {
    const Bed bed = make_bed(BedSpec{});
    const AnalysisResult r = analyze_frames({&bed.frame, 1}, bed.cone, bed.box, 2e-3, sz_only());
    ASSERT_TRUE(r.sz.found);
    ASSERT_EQ(r.sz.beta.status, BetaFitStatus::ok);
    const double beta = rad_to_deg(r.sz.beta.beta);
    const double lo = rad_to_deg(r.sz.beta.ci_lo), hi = rad_to_deg(r.sz.beta.ci_hi);
    std::printf("beta_meas = %.3f deg, CI [%.3f, %.3f] deg from %zu flank points, %zu SZ grains\n",
                beta, lo, hi, r.sz.beta.points, r.sz.grains);
    // The acceptance band: within 1 deg, and the interval covers the truth. (Over 16
    // lattice seeds the error stayed below 0.06 deg and 15 of the 16 intervals covered 30 deg.)
    EXPECT_NEAR(beta, 30.0, 1.0);
    EXPECT_LE(lo, 30.0);
    EXPECT_GE(hi, 30.0);
    for (const StagnantZone& v : r.sz_variants) {
        ASSERT_EQ(v.beta.status, BetaFitStatus::ok) << "eps " << v.eps;
        std::printf("eps %.2f: beta_meas = %.3f deg\n", v.eps, rad_to_deg(v.beta.beta));
        // Noise 0.5 mm/s is 1 % of |v_cone|: 0.05 and 0.20 sit 5 and 20 sigma from both
        // populations, so every eps selects the same grains and the same angle.
        EXPECT_NEAR(rad_to_deg(v.beta.beta), 30.0, 1.0) << "eps " << v.eps;
    }
}

TEST(StagnantZone, DepthAndVolumeMatchTheSzCone) {
    const BedSpec spec;
    const Bed bed = make_bed(spec);
    const AnalysisResult r = analyze_frames({&bed.frame, 1}, bed.cone, bed.box, spec.d, sz_only());
    ASSERT_TRUE(r.sz.found);
    // The deepest SZ centre lies inside the SZ cone, so above its apex. The lattice column
    // nearest the axis is at r_min = sqrt(2) (a/4 + jitter); it enters the SZ cone a height
    // r_min / tan(beta) above the apex, and its grains are a apart in z.
    const double a = std::sqrt(2.0) * spec.d;
    const double r_min = std::sqrt(2.0) * (0.25 * a + spec.jitter);
    EXPECT_LE(r.sz.depth, -bed.sz_apex_z);
    EXPECT_GE(r.sz.depth, -bed.sz_apex_z - r_min / std::tan(spec.sz_beta) - a - 2.0 * spec.jitter);
    // Volume between the cone face and the SZ cone below the free surface:
    // V = pi r_s^2 (z_p - z_apex) / 3 - pi r_s^2 z_p / 3 = pi r_s^2 |z_apex| / 3.
    // The region stops at the outermost SZ centres; their gap to the flank, ~d^2 / (2 pi r) per
    // ring, and the unfilled top layer and apex add up to ~0.7 % of V: a 3 % band holds it.
    const double v_exact = kPi * bed.waterline_r * bed.waterline_r * -bed.sz_apex_z / 3.0;
    std::printf("SZ volume %.5g m^3, exact %.5g m^3; depth %.4g m, apex %.4g m below the tip\n",
                r.sz.volume, v_exact, r.sz.depth, -bed.sz_apex_z);
    EXPECT_NEAR(r.sz.volume, v_exact, 0.03 * v_exact);
}

TEST(StagnantZone, GrainsOfTheSzConeAreItsVirtualMass) {
    // The SZ grains are the lattice sites inside the SZ cone but outside the intruder, whose
    // face keeps every centre d/2 away (synthetic_bed.hpp). At the lattice's packing (fcc,
    // pi / (3 sqrt 2)) they fill the zone's volume V less that layer, A_face d/2 with A_face =
    // pi r_s z_p / cos Theta the face below the waterline: the virtual mass counts the grains
    // that ride, not the gap they leave at the face (models/virtual_mass.hpp). The tip sits above
    // base burial, so the wetted radius is the waterline's, r_s = z_p tan Theta.
    const BedSpec spec;
    const Bed bed = make_bed(spec);
    const AnalysisResult r = analyze_frames({&bed.frame, 1}, bed.cone, bed.box, spec.d, sz_only());
    ASSERT_TRUE(r.sz.found);
    const double psi_fcc = kPi / (3.0 * std::sqrt(2.0));
    const double v_exact = kPi * bed.waterline_r * bed.waterline_r * -bed.sz_apex_z / 3.0;
    const double grain_mass = std::pow(spec.d, 3) * kPi / 6.0 * static_cast<double>(r.sz.grains);
    EXPECT_NEAR(r.sz.grain_volume, grain_mass, 1e-12 * grain_mass);  // one diameter here
    const models::VirtualMass vm = models::sz_virtual_mass(r.sz.grain_volume / psi_fcc, spec.theta,
                                                           spec.radius, spec.tip_depth);
    const double face_layer =
        kPi * bed.waterline_r * spec.tip_depth / std::cos(spec.theta) * 0.5 * spec.d;
    std::printf(
        "SZ grains at fcc packing %.5g m^3; zone %.5g m^3, less the face layer %.5g "
        "m^3: f_SZ = %.4f, beta_eff = %.3f deg\n",
        r.sz.grain_volume / psi_fcc, v_exact, v_exact - face_layer, vm.factor,
        rad_to_deg(vm.beta_eff));
    EXPECT_NEAR(vm.wetted_radius, bed.waterline_r, 1e-12);
    // Sites on the zone's flank are in or out with the jitter: the count scatters by about
    // sqrt(sites within the jitter of the flank), ~0.3 % of V here (measured: 0.5 % off).
    // 1.5 % holds it; the face layer is 8.7 % of V.
    EXPECT_NEAR(r.sz.grain_volume / psi_fcc, v_exact - face_layer, 0.015 * v_exact);
    // So f_SZ and beta_eff sit below f(Theta) = tan 60 / tan 30 = 3 and above 30 deg by that
    // layer: f_SZ = 1 + (V - A_face d/2) / V_c = 2.83 here, 1.4 deg above 30 in beta_eff.
    const double f_expected = 1.0 + (v_exact - face_layer) / vm.cone_volume;
    EXPECT_NEAR(vm.factor, f_expected, 0.015 * v_exact / vm.cone_volume);
    EXPECT_GT(rad_to_deg(vm.beta_eff), 30.0);
    EXPECT_LT(rad_to_deg(vm.beta_eff), 32.0);
}

TEST(StagnantZone, BedAtRestReportsNoAttachedSz) {
    BedSpec spec;
    spec.sz_beta = 0.0;
    const Bed bed = make_bed(spec);
    const AnalysisResult r = analyze_frames({&bed.frame, 1}, bed.cone, bed.box, spec.d, sz_only());
    EXPECT_FALSE(r.sz.found);
    EXPECT_EQ(r.sz.grains, 0u);
    EXPECT_EQ(r.sz.candidates, 0u);
    const nlohmann::json j = to_json(r, false);
    EXPECT_EQ(j["sz_found"], false);
    EXPECT_EQ(j["sz_status"], "no attached SZ");
    EXPECT_TRUE(j["beta_meas_deg"].is_null());
    EXPECT_EQ(j["sz_volume_m3"], 0.0);
    // Type B: beta_pred = 45 - 25/2 = 32.5 deg < Theta = 60 deg, so an SZ was expected.
    EXPECT_DOUBLE_EQ(j["beta_pred_deg"]["paper_phi"].get<double>(), 32.5);
    EXPECT_EQ(j["sz_expected"]["paper_phi"], true);
    EXPECT_TRUE(j["beta_pred_deg"]["measured_phi"].is_null());
}

TEST(StagnantZone, MovingClusterOffTheFaceIsNoSz) {
    BedSpec spec;
    spec.sz_beta = 0.0;
    Bed bed = make_bed(spec);
    // Grains in a ball of radius 4 d centred 12 d below the tip ride with the cone, but the
    // grains between the ball and the face are at rest: the cluster is not attached.
    std::size_t moving = 0;
    for (std::size_t k = 0; k < bed.frame.size(); ++k) {
        const double dx = bed.frame.position[3 * k] - bed.cone.axis_x;
        const double dy = bed.frame.position[3 * k + 1] - bed.cone.axis_y;
        const double dz = bed.frame.position[3 * k + 2] - (bed.frame.tip_z - 12 * spec.d);
        if (dx * dx + dy * dy + dz * dz < 16 * spec.d * spec.d) {
            bed.frame.velocity[3 * k + 2] = spec.velocity_z;
            ++moving;
        }
    }
    ASSERT_GT(moving, 100u);
    const AnalysisResult r = analyze_frames({&bed.frame, 1}, bed.cone, bed.box, spec.d, sz_only());
    EXPECT_EQ(r.sz.candidates, moving);
    EXPECT_EQ(r.sz.seeds, 0u);
    EXPECT_FALSE(r.sz.found);
}

TEST(StagnantZone, BootstrapIsDeterministic) {
    const Bed bed = make_bed(BedSpec{});
    const AnalysisResult a = analyze_frames({&bed.frame, 1}, bed.cone, bed.box, 2e-3, sz_only());
    const AnalysisResult b = analyze_frames({&bed.frame, 1}, bed.cone, bed.box, 2e-3, sz_only());
    EXPECT_EQ(a.sz.beta.beta, b.sz.beta.beta);
    EXPECT_EQ(a.sz.beta.ci_lo, b.sz.beta.ci_lo);
    EXPECT_EQ(a.sz.beta.ci_hi, b.sz.beta.ci_hi);
}

}  // namespace
}  // namespace conepen::analysis
