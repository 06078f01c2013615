#include "fish/sim/sine_drive.h"

#include <cmath>
#include <numbers>

namespace fish::sim {

MuscleCommand SineDriveCommand(const SineDrive& drive, double t) {
  // Smoothstep envelope 3s^2 - 2s^3 over the ramp.
  double envelope = 1.0;
  if (drive.ramp_s > 0 && t < drive.ramp_s) {
    const double s = t <= 0 ? 0.0 : t / drive.ramp_s;
    envelope = s * s * (3.0 - 2.0 * s);
  }
  const double theta = 2.0 * std::numbers::pi * drive.frequency_hz * t;
  const double depths[kNumMuscleSegments] = {drive.front_depth, drive.depth, drive.depth};
  const double lags[kNumMuscleSegments] = {0.0, 0.0, drive.phase_lag_rad};
  MuscleCommand c;
  for (int k = 0; k < kNumMuscleSegments; ++k) {
    const double amp = 0.5 * envelope * depths[k];
    const double s = std::sin(theta - lags[k]);
    c.at(k, Side::kLeft) = amp * (1.0 + s);
    c.at(k, Side::kRight) = amp * (1.0 - s);
  }
  return c;
}

}  // namespace fish::sim
