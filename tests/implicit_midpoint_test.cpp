// The implicit-midpoint integrator (Integrator::kImplicitMidpoint; sim/src/implicit_midpoint.cpp,
// sim/src/midpoint_unit.cpp): its unit kernel against finite differences, its name, and its
// accuracy at a large dt against the converged small-dt reference of Tu's scheme.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cruise_swim.h"
#include "fish/sim/metrics.h"
#include "fish/sim/midpoint_unit.h"
#include "fish/sim/step.h"

namespace fish::sim {
namespace {

// The spring's force on node i, c (|r| - l) r / |r|.
Vec3 SpringForce(const Vec3& r, double rest, double c) {
  return c * (r.norm() - rest) / r.norm() * r;
}

// The spring block is (dt / 4) x the Jacobian of the spring's force (central differences) for a
// stretched unit, whose geometric term is kept; the dashpot block is (gamma / 2) p p^T with p
// along r + (dt / 2) rdot.
TEST(MidpointUnit, BlocksAreTheForcesJacobianAndTheMidpointDashpot) {
  const Vec3 r(0.3, -0.1, 0.2), rdot(0.5, 0.7, -0.2);
  const double rest = 0.3, c = 40.0, gamma = 0.8, dt = 0.002;
  const MidpointUnit t = MidpointUnitTerms(r, rdot, rest, c, gamma, 0.01, dt);
  EXPECT_LT((t.spring_force - SpringForce(r, rest, c)).norm(), 1e-14);
  const double h = 1e-6;
  for (int a = 0; a < 3; ++a) {
    const Vec3 dr = h * Vec3::Unit(a);
    const Vec3 column = (SpringForce(r + dr, rest, c) - SpringForce(r - dr, rest, c)) / (2 * h);
    EXPECT_LT((4.0 / dt * t.spring_block.col(a) - column).norm(), 1e-7 * c) << a;
  }
  const Vec3 p = (r + 0.5 * dt * rdot).normalized();
  EXPECT_LT((t.damper_block - 0.5 * gamma * p * p.transpose()).norm(), 1e-15);
  EXPECT_LT((t.spring_block - t.spring_block.transpose()).norm(), 1e-15);
}

// A compressed unit keeps its (negative) geometric term (dt / 4) c (e / |r|) across the unit, down
// to the floor -m_red / (4 c dt^2).
TEST(MidpointUnit, CompressedUnitKeepsItsGeometricStiffnessDownToTheFloor) {
  const Vec3 r(0.2, 0, 0);
  const double dt = 0.004, c = 40.0;
  for (double m_red : {1.0, 1e-4}) {
    const MidpointUnit t = MidpointUnitTerms(r, Vec3::Zero(), 0.3, c, 0.0, m_red, dt);
    const double g = std::max(-0.5, -0.25 * m_red / (c * dt * dt));
    const Mat3 expected = (0.25 * dt * c) * Vec3(1.0, g, g).asDiagonal().toDenseMatrix();
    EXPECT_LT((t.spring_block - expected).norm(), 1e-15) << m_red;
    EXPECT_EQ(t.damper_block.norm(), 0.0);
  }
}

TEST(MidpointUnit, NameParsesAndIsListed) {
  EXPECT_STREQ(IntegratorName(Integrator::kImplicitMidpoint), "implicit-midpoint");
  EXPECT_EQ(ParseIntegrator("implicit-midpoint"), Integrator::kImplicitMidpoint);
  const std::vector<std::string> names = IntegratorNames();
  ASSERT_EQ(names.size(), 4u);
  for (const std::string& name : names) EXPECT_EQ(IntegratorName(*ParseIntegrator(name)), name);
}

// 2 s of a 2 Hz cruise from rest (0.67 BL swum): the implicit midpoint at dt 2 ms ends with its
// centre of mass within 0.2 % of the distance swum and every node within 0.5 % of the body
// length of Tu's scheme at 62.5 us (measured: 0.025 % and 0.019 %; Tu's scheme at 0.5 ms:
// 0.011 % and 0.009 %).
TEST(ImplicitMidpoint, TwoMillisecondCruiseMatchesTheSmallStepReference) {
  const FishModel m = CruiseFish();
  const double seconds = 2.0;
  const SwimEnd ref = Swim(m, CruiseParams(Integrator::kSemiImplicit, 0.0000625), seconds);
  ASSERT_TRUE(ref.failure.empty()) << ref.failure;
  const Vec3 start = CenterOfMass(m, RestState(m));
  const double distance = (ref.com - start).norm();
  for (double dt : {0.0005, 0.001, 0.002, 0.004}) {
    for (Integrator integrator : {Integrator::kSemiImplicit, Integrator::kImplicitMidpoint}) {
      if (integrator == Integrator::kSemiImplicit && dt > 0.0005) continue;
      const SwimEnd end = Swim(m, CruiseParams(integrator, dt), seconds);
      const double com_error = (end.com - ref.com).norm() / distance;
      const double node_error =
          (end.state.positions - ref.state.positions).rowwise().norm().maxCoeff() / m.body_length;
      std::printf(
          "%s dt %.4g: distance %.5g BL, centre-of-mass error %.3g of it, worst node %.3g BL %s\n",
          IntegratorName(integrator), dt, distance / m.body_length, com_error, node_error,
          end.failure.c_str());
      if (integrator == Integrator::kImplicitMidpoint && dt == 0.002) {
        ASSERT_TRUE(end.failure.empty()) << end.failure;
        EXPECT_LT(com_error, 0.002);
        EXPECT_LT(node_error, 0.005);
      }
    }
  }
}

// The scheme is nearly second order (the units, the body's frames and faces for the water and
// fins, the reactive force and the added mass at the midpoint, the command at t + dt/2; only the
// drag's velocities at t): against itself at dt / 16 the worst node's error after 2 s of the
// cruise from rest grows by at least 2.5x when dt doubles from 1 to 2 ms (4x for a second-order
// scheme, 2x for a first-order one; measured 2.9x, and 4.2x with the drag's velocities at the
// midpoint too), and at 2 ms it is below 3e-4 body lengths (measured 1.9e-4; about 9e-4 with
// the water, the fins and the command at t).
TEST(ImplicitMidpoint, ErrorIsNearlySecondOrderInTheStep) {
  const FishModel m = CruiseFish();
  const double seconds = 2.0;
  const SwimEnd ref = Swim(m, CruiseParams(Integrator::kImplicitMidpoint, 0.000125), seconds);
  ASSERT_TRUE(ref.failure.empty()) << ref.failure;
  double error[2];
  for (int k = 0; k < 2; ++k) {
    const double dt = k == 0 ? 0.001 : 0.002;
    const SwimEnd end = Swim(m, CruiseParams(Integrator::kImplicitMidpoint, dt), seconds);
    ASSERT_TRUE(end.failure.empty()) << end.failure;
    error[k] =
        (end.state.positions - ref.state.positions).rowwise().norm().maxCoeff() / m.body_length;
    std::printf("dt %.4g: worst node %.3g BL\n", dt, error[k]);
  }
  EXPECT_GT(error[1], 2.5 * error[0]);
  EXPECT_LT(error[1], 3e-4);
}

}  // namespace
}  // namespace fish::sim
