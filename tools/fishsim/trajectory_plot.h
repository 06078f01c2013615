#pragma once
// The top-view plot of a run: the path of the centre of mass (x to the right, the fish's left,
// -z, up, as the render's top view), a tick along the heading every simulated second, turn
// starts (green) and ends (red), a one-body-length grid with labels, and a title line.

#include <string>

#include "fish/render/image.h"
#include "fishsim/live_sim.h"

namespace fishsim {

/// Plots sim's trail so far into a width x height RGB image; name heads the title.
fish::render::Image PlotTrajectory(const LiveSim& sim, int width, int height,
                                   const std::string& name);

}  // namespace fishsim
