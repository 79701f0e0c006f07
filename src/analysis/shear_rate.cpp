#include "analysis/shear_rate.hpp"

#include <cmath>
#include <limits>
#include <optional>

#include "core/error.hpp"

namespace conepen::analysis {

namespace {

// d f / d s at cell c from its neighbours at c - stride and c + stride (index lo_ok / hi_ok
// says whether each exists in the grid); nullopt when neither is filled.
std::optional<double> derivative(const std::vector<double>& f, std::size_t c, std::size_t stride,
                                 bool lo_ok, bool hi_ok, double h) {
    const bool lo = lo_ok && std::isfinite(f[c - stride]);
    const bool hi = hi_ok && std::isfinite(f[c + stride]);
    if (lo && hi) return (f[c + stride] - f[c - stride]) / (2.0 * h);
    if (hi) return (f[c + stride] - f[c]) / h;
    if (lo) return (f[c] - f[c - stride]) / h;
    return std::nullopt;
}

}  // namespace

std::vector<double> shear_strain_rate(const std::vector<double>& v_r,
                                      const std::vector<double>& v_z, const GridSpec& g) {
    CONEPEN_CHECK(v_r.size() == g.cells() && v_z.size() == g.cells(),
                  "velocity channels do not match the grid");
    CONEPEN_CHECK(g.spacing > 0.0 && g.origin_u > 0.0, "an axisymmetric grid has r > 0");
    const double h = g.spacing;
    const std::size_t nu = static_cast<std::size_t>(g.nu);
    std::vector<double> out(g.cells(), std::numeric_limits<double>::quiet_NaN());
    for (int j = 0; j < g.nz; ++j)
        for (int i = 0; i < g.nu; ++i) {
            const std::size_t c = g.index(i, j);
            if (!std::isfinite(v_r[c]) || !std::isfinite(v_z[c])) continue;
            const bool r_lo = i > 0, r_hi = i + 1 < g.nu, z_lo = j > 0, z_hi = j + 1 < g.nz;
            const auto drr = derivative(v_r, c, 1, r_lo, r_hi, h);
            const auto dzr = derivative(v_z, c, 1, r_lo, r_hi, h);
            const auto drz = derivative(v_r, c, nu, z_lo, z_hi, h);
            const auto dzz = derivative(v_z, c, nu, z_lo, z_hi, h);
            if (!drr || !dzr || !drz || !dzz) continue;
            const double d_rr = *drr, d_zz = *dzz, d_tt = v_r[c] / g.u_at(i);
            const double d_rz = 0.5 * (*drz + *dzr);
            const double m = (d_rr + d_zz + d_tt) / 3.0;
            const double a = d_rr - m, b = d_zz - m, t = d_tt - m;
            out[c] = std::sqrt(2.0 * (a * a + b * b + t * t + 2.0 * d_rz * d_rz));
        }
    return out;
}

}  // namespace conepen::analysis
