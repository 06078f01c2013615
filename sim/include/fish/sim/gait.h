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

/// Smallest circumradius of horizontal (x, z) path points taken `stride` samples apart
/// (p[k], p[k + stride], p[k + 2 stride]), length units; +infinity for a straight path or too
/// few points. With stride one tail beat, the body's sway averages out.
double MinTurnRadius(const std::vector<Vec3>& path, int stride);

}  // namespace fish::sim
