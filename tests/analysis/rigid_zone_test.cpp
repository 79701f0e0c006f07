// The stagnant zone as the rigid region of the velocity field (rigid_zone.hpp) and the shear
// rate it is traced on (shear_rate.hpp), on fields whose zone is known: a wedge of half-angle
// beta through the rim of a buried cone, riding with the cone or sliding along its face, and a
// layer sheared along the face of a sharp cone, which is no zone.
#include "analysis/rigid_zone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "analysis/analysis_json.hpp"
#include "analysis/frame_analysis.hpp"
#include "analysis/section_field.hpp"
#include "analysis/shear_rate.hpp"
#include "analysis/synthetic_bed.hpp"
#include "core/units.hpp"

namespace conepen::analysis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kD = 2e-3;       // grain diameter [m]
constexpr double kVCone = -0.05;  // [m/s]

GridSpec small_grid() {
    GridSpec g;
    g.spacing = 1e-3;
    g.nu = g.nz = 20;
    g.origin_u = 0.5e-3;
    g.origin_z = -0.01;
    return g;
}

TEST(ShearRate, SimpleShearGivesItsRateAndRigidMotionOrDilationNone) {
    const GridSpec g = small_grid();
    const double k = 7.0;  // [1/s]
    std::vector<double> vr(g.cells()), vz(g.cells()), zero(g.cells(), 0.0);
    for (int j = 0; j < g.nz; ++j)
        for (int i = 0; i < g.nu; ++i) vz[g.index(i, j)] = k * g.u_at(i);
    // Linear fields: central and one-sided differences are exact, so to round-off.
    for (double s : shear_strain_rate(zero, vz, g)) EXPECT_NEAR(s, k, 1e-9 * k);
    std::vector<double> still(g.cells(), kVCone);
    for (double s : shear_strain_rate(zero, still, g)) EXPECT_NEAR(s, 0.0, 1e-12);
    // A uniform dilation v = a (r, z): D_rr = D_zz = D_tt = a, no deviator.
    for (int j = 0; j < g.nz; ++j)
        for (int i = 0; i < g.nu; ++i) {
            vr[g.index(i, j)] = 3.0 * g.u_at(i);
            vz[g.index(i, j)] = 3.0 * g.z_at(j);
        }
    for (double s : shear_strain_rate(vr, vz, g)) EXPECT_NEAR(s, 0.0, 1e-9);
}

TEST(ShearRate, EmptyCellsStayEmptyAndIsolatedCellsHaveNoRate) {
    const GridSpec g = small_grid();
    std::vector<double> vr(g.cells(), 0.0), vz(g.cells(), kNaN);
    vz[g.index(5, 5)] = 1.0;                                      // no filled neighbour
    for (int i = 0; i < g.nu; ++i) vz[g.index(i, 10)] = 0.1 * i;  // one row: no z' neighbour
    for (double s : shear_strain_rate(vr, vz, g)) EXPECT_TRUE(std::isnan(s));
}

struct Wedge {
    double theta = deg_to_rad(60.0);
    double radius = 0.0429;
    double beta = deg_to_rad(30.0);
    double slip = 0.0;   // the zone's speed up the face, relative to the cone, / |v_cone|
    double band = 1e-3;  // half-width of the tanh step across the boundary [m]
    bool layer = false;  // no wedge: a layer sheared along the face, decaying over `band`
};

struct Field {
    GridSpec grid;
    PlacedCone cone;
    std::vector<double> v_r, v_z;
};

// The velocity of the zone (lab frame): the cone's, plus `slip` up the face; its radial part
// fades out within one grain of the axis, as an axisymmetric flow must.
void zone_velocity(const Wedge& w, double r, double& vr, double& vz) {
    const double s = w.slip * std::abs(kVCone);
    vr = s * std::sin(w.theta) * std::min(1.0, r / kD);
    vz = kVCone + s * std::cos(w.theta);
}

Field make_field(const Wedge& w) {
    Field f;
    f.cone = {{w.theta, w.radius}, 0.0, 0.0, 0.0, kVCone};
    f.grid = default_grid(SectionKind::axisymmetric, f.cone, kD, 0.5 * kD);
    const GridSpec& g = f.grid;
    f.v_r.assign(g.cells(), kNaN);
    f.v_z.assign(g.cells(), kNaN);
    const double h = f.cone.shape.height();
    for (int j = 0; j < g.nz; ++j)
        for (int i = 0; i < g.nu; ++i) {
            const double r = g.u_at(i), z = g.z_at(j);
            if (inside_cone(r, z, f.cone)) continue;
            double vr = 0.0, vz = 0.0;
            zone_velocity(w, r, vr, vz);
            double weight = 0.0;
            if (w.layer) {
                weight = std::exp(-distance_to_cone_face(r, z, f.cone) / w.band);
            } else {
                // Signed distance from the boundary line through the rim, positive inside.
                const double s = -((r - w.radius) * std::cos(w.beta) - (z - h) * std::sin(w.beta));
                weight = 0.5 * (1.0 + std::tanh(s / w.band));
            }
            f.v_r[g.index(i, j)] = weight * vr;
            f.v_z[g.index(i, j)] = weight * vz;
        }
    return f;
}

