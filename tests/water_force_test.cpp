// Tu's face force against hand-computed numbers (sim/src/water_force.cpp), and the mean's
// DivideByCount (fish/sim/types.h) against the division it replaces.

#include "fish/sim/water_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "avx2.h"
#include "fish/sim/face_geometry.h"
#include "fish/sim/state.h"
#include "test_fish.h"

namespace fish::sim {
namespace {

TEST(WaterForce, ZeroWhenTheFaceMovesAwayFromTheWater) {
  const Vec3 area(0, 2, 0);  // area 2, normal +y
  EXPECT_EQ(FaceWaterForce(area, Vec3(1, -0.5, 0), 1.0), Vec3::Zero());
  EXPECT_EQ(FaceWaterForce(area, Vec3(1, 0, 3), 1.0), Vec3::Zero());  // tangential only
}

TEST(WaterForceFace, EqualsTheFormulaWhenMovingIntoTheWater) {
  // A = 2, n = +y, v = (3, 4, 0): |v| = 5, n.v = 4, f = -mu A |v| (n.v) n = -0.5*2*5*4 (0,1,0).
  const Vec3 f = FaceWaterForce(Vec3(0, 2, 0), Vec3(3, 4, 0), 0.5);
  EXPECT_DOUBLE_EQ(f.x(), 0.0);
  EXPECT_DOUBLE_EQ(f.y(), -20.0);
  EXPECT_DOUBLE_EQ(f.z(), 0.0);
}

TEST(WaterForceFace, ZeroViscosityMeansNoWater) {
  EXPECT_EQ(FaceWaterForce(Vec3(0, 2, 0), Vec3(3, 4, 0), 0.0), Vec3::Zero());
}

TEST(WaterForce, KernelSharesEachFaceForceAmongItsDistinctCorners) {
  const FishModel m = testing::DefaultModel();
  FishState s = RestState(m);
  // Move only the +z-side quad of the tail (face 23, corners 20, 17, 21, 22) outward along +z.
  const Face& face = m.faces[23];
  for (int k = 0; k < 4; ++k) s.velocities.row(face.corners[k]) = Eigen::RowVector3d(0, 0, 2);
  WaterParams water;
  water.viscosity = 0.7;
  NodeMatrix f(m.num_nodes(), 3);
  ComputeWaterForces(m, s.positions, s.velocities, water, f);
  const Vec3 area = FaceAreaVector(s.positions, face);
  const Vec3 expected_face = FaceWaterForce(area, Vec3(0, 0, 2), 0.7);
  EXPECT_LT(expected_face.z(), 0);  // pushes back against the motion
  // Neighbouring faces share those corners and see part of the motion, so the total force must
  // be exactly the sum of every face's formula.
  Vec3 expected_total = Vec3::Zero();
  for (const Face& fc : m.faces) {
    const Vec3 v = FaceMean(s.velocities, fc);
    expected_total += FaceWaterForce(FaceAreaVector(s.positions, fc), v, 0.7);
  }
  const Vec3 total = f.colwise().sum().transpose();
  EXPECT_LT((total - expected_total).norm(), 1e-12 * expected_total.norm());
  // A triangle splits its force in three: move the top tail triangle's corners (face 20:
  // 17, 18, 21) into the water along its normal.
  FishState t = RestState(m);
  const Face& tri = m.faces[20];
  ASSERT_EQ(tri.num_corners, 3);
  const Vec3 n = FaceAreaVector(t.positions, tri).normalized();
  for (int k = 0; k < 3; ++k) t.velocities.row(tri.corners[k]) = n.transpose();
  ComputeWaterForces(m, t.positions, t.velocities, water, f);
  const Vec3 tri_force = FaceWaterForce(FaceAreaVector(t.positions, tri), n, 0.7);
  // Node 21's share from face 20 is a third of it; node 21 is also on faces 22 and 23.
  Vec3 node21 = tri_force / 3.0;
  for (int fi : {22, 23}) {
    const Face& fc = m.faces[fi];
    node21 +=
        FaceWaterForce(FaceAreaVector(t.positions, fc), FaceMean(t.velocities, fc), 0.7) / 4.0;
  }
  EXPECT_LT((f.row(21).transpose() - node21).norm(), 1e-12 * tri_force.norm());
}

TEST(WaterForce, UsesVelocityRelativeToTheCurrent) {
  const FishModel m = testing::DefaultModel();
  FishState s = RestState(m);
  WaterParams water;
  water.current = Vec3(0.3, 0.0, -0.2);
  NodeMatrix f_still(m.num_nodes(), 3), f_moving(m.num_nodes(), 3);
  ComputeWaterForces(m, s.positions, s.velocities, water, f_still);
  // A fish drifting with the current feels nothing.
  s.velocities.rowwise() = water.current.transpose();
  ComputeWaterForces(m, s.positions, s.velocities, water, f_moving);
  // (up to the rounding of the corner mean minus the current).
  EXPECT_LT(f_moving.cwiseAbs().maxCoeff(), 1e-30);
  // A fish at rest in a current is pushed along it.
  EXPECT_GT(f_still.colwise().sum().dot(water.current.transpose()), 0);
}

// DivideByCount is v / count to the bit for every count (the power-of-two ones multiply), on
// random values over the whole exponent range, subnormals, zeros of both signs, infinities.
TEST(DivideByCount, IsTheDivisionToTheBit) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-1074, 1023);
  std::vector<double> values = {0.0,
                                -0.0,
                                std::numeric_limits<double>::denorm_min(),
                                -std::numeric_limits<double>::denorm_min(),
                                std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity()};
  for (int k = 0; k < 3000; ++k) values.push_back(std::ldexp(mantissa(rng), exponent(rng)));
  for (int count = 1; count <= 9; ++count) {
    for (size_t k = 0; k + 2 < values.size(); k += 3) {
      const Vec3 v(values[k], values[k + 1], values[k + 2]);
      const Vec3 fast = DivideByCount(v, count);
      const Vec3 divided = v / static_cast<double>(count);
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(std::memcmp(&fast[c], &divided[c], sizeof(double)), 0)
            << v[c] << " / " << count << ": " << fast[c] << " against " << divided[c];
    }
  }
}

