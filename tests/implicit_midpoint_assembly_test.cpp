// The implicit midpoint's fused assembly (AssembleImplicitMidpoint, sim/src/implicit_midpoint.cpp)
// against its entry-by-entry reference (AssembleImplicitMidpointReference): the same system and
// right-hand side on a swimming fish's states, and the same trajectory within round-off. And the
// energy account's unit works from the step's workspace (sim/src/energy.cpp) against their
// recomputation by MidpointUnitTerms: the same bits.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "energy_internal.h"
#include "fish/config/scenario.h"
#include "fish/sim/energy.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/step.h"
#include "implicit_midpoint.h"

namespace fish::sim {
namespace {

// cruise.yaml as loaded: its fish (tu_25cm.yaml), water and fins (held at 0).
config::ScenarioDef Cruise() {
  auto sc =
      config::LoadScenarioFile(std::string(FISH_SOURCE_DIR) + "/config/scenarios/cruise.yaml");
  EXPECT_TRUE(sc.ok()) << (sc.ok() ? "" : sc.error().message);
  return sc.value();
}

FishModel CruiseFish() { return BuildModel(Cruise().fish).value(); }

StepParams CruiseParams(double dt) {
  const config::ScenarioDef sc = Cruise();
  StepParams p;
  p.dt = dt;
  p.integrator = Integrator::kImplicitMidpoint;
  p.water = sc.water;
  p.fins = sc.fins;
  return p;
}

SineDrive CruiseDrive() {
  SineDrive d;
  d.frequency_hz = 2.0;
  d.depth = 0.95;
  d.phase_lag_rad = 50.0 * M_PI / 180.0;
  d.ramp_s = 0.5;
  d.front_depth = 0.3;
  return d;
}

// Largest |a - b| over the largest |b| (0 when a = b).
double RelativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const double difference = (a - b).cwiseAbs().maxCoeff();
  return difference == 0 ? 0.0 : difference / b.cwiseAbs().maxCoeff();
}

// On the states of 1.5 s of a cruise from rest at dt 4 ms (every 25th step), with and without the
// added mass: the fused assembly's system and right-hand side equal the reference's within
// round-off (measured: equal to the bit).
TEST(ImplicitMidpointAssembly, FusedAssemblyMatchesTheReference) {
  const FishModel m = CruiseFish();
  const StepParams p = CruiseParams(0.004);
  const SineDrive d = CruiseDrive();
  Workspace ws(m);
  FishState state = RestState(m);
  double worst_system = 0, worst_rhs = 0;
  for (int k = 0; k < 375; ++k) {
    const FishState before = state;
    ASSERT_TRUE(Step(m, p, SineDriveCommand(d, state.time), state, ws).ok()) << k;
    if (k % 25 != 0) continue;
    // ws holds the step's forces at t (before): assemble both ways from them.
    for (bool added_mass : {true, false}) {
      Workspace fast = ws, ref = ws;
      AssembleImplicitMidpoint(m, p, before, added_mass, fast);
      AssembleImplicitMidpointReference(m, p, before, added_mass, ref);
      const double system =
          RelativeDifference(fast.block_system.ToDense(), ref.block_system.ToDense());
      const double rhs = RelativeDifference(fast.next_velocities, ref.next_velocities);
      EXPECT_LT(system, 1e-14) << k;
      EXPECT_LT(rhs, 1e-14) << k;
      worst_system = std::max(worst_system, system);
      worst_rhs = std::max(worst_rhs, rhs);
    }
  }
  std::printf("fused against reference assembly: system %.3g, right-hand side %.3g\n", worst_system,
              worst_rhs);
}

// 2 s of the cruise from rest at dt 4 ms stepped by Step (the fused assembly) and by the
// reference assembly (the forces at t, AssembleImplicitMidpointReference, the block LDL^T, the
// second pass and x' = x + dt (v + v') / 2): every node's position and velocity agree within
// 1e-12 of the largest.
TEST(ImplicitMidpointAssembly, TrajectoryMatchesTheReferenceAssembly) {
  const FishModel m = CruiseFish();
  const StepParams p = CruiseParams(0.004);
  const SineDrive d = CruiseDrive();
  Workspace ws(m), ws_ref(m);
  FishState fast = RestState(m), ref = RestState(m);
  for (int k = 0; k < 500; ++k) {
    const MuscleCommand command = SineDriveCommand(d, fast.time);
    ASSERT_TRUE(Step(m, p, command, fast, ws).ok()) << k;
    // The reference: the rest lengths from Step on a copy, the forces at t again (Step leaves
    // the second pass's), the rest by hand.
    FishState scratch = ref;
    ASSERT_TRUE(Step(m, p, SineDriveCommand(d, ref.time), scratch, ws_ref).ok()) << k;
    ComputeExplicitForces(m, p, FinCommand{}, ref.positions, ref.velocities, ref.velocities,
                          ws_ref.reactive, ws_ref.water_force, ws_ref.reactive_force,
                          ws_ref.fin_force);
    AssembleImplicitMidpointReference(m, p, ref, true, ws_ref);
    ASSERT_LT(ws_ref.block_system.Factor(), 0) << k;
    ws_ref.block_system.Solve(ws_ref.next_velocities);
    MidpointForcePass(m, p, FinCommand{}, ref, ws_ref);
    ref.positions += (0.5 * p.dt) * (ref.velocities + ws_ref.next_velocities);
    ref.velocities = ws_ref.next_velocities;
    ref.time = scratch.time;
    ref.step = scratch.step;
    ref.activation = scratch.activation;
  }
  const double x = RelativeDifference(fast.positions, ref.positions);
  const double v = RelativeDifference(fast.velocities, ref.velocities);
  std::printf("after 2 s: positions %.3g, velocities %.3g of the largest apart\n", x, v);
  EXPECT_LT(x, 1e-12);
  EXPECT_LT(v, 1e-12);
}

// Every figure of two step accounts, bit for bit (EXPECT_EQ on doubles: no tolerance).
void ExpectSameAccount(const StepEnergy& a, const StepEnergy& b, int step) {
  const double StepEnergy::*fields[] = {
      &StepEnergy::spring,       &StepEnergy::damping,        &StepEnergy::resistive,
      &StepEnergy::fins,         &StepEnergy::reactive,       &StepEnergy::added_mass,
      &StepEnergy::thrust,       &StepEnergy::undulation,     &StepEnergy::muscle,
      &StepEnergy::integrator,   &StepEnergy::kinetic_change, &StepEnergy::elastic_change,
      &StepEnergy::residual,     &StepEnergy::kinetic,        &StepEnergy::elastic,
      &StepEnergy::water_kinetic};
  for (size_t k = 0; k < std::size(fields); ++k)
    EXPECT_EQ(a.*fields[k], b.*fields[k]) << "step " << step << ", field " << k;
}

// 2 s of the cruise from rest at dt 4 ms and 1 s at 1 ms (each dt's geometric floors): every
// step's account from the step's workspace (AccountStepEnergy, MidpointWork::kFromStep) equals
// the one that recomputes every unit's terms (kRecomputed) in every figure, to the bit. Also the
// figures that do not depend on the units (the water's, the kinetic energy), which must come out
// the same as long as both read the same states and workspace.
TEST(ImplicitMidpointAssembly, EnergyAccountFromTheStepMatchesTheRecomputedOne) {
  const FishModel m = CruiseFish();
  const SineDrive d = CruiseDrive();
  for (const auto& [dt, steps] : {std::pair{0.004, 500}, std::pair{0.001, 1000}}) {
    const StepParams p = CruiseParams(dt);
    Workspace ws(m);
    EnergyScratch scratch(m);
    FishState state = RestState(m);
    double worst_residual = 0;
    int working = 0;  // steps whose units did work (all but the first, from rest)
    for (int k = 0; k < steps; ++k) {
      const FishState before = state;
      ASSERT_TRUE(Step(m, p, SineDriveCommand(d, state.time), state, ws).ok()) << k;
      const StepEnergy fast =
          AccountStepEnergy(m, p, before, state, ws, scratch, MidpointWork::kFromStep);
      const StepEnergy ref =
          AccountStepEnergy(m, p, before, state, ws, scratch, MidpointWork::kRecomputed);
      ExpectSameAccount(fast, ref, k);
      if (fast.spring != 0.0 && fast.damping != 0.0) ++working;
      worst_residual = std::max(worst_residual, std::abs(fast.residual));
    }
    EXPECT_EQ(working, steps - 1);
    std::printf("dt %g s: %d step accounts the same to the bit (largest residual %.3g)\n", dt,
                steps, worst_residual);
  }
}

}  // namespace
}  // namespace fish::sim
