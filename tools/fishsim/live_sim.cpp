#include "fishsim/live_sim.h"

#include <cmath>

#include "fish/sim/metrics.h"

namespace fishsim {
namespace {
constexpr double kTrailEveryS = 0.1;
}

LiveSim::LiveSim(const fish::config::ScenarioDef& scenario)
    : scenario_(scenario),
      model_(fish::sim::BuildModel(scenario.fish).value()),  // validated by the loader
      controller_(scenario.controller, scenario.schedule),
      state_(fish::sim::RestState(model_)),
      ws_(model_) {
  params_.dt = scenario.simulation.dt_s;
  params_.integrator = scenario.simulation.integrator;
  params_.added_mass_solver = scenario.simulation.added_mass_solver;
  params_.water = scenario.water;
  params_.fins = scenario.fins;
  Reset();
}

void LiveSim::Reset() {
  controller_ = fish::sim::MotorController(scenario_.controller, scenario_.schedule);
  state_ = fish::sim::RestState(model_);
  yaw_prev_ = fish::sim::ComputeAttitude(fish::sim::ComputeBodyFrame(model_, state_)).yaw;
  yaw_ = yaw_prev_;
  trail_.assign(1, center_of_mass());
  trail_t_.assign(1, 0.0);
  trail_yaw_.assign(1, yaw_);
  next_trail_s_ = kTrailEveryS;
}

std::string LiveSim::StepOnce() {
  const fish::sim::MuscleCommand cmd = controller_.Update(state_.time, params_.dt, yaw_);
  const fish::sim::FinCommand fins =
      params_.fins.enabled ? controller_.Fins(model_, state_) : fish::sim::FinCommand{};
  const fish::sim::StepStatus st = fish::sim::Step(model_, params_, cmd, fins, state_, ws_);
  if (!st.ok()) return st.Describe(model_);
  const double y = fish::sim::ComputeAttitude(fish::sim::ComputeBodyFrame(model_, state_)).yaw;
  yaw_ += fish::sim::AngleStep(yaw_prev_, y);
  yaw_prev_ = y;
  if (state_.time >= next_trail_s_) {
    trail_.push_back(center_of_mass());
    trail_t_.push_back(state_.time);
    trail_yaw_.push_back(yaw_);
    next_trail_s_ += kTrailEveryS;
  }
  return "";
}

std::string LiveSim::AdvanceTo(double t) {
  while (state_.time + 0.5 * params_.dt <= t) {
    std::string failure = StepOnce();
    if (!failure.empty()) return failure;
  }
  return "";
}

fish::sim::Vec3 LiveSim::center_of_mass() const { return fish::sim::CenterOfMass(model_, state_); }

double LiveSim::speed_bl_per_s() const {
  const fish::sim::Vec3 v = fish::sim::CenterOfMassVelocity(model_, state_);
  return std::hypot(v.x(), v.z()) / model_.body_length;
}

}  // namespace fishsim