// Every component of every node of ComputeWaterForces equal to ComputeWaterForcesReference's, to
// the bit, over random states and currents of the model m.
void ExpectKernelKeepsTheReferenceBits(const FishModel& m) {
  ASSERT_GT(m.faces.size(), 4u);
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    FishState s = RestState(m);
    for (int i = 0; i < m.num_nodes(); ++i)
      for (int c = 0; c < 3; ++c) {
        s.positions(i, c) += 0.05 * unit(rng);
        s.velocities(i, c) = (trial % 5) * unit(rng);
      }
    WaterParams water;
    water.viscosity = 0.1 + 0.02 * trial;
    if (trial % 2 == 1) water.current = Vec3(unit(rng), unit(rng), unit(rng));
    NodeMatrix f(m.num_nodes(), 3), f_ref(m.num_nodes(), 3);
    ComputeWaterForces(m, s.positions, s.velocities, water, f);
    ComputeWaterForcesReference(m, s.positions, s.velocities, water, f_ref);
    for (int i = 0; i < m.num_nodes(); ++i)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(std::memcmp(&f(i, c), &f_ref(i, c), sizeof(double)), 0)
            << "trial " << trial << " node " << i << " axis " << c << ": " << f(i, c) << " against "
            << f_ref(i, c);
  }
}

// ComputeWaterForces (four faces to an AVX2 register where the processor has it) gives the
// scalar reference's bits on every component of every node, over random states and currents
// (the default fish's 24 faces: quads, and triangles in two of the six registers; and the faces
// left over when the count is not a multiple of four).
TEST(WaterForce, KernelKeepsTheReferenceBits) {
  if (!ProcessorHasAvx2()) GTEST_SKIP() << "no AVX2 here: the kernel is its reference";
  // The default fish (24 faces: six full registers), and copies without its last 1, 2 or 3
  // faces, so that the faces left over after the last full register take the scalar path.
  std::vector<FishModel> models(4, testing::DefaultModel());
  for (int drop = 1; drop < 4; ++drop) models[drop].faces.resize(models[drop].faces.size() - drop);
  for (const FishModel& m : models) {
    SCOPED_TRACE(std::to_string(m.faces.size()) + " faces");
    ExpectKernelKeepsTheReferenceBits(m);
  }
}

}  // namespace
}  // namespace fish::sim
