// The Voigt unit kernel against hand-computed numbers (sim/src/unit_force.cpp).

#include "fish/sim/unit_force.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "avx2.h"
#include "fish/sim/metrics.h"
#include "fish/sim/state.h"
#include "test_fish.h"

namespace fish::sim {
namespace {

TEST(UnitForce, AtRestLengthAndStillGivesNoForce) {
  const UnitStiffness k = UnitEffectiveStiffness(Vec3(3, 4, 0), Vec3::Zero(), 5.0, 38.0, 0.1);
  EXPECT_EQ(k.spring, 0.0);
  EXPECT_EQ(k.damper, 0.0);
}

TEST(UnitForce, StretchedSpringMatchesHandComputation) {
  // r = (3, 4, 0), |r| = 5, rest 4: e = 1, k = c e / |r| = 10 * 1 / 5 = 2, f_i = k r = (6, 8, 0).
  const UnitStiffness k = UnitEffectiveStiffness(Vec3(3, 4, 0), Vec3::Zero(), 4.0, 10.0, 0.0);
  EXPECT_DOUBLE_EQ(k.spring, 2.0);
  EXPECT_DOUBLE_EQ(k.damper, 0.0);
}

TEST(UnitForce, DamperMatchesHandComputationAndOpposesRelativeVelocity) {
  // r = (0, 0, 2), rdot = (1, 0, 3): edot = rdot . r / |r| = 3, k_d = gamma edot / |r| = 0.5*3/2.
  const Vec3 r(0, 0, 2), rdot(1, 0, 3);
  const UnitStiffness k = UnitEffectiveStiffness(r, rdot, 2.0, 0.0, 0.5);
  EXPECT_DOUBLE_EQ(k.damper, 0.75);
  // The force on j is -k r; the relative velocity of j is rdot: their dot product is negative.
  const Vec3 f_j = -(k.spring + k.damper) * r;
  EXPECT_LT(f_j.dot(rdot), 0);
  // Closing the unit instead reverses the damper.
  const UnitStiffness closing = UnitEffectiveStiffness(r, -rdot, 2.0, 0.0, 0.5);
  EXPECT_DOUBLE_EQ(closing.damper, -0.75);
}

TEST(UnitForce, ForcesAreEqualAndOppositeAndSumToZero) {
  const FishModel m = testing::DefaultModel();
  FishState s = RestState(m);
  s.positions += 0.3 * NodeMatrix::Random(m.num_nodes(), 3);
  s.velocities = NodeMatrix::Random(m.num_nodes(), 3);
  std::vector<double> rest = NaturalRestLengths(m), k(m.units.size());
  NodeMatrix f(m.num_nodes(), 3);
  ComputeUnitForces(m, s.positions, s.velocities, rest, k, f);
  const Eigen::RowVector3d total = f.colwise().sum();
  EXPECT_GT(f.norm(), 1.0);
  EXPECT_LT(total.norm(), 1e-12 * f.norm());
  // The stored stiffness reproduces the force: f_i = k r for a node with one unit (tail tip 21
  // has five; check the sum of k r over its units instead).
  Vec3 f21 = Vec3::Zero();
  for (int u = 0; u < m.num_units(); ++u) {
    const Unit& unit = m.units[u];
    const Vec3 r = s.positions.row(unit.j) - s.positions.row(unit.i);
    if (unit.i == 21) f21 += k[u] * r;
    if (unit.j == 21) f21 -= k[u] * r;
  }
  EXPECT_LT((f21 - f.row(21).transpose()).norm(), 1e-12);
}

// ComputeUnitForces (four units to an AVX2 register where the processor has it) gives the scalar
// reference's bits: every stiffness and every component of every node's force, over random
// swimming-like states (91 units: 22 full registers and 3 left over) and a stretched, moving one,
// with the default fish's unit constants and with every unit's different.
TEST(UnitForce, KernelKeepsTheReferenceBits) {
  if (!ProcessorHasAvx2()) GTEST_SKIP() << "no AVX2 here: the kernel is its reference";
  const FishModel fish = testing::DefaultModel();
  // Odd trials: a copy whose units all have different constants (the default fish's neighbours
  // in a register often share theirs, which would hide lanes taken in the wrong order).
  FishModel varied = fish;
  for (size_t u = 0; u < varied.units.size(); ++u) {
    varied.units[u].stiffness *= 1.0 + 0.013 * static_cast<double>(u);
    varied.units[u].damping *= 1.0 + 0.017 * static_cast<double>(u);
  }
  std::vector<double> rest = NaturalRestLengths(fish);
  for (int trial = 0; trial < 20; ++trial) {
    const FishModel& m = trial % 2 == 1 ? varied : fish;
    FishState s = RestState(m);
    s.positions += (0.02 * (trial + 1)) * NodeMatrix::Random(m.num_nodes(), 3);
    s.velocities = (0.5 * trial) * NodeMatrix::Random(m.num_nodes(), 3);
    for (double& l : rest) l *= 1.0 + 0.01 * (trial % 3);
    std::vector<double> k(m.units.size()), k_ref(m.units.size());
    NodeMatrix f(m.num_nodes(), 3), f_ref(m.num_nodes(), 3);
    ComputeUnitForces(m, s.positions, s.velocities, rest, k, f);
    ComputeUnitForcesReference(m, s.positions, s.velocities, rest, k_ref, f_ref);
    for (int u = 0; u < m.num_units(); ++u)
      ASSERT_EQ(std::bit_cast<uint64_t>(k[u]), std::bit_cast<uint64_t>(k_ref[u]))
          << "trial " << trial << " unit " << u;
    for (int i = 0; i < m.num_nodes(); ++i)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(std::bit_cast<uint64_t>(f(i, c)), std::bit_cast<uint64_t>(f_ref(i, c)))
            << "trial " << trial << " node " << i << " axis " << c;
  }
}

}  // namespace
}  // namespace fish::sim
