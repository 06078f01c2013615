#include "fish/sim/controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fish::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

// Left and right activations of a segment driven at phase theta with peak depth d.
void Oscillate(MuscleCommand& c, int segment, double depth, double theta) {
  const double s = std::sin(theta);
  c.at(segment, Side::kLeft) = 0.5 * depth * (1.0 + s);
  c.at(segment, Side::kRight) = 0.5 * depth * (1.0 - s);
}

// Contracts one side of a segment by a (0..1): the body bends toward that side.
void Bend(MuscleCommand& c, int segment, double a) {
  c.at(segment, a >= 0 ? Side::kLeft : Side::kRight) = std::min(1.0, std::abs(a));
}

}  // namespace

FinCommand BalanceFins(const BalanceParams& g, double pitch, double roll, double pitch_rate,
                       double roll_rate) {
  const double max = g.max_angle_deg * kDegToRad;
  // Differential: more lift on the side that is down; common: nose back to level.
  const double differential = g.roll_gain * roll + g.roll_rate_gain_s * roll_rate;
  const double common = -(g.pitch_gain * pitch + g.pitch_rate_gain_s * pitch_rate);
  FinCommand c;
  c.left = std::clamp(common - 0.5 * differential, -max, max);
  c.right = std::clamp(common + 0.5 * differential, -max, max);
  return c;
}

FinCommand MotorController::Fins(const FishModel& model, const FishState& state) const {
  return Fins(model, state, ComputeBodyFrame(model, state));
}

FinCommand MotorController::Fins(const FishModel& model, const FishState& state,
                                 const BodyFrame& frame) const {
  const Attitude a = ComputeAttitude(frame);
  const Vec3 omega = BodyFrameAngularVelocity(model, state, frame);
  // Nose-up pitch is a rotation about +right, right-side-down roll one about +forward.
  return BalanceFins(params_.balance, a.pitch, a.roll, omega.dot(frame.right),
                     omega.dot(frame.forward));
}

const char* ActionName(Action a) {
  switch (a) {
    case Action::kSwim:
      return "swim";
    case Action::kTurn:
      return "turn";
    case Action::kGlide:
      return "glide";
    case Action::kCStart:
      return "c_start";
    case Action::kCycle:
      return "cycle";
  }
  return "?";
}

MotorController::MotorController(ControllerParams params, std::vector<ScheduleEntry> schedule)
    : params_(std::move(params)), schedule_(std::move(schedule)) {}

SwimMapPoint MotorController::SwimDrive(double speed) const {
  const auto& map = params_.swim_map;
  // A point without a lag of its own (NaN) has the shared one.
  auto own = [this](SwimMapPoint p) {
    if (std::isnan(p.phase_lag_deg)) p.phase_lag_deg = params_.phase_lag_deg;
    return p;
  };
  if (speed <= map.front().speed) return own(map.front());
  for (size_t k = 1; k < map.size(); ++k) {
    if (speed <= map[k].speed) {
      const SwimMapPoint a = own(map[k - 1]), b = own(map[k]);
      const double u = (speed - a.speed) / (b.speed - a.speed);
      auto lerp = [u](double x, double y) { return x + u * (y - x); };
      return {speed, lerp(a.frequency_hz, b.frequency_hz), lerp(a.depth, b.depth),
              lerp(a.phase_lag_deg, b.phase_lag_deg)};
    }
  }
  return own(map.back());
}

double MotorController::SpeedTargetAt(double speed) const {
  const auto& map = params_.speed_targets;
  if (map.empty()) return 0.0;
  if (speed <= map.front().speed) return map.front().bl_per_s;
  for (size_t k = 1; k < map.size(); ++k) {
    if (speed <= map[k].speed) {
      const double u = (speed - map[k - 1].speed) / (map[k].speed - map[k - 1].speed);
      return map[k - 1].bl_per_s + u * (map[k].bl_per_s - map[k - 1].bl_per_s);
    }
  }
  return map.back().bl_per_s;
}

double MotorController::DriveCommand() const {
  if (params_.speed_hold_gain <= 0 || params_.speed_targets.empty()) return s_.speed;
  // Proportional feedback on the speed error, around the command's own drive.
  const double error = SpeedTargetAt(s_.speed) - s_.filtered_speed;
  return std::clamp(s_.speed + params_.speed_hold_gain * error, 0.0, 1.0);
}

