// The step: Tu's system against an independent dense solve, failure detection, no allocation
// (sim/src/step.cpp).

#include "fish/sim/step.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>

#include "fish/sim/metrics.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/unit_force.h"
#include "malloc_counter.h"  // counts every heap allocation of this binary
#include "test_fish.h"

using fish::testing::g_allocations;

namespace fish::sim {
namespace {

// A deformed, moving state reached by swimming from rest.
FishState SwimmingState(const FishModel& m, const StepParams& p, Workspace& ws, int steps) {
  FishState s = RestState(m);
  SineDrive d;
  for (int k = 0; k < steps; ++k) EXPECT_TRUE(Step(m, p, SineDriveCommand(d, s.time), s, ws).ok());
  return s;
}

TEST(Step, SemiImplicitSolvesTusSystemAsWrittenInSectionF) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  Workspace ws(m);
  const FishState s0 = SwimmingState(m, p, ws, 600);
  const MuscleCommand c = SineDriveCommand(SineDrive{}, s0.time);
  // Independent dense form: (M + dt^2 K~) v' = M v + dt (F_water + F_units), x' = x + dt v'.
  const int n = m.num_nodes();
  const double dt = p.dt;
  std::vector<double> rest = NaturalRestLengths(m);
  MuscleRestLengths(m, c, rest);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n, 3);
  for (int i = 0; i < n; ++i) {
    A(i, i) = m.masses[i];
    B.row(i) = m.masses[i] * s0.velocities.row(i);
  }
  for (int u = 0; u < m.num_units(); ++u) {
    const Unit& unit = m.units[u];
    const Vec3 r = s0.positions.row(unit.j) - s0.positions.row(unit.i);
    const Vec3 rd = s0.velocities.row(unit.j) - s0.velocities.row(unit.i);
    const UnitStiffness k = UnitEffectiveStiffness(r, rd, rest[u], unit.stiffness, unit.damping);
    const double kk = k.spring + k.damper;
    A(unit.i, unit.i) += dt * dt * kk;
    A(unit.j, unit.j) += dt * dt * kk;
    A(unit.i, unit.j) -= dt * dt * kk;
    A(unit.j, unit.i) -= dt * dt * kk;
    B.row(unit.i) += dt * kk * r.transpose();
    B.row(unit.j) -= dt * kk * r.transpose();
  }
  NodeMatrix fw(n, 3);
  ComputeWaterForces(m, s0.positions, s0.velocities, p.water, fw);
  B += dt * Eigen::MatrixXd(fw);
  const Eigen::MatrixXd v_expected = A.ldlt().solve(B);

  FishState s = s0;
  ASSERT_TRUE(Step(m, p, c, s, ws).ok());
  EXPECT_LT((Eigen::MatrixXd(s.velocities) - v_expected).cwiseAbs().maxCoeff(),
            1e-12 * v_expected.cwiseAbs().maxCoeff());
  EXPECT_LT((Eigen::MatrixXd(s.positions) - (Eigen::MatrixXd(s0.positions) + dt * v_expected))
                .cwiseAbs()
                .maxCoeff(),
            1e-12 * m.body_length);
  EXPECT_EQ(s.step, s0.step + 1);
  EXPECT_DOUBLE_EQ(s.time, s0.time + dt);
  EXPECT_EQ(s.activation, c);
}

TEST(Step, AllocatesNoHeapMemory) {
  if (!fish::testing::kCountingAllocations) GTEST_SKIP() << "allocations are not counted here";
  // The counter sees Eigen's allocations (through malloc), not only operator new's.
  {
    const long before = g_allocations.load();
    Eigen::VectorXd v = Eigen::VectorXd::Random(100);
    EXPECT_GT(g_allocations.load(), before) << v.sum();
  }
  const FishModel m = testing::DefaultModel();
  for (Integrator integ :
       {Integrator::kSemiImplicit, Integrator::kSymplectic, Integrator::kRosenbrockW})
    for (int variant = 0; variant < 4; ++variant) {
      // tu; lighthill by Woodbury; lighthill by the block-banded solve; taylor.
      StepParams p;
      p.integrator = integ;
      p.water.model = variant == 0   ? WaterModel::kTu
                      : variant == 3 ? WaterModel::kTaylor
                                     : WaterModel::kLighthill;
      p.added_mass_solver = variant == 2 ? AddedMassSolver::kBlockBand : AddedMassSolver::kWoodbury;
      Workspace ws(m);
      FishState s = RestState(m);
      SineDrive d;
      const long before = g_allocations.load();
      for (int k = 0; k < 500; ++k)
        ASSERT_TRUE(Step(m, p, SineDriveCommand(d, s.time), s, ws).ok());
      EXPECT_EQ(g_allocations.load(), before) << IntegratorName(integ) << " " << variant;
      // The same with the pectoral fins on.
      p.fins.enabled = true;
      const long with_fins = g_allocations.load();
      for (int k = 0; k < 500; ++k)
        ASSERT_TRUE(Step(m, p, SineDriveCommand(d, s.time), FinCommand{0.1, -0.1}, s, ws).ok());
      EXPECT_EQ(g_allocations.load(), with_fins) << IntegratorName(integ) << " with fins";
    }
}

