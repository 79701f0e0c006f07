#include "section_layout.hpp"

#include <algorithm>
#include <cmath>

namespace conepen::render {

double scale_bar_length(double radius) {
    const double target = 0.5 * radius;  // [m]
    const double decade = std::pow(10.0, std::floor(std::log10(target)));
    double best = decade;
    for (double m : {1.0, 2.0, 5.0, 10.0})
        if (std::abs(std::log(m * decade / target)) < std::abs(std::log(best / target)))
            best = m * decade;
    return best;
}

// The section figures (render/planar_figure.cpp) fill a data area of 82 % x 88 % of the image
// with the view at 1:1 aspect; its top-left corner holds the legend, 1 % of the height below
// the data area's top: rows of 1.6 fonts of 3 % of the height, with 0.6 fonts of padding above
// and below (four rows: 24 % of the image height); its bottom-left corner the scale bar and its
// label (about 11 %).
PlaneWindow with_key_margins(PlaneWindow v, int width, int height, int legend_rows) {
    constexpr double kFont = 0.03, kScaleBar = 0.11;                        // [image height]
    constexpr double kAreaWidth = 0.82, kAreaHeight = 0.88;                 // [image size]
    const double legend = 0.01 + kFont * (1.2 + 1.6 * legend_rows);         // [image height]
    const double top_px = legend * height, bottom_px = kScaleBar * height;  // [px]
    const double span_x = v.x_max - v.x_min, span_z = v.z_max - v.z_min;    // [m]
    const double px_per_m =
        std::min(kAreaWidth * width / span_x, (kAreaHeight * height - top_px - bottom_px) / span_z);
    v.z_max += top_px / px_per_m;
    v.z_min -= bottom_px / px_per_m;
    return v;
}

}  // namespace conepen::render
