// The window of frames averaged by one analysis: the frames ending at a chosen one in which the
// cone tip moves at most `travel` (about 1-2 grain diameters; the stagnant zone is intermittent).
#pragma once

#include <cstddef>
#include <span>

#include "analysis/cone_frame.hpp"
#include "io/frame.hpp"

namespace conepen::analysis {

// First index of the window that ends at `last`: the smallest k <= last with
// |tip_z[k] - tip_z[last]| <= travel [m] for all of k..last.
std::size_t window_start(std::span<const double> tip_z, std::size_t last, double travel);

// One frame standing for the window: ids, radii, positions and tip of the last frame; each
// grain's velocity is its mean over the frames that hold its id [m/s]. Throws InputError on an
// empty window.
Frame window_mean_frame(std::span<const Frame> frames);

// As window_mean_frame, but each grain's velocity is its displacement from the first frame of
// the window to the last over the time between them [m/s]: the mean velocity over the whole
// window, not over a few instants. A grain that rattles in place while the bed around it moves
// with the cone then reads as moving with the cone, which is what "moves as a rigid body with
// the intruder" means. Displacements are unwrapped across the periodic sides of `box` (the
// nearest image). Grains missing from the first frame, or a window without elapsed time, fall
// back to the mean of the instantaneous velocities.
Frame window_displacement_frame(std::span<const Frame> frames, const PeriodicBox& box);

}  // namespace conepen::analysis
