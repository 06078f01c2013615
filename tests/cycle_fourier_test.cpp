// The Fourier reduction of a learned cycle (sim/src/cycle_fourier.cpp): a known sum of
// sinusoids is recovered, the dominant harmonics are kept largest first, and the compact cycle
// reduces again to the harmonics it was made of.

#include "fish/sim/cycle_fourier.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace fish::sim {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// 0.45 + 0.3 sin(2 pi u + 0.4) + 0.12 sin(2 pi 3u - 1.2) + 0.05 sin(2 pi 2u + 2.5).
double Known(double u) {
  return 0.45 + 0.3 * std::sin(kTwoPi * u + 0.4) + 0.12 * std::sin(kTwoPi * 3 * u - 1.2) +
         0.05 * std::sin(kTwoPi * 2 * u + 2.5);
}

std::vector<double> Sampled(int m) {
  std::vector<double> s;
  for (int j = 0; j < m; ++j) s.push_back(Known(static_cast<double>(j) / m));
  return s;
}

TEST(SampledFourierSeries, RecoversAKnownSumOfSinusoidsExactly) {
  const FourierSeries s = SampledFourierSeries(Sampled(16), 1.5);
  ASSERT_EQ(s.harmonics.size(), 7u);
  EXPECT_NEAR(s.mean, 0.45, 1e-14);
  const double amplitude[] = {0.3, 0.05, 0.12, 0, 0, 0, 0};
  const double phase[] = {0.4, 2.5, -1.2};
  for (size_t k = 0; k < s.harmonics.size(); ++k) {
    EXPECT_EQ(s.harmonics[k].order, static_cast<int>(k) + 1);
    EXPECT_DOUBLE_EQ(s.harmonics[k].frequency_hz, 1.5 * static_cast<double>(k + 1));
    EXPECT_NEAR(s.harmonics[k].amplitude, amplitude[k], 1e-14) << k;
    if (k < 3) {
      EXPECT_NEAR(s.harmonics[k].phase_rad, phase[k], 1e-13) << k;
    }
  }
  // The series reproduces the signal between the samples too.
  for (double u = 0; u < 1; u += 0.07) EXPECT_NEAR(EvaluateSeries(s, u), Known(u), 1e-13) << u;
}

ActivationCycle KnownCycle(int points, double shift) {
  ActivationCycle c;
  c.frequency_hz = 2.0;
  for (int g = 0; g < kNumMuscleGroups; ++g)
    for (int j = 0; j < points; ++j)
      c.points[static_cast<size_t>(g)].push_back(
          Known(static_cast<double>(j) / points + shift * g));
  return c;
}

TEST(ReduceCycle, KeepsTheDominantHarmonicsOfTheSplineLargestFirst) {
  // 48 control points of the known signal: the spline is within a few 1e-4 of it, so its
  // reduction finds the three harmonics to that accuracy, largest first, and almost all the
  // variance in them.
  const CycleReduction r = ReduceCycle(KnownCycle(48, 0.0), 3);
  EXPECT_EQ(r.frequency_hz, 2.0);
  for (const GroupReduction& g : r.groups) {
    EXPECT_NEAR(g.mean, 0.45, 1e-3);
    ASSERT_EQ(g.kept.size(), 3u);
    EXPECT_EQ(g.kept[0].order, 1);
    EXPECT_EQ(g.kept[1].order, 3);
    EXPECT_EQ(g.kept[2].order, 2);
    EXPECT_NEAR(g.kept[0].amplitude, 0.3, 1e-3);
    EXPECT_NEAR(g.kept[1].amplitude, 0.12, 1e-3);
    EXPECT_NEAR(g.kept[2].amplitude, 0.05, 1e-3);
    EXPECT_NEAR(g.kept[0].phase_rad, 0.4, 1e-3);
    EXPECT_NEAR(g.kept[1].phase_rad, -1.2, 1e-2);
    EXPECT_DOUBLE_EQ(g.kept[1].frequency_hz, 6.0);
    EXPECT_GT(g.kept_variance_fraction, 0.999);
    EXPECT_NEAR(g.variance, 0.5 * (0.09 + 0.0144 + 0.0025), 1e-3);
  }
  // Keeping one harmonic keeps its share of the variance only.
  const CycleReduction one = ReduceCycle(KnownCycle(48, 0.0), 1);
  EXPECT_NEAR(one.groups[0].kept_variance_fraction, 0.09 / (0.09 + 0.0144 + 0.0025), 2e-3);
}

TEST(ReduceCycle, ShiftedGroupsShiftTheirPhases) {
  // Group g runs g/12 of a cycle ahead: its fundamental's phase is 2 pi g / 12 more.
  const CycleReduction r = ReduceCycle(KnownCycle(48, 1.0 / 12), 1);
  for (int g = 0; g < kNumMuscleGroups; ++g) {
    const double expected = std::remainder(0.4 + kTwoPi * g / 12, kTwoPi);
    EXPECT_NEAR(r.groups[static_cast<size_t>(g)].kept[0].phase_rad, expected, 1e-3) << g;
  }
}

TEST(CompactCycle, ReducesAgainToTheHarmonicsItWasMadeOf) {
  // A learned-looking cycle of 8 points (no assumed form), reduced to 2 harmonics and resampled
  // at 32 points: its reduction keeps the same harmonics, within the spline's error and the
  // clamp to [0, 1] (the series of the fourth group runs above 1 near its peak).
  ActivationCycle learned;
  learned.frequency_hz = 1.7;
  const double pts[kNumMuscleGroups][8] = {
      {0.2, 0.5, 0.9, 0.7, 0.3, 0.1, 0.0, 0.05}, {0.6, 0.2, 0.0, 0.1, 0.4, 0.8, 1.0, 0.9},
      {0.0, 0.3, 0.8, 1.0, 0.6, 0.2, 0.0, 0.0},  {0.9, 0.5, 0.1, 0.0, 0.2, 0.6, 0.9, 1.0},
      {0.4, 0.4, 0.6, 0.9, 0.7, 0.3, 0.2, 0.3},  {0.3, 0.1, 0.1, 0.2, 0.5, 0.8, 0.7, 0.5}};
  for (int g = 0; g < kNumMuscleGroups; ++g)
    learned.points[static_cast<size_t>(g)].assign(pts[g], pts[g] + 8);
  const CycleReduction r = ReduceCycle(learned, 2);
  const ActivationCycle compact = CompactCycle(r, 32);
  EXPECT_EQ(compact.frequency_hz, 1.7);
  ASSERT_EQ(compact.points[0].size(), 32u);
  const CycleReduction again = ReduceCycle(compact, 2);
  for (int g = 0; g < kNumMuscleGroups; ++g) {
    const GroupReduction& a = r.groups[static_cast<size_t>(g)];
    const GroupReduction& b = again.groups[static_cast<size_t>(g)];
    EXPECT_NEAR(a.mean, b.mean, 2e-3) << g;
    ASSERT_EQ(b.kept.size(), 2u);
    EXPECT_GT(b.kept_variance_fraction, 0.99) << g;  // nothing else left in it
    for (size_t k = 0; k < 2; ++k) {
      EXPECT_EQ(a.kept[k].order, b.kept[k].order) << g;
      EXPECT_NEAR(a.kept[k].amplitude, b.kept[k].amplitude, 5e-3) << g;
      EXPECT_NEAR(std::remainder(a.kept[k].phase_rad - b.kept[k].phase_rad, kTwoPi), 0, 2e-2) << g;
    }
  }
}

}  // namespace
}  // namespace fish::sim
