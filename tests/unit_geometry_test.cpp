// The implicit midpoint's and the Rosenbrock-W method's unit geometry (sim/src/unit_geometry.h):
// the AVX2 paths, four units to a register, give the scalar references' bits, on swimming-like
// states and on the degenerate branch (the predicted midpoint collapsed onto a node).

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

}  // namespace
}  // namespace fish::sim
