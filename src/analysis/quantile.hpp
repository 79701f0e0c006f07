// The q-quantile of sorted values by linear interpolation between order statistics
// (Hyndman & Fan 1996, definition 7: position q (n - 1), the default of R and NumPy).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace conepen::analysis {

// sorted: ascending, not empty; q in [0, 1].
inline double quantile_of_sorted(const std::vector<double>& sorted, double q) {
    const double pos = q * static_cast<double>(sorted.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (pos - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace conepen::analysis
