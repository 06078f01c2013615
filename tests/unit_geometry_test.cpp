// The unit geometry (sim/src/unit_geometry.h) of the implicit midpoint, the Rosenbrock-W method
// and the step's stretch check: the AVX2 paths, four units to a register, give the scalar
// references' bits (or answers), on swimming-like states and on the degenerate branch (the
// predicted midpoint collapsed onto a node).

#include "unit_geometry.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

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

// The stretch check (UnitsWithinLimits): the AVX2 path answers as the reference does, on states
// inside the limits and with one unit (each in turn, including the three past the last full
// register) pulled outside either limit.
TEST(UnitGeometry, TheFastStretchCheckAgreesWithTheReference) {
  const FishModel model = BuildModel(DefaultFishDef()).value();
  std::mt19937_64 rng(14);
  std::normal_distribution<double> jitter(0.0, 0.01);
  const double min2 = 0.5 * 0.5, max2 = 1.5 * 1.5;
  FishState s = RestState(model);
  for (int i = 0; i < model.num_nodes(); ++i)
    for (int c = 0; c < 3; ++c) s.positions(i, c) += jitter(rng);
  ASSERT_TRUE(UnitsWithinLimitsReference(model, s.positions, min2, max2));
  EXPECT_TRUE(UnitsWithinLimits(model, s.positions, min2, max2));
  for (int u = 0; u < model.num_units(); ++u) {
    for (const double scale : {1.6, 0.4}) {
      // Move node j along the unit so that it alone has the length scale x its rest length, and
      // scale the limits so that every other unit stays inside (the node's other units change).
      const Unit& unit = model.units[static_cast<size_t>(u)];
      FishState t = s;
      const Vec3 r = t.positions.row(unit.j) - t.positions.row(unit.i);
      t.positions.row(unit.j) =
          t.positions.row(unit.i) + (scale * unit.rest_length / r.norm()) * r.transpose();
      const bool reference = UnitsWithinLimitsReference(model, t.positions, min2, max2);
      EXPECT_EQ(UnitsWithinLimits(model, t.positions, min2, max2), reference) << "unit " << u;
      EXPECT_FALSE(reference) << "unit " << u;
    }
  }
}

}  // namespace
}  // namespace fish::sim
