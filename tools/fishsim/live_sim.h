#pragma once
// A scenario's world stepped on demand, for the display (fishsim render and view): the world
// library's step, advanced to a requested time, plus the trail of the path each fish swam.

#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/sim/controller.h"
#include "fish/sim/model.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"
#include "fish/world/world.h"

namespace fishsim {

class LiveSim {
 public:
  /// A validated scenario, at its start. Fails (the message is the world's) when its world
  /// cannot be made.
  static fish::sim::Result<LiveSim> Create(const fish::config::ScenarioDef& scenario);

  /// Steps until the simulated time reaches t (s; steps of the scenario's dt, stopping at the
  /// last step that does not pass t + dt / 2). Returns "" or, when a step fails, the failure
  /// (the world stays at the last good step).
  std::string AdvanceTo(double t);
  /// One step of every fish. Returns "" or the failure.
  std::string StepOnce();
  /// Back to the start (every fish placed again, fresh controllers, empty trails).
  void Reset();

  fish::world::World& world() { return world_; }              ///< Every fish.
  const fish::world::World& world() const { return world_; }  ///< Every fish.
  /// Fish 0 (the one the viewer steers and the camera follows).
  const fish::sim::FishModel& model() const { return world_.fish(0).model(); }
  const fish::sim::FishState& state() const { return world_.fish(0).state(); }  ///< Fish 0's.
  /// Fish 0's controller.
  fish::sim::MotorController& controller() { return world_.fish(0).controller(); }
  /// Fish 0's controller.
  const fish::sim::MotorController& controller() const { return world_.fish(0).controller(); }
  const fish::config::ScenarioDef& scenario() const { return world_.scenario(); }  ///< It.
  fish::sim::StepParams& params() { return world_.params(); }  ///< Step settings.
  /// Fish 0's unwrapped heading, radians, left positive.
  double yaw() const { return world_.fish(0).yaw(); }
  /// Fish 0's centre of mass, length units.
  fish::sim::Vec3 center_of_mass() const;
  /// Fish 0's speed of the centre of mass in the horizontal plane, body lengths / s.
  double speed_bl_per_s() const;
  /// Fish 0's centre of mass every trail_every_s seconds so far, length units.
  const std::vector<fish::sim::Vec3>& trail() const { return trail_; }
  /// The time of each trail point, s.
  const std::vector<double>& trail_time() const { return trail_t_; }
  /// Fish 0's unwrapped heading at each trail point, radians.
  const std::vector<double>& trail_yaw() const { return trail_yaw_; }

 private:
  explicit LiveSim(fish::world::World world) : world_(std::move(world)) {}

  fish::world::World world_;
  double next_trail_s_ = 0;
  std::vector<fish::sim::Vec3> trail_;
  std::vector<double> trail_t_, trail_yaw_;
};

}  // namespace fishsim
