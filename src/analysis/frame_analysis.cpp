#include "analysis/frame_analysis.hpp"

#include <fmt/format.h>

#include <cmath>
#include <future>

#include "analysis/frame_window.hpp"
#include "analysis/section.hpp"
#include "analysis/section_field.hpp"
#include "core/error.hpp"
#include "core/units.hpp"

namespace conepen::analysis {

namespace {

BetaPrediction predict(std::optional<double> phi, double theta, const char* key) {
    BetaPrediction p;
    if (!phi) return p;
    if (!(*phi >= 0.0 && *phi < 0.5 * kPi))
        throw InputError({"", 0, key}, fmt::format("{} deg", rad_to_deg(*phi)),
                         "angle of repose outside its range", "[0, 90) deg");
    p.phi = phi;
    p.beta_pred = 0.25 * kPi - 0.5 * *phi;
    p.sz_expected = theta > *p.beta_pred;
    return p;
}

void check_positive(double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v))
        throw InputError({"", 0, key}, fmt::format("{}", v), "must be positive", "> 0");
}

void find_stagnant_zones(const Frame& mean, const PlacedCone& cone, const PeriodicBox& box,
                         double d, const AnalysisOptions& options, AnalysisResult& res) {
    res.sz = find_stagnant_zone(mean, cone, box, sz_options(options, options.eps, d));
    for (double e : options.eps_variants)
        res.sz_variants.push_back(find_stagnant_zone(mean, cone, box, sz_options(options, e, d)));
    res.face = face_layer(mean, cone, box, options.seed_gap_d * d, 0.5 * d);
}

}  // namespace

SzOptions sz_options(const AnalysisOptions& o, double eps, double d) {
    SzOptions s;
    s.grains.eps = eps;
    s.grains.seed_gap = o.seed_gap_d * d;
    s.grains.link_gap = o.link_gap_d * d;
    s.grains.mean_radius = 0.5 * d;
    s.alpha_radius = o.alpha_radius_d * d;
    s.face_sample_spacing = 0.25 * d;
    s.interface_reach = o.interface_reach_d * d;
    s.fit.face_clearance = o.face_clearance_d * d;
    s.fit.height_fraction = o.flank_height_fraction;
    s.fit.resamples = o.bootstrap_resamples;
    s.fit.seed = o.bootstrap_seed;
    s.fit.confidence = o.confidence;
    return s;
}

