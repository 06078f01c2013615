#pragma once
/// \file
/// Gait measurements on sampled signals: tail-beat frequency and amplitude, path curvature.

#include <vector>

#include "fish/sim/types.h"

namespace fish::sim {

/// Frequency and size of an oscillation.
struct Oscillation {
  double frequency_hz = 0.0;  ///< Cycles per second from upward mean crossings; 0 if < 2.
  double peak_to_peak = 0.0;  ///< Mean over whole cycles of (max - min), signal units.
  int cycles = 0;             ///< Whole cycles found.
};

/// Measures an oscillation x(t) (t strictly increasing, s). The mean is removed; upward
/// crossings of it are located by linear interpolation; the frequency is (crossings - 1) over
/// the time between the first and the last crossing, and the amplitude is the mean peak-to-peak
/// value of the whole cycles between them.
Oscillation MeasureOscillation(const std::vector<double>& t, const std::vector<double>& x);

/// Smallest turn radius of a path in the horizontal (x, z) plane, length units: the path is
/// resampled at arc-length steps of `spacing` (length units, > 0) and the radius is the
/// smallest circumradius of three consecutive samples. Chords of about half a body length
/// average out the body's sway; radii below spacing / 2 cannot be resolved. +infinity for a
/// straight path or one shorter than 2 spacings.
double MinTurnRadius(const std::vector<Vec3>& path, double spacing);

}  // namespace fish::sim
