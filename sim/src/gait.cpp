#include "fish/sim/gait.h"

#include <algorithm>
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

double MinTurnRadius(const std::vector<Vec3>& path, int stride) {
  double best = std::numeric_limits<double>::infinity();
  if (stride < 1) return best;
  const size_t s = static_cast<size_t>(stride);
  for (size_t k = 0; k + 2 * s < path.size(); ++k) {
    const double ax = path[k].x(), az = path[k].z();
    const double bx = path[k + s].x(), bz = path[k + s].z();
    const double cx = path[k + 2 * s].x(), cz = path[k + 2 * s].z();
    const double ab = std::hypot(bx - ax, bz - az), bc = std::hypot(cx - bx, cz - bz),
                 ca = std::hypot(ax - cx, az - cz);
    const double cross2 = std::abs((bx - ax) * (cz - az) - (bz - az) * (cx - ax));  // 2 x area
    if (cross2 <= 1e-12 * ab * bc) continue;
    best = std::min(best, ab * bc * ca / (2.0 * cross2));
  }
  return best;
}

}  // namespace fish::sim