RigidZoneOptions options() {
    RigidZoneOptions o;
    o.coarse_graining = kD;
    o.face_band = kD;
    o.ridge_window = 1.5 * kD;
    o.fit.face_clearance = kD;
    o.min_opening = kD;
    return o;
}

void expect_wedge(const RigidZone& z, double beta_deg, double tol_deg) {
    ASSERT_EQ(z.status, RigidZoneStatus::ok) << to_string(z.method) << ": " << to_string(z.status);
    ASSERT_EQ(z.beta.status, BetaFitStatus::ok) << to_string(z.method);
    std::printf("%s: beta = %.3f deg, CI [%.3f, %.3f], %zu flank points of %zu\n",
                to_string(z.method), rad_to_deg(z.beta.beta), rad_to_deg(z.beta.ci_lo),
                rad_to_deg(z.beta.ci_hi), z.beta.points, z.boundary_r.size());
    EXPECT_NEAR(rad_to_deg(z.beta.beta), beta_deg, tol_deg) << to_string(z.method);
    EXPECT_TRUE(z.zone) << to_string(z.method);
}

// The boundary of a smooth step is its mid-line for both definitions: the half-jump contour
// is where tanh = 0, and |grad v| of a tanh step peaks there. The symmetric coarse-graining
// keeps a straight boundary in place, so what is left is the grid (1 mm rows, ridge refined by
// a parabola) and the one-sided smoothing within 3 w of the face and the rim, which the flank
// selection trims: 0.5 deg covers it.
TEST(RigidZone, RidingWedgeGivesItsHalfAngleByBothDefinitions) {
    const Wedge w;
    const Field f = make_field(w);
    const RigidZones z =
        find_rigid_zones(f.v_r, f.v_z, f.grid, f.cone, f.cone.shape.height(), options());
    EXPECT_NEAR(z.slip, 0.0, 0.02);
    EXPECT_NEAR(z.zone_v_z, kVCone, 0.02 * std::abs(kVCone));
    expect_wedge(z.half_jump, 30.0, 0.5);
    expect_wedge(z.shear_ridge, 30.0, 0.5);
    for (double b : {35.0, 45.0}) {
        Wedge v = w;
        v.beta = deg_to_rad(b);
        const Field g = make_field(v);
        const RigidZones y =
            find_rigid_zones(g.v_r, g.v_z, g.grid, g.cone, g.cone.shape.height(), options());
        expect_wedge(y.half_jump, b, 0.5);
        expect_wedge(y.shear_ridge, b, 0.5);
    }
}

// A zone that slides up the face at 0.4 |v_cone|: no cell along the face moves within
// eps = 0.1 of the cone, so the threshold finds no zone, while both definitions find the wedge.
// The sliding zone's v_r adds a hoop rate v_r / r inside it, which moves the ridge by a
// fraction of the band: 1 deg.
TEST(RigidZone, WedgeSlidingAlongTheFaceIsFoundWhereTheThresholdFindsNone) {
    Wedge w;
    w.slip = 0.4;
    const Field f = make_field(w);
    const RigidZones z =
        find_rigid_zones(f.v_r, f.v_z, f.grid, f.cone, f.cone.shape.height(), options());
    std::size_t riding = 0;
    for (std::size_t c = 0; c < f.grid.cells(); ++c)
        if (std::isfinite(f.v_z[c]) &&
            std::hypot(f.v_r[c], f.v_z[c] - kVCone) < 0.1 * std::abs(kVCone))
            ++riding;
    EXPECT_EQ(riding, 0u);
    EXPECT_NEAR(z.slip, 0.4, 0.03);
    expect_wedge(z.half_jump, 30.0, 0.5);
    expect_wedge(z.shear_ridge, 30.0, 1.0);
}

// The paper's negative control: under a sharp cone (Theta = 30 deg < beta_pred) the grains
// slide along the face in a layer a few grains thick (here: up the face at 0.3 |v_cone|
// relative to the cone, fading over one grain). Neither definition may call it a zone.
TEST(RigidZone, LayerShearedAlongASharpConesFaceIsNoZone) {
    Wedge w;
    w.theta = deg_to_rad(30.0);
    w.radius = 0.0286;
    w.slip = 0.3;
    w.band = kD;
    w.layer = true;
    const Field f = make_field(w);
    const RigidZones z =
        find_rigid_zones(f.v_r, f.v_z, f.grid, f.cone, f.cone.shape.height(), options());
    for (const RigidZone* r : {&z.half_jump, &z.shear_ridge}) {
        std::printf("%s: %s, %zu boundary points, beta %s\n", to_string(r->method),
                    to_string(r->status), r->boundary_r.size(),
                    r->beta.status == BetaFitStatus::ok
                        ? std::to_string(rad_to_deg(r->beta.beta)).c_str()
                        : to_string(r->beta.status));
        EXPECT_FALSE(r->zone) << to_string(r->method);
    }
    EXPECT_NE(z.half_jump.status, RigidZoneStatus::no_jump);  // it looked, and found none
}

