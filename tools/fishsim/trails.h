#pragma once
// The paths every fish of a world swam, for the display (--trail) and the plot (--plot), in
// bounded memory: each fish's centre of mass and heading sampled at common times, every_s apart
// at first. When capacity samples are held, every other sample is dropped (the first is kept)
// and the interval doubles, so memory stays flat however long the run: a run of an hour holds
// as many points as a run of a few minutes, at a coarser spacing.
//
// Alternatives considered: a ring buffer (keeps only the recent path; the plot needs the whole
// run) and thinning by curvature (keeps the turns sharp, but the times would differ from fish to
// fish and the plot's once-a-second heading ticks need common times).

#include <vector>

#include "fish/sim/types.h"

namespace fishsim {

class Trails {
 public:
  /// fish >= 1 trails, a sample every every_s > 0 seconds at first, at most capacity >= 2
  /// samples per fish (rounded up to an even number).
  Trails(int fish, double every_s, int capacity);

  /// Empties every trail and restores the first interval.
  void Clear();
  /// True when a sample is due at simulated time t (s): the first, or t has reached the next.
  bool Due(double t) const;
  /// Appends one sample of every fish at time t (s): com[i] its centre of mass (length units),
  /// yaw[i] its unwrapped heading (radians); both of size fish(). Thins the trails when full.
  void Record(double t, const std::vector<fish::sim::Vec3>& com, const std::vector<double>& yaw);

  int fish() const { return static_cast<int>(points_.size()); }  ///< Number of trails.
  /// Fish i's centre of mass at each sample time, length units.
  const std::vector<fish::sim::Vec3>& points(int i) const {
    return points_[static_cast<size_t>(i)];
  }
  /// Fish i's unwrapped heading at each sample time, radians.
  const std::vector<double>& yaw(int i) const { return yaw_[static_cast<size_t>(i)]; }
  /// The sample times, s (common to every fish).
  const std::vector<double>& time() const { return time_; }
  /// The interval between samples now, s (every_s times a power of 2).
  double every_s() const { return every_s_; }
  /// Most samples per fish.
  int capacity() const { return capacity_; }

 private:
  void Thin();

  double first_every_s_, every_s_;
  int capacity_;
  double next_s_ = 0;
  std::vector<double> time_;
  std::vector<std::vector<fish::sim::Vec3>> points_;
  std::vector<std::vector<double>> yaw_;
};

/// Samples per fish for a world of n fish: 2048 up to 512 fish, then 2^20 / n (at least 16),
/// so every trail together holds at most about a million samples (32 MB).
int TrailCapacity(int n);

}  // namespace fishsim
