// The samples a fit of F_z,DEM(z_p) uses: "the last 80 % of F_z,DEM" (Iikawa & Katsuragi,
// Sec. 3.1, for D_MALT and D_TS, Eqs. 6 and 8). conepen reads this as:
//
//   1. keep the samples with the tip in the bed, z_p > 0 (before contact V_p = 0);
//   2. order them by depth (stable, so equal depths keep their recording order);
//   3. keep the deepest ceil(0.8 n) of these n samples, by sample count.
//
// With a constant penetration speed this is the last 80 % of the recorded penetration. A
// window of fewer than kMinFitSamples samples is reported through `reason`, not thrown.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace conepen::models {

inline constexpr double kPaperFitFraction = 0.8;  // share of the samples kept [-]
// A ratio with its standard error needs n - 1 >= 2, a slope with its standard error n - 2 >= 1.
inline constexpr std::size_t kMinFitSamples = 3;

// Throws InputError unless z_p [m] and F_z [N] have equal lengths and hold finite numbers
// (the message names the first bad index).
void check_force_series(std::span<const double> z_p, std::span<const double> F_z);

struct FitWindow {
    std::vector<std::size_t> indices;  // into z_p / F_z, shallowest first
    std::size_t n_in_bed = 0;          // samples with z_p > 0
    double z_from = 0.0, z_to = 0.0;   // depth range of the window [m]; 0 when empty
    std::string reason;                // why the window is unusable; empty when usable
    bool usable() const { return reason.empty(); }
};

// keep_fraction in (0, 1] (InputError otherwise); the arrays are validated as above.
FitWindow select_fit_window(std::span<const double> z_p, std::span<const double> F_z,
                            double keep_fraction = kPaperFitFraction);

// The samples with z_p <= z_max (in recording order): the paper's runs stop at base burial, so
// a run pushed on past it (a margin) is fitted on its samples up to burial. z_max = +inf keeps
// every sample. The arrays are validated as above; z_max must not be NaN.
struct ForceSamples {
    std::vector<double> z_p, F_z;  // [m], [N]
};
ForceSamples samples_up_to_depth(std::span<const double> z_p, std::span<const double> F_z,
                                 double z_max);

}  // namespace conepen::models
