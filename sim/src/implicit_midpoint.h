#pragma once
// The implicit-midpoint integrator's solve (Integrator::kImplicitMidpoint; docs/model.md
// section f), used by Step. Internal to fish::sim.

#include "fish/sim/model.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"

namespace fish::sim {

// Solves the implicit-midpoint system for the velocities at t + dt into ws.next_velocities
// (with_added_mass: Lighthill's added mass at t in ws.reactive and the explicit reactive force
// in ws.reactive_force, from ComputeReactiveForces). ws.water_force must hold the water's (and
// fins') forces at t. Returns -1 on success, else the block row (node) whose pivot block was not
// positive definite.
int SolveImplicitMidpoint(const FishModel& model, const StepParams& params, const FishState& state,
                          bool with_added_mass, Workspace& ws);

}  // namespace fish::sim
