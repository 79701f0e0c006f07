#include "models/loglog_slope.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "core/constants.hpp"
#include "core/error.hpp"

namespace conepen::models {

namespace {

// OLS of ln F on ln(z + z_origin) over the samples `idx` with F_z > 0; z_from / z_to already
// set.
SlopeFit fit_indices(std::span<const double> z_p, std::span<const double> F_z,
                     const std::vector<std::size_t>& idx, SlopeFit s, double z_origin = 0.0) {
    std::vector<double> lx, ly;
    for (std::size_t i : idx) {
        if (F_z[i] > 0.0) {
            lx.push_back(std::log(z_p[i] + z_origin));
            ly.push_back(std::log(F_z[i]));
        }
    }
    s.n = lx.size();
    if (s.n < kMinFitSamples) {
        s.reason = fmt::format(
            "only {} of the {} samples in the fit window have F_z > 0; at "
            "least {} needed",
            s.n, idx.size(), kMinFitSamples);
        return s;
    }
    const double m = static_cast<double>(s.n);
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < s.n; ++i) {
        mx += lx[i];
        my += ly[i];
    }
    mx /= m;
    my /= m;
    double sxx = 0.0, sxy = 0.0;
    for (std::size_t i = 0; i < s.n; ++i) {
        sxx += (lx[i] - mx) * (lx[i] - mx);
        sxy += (lx[i] - mx) * (ly[i] - my);
    }
    if (!(sxx > 0.0)) {
        s.reason = "all samples of the fit window lie at one depth";
        return s;
    }
    s.slope = sxy / sxx;
    s.ln_prefactor = my - s.slope * mx;
    double ss = 0.0;
    for (std::size_t i = 0; i < s.n; ++i) {
        const double r = ly[i] - s.ln_prefactor - s.slope * lx[i];
        ss += r * r;
    }
    s.standard_error = std::sqrt(ss / (m - 2.0) / sxx);
    return s;
}

}  // namespace

SlopeFit loglog_slope(std::span<const double> z_p, std::span<const double> F_z,
                      double keep_fraction) {
    const FitWindow window = select_fit_window(z_p, F_z, keep_fraction);
    SlopeFit s;
    s.z_from = window.z_from;
    s.z_to = window.z_to;
    if (!window.usable()) {
        s.reason = window.reason;
        return s;
    }
    return fit_indices(z_p, F_z, window.indices, s);
}

SlopeFit loglog_slope_between(std::span<const double> z_p, std::span<const double> F_z,
                              double z_from, double z_to, double z_origin) {
    check_force_series(z_p, F_z);
    if (!(z_from > 0.0) || !(z_to > z_from))
        throw InputError(InputLocation{"", 0, "z_from, z_to"},
                         fmt::format("{:g} m, {:g} m", z_from, z_to), "not a depth range",
                         "0 < z_from < z_to");
    if (!(z_origin >= 0.0) || !std::isfinite(z_origin))
        throw InputError(InputLocation{"", 0, "z_origin"}, fmt::format("{:g} m", z_origin),
                         "not an origin below the tip", "0 <= z_origin < inf");
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < z_p.size(); ++i)
        if (z_p[i] >= z_from && z_p[i] <= z_to) idx.push_back(i);
    SlopeFit s;
    s.z_from = z_from;
    s.z_to = z_to;
    return fit_indices(z_p, F_z, idx, s, z_origin);
}

double grain_scale_origin(double half_angle, double mean_radius) {
    if (!(half_angle > 0.0 && half_angle <= 0.5 * kPi) || !(mean_radius > 0.0) ||
        !std::isfinite(mean_radius))
        throw InputError(InputLocation{"", 0, "half_angle, mean_radius"},
                         fmt::format("{:g} rad, {:g} m", half_angle, mean_radius),
                         "not a cone and a grain", "0 < Theta <= pi/2, 0 < r < inf");
    return mean_radius * (1.0 / std::sin(half_angle) - 1.0);
}

ContinuumWindow continuum_window(double half_angle, double radius, double mean_diameter,
                                 double diameters) {
    if (!(half_angle > 0.0 && half_angle < 0.5 * kPi) || !(radius > 0.0) ||
        !(mean_diameter > 0.0) || !(diameters > 0.0))
        throw InputError(InputLocation{"", 0, "half_angle, radius, mean_diameter, diameters"},
                         fmt::format("{:g} rad, {:g} m, {:g} m, {:g}", half_angle, radius,
                                     mean_diameter, diameters),
                         "not a cone in grains", "0 < Theta < pi/2; R, d and the count > 0");
    ContinuumWindow w;
    w.z_from = diameters * mean_diameter / std::tan(half_angle);
    w.z_to = radius / std::tan(half_angle);
    w.usable = w.z_to > w.z_from;
    return w;
}

}  // namespace conepen::models
