// Taylor's resistive force (sim/src/resistive_force.cpp): the flat-plate laws, the sections'
// areas and the drag of the rigid, straight section m fish towed through still water against
// hand calculations.

#include "fish/sim/resistive_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fish/sim/state.h"
#include "test_fish.h"

namespace fish::sim {
namespace {

WaterParams Taylor(SkinFrictionLaw law = SkinFrictionLaw::kLaminar) {
  WaterParams w;
  w.model = WaterModel::kTaylor;
  w.density = 1.5;
  w.taylor.kinematic_viscosity = 0.01;  // length units^2/s: Re = 2600 U for the 26-long fish
  w.taylor.crossflow_drag = 1.3;
  w.taylor.friction_law = law;
  w.taylor.friction_factor = 1.4;
  return w;
}

// The fish at rest in its pose, every node moving at velocity u; returns the total force.
struct Towed {
  FishModel model = testing::DefaultModel();
  FishState state = RestState(model);
  ReactiveScratch frames{model};
  NodeMatrix reactive = NodeMatrix::Zero(model.num_nodes(), 3);
  NodeMatrix force = NodeMatrix::Zero(model.num_nodes(), 3);
  Vec3 Tow(const Vec3& u, const WaterParams& w) {
    for (int i = 0; i < model.num_nodes(); ++i) state.velocities.row(i) = u.transpose();
    ComputeReactiveForces(model, state.positions, state.velocities, w, frames, reactive);
    ComputeResistiveForces(model, state.velocities, w, frames, force);
    return force.colwise().sum().transpose();
  }
};

TEST(SkinFriction, FlatPlateLawsMatchTheirValuesAtThreeReynoldsNumbers) {
  // Hand values of 1.328 Re^-1/2, 0.074 Re^-1/5 and 0.075 / (log10 Re - 2)^2.
  const double re[] = {1e4, 1e5, 1e6};
  const double laminar[] = {0.01328, 0.0041995, 0.001328};
  const double turbulent[] = {0.011728, 0.0074000, 0.0046691};
  const double ittc[] = {0.01875, 0.0083333, 0.0046875};
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(SkinFrictionCoefficient(SkinFrictionLaw::kLaminar, re[k], 1e3), laminar[k],
                laminar[k] * 1e-4);
    EXPECT_NEAR(SkinFrictionCoefficient(SkinFrictionLaw::kTurbulent, re[k], 1e3), turbulent[k],
                turbulent[k] * 1e-4);
    EXPECT_NEAR(SkinFrictionCoefficient(SkinFrictionLaw::kIttc1957, re[k], 1e3), ittc[k],
                ittc[k] * 1e-4);
  }
}

TEST(SkinFriction, ReynoldsNumberIsHeldAtTheFloor) {
  const double at_floor = SkinFrictionCoefficient(SkinFrictionLaw::kLaminar, 2000, 2000);
  EXPECT_EQ(SkinFrictionCoefficient(SkinFrictionLaw::kLaminar, 0, 2000), at_floor);
  EXPECT_EQ(SkinFrictionCoefficient(SkinFrictionLaw::kIttc1957, 10, 1e3), 0.075);
}

TEST(ResistiveForce, SectionAreasIntegrateTheLinearSizesOfTheBody) {
  // Section m fish, tail edge to nose at x = -26, -22, -20, -15, -10, -5, 0. Depths 6, 1.6, 2,
  // 4, 6, 4, 0; widths 0, 1.6, 2, 4, 6, 4, 0; perimeters (a ring of half-size a is a square,
  // 8 a; the tail fin 2 x 6) 12, 6.4, 8, 16, 24, 16, 0. Trapezoid sums over the segments:
  const double depth = 4 * 3.8 + 2 * 1.8 + 5 * 3 + 5 * 5 + 5 * 5 + 5 * 2;         // 93.8
  const double width = 4 * 0.8 + 2 * 1.8 + 5 * 3 + 5 * 5 + 5 * 5 + 5 * 2;         // 81.8
  const double perimeter = 4 * 9.2 + 2 * 7.2 + 5 * 12 + 5 * 20 + 5 * 20 + 5 * 8;  // 351.2
  Towed t;
  t.Tow(Vec3::Zero(), Taylor());
  ResistiveAreas sum;
  for (int j = 0; j < static_cast<int>(t.model.stations.size()); ++j) {
    const ResistiveAreas a = StationResistiveAreas(t.model, t.frames.c, j);
    sum.depth += a.depth;
    sum.width += a.width;
    sum.perimeter += a.perimeter;
  }
  EXPECT_NEAR(sum.depth, depth, 1e-9);
  EXPECT_NEAR(sum.width, width, 1e-9);
  EXPECT_NEAR(sum.perimeter, perimeter, 1e-9);
}

TEST(ResistiveForce, StraightFishTowedForwardFeelsFlatPlateFriction) {
  // D = 1/2 rho k C_f(U L / nu) U^2 int P ds, along -x; nothing sideways.
  for (const SkinFrictionLaw law :
       {SkinFrictionLaw::kLaminar, SkinFrictionLaw::kTurbulent, SkinFrictionLaw::kIttc1957}) {
    const WaterParams w = Taylor(law);
    Towed t;
    const double u = 30.0;  // Re = 7.8e4
    const Vec3 f = t.Tow(Vec3(u, 0, 0), w);
    const double cf = SkinFrictionCoefficient(law, u * 26.0 / 0.01, 1e3);
    const double drag = 0.5 * 1.5 * 1.4 * cf * u * u * 351.2;
    EXPECT_NEAR(f.x(), -drag, drag * 1e-12) << SkinFrictionLawName(law);
    EXPECT_NEAR(f.y(), 0, drag * 1e-12);
    EXPECT_NEAR(f.z(), 0, drag * 1e-12);
  }
}

TEST(ResistiveForce, SidewaysAndUpDownTowsFeelCrossflowDragOnTheProjectedAreas) {
  const WaterParams w = Taylor();
  Towed t;
  const double u = 2.0;
  const Vec3 side = t.Tow(Vec3(0, 0, u), w);
  EXPECT_NEAR(side.z(), -0.5 * 1.5 * 1.3 * u * u * 93.8, 1e-9);
  EXPECT_NEAR(side.x(), 0, 1e-9);
  const Vec3 heave = t.Tow(Vec3(0, -u, 0), w);
  EXPECT_NEAR(heave.y(), 0.5 * 1.5 * 1.3 * u * u * 81.8, 1e-9);
  // Quadratic: twice the speed, four times the drag.
  EXPECT_NEAR(t.Tow(Vec3(0, 0, 2 * u), w).z(), 4 * side.z(), 1e-9);
}

TEST(ResistiveForce, FrictionScalesWithTheReynoldsNumberOfItsLaw) {
  // Laminar D ~ U^2 Re^-1/2 ~ U^1.5, turbulent ~ U^1.8, above the Reynolds floor.
  Towed t;
  const WaterParams lam = Taylor(SkinFrictionLaw::kLaminar);
  const WaterParams turb = Taylor(SkinFrictionLaw::kTurbulent);
  EXPECT_NEAR(t.Tow(Vec3(40, 0, 0), lam).x() / t.Tow(Vec3(10, 0, 0), lam).x(), 8.0, 1e-9);
  EXPECT_NEAR(t.Tow(Vec3(40, 0, 0), turb).x() / t.Tow(Vec3(10, 0, 0), turb).x(), std::pow(4.0, 1.8),
              1e-9);
}

TEST(ResistiveForce, FishHeldInACurrentFeelsWhatItFeelsMovingThroughStillWater) {
  WaterParams w = Taylor();
  Towed moving, held;
  const Vec3 u(25, -1.5, 3);
  const Vec3 f_moving = moving.Tow(u, w);
  w.current = -u;
  const Vec3 f_held = held.Tow(Vec3::Zero(), w);
  EXPECT_NEAR((f_moving - f_held).norm(), 0, 1e-12 * f_moving.norm());
}

TEST(ResistiveForce, EveryNodesForceOpposesItsVelocity) {
  // Bent body, random velocities: f . v <= 0 at each node (the law only dissipates).
  Towed t;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    for (int i = 0; i < t.model.num_nodes(); ++i) {
      t.state.positions.row(i) =
          t.model.rest_positions[i].transpose() + 0.3 * Vec3(g(rng), g(rng), g(rng)).transpose();
      t.state.velocities.row(i) = 20 * Vec3(g(rng), g(rng), g(rng)).transpose();
    }
    const WaterParams w = Taylor();
    ComputeReactiveForces(t.model, t.state.positions, t.state.velocities, w, t.frames, t.reactive);
    ComputeResistiveForces(t.model, t.state.velocities, w, t.frames, t.force);
    for (int i = 0; i < t.model.num_nodes(); ++i)
      EXPECT_LE(t.force.row(i).dot(t.state.velocities.row(i)), 0) << "node " << i;
  }
}

}  // namespace
}  // namespace fish::sim
