// Speed against error: one point per method or resolution, wall time (log axis) against the
// error of its result, each point labelled with its name; optionally the means of settings
// that ran on several beds, with their standard errors as bars.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "chart_canvas.hpp"

namespace conepen::render {

struct SpeedErrorPoint {
    std::string label;       // e.g. "d = 2 mm, dt = 4 us"; empty: the marker alone
    double wall_time = 0.0;  // [s], > 0
    double error = 0.0;      // in the units of SpeedErrorPlot::error_title
};

// A setting's error averaged over the beds it ran on, against the reference's own average:
// a square in a second colour, labelled, with a vertical bar of +- one standard error.
struct SpeedErrorMean {
    std::string label;
    double wall_time = 0.0;       // [s], mean over the beds, > 0
    double error = 0.0;           // in the units of SpeedErrorPlot::error_title
    double standard_error = 0.0;  // half-length of the bar, >= 0 (0: no bar)
};

struct SpeedErrorPlot {
    std::string title;
    std::string error_title = "relative error of D_TS (%)";  // y-axis title, with its unit
    std::vector<SpeedErrorPoint> points;
    // With means, the chart gets a legend naming the two kinds of marker.
    std::vector<SpeedErrorMean> means;
    std::string points_legend = "one run", means_legend = "mean over repeats (bar: 1 SE)";
    // Error on a log axis (for errors spanning decades); points with error <= 0, such as the
    // reference itself, are then left out.
    bool log_error = false;
    int width = 1800, height = 1200;  // [px]
};

// Throws InputError when no point has a positive finite wall time.
ChartImage render_speed_error_chart(const SpeedErrorPlot& plot, const std::filesystem::path& png);

}  // namespace conepen::render
