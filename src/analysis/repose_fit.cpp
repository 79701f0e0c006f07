#include "analysis/repose_fit.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace conepen::analysis {

namespace {

[[noreturn]] void bad(const std::string& key, const std::string& value, const std::string& problem,
                      const std::string& allowed) {
    throw InputError({"", 0, "repose_fit." + key}, value, problem, allowed);
}

void check_options(const ReposeFitOptions& o) {
    if (!(o.cell_size >= 0))
        bad("cell_size", fmt::format("{:g}", o.cell_size), "negative", ">= 0 m");
    if (o.sectors < 1) bad("sectors", fmt::format("{}", o.sectors), "no sector", ">= 1");
    if (!(o.lower_fraction >= 0 && o.lower_fraction < o.upper_fraction && o.upper_fraction <= 1))
        bad("lower_fraction", fmt::format("{:g}..{:g}", o.lower_fraction, o.upper_fraction),
            "flank window out of order", "0 <= lower < upper <= 1");
    if (!(o.min_height >= 0))
        bad("min_height", fmt::format("{:g}", o.min_height), "negative", ">= 0 m");
    if (o.min_points < 3)
        bad("min_points", fmt::format("{}", o.min_points), "a line needs more points", ">= 3");
    if (!(o.period_x >= 0 && o.period_y >= 0))
        bad("period_x", fmt::format("{:g}, {:g}", o.period_x, o.period_y), "negative", ">= 0 m");
}

double min_image(double d, double period) {
    if (period > 0) d -= period * std::round(d / period);
    return d;
}

double mean_diameter(std::span<const double> radii) {
    if (radii.empty()) return 0.0;
    return 2.0 * std::accumulate(radii.begin(), radii.end(), 0.0) /
           static_cast<double>(radii.size());
}

int sector_of(double azimuth, int sectors) {
    const int s = static_cast<int>(std::floor((azimuth + kPi) / (2 * kPi) * sectors));
    return std::clamp(s, 0, sectors - 1);
}

struct LineFit {
    bool ok = false;
    double b = 0.0, se_b = 0.0;  // h = a_s - b r
    double apex = 0.0;           // mean a_s over the sectors in the fit [m]
    double rms = 0.0;            // [m]
    std::size_t points = 0;
};

// Least squares h = a_s - b r over the points `idx`, one intercept per sector that has at
// least 3 of them (points of other sectors are left out), common slope b.
LineFit fit_common_slope(const SurfaceProfile& p, const std::vector<std::size_t>& idx,
                         int sectors) {
    LineFit f;
    std::vector<int> count(sectors, 0), column(sectors, -1);
    for (std::size_t k : idx) ++count[sector_of(p.azimuth[k], sectors)];
    int used = 0;
    for (int s = 0; s < sectors; ++s)
        if (count[s] >= 3) column[s] = ++used;
    std::vector<std::size_t> rows;
    for (std::size_t k : idx)
        if (column[sector_of(p.azimuth[k], sectors)] > 0) rows.push_back(k);
    const auto n = static_cast<Eigen::Index>(rows.size());
    const Eigen::Index q = used + 1;
    if (used == 0 || n <= q) return f;
    Eigen::MatrixXd X = Eigen::MatrixXd::Zero(n, q);
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const std::size_t k = rows[i];
        X(i, 0) = -p.r[k];
        X(i, column[sector_of(p.azimuth[k], sectors)]) = 1.0;
        y(i) = p.h[k];
    }
    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
    if (qr.rank() < q) return f;  // all points at one radius: no slope
    const Eigen::VectorXd c = qr.solve(y);
    const double rss = (X * c - y).squaredNorm();
    const Eigen::MatrixXd cov = (X.transpose() * X).inverse();
    f.b = c(0);
    f.se_b = std::sqrt(std::max(0.0, rss / static_cast<double>(n - q) * cov(0, 0)));
    f.apex = c.tail(used).mean();
    f.rms = std::sqrt(rss / static_cast<double>(n));
    f.points = rows.size();
    f.ok = std::isfinite(f.b) && std::isfinite(f.se_b);
    return f;
}

std::vector<std::size_t> select(const std::vector<double>& v, double lo, double hi) {
    std::vector<std::size_t> idx;
    for (std::size_t k = 0; k < v.size(); ++k)
        if (v[k] >= lo && v[k] <= hi) idx.push_back(k);
    return idx;
}

}  // namespace

const char* to_string(ReposeFitStatus s) {
    switch (s) {
        case ReposeFitStatus::ok:
            return "ok";
        case ReposeFitStatus::too_few_grains:
            return "too few grains for a surface";
        case ReposeFitStatus::flat:
            return "no pile: the surface is flat or does not descend from the axis";
        case ReposeFitStatus::too_few_points:
            return "too few surface points on the flank";
    }
    return "unknown";
}

