#pragma once
// The assembly of Tu's semi-implicit system (docs/model.md sections f and m), defined in
// step.cpp; declared here for the step's stage benchmark (bench/step_bench.cpp), which times its
// factorisation and solve. Internal to fish::sim.

#include "fish/sim/model.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"

namespace fish::sim {

// Assembles the matrix of Tu's system, divided through by dt, into workspace.system: A = M/dt +
// dt K~, K~_ii = sum_j k_ij, K~_ij = -k_ij (k from workspace.stiffness); only M/dt when
// with_stiffness is false (symplectic Euler with the added mass).
void AssembleScalarMatrix(const FishModel& model, double dt, bool with_stiffness, Workspace& ws);

// Assembles Tu's system: the matrix above, and B = F_ext + F_units + (M/dt) v (the forces from
// workspace.water_force and unit_force) into workspace.next_velocities, to be solved in place.
void AssembleSemiImplicit(const FishModel& model, double dt, const FishState& state, Workspace& ws);

}  // namespace fish::sim
