// The sandpiles of Fig. 2: surface height h against the horizontal coordinate x of each
// profile, with the straight lines fitted to the flanks (slope tan φ, the angle of repose φ).
// Drawn in mm at 1:1 aspect, so that the angles on the page are the angles of the piles.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "chart_canvas.hpp"

namespace conepen::render {

struct SandpileProfile {
    std::string label;      // e.g. "Type B"
    std::vector<double> x;  // [m]
    std::vector<double> h;  // surface height [m]
};

// h = slope x + intercept over [x_from, x_to]
struct FittedLine {
    std::string label;                // e.g. "fit, phi = 25.0 deg"
    double x_from = 0.0, x_to = 0.0;  // [m]
    double slope = 0.0;               // [-]
    double intercept = 0.0;           // [m]
};

struct SandpilePlot {
    std::string title;
    std::string x_title = "x (mm)";  // the profile's horizontal coordinate, with its unit
    std::vector<SandpileProfile> profiles;
    std::vector<FittedLine> fits;
    int width = 1800, height = 1200;  // [px]
};

ChartImage render_sandpile_chart(const SandpilePlot& plot, const std::filesystem::path& png);

}  // namespace conepen::render
