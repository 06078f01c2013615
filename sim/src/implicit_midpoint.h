#pragma once
// The implicit-midpoint integrator's solve (Integrator::kImplicitMidpoint; docs/model.md
// section f), used by Step. Internal to fish::sim.

#include "fish/sim/model.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"

namespace fish::sim {

// Assembles the implicit-midpoint system into ws.block_system and its right-hand side into
// ws.next_velocities (inputs as SolveImplicitMidpoint's). Writes each unit's 3 x 3 blocks
// through their offsets in the storage; the same operations on every entry, in the same order,
// as AssembleImplicitMidpointReference, so the same bits. Leaves ws.unit_force and ws.stiffness
// (Tu's scheme's) alone.
void AssembleImplicitMidpoint(const FishModel& model, const StepParams& params,
                              const FishState& state, bool with_added_mass, Workspace& ws);

// The reference assembly: the units' blocks entry by entry through BlockBandLdlt::Add, from
// MidpointUnitTerms (implicit_midpoint_assembly_test checks AssembleImplicitMidpoint against it).
void AssembleImplicitMidpointReference(const FishModel& model, const StepParams& params,
                                       const FishState& state, bool with_added_mass, Workspace& ws);

// The implicit midpoint's second pass (after the first solve left v' in ws.next_velocities): the
// explicit forces with the body at the predicted midpoint replace those at t (docs/model.md
// section f), one more solve with the same factor. Leaves the forces applied in ws.water_force,
// ws.fin_force and ws.reactive_force, the added mass's change (when the water has the reactive
// force) in ws.midpoint_added_mass_force.
void MidpointForcePass(const FishModel& model, const StepParams& params, const FinCommand& fins,
                       const FishState& state, Workspace& ws);

// Solves the implicit-midpoint system (AssembleImplicitMidpoint) for the velocities at t + dt into
// ws.next_velocities (with_added_mass: Lighthill's added mass at t in ws.reactive and the explicit
// reactive force in ws.reactive_force, from ComputeReactiveForces). ws.water_force must hold the
// water's (and fins') forces at t; a second pass takes them, the reactive force and the added
// mass at the predicted t + dt/2 (fins at the angles `fins`), and leaves those forces in
// ws.water_force, ws.fin_force and ws.reactive_force. Returns -1 on success, else the block row
// (node) whose pivot block was not positive definite.
int SolveImplicitMidpoint(const FishModel& model, const StepParams& params, const FinCommand& fins,
                          const FishState& state, bool with_added_mass, Workspace& ws);

}  // namespace fish::sim
