#include "implicit_midpoint.h"

#include <algorithm>

#include "fish/sim/added_mass.h"
#include "fish/sim/midpoint_unit.h"

namespace fish::sim {
namespace {

// Adds the 3 x 3 block b to block (row, col) of the system (row >= col; in a diagonal block only
// the lower triangle is stored).
void AddBlock(int row, int col, const Mat3& b, double sign, BlockBandLdlt& system) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) system.Add(row, col, r, c, sign * b(r, c));
}

// The units' part of the system (MidpointUnit): each unit's G = spring_block + damper_block on
// the Laplacian's blocks, (i,i) += G, (j,j) += G, (i,j) = (j,i) -= G, and its explicit force on
// the right-hand side, f_i = c e r^ + G rdot on node i and -f_i on node j.
void AddUnits(const FishModel& model, const FishState& state, double dt, Workspace& ws,
              NodeMatrix& rhs) {
  const int num_units = model.num_units();
  for (int u = 0; u < num_units; ++u) {
    const Unit& unit = model.units[u];
    const Vec3 r = state.positions.row(unit.j) - state.positions.row(unit.i);
    const Vec3 rdot = state.velocities.row(unit.j) - state.velocities.row(unit.i);
    const double m_red = ReducedMass(model.masses[unit.i], model.masses[unit.j]);
    const MidpointUnit t =
        MidpointUnitTerms(r, rdot, ws.rest_lengths[u], unit.stiffness, unit.damping, m_red, dt);
    const Mat3 g = t.spring_block + t.damper_block;
    const Vec3 f = t.spring_force + g * rdot;
    rhs.row(unit.i) += f.transpose();
    rhs.row(unit.j) -= f.transpose();
    AddBlock(unit.i, unit.i, g, 1.0, ws.block_system);
    AddBlock(unit.j, unit.j, g, 1.0, ws.block_system);
    AddBlock(std::max(unit.i, unit.j), std::min(unit.i, unit.j), g, -1.0, ws.block_system);
  }
}

}  // namespace

// The implicit midpoint rule (docs/model.md section f): x' = x + dt (v + v') / 2 and
//   (M (x) I_3 + A) (v' - v) = dt [F_units(t + dt/2) + F_water(t) + F_reactive(t)],
// the units' midpoint force linearised in v' (one Newton step from t; MidpointUnit), the water's
// forces taken at t as in Tu's scheme, A Lighthill's added mass at t. Divided by dt:
//   (M/dt (x) I_3 + A/dt + L_G) v' = F_water + F_reactive + sum_units f_units(t; rdot)
//                                     + (M/dt (x) I_3 + A/dt) v,
// L_G the Laplacian of the units' 3 x 3 blocks G: one symmetric positive-definite solve in
// 3 x 3 blocks (BlockBandLdlt) whatever params.added_mass_solver says.
int SolveImplicitMidpoint(const FishModel& model, const StepParams& params, const FishState& state,
                          bool with_added_mass, Workspace& ws) {
  const double dt = params.dt, inv_dt = 1.0 / dt;
  const int n = model.num_nodes();
  NodeMatrix& rhs = ws.next_velocities;
  BlockBandLdlt& system = ws.block_system;
  system.SetZero();
  for (int i = 0; i < n; ++i) {
    const double m_over_dt = model.masses[i] * inv_dt;
    rhs.row(i) = ws.water_force.row(i) + m_over_dt * state.velocities.row(i);
    for (int a = 0; a < 3; ++a) system.Add(i, i, a, a, m_over_dt);
  }
  if (with_added_mass) {
    rhs += ws.reactive_force;
    AddAddedMassProduct(model, ws.reactive, state.velocities, inv_dt, rhs);
    AddAddedMassBlocks(model, ws.reactive, inv_dt, system);
  }
  AddUnits(model, state, dt, ws, rhs);
  if (const int bad = system.Factor(); bad >= 0) return bad;
  system.Solve(rhs);
  return -1;
}

}  // namespace fish::sim
