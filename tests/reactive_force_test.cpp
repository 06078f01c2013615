// Lighthill's reactive force on the backbone (sim/src/reactive_force.cpp) and the step's
// added-mass path.

#include "fish/sim/reactive_force.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "fish/sim/gait.h"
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
  void Run(const FishState& s, const WaterParams& w) {
    ComputeReactiveForces(model, s.positions, s.velocities, w, scratch, force);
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
  // A heave at unit speed carries momentum A v of that total, all along z.
  double lumped = 0, expected = 0;
  NodeMatrix heave = NodeMatrix::Zero(23, 3), momentum = NodeMatrix::Zero(23, 3);
  heave.col(2).setOnes();
  AddAddedMassProduct(r.model, r.scratch, heave, 1.0, momentum);
  const double zz = momentum.col(2).sum();
  const double other = momentum.leftCols(2).cwiseAbs().sum();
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

// A body heaving sideways at V while it stretches uniformly along its length at rate alpha: the
// normals do not turn, so the whole reactive force is the momentum flux leaving at the tail edge
// plus -d/dt of the water's lateral momentum, sum_K M_K V n, whose M_K grow at alpha M_K as the
// segments lengthen (the dm/dt term).
TEST(ReactiveForce, StretchingSectionsChangeTheWatersMomentumByTheirAddedMassRate) {
  Reactive r;
  FishState s = RestState(r.model);
  const double v_side = 3.0, alpha = 0.5;  // length units / s; 1 / s
  const double x0 = s.positions(r.model.nose, 0);
  for (int i = 0; i < r.model.num_nodes(); ++i) {
    s.velocities(i, 0) = alpha * (s.positions(i, 0) - x0);
    s.velocities(i, 2) = v_side;
  }
  r.Run(s, Lighthill());
  Vec3 total = Vec3::Zero();
  for (int i = 0; i < r.model.num_nodes(); ++i) total += r.force.row(i).transpose();
  double lumped = 0;
  for (double m : r.scratch.lumped) lumped += m;
  const Vec3 n = r.scratch.n[0];
  ASSERT_NEAR(std::abs(n.z()), 1.0, 1e-12);
  const Vec3 expected = -r.scratch.q[0] - alpha * lumped * (n.dot(Vec3(0, 0, v_side))) * n;
  EXPECT_LT((total - expected).norm(), 1e-9 * expected.norm()) << total.transpose();
  // The dm/dt part is not small here: without it the force would be the flux alone.
  EXPECT_GT((total + r.scratch.q[0]).norm(), 0.1 * expected.norm());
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

TEST(ReactiveForce, AStationFoldedOntoItsNeighbourGetsNoForceInsteadOfNaN) {
  // Ring 5's nodes moved onto the tail edge's centre: the tail station's tangent has zero
  // length (qn = 0), which divided before the guard.
  Reactive r;
  FishState s = RestState(r.model);
  s.velocities.col(2).setConstant(0.3);
  Vec3 edge = Vec3::Zero();
  for (int k : r.model.stations[0].nodes) edge += s.positions.row(k).transpose();
  edge /= static_cast<double>(r.model.stations[0].nodes.size());
  for (int k : r.model.stations[1].nodes) s.positions.row(k) = edge.transpose();
  r.Run(s, Lighthill());
  EXPECT_TRUE(r.force.allFinite());
  EXPECT_EQ(r.scratch.n[0], Vec3::Zero());
  EXPECT_EQ(r.scratch.w[0], 0.0);
  // The unfolded stations still feel the heave.
  EXPECT_GT(r.force.cwiseAbs().maxCoeff(), 0.0);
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

TEST(ReactiveStep, WaterOffConservesCentreOfMassAndMomentum) {
  // The lighthill path (Woodbury solve, reactive kernel) with no face drag and no added mass
  // (beta 0): only internal forces act, so the centre of mass stays put and the momentum stays
  // zero, as with Tu's law (physics_test), for 10 s of a three-segment drive.
  FishDef def = DefaultFishDef();
  def.time_scale = 40;
  const FishModel m = BuildModel(def).value();
  SineDrive drive;
  drive.frequency_hz = 2.0;
  drive.front_depth = 0.5;
  drive.ramp_s = 0.5;
  for (Integrator integrator : {Integrator::kSemiImplicit, Integrator::kSymplectic}) {
    StepParams p;
    p.dt = 2e-4;
    p.integrator = integrator;
    p.water = Lighthill();
    p.water.viscosity = 0.0;
    p.water.added_mass_beta = 0.0;
    Workspace ws(m);
    FishState s = RestState(m);
    const Vec3 com0 = CenterOfMass(m, s);
    double worst_com = 0, worst_momentum = 0, scale = 0;
    while (s.time < 10.0) {
      ASSERT_TRUE(Step(m, p, SineDriveCommand(drive, s.time), s, ws).ok());
      worst_com = std::max(worst_com, (CenterOfMass(m, s) - com0).norm());
      worst_momentum = std::max(worst_momentum, LinearMomentum(m, s).norm());
      double nodes = 0;  // sum of |m v|: what the momentum is small against
      for (int i = 0; i < m.num_nodes(); ++i)
        nodes += m.masses[static_cast<size_t>(i)] * s.velocities.row(i).norm();
      scale = std::max(scale, nodes);
    }
    EXPECT_LT(worst_com, 1e-9 * m.body_length) << IntegratorName(integrator);
    EXPECT_LT(worst_momentum, 1e-11 * scale) << IntegratorName(integrator);
    EXPECT_GT(scale, 0.0);
  }
}

// The centre of mass and the tail's lateral offset over a drive, sampled every `every` steps.
struct SwimRecord {
  std::vector<double> t, tail;
  std::vector<Vec3> com;
};
SwimRecord Swim(double time_scale, double frequency_hz, double dt, double duration, int every) {
  FishDef def = DefaultFishDef();
  def.time_scale = time_scale;
  const FishModel m = BuildModel(def).value();
  SineDrive drive;
  drive.frequency_hz = frequency_hz;
  drive.phase_lag_rad = 0.6 * std::numbers::pi;
  drive.ramp_s = 1.0 / frequency_hz;
  StepParams p;
  p.dt = dt;
  p.water = Lighthill();
  p.water.viscosity = 0.02;
  Workspace ws(m);
  FishState s = RestState(m);
  SwimRecord r;
  for (std::int64_t n = 1; s.time < duration - 0.5 * dt; ++n) {
    EXPECT_TRUE(Step(m, p, SineDriveCommand(drive, s.time), s, ws).ok());
    if (n % every == 0) {
      r.t.push_back(s.time);
      r.tail.push_back(TailLateralOffset(m, s) / m.body_length);
      r.com.push_back(CenterOfMass(m, s) / m.body_length);
    }
  }
  return r;
}

TEST(ReactiveStep, TimeScalingGivesTheSameStrideAndStrouhal) {
  // Stiffness x s^2, damping x s (fish.time_scale), drive frequency x s and dt / s: every force
  // of the model (springs, dampers, Tu's v^2 drag, the added mass's m a and m w^2 terms) scales
  // as s^2, so the fish moves the same way s times faster: the same path at times t / s, hence
  // the same stride (body lengths per beat) and Strouhal number.
  const SwimRecord a = Swim(40, 1.5, 2e-4, 6.0, 10);
  const SwimRecord b = Swim(80, 3.0, 1e-4, 3.0, 10);
  ASSERT_EQ(a.t.size(), b.t.size());
  double worst = 0;
  for (size_t k = 0; k < a.t.size(); ++k) {
    EXPECT_NEAR(b.t[k], a.t[k] / 2, 1e-12);
    worst = std::max(worst, (a.com[k] - b.com[k]).norm());
  }
  EXPECT_LT(worst, 1e-9);  // body lengths
  // Stride and Strouhal over the second half of each run.
  auto figures = [](const SwimRecord& r) {
    const size_t h = r.t.size() / 2;
    const std::vector<double> t(r.t.begin() + static_cast<std::ptrdiff_t>(h), r.t.end());
    const std::vector<double> x(r.tail.begin() + static_cast<std::ptrdiff_t>(h), r.tail.end());
    const Oscillation o = MeasureOscillation(t, x);
    const Vec3 d = r.com.back() - r.com[h];
    const double speed = std::hypot(d.x(), d.z()) / (t.back() - t.front());  // BL/s
    return std::array<double, 2>{speed / o.frequency_hz, o.frequency_hz * o.peak_to_peak / speed};
  };
  const auto fa = figures(a), fb = figures(b);
  RecordProperty("stride", std::to_string(fa[0]));
  RecordProperty("strouhal", std::to_string(fa[1]));
  EXPECT_GT(fa[0], 0.2);  // it swims
  EXPECT_NEAR(fb[0], fa[0], 1e-6 * fa[0]);
  EXPECT_NEAR(fb[1], fa[1], 1e-6 * fa[1]);
}

}  // namespace
}  // namespace fish::sim
