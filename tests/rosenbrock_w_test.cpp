// The Rosenbrock-W integrator (Integrator::kRosenbrockW; sim/src/rosenbrock_w.cpp): its name, its
// order in the step, and its accuracy at the shipped 8 ms against the converged small-dt
// reference of Tu's scheme.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "cruise_swim.h"
#include "fish/sim/metrics.h"
#include "fish/sim/step.h"

namespace fish::sim {
namespace {

TEST(RosenbrockW, NameParsesAndTakesTheCommandAtTheMidpoint) {
  EXPECT_STREQ(IntegratorName(Integrator::kRosenbrockW), "rosenbrock-w");
  EXPECT_EQ(ParseIntegrator("rosenbrock-w"), Integrator::kRosenbrockW);
  EXPECT_EQ(CommandSampleFraction(Integrator::kRosenbrockW), 0.5);
}

// The worst node's distance after 2 s of the cruise from rest, in body lengths.
double WorstNode(const FishModel& m, const SwimEnd& a, const SwimEnd& b) {
  return (a.state.positions - b.state.positions).rowwise().norm().maxCoeff() / m.body_length;
}

// Second order although its matrix is not the Jacobian (the geometric term clamped at 0, the
// drag and the added mass's change left out): against itself at 0.25 ms, the worst node's error
// after 2 s of the cruise from rest grows at least 3.5 x each time dt doubles from 2 to 8 ms (4 x
// for a second-order scheme, 2 x for a first-order one; measured 7.2 x and 6.7 x: at these steps
// the third-order term still dominates).
TEST(RosenbrockW, ErrorIsSecondOrderInTheStep) {
  const FishModel m = CruiseFish();
  const double seconds = 2.0;
  const SwimEnd ref = Swim(m, CruiseParams(Integrator::kRosenbrockW, 0.00025), seconds);
  ASSERT_TRUE(ref.failure.empty()) << ref.failure;
  double error[3];
  const double dts[3] = {0.002, 0.004, 0.008};
  for (int k = 0; k < 3; ++k) {
    const SwimEnd end = Swim(m, CruiseParams(Integrator::kRosenbrockW, dts[k]), seconds);
    ASSERT_TRUE(end.failure.empty()) << end.failure;
    error[k] = WorstNode(m, end, ref);
    std::printf("dt %.4g: worst node %.3g BL\n", dts[k], error[k]);
  }
  EXPECT_GT(error[1], 3.5 * error[0]);
  EXPECT_GT(error[2], 3.5 * error[1]);
}

// At 8 ms, twice the implicit midpoint's step, 2 s of the cruise from rest (0.67 BL swum) end
// with the centre of mass within 1 % of the distance swum and every node within 1 % of the body
// length of Tu's scheme at 62.5 us (measured: 0.38 % and 0.27 %; at 4 ms 0.058 % and 0.041 %).
TEST(RosenbrockW, EightMillisecondCruiseMatchesTheSmallStepReference) {
  const FishModel m = CruiseFish();
  const double seconds = 2.0;
  const SwimEnd ref = Swim(m, CruiseParams(Integrator::kSemiImplicit, 0.0000625), seconds);
  ASSERT_TRUE(ref.failure.empty()) << ref.failure;
  const double distance = (ref.com - CenterOfMass(m, RestState(m))).norm();
  for (double dt : {0.002, 0.004, 0.008}) {
    const SwimEnd end = Swim(m, CruiseParams(Integrator::kRosenbrockW, dt), seconds);
    ASSERT_TRUE(end.failure.empty()) << end.failure;
    const double com_error = (end.com - ref.com).norm() / distance;
    const double node_error = WorstNode(m, end, ref);
    std::printf("dt %.4g: distance %.5g BL, centre-of-mass error %.3g of it, worst node %.3g BL\n",
                dt, distance / m.body_length, com_error, node_error);
    if (dt == 0.008) {
      EXPECT_LT(com_error, 0.01);
      EXPECT_LT(node_error, 0.01);
    }
  }
}

}  // namespace
}  // namespace fish::sim
