// The unit geometry (sim/src/unit_geometry.h) of the implicit midpoint, the Rosenbrock-W method
// and the step's stretch check: the AVX2 paths, four units to a register, give the scalar
// references' bits (or answers), on swimming-like states and on the degenerate branch (the
// predicted midpoint collapsed onto a node).

#include "unit_geometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

#include "avx2.h"
#include "fish/sim/default_fish.h"

namespace fish::sim {
namespace {

// Every plane entry equal to the bit (NaNs would compare unequal and fail).
void ExpectSameBits(const std::vector<double>& a, const std::vector<double>& b, int trial) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k)
    ASSERT_EQ(std::memcmp(&a[k], &b[k], sizeof(double)), 0)
        << "trial " << trial << ", plane entry " << k << ": " << a[k] << " against " << b[k];
}

TEST(UnitGeometry, TheFastPathGivesTheReferencesBits) {
  const FishModel model = BuildModel(DefaultFishDef()).value();
  const int n = model.num_units();
  std::mt19937_64 rng(12);
  std::normal_distribution<double> jitter(0.0, 0.05), speed(0.0, 2.0);
  std::uniform_real_distribution<double> dt(1e-4, 1e-2);
  std::vector<double> fast(static_cast<size_t>(5 * n)), reference(fast.size());
  std::printf("AVX2 %s\n", __builtin_cpu_supports("avx2") ? "present: the vector path is tested"
                                                          : "absent: both are the reference");
  for (int trial = 0; trial < 200; ++trial) {
    FishState s = RestState(model);
    for (int i = 0; i < model.num_nodes(); ++i)
      for (int c = 0; c < 3; ++c) {
        s.positions(i, c) += jitter(rng);
        s.velocities(i, c) = speed(rng);
      }
    const double h = dt(rng);
    // Every tenth trial collapses unit 0's predicted midpoint onto node i (r + (h/2) rdot = 0):
    // the reference takes r / |r| there, and so must the fast path.
    if (trial % 10 == 0) {
      const Unit& u = model.units[0];
      s.velocities.row(u.j) =
          s.velocities.row(u.i) - (2.0 / h) * (s.positions.row(u.j) - s.positions.row(u.i));
    }
    UnitGeometries(model, s, h, fast.data());
    UnitGeometriesReference(model, s, h, reference.data());
    ExpectSameBits(fast, reference, trial);
  }
}

// The Rosenbrock-W method's lengths (UnitLengths): the AVX2 path gives the reference's bits.
TEST(UnitGeometry, TheFastLengthsGiveTheReferencesBits) {
  const FishModel model = BuildModel(DefaultFishDef()).value();
  const int n = model.num_units();
  std::mt19937_64 rng(13);
  std::normal_distribution<double> jitter(0.0, 0.05);
  std::vector<double> fast(static_cast<size_t>(2 * n)), reference(fast.size());
  for (int trial = 0; trial < 200; ++trial) {
    FishState s = RestState(model);
    for (int i = 0; i < model.num_nodes(); ++i)
      for (int c = 0; c < 3; ++c) s.positions(i, c) += jitter(rng);
    UnitLengths(model, s.positions, fast.data());
    UnitLengthsReference(model, s.positions, reference.data());
    ExpectSameBits(fast, reference, trial);
  }
}

// The stretch check (UnitsWithinLimits): the AVX2 path answers as the reference does, on a state
// inside the limits; with one unit alone (each in turn, including the three past the last full
// register) outside either limit, its rest length changed in a copy of the model so that no
// other unit moves; and with the upper limit at that unit's own squared ratio and one double
// either side of it.
TEST(UnitGeometry, TheFastStretchCheckAgreesWithTheReference) {
  if (!ProcessorHasAvx2()) GTEST_SKIP() << "no AVX2 here: the check is its reference";
  const FishModel model = BuildModel(DefaultFishDef()).value();
  std::mt19937_64 rng(14);
  std::normal_distribution<double> jitter(0.0, 0.01);
  const double min2 = 0.5 * 0.5, max2 = 1.5 * 1.5;
  FishState s = RestState(model);
  for (int i = 0; i < model.num_nodes(); ++i)
    for (int c = 0; c < 3; ++c) s.positions(i, c) += jitter(rng);
  ASSERT_TRUE(UnitsWithinLimitsReference(model, s.positions, min2, max2));
  EXPECT_TRUE(UnitsWithinLimits(model, s.positions, min2, max2));
  int answers[2] = {0, 0};  // outside, inside
  for (int u = 0; u < model.num_units(); ++u) {
    const Unit& unit = model.units[static_cast<size_t>(u)];
    const double length = (s.positions.row(unit.j) - s.positions.row(unit.i)).norm();
    for (const double ratio : {1.6, 0.4}) {
      FishModel changed = model;
      changed.units[static_cast<size_t>(u)].rest_length = length / ratio;
      EXPECT_FALSE(UnitsWithinLimitsReference(changed, s.positions, min2, max2)) << "unit " << u;
      EXPECT_FALSE(UnitsWithinLimits(changed, s.positions, min2, max2)) << "unit " << u;
    }
    // The upper limit at unit u's own squared ratio, one double below and one above it, every
    // other unit at its rest length (ratio 1, well inside): the answer is unit u's comparison.
    FishModel alone = model;
    for (int v = 0; v < model.num_units(); ++v) {
      const Unit& w = model.units[static_cast<size_t>(v)];
      alone.units[static_cast<size_t>(v)].rest_length =
          (s.positions.row(w.j) - s.positions.row(w.i)).norm();
    }
    alone.units[static_cast<size_t>(u)].rest_length = length / 1.2;
    const double rest = alone.units[static_cast<size_t>(u)].rest_length;
    const double at =
        (s.positions.row(unit.j) - s.positions.row(unit.i)).squaredNorm() / (rest * rest);
    for (const double hi : {at, std::nextafter(at, 0.0), std::nextafter(at, 2.0)}) {
      const bool reference = UnitsWithinLimitsReference(alone, s.positions, min2, hi);
      EXPECT_EQ(UnitsWithinLimits(alone, s.positions, min2, hi), reference)
          << "unit " << u << ", max2 " << hi;
      ++answers[reference ? 1 : 0];
    }
  }
  // The limits one double apart gave both answers (the comparisons were at their edge).
  EXPECT_GT(answers[0], 0);
  EXPECT_GT(answers[1], 0);
}

}  // namespace
}  // namespace fish::sim
