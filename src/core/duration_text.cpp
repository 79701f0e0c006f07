#include "core/duration_text.hpp"

#include <fmt/format.h>

#include <cmath>

namespace conepen {

std::string format_duration(double s) {
    if (!std::isfinite(s) || s < 0) return "--";
    if (s >= 3.6e15) return fmt::format("{:.3g} h", s / 3600);  // beyond whole-second integers
    const long long whole = std::llround(s);
    if (whole < 60) return fmt::format("{} s", whole);
    if (whole < 3600) return fmt::format("{} min {:02} s", whole / 60, whole % 60);
    const long long minutes = std::llround(s / 60);
    return fmt::format("{} h {:02} min", minutes / 60, minutes % 60);
}

double remaining_seconds(double from, double now, double seconds) {
    if (now >= 1.0) return 0.0;  // finished, whatever the rate
    const double done = now - from;
    if (!(done > 1e-9) || !std::isfinite(seconds)) return std::nan("");
    return seconds * (1.0 - now) / done;
}

}  // namespace conepen
