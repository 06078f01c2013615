// Lighthill's reactive force on the backbone (sim/src/reactive_force.cpp) and the step's
// added-mass path.

#include "fish/sim/reactive_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fish/sim/metrics.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"
#include "test_fish.h"

namespace fish::sim {
namespace {

WaterParams Lighthill() {
  WaterParams w;
  w.model = WaterModel::kLighthill;
  return w;
}

struct Reactive {
  FishModel model = testing::DefaultModel();
  ReactiveScratch scratch{model};
  NodeMatrix force = NodeMatrix::Zero(model.num_nodes(), 3);
  std::vector<double> added_mass = std::vector<double>(9 * 23, 0.0);
  void Run(const FishState& s, const WaterParams& w) {
    ComputeReactiveForces(model, s.positions, s.velocities, w, scratch, force, added_mass);
  }
};

TEST(ReactiveForce, BackboneHasSevenStationsWithTheirSpans) {
  const FishModel m = testing::DefaultModel();
  ASSERT_EQ(m.stations.size(), 7u);
  EXPECT_DOUBLE_EQ(m.stations[0].span, 6.0);          // the tail fin's edge
  const double rings[5] = {1.6, 2.0, 4.0, 6.0, 4.0};  // rings 5..1: twice the half-height
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(m.stations[1 + k].span, rings[k], 1e-12);
  EXPECT_EQ(m.stations[6].span, 0.0);  // nose
  // Neutral buoyancy: 107.03 / 343 (section o: 0.312).
  EXPECT_NEAR(ReactiveDensity(m, Lighthill()), 0.312, 0.001);
}

TEST(ReactiveForce, RigidTranslationAlongTheBodyFeelsNoReactiveForce) {
  Reactive r;
  FishState s = RestState(r.model);
  s.velocities.rowwise() = Eigen::RowVector3d(-1.5, 0, 0);
  r.Run(s, Lighthill());
  EXPECT_LT(r.force.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ReactiveForce, HeavingAddedMassIsLateralAndSumsTheStations) {
  Reactive r;
  const FishState s = RestState(r.model);
  r.Run(s, Lighthill());
  // At rest every normal is +z: the added mass acts on lateral (z) motion only, and its total is
  // the exact integral of m(s) = beta (pi/4) rho d(s)^2 along the backbone with the span linear
  // between stations: over a segment of length l between spans a and b, l (a^2 + a b + b^2) / 3.
  double zz = 0, other = 0, lumped = 0, expected = 0;
  for (int i = 0; i < 23; ++i)
    for (int k = 0; k < 9; ++k) (k == 8 ? zz : other) += std::abs(r.added_mass[9 * i + k]);
  const double coeff = 0.5 * 0.25 * std::numbers::pi * ReactiveDensity(r.model, Lighthill());
  const double x[7] = {-26, -22, -20, -15, -10, -5, 0};  // tail edge, rings 5..1, nose
  for (int j = 0; j + 1 < 7; ++j) {
    const double a = r.model.stations[j].span, b = r.model.stations[j + 1].span;
    expected += coeff * (x[j + 1] - x[j]) * (a * a + a * b + b * b) / 3.0;
  }
  for (size_t j = 0; j < r.model.stations.size(); ++j) lumped += r.scratch.lumped[j];
  EXPECT_NEAR(lumped, expected, 1e-12 * expected);
  EXPECT_NEAR(zz, expected, 1e-12 * expected);
  EXPECT_LT(other, 1e-12 * expected);
  // The fin: ring 5 (span 1.6) to the tail edge (span 6) over 4 length units; the edge's half
  // holds 4/2 (d^2 + d D / 2 + D^2 / 12) with d = 6, D = -4.4, not the 36 x 2 of a constant span.
  EXPECT_NEAR(r.scratch.lumped[0], coeff * 2.0 * (36 - 0.5 * 6 * 4.4 + 4.4 * 4.4 / 12), 1e-12);
  // m = beta (pi/4) rho d^2 at the widest ring (d = 6).
  EXPECT_NEAR(r.scratch.m[4],
              0.5 * 0.25 * std::numbers::pi * ReactiveDensity(r.model, Lighthill()) * 36, 1e-12);
}

TEST(ReactiveForce, ATailSweepingSidewaysPushesTheFishForward) {
  Reactive r;
  FishState s = RestState(r.model);
  for (int k : {17, 18, 19, 20, 21, 22}) s.velocities(k, 2) = 0.8;  // last ring and the fin
  r.Run(s, Lighthill());
  const Vec3 total = r.force.colwise().sum().transpose();
  EXPECT_GT(total.x(), 0) << "thrust is forward (+x)";
  // The tail edge's flux: m w^2 / 2 along t (toward the nose), plus what the neighbours add.
  EXPECT_GT(total.x(), 0.1 * 0.5 * r.scratch.m[0] * 0.8 * 0.8);
}

TEST(ReactiveForce, MovingWithTheCurrentIsLikeRestingInStillWater) {
  // Moving with the current is the same as resting in still water.
  Reactive a, b;
  FishState s = RestState(a.model);
  s.velocities.rowwise() = Eigen::RowVector3d(0.2, 0.1, 0.3);
  WaterParams w = Lighthill();
  w.current = Vec3(0.2, 0.1, 0.3);
  a.Run(s, w);
  b.Run(RestState(b.model), Lighthill());
  EXPECT_LT((a.force - b.force).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ReactiveStep, BothIntegratorsSwimAndAgreeAtSmallDt) {
  FishDef def = DefaultFishDef();
  def.time_scale = 40;
  const FishModel m = BuildModel(def).value();
  SineDrive drive;
  drive.frequency_hz = 2.0;
  drive.phase_lag_rad = 0.6 * std::numbers::pi;
  drive.ramp_s = 0.5;
  FishState end[2];
  for (int k = 0; k < 2; ++k) {
    StepParams p;
    p.dt = 1e-4;
    p.integrator = k == 0 ? Integrator::kSemiImplicit : Integrator::kSymplectic;
    p.water = Lighthill();
    p.water.viscosity = 0.1;
    Workspace ws(m);
    FishState s = RestState(m);
    for (int n = 0; n < 20000; ++n)
      ASSERT_TRUE(Step(m, p, SineDriveCommand(drive, s.time), s, ws).ok());
    end[k] = s;
  }
  const double moved = (CenterOfMass(m, end[0]) - CenterOfMass(m, RestState(m))).norm();
  EXPECT_GT(moved, 0.3 * m.body_length) << "it swims";
  EXPECT_LT((end[0].positions - end[1].positions).rowwise().norm().maxCoeff(),
            1e-3 * m.body_length);
}

}  // namespace
}  // namespace fish::sim
