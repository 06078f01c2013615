// Physical properties of the stepped fish, for both integrators (docs/architecture.md section 7).

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fish/sim/metrics.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/step.h"
#include "test_fish.h"

namespace fish::sim {
namespace {

class Physics : public ::testing::TestWithParam<Integrator> {
 protected:
  StepParams Params(double viscosity) const {
    StepParams p;
    p.integrator = GetParam();
    p.water.viscosity = viscosity;
    return p;
  }
  const FishModel model_ = testing::DefaultModel();
};

// A drive that uses all three segments with different phases, so nothing is symmetric.
SineDrive FullDrive() {
  SineDrive d;
  d.front_depth = 0.6;
  d.depth = 1.0;
  d.frequency_hz = 0.3;
  return d;
}

// Steps `seconds` under the drive, calling check(state) after every step.
template <typename Check>
void Simulate(const FishModel& m, const StepParams& p, const SineDrive& d, double seconds,
              FishState& s, Check&& check) {
  Workspace ws(m);
  const auto steps = static_cast<int>(std::llround(seconds / p.dt));
  for (int k = 0; k < steps; ++k) {
    const StepStatus st = Step(m, p, SineDriveCommand(d, s.time), s, ws);
    ASSERT_TRUE(st.ok()) << st.Describe(m);
    check(s);
  }
}

TEST_P(Physics, WithoutWaterMusclesLeaveTheCentreOfMassAndMomentumUnchanged) {
  FishState s = RestState(model_);
  const Vec3 com0 = CenterOfMass(model_, s);
  double max_drift = 0, max_momentum = 0, max_node_momentum = 0;
  // In a vacuum nothing limits the flailing: the peduncle folds past a right angle at about
  // 8.4 s (ring 5 across ring 4's plane), which the step would refuse; momentum does not care.
  StepParams p = Params(0.0);
  p.limits.refuse_inside_out = false;
  Simulate(model_, p, FullDrive(), 10.0, s, [&](const FishState& st) {
    max_drift = std::max(max_drift, (CenterOfMass(model_, st) - com0).norm() / model_.body_length);
    max_momentum = std::max(max_momentum, LinearMomentum(model_, st).norm());
    for (int i = 0; i < model_.num_nodes(); ++i)
      max_node_momentum =
          std::max(max_node_momentum, model_.masses[i] * st.velocities.row(i).norm());
  });
  EXPECT_LT(max_drift, 1e-9);
  // The body really moves: nodes carry momentum, but it sums to zero.
  EXPECT_GT(max_node_momentum, 1.0);
  EXPECT_LT(max_momentum, 1e-11 * max_node_momentum);
}

TEST_P(Physics, FishAtRestWithRelaxedMusclesStaysExactlyAtRest) {
  const FishState rest = RestState(model_);
  FishState s = rest;
  Workspace ws(model_);
  for (int k = 0; k < 2000; ++k)
    ASSERT_TRUE(Step(model_, Params(1.0), MuscleCommand{}, s, ws).ok());
  EXPECT_TRUE(s.positions == rest.positions);
  EXPECT_TRUE(s.velocities == rest.velocities);
}

// Total energy E = 1/2 sum m |v|^2 + 1/2 sum c (|r| - l)^2 of a deformed, kicked fish released
// with relaxed muscles. Both schemes take the unit forces explicitly, so the energy sampled at
// whole steps oscillates by O(omega dt) within a step: at the default dt (omega dt ~ 0.3 at the
// light tail nodes) it rises by up to 0.3 % in single steps while falling overall. Two exact
// statements are tested instead: at dt = 1 ms the sampled energy never increases, and at the
// default dt the step-consistent energy E_n = 1/2 sum m v_n . v_{n+1} + V(x_n) (the energy that
// the leapfrog/symplectic-Euler family conserves exactly for linear springs) never increases.
TEST_P(Physics, WithoutMusclesTotalEnergyNeverIncreases) {
  for (double dt : {1e-3, StepParams{}.dt}) {
    for (double viscosity : {0.0, 1.0}) {
      FishState s = RestState(model_);
      // Deform the body (bend the tail, squash the head) and release it with a kick.
      for (int i = 13; i < model_.num_nodes(); ++i) s.positions(i, 2) += 0.05 * (i - 12);
      s.positions(0, 0) -= 0.5;
      s.velocities(21, 1) = 0.5;
      const std::vector<double> rest = NaturalRestLengths(model_);
      const bool staggered = dt == StepParams{}.dt;
      StepParams p = Params(viscosity);
      p.dt = dt;
      Workspace ws(model_);
      const double e0 = KineticEnergy(model_, s) + ElasticEnergy(model_, s, rest);
      double prev = staggered ? -1 : e0, last = e0;
      int increases = 0;
      for (int k = 0; k < static_cast<int>(std::llround(10.0 / dt)); ++k) {
        const FishState old = s;
        ASSERT_TRUE(Step(model_, p, MuscleCommand{}, s, ws).ok());
        double e;
        if (staggered) {
          double kinetic = 0;
          for (int i = 0; i < model_.num_nodes(); ++i)
            kinetic += model_.masses[i] * old.velocities.row(i).dot(s.velocities.row(i));
          e = 0.5 * kinetic + ElasticEnergy(model_, old, rest);
        } else {
          e = KineticEnergy(model_, s) + ElasticEnergy(model_, s, rest);
        }
        if (prev >= 0 && e > prev) ++increases;
        prev = e;
        last = KineticEnergy(model_, s) + ElasticEnergy(model_, s, rest);
      }
      EXPECT_EQ(increases, 0) << "dt " << dt << " viscosity " << viscosity;
      EXPECT_LT(last, 0.5 * e0) << "the dampers and the water dissipate";
    }
  }
}

// Mirror image z -> -z: node b <-> b+1 and b+2 <-> b+3 in every ring; nose and tail fixed.
int MirrorNode(const FishModel& m, int i) {
  for (const RingDef& r : m.rings)
    for (int a = 0; a < 4; ++a)
      if (r[a] == i) return r[a ^ 1];
  return i;
}

TEST_P(Physics, MirrorImageActivationsGiveMirrorImageTrajectories) {
  const StepParams p = Params(1.0);
  const SineDrive d = FullDrive();
  FishState a = RestState(model_), b = RestState(model_);
  Workspace wa(model_), wb(model_);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    const MuscleCommand c = SineDriveCommand(d, a.time);
    ASSERT_TRUE(Step(model_, p, c, a, wa).ok());
    ASSERT_TRUE(Step(model_, p, c.Mirrored(), b, wb).ok());
    for (int i = 0; i < model_.num_nodes(); ++i) {
      const int j = MirrorNode(model_, i);
      const Vec3 pa = a.positions.row(i), pb = b.positions.row(j);
      worst = std::max(worst, (pa - Vec3(pb.x(), pb.y(), -pb.z())).norm());
    }
  }
  EXPECT_LT(worst / model_.body_length, 1e-9);
  // And the motion is not trivially symmetric: the tail really swings.
  EXPECT_GT(std::abs(TailLateralOffset(model_, a)), 1e-3 * model_.body_length);
}

TEST_P(Physics, TheFishSwimsForwardWithALaggingBackSegment) {
  FishState s = RestState(model_);
  const Vec3 com0 = CenterOfMass(model_, s);
  Simulate(model_, Params(1.0), SineDrive{}, 20.0, s, [](const FishState&) {});
  const Vec3 d = CenterOfMass(model_, s) - com0;
  EXPECT_GT(d.x(), 0.1 * model_.body_length);
  EXPECT_LT(std::abs(d.z()), 0.2 * d.x());
}

TEST_P(Physics, HalvingDtChangesTheDistanceSwumIn10sByUnderOnePercent) {
  auto distance = [&](double dt) {
    StepParams p = Params(1.0);
    p.dt = dt;
    FishState s = RestState(model_);
    const Vec3 com0 = CenterOfMass(model_, s);
    Simulate(model_, p, SineDrive{}, 10.0, s, [](const FishState&) {});
    return (CenterOfMass(model_, s) - com0).norm();
  };
  const double coarse = distance(StepParams{}.dt), fine = distance(StepParams{}.dt / 2);
  EXPECT_GT(fine, 0.01 * model_.body_length);
  EXPECT_LT(std::abs(coarse - fine) / fine, 0.01) << "coarse " << coarse << " fine " << fine;
}

TEST_P(Physics, RunsSixtySecondsAtTheDefaultDtWithoutFailure) {
  FishState s = RestState(model_);
  Simulate(model_, Params(1.0), FullDrive(), 60.0, s, [](const FishState&) {});
  EXPECT_NEAR(s.time, 60.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(BothIntegrators, Physics,
                         ::testing::Values(Integrator::kSemiImplicit, Integrator::kSymplectic),
                         [](const ::testing::TestParamInfo<Integrator>& param_info) {
                           return param_info.param == Integrator::kSemiImplicit ? "SemiImplicit"
                                                                                : "Symplectic";
                         });

TEST(PhysicsSymplectic, ConservesAngularMomentumWithoutWater) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  p.integrator = Integrator::kSymplectic;
  p.water.viscosity = 0;
  FishState s = RestState(m);
  // Spin the fish about the vertical through its centre of mass while the muscles work.
  const Vec3 com = CenterOfMass(m, s), omega(0.05, 0.2, -0.03);
  for (int i = 0; i < m.num_nodes(); ++i)
    s.velocities.row(i) = omega.cross(Vec3(s.positions.row(i).transpose()) - com).transpose();
  const Vec3 l0 = AngularMomentum(m, s);
  double worst = 0;
  Simulate(m, p, FullDrive(), 10.0, s, [&](const FishState& st) {
    worst = std::max(worst, (AngularMomentum(m, st) - l0).norm());
  });
  EXPECT_GT(l0.norm(), 10.0);
  EXPECT_LT(worst, 1e-11 * l0.norm());
}

TEST(PhysicsIntegrators, AgreeAtSmallDt) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  p.dt = 1e-4;
  FishState a = RestState(m), b = RestState(m);
  Simulate(m, p, FullDrive(), 10.0, a, [](const FishState&) {});
  p.integrator = Integrator::kSymplectic;
  Simulate(m, p, FullDrive(), 10.0, b, [](const FishState&) {});
  const double diff = (a.positions - b.positions).rowwise().norm().maxCoeff();
  const double moved = (a.positions.row(0) - RestState(m).positions.row(0)).norm();
  EXPECT_GT(moved, 0.05 * m.body_length);
  EXPECT_LT(diff, 1e-4 * m.body_length) << "max node distance " << diff;
}

}  // namespace
}  // namespace fish::sim
