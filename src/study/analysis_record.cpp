#include "study/analysis_record.hpp"

#ifdef CONEPEN_HAVE_ANALYSIS
#include <cmath>
#include <utility>

namespace conepen::study {

static StagnantZoneRecord record_of(const analysis::StagnantZone& sz) {
    StagnantZoneRecord r;
    r.eps = sz.eps;
    r.found = sz.found;
    r.status = sz.found ? "attached SZ" : "no attached SZ";
    r.region_status = sz.found ? analysis::to_string(sz.region) : "no SZ grains";
    r.beta_fit_status = sz.found ? analysis::to_string(sz.beta.status) : "no SZ grains";
    r.grains = static_cast<double>(sz.grains);
    r.depth = sz.found ? sz.depth : 0.0;
    r.max_radius = sz.found ? sz.max_radius : 0.0;
    r.volume = sz.volume;
    r.grain_volume = sz.grain_volume;
    if (sz.found && sz.beta.status == analysis::BetaFitStatus::ok) {
        r.beta_meas = sz.beta.beta;
        r.beta_ci_lo = sz.beta.ci_lo;
        r.beta_ci_hi = sz.beta.ci_hi;
        r.beta_points = static_cast<double>(sz.beta.points);
    }
    r.boundary_r = sz.boundary_r;
    r.boundary_z = sz.boundary_z;
    return r;
}

static AnalysisGridRecord record_of(const analysis::GridField& f) {
    AnalysisGridRecord g;
    g.section = f.section;
    g.u_name = f.u_name;
    g.status = analysis::to_string(f.status);
    g.origin_u = f.grid.origin_u;
    g.origin_z = f.grid.origin_z;
    g.spacing = f.grid.spacing;
    g.nu = f.grid.nu;
    g.nz = f.grid.nz;
    g.frames = f.frames;
    g.coarse_graining = f.coarse_graining;
    // A section without values (empty, sparse, ...) may leave its channels unfilled.
    const auto channel = [&](const std::vector<double>& v) {
        return v.size() == g.cells() ? v : std::vector<double>(g.cells(), std::nan(""));
    };
    g.v_u = channel(f.v_u);
    g.v_z = channel(f.v_z);
    g.v_z_rel = channel(f.v_z_rel);
    g.speed_rel = channel(f.speed_rel);
    g.samples.assign(g.cells(), 0.0);
    if (f.samples.size() == g.cells())
        for (std::size_t k = 0; k < g.cells(); ++k) g.samples[k] = f.samples[k];
    return g;
}

static RigidBoundaryRecord record_of(const analysis::RigidZone& z) {
    RigidBoundaryRecord b;
    const bool looked = z.status == analysis::RigidZoneStatus::ok;
    b.status = analysis::to_string(z.status);
    b.beta_fit_status = looked ? analysis::to_string(z.beta.status) : b.status;
    if (looked && z.beta.status == analysis::BetaFitStatus::ok) {
        b.beta_meas = z.beta.beta;
        b.beta_ci_lo = z.beta.ci_lo;
        b.beta_ci_hi = z.beta.ci_hi;
        b.beta_points = static_cast<double>(z.beta.points);
    }
    b.zone = z.zone;
    b.boundary_r = z.boundary_r;
    b.boundary_z = z.boundary_z;
    return b;
}

RunAnalysis record_of(const analysis::AnalysisResult& r, const FrameStamp& last) {
    RunAnalysis a;
    a.last_frame = last.name;
    a.theta = r.theta;
    a.mean_diameter = r.mean_diameter;
    a.cone_velocity_z = r.cone_velocity_z;
    a.frames = r.frames;
    a.time_first = r.time_first;
    a.time_last = r.time_last;
    a.tip_travel = r.tip_travel;
    a.tip_z = last.tip_z;
    a.tip_depth = r.tip_depth;
    a.phi_paper = r.paper_phi.phi;
    a.phi_measured = r.measured_phi.phi;
    a.beta_pred_paper = r.paper_phi.beta_pred;
    a.beta_pred_measured = r.measured_phi.beta_pred;
    a.settings = AnalysisSettingsRecord{r.slab_half_width, r.eps, r.window_travel};
    if (r.paper_sz && r.paper_phi.beta_pred)
        a.sz_pred =
            PredictedSzRecord{r.paper_sz->expected, *r.paper_phi.beta_pred, r.paper_sz->base_radius,
                              r.paper_sz->base_z, r.paper_sz->apex_z};
    a.sz = record_of(r.sz);
    a.by_eps.push_back(a.sz);
    for (const analysis::StagnantZone& v : r.sz_variants) a.by_eps.push_back(record_of(v));
    a.face_layer = FaceLayerRecord{static_cast<double>(r.face.grains), r.face.speed_min,
                                   r.face.speed_q25, r.face.speed_median};
    a.slab = record_of(r.slab);
    a.axisymmetric = record_of(r.axisymmetric);
    if (r.rigid.shear_rate.size() == a.axisymmetric.cells()) {
        RigidZoneRecord z;
        z.top_z = r.rigid.top_z;
        z.zone_v_r = r.rigid.zone_v_r;
        z.zone_v_z = r.rigid.zone_v_z;
        z.slip = r.rigid.slip;
        z.shear_rate = r.rigid.shear_rate;
        z.half_jump = record_of(r.rigid.half_jump);
        z.shear_ridge = record_of(r.rigid.shear_ridge);
        a.rigid_zone = std::move(z);
    }
    return a;
}

}  // namespace conepen::study
#endif