void MotorController::Begin(const ScheduleEntry& e, double t) {
  switch (e.action) {
    case Action::kSwim:
      // A new swim holds the heading it starts with; the rhythm continues from its phase.
      s_.speed = e.speed;
      s_.action = Action::kSwim;
      s_.heading_ref = s_.filtered_yaw;
      break;
    case Action::kTurn: {
      s_.turn_sign = e.direction == Side::kLeft ? 1.0 : -1.0;
      // Successive turns aim from the heading the fish was holding, so errors do not pile up.
      const double from = s_.action == Action::kSwim ? s_.heading_ref : s_.filtered_yaw;
      s_.turn_target = from + s_.turn_sign * e.angle_deg * kDegToRad;
      s_.turn_start_yaw = s_.filtered_yaw;
      s_.turn_phase = 0.0;
      if (s_.action != Action::kTurn) s_.resume = s_.action;
      s_.action = Action::kTurn;
      TurnRecord record;
      record.start_s = t;
      record.commanded_deg = s_.turn_sign * e.angle_deg;
      s_.turns.push_back(record);
      break;
    }
    case Action::kGlide:
      s_.action = Action::kGlide;
      break;
    case Action::kCStart:
      s_.turn_sign = e.direction == Side::kLeft ? 1.0 : -1.0;
      s_.cstart_start_s = t;
      if (s_.action != Action::kTurn && s_.action != Action::kCStart) s_.resume = s_.action;
      s_.action = Action::kCStart;
      break;
    case Action::kCycle:
      s_.action = Action::kCycle;
      break;
  }
}

void MotorController::RecordTurnHeading(double yaw_rad) {
  if (s_.turns.empty()) return;
  TurnRecord& r = s_.turns.back();
  // The heading now until the release; the filtered heading until the next command.
  if (!r.ended) r.achieved_deg = (yaw_rad - s_.turn_start_yaw) / kDegToRad;
  if (r.settling) r.settled_deg = (s_.filtered_yaw - s_.turn_start_yaw) / kDegToRad;
}

void MotorController::Preempt(double t) {
  if (s_.turns.empty()) return;
  TurnRecord& r = s_.turns.back();
  // A turn in progress ends when the next command arrives: cut short.
  if (s_.action == Action::kTurn && !r.ended) {
    r.end_s = t;
    r.ended = true;
    r.interrupted = true;
  }
  r.settling = false;
}

