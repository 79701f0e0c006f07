#include "models/fit_window.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace conepen::models {

void check_force_series(std::span<const double> z_p, std::span<const double> F_z) {
    if (z_p.size() != F_z.size())
        throw InputError(InputLocation{"", 0, "F_z"}, fmt::format("{} samples", F_z.size()),
                         fmt::format("force series and depth series differ in length "
                                     "({} depths)",
                                     z_p.size()),
                         "one F_z [N] per z_p [m]");
    for (std::size_t i = 0; i < z_p.size(); ++i) {
        if (!std::isfinite(z_p[i]))
            throw InputError(InputLocation{"", 0, fmt::format("z_p[{}]", i)},
                             fmt::format("{:g}", z_p[i]), "depth sample is not a finite number",
                             "finite depth [m]");
        if (!std::isfinite(F_z[i]))
            throw InputError(InputLocation{"", 0, fmt::format("F_z[{}]", i)},
                             fmt::format("{:g}", F_z[i]), "force sample is not a finite number",
                             "finite force [N]");
    }
}

FitWindow select_fit_window(std::span<const double> z_p, std::span<const double> F_z,
                            double keep_fraction) {
    if (!(keep_fraction > 0.0 && keep_fraction <= 1.0))
        throw InputError(InputLocation{"", 0, "keep_fraction"}, fmt::format("{:g}", keep_fraction),
                         "share of samples to fit out of range", "(0, 1]");
    check_force_series(z_p, F_z);
    FitWindow w;
    std::vector<std::size_t> in_bed;
    for (std::size_t i = 0; i < z_p.size(); ++i)
        if (z_p[i] > 0.0) in_bed.push_back(i);
    std::stable_sort(in_bed.begin(), in_bed.end(),
                     [&](std::size_t a, std::size_t b) { return z_p[a] < z_p[b]; });
    w.n_in_bed = in_bed.size();
    // ceil(f n) by sample count; the 1e-9 guards against f n landing a rounding error above an
    // integer (0.8 * 10 must keep 8, not 9).
    const double want = keep_fraction * static_cast<double>(in_bed.size());
    const auto n_keep = std::min(in_bed.size(), static_cast<std::size_t>(std::ceil(want - 1e-9)));
    w.indices.assign(in_bed.end() - static_cast<std::ptrdiff_t>(n_keep), in_bed.end());
    if (!w.indices.empty()) {
        w.z_from = z_p[w.indices.front()];
        w.z_to = z_p[w.indices.back()];
    }
    if (z_p.empty())
        w.reason = "no force samples";
    else if (in_bed.empty())
        w.reason = fmt::format("no sample with the tip in the bed (z_p > 0) among {}", z_p.size());
    else if (w.indices.size() < kMinFitSamples)
        w.reason = fmt::format(
            "only {} samples in the fit window ({} with z_p > 0); at least "
            "{} needed",
            w.indices.size(), in_bed.size(), kMinFitSamples);
    return w;
}

ForceSamples samples_up_to_depth(std::span<const double> z_p, std::span<const double> F_z,
                                 double z_max) {
    check_force_series(z_p, F_z);
    if (std::isnan(z_max))
        throw InputError(InputLocation{"", 0, "z_max"}, "nan", "depth limit is not a number",
                         "a depth [m] or +inf");
    ForceSamples out;
    for (std::size_t i = 0; i < z_p.size(); ++i)
        if (z_p[i] <= z_max) {
            out.z_p.push_back(z_p[i]);
            out.F_z.push_back(F_z[i]);
        }
    return out;
}

}  // namespace conepen::models