// A boundary that widens downward from the rim (beta = -15 deg: the shape a ridge trace takes
// when it runs off outward) opens away from the face and has a tight interval below Theta, and
// still bounds no wedge ahead of the cone: both definitions fit it and neither calls it a zone.
TEST(RigidZone, BoundaryWideningBelowTheRimIsNoZone) {
    Wedge w;
    w.beta = deg_to_rad(-15.0);
    const Field f = make_field(w);
    const RigidZones z =
        find_rigid_zones(f.v_r, f.v_z, f.grid, f.cone, f.cone.shape.height(), options());
    for (const RigidZone* r : {&z.half_jump, &z.shear_ridge}) {
        if (r->beta.status == BetaFitStatus::ok)
            std::printf("%s: beta = %.3f deg, CI [%.3f, %.3f]\n", to_string(r->method),
                        rad_to_deg(r->beta.beta), rad_to_deg(r->beta.ci_lo),
                        rad_to_deg(r->beta.ci_hi));
        EXPECT_FALSE(r->zone) << to_string(r->method);
    }
    ASSERT_EQ(z.half_jump.beta.status, BetaFitStatus::ok);
    EXPECT_LT(z.half_jump.beta.ci_hi, 0.0);  // the fit itself sees the outward boundary
}

TEST(RigidZone, EmptyOrStillFieldsGiveStatusesNotZones) {
    const Field f = make_field(Wedge{});
    const std::vector<double> empty(f.grid.cells(), kNaN);
    const RigidZones none = find_rigid_zones(empty, empty, f.grid, f.cone, kNaN, options());
    EXPECT_EQ(none.half_jump.status, RigidZoneStatus::no_field);
    EXPECT_EQ(none.shear_ridge.status, RigidZoneStatus::no_field);
    std::vector<double> still(f.grid.cells());
    for (std::size_t c = 0; c < still.size(); ++c) still[c] = std::isfinite(f.v_z[c]) ? 0.0 : kNaN;
    const RigidZones rest = find_rigid_zones(still, still, f.grid, f.cone, kNaN, options());
    EXPECT_EQ(rest.half_jump.status, RigidZoneStatus::no_jump);
    EXPECT_FALSE(rest.shear_ridge.zone);
}

// The whole analysis of grains (synthetic_bed.hpp: fcc lattice, a 30 deg zone under the 60 deg
// cone sharing its waterline, velocity noise 1 % of v_cone): riding, the threshold and both
// field definitions agree; sliding up the face at 0.4 |v_cone|, the threshold finds no zone and
// the field definitions still find 30 deg. The band (1 deg riding, 1.5 deg sliding) is the
// grains' discreteness: the field steps between the last grain inside and the first outside,
// a lattice spacing apart, and the ridge sits on the interpolated step.
TEST(RigidZone, SyntheticGrainsRidingOrSlidingGiveTheWedgesAngle) {
    for (double slip : {0.0, 0.4}) {
        testing::BedSpec spec;
        spec.sz_slip = slip;
        const testing::Bed bed = testing::make_bed(spec);
        AnalysisOptions o;
        o.phi_paper = deg_to_rad(25.0);
        const AnalysisResult r = analyze_frames({&bed.frame, 1}, bed.cone, bed.box, spec.d, o);
        std::printf("slip %.1f: threshold SZ %s; slip measured %.3f\n", slip,
                    r.sz.found ? "found" : "not found", r.rigid.slip);
        EXPECT_EQ(r.sz.found, slip == 0.0);
        EXPECT_NEAR(r.rigid.slip, slip, 0.05);
        const double tol = slip == 0.0 ? 1.0 : 1.5;
        expect_wedge(r.rigid.half_jump, 30.0, tol);
        expect_wedge(r.rigid.shear_ridge, 30.0, tol);
        const nlohmann::json j = to_json(r, false)["rigid_zone"];
        EXPECT_NEAR(j["half_jump"]["beta_meas_deg"].get<double>(),
                    rad_to_deg(r.rigid.half_jump.beta.beta), 1e-12);
        EXPECT_TRUE(j["shear_ridge"]["zone"].get<bool>());
        EXPECT_FALSE(j.contains("grid"));
    }
}

}  // namespace
}  // namespace conepen::analysis
