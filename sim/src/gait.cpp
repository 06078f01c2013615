#include "fish/sim/gait.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace fish::sim {

Oscillation MeasureOscillation(const std::vector<double>& t, const std::vector<double>& x) {
  Oscillation out;
  const size_t n = std::min(t.size(), x.size());
  if (n < 3) return out;
  const double mean =
      std::accumulate(x.begin(), x.begin() + static_cast<long>(n), 0.0) / static_cast<double>(n);
  // Upward crossings of the mean: sample index after the crossing and interpolated time.
  std::vector<size_t> idx;
  std::vector<double> when;
  for (size_t k = 1; k < n; ++k) {
    const double a = x[k - 1] - mean, b = x[k] - mean;
    if (a < 0 && b >= 0) {
      idx.push_back(k);
      when.push_back(t[k - 1] + (t[k] - t[k - 1]) * (-a / (b - a)));
    }
  }
  if (idx.size() < 2) return out;
  out.cycles = static_cast<int>(idx.size()) - 1;
  out.frequency_hz = out.cycles / (when.back() - when.front());
  double sum = 0;
  for (size_t c = 0; c + 1 < idx.size(); ++c) {
    const auto [lo, hi] = std::minmax_element(x.begin() + static_cast<long>(idx[c]),
                                              x.begin() + static_cast<long>(idx[c + 1]));
    sum += *hi - *lo;
  }
  out.peak_to_peak = sum / out.cycles;
  return out;
}

double MinTurnRadius(const std::vector<Vec3>& path, double spacing) {
  double best = std::numeric_limits<double>::infinity();
  if (!(spacing > 0) || path.empty()) return best;
  // Resample at arc-length steps (linear interpolation between samples).
  std::vector<std::array<double, 2>> pts{{path[0].x(), path[0].z()}};
  double carried = 0;  // arc length since the last resampled point
  for (size_t k = 1; k < path.size(); ++k) {
    double ax = path[k - 1].x(), az = path[k - 1].z();
    const double bx = path[k].x(), bz = path[k].z();
    double seg = std::hypot(bx - ax, bz - az);
    while (carried + seg >= spacing) {
      const double u = (spacing - carried) / seg;
      ax += u * (bx - ax);
      az += u * (bz - az);
      pts.push_back({ax, az});
      seg = std::hypot(bx - ax, bz - az);
      carried = 0;
    }
    carried += seg;
  }
  for (size_t k = 0; k + 2 < pts.size(); ++k) {
    const auto& a = pts[k];
    const auto& b = pts[k + 1];
    const auto& c = pts[k + 2];
    const double ab = std::hypot(b[0] - a[0], b[1] - a[1]);
    const double bc = std::hypot(c[0] - b[0], c[1] - b[1]);
    const double ca = std::hypot(a[0] - c[0], a[1] - c[1]);
    const double cross2 = std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    if (cross2 <= 1e-12 * ab * bc) continue;  // collinear: no curvature
    best = std::min(best, ab * bc * ca / (2.0 * cross2));
  }
  return best;
}

}  // namespace fish::sim
