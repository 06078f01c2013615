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

/// A chord of the centre of mass's horizontal path between two closed bins of RecentPath.
struct PathChord {
  double start_s = 0.0, end_s = 0.0;  ///< Its ends, s (equal when there is none).
  double speed = 0.0;                 ///< Its length over its time, length units / s (0: none).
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
  double Speed(double window_s) const { return Chord(window_s).speed; }
  /// The chord behind Speed(window_s): from the newest bin at least window_s before the newest
  /// one (else the oldest point kept) to the newest.
  PathChord Chord(double window_s) const;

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

/// The speed of the centre of mass during one turn against the speed before it (docs/water.md,
/// Targets: a routine turn stays within 0.5-1.1 x): the chord speed over the kBeforeS seconds
/// before the turn starts, and the largest and the smallest chord speed over kWindowS seconds
/// (a cruising tail beat) wholly inside the turn, one window ending at each bin RecentPath
/// closes (every 10 ms or so) while the turn runs.
class TurnSpeedMeter {
 public:
  /// The chord before the turn, s.
  static constexpr double kBeforeS = 1.0;
  /// The windows during the turn, s.
  static constexpr double kWindowS = 0.5;

  /// No turn: nothing measured.
  TurnSpeedMeter() = default;
  /// A turn that starts at start_s (s), with the path up to then in `path` (its chord over
  /// kBeforeS, cut to the time kept, is the speed before).
  TurnSpeedMeter(const RecentPath& path, double start_s);
  /// After `path` closed a bin while the turn runs: its window ending there, when the window
  /// lies wholly inside the turn.
  void Observe(const RecentPath& path);
  /// Chord speed over the kBeforeS seconds before the turn, length units / s.
  double before() const { return before_; }
  /// Whether a window has been measured and the speed before is above 0 (the ratios exist).
  bool measured() const { return windows_ > 0 && before_ > 0; }
  /// Largest window speed over the speed before (measured() only).
  double max_ratio() const { return max_ / before_; }
  /// Smallest window speed over the speed before (measured() only).
  double min_ratio() const { return min_ / before_; }

  /// State for checkpoints (see BeatMeter::Pack).
  void Pack(std::vector<double>& v) const;
  /// Restores a Pack()ed state; false when the numbers do not fit.
  bool Unpack(const std::vector<double>& v, size_t& pos);

 private:
  double start_s_ = 0.0, before_ = 0.0;
  double max_ = 0.0, min_ = 0.0;  // the window speeds, length units / s
  std::int64_t windows_ = 0;
};

}  // namespace fish::world
