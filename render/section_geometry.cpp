#include "section_geometry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "core/units.hpp"

namespace conepen::render {

std::array<PlanePoint, 3> cone_triangle(const PlacedCone& cone) {
    const double R = cone.shape.radius, base_z = cone.tip_z + cone.shape.height();
    return {PlanePoint{0.0, cone.tip_z}, PlanePoint{R, base_z}, PlanePoint{-R, base_z}};
}

int legend_rows(const SectionOverlays& o) {
    int rows = 1;  // the cone
    rows += std::isfinite(o.surface_z);
    rows += o.measured_sz.size() >= 2;
    for (std::size_t k = 0; k < o.field_zones.size() && k < 2; ++k)
        rows += o.field_zones[k].line.size() >= 2;
    rows += std::isfinite(o.beta);  // the predicted SZ, or the note that none is predicted
    return rows;
}

std::vector<PlanePoint> predicted_sz_outline(bool expected, double base_radius, double base_z,
                                             double apex_z, double tip_z) {
    if (!expected) return {};
    return {{base_radius, tip_z + base_z}, {0.0, tip_z + apex_z}, {-base_radius, tip_z + base_z}};
}

std::vector<std::array<PlanePoint, 2>> dashes(const std::vector<PlanePoint>& line, double dash,
                                              double gap) {
    std::vector<std::array<PlanePoint, 2>> out;
    if (line.size() < 2 || dash <= 0.0 || gap < 0.0) return out;
    double phase = 0.0;  // position within the current dash+gap period
    const double period = dash + gap;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const PlanePoint a = line[i], b = line[i + 1];
        const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
        double s = 0.0;
        while (s < length) {
            const double step = std::min(length - s, phase < dash ? dash - phase : period - phase);
            if (phase < dash && step > 0.0) {
                const double t0 = s / length, t1 = (s + step) / length;
                out.push_back({PlanePoint{a[0] + t0 * (b[0] - a[0]), a[1] + t0 * (b[1] - a[1])},
                               PlanePoint{a[0] + t1 * (b[0] - a[0]), a[1] + t1 * (b[1] - a[1])}});
            }
            s += step;
            phase = std::fmod(phase + step, period);
            if (step <= 0.0) break;
        }
    }
    return out;
}

void validate(const PlacedCone& cone, const std::string& key) {
    validate(cone.shape, key + ".");
    if (!std::isfinite(cone.tip_z) || !std::isfinite(cone.axis_x) || !std::isfinite(cone.axis_y)) {
        throw InputError({"", 0, key + ".tip_z"}, fmt::format("{} m", cone.tip_z),
                         "cone position must be finite");
    }
}

}  // namespace conepen::render
