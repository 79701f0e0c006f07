// The layout of a section figure (planar_figure.hpp) around its data: the length of the scale
// bar for a cone, and the margins that keep the legend and the scale bar clear of the data.
// Shared by the run renders (render_runs.cpp) and the stored paper-scale maps
// (paper_scale_maps.cpp).
#pragma once

#include "planar_figure.hpp"

namespace conepen::render {

// A scale bar of 1, 2 or 5 x 10^k m, the one nearest half the cone radius on a log scale [m].
double scale_bar_length(double radius);

// The view widened in z by the heights of the legend of `legend_rows` rows (top left; see
// legend_rows in section_geometry.hpp) and of the scale bar (bottom left), in metres at the
// scale the figure will draw it, whichever of width and height limits it.
PlaneWindow with_key_margins(PlaneWindow v, int width, int height, int legend_rows);

}  // namespace conepen::render
