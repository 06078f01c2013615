#pragma once
// The top-view plot of a run: the path of every fish's centre of mass (x to the right, the
// fish's left, -z, up, as the render's top view; fish 0 in blue on top, the others thin in a
// cycle of pale colours), a tick along fish 0's heading every simulated second, its turn starts
// (green) and ends (red), each fish's start (black), a one-body-length grid with labels, and a
// title line.

#include <string>

#include "fish/render/image.h"
#include "fishsim/live_sim.h"

namespace fishsim {

/// Plots sim's trails so far into a width x height RGB image; name heads the title.
fish::render::Image PlotTrajectory(const LiveSim& sim, int width, int height,
                                   const std::string& name);

}  // namespace fishsim
