#pragma once
/// \file
/// The Fourier reduction of a learned cycle, Grzeszczuk & Terzopoulos's second stage (SIGGRAPH
/// 95; docs/tuning.md, Learned muscle actions): each group's periodic activation is written as
///   a(t) = mean + sum_k A_k sin(2 pi k f t + phi_k)      (k = 1, 2, ...; f the cycle frequency),
/// its few dominant harmonics kept and the rest dropped, and the compact series resampled into
/// an ActivationCycle that a scenario can hold again.

#include <array>
#include <vector>

#include "fish/sim/activation_cycle.h"

namespace fish::sim {

/// One harmonic of a group's activation.
struct Harmonic {
  int order = 1;              ///< k: a multiple of the cycle frequency, >= 1.
  double frequency_hz = 0.0;  ///< k f, Hz.
  double amplitude = 0.0;     ///< A_k, activation units (>= 0).
  double phase_rad = 0.0;     ///< phi_k, radians in (-pi, pi].
};

/// The Fourier series of one periodic signal, harmonics 1..K in order.
struct FourierSeries {
  double mean = 0.0;                ///< The constant term, activation units.
  std::vector<Harmonic> harmonics;  ///< Orders 1..K, K = (samples - 1) / 2.
};

/// The discrete Fourier series of samples[j] = a(j / M), j = 0..M-1 (M >= 3, one period evenly
/// sampled) at the cycle frequency frequency_hz (Hz, > 0): exact for a trigonometric polynomial
/// of order below M / 2 (the series then reproduces the samples).
FourierSeries SampledFourierSeries(const std::vector<double>& samples, double frequency_hz);

/// The series evaluated at cycle phase u (cycles), not clamped.
double EvaluateSeries(const FourierSeries& series, double u);

/// A group's reduction: its dominant harmonics, largest amplitude first.
struct GroupReduction {
  double mean = 0.0;           ///< The constant term, activation units.
  std::vector<Harmonic> kept;  ///< The `keep` largest harmonics (fewer when zero), by amplitude.
  double variance = 0.0;       ///< Variance of the whole series, sum A_k^2 / 2, activation^2.
  double kept_variance_fraction = 1.0;  ///< Share of it the kept harmonics carry, [0, 1].
};

/// The reduction of a whole cycle.
struct CycleReduction {
  double frequency_hz = 0.0;                            ///< Base (cycle) frequency, Hz.
  std::array<GroupReduction, kNumMuscleGroups> groups;  ///< In MuscleCommand::Index order.
};

/// How densely ReduceCycle samples the played activation: this many samples per control point.
inline constexpr int kReductionSamplesPerPoint = 32;

/// Reduces a defined cycle: each group's played activation (CycleCommand: the spline clamped to
/// [0, 1]) sampled at kReductionSamplesPerPoint x N evenly spaced phases, its series taken and
/// the `keep` (>= 1) harmonics of largest amplitude kept (ties: the lower order).
CycleReduction ReduceCycle(const ActivationCycle& cycle, int keep);

/// The compact cycle: each group's kept series (mean + kept harmonics) sampled at `points`
/// (kMinCyclePoints..kMaxCyclePoints) evenly spaced phases, clamped to [0, 1], at the base
/// frequency.
ActivationCycle CompactCycle(const CycleReduction& reduction, int points);

}  // namespace fish::sim
