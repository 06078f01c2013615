#include "fish/sim/activation_cycle.h"

#include <algorithm>
#include <cmath>

namespace fish::sim {

double PeriodicCatmullRom(const std::vector<double>& p, double u) {
  const int n = static_cast<int>(p.size());
  // The interval [j, j + 1) of the N point spacings that u falls in, and the fraction s in it.
  const double x = (u - std::floor(u)) * n;
  int j = static_cast<int>(std::floor(x));
  double s = x - j;
  if (j >= n) {  // u just below a whole number rounds x up to n
    j = 0;
    s = 0.0;
  }
  auto at = [&](int k) { return p[static_cast<size_t>(((k % n) + n) % n)]; };
  const double p0 = at(j - 1), p1 = at(j), p2 = at(j + 1), p3 = at(j + 2);
  // Cubic Hermite from p1 to p2 with slopes m1 = (p2 - p0) / 2 and m2 = (p3 - p1) / 2.
  const double m1 = 0.5 * (p2 - p0), m2 = 0.5 * (p3 - p1);
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * p1 + (s3 - 2 * s2 + s) * m1 + (-2 * s3 + 3 * s2) * p2 +
         (s3 - s2) * m2;
}

MuscleCommand CycleCommand(const ActivationCycle& cycle, double u) {
  MuscleCommand c;
  for (int g = 0; g < kNumMuscleGroups; ++g)
    c.values[static_cast<size_t>(g)] =
        std::clamp(PeriodicCatmullRom(cycle.points[static_cast<size_t>(g)], u), 0.0, 1.0);
  return c;
}

const char* CycleGroupName(int group) {
  static const char* const kNames[kNumMuscleGroups] = {"front_left",   "front_right", "middle_left",
                                                       "middle_right", "back_left",   "back_right"};
  return group >= 0 && group < kNumMuscleGroups ? kNames[group] : "?";
}

}  // namespace fish::sim
