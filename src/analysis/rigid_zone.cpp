#include "analysis/rigid_zone.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "analysis/coarse_graining.hpp"
#include "analysis/quantile.hpp"
#include "analysis/shear_rate.hpp"
#include "core/error.hpp"

namespace conepen::analysis {

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return quantile_of_sorted(v, 0.5);
}

// What the row scans share: the grid, the fields and where each row starts.
struct Rows {
    const GridSpec& g;
    const PlacedCone& cone;
    double face_band;

    // The first filled cell of row j outside the cone: above the tip within face_band (plus a
    // cell) of the face, measured across it (a blunt cone's face is nearly level, so a grain's
    // width across it spans several cells along the row); below the tip within as much of the
    // axis. nullopt when there is none.
    std::optional<int> start(int j, const std::vector<double>& f) const {
        const double z = g.z_at(j);
        const double reach = face_band + g.spacing;
        const double r_face = z > 0.0 ? z * std::tan(cone.shape.half_angle) : 0.0;
        for (int i = 0; i < g.nu; ++i) {
            const double r = g.u_at(i);
            if (r <= r_face || inside_cone(r, z, cone)) continue;
            const double off = z > 0.0 ? distance_to_cone_face(r, z, cone) : r;
            if (off > reach) return std::nullopt;
            if (std::isfinite(f[g.index(i, j)])) return i;
        }
        return std::nullopt;
    }
    // Rows from the top of the wetted face downward.
    int top_row(double top_z) const {
        return std::min(g.nz - 1, static_cast<int>(std::floor((top_z - g.origin_z) / g.spacing)));
    }
};

void fit_boundary(RigidZone& zone, const PlacedCone& cone, const BetaFitOptions& fit,
                  double min_opening) {
    if (zone.boundary_r.empty()) {
        zone.status = RigidZoneStatus::no_boundary;
        return;
    }
    const FlankPoints flank = select_flank(zone.boundary_r, zone.boundary_z, cone, fit);
    if (flank.r.empty()) {
        zone.status = RigidZoneStatus::on_face;
        return;
    }
    zone.status = RigidZoneStatus::ok;
    zone.beta = fit_flank_angle(flank.r, flank.z, fit);
    const BetaFit& b = zone.beta;
    const double theta = cone.shape.half_angle;
    zone.zone = b.status == BetaFitStatus::ok && b.ci_lo > 0.0 && b.ci_hi < theta &&
                (b.z_hi - b.z_lo) * (std::tan(theta) - std::tan(b.beta)) >= min_opening;
}

void trace_half_jump(const RigidZones& z, const Rows& rows, double top_z, RigidZone& out) {
    const GridSpec& g = rows.g;
    const double jump = std::hypot(z.zone_v_r, z.zone_v_z);
    auto off = [&](std::size_t c) {  // |v - v_zone| - jump / 2: negative inside the zone
        return std::hypot(z.v_r[c] - z.zone_v_r, z.v_z[c] - z.zone_v_z) - 0.5 * jump;
    };
    bool seen = false;
    for (int j = rows.top_row(top_z); j >= 0; --j) {
        const std::optional<int> i0 = rows.start(j, z.v_z);
        const bool below_tip = g.z_at(j) <= 0.0;
        if (!i0 || !std::isfinite(z.v_r[g.index(*i0, j)]) || off(g.index(*i0, j)) >= 0.0) {
            if (seen && below_tip) break;  // past the apex
            continue;
        }
        int i = *i0;
        auto filled = [&](int k) {
            const std::size_t c = g.index(k, j);
            return std::isfinite(z.v_r[c]) && std::isfinite(z.v_z[c]);
        };
        while (i + 1 < g.nu && filled(i + 1) && off(g.index(i + 1, j)) < 0.0) ++i;
        if (i + 1 >= g.nu || !filled(i + 1)) continue;  // the zone runs off the field
        const double fa = off(g.index(i, j)), fb = off(g.index(i + 1, j));
        out.boundary_r.push_back(g.u_at(i) + g.spacing * (-fa) / (fb - fa));
        out.boundary_z.push_back(g.z_at(j));
        seen = true;
    }
}

