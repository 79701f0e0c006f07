
#include "run_views.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <utility>

#include "analysed_section.hpp"
#include "core/cone_geometry.hpp"
#include "core/error.hpp"
#include "core/scene.hpp"
#include "core/units.hpp"
#include "io/run_file.hpp"
#include "models/fit_window.hpp"
#include "models/k_phi.hpp"
#include "models/penetration_volume.hpp"
#include "models/resistive_force.hpp"
#include "models/tip_shape_factor.hpp"

namespace conepen::render {

namespace {

// The force-depth curves start at this fraction of the fit window's shallowest depth [-].
constexpr double kDemFromWindowStart = 0.25;
// Longest edge of the SZ's alpha shape: the diameter of its probing disk, 2 x 1 d [d].
constexpr double kMaxSzEdgeD = 2.0;

double need(const RunReader& run, const std::string& group, const std::string& key) {
    if (!run.has_scalar(group, key))
        throw InputError({run.path(), 0, "/" + group + "/" + key}, "missing",
                         "the renders need this scalar");
    return run.scalar(group, key);
}

// The frame to draw: the analysed one when /analysis names it, else the last with a cone.
std::string chosen_frame(const std::string& run_path, const std::optional<RunAnalysis>& a) {
    const std::vector<FrameStamp> stamps = frame_stamps(run_path);
    if (a) {
        for (const FrameStamp& s : stamps)
            if (s.name == a->last_frame) return s.name;
    }
    for (auto it = stamps.rbegin(); it != stamps.rend(); ++it)
        if (std::isfinite(it->tip_z)) return it->name;
    throw InputError({run_path, 0, "/frames"}, "no frame with a cone tip", "nothing to draw",
                     "frames with a finite tip_z");
}

// A short name of where K_phi came from, for a chart title.
std::string k_phi_short_label(models::KphiSource source) {
    switch (source) {
        case models::KphiSource::paper_calibration:
            return "calibration";
        case models::KphiSource::uniform_base:
            return "model A = 1";
        case models::KphiSource::material_override:
            return "material override";
    }
    return "";
}

// Model curves of Eqs. 1 and 7 at the DEM's depths of the fit window of D_MALT and D_TS (the
// deepest 80 % of the samples in the bed, models/fit_window.hpp): the range in which the paper
// compares them. Below it a continuum force of a few micronewtons would stretch the log axis
// over decades that hold only the noise of the first grain contacts.
void add_model_curves(RunForceDepth& v, const Series& s, const ConeGeometry& cone,
                      const models::BedProperties& bed) {
    if (!v.phi_paper) return;
    const models::FitWindow window = models::select_fit_window(s.tip_depth, s.force_z);
    if (window.indices.empty()) return;
    const double f = models::tip_shape_factor(cone.half_angle, *v.phi_paper).f;
    render::ForceCurve malt{cone.half_angle, {}, {}}, modified{cone.half_angle, {}, {}};
    for (std::size_t k : window.indices) {
        const double z = s.tip_depth[k];  // [m]
        malt.depth.push_back(z);
        malt.force.push_back(models::malt_force(z, cone, v.k_phi, bed));
        modified.depth.push_back(z);
        modified.force.push_back(models::modified_force(z, cone, v.k_phi, f, bed));
    }
    v.plot.malt.push_back(std::move(malt));
    v.plot.modified.push_back(std::move(modified));
}

}  // namespace

RunForceDepth load_force_depth(const RunReader& run, std::optional<double> phi_fallback) {
    RunForceDepth v;
    std::optional<MaterialSpec> material;
    v.run_name = std::filesystem::path(run.path()).parent_path().filename().string();
    try {
        const Scene sc =
            load_scene_string(run.resolved_toml(), run.path() + ":/scene/resolved_toml");
        if (!sc.name.empty()) v.run_name = sc.name;
        v.material_name = sc.material.name;
        material = sc.material;
    } catch (const std::exception&) {
        // An imported run may carry no scene of conepen's: fall back on the scalars.
    }
    if (v.run_name.empty()) v.run_name = std::filesystem::path(run.path()).stem().string();
    if (run.has_scalar("scene", "material/repose_angle_paper"))
        v.phi_paper = run.scalar("scene", "material/repose_angle_paper");
    else
        v.phi_paper = phi_fallback;
    v.theta = need(run, "scene", "intruder/half_angle");
    const ConeGeometry shape{v.theta, need(run, "scene", "intruder/radius"),
                             run.has_scalar("scene", "intruder/shaft_height")
                                 ? run.scalar("scene", "intruder/shaft_height")
                                 : 0.0};
    models::BedProperties bed;
    bed.grain_density = need(run, "scene", "material/density");
    bed.packing_fraction = need(run, "bed", "psi_bulk");
    if (v.phi_paper) {
        if (material) {
            const models::KphiChoice k = models::choose_k_phi(*material, *v.phi_paper);
            v.k_phi = k.K_phi;
            v.k_phi_label = k_phi_short_label(k.source);
        } else {
            const models::KphiResult k = models::k_phi(*v.phi_paper);
            v.k_phi = k.K_phi;
            v.k_phi_label = k_phi_short_label(k.source);
        }
    }
    v.plot.material = v.material_name;
    v.plot.runs = {v.run_name};
    v.plot.phi_paper = v.phi_paper;
    v.plot.k_phi = v.k_phi;
    v.plot.k_phi_label = v.k_phi_label;
    const Series s = run.series();
    add_force_depth(v, s.tip_depth, s.force_z, shape, bed);
    return v;
}

void add_force_depth(RunForceDepth& v, const std::vector<double>& depth,
                     const std::vector<double>& force, const ConeGeometry& cone,
                     const models::BedProperties& bed) {
    if (depth.size() != force.size())
        throw InputError({v.run_name, 0, "z_p, F_z"},
                         fmt::format("{} against {}", depth.size(), force.size()),
                         "arrays of different lengths");
    Series s;
    s.tip_depth = depth;
    s.force_z = force;
    // The DEM curve from a quarter of the fit window's shallowest depth: above it lie the first
    // grain contacts, whose forces at depths of microns would stretch the log axis over decades
    // that show nothing of the penetration (the paper's Fig. 3 starts near one grain radius).
    const models::FitWindow window = models::select_fit_window(s.tip_depth, s.force_z);
    render::ForceCurve dem{cone.half_angle, {}, {}};
    for (std::size_t k = 0; k < depth.size(); ++k)
        if (window.indices.empty() || depth[k] >= kDemFromWindowStart * window.z_from) {
            dem.depth.push_back(depth[k]);
            dem.force.push_back(force[k]);
        }
    v.plot.dem.push_back(std::move(dem));
    add_model_curves(v, s, cone, bed);
}

std::vector<render::PlanePoint> field_zone_outline(const std::vector<double>& boundary_r,
                                                   const std::vector<double>& boundary_z,
                                                   double tip_z) {
    const std::size_t n = std::min(boundary_r.size(), boundary_z.size());
    std::vector<render::PlanePoint> line;
    if (n < 2) return line;
    line.reserve(2 * n);
    for (std::size_t k = 0; k < n; ++k) line.push_back({-boundary_r[k], boundary_z[k] + tip_z});
    for (std::size_t k = n; k-- > 0;) line.push_back({boundary_r[k], boundary_z[k] + tip_z});
    return line;
}

std::vector<render::PlanePoint> sz_outline(const std::vector<double>& boundary_r,
                                           const std::vector<double>& boundary_z, double tip_z,
                                           double max_edge) {
    const std::size_t n = std::min(boundary_r.size(), boundary_z.size());
    if (n < 2) return {};
    // The points follow the boundary loop; where it crossed into r < 0 two neighbours lie
    // farther apart than any edge of the alpha shape can be.
    std::size_t widest = 0;
    double widest_gap = -1.0;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t next = (k + 1) % n;
        const double gap =
            std::hypot(boundary_r[next] - boundary_r[k], boundary_z[next] - boundary_z[k]);
        if (gap > widest_gap) {
            widest_gap = gap;
            widest = k;
        }
    }
    const bool spans_axis = widest_gap > max_edge;
    std::size_t start = (widest + 1) % n;
    if (!spans_axis) {  // a loop within r >= 0: start at the point nearest the tip
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < n; ++k) {
            const double d = std::hypot(boundary_r[k], boundary_z[k]);
            if (d < nearest) {
                nearest = d;
                start = k;
            }
        }
    }
    std::vector<render::PlanePoint> arc;
    for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = (start + k) % n;
        arc.push_back({boundary_r[i], boundary_z[i] + tip_z});
    }
    if (!spans_axis) arc.push_back(arc.front());
    // Mirror image, reversed, then the arc. An arc across the axis joins its mirror near the
    // axis at both ends; two separate loops join through the tip, along the cone's faces.
    std::vector<render::PlanePoint> out;
    for (auto it = arc.rbegin(); it != arc.rend(); ++it) out.push_back({-(*it)[0], (*it)[1]});
    if (!spans_axis) out.push_back({0.0, tip_z});
    out.insert(out.end(), arc.begin(), arc.end());
    if (spans_axis) out.push_back(out.front());
    return out;
}

