#pragma once
// The two-stage Rosenbrock-W integrator's solve (Integrator::kRosenbrockW; docs/model.md
// section f), used by Step. Internal to fish::sim.

#include "fish/sim/model.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"

namespace fish::sim {

// The W-method's parameter gamma: 1/2, whose stability function on a linear system is the
// implicit midpoint's (1 + z/2) / (1 - z/2), and whose matrix has the midpoint's form,
// M/dt + A/dt + (1/2) D + (dt/4) K (D and K here the Jacobians at t along r^, the geometric term
// clamped at 0).
inline constexpr double kRosenbrockWGamma = 0.5;

// Solves one step of the W-method (docs/model.md section f) for the velocities at t + dt into
// ws.next_velocities, with the muscles' rest lengths in ws.rest_lengths, the water's (and
// fins') forces at t in ws.water_force and ws.fin_force, and with_added_mass Lighthill's reactive
// force and added mass at t in ws.reactive_force and ws.reactive. Leaves the forces the step
// applied (each the mean of its two stages) in ws.water_force, ws.fin_force and
// ws.reactive_force, the added mass's correction in ws.midpoint_added_mass_force, the stages in
// ws.w_stage1 and ws.w_stage2 and each unit's terms in ws.w_units (for the energy account).
// Returns -1 on success, else the block row (node) whose pivot block was not positive definite.
int SolveRosenbrockW(const FishModel& model, const StepParams& params, const FinCommand& fins,
                     const FishState& state, bool with_added_mass, Workspace& ws);

}  // namespace fish::sim