TEST(Step, IdenticalInputsGiveBitIdenticalStates) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  Workspace w1(m), w2(m);
  const FishState a = SwimmingState(m, p, w1, 1000);
  const FishState b = SwimmingState(m, p, w2, 1000);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.velocities, b.velocities);
  EXPECT_EQ(StateHash(a), StateHash(b));
  FishState c = a;
  c.positions(5, 1) = std::nextafter(c.positions(5, 1), 1e9);
  EXPECT_NE(StateHash(a), StateHash(c));
}

// Issue 11: the clock is step x dt, not a running sum of dt (which read 0.010000000000000007
// after 40 steps of 0.25 ms and 2000.00000029 after 8e6).
TEST(Step, TimeIsTheStepCountTimesDtWithoutDrift) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  p.dt = 0.00025;
  Workspace ws(m);
  FishState s = RestState(m);
  double summed = 0;  // the old clock, for contrast
  int off = 0, summed_off = 0;
  for (int k = 0; k < 40000; ++k) {
    ASSERT_TRUE(Step(m, p, MuscleCommand{}, s, ws).ok());
    summed += p.dt;
    off += s.time != static_cast<double>(s.step) * p.dt;
    summed_off += summed != static_cast<double>(s.step) * p.dt;
  }
  EXPECT_EQ(off, 0);
  EXPECT_GT(summed_off, 0);  // a running sum does drift: the check above can fail
  EXPECT_EQ(s.time, 10.0);
}

// A state that starts at a nonzero time (t0) keeps t0 + step x dt, and a change of dt (the
// viewer edits it live) continues the clock from where it was.
TEST(Step, TimeContinuesFromANonzeroStartAndAcrossADtChange) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  p.dt = 0.001;
  Workspace ws(m);
  FishState s = RestState(m);
  s.time = 5.0;
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(Step(m, p, MuscleCommand{}, s, ws).ok());
  EXPECT_EQ(s.time, 6.0);
  p.dt = 0.0005;
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(Step(m, p, MuscleCommand{}, s, ws).ok());
  EXPECT_NEAR(s.time, 6.5, 1e-12);
}

TEST(StepFailure, NonFiniteValueNamesTheNodeAndLeavesTheStateUnchanged) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  Workspace ws(m);
  FishState s = RestState(m);
  s.velocities(13, 0) = std::numeric_limits<double>::infinity();
  const FishState before = s;
  for (Integrator integ :
       {Integrator::kSemiImplicit, Integrator::kSymplectic, Integrator::kRosenbrockW}) {
    p.integrator = integ;
    const StepStatus st = Step(m, p, MuscleCommand{}, s, ws);
    EXPECT_FALSE(st.ok());
    EXPECT_TRUE(st.kind == FailureKind::kNonFinite || st.kind == FailureKind::kNotPositiveDefinite);
    EXPECT_GE(st.node, 0);
    EXPECT_NE(st.Describe(m).find("node"), std::string::npos) << st.Describe(m);
    EXPECT_EQ(s.step, 0);
    EXPECT_TRUE(s.positions == before.positions);
  }
}

TEST(StepFailure, OverStretchedUnitIsCaughtTheStepItHappens) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  p.water.viscosity = 0;
  Workspace ws(m);
  FishState s = RestState(m);
  // Fling the top tail tip upward at 1000 length units/s: in one 0.01 s step it moves about 10,
  // stretching the fin's trailing edge (unit 86, 21-22, rest 6) past twice its rest length.
  s.velocities(21, 1) = 1000.0;
  const StepStatus st = Step(m, p, MuscleCommand{}, s, ws);
  ASSERT_EQ(st.kind, FailureKind::kOverStretched);
  EXPECT_GT(st.value, 2.0);
  const Unit& u = m.units[st.unit];
  EXPECT_TRUE(u.i == 21 || u.j == 21);
  EXPECT_EQ(st.step, 0);
  EXPECT_EQ(s.step, 0);
  EXPECT_NE(st.Describe(m).find("unit " + std::to_string(st.unit)), std::string::npos);
  EXPECT_NE(st.Describe(m).find("t = 0 s"), std::string::npos) << st.Describe(m);
}

