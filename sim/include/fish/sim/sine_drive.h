#pragma once
/// \file
/// A fixed sinusoidal muscle drive: the open-loop swimming pattern of docs/model.md section d (left
/// and right sides of a segment in antiphase, the back segment lagging the middle one), used by
/// the built-in swim and by the physics tests. The speed-mapped swim controller builds on it.

#include "fish/sim/muscle.h"

namespace fish::sim {

/// Parameters of the drive.
struct SineDrive {
  double frequency_hz = 0.25;                 ///< Tail-beat (drive) frequency, Hz; > 0.
  double depth = 1.0;                         ///< Peak activation in [0, 1] (1 = fully contracted).
  double phase_lag_rad = 1.5707963267948966;  ///< Lag of the back segment behind the middle, rad.
  double ramp_s = 2.0;       ///< Smooth start: the amplitude rises over this time, s; >= 0.
  double front_depth = 0.0;  ///< Peak activation of the front segment (0: unused).
};

/// The command at time t (s): for segment k with phase theta_k = 2 pi f t - lag_k (lag 0 for
/// the front and middle segments, phase_lag_rad for the back one) and envelope
/// E(t) = smoothstep(t / ramp_s), left = E d (1 + sin theta) / 2, right = E d (1 - sin theta) / 2.
/// Both sides start relaxed at t = 0 and every activation is continuous in t.
MuscleCommand SineDriveCommand(const SineDrive& drive, double t);

}  // namespace fish::sim
