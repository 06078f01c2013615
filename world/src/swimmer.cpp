#include "fish/world/swimmer.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "fish/sim/metrics.h"
#include "fish/world/energy_budget.h"

namespace fish::world {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
// Tail wiggles smaller than this (body lengths) are not beats: about a hundredth of a cruising
// beat's 0.19 body lengths peak to peak.
constexpr double kMinHysteresisBl = 0.002;
// Numbers a turn takes in a snapshot's meters: its beat phases (start, end, ended) and its
// TurnSpeedMeter's packed state.
constexpr double kTurnFields = 3 + 5;

// The body wave's stations, head to tail: the rings from the second to the last, then the tail
// edge (the stations the slip is measured from: docs/water.md, Targets); at most
// kMaxWaveStations of them, spread evenly with both ends kept. ids: their indices in
// model.stations (the tail edge first, the rings from the last to the first, the nose).
WaveStations FindWaveStations(const sim::FishModel& model, std::array<int, kMaxWaveStations>& ids) {
  std::vector<int> all;
  for (int k = static_cast<int>(model.stations.size()) - 1; k >= 0; --k)
    if (model.stations[static_cast<size_t>(k)].ring >= 1) all.push_back(k);
  if (!model.stations.empty() && model.stations[0].ring == -1) all.push_back(0);
  WaveStations w;
  const int n = static_cast<int>(all.size());
  if (n < 2) return w;
  w.count = std::min(n, kMaxWaveStations);
  const double nose_x = model.rest_positions[static_cast<size_t>(model.nose)].x();
  for (int k = 0; k < w.count; ++k) {
    const int pick =
        w.count == n ? k : static_cast<int>(std::lround(k * (n - 1.0) / (w.count - 1)));
    const auto i = static_cast<size_t>(k);
    ids[i] = all[static_cast<size_t>(pick)];
    double x = 0;
    const sim::BackboneStation& st = model.stations[static_cast<size_t>(ids[i])];
    for (int node : st.nodes) x += model.rest_positions[static_cast<size_t>(node)].x();
    w.distance[i] = nose_x - x / static_cast<double>(st.nodes.size());
  }
  return w;
}

GaitSample Sample(const sim::FishModel& model, const sim::FishState& state, bool swimming,
                  double yaw, const sim::BodyFrame& frame, const Ledger& energy) {
  return {state.time,
          swimming,
          sim::TailLateralOffset(model, state, frame),
          sim::CenterOfMass(model, state),
          sim::TailTip(model, state),
          yaw,
          energy,
          {}};
}

// The body wave's stations relative to the centre of mass.
WaveSample Wave(const sim::FishModel& model, const sim::FishState& state, const sim::Vec3& com,
                const WaveStations& stations, const std::array<int, kMaxWaveStations>& ids) {
  WaveSample w;
  w.count = stations.count;
  for (size_t k = 0; k < static_cast<size_t>(w.count); ++k)
    w.offset[k] =
        sim::StationCentroid(state.positions, model.stations[static_cast<size_t>(ids[k])]) - com;
  return w;
}

// The heading of a state, radians in (-pi, pi].
double Yaw(const sim::FishModel& model, const sim::FishState& state) {
  return sim::ComputeAttitude(sim::ComputeBodyFrame(model, state)).yaw;
}

// The forward speed of a state through the water, body lengths / s: the centre of mass's
// velocity relative to the current, along the body frame's forward axis.
double ForwardSpeed(const sim::FishModel& model, const sim::FishState& state,
                    const sim::BodyFrame& frame, const sim::Vec3& current) {
  return (sim::CenterOfMassVelocity(model, state) - current).dot(frame.forward) / model.body_length;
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
      frame_(sim::ComputeBodyFrame(*model_, state_)),
      ws_(*model_),
      before_(state_),
      energy_scratch_(*model_),
      yaw_prev_(Yaw(*model_, state_)),
      yaw_(yaw_prev_),
      yaw0_(yaw_prev_),
      last_command_(state_.activation),
      start_com_(sim::CenterOfMass(*model_, state_)),
      wave_stations_(FindWaveStations(*model_, wave_ids_)),
      beats_(kMinHysteresisBl * model_->body_length, wave_stations_),
      radius_(0.5 * model_->body_length, start_com_),
      recent_(dt, Sample(*model_, state_, false, yaw_, frame_, energy_)),
      tail_beats_(kMinHysteresisBl * model_->body_length),
      heading_lo_(yaw0_),
      heading_hi_(yaw0_) {
  tail_beats_.Observe(state_.time, sim::TailLateralOffset(*model_, state_, frame_));
}

sim::StepStatus Swimmer::Advance(const sim::StepParams& params) {
  // Only the speed hold reads the speed (on the frame kept with the state).
  const double speed = controller_.params().speed_hold_gain > 0
                           ? ForwardSpeed(*model_, state_, frame_, params.water.current)
                           : 0.0;
  const sim::MuscleCommand planned = controller_.Update(
      state_.time, params.dt, yaw_, speed, sim::CommandSampleFraction(params.integrator));
  const sim::MuscleCommand cmd = activations_ ? *activations_ : planned;
  TallyTurnBeats();
  const sim::Action action = controller_.action();
  last_action_ = action;
  last_command_ = cmd;
  // The balance controller sets the pectoral fins from the attitude at the start of the step.
  const sim::FinCommand fins =
      params.fins.enabled ? controller_.Fins(*model_, state_, frame_) : sim::FinCommand{};
  if (energy_audit_) before_ = state_;
  const sim::StepStatus st = sim::Step(*model_, params, cmd, fins, state_, ws_);
  if (!st.ok()) return st;
  // Where the step's energy went (sim/include/fish/sim/energy.h), into the running budget.
  if (energy_audit_)
    AddStepEnergy(sim::AccountStepEnergy(*model_, params, before_, state_, ws_, energy_scratch_),
                  energy_);
  // Heading, unwrapped across the +-pi cut.
  frame_ = sim::ComputeBodyFrame(*model_, state_);
  const sim::BodyFrame& frame = frame_;
  const double y = sim::ComputeAttitude(frame).yaw;
  yaw_ += sim::AngleStep(yaw_prev_, y);
  yaw_prev_ = y;
  // The learned cycle swims too: its beats count toward the gait figures.
  const bool swimming = action == sim::Action::kSwim || action == sim::Action::kCycle;
  GaitSample s = Sample(*model_, state_, swimming, yaw_, frame, energy_);
  if (swimming) s.wave = Wave(*model_, state_, s.com, wave_stations_, wave_ids_);
  beats_.Observe(s);
  radius_.Observe(s.com);
  tail_beats_.Observe(s.t, s.tail_offset);
  if (recent_.Observe(s)) {
    // The range of the beat-filtered heading, each time a 10 ms bin closes.
    const double h = beat_heading();
    heading_lo_ = std::min(heading_lo_, h);
    heading_hi_ = std::max(heading_hi_, h);
    // The speed of each turn in progress over the half second ending now.
    for (size_t k = first_open_turn_; k < turn_beats_.size(); ++k)
      if (!turn_beats_[k].ended) turn_beats_[k].speed.Observe(recent_);
  }
  return st;
}

void Swimmer::TallyTurnBeats() {
  const std::vector<sim::TurnRecord>& turns = controller_.turns();
  // A new turn starts at the beats counted when it began; an ended one stops at its end.
  for (size_t k = turn_beats_.size(); k < turns.size(); ++k)
    turn_beats_.push_back({tail_beats_.Phase(turns[k].start_s), 0.0, false,
                           TurnSpeedMeter(recent_, turns[k].start_s)});
  for (; first_open_turn_ < turns.size() && turns[first_open_turn_].ended; ++first_open_turn_) {
    TurnBeats& b = turn_beats_[first_open_turn_];
    b.end = tail_beats_.Phase(turns[first_open_turn_].end_s);
    b.ended = true;
  }
}

double Swimmer::beat_heading() const {
  const double period = tail_beats_.last_period_s();
  return recent_.MeanYaw(period > 0 ? period : 1.0);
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
    if (g.steady && g.wave_speed > 0) f.slip = g.speed / g.wave_speed;
  }
  // The end: means over the last beat period (or second), which average out the body's sway.
  const double window = f.tail_beat_frequency_hz > 0 ? 1.0 / f.tail_beat_frequency_hz : 1.0;
  f.heading_change_deg = (recent_.MeanYaw(window) - yaw0_) * kRadToDeg;
  f.final_speed_bl_per_s = recent_.Speed(window) / L;
  f.heading_range_deg = (heading_hi_ - heading_lo_) * kRadToDeg;
  const double radius = radius_.MinRadius();
  if (std::isfinite(radius) && f.heading_range_deg >= kStraightRangeDeg)
    f.min_turn_radius_bl = radius / L;
  // Each turn's beats: to its end, or to now while it runs.
  f.turn_tail_beats.reserve(turn_beats_.size());
  f.turn_speeds.reserve(turn_beats_.size());
  for (const TurnBeats& b : turn_beats_) {
    f.turn_tail_beats.push_back((b.ended ? b.end : tail_beats_.Phase(state_.time)) - b.start);
    f.turn_speeds.push_back(b.speed);
  }
  f.energy = energy_;
  f.energy_audited = energy_audit_;
  return f;
}

Swimmer::Snapshot Swimmer::Save() const {
  Snapshot s{state_, controller_.state(), yaw_prev_, yaw_, last_action_, last_command_, {}};
  s.meters = beats_.Pack();
  radius_.Pack(s.meters);
  recent_.Pack(s.meters);
  tail_beats_.Pack(s.meters);
  s.meters.insert(s.meters.end(),
                  {heading_lo_, heading_hi_, static_cast<double>(turn_beats_.size())});
  for (const TurnBeats& b : turn_beats_) {
    s.meters.insert(s.meters.end(), {b.start, b.end, b.ended ? 1.0 : 0.0});
    b.speed.Pack(s.meters);
  }
  s.meters.insert(s.meters.end(), {yaw0_, start_com_.x(), start_com_.y(), start_com_.z()});
  s.meters.insert(s.meters.end(), energy_.begin(), energy_.end());
  return s;
}

// The meters and the start of a snapshot, unpacked; ok is false when they do not fit.
struct Swimmer::Meters {
  BeatMeter beats;
  TurnRadiusMeter radius;
  RecentPath recent;
  BeatCounter tail_beats;
  double heading_lo = 0, heading_hi = 0;
  std::vector<TurnBeats> turn_beats{};
  double yaw0 = 0;
  sim::Vec3 start_com = sim::Vec3::Zero();
  Ledger energy{};
  bool ok = false;
};

Swimmer::Meters Swimmer::UnpackMeters(const std::vector<double>& v) const {
  Meters m{beats_, radius_, recent_, tail_beats_};
  size_t pos = 0;
  if (!m.beats.Unpack(v, pos) || !m.radius.Unpack(v, pos) || !m.recent.Unpack(v, pos) ||
      !m.tail_beats.Unpack(v, pos) || pos + 3 > v.size())
    return m;
  m.heading_lo = v[pos];
  m.heading_hi = v[pos + 1];
  // The turns' beat phases (start, end, ended) and speed meters, then the start and the energy
  // budget.
  const double turns = v[pos + 2];
  pos += 3;
  if (!(turns >= 0) || turns * kTurnFields + 4 + static_cast<double>(m.energy.size()) !=
                           static_cast<double>(v.size() - pos))
    return m;
  m.turn_beats.resize(static_cast<size_t>(turns));
  for (TurnBeats& b : m.turn_beats) {
    b.start = v[pos];
    b.end = v[pos + 1];
    b.ended = v[pos + 2] != 0;
    pos += 3;
    if (!b.speed.Unpack(v, pos)) return m;
  }
  m.yaw0 = v[pos];
  m.start_com = sim::Vec3(v[pos + 1], v[pos + 2], v[pos + 3]);
  for (size_t k = 0; k < m.energy.size(); ++k) m.energy[k] = v[pos + 4 + k];
  m.ok = true;
  return m;
}

bool Swimmer::Fits(const Snapshot& s) const {
  if (s.state.positions.rows() != model_->num_nodes() ||
      s.state.velocities.rows() != model_->num_nodes())
    return false;
  // Every tallied turn is one of the controller's (a turn commanded since the last step is
  // tallied at the next).
  const Meters m = UnpackMeters(s.meters);
  return m.ok && m.turn_beats.size() <= s.controller.turns.size();
}

bool Swimmer::Restore(const Snapshot& s) {
  if (!Fits(s)) return false;
  Meters m = UnpackMeters(s.meters);
  beats_ = std::move(m.beats);
  radius_ = std::move(m.radius);
  recent_ = std::move(m.recent);
  tail_beats_ = std::move(m.tail_beats);
  heading_lo_ = m.heading_lo;
  heading_hi_ = m.heading_hi;
  turn_beats_ = std::move(m.turn_beats);
  first_open_turn_ = 0;
  while (first_open_turn_ < turn_beats_.size() && turn_beats_[first_open_turn_].ended)
    ++first_open_turn_;
  yaw0_ = m.yaw0;
  start_com_ = m.start_com;
  energy_ = m.energy;
  state_ = s.state;
  frame_ = sim::ComputeBodyFrame(*model_, state_);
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