TEST(StepFailure, OverCompressedUnitIsCaught) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  p.water.viscosity = 0;
  p.integrator = Integrator::kSymplectic;
  Workspace ws(m);
  FishState s = RestState(m);
  // Drive the two tail tips into each other: unit 86 (21-22, rest 6) shrinks below 0.2 x 6.
  s.velocities(21, 1) = -260.0;
  s.velocities(22, 1) = 260.0;
  const StepStatus st = Step(m, p, MuscleCommand{}, s, ws);
  ASSERT_EQ(st.kind, FailureKind::kOverCompressed) << st.Describe(m);
  EXPECT_EQ(st.unit, 86);
}

// The tail fin swung through its last ring like a hinge: the fin's edge mirrored through ring 5's
// plane keeps the length of every unit between them, so only the inside-out check sees it.
TEST(StepFailure, TailFinFoldedThroughItsRingIsCaughtAsInsideOut) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  p.water.viscosity = 0;
  Workspace ws(m);
  FishState s = RestState(m);
  const double ring5_x = s.positions(m.rings.back()[0], 0);
  for (int k : m.tail) s.positions(k, 0) = 2 * ring5_x - s.positions(k, 0);
  const StepStatus st = Step(m, p, MuscleCommand{}, s, ws);
  ASSERT_EQ(st.kind, FailureKind::kInverted) << st.Describe(m);
  EXPECT_EQ(st.station, 1);  // ring 5, the first station after the tail edge
  EXPECT_EQ(st.node, 0);     // the tail edge crossed it
  EXPECT_NEAR(st.value, -1.0, 0.01);
  EXPECT_NE(st.Describe(m).find("the tail fin's edge crossed the plane of ring 5"),
            std::string::npos)
      << st.Describe(m);
}

// A ring pushed forward through the ring ahead of it turns the body inside out there as well.
TEST(StepFailure, RingPushedThroughTheRingAheadIsCaughtAsInsideOut) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  p.water.viscosity = 0;
  // So that the compressed and stretched units do not fail the step first.
  p.limits.min_ratio = 0.0;
  p.limits.max_ratio = 100.0;
  Workspace ws(m);
  FishState s = RestState(m);
  const double ring2_x = s.positions(m.rings[1][0], 0), ring3_x = s.positions(m.rings[2][0], 0);
  for (int k : m.rings[2]) s.positions(k, 0) = ring2_x + 0.25 * (ring2_x - ring3_x);
  const StepStatus st = Step(m, p, MuscleCommand{}, s, ws);
  ASSERT_EQ(st.kind, FailureKind::kInverted) << st.Describe(m);
  EXPECT_LT(st.value, 0);
  EXPECT_NE(st.Describe(m).find("ring 3"), std::string::npos) << st.Describe(m);
}

TEST(StepFailure, ActivationOutsideUnitIntervalIsRejected) {
  const FishModel m = testing::DefaultModel();
  Workspace ws(m);
  FishState s = RestState(m);
  MuscleCommand c;
  c.at(2, Side::kRight) = 1.5;
  const StepStatus st = Step(m, StepParams{}, c, s, ws);
  EXPECT_EQ(st.kind, FailureKind::kBadActivation);
  EXPECT_EQ(st.muscle_group, MuscleCommand::Index(2, Side::kRight));
  EXPECT_NE(st.Describe(m).find("back right"), std::string::npos) << st.Describe(m);
  c.at(2, Side::kRight) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Step(m, StepParams{}, c, s, ws).kind, FailureKind::kBadActivation);
}

TEST(StepParams, ValidationRejectsBadValues) {
  StepParams p;
  EXPECT_FALSE(ValidateStepParams(p).has_value());
  p.dt = 0;
  EXPECT_TRUE(ValidateStepParams(p).has_value());
  p = StepParams{};
  p.water.viscosity = -1;
  EXPECT_TRUE(ValidateStepParams(p).has_value());
  p = StepParams{};
  p.limits.max_ratio = 0.9;
  EXPECT_TRUE(ValidateStepParams(p).has_value());
  EXPECT_EQ(ParseIntegrator("semi-implicit"), Integrator::kSemiImplicit);
  EXPECT_EQ(ParseIntegrator("symplectic"), Integrator::kSymplectic);
  EXPECT_FALSE(ParseIntegrator("rk4").has_value());
}

}  // namespace
}  // namespace fish::sim
