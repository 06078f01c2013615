#include "fish/sim/cycle_fourier.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace fish::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

}  // namespace

FourierSeries SampledFourierSeries(const std::vector<double>& samples, double frequency_hz) {
  const size_t m = samples.size();
  const double inv_m = 1.0 / static_cast<double>(m);
  FourierSeries s;
  for (double x : samples) s.mean += x;
  s.mean *= inv_m;
  // a_k = (2/M) sum x_j cos(2 pi k j / M), b_k = (2/M) sum x_j sin(...); then
  // a_k cos + b_k sin = A sin(theta + phi) with A = hypot(a_k, b_k), phi = atan2(a_k, b_k).
  const int orders = static_cast<int>((m - 1) / 2);
  for (int k = 1; k <= orders; ++k) {
    double a = 0.0, b = 0.0;
    for (size_t j = 0; j < m; ++j) {
      // The angle reduced modulo one turn first, so large k j stay accurate.
      const double turn = static_cast<double>((static_cast<size_t>(k) * j) % m) * inv_m;
      a += samples[j] * std::cos(kTwoPi * turn);
      b += samples[j] * std::sin(kTwoPi * turn);
    }
    a *= 2.0 * inv_m;
    b *= 2.0 * inv_m;
    s.harmonics.push_back({k, k * frequency_hz, std::hypot(a, b), std::atan2(a, b)});
  }
  return s;
}

double EvaluateSeries(const FourierSeries& series, double u) {
  const double turn = u - std::floor(u);
  double a = series.mean;
  for (const Harmonic& h : series.harmonics)
    a += h.amplitude * std::sin(kTwoPi * h.order * turn + h.phase_rad);
  return a;
}

CycleReduction ReduceCycle(const ActivationCycle& cycle, int keep) {
  CycleReduction r;
  r.frequency_hz = cycle.frequency_hz;
  const int m = kReductionSamplesPerPoint * static_cast<int>(cycle.points[0].size());
  std::vector<std::vector<double>> samples(kNumMuscleGroups, std::vector<double>(m));
  for (int j = 0; j < m; ++j) {
    const MuscleCommand c = CycleCommand(cycle, static_cast<double>(j) / m);
    for (int g = 0; g < kNumMuscleGroups; ++g) samples[g][j] = c.values[g];
  }
  for (int g = 0; g < kNumMuscleGroups; ++g) {
    const FourierSeries s = SampledFourierSeries(samples[g], cycle.frequency_hz);
    GroupReduction& out = r.groups[g];
    out.mean = s.mean;
    std::vector<Harmonic> by_size = s.harmonics;
    // Largest first; stable, so equal amplitudes keep the lower order first.
    std::stable_sort(by_size.begin(), by_size.end(), [](const Harmonic& x, const Harmonic& y) {
      return x.amplitude > y.amplitude;
    });
    double kept = 0.0;
    for (const Harmonic& h : s.harmonics) out.variance += 0.5 * h.amplitude * h.amplitude;
    for (const Harmonic& h : by_size) {
      if (static_cast<int>(out.kept.size()) >= keep || h.amplitude <= 0) break;
      out.kept.push_back(h);
      kept += 0.5 * h.amplitude * h.amplitude;
    }
    out.kept_variance_fraction = out.variance > 0 ? std::min(1.0, kept / out.variance) : 1.0;
  }
  return r;
}

ActivationCycle CompactCycle(const CycleReduction& reduction, int points) {
  ActivationCycle c;
  c.frequency_hz = reduction.frequency_hz;
  for (int g = 0; g < kNumMuscleGroups; ++g) {
    const GroupReduction& gr = reduction.groups[g];
    const FourierSeries series{gr.mean, gr.kept};
    for (int j = 0; j < points; ++j)
      c.points[g].push_back(
          std::clamp(EvaluateSeries(series, static_cast<double>(j) / points), 0.0, 1.0));
  }
  return c;
}

}  // namespace fish::sim
