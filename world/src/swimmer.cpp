#include "fish/world/swimmer.h"

#include <cmath>
#include <numbers>

#include "fish/sim/metrics.h"
#include "fish/world/energy_budget.h"

namespace fish::world {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// Tail wiggles smaller than this (body lengths) are not beats: about a hundredth of a cruising
// beat's 0.19 body lengths peak to peak.
constexpr double kMinHysteresisBl = 0.002;

GaitSample Sample(const sim::FishModel& model, const sim::FishState& state, bool swimming,
                  double yaw, const sim::BodyFrame& frame, const Ledger& energy) {
  return {state.time,
          swimming,
          sim::TailLateralOffset(model, state, frame),
          sim::CenterOfMass(model, state),
          sim::TailTip(model, state),
          yaw,
          energy};
}

// The heading of a state, radians in (-pi, pi].
double Yaw(const sim::FishModel& model, const sim::FishState& state) {
  return sim::ComputeAttitude(sim::ComputeBodyFrame(model, state)).yaw;
}

}  // namespace

Swimmer::Swimmer(std::shared_ptr<const sim::FishModel> model,
                 const sim::ControllerParams& controller, std::vector<sim::ScheduleEntry> schedule,
                 sim::FishState initial, double dt)
    : model_(std::move(model)),
      params_(controller),
      schedule_(std::move(schedule)),
      dt_(dt),
      controller_(params_, schedule_),
      state_(std::move(initial)),
      ws_(*model_),
      before_(state_),
      energy_scratch_(*model_),
      yaw_prev_(Yaw(*model_, state_)),
      yaw_(yaw_prev_),
      yaw0_(yaw_prev_),
      last_command_(state_.activation),
      start_com_(sim::CenterOfMass(*model_, state_)),
      beats_(kMinHysteresisBl * model_->body_length),
      radius_(0.5 * model_->body_length, start_com_),
      recent_(dt, Sample(*model_, state_, false, yaw_, sim::ComputeBodyFrame(*model_, state_),
                         energy_)) {}

sim::StepStatus Swimmer::Advance(const sim::StepParams& params) {
  const sim::MuscleCommand cmd = controller_.Update(state_.time, params.dt, yaw_);
  const sim::Action action = controller_.action();
  last_action_ = action;
  last_command_ = cmd;
  // The balance controller sets the pectoral fins from the attitude at the start of the step.
  const sim::FinCommand fins =
      params.fins.enabled ? controller_.Fins(*model_, state_) : sim::FinCommand{};
  before_ = state_;
  const sim::StepStatus st = sim::Step(*model_, params, cmd, fins, state_, ws_);
  if (!st.ok()) return st;
  // Where the step's energy went (sim/include/fish/sim/energy.h), into the running budget.
  AddStepEnergy(sim::AccountStepEnergy(*model_, params, before_, state_, ws_, energy_scratch_),
                energy_);
  // Heading, unwrapped across the +-pi cut.
  const sim::BodyFrame frame = sim::ComputeBodyFrame(*model_, state_);
  const double y = sim::ComputeAttitude(frame).yaw;
  yaw_ += sim::AngleStep(yaw_prev_, y);
  yaw_prev_ = y;
  const GaitSample s = Sample(*model_, state_, action == sim::Action::kSwim, yaw_, frame, energy_);
  beats_.Observe(s);
  radius_.Observe(s.com);
  recent_.Observe(s);
  return st;
}

void Swimmer::Reset(sim::FishState initial) {
  *this = Swimmer(model_, params_, schedule_, std::move(initial), dt_);
}

FishFigures Swimmer::Figures() const {
  const double L = model_->body_length;
  FishFigures f;
  const sim::Vec3 c = sim::CenterOfMass(*model_, state_);
  f.distance_bl = std::hypot(c.x() - start_com_.x(), c.z() - start_com_.z()) / L;
  f.gait = beats_.Longest();
  const StretchFigures& g = f.gait;
  if (g.beats > 0) {
    f.mean_speed_bl_per_s = g.speed / L;
    f.tail_beat_frequency_hz = g.frequency_hz;
    f.tail_beat_amplitude_bl = g.peak_to_peak / L;
    f.tail_excursion_bl = g.excursion / L;
    f.stride_length_bl = f.mean_speed_bl_per_s / g.frequency_hz;
    if (g.speed > 0) {
      f.strouhal = g.frequency_hz * g.peak_to_peak / g.speed;
      f.strouhal_world = g.frequency_hz * g.excursion / g.speed;
    }
  }
  // The end: means over the last beat period (or second), which average out the body's sway.
  const double window = f.tail_beat_frequency_hz > 0 ? 1.0 / f.tail_beat_frequency_hz : 1.0;
  f.heading_change_deg = (recent_.MeanYaw(window) - yaw0_) * kRadToDeg;
  f.final_speed_bl_per_s = recent_.Speed(window) / L;
  const double radius = radius_.MinRadius();
  if (std::isfinite(radius)) f.min_turn_radius_bl = radius / L;
  f.energy = energy_;
  return f;
}

