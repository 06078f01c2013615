#pragma once
/// \file
/// A learned muscle cycle (Grzeszczuk & Terzopoulos, SIGGRAPH 95; docs/model.md section d): each
/// of the six muscle groups follows a free-form periodic activation, given by N control points
/// evenly spaced over one cycle and joined by a periodic Catmull-Rom spline. No waveform is
/// assumed, so a search over the control points is a search in actuator space.

#include <array>
#include <vector>

#include "fish/sim/fish_def.h"
#include "fish/sim/muscle.h"

namespace fish::sim {

/// Number of muscle groups a cycle drives: 3 segments x 2 sides, indexed as MuscleCommand.
inline constexpr int kNumMuscleGroups = 2 * kNumMuscleSegments;

/// The fewest and most control points a group may have.
inline constexpr int kMinCyclePoints = 3;
inline constexpr int kMaxCyclePoints = 256;

/// One cycle of free-form activations. Point j of a group is its activation at cycle phase
/// j / N (N = that group's count, the same for every group). Empty groups mean "no cycle".
struct ActivationCycle {
  double frequency_hz = 1.0;  ///< Cycles per second, Hz; in (0, 100].
  /// Control points per group, each in [0, 1], indexed by MuscleCommand::Index(segment, side).
  std::array<std::vector<double>, kNumMuscleGroups> points;
  /// True when the groups hold control points (a scenario wrote a cycle).
  bool defined() const { return !points[0].empty(); }
  friend bool operator==(const ActivationCycle&, const ActivationCycle&) = default;
};

/// The periodic Catmull-Rom spline through points (N >= 1, evenly spaced over one period) at
/// phase u (cycles; any real, taken modulo 1), not clamped: point j at u = j / N exactly, C1
/// everywhere, each piece the cubic Hermite whose slopes are the central differences
/// (p[j+1] - p[j-1]) / 2 per interval, indices modulo N.
double PeriodicCatmullRom(const std::vector<double>& points, double u);

/// The six activations at cycle phase u (cycles, modulo 1): each group's spline clamped to
/// [0, 1] (the spline may overshoot between points). The cycle must be defined().
MuscleCommand CycleCommand(const ActivationCycle& cycle, double u);

/// "front_left", "front_right", "middle_left", ..., "back_right": the scenario key of group g
/// (MuscleCommand::Index order), g in [0, kNumMuscleGroups).
const char* CycleGroupName(int group);

}  // namespace fish::sim
