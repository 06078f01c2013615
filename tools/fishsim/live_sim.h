#pragma once
// A scenario stepped on demand, for the display (fishsim render and view): the same controller,
// step and heading unwrapping as fishsim run, advanced to a requested time, plus the trail of
// the path swum.

#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/sim/controller.h"
#include "fish/sim/model.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"

namespace fishsim {

class LiveSim {
 public:
  /// A validated scenario, at its start.
  explicit LiveSim(const fish::config::ScenarioDef& scenario);

  /// Steps until the simulated time reaches t (s; steps of the scenario's dt, stopping at the
  /// last step that does not pass t + dt / 2). Returns "" or, when a step fails, the failure
  /// (the state stays at the last good step).
  std::string AdvanceTo(double t);
  /// One step. Returns "" or the failure.
  std::string StepOnce();
  /// Back to the start (rest pose, fresh controller, empty trail).
  void Reset();

  const fish::sim::FishModel& model() const { return model_; }      ///< The fish.
  const fish::sim::FishState& state() const { return state_; }      ///< Its state.
  fish::sim::MotorController& controller() { return controller_; }  ///< Its controller.
  /// Its controller.
  const fish::sim::MotorController& controller() const { return controller_; }
  const fish::config::ScenarioDef& scenario() const { return scenario_; }  ///< The scenario.
  fish::sim::StepParams& params() { return params_; }                      ///< Step settings.
  /// Unwrapped heading, radians, left positive.
  double yaw() const { return yaw_; }
  /// Centre of mass, length units.
  fish::sim::Vec3 center_of_mass() const;
  /// Speed of the centre of mass in the horizontal plane, body lengths / s.
  double speed_bl_per_s() const;
  /// The centre of mass every trail_every_s seconds so far, length units.
  const std::vector<fish::sim::Vec3>& trail() const { return trail_; }
  /// The time of each trail point, s.
  const std::vector<double>& trail_time() const { return trail_t_; }
  /// The unwrapped heading at each trail point, radians.
  const std::vector<double>& trail_yaw() const { return trail_yaw_; }

 private:
  fish::config::ScenarioDef scenario_;
  fish::sim::FishModel model_;
  fish::sim::StepParams params_;
  fish::sim::MotorController controller_;
  fish::sim::FishState state_;
  fish::sim::Workspace ws_;
  double yaw_ = 0, yaw_prev_ = 0;
  double next_trail_s_ = 0;
  std::vector<fish::sim::Vec3> trail_;
  std::vector<double> trail_t_, trail_yaw_;
};

}  // namespace fishsim
