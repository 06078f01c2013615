#include "fishsim/demo_swim.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "fish/sim/metrics.h"

namespace fishsim {

using fish::sim::Vec3;

SwimSummary RunDemoSwim(const fish::sim::FishModel& model, const fish::sim::StepParams& params,
                        const fish::sim::SineDrive& drive, double duration_s,
                        const std::function<void(double)>& progress) {
  SwimSummary out;
  fish::sim::FishState state = fish::sim::RestState(model);
  fish::sim::Workspace ws(model);
  const auto total = static_cast<std::int64_t>(std::llround(duration_s / params.dt));
  const std::int64_t half = total / 2;
  const double L = model.body_length;

  const Vec3 com0 = fish::sim::CenterOfMass(model, state);
  double yaw_prev = fish::sim::ComputeAttitude(fish::sim::ComputeBodyFrame(model, state)).yaw;
  double yaw_unwrapped = 0;
  Vec3 com_half = com0;
  double t_half = 0;
  double tail_min = 0, tail_max = 0;
  const std::int64_t progress_every = std::max<std::int64_t>(1, total / 100);

  const auto start = std::chrono::steady_clock::now();
  out.complete = true;
  for (std::int64_t k = 0; k < total; ++k) {
    // The drive where the integrator takes it (the implicit midpoint and the Rosenbrock-W
    // method: at t + dt/2).
    const double at = state.time + fish::sim::CommandSampleFraction(params.integrator) * params.dt;
    const fish::sim::StepStatus st =
        fish::sim::Step(model, params, fish::sim::SineDriveCommand(drive, at), state, ws);
    if (!st.ok()) {
      out.complete = false;
      out.failure = st.Describe(model);
      break;
    }
    // Heading, unwrapped across the +-pi cut.
    const fish::sim::BodyFrame frame = fish::sim::ComputeBodyFrame(model, state);
    const double yaw = fish::sim::ComputeAttitude(frame).yaw;
    const double d = fish::sim::AngleStep(yaw_prev, yaw);
    yaw_unwrapped += d;
    yaw_prev = yaw;
    // Second-half statistics.
    if (state.step == half) {
      com_half = fish::sim::CenterOfMass(model, state);
      t_half = state.time;
    }
    if (state.step >= half) {
      const double tail = fish::sim::TailLateralOffset(model, state, frame);
      if (state.step == half) tail_min = tail_max = tail;
      tail_min = std::min(tail_min, tail);
      tail_max = std::max(tail_max, tail);
    }
    if (progress && state.step % progress_every == 0)
      progress(static_cast<double>(state.step) / static_cast<double>(total));
  }
  out.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  out.steps = state.step;
  out.sim_time_s = state.time;
  const Vec3 com = fish::sim::CenterOfMass(model, state);
  auto horizontal = [](const Vec3& v) { return std::hypot(v.x(), v.z()); };
  out.distance_bl = horizontal(com - com0) / L;
  if (state.step > half && state.time > t_half)
    out.mean_speed_bl_per_s = horizontal(com - com_half) / (state.time - t_half) / L;
  out.heading_change_deg = yaw_unwrapped * 180.0 / std::numbers::pi;
  out.tail_amplitude_bl = (tail_max - tail_min) / L;
  out.state_hash = fish::sim::StateHash(state);
  return out;
}

}  // namespace fishsim