MuscleCommand MotorController::Update(double t, double dt, double yaw_rad, double speed_bl_per_s,
                                      double sample_at) {
  if (!s_.started) {
    s_.filtered_yaw = s_.prev_yaw = yaw_rad;
    s_.filtered_speed = speed_bl_per_s;
    s_.started = true;
  }
  const double yaw_rate = dt > 0 ? (yaw_rad - s_.prev_yaw) / dt : 0.0;
  s_.prev_yaw = yaw_rad;
  s_.filtered_yaw += (yaw_rad - s_.filtered_yaw) * std::min(1.0, dt / params_.heading_filter_s);
  s_.filtered_speed +=
      (speed_bl_per_s - s_.filtered_speed) * std::min(1.0, dt / params_.speed_hold_filter_s);
  RecordTurnHeading(yaw_rad);
  // Start the schedule entries that are due.
  // An entry starts at the step whose start is nearest its time.
  while (s_.next < schedule_.size() && schedule_[s_.next].at_s < t + 0.5 * dt) {
    Preempt(t);
    Begin(schedule_[s_.next++], t);
  }

  MuscleCommand target;
  const double lag = params_.phase_lag_deg * kDegToRad;

  if (s_.action == Action::kTurn) {
    // Degrees still to turn, positive toward the target; release within tolerance, when the
    // heading rate would get there within turn_lead_s, or at the timeout.
    const double remaining_deg = s_.turn_sign * (s_.turn_target - yaw_rad) / kDegToRad;
    const double rate_deg = s_.turn_sign * yaw_rate / kDegToRad;
    TurnRecord& rec = s_.turns.back();
    const bool done = remaining_deg <= params_.turn_tolerance_deg ||
                      (params_.turn_lead_s > 0 && rate_deg * params_.turn_lead_s >= remaining_deg);
    const bool timed_out = t - rec.start_s >= params_.turn_timeout_s;
    if (done || timed_out) {
      rec.end_s = t;
      rec.ended = true;
      rec.timed_out = timed_out && !done;
      s_.action = s_.resume;
      s_.heading_ref = s_.turn_target;  // hold the new heading from here on
    }
  }

  // A C-start ends after its two stages; the fish holds the heading it has then.
  if (s_.action == Action::kCStart &&
      t - s_.cstart_start_s >= params_.cstart_stage1_s + params_.cstart_stage2_s - 0.5 * dt) {
    s_.action = s_.resume;
    s_.heading_ref = s_.filtered_yaw = yaw_rad;
    s_.current = MuscleCommand{};  // the fast fibres switch off; the slow ones start relaxed
  }

  switch (s_.action) {
    case Action::kSwim: {
      const SwimMapPoint drive = SwimDrive(DriveCommand());
      const double advance = 2.0 * std::numbers::pi * drive.frequency_hz * dt;
      const double phase = s_.phase + sample_at * advance;  // the wave where it is sampled
      Oscillate(target, 1, drive.depth, phase);
      Oscillate(target, 2, drive.depth, phase - drive.phase_lag_deg * kDegToRad);
      // Heading hold: bend the front segment toward the heading it should have.
      const double error_deg = (s_.heading_ref - s_.filtered_yaw) / kDegToRad;
      Bend(target, 0,
           std::clamp(params_.heading_gain_per_deg * error_deg, -params_.heading_max,
                      params_.heading_max));
      s_.phase += advance;
      break;
    }
    case Action::kTurn: {
      // A one-sided swimming wave toward the turn, as deep as the angle still to turn asks.
      const double remaining_deg = s_.turn_sign * (s_.turn_target - yaw_rad) / kDegToRad;
      const double since_s = t + sample_at * dt - s_.turns.back().start_s;
      const double onset =
          params_.turn_ramp_s > 0 ? std::min(1.0, since_s / params_.turn_ramp_s) : 1.0;
      const double depth =
          onset * std::clamp(params_.turn_gain_per_deg * remaining_deg, 0.0, params_.turn_depth);
      const Side near = s_.turn_sign > 0 ? Side::kLeft : Side::kRight;
      // The speed hold speeds the turn's rhythm as it speeds the swim's: by the ratio of the
      // swim map's frequencies at the held and the plain command.
      const double plain = SwimDrive(s_.speed).frequency_hz;
      const double hold = plain > 0 ? SwimDrive(DriveCommand()).frequency_hz / plain : 1.0;
      const double advance = 2.0 * std::numbers::pi * params_.turn_frequency_hz * hold * dt;
      const double wave = s_.turn_phase + sample_at * advance;
      const double theta[kNumMuscleSegments] = {wave, wave, wave - lag};
      for (int seg = 0; seg < kNumMuscleSegments; ++seg)
        target.at(seg, near) = 0.5 * depth * (1.0 + std::sin(theta[seg]));
      // The held bend: front and middle hold, the tail beats around a bias toward the turn.
      if (params_.turn_bend > 0) {
        target.at(0, near) = target.at(1, near) = params_.turn_bend * depth;
      }
      if (params_.turn_tail_swing > 0) {
        // The tail beats on both sides around the bias: the positive part of the signed
        // activation contracts the turn side, the negative part the other side.
        const Side far = near == Side::kLeft ? Side::kRight : Side::kLeft;
        const double a =
            depth * (params_.turn_tail_bias + params_.turn_tail_swing * std::sin(theta[2]));
        target.at(2, near) = std::clamp(a, 0.0, 1.0);
        target.at(2, far) = std::clamp(-a, 0.0, 1.0);
      } else if (params_.turn_tail_bias > 0) {
        target.at(2, near) = std::min(1.0, depth * params_.turn_tail_bias + target.at(2, near));
      }
      s_.turn_phase += advance;
      break;
    }
    case Action::kGlide:
      break;  // everything relaxes
    case Action::kCycle: {
      // The learned cycle at its phase now, open loop; the phase runs on modulo one cycle.
      const double advance = params_.cycle.frequency_hz * dt;
      const double at = s_.cycle_phase + sample_at * advance;
      target = CycleCommand(params_.cycle, at - std::floor(at));
      s_.cycle_phase += advance;
      s_.cycle_phase -= std::floor(s_.cycle_phase);
      break;
    }
    case Action::kCStart: {
      // Stage 1 contracts the turn side (left for +1), stage 2 the other; no slew limit, so
      // each stage starts at once (the muscles of a fast-start fire together).
      const bool stage1 = t - s_.cstart_start_s < params_.cstart_stage1_s - 0.5 * dt;
      const Side near = s_.turn_sign > 0 ? Side::kLeft : Side::kRight;
      const Side side = stage1 ? near : (near == Side::kLeft ? Side::kRight : Side::kLeft);
      const double depth = params_.cstart_depth * (stage1 ? 1.0 : params_.cstart_return_fraction);
      for (int seg = 0; seg < kNumMuscleSegments; ++seg) target.at(seg, side) = depth;
      target.fast_fibres = true;  // the white fibres of the whole myotome fire
      s_.current = target;
      return s_.current;
    }
  }

  // Slew-limit every activation toward its target: rest lengths stay continuous.
  const double max_step = params_.slew_per_s * dt;
  for (size_t g = 0; g < target.values.size(); ++g) {
    const double d = std::clamp(target.values[g] - s_.current.values[g], -max_step, max_step);
    s_.current.values[g] = std::clamp(s_.current.values[g] + d, 0.0, 1.0);
  }
  return s_.current;
}

}  // namespace fish::sim
