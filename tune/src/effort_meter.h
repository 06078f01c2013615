#pragma once
// The effort figures of a run (fish/tune/objective.h, kEffortFigures), streamed step by step
// from every fish's muscle activations (internal to fish::tune).

#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "fish/world/world.h"

namespace fish::tune {

/// Means over steps, fish and muscle groups of a^2, (da/dt)^2 and (d2a/dt2)^2, by finite
/// differences of the activations after each step (the first difference from the second step,
/// the second from the third).
class EffortMeter {
 public:
  /// For a world of `fish` fish stepped by dt (s).
  EffortMeter(int fish, double dt) : dt_(dt), prev_(static_cast<size_t>(fish)), prev2_(prev_) {}
  /// Adds the activations after a step.
  void Add(const world::World& w);
  /// Writes effort, activation_rate (1/s^2) and activation_accel (1/s^4) into a summary.
  void AddTo(nlohmann::ordered_json& summary) const;

 private:
  using Groups = std::array<double, 6>;
  double dt_;
  std::vector<Groups> prev_, prev2_;
  long long steps_ = 0;
  double sum_a2_ = 0, sum_rate2_ = 0, sum_accel2_ = 0;
  long long n_a_ = 0, n_rate_ = 0, n_accel_ = 0;
};

}  // namespace fish::tune
