// Power-law exponent of the force curve, F_z ~ c z_p^n: ordinary least squares of
//
//   ln F_z = ln c + n ln z_p
//
// over the samples of the fit window (fit_window.hpp: the deepest 80 % of those with z_p > 0)
// that also have F_z > 0. MALT with Eq. 5 predicts n = 3 while the base is above the surface
// (Iikawa & Katsuragi, Fig. 3). se(n) = sqrt(s^2 / S_xx), s^2 = residual sum of squares
// / (m - 2), S_xx = sum (ln z_i - mean)^2, over the m samples used.
#pragma once

#include <cstddef>
#include <limits>
#include <span>
#include <string>

#include "models/fit_window.hpp"

namespace conepen::models {

struct SlopeFit {
    double slope = std::numeric_limits<double>::quiet_NaN();           // n [-]
    double standard_error = std::numeric_limits<double>::quiet_NaN();  // se(n) [-]
    double ln_prefactor = std::numeric_limits<double>::quiet_NaN();    // ln c, c in [N m^-n]
    std::size_t n = 0;                // samples used (window samples with F_z > 0)
    double z_from = 0.0, z_to = 0.0;  // depth range of the window [m]
    std::string reason;               // why slope is NaN; empty when it is not
    bool ok() const { return reason.empty(); }
};

// z_p [m], F_z [N]; validated by check_force_series (InputError). Unusable data (too few
// positive samples, all at one depth) give NaN and a reason.
SlopeFit loglog_slope(std::span<const double> z_p, std::span<const double> F_z,
                      double keep_fraction = kPaperFitFraction);

// The same fit over the samples with z_from <= z_p <= z_to [m] (0 < z_from < z_to, else
// InputError), of ln F_z against ln(z_p + z_origin) (z_origin >= 0 [m], see
// grain_scale_origin; 0 fits against z_p itself).
SlopeFit loglog_slope_between(std::span<const double> z_p, std::span<const double> F_z,
                              double z_from, double z_to, double z_origin = 0.0);

// Where the cube law of a cone in grains has its origin, below the tip: with mean grain
// radius r,
//
//   delta = r (1 / sin Theta - 1),   F_z ~ (z_p + delta)^3.
//
// The centres of the grains touching the cone lie on the cone dilated by r. Its conical part
// extends to a virtual apex r / sin Theta below the tip, while the dilated body itself ends in
// a cap only r below it; delta is the distance between the two, 0 for a flat punch
// (Theta = 90 deg). It is not derived, and it describes the 30 deg cone only: on the
// frictionless beds of data/reference/slope/ (0.02-0.04 m/s) the origins that make n = 3 in the
// continuum window are 0.74 +- 0.16 d at 30 deg, R = 4 d (five beds) and 0.56 +- 0.06 d at
// R = 8 d (four), against delta = 0.50 d; at 45 deg 0.69 +- 0.16 d and 0.63 +- 0.08 d against
// 0.21 d, at 15 deg 0.60 +- 0.17 d against 1.43 d. The full dilation r / sin Theta (1.93, 1.0
// and 0.71 d at 15, 30 and 45 deg) fits the 45 deg cone only. With friction the origin is
// larger and scatters more (Type C at 0.02 m/s: 2.1 d and 1.6 d). Theta in (0, pi/2], r > 0,
// else InputError.
double grain_scale_origin(double half_angle, double mean_radius);

// Where the continuum picture behind n = 3 can hold for a cone of half-angle Theta and base
// radius R in grains of mean diameter d: from the depth at which the cone's cross-section at
// the surface, of radius z_p tan Theta, spans `diameters` grains (z = k d / tan Theta), down
// to the burial of the base (z = R / tan Theta). Shallower, a handful of grains carries the
// cone and F_z follows them, not z_p^3. Even inside it a cone of R = 4 d in frictional grains
// is too small for a stable n: two beds of tests/scenario gave 3.04 and 1.10 for the 30 deg
// cone of Type C; frictionless grains scatter less (SD 0.17 over five beds). Not usable when
// R < k d.
struct ContinuumWindow {
    double z_from = 0.0, z_to = 0.0;  // [m]
    bool usable = false;
};
ContinuumWindow continuum_window(double half_angle, double radius, double mean_diameter,
                                 double diameters = 2.0);

}  // namespace conepen::models