void trace_ridge(const RigidZones& z, const Rows& rows, double top_z, double window,
                 double floor_fraction, RigidZone& out) {
    const GridSpec& g = rows.g;
    const std::vector<double>& s = z.shear_rate;
    const int reach = std::max(1, static_cast<int>(std::ceil(window / g.spacing)));
    std::optional<double> last_r;
    std::vector<double> ridge;
    for (int j = rows.top_row(top_z); j >= 0; --j) {
        const std::optional<int> i0 = rows.start(j, s);
        if (!i0) {
            if (last_r) break;
            continue;
        }
        int lo = *i0, hi = std::min(g.nu - 1, *i0 + reach);
        if (last_r) {
            const int c = static_cast<int>(std::lround((*last_r - g.origin_u) / g.spacing));
            lo = std::max(lo, c - reach);
            hi = std::min(g.nu - 1, c + reach);
        }
        int best = -1;
        for (int i = lo; i <= hi; ++i) {
            const double v = s[g.index(i, j)];
            if (std::isfinite(v) && (best < 0 || v > s[g.index(best, j)])) best = i;
        }
        if (best < 0) break;
        // A maximum on the window's edge with more beyond it: the ridge moved farther than
        // the window since the last row. Climb along the row to its top (never through the
        // face, and at most one more window).
        auto at = [&](int k) { return k >= *i0 && k < g.nu ? s[g.index(k, j)] : -1.0; };
        for (int step = 0; step < reach && best == hi && at(best + 1) > at(best); ++step)
            hi = ++best;
        for (int step = 0; step < reach && best == lo && at(best - 1) > at(best); ++step)
            lo = --best;
        const double peak = s[g.index(best, j)];
        if (!(peak > 0.0)) break;  // a field without shear has no ridge
        if (ridge.size() >= 3 && peak < floor_fraction * median(ridge)) break;
        double r = g.u_at(best);
        if (best > 0 && best + 1 < g.nu) {
            const double a = s[g.index(best - 1, j)], c = s[g.index(best + 1, j)];
            const double curv = a - 2.0 * peak + c;
            if (std::isfinite(a) && std::isfinite(c) && curv < 0.0)
                r += g.spacing * std::clamp(0.5 * (a - c) / curv, -0.5, 0.5);
        }
        ridge.push_back(peak);
        out.boundary_r.push_back(r);
        out.boundary_z.push_back(g.z_at(j));
        last_r = r;
        if (g.z_at(j) <= 0.0 && best == 0) break;  // the ridge reached the axis: the apex
    }
}

}  // namespace

const char* to_string(RigidZoneMethod m) {
    return m == RigidZoneMethod::half_jump ? "half_jump" : "shear_ridge";
}

const char* to_string(RigidZoneStatus s) {
    switch (s) {
        case RigidZoneStatus::ok:
            return "ok";
        case RigidZoneStatus::no_field:
            return "no filled cell in the section";
        case RigidZoneStatus::no_face:
            return "no filled cell along the wetted face";
        case RigidZoneStatus::no_jump:
            return "the face layer barely moves";
        case RigidZoneStatus::no_boundary:
            return "no row gave a boundary point";
        case RigidZoneStatus::on_face:
            return "the boundary stays on the face";
    }
    return "unknown";
}

RigidZones find_rigid_zones(const std::vector<double>& field_v_r,
                            const std::vector<double>& field_v_z, const GridSpec& g,
                            const PlacedCone& cone, double surface_z, const RigidZoneOptions& o) {
    CONEPEN_CHECK(field_v_r.size() == g.cells() && field_v_z.size() == g.cells(),
                  "velocity channels do not match the grid");
    CONEPEN_CHECK(o.face_band > 0.0 && o.ridge_window > 0.0 && o.min_opening >= 0.0,
                  "face band and ridge window > 0, opening >= 0");
    CONEPEN_CHECK(o.ridge_floor >= 0.0 && o.ridge_floor < 1.0, "ridge floor in [0, 1)");
    RigidZones z;
    z.half_jump.method = RigidZoneMethod::half_jump;
    z.shear_ridge.method = RigidZoneMethod::shear_ridge;
    const double height = cone.shape.height();
    z.top_z = std::isfinite(surface_z) ? std::clamp(surface_z, 0.0, height) : height;
    const bool smooth = o.coarse_graining > 0.0;
    z.v_r = smooth ? gaussian_coarse_grain(field_v_r, g, o.coarse_graining) : field_v_r;
    z.v_z = smooth ? gaussian_coarse_grain(field_v_z, g, o.coarse_graining) : field_v_z;
    if (std::none_of(z.v_z.begin(), z.v_z.end(), [](double v) { return std::isfinite(v); }))
        return z;  // both no_field
    z.shear_rate = shear_strain_rate(z.v_r, z.v_z, g);

    // The zone's velocity: the cells along the face over the middle half of its wetted height.
    std::vector<double> face_r, face_z;
    for (int j = 0; j < g.nz; ++j) {
        const double zc = g.z_at(j);
        if (zc < 0.25 * z.top_z || zc > 0.75 * z.top_z) continue;
        for (int i = 0; i < g.nu; ++i) {
            const double r = g.u_at(i);
            const std::size_t c = g.index(i, j);
            if (!std::isfinite(z.v_r[c]) || !std::isfinite(z.v_z[c]) || inside_cone(r, zc, cone))
                continue;
            if (distance_to_cone_face(r, zc, cone) > o.face_band) continue;
            face_r.push_back(z.v_r[c]);
            face_z.push_back(z.v_z[c]);
        }
    }
    const Rows rows{g, cone, o.face_band};
    if (face_r.empty()) {
        z.half_jump.status = RigidZoneStatus::no_face;
    } else {
        z.zone_v_r = median(face_r);
        z.zone_v_z = median(face_z);
        const double vc = std::abs(cone.velocity_z);
        z.slip = std::hypot(z.zone_v_r, z.zone_v_z - cone.velocity_z) / vc;
        if (std::hypot(z.zone_v_r, z.zone_v_z) < o.min_jump * vc) {
            z.half_jump.status = RigidZoneStatus::no_jump;
        } else {
            trace_half_jump(z, rows, z.top_z, z.half_jump);
            fit_boundary(z.half_jump, cone, o.fit, o.min_opening);
        }
    }
    trace_ridge(z, rows, z.top_z, o.ridge_window, o.ridge_floor, z.shear_ridge);
    fit_boundary(z.shear_ridge, cone, o.fit, o.min_opening);
    return z;
}

}  // namespace conepen::analysis
