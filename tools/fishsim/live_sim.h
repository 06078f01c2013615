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
#include "fishsim/trails.h"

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
  fish::sim::Vec3 center_of_mass() const { return center_of_mass(0); }
  /// Fish i's centre of mass, length units (0 <= i < size()).
  fish::sim::Vec3 center_of_mass(int i) const;
  /// Fish 0's speed of the centre of mass in the horizontal plane, body lengths / s.
  double speed_bl_per_s() const;
  int size() const { return world_.size(); }  ///< Number of fish.
  /// Every fish's path so far: its centre of mass and heading every 0.1 s at first, at most
  /// TrailCapacity(size()) samples per fish (thinned by halves when full; see trails.h).
  const Trails& trails() const { return trails_; }
  /// Fish 0's trail, length units.
  const std::vector<fish::sim::Vec3>& trail() const { return trails_.points(0); }

 private:
  explicit LiveSim(fish::world::World world);
  void RecordTrails();

  fish::world::World world_;
  Trails trails_;
  std::vector<fish::sim::Vec3> com_scratch_;  // one sample of every fish
  std::vector<double> yaw_scratch_;
};

}  // namespace fishsim
