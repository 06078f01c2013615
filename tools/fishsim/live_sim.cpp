#include "fishsim/live_sim.h"

#include <cmath>

#include "fish/sim/metrics.h"

namespace fishsim {
namespace {
constexpr double kTrailEveryS = 0.1;
}

fish::sim::Result<LiveSim> LiveSim::Create(const fish::config::ScenarioDef& scenario) {
  auto world = fish::world::World::Create(scenario);
  if (!world.ok()) return world.error();
  LiveSim sim(std::move(world).value());
  sim.world_.SetThreads(0);
  sim.Reset();
  return sim;
}

void LiveSim::Reset() {
  const int threads = world_.threads();
  const fish::sim::StepParams params = world_.params();
  world_ = fish::world::World::Create(world_.scenario()).value();  // made once already
  world_.params() = params;
  world_.SetThreads(threads);
  trail_.assign(1, center_of_mass());
  trail_t_.assign(1, 0.0);
  trail_yaw_.assign(1, yaw());
  next_trail_s_ = kTrailEveryS;
}

std::string LiveSim::StepOnce() {
  const fish::world::WorldStepStatus st = world_.Step();
  if (!st.ok()) {
    const std::string what = st.status.Describe(world_.fish(st.fish).model());
    return world_.size() > 1 ? "fish " + std::to_string(st.fish) + ": " + what : what;
  }
  if (state().time >= next_trail_s_) {
    trail_.push_back(center_of_mass());
    trail_t_.push_back(state().time);
    trail_yaw_.push_back(yaw());
    next_trail_s_ += kTrailEveryS;
  }
  return "";
}

std::string LiveSim::AdvanceTo(double t) {
  while (state().time + 0.5 * params().dt <= t) {
    std::string failure = StepOnce();
    if (!failure.empty()) return failure;
  }
  return "";
}

fish::sim::Vec3 LiveSim::center_of_mass() const {
  return fish::sim::CenterOfMass(model(), state());
}

double LiveSim::speed_bl_per_s() const {
  const fish::sim::Vec3 v = fish::sim::CenterOfMassVelocity(model(), state());
  return std::hypot(v.x(), v.z()) / model().body_length;
}

}  // namespace fishsim
