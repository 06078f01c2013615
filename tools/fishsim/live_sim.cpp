#include "fishsim/live_sim.h"

#include <cmath>

#include "fish/sim/metrics.h"

namespace fishsim {
namespace {
constexpr double kTrailEveryS = 0.1;
}

LiveSim::LiveSim(fish::world::World world)
    : world_(std::move(world)),
      trails_(world_.size(), kTrailEveryS, TrailCapacity(world_.size())) {}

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
  trails_.Clear();
  RecordTrails();
}

void LiveSim::RecordTrails() {
  com_scratch_.resize(static_cast<size_t>(size()));
  yaw_scratch_.resize(com_scratch_.size());
  for (int i = 0; i < size(); ++i) {
    com_scratch_[static_cast<size_t>(i)] = center_of_mass(i);
    yaw_scratch_[static_cast<size_t>(i)] = world_.fish(i).yaw();
  }
  trails_.Record(state().time, com_scratch_, yaw_scratch_);
}

std::string LiveSim::StepOnce() {
  const fish::world::WorldStepStatus st = world_.Step();
  if (!st.ok()) {
    const std::string what = st.status.Describe(world_.fish(st.fish).model());
    return world_.size() > 1 ? "fish " + std::to_string(st.fish) + ": " + what : what;
  }
  if (trails_.Due(state().time)) RecordTrails();
  return "";
}

std::string LiveSim::AdvanceTo(double t) {
  while (state().time + 0.5 * params().dt <= t) {
    std::string failure = StepOnce();
    if (!failure.empty()) return failure;
  }
  return "";
}

fish::sim::Vec3 LiveSim::center_of_mass(int i) const {
  const fish::world::Swimmer& f = world_.fish(i);
  return fish::sim::CenterOfMass(f.model(), f.state());
}

double LiveSim::speed_bl_per_s() const {
  const fish::sim::Vec3 v = fish::sim::CenterOfMassVelocity(model(), state());
  return std::hypot(v.x(), v.z()) / model().body_length;
}

}  // namespace fishsim