Swimmer::Snapshot Swimmer::Save() const {
  Snapshot s{state_, controller_.state(), yaw_prev_, yaw_, last_action_, last_command_, {}};
  s.meters = beats_.Pack();
  radius_.Pack(s.meters);
  recent_.Pack(s.meters);
  s.meters.insert(s.meters.end(), {yaw0_, start_com_.x(), start_com_.y(), start_com_.z()});
  s.meters.insert(s.meters.end(), energy_.begin(), energy_.end());
  return s;
}

namespace {

// The meters and the start of a snapshot, unpacked; ok is false when they do not fit.
struct Unpacked {
  BeatMeter beats;
  TurnRadiusMeter radius;
  RecentPath recent;
  double yaw0 = 0;
  sim::Vec3 start_com = sim::Vec3::Zero();
  Ledger energy{};
  bool ok = false;
};

Unpacked UnpackMeters(const std::vector<double>& v, BeatMeter beats, TurnRadiusMeter radius,
                      RecentPath recent) {
  Unpacked u{std::move(beats), std::move(radius), std::move(recent)};
  size_t pos = 0;
  if (!u.beats.Unpack(v, pos) || !u.radius.Unpack(v, pos) || !u.recent.Unpack(v, pos) ||
      pos + 4 + u.energy.size() != v.size())
    return u;
  u.yaw0 = v[pos];
  u.start_com = sim::Vec3(v[pos + 1], v[pos + 2], v[pos + 3]);
  for (size_t k = 0; k < u.energy.size(); ++k) u.energy[k] = v[pos + 4 + k];
  u.ok = true;
  return u;
}

}  // namespace

bool Swimmer::Fits(const Snapshot& s) const {
  return s.state.positions.rows() == model_->num_nodes() &&
         s.state.velocities.rows() == model_->num_nodes() &&
         UnpackMeters(s.meters, beats_, radius_, recent_).ok;
}

bool Swimmer::Restore(const Snapshot& s) {
  if (s.state.positions.rows() != model_->num_nodes() ||
      s.state.velocities.rows() != model_->num_nodes())
    return false;
  Unpacked u = UnpackMeters(s.meters, beats_, radius_, recent_);
  if (!u.ok) return false;
  beats_ = std::move(u.beats);
  radius_ = std::move(u.radius);
  recent_ = std::move(u.recent);
  yaw0_ = u.yaw0;
  start_com_ = u.start_com;
  energy_ = u.energy;
  state_ = s.state;
  controller_.Restore(s.controller);
  yaw_prev_ = s.yaw_prev;
  yaw_ = s.yaw;
  last_action_ = s.last_action;
  last_command_ = s.last_command;
  return true;
}

sim::FishState PlacedState(const sim::FishModel& model, const config::SwimmerDef& swimmer) {
  sim::FishState s = sim::RestState(model);
  if (swimmer.heading_deg == 0.0 && !swimmer.position) return s;
  const sim::Vec3 c = sim::CenterOfMass(model, s);
  // Yaw a about +y: forward (1, 0, 0) goes to (cos a, 0, -sin a), a turn to the left.
  const double a = swimmer.heading_deg / kRadToDeg;
  const double ca = std::cos(a), sa = std::sin(a);
  const sim::Vec3 target = swimmer.position.value_or(c);
  for (int k = 0; k < s.positions.rows(); ++k) {
    const sim::Vec3 r = s.positions.row(k).transpose() - c;
    const sim::Vec3 turned(ca * r.x() + sa * r.z(), r.y(), -sa * r.x() + ca * r.z());
    s.positions.row(k) = (target + turned).transpose();
  }
  return s;
}

}  // namespace fish::world
