// Measurements of a state and their sign conventions (sim/src/metrics.cpp).

#include "fish/sim/metrics.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "test_fish.h"

namespace fish::sim {
namespace {

// The rest fish rotated rigidly by R about its nose and moved by t, with velocity w x r + u.
FishState Transformed(const FishModel& m, const Eigen::Matrix3d& R, const Vec3& t) {
  FishState s = RestState(m);
  for (int i = 0; i < m.num_nodes(); ++i)
    s.positions.row(i) = (R * m.rest_positions[i] + t).transpose();
  return s;
}

Eigen::Matrix3d Rot(double angle, const Vec3& axis) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

TEST(Metrics, RestFishFacesPlusXUprightAndLevel) {
  const FishModel m = testing::DefaultModel();
  const FishState s = RestState(m);
  const BodyFrame f = ComputeBodyFrame(m, s);
  EXPECT_NEAR((f.forward - Vec3::UnitX()).norm(), 0, 1e-15);
  EXPECT_NEAR((f.up - Vec3::UnitY()).norm(), 0, 1e-15);
  EXPECT_NEAR((f.right - Vec3::UnitZ()).norm(), 0, 1e-15);
  const Attitude a = ComputeAttitude(f);
  EXPECT_EQ(a.yaw, 0);
  EXPECT_EQ(a.pitch, 0);
  EXPECT_EQ(a.roll, 0);
  EXPECT_NEAR(TailLateralOffset(m, s), 0, 1e-15);
}

TEST(Metrics, TurningToTheFishsLeftIsPositiveYaw) {
  const FishModel m = testing::DefaultModel();
  // Rotating +0.6 rad about +y swings the nose toward -z, the fish's left.
  const FishState s = Transformed(m, Rot(0.6, Vec3::UnitY()), Vec3(1, 2, 3));
  const BodyFrame f = ComputeBodyFrame(m, s);
  EXPECT_LT(f.forward.z(), 0);
  EXPECT_NEAR(ComputeAttitude(f).yaw, 0.6, 1e-12);
  EXPECT_NEAR(
      ComputeAttitude(ComputeBodyFrame(m, Transformed(m, Rot(-2.0, Vec3::UnitY()), Vec3::Zero())))
          .yaw,
      -2.0, 1e-12);
}

TEST(Metrics, PitchIsNoseUpAndRollIsRightSideDown) {
  const FishModel m = testing::DefaultModel();
  // Nose up: rotate about +z (right) by +0.3 takes +x toward +y.
  const Attitude p =
      ComputeAttitude(ComputeBodyFrame(m, Transformed(m, Rot(0.3, Vec3::UnitZ()), Vec3::Zero())));
  EXPECT_NEAR(p.pitch, 0.3, 1e-12);
  EXPECT_NEAR(p.yaw, 0, 1e-12);
  EXPECT_NEAR(p.roll, 0, 1e-12);
  // Roll about +x (forward) by +0.4 takes up toward +z: the right side goes down.
  const FishState r = Transformed(m, Rot(0.4, Vec3::UnitX()), Vec3::Zero());
  const Attitude a = ComputeAttitude(ComputeBodyFrame(m, r));
  EXPECT_NEAR(a.roll, 0.4, 1e-12);
  EXPECT_LT(ComputeBodyFrame(m, r).right.y(), 0);
  // Combined yaw, pitch, roll (applied roll first, then pitch, then yaw) are recovered.
  const Eigen::Matrix3d R =
      Rot(1.1, Vec3::UnitY()) * Rot(-0.2, Vec3::UnitZ()) * Rot(0.5, Vec3::UnitX());
  const Attitude c = ComputeAttitude(ComputeBodyFrame(m, Transformed(m, R, Vec3::Zero())));
  EXPECT_NEAR(c.yaw, 1.1, 1e-12);
  EXPECT_NEAR(c.pitch, -0.2, 1e-12);
  EXPECT_NEAR(c.roll, 0.5, 1e-12);
}

TEST(Metrics, BodyFrameAngularVelocityOfARigidRotationIsItsOmega) {
  const FishModel m = testing::DefaultModel();
  // A rotated, moved fish spinning rigidly about an arbitrary point, plus a drift.
  FishState s = Transformed(m, Rot(0.7, Vec3(0.3, 1, -0.4)), Vec3(2, -1, 5));
  const Vec3 omega(0.4, -1.3, 2.1), pivot(1, 1, 1), drift(3, 0, -2);
  for (int i = 0; i < m.num_nodes(); ++i) {
    const Vec3 r = s.positions.row(i).transpose() - pivot;
    s.velocities.row(i) = (omega.cross(r) + drift).transpose();
  }
  const BodyFrame f = ComputeBodyFrame(m, s);
  EXPECT_NEAR((BodyFrameAngularVelocity(m, s, f) - omega).norm(), 0, 1e-12);
}

TEST(Metrics, TailOffsetIsPositiveToTheRight) {
  const FishModel m = testing::DefaultModel();
  FishState s = RestState(m);
  for (int k : m.tail) s.positions(k, 2) += 1.5;  // tail fin moved to +z
  EXPECT_NEAR(TailLateralOffset(m, s), 1.5, 1e-12);
  EXPECT_NEAR((TailTip(m, s) - Vec3(-26, 0, 1.5)).norm(), 0, 1e-12);
}

TEST(Metrics, MassWeightedSumsMatchHandComputation) {
  const FishModel m = testing::DefaultModel();
  FishState s = RestState(m);
  // By symmetry the rest centre of mass lies on the x axis.
  const Vec3 c = CenterOfMass(m, s);
  EXPECT_NEAR(c.y(), 0, 1e-12);
  EXPECT_NEAR(c.z(), 0, 1e-12);
  double mx = 0;
  for (int i = 0; i < m.num_nodes(); ++i) mx += m.masses[i] * m.rest_positions[i].x();
  EXPECT_NEAR(c.x(), mx / 107.03, 1e-12);
  // Uniform velocity u: momentum M u, kinetic energy M |u|^2 / 2, L = M c x u.
  const Vec3 u(0.5, -1, 2);
  s.velocities.rowwise() = u.transpose();
  EXPECT_NEAR((LinearMomentum(m, s) - 107.03 * u).norm(), 0, 1e-10);
  EXPECT_NEAR((CenterOfMassVelocity(m, s) - u).norm(), 0, 1e-12);
  EXPECT_NEAR(KineticEnergy(m, s), 0.5 * 107.03 * u.squaredNorm(), 1e-10);
  EXPECT_NEAR((AngularMomentum(m, s) - 107.03 * c.cross(u)).norm(), 0, 1e-9);
  EXPECT_EQ(ElasticEnergy(m, s, NaturalRestLengths(m)), 0.0);
}

}  // namespace
}  // namespace fish::sim
