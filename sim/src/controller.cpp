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

const char* ActionName(Action a) {
  switch (a) {
    case Action::kSwim:
      return "swim";
    case Action::kTurn:
      return "turn";
    case Action::kGlide:
      return "glide";
  }
  return "?";
}

MotorController::MotorController(ControllerParams params, std::vector<ScheduleEntry> schedule)
    : params_(std::move(params)), schedule_(std::move(schedule)) {}

SwimMapPoint MotorController::SwimDrive(double speed) const {
  const auto& map = params_.swim_map;
  if (speed <= map.front().speed) return map.front();
  for (size_t k = 1; k < map.size(); ++k) {
    if (speed <= map[k].speed) {
      const double u = (speed - map[k - 1].speed) / (map[k].speed - map[k - 1].speed);
      return {speed, map[k - 1].frequency_hz + u * (map[k].frequency_hz - map[k - 1].frequency_hz),
              map[k - 1].depth + u * (map[k].depth - map[k - 1].depth)};
    }
  }
  return map.back();
}

void MotorController::Begin(const ScheduleEntry& e, double t) {
  switch (e.action) {
    case Action::kSwim:
      // A new swim holds the heading it starts with; the rhythm continues from its phase.
      speed_ = e.speed;
      action_ = Action::kSwim;
      heading_ref_ = filtered_yaw_;
      break;
    case Action::kTurn: {
      turn_sign_ = e.direction == Side::kLeft ? 1.0 : -1.0;
      // Successive turns aim from the heading the fish was holding, so errors do not pile up.
      const double from = action_ == Action::kSwim ? heading_ref_ : filtered_yaw_;
      turn_target_ = from + turn_sign_ * e.angle_deg * kDegToRad;
      turn_start_yaw_ = filtered_yaw_;
      turn_phase_ = 0.0;
      if (action_ != Action::kTurn) resume_ = action_;
      action_ = Action::kTurn;
      turns_.push_back({t, 0.0, false, turn_sign_ * e.angle_deg, 0.0, false});
      break;
    }
    case Action::kGlide:
      action_ = Action::kGlide;
      break;
  }
}

MuscleCommand MotorController::Update(double t, double dt, double yaw_rad) {
  if (!started_) {
    filtered_yaw_ = prev_yaw_ = yaw_rad;
    started_ = true;
  }
  const double yaw_rate = dt > 0 ? (yaw_rad - prev_yaw_) / dt : 0.0;
  prev_yaw_ = yaw_rad;
  filtered_yaw_ += (yaw_rad - filtered_yaw_) * std::min(1.0, dt / params_.heading_filter_s);
  // Start the schedule entries that are due.
  // An entry starts at the step whose start is nearest its time.
  while (next_ < schedule_.size() && schedule_[next_].at_s < t + 0.5 * dt) {
    // A turn in progress ends when the next command arrives.
    if (action_ == Action::kTurn && !turns_.empty() && !turns_.back().ended) {
      turns_.back().end_s = t;
      turns_.back().ended = true;
    }
    Begin(schedule_[next_++], t);
  }
  if (!turns_.empty()) turns_.back().achieved_deg = (filtered_yaw_ - turn_start_yaw_) / kDegToRad;

  MuscleCommand target;
  const double lag = params_.phase_lag_deg * kDegToRad;

  if (action_ == Action::kTurn) {
    // Degrees still to turn, positive toward the target; release within tolerance, when the
    // heading rate would get there within turn_lead_s, or at the timeout.
    const double remaining_deg = turn_sign_ * (turn_target_ - yaw_rad) / kDegToRad;
    const double rate_deg = turn_sign_ * yaw_rate / kDegToRad;
    TurnRecord& rec = turns_.back();
    const bool done = remaining_deg <= params_.turn_tolerance_deg ||
                      (params_.turn_lead_s > 0 && rate_deg * params_.turn_lead_s >= remaining_deg);
    const bool timed_out = t - rec.start_s >= params_.turn_timeout_s;
    if (done || timed_out) {
      rec.end_s = t;
      rec.ended = true;
      rec.timed_out = timed_out && !done;
      action_ = resume_;
      heading_ref_ = turn_target_;  // hold the new heading from here on
    }
  }

  switch (action_) {
    case Action::kSwim: {
      const SwimMapPoint drive = SwimDrive(speed_);
      Oscillate(target, 1, drive.depth, phase_);
      Oscillate(target, 2, drive.depth, phase_ - lag);
      // Heading hold: bend the front segment toward the heading it should have.
      const double error_deg = (heading_ref_ - filtered_yaw_) / kDegToRad;
      Bend(target, 0,
           std::clamp(params_.heading_gain_per_deg * error_deg, -params_.heading_max,
                      params_.heading_max));
      phase_ += 2.0 * std::numbers::pi * drive.frequency_hz * dt;
      break;
    }
    case Action::kTurn: {
      // A one-sided swimming wave toward the turn, as deep as the angle still to turn asks.
      const double remaining_deg = turn_sign_ * (turn_target_ - yaw_rad) / kDegToRad;
      const double depth =
          std::clamp(params_.turn_gain_per_deg * remaining_deg, 0.0, params_.turn_depth);
      const Side near = turn_sign_ > 0 ? Side::kLeft : Side::kRight;
      const double theta[kNumMuscleSegments] = {turn_phase_, turn_phase_, turn_phase_ - lag};
      for (int seg = 0; seg < kNumMuscleSegments; ++seg)
        target.at(seg, near) = 0.5 * depth * (1.0 + std::sin(theta[seg]));
      turn_phase_ += 2.0 * std::numbers::pi * params_.turn_frequency_hz * dt;
      break;
    }
    case Action::kGlide:
      break;  // everything relaxes
  }

  // Slew-limit every activation toward its target: rest lengths stay continuous.
  const double max_step = params_.slew_per_s * dt;
  for (size_t g = 0; g < target.values.size(); ++g) {
    const double d = std::clamp(target.values[g] - current_.values[g], -max_step, max_step);
    current_.values[g] = std::clamp(current_.values[g] + d, 0.0, 1.0);
  }
  return current_;
}

}  // namespace fish::sim
