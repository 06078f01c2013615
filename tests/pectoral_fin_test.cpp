// The pectoral-fin kernel (docs/model.md section g) against hand-computed cases.

#include "fish/sim/pectoral_fin.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "fish/sim/state.h"
#include "fish/sim/step.h"
#include "test_fish.h"

namespace fish::sim {
namespace {

constexpr double kPi = std::numbers::pi;

void ExpectNear(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << a.transpose() << " vs " << b.transpose();
}

TEST(FinGeometry, AtRestTheSpanIsLateralTheNormalUpAndTheRootsOnRingOnesSides) {
  const FishModel m = testing::DefaultModel();
  const FinGeometry g = ComputeFinGeometry(m, RestState(m).positions);
  ExpectNear(g.lateral, Vec3::UnitZ(), 1e-12);
  ExpectNear(g.up, Vec3::UnitY(), 1e-12);
  ExpectNear(g.forward, Vec3::UnitX(), 1e-12);
  // Ring order top-right, top-left, bottom-left, bottom-right; left is -z.
  const RingDef& r = m.rings[0];
  EXPECT_EQ(g.left_nodes[0], r[1]);
  EXPECT_EQ(g.left_nodes[1], r[2]);
  EXPECT_EQ(g.right_nodes[0], r[0]);
  EXPECT_EQ(g.right_nodes[1], r[3]);
  for (int k : {r[1], r[2]}) EXPECT_LT(m.rest_positions[k].z(), 0.0);
  for (int k : {r[0], r[3]}) EXPECT_GT(m.rest_positions[k].z(), 0.0);
}

TEST(FinNormal, PositiveAngleRaisesTheLeadingEdge) {
  const FishModel m = testing::DefaultModel();
  const FinGeometry g = ComputeFinGeometry(m, RestState(m).positions);
  // 30 degrees: n = cos 30 y - sin 30 x, the normal tilted back, the plate's front end up.
  ExpectNear(FinNormal(g, kPi / 6), Vec3(-0.5, std::sqrt(3.0) / 2, 0), 1e-12);
  ExpectNear(FinNormal(g, 0), Vec3::UnitY(), 1e-12);
}

TEST(FinForce, NoForceEdgeOn) {
  // Level fin (n = y) moving forward or sideways: edge-on, no force.
  EXPECT_EQ(FinForce(Vec3::UnitY(), Vec3(3, 0, 0), 30, 6.76), Vec3::Zero());
  EXPECT_EQ(FinForce(Vec3::UnitY(), Vec3(0, 0, -2), 30, 6.76), Vec3::Zero());
}

TEST(FinForce, ForceIsAlongTheNormalAndAsHandComputed) {
  // k = 2, A = 3, n = (-0.6, 0.8, 0), v = (5, 0, 0): n . v = -3, f = -2 * 3 * (-3) n = 18 n.
  const Vec3 n(-0.6, 0.8, 0);
  ExpectNear(FinForce(n, Vec3(5, 0, 0), 2, 3), Vec3(-10.8, 14.4, 0), 1e-12);
  // Falling level fin: v = (0, -4, 0), f = -2 * 3 * (-4) y = +24 y (opposes the motion).
  ExpectNear(FinForce(Vec3::UnitY(), Vec3(0, -4, 0), 2, 3), Vec3(0, 24, 0), 1e-12);
}

TEST(FinForce, BothSidesAreWetted) {
  // Unlike a face, a plate pushes back whichever side meets the water: v and -v give opposite
  // forces, neither zero.
  const Vec3 n(-0.6, 0.8, 0), v(1, 2, 3);
  const Vec3 f = FinForce(n, v, 2, 3);
  EXPECT_GT(f.norm(), 0);
  ExpectNear(FinForce(n, -v, 2, 3), -f, 1e-12);
}

TEST(FinForces, HalfOfEachFinGoesToEachRootNodeAndTheCurrentIsSubtracted) {
  const FishModel m = testing::DefaultModel();
  FishState s = RestState(m);
  // The fish swims at 10 length units/s along x in a current of (0, 0, 1) and the whole body
  // sinks at 2: relative velocity (10, -2, -1).
  for (int i = 0; i < m.num_nodes(); ++i) s.velocities.row(i) = Vec3(10, -2, 0).transpose();
  const Vec3 current(0, 0, 1);
  PectoralFinParams p;
  p.enabled = true;
  p.coefficient = 4;
  const double area = p.area_bl2 * m.body_length * m.body_length;  // 0.01 x 26^2 = 6.76
  const FinCommand cmd{0.3, -0.2};
  NodeMatrix f = NodeMatrix::Constant(m.num_nodes(), 3, 7.0);  // overwritten whole
  ComputeFinForces(m, s.positions, s.velocities, current, p, cmd, f);
  const Vec3 v(10, -2, -1);
  auto fin = [&](double phi) {
    const Vec3 n(-std::sin(phi), std::cos(phi), 0);
    return Vec3(-4 * area * n.dot(v) * n);
  };
  const Vec3 left = fin(0.3), right = fin(-0.2);
  const FinGeometry g = ComputeFinGeometry(m, s.positions);
  Vec3 total = Vec3::Zero();
  for (int i = 0; i < m.num_nodes(); ++i) {
    const Vec3 fi = f.row(i).transpose();
    total += fi;
    if (i == g.left_nodes[0] || i == g.left_nodes[1])
      ExpectNear(fi, 0.5 * left, 1e-9);
    else if (i == g.right_nodes[0] || i == g.right_nodes[1])
      ExpectNear(fi, 0.5 * right, 1e-9);
    else
      EXPECT_EQ(fi, Vec3::Zero()) << "node " << i;
  }
  ExpectNear(total, left + right, 1e-9);
  // At +0.3 rad moving forward the left fin lifts (and drags): f . y > 0, f . x < 0.
  EXPECT_GT(left.y(), 0);
  EXPECT_LT(left.x(), 0);
}

TEST(FinForces, FinsOffLeaveStepBitIdenticalWhateverTheCommand) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  p.water.model = WaterModel::kLighthill;
  p.dt = 0.001;
  FishState a = RestState(m), b = RestState(m);
  for (int i = 0; i < m.num_nodes(); ++i) {
    a.velocities.row(i) = Vec3(1, 0.1 * i, -0.05 * i).transpose();
    b.velocities.row(i) = a.velocities.row(i);
  }
  Workspace wa(m), wb(m);
  MuscleCommand c;
  c.at(1, Side::kLeft) = 0.5;
  for (int k = 0; k < 50; ++k) {
    ASSERT_TRUE(Step(m, p, c, a, wa).ok());
    ASSERT_TRUE(Step(m, p, c, FinCommand{0.7, -0.7}, b, wb).ok());
  }
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.velocities, b.velocities);
}

TEST(FinForces, FinsOnActInStepThroughTheWaterForce) {
  const FishModel m = testing::DefaultModel();
  StepParams p;
  p.water.model = WaterModel::kLighthill;
  p.fins.enabled = true;
  p.dt = 0.001;
  FishState s = RestState(m);
  for (int i = 0; i < m.num_nodes(); ++i) s.velocities.row(i) = Vec3(5, 0, 0).transpose();
  Workspace ws(m);
  ASSERT_TRUE(Step(m, p, MuscleCommand{}, FinCommand{0.2, 0.2}, s, ws).ok());
  // Both fins up: an upward fin force on ring 1, recorded in fin_force.
  EXPECT_GT(ws.fin_force.col(1).sum(), 0);
  EXPECT_EQ(ws.fin_force.row(m.nose), NodeMatrix::Zero(1, 3));
}

}  // namespace
}  // namespace fish::sim