std::optional<render::AxisymmetricField> axisymmetric_field(const AnalysisGridRecord& grid,
                                                            double tip_z) {
    if (grid.nu < 1 || grid.nz < 1 || !(grid.spacing > 0.0) || grid.v_z.size() != grid.cells())
        return std::nullopt;
    const double h = grid.spacing;  // [m]
    int first = 0;                  // first column whose lower edge is at r >= 0 (to round-off)
    while (first < grid.nu && grid.origin_u + (first - 0.5) * h < -1e-9 * h) ++first;
    render::AxisymmetricField f;
    f.nr = grid.nu - first;
    f.nz = grid.nz;
    f.dr = f.dz = h;
    f.r0 = std::max(0.0, grid.origin_u + (first - 0.5) * h);
    f.z0 = tip_z + grid.origin_z - 0.5 * h;
    std::size_t filled = 0;
    for (int j = 0; j < grid.nz; ++j)
        for (int i = first; i < grid.nu; ++i) {
            const double v = grid.v_z[static_cast<std::size_t>(j) * grid.nu + i];
            f.values.push_back(v);
            filled += std::isfinite(v);
        }
    if (f.nr < 1 || filled == 0) return std::nullopt;
    return f;
}

RunViews load_run_views(const std::string& run_path) {
    RunViews v;
    v.analysis = read_run_analysis(run_path);
    const RunReader run(run_path);
    v.frame_name = chosen_frame(run_path, v.analysis);
    v.frame = run.read_frame(v.frame_name);
    v.tip_depth = v.frame.tip_depth;

    const std::optional<double> analysed_phi =
        v.analysis ? v.analysis->phi_paper : std::optional<double>();
    RunForceDepth fd = load_force_depth(run, analysed_phi);
    v.run_name = fd.run_name;
    v.material_name = fd.material_name;
    v.phi_paper = fd.phi_paper;
    v.k_phi = fd.k_phi;
    v.k_phi_label = fd.k_phi_label;
    v.force_depth = std::move(fd.plot);

    PlacedCone& cone = v.overlays.cone;
    cone.axis_x = need(run, "bed", "axis_x");
    cone.axis_y = need(run, "bed", "axis_y");
    cone.shape.half_angle = need(run, "scene", "intruder/half_angle");
    cone.shape.radius = need(run, "scene", "intruder/radius");
    if (run.has_scalar("scene", "intruder/shaft_height"))
        cone.shape.shaft_height = run.scalar("scene", "intruder/shaft_height");
    cone.tip_z = v.frame.tip_z;
    v.overlays.surface_z = need(run, "bed", "surface_z");
    // The slab and the predicted SZ as the analysis wrote them; without them (not analysed, or
    // analysed before /analysis/settings existed) the analysis's defaults, computed alike.
    const std::optional<render::AnalysedSection> analysed =
        v.analysis && v.analysis->last_frame == v.frame_name ? render::analysed_section(*v.analysis)
                                                             : std::nullopt;
    if (analysed) {
        v.slab_half_width = analysed->slab_half_width;
        v.overlays.beta = analysed->beta;
        v.overlays.predicted_sz = analysed->predicted_sz;
    } else {
        v.slab_half_width = kSlabHalfWidthDiameters * need(run, "bed", "mean_diameter");
        if (v.phi_paper) {
            v.overlays.beta = models::stagnant_zone_half_angle(*v.phi_paper);
            const PredictedSz p =
                predicted_sz(cone.shape, v.overlays.surface_z - cone.tip_z, v.overlays.beta);
            v.overlays.predicted_sz = render::predicted_sz_outline(p.expected, p.base_radius,
                                                                   p.base_z, p.apex_z, cone.tip_z);
        }
    }

    if (v.analysis) {
        const RunAnalysis& a = *v.analysis;
        if (a.last_frame == v.frame_name && a.sz.found) {
            v.overlays.measured_sz = sz_outline(a.sz.boundary_r, a.sz.boundary_z, a.tip_z,
                                                kMaxSzEdgeD * a.mean_diameter);
            v.overlays.measured_sz_eps = a.sz.eps;
        }
        v.axisymmetric = axisymmetric_field(a.axisymmetric, a.tip_z);
        if (a.last_frame == v.frame_name && a.rigid_zone) {
            for (const auto& [name, b] : {std::pair{"half jump", &a.rigid_zone->half_jump},
                                          std::pair{"shear ridge", &a.rigid_zone->shear_ridge}}) {
                if (b->status != "ok") continue;
                const std::string beta =
                    std::isfinite(b->beta_meas)
                        ? fmt::format("beta = {:.1f} deg", rad_to_deg(b->beta_meas))
                        : std::string("beta not fitted");
                v.overlays.field_zones.push_back(
                    {fmt::format("zone by the {}, {}{}", name, beta, b->zone ? "" : " (no zone)"),
                     field_zone_outline(b->boundary_r, b->boundary_z, a.tip_z)});
            }
        }
    }

    return v;
}

}  // namespace conepen::render
