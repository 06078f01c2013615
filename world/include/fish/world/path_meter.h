#pragma once
/// \file
/// Streaming measures of the path of a fish's centre of mass (O(1) memory): the smallest turn
/// radius, and the last second in short bins for the heading and speed at the end of a run.

#include <array>
#include <cstdint>
#include <vector>

#include "fish/sim/types.h"
#include "fish/world/beat_meter.h"

namespace fish::world {

/// The smallest turn radius of the path in the horizontal (x, z) plane, as sim::MinTurnRadius
/// computes it (gait.h) but fed one position at a time: the path is resampled at arc-length
/// steps of `spacing` and the radius is the smallest circumradius of three consecutive samples.
class TurnRadiusMeter {
 public:
  /// spacing: arc length between resampled points, length units (> 0); start: the first point.
  TurnRadiusMeter(double spacing, const sim::Vec3& start);
  /// Feeds the next position of the path.
  void Observe(const sim::Vec3& p);
  /// Smallest radius so far, length units; +infinity for a straight path.
  double MinRadius() const { return best_; }

  /// State for checkpoints (see BeatMeter::Pack).
  void Pack(std::vector<double>& v) const;
  /// Restores a Pack()ed state; false when the numbers do not fit.
  bool Unpack(const std::vector<double>& v, size_t& pos);

 private:
  void Resampled(double x, double z);

  double spacing_;
  double last_x_, last_z_;       // last fed position
  double carried_ = 0.0;         // arc length since the last resampled point
  std::array<double, 4> pts_{};  // the last two resampled points (x, z, x, z), older first
  int count_ = 0;                // resampled points so far (1 after construction)
  double best_;
};

/// The last second of the path in bins of whole steps, at least 10 ms each (so the kBins bins
/// hold at least 1.28 s): where the centre of mass was and the mean heading in each bin, for
/// figures over the end of a run.
class RecentPath {
 public:
  /// Bins kept: at least 1.28 s.
  static constexpr int kBins = 128;
  /// dt: the step, s; start: the first sample (t = its time).
  RecentPath(double dt, const GaitSample& start);
  /// Feeds the sample after each step; true when it closed a bin.
  bool Observe(const GaitSample& s);
  /// Mean heading over (about) the last window_s seconds, radians; the window is cut to the
  /// time kept. The heading now when no bin has closed.
  double MeanYaw(double window_s) const;
  /// Chord speed of the centre of mass over (about) the last window_s seconds, horizontal,
  /// length units / s; 0 when no bin has closed.
  double Speed(double window_s) const;

  /// State for checkpoints (see BeatMeter::Pack).
  void Pack(std::vector<double>& v) const;
  /// Restores a Pack()ed state; false when the numbers do not fit.
  bool Unpack(const std::vector<double>& v, size_t& pos);

 private:
  struct Bin {
    double t = 0, x = 0, z = 0, yaw = 0;  // end time, centre of mass at it, mean heading
  };
  const Bin& Back(int k) const;  // k-th newest closed bin (0 = newest)

  std::int64_t steps_per_bin_;
  std::array<Bin, kBins> bins_{};
  std::int64_t closed_ = 0;  // bins closed so far
  Bin first_;                // the start (t, x, z; yaw unused)
  double yaw_sum_ = 0.0, yaw_now_ = 0.0;
  std::int64_t in_bin_ = 0;
};

}  // namespace fish::world