SurfaceProfile surface_profile(std::span<const double> positions, std::span<const double> radii,
                               double centre_x, double centre_y, double base_z,
                               const ReposeFitOptions& options) {
    check_options(options);
    if (positions.size() != 3 * radii.size())
        bad("positions", fmt::format("{} values for {} radii", positions.size(), radii.size()),
            "positions must be N x 3 row-major", fmt::format("{} values", 3 * radii.size()));
    SurfaceProfile out;
    const double cell = options.cell_size > 0 ? options.cell_size : mean_diameter(radii);
    if (radii.empty() || !(cell > 0)) return out;
    struct Top {
        std::int64_t key;
        double top, dx, dy;
    };
    std::vector<Top> tops;
    tops.reserve(radii.size());
    for (std::size_t i = 0; i < radii.size(); ++i) {
        const double dx = min_image(positions[3 * i] - centre_x, options.period_x);
        const double dy = min_image(positions[3 * i + 1] - centre_y, options.period_y);
        const auto ix = static_cast<std::int64_t>(std::floor(dx / cell + 0.5));
        const auto iy = static_cast<std::int64_t>(std::floor(dy / cell + 0.5));
        tops.push_back({(ix << 32) ^ (iy & 0xffffffff), positions[3 * i + 2] + radii[i], dx, dy});
    }
    std::sort(tops.begin(), tops.end(), [](const Top& a, const Top& b) {
        return a.key != b.key ? a.key < b.key : a.top > b.top;
    });
    for (std::size_t k = 0; k < tops.size(); ++k) {
        if (k > 0 && tops[k].key == tops[k - 1].key) continue;  // not the column's highest
        out.r.push_back(std::hypot(tops[k].dx, tops[k].dy));
        out.h.push_back(tops[k].top - base_z);
        out.azimuth.push_back(std::atan2(tops[k].dy, tops[k].dx));
    }
    return out;
}

ReposeFit fit_repose_angle(std::span<const double> positions, std::span<const double> radii,
                           double centre_x, double centre_y, double base_z,
                           const ReposeFitOptions& options) {
    const SurfaceProfile profile =
        surface_profile(positions, radii, centre_x, centre_y, base_z, options);
    ReposeFit f;
    if (radii.size() < options.min_points) return f;  // too_few_grains
    ReposeFitOptions o = options;
    if (!(o.min_height > 0)) o.min_height = 2.0 * mean_diameter(radii);
    return fit_repose_profile(profile, o);
}

ReposeFit fit_repose_profile(const SurfaceProfile& p, const ReposeFitOptions& o) {
    check_options(o);
    CONEPEN_CHECK(p.r.size() == p.h.size() && p.r.size() == p.azimuth.size(), "profile arrays");
    ReposeFit f;
    f.status = ReposeFitStatus::too_few_points;
    if (p.r.size() < o.min_points) return f;
    f.height = *std::max_element(p.h.begin(), p.h.end());
    if (!(f.height > o.min_height)) {
        f.status = ReposeFitStatus::flat;
        return f;
    }
    // First pass on the heights, then on radii from the fitted cone until the window holds.
    std::vector<std::size_t> idx =
        select(p.h, o.lower_fraction * f.height, o.upper_fraction * f.height);
    LineFit line;
    std::vector<std::size_t> fitted;
    for (int pass = 0; pass < 20; ++pass) {
        if (idx.size() < o.min_points) return f;
        line = fit_common_slope(p, idx, o.sectors);
        fitted = idx;
        if (!line.ok) return f;
        if (!(line.b > 0) || !(line.apex > 0)) {
            f.status = ReposeFitStatus::flat;
            return f;
        }
        const double toe = line.apex / line.b;  // [m]
        f.r_lo = (1 - o.upper_fraction) * toe;
        f.r_hi = (1 - o.lower_fraction) * toe;
        std::vector<std::size_t> next = select(p.r, f.r_lo, f.r_hi);
        if (next == idx) break;
        idx = std::move(next);
    }
    f.status = ReposeFitStatus::ok;
    f.phi = std::atan(line.b);
    f.se_fit = line.se_b / (1 + line.b * line.b);
    f.apex_h = line.apex;
    f.toe_r = line.apex / line.b;
    f.points = line.points;
    f.rms_residual = line.rms;

    // One line per sector over the same window: the spread of phi around the pile.
    f.sector_phi.assign(o.sectors, 0.0);
    std::vector<std::vector<std::size_t>> by_sector(o.sectors);
    for (std::size_t k : fitted) by_sector[sector_of(p.azimuth[k], o.sectors)].push_back(k);
    std::vector<double> phis;
    for (int s = 0; s < o.sectors; ++s) {
        if (by_sector[s].size() < o.min_points) continue;
        const LineFit ls = fit_common_slope(p, by_sector[s], o.sectors);
        if (!ls.ok) continue;
        f.sector_phi[s] = std::atan(ls.b);
        phis.push_back(f.sector_phi[s]);
    }
    f.sectors_fitted = static_cast<int>(phis.size());
    if (phis.size() >= 2) {
        const double m = std::accumulate(phis.begin(), phis.end(), 0.0) / phis.size();
        double ss = 0;
        for (double v : phis) ss += (v - m) * (v - m);
        f.se_sectors = std::sqrt(ss / (phis.size() - 1) / phis.size());
    }
    return f;
}

}  // namespace conepen::analysis