AnalysisResult analyze_frames(std::span<const Frame> frames, const PlacedCone& cone,
                              const PeriodicBox& box, double mean_diameter,
                              const AnalysisOptions& options) {
    validate(cone);
    validate(box);
    check_positive(mean_diameter, "bed.mean_diameter");
    check_positive(options.grid_spacing_d, "analysis.grid_spacing_d");
    check_positive(options.max_edge_d, "analysis.max_edge_d");
    check_positive(options.slab_half_width_d, "analysis.slab_half_width_d");
    check_positive(options.alpha_radius_d, "analysis.alpha_radius_d");
    check_positive(options.rigid_face_band_d, "analysis.rigid_face_band_d");
    check_positive(options.rigid_ridge_window_d, "analysis.rigid_ridge_window_d");
    check_positive(options.rigid_min_opening_d, "analysis.rigid_min_opening_d");
    if (!(options.rigid_coarse_graining_d >= 0.0 && std::isfinite(options.rigid_coarse_graining_d)))
        throw InputError({"", 0, "analysis.rigid_coarse_graining_d"},
                         fmt::format("{}", options.rigid_coarse_graining_d),
                         "coarse-graining width outside its range", ">= 0");
    if (!(options.rigid_ridge_floor >= 0.0 && options.rigid_ridge_floor < 1.0))
        throw InputError({"", 0, "analysis.rigid_ridge_floor"},
                         fmt::format("{}", options.rigid_ridge_floor),
                         "ridge floor outside its range", "[0, 1)");
    if (!(options.eps > 0.0 && options.eps < 1.0))
        throw InputError({"", 0, "analysis.eps"}, fmt::format("{}", options.eps),
                         "SZ threshold outside its range", "(0, 1)");
    for (double e : options.eps_variants)
        if (!(e > 0.0 && e < 1.0))
            throw InputError({"", 0, "analysis.eps_variants"}, fmt::format("{}", e),
                             "SZ threshold outside its range", "(0, 1)");
    if (frames.empty())
        throw InputError({"", 0, "frames"}, "0 frames", "the analysis window is empty",
                         ">= 1 frame");
    for (const Frame& f : frames) validate(f);
    // The SZ is found on per-grain window means; one frame stands for itself (no copy).
    Frame averaged;
    if (frames.size() > 1)
        averaged = options.displacement_velocity ? window_displacement_frame(frames, box)
                                                 : window_mean_frame(frames);
    const Frame& mean = frames.size() > 1 ? averaged : frames.front();

    AnalysisResult res;
    res.theta = cone.shape.half_angle;
    res.mean_diameter = mean_diameter;
    res.cone_velocity_z = cone.velocity_z;
    res.frames = static_cast<int>(frames.size());
    res.time_first = frames.front().time;
    res.time_last = frames.back().time;
    res.tip_travel = std::abs(frames.back().tip_z - frames.front().tip_z);
    res.tip_depth = frames.back().tip_depth;
    res.measured_phi =
        predict(options.phi_measured, cone.shape.half_angle, "analysis.phi_measured");
    res.paper_phi = predict(options.phi_paper, cone.shape.half_angle, "analysis.phi_paper");
    res.slab_half_width = options.slab_half_width_d * mean_diameter;
    res.eps = options.eps;
    res.window_travel = options.window_travel_d * mean_diameter;
    if (res.paper_phi.beta_pred)
        res.paper_sz = predicted_sz(cone.shape, res.tip_depth, *res.paper_phi.beta_pred);

    if (options.compute_fields) {
        const double h = options.grid_spacing_d * mean_diameter;
        FieldOptions fo;
        fo.slab_half_width = res.slab_half_width;
        fo.max_edge = options.max_edge_d * mean_diameter;
        fo.coarse_graining = options.coarse_graining_d * mean_diameter;
        const GridSpec slab_grid =
            options.slab_grid.value_or(default_grid(SectionKind::slab, cone, mean_diameter, h));
        const GridSpec axi_grid = options.axisymmetric_grid.value_or(
            default_grid(SectionKind::axisymmetric, cone, mean_diameter, h));
        // The axisymmetric triangulation holds nearly every grain and is sequential: it runs
        // on its own thread while this one does the slab and the stagnant zones.
        auto axisymmetric = std::async(std::launch::async, [&] {
            return section_field(frames, SectionKind::axisymmetric, cone, box, axi_grid, fo);
        });
        res.slab = section_field(frames, SectionKind::slab, cone, box, slab_grid, fo);
        find_stagnant_zones(mean, cone, box, mean_diameter, options, res);
        res.axisymmetric = axisymmetric.get();
        RigidZoneOptions ro;
        ro.coarse_graining = options.rigid_coarse_graining_d * mean_diameter;
        ro.face_band = options.rigid_face_band_d * mean_diameter;
        ro.ridge_window = options.rigid_ridge_window_d * mean_diameter;
        ro.ridge_floor = options.rigid_ridge_floor;
        ro.min_opening = options.rigid_min_opening_d * mean_diameter;
        ro.fit = sz_options(options, options.eps, mean_diameter).fit;
        // The strain rate's hoop term needs cells at r > 0 (a default grid has them).
        if (res.axisymmetric.v_u.size() == res.axisymmetric.grid.cells() &&
            res.axisymmetric.grid.origin_u > 0.0)
            res.rigid = find_rigid_zones(res.axisymmetric.v_u, res.axisymmetric.v_z,
                                         res.axisymmetric.grid, cone, res.tip_depth, ro);
    } else {
        find_stagnant_zones(mean, cone, box, mean_diameter, options, res);
    }
    return res;
}

}  // namespace conepen::analysis
