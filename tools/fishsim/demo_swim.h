#pragma once
// The built-in swim: the default fish under a fixed sinusoidal drive, with its summary figures.

#include <cstdint>
#include <functional>
#include <string>

#include "fish/sim/model.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"

namespace fishsim {

/// What a built-in swim measured.
struct SwimSummary {
  bool complete = false;           ///< False when a step failed.
  std::string failure;             ///< The failed step's description, if any.
  std::int64_t steps = 0;          ///< Steps taken.
  double sim_time_s = 0;           ///< Simulated time reached, s.
  double distance_bl = 0;          ///< Horizontal displacement of the centre of mass, body lengths.
  double mean_speed_bl_per_s = 0;  ///< Horizontal COM speed over the second half, BL/s.
  double heading_change_deg = 0;   ///< Net yaw change (unwrapped), degrees; left positive.
  double tail_amplitude_bl = 0;    ///< Peak-to-peak tail-tip lateral offset, second half, BL.
  double wall_s = 0;               ///< Wall-clock time of the stepping loop, s.
  std::uint64_t state_hash = 0;    ///< StateHash of the final state.
};

/// Swims the model from rest for duration_s under the drive. progress, when set, is called with
/// the fraction done about every 1%.
SwimSummary RunDemoSwim(const fish::sim::FishModel& model, const fish::sim::StepParams& params,
                        const fish::sim::SineDrive& drive, double duration_s,
                        const std::function<void(double)>& progress = {});

}  // namespace fishsim
