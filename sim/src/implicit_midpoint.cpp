#include "implicit_midpoint.h"

#include <algorithm>
#include <cmath>

#include "block_write.h"
#include "fish/sim/added_mass.h"
#include "fish/sim/midpoint_unit.h"
#include "fish/sim/pectoral_fin.h"
#include "fish/sim/reactive_force.h"
#include "fish/sim/resistive_force.h"
#include "fish/sim/water_force.h"
#include "unit_geometry.h"

namespace fish::sim {
namespace {

// Adds the 3 x 3 block b to block (row, col) of the system (row >= col; in a diagonal block only
// the lower triangle is stored).
void AddBlock(int row, int col, const Mat3& b, double sign, BlockBandLdlt& system) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) system.Add(row, col, r, c, sign * b(r, c));
}

// The units' part of the system (MidpointUnit), entry by entry: each unit's
// G = spring_block + damper_block on the Laplacian's blocks, (i,i) += G, (j,j) += G,
// (i,j) = (j,i) -= G, and its explicit force on the right-hand side, f_i = c e r^ + G rdot on
// node i and -f_i on node j. The reference for AddUnitsFast.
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

// One unit's block G = spring_block + damper_block (MidpointUnit), row-major in g[9], and its
// explicit force f_i = c e r^ + G rdot (MidpointUnitBlock, from UnitGeometries' roots), with the
// operations Eigen does in MidpointUnitTerms and AddUnits on every entry (so the same bits): the
// damper block (gamma / 2) p p^T is Eigen's
// ((gamma / 2) p_r) p_c, not exactly symmetric; G rdot's rows 0 and 1 sum their three products
// left to right, row 2 adds the last two first. Scalars instead of Eigen's 3 x 3 temporaries,
// whose stores and reloads (store-to-load forwarding stalls) cost a third of the step.
struct UnitBlock {
  double g[9];
  Vec3 f;
};

[[gnu::always_inline]] inline UnitBlock MidpointUnitBlock(const Vec3& r, const Vec3& rdot,
                                                          const double* geometry,
                                                          double rest_length, double stiffness,
                                                          double damping, double geometric_floor,
                                                          double dt) {
  UnitBlock out;
  const double length = geometry[0];
  const double inv_length = geometry[1];
  const Vec3 axis = r * inv_length;
  const double elongation = length - rest_length;
  const double spring = stiffness * elongation * inv_length;
  const double geometric = std::max(elongation * inv_length, geometric_floor);
  const double s = 0.25 * dt * stiffness;
  const Vec3 p(geometry[2], geometry[3], geometry[4]);
  const Vec3 dp = (0.5 * damping) * p;
  double* g = out.g;
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col <= row; ++col) {
      const double along = axis[row] * axis[col];
      const double across = (row == col ? 1.0 : 0.0) - along;
      const double h = s * (along + geometric * across);  // symmetric
      g[3 * row + col] = h + dp[row] * p[col];
      g[3 * col + row] = h + dp[col] * p[row];
    }
  }
  out.f = Vec3(spring * r[0] + ((g[0] * rdot[0] + g[1] * rdot[1]) + g[2] * rdot[2]),
               spring * r[1] + ((g[3] * rdot[0] + g[4] * rdot[1]) + g[5] * rdot[2]),
               spring * r[2] + (g[6] * rdot[0] + (g[7] * rdot[1] + g[8] * rdot[2])));
  return out;
}

// AddUnits with the unit kernel inlined in scalars (MidpointUnitBlock), each unit's geometric
// floor kept in the workspace while dt stays the same (two divisions fewer per unit), and each
// 3 x 3 block written through its offset in the storage, the diagonal blocks' lower triangles
// only, instead of 27 scalar Adds per unit. Tu's forces at t (ws.unit_force, ws.stiffness) are
// not computed: nothing of this scheme reads them, and they were 3.5 % of the step.
void AddUnitsFast(const FishModel& model, const FishState& state, double dt, Workspace& ws,
                  NodeMatrix& rhs) {
  BlockBandLdlt& system = ws.block_system;
  double* a = system.data();
  const int step = system.stride() - 1;  // scalar row R + 1 starts step doubles after row R
  const int num_units = model.num_units();
  if (ws.midpoint_floor_dt != dt) {
    for (int u = 0; u < num_units; ++u) {
      const Unit& unit = model.units[u];
      const double m_red = ReducedMass(model.masses[unit.i], model.masses[unit.j]);
      ws.midpoint_floor[u] = MidpointGeometricFloor(unit.stiffness, m_red, dt);
    }
    ws.midpoint_floor_dt = dt;
  }
  // The square roots and divisions of every unit first (unit_geometry.h), in a loop of their
  // own: in the loop below each unit's chain of two roots and four divisions made it
  // latency-bound.
  UnitGeometries(model, state, dt, ws.midpoint_geometry.data());
  const double* planes = ws.midpoint_geometry.data();
  for (int u = 0; u < num_units; ++u) {
    const Unit& unit = model.units[u];
    const Vec3 r = state.positions.row(unit.j) - state.positions.row(unit.i);
    const Vec3 rdot = state.velocities.row(unit.j) - state.velocities.row(unit.i);
    double geometry[5];
    UnitGeometryOf(planes, num_units, u, geometry);
    const UnitBlock t = MidpointUnitBlock(r, rdot, geometry, ws.rest_lengths[u], unit.stiffness,
                                          unit.damping, ws.midpoint_floor[u], dt);
    // Entry by entry: f is built in scalars, and a two-wide load of it would wait for both
    // stores (a store-forwarding stall that cost a fifth of this function).
    for (int c = 0; c < 3; ++c) {
      rhs(unit.i, c) += t.f[c];
      rhs(unit.j, c) -= t.f[c];
    }
    const int hi = std::max(unit.i, unit.j), lo = std::min(unit.i, unit.j);
    AddLowerTriangle(t.g, step, a + system.Slot(3 * unit.i, 3 * unit.i));
    AddLowerTriangle(t.g, step, a + system.Slot(3 * unit.j, 3 * unit.j));
    SubtractBlock(t.g, step, a + system.Slot(3 * hi, 3 * lo));
  }
}

// The right-hand side's explicit part and the system's mass and added-mass terms, shared by
// both assemblies.
void AssembleMass(const FishModel& model, const FishState& state, double inv_dt,
                  bool with_added_mass, Workspace& ws) {
  const int n = model.num_nodes();
  NodeMatrix& rhs = ws.next_velocities;
  BlockBandLdlt& system = ws.block_system;
  system.SetZero();
  double* a = system.data();
  const int step = system.stride() - 1;
  for (int i = 0; i < n; ++i) {
    const double m_over_dt = model.masses[i] * inv_dt;
    rhs.row(i) = ws.water_force.row(i) + m_over_dt * state.velocities.row(i);
    double* d = a + system.Slot(3 * i, 3 * i);
    for (int c = 0; c < 3; ++c) d[c * (step + 1)] += m_over_dt;
  }
  if (with_added_mass) {
    rhs += ws.reactive_force;
    AddAddedMassProduct(model, ws.reactive, state.velocities, inv_dt, rhs);
    AddAddedMassBlocks(model, ws.reactive, inv_dt, system);
  }
}

}  // namespace

void AssembleImplicitMidpointReference(const FishModel& model, const StepParams& params,
                                       const FishState& state, bool with_added_mass,
                                       Workspace& ws) {
  const double dt = params.dt;
  AssembleMass(model, state, 1.0 / dt, with_added_mass, ws);
  AddUnits(model, state, dt, ws, ws.next_velocities);
}

void AssembleImplicitMidpoint(const FishModel& model, const StepParams& params,
                              const FishState& state, bool with_added_mass, Workspace& ws) {
  const double dt = params.dt;
  AssembleMass(model, state, 1.0 / dt, with_added_mass, ws);
  AddUnitsFast(model, state, dt, ws, ws.next_velocities);
}

// The implicit midpoint rule (docs/model.md section f): x' = x + dt (v + v') / 2 and
//   (M (x) I_3 + A) (v' - v) = dt [F_units(t + dt/2) + F_water + F_reactive],
// the units' midpoint force linearised in v' (one Newton step from t; MidpointUnit), the water's
// forces first taken at t as in Tu's scheme, A Lighthill's added mass at t. Divided by dt:
//   (M/dt (x) I_3 + A/dt + L_G) v' = F_water + F_reactive + sum_units f_units(t; rdot)
//                                     + (M/dt (x) I_3 + A/dt) v,
// L_G the Laplacian of the units' 3 x 3 blocks G: one symmetric positive-definite solve in
// 3 x 3 blocks (BlockBandLdlt) whatever params.added_mass_solver says.
// The explicit forces again with the body at the step's midpoint, the second pass that takes the
// error of their position dependence to second order: the first solve's v' predicts the
// midpoint, v_m = (v + v')/2 and x_m = x + (dt/2) v_m, and there Lighthill's reactive force and
// added mass (at x_m, v_m) and the drag-type forces, the water's resistive or face forces and the
// fins' (on the stations' frames and faces at x_m, with the velocities of t), replace those at
// t on the right-hand side. The added mass enters as the right-hand side's
// (A(t) - A(t + dt/2)) (v' - v) / dt, the system keeping A(t), so the solve is
// (M + A(t + dt/2)) (v'' - v) = dt F up to O(dt^3) a step. The drag's velocities stay at t: at
// v_m it is Heun's predictor-corrector on a stiff drag, and a perturbed passive fish tears at
// 4 ms (docs/results.md). The system is linear in v', so this adds (system)^-1 [change of the
// right-hand side] to v': one more solve with the same factor. The workspace's force buffers end
// up holding the forces the step applied (midpoint_added_mass_force the added mass's change;
// ws.reactive keeps A(t)).
void MidpointForcePass(const FishModel& model, const StepParams& params, const FinCommand& fins,
                       const FishState& state, Workspace& ws) {
  // The added mass comes with the reactive force, which ComputeExplicitForces takes when the
  // water has it.
  const bool with_added_mass = HasReactiveForce(params.water.model);
  ws.midpoint_velocities = 0.5 * (state.velocities + ws.next_velocities);
  ws.midpoint_positions = state.positions + (0.5 * params.dt) * ws.midpoint_velocities;
  ComputeExplicitForces(model, params, fins, ws.midpoint_positions, ws.midpoint_velocities,
                        state.velocities, ws.midpoint_reactive, ws.midpoint_water_force,
                        ws.midpoint_reactive_force, ws.midpoint_fin_force);
  // The right-hand side's change, into the buffer of x_m (no longer needed).
  NodeMatrix& change = ws.midpoint_positions;
  change = ws.midpoint_water_force - ws.water_force;
  if (with_added_mass) {
    change += ws.midpoint_reactive_force - ws.reactive_force;
    NodeMatrix& dv = ws.midpoint_velocities;
    dv = ws.next_velocities - state.velocities;
    NodeMatrix& added = ws.midpoint_added_mass_force;
    added.setZero();
    AddAddedMassProduct(model, ws.reactive, dv, 1.0 / params.dt, added);
    AddAddedMassProduct(model, ws.midpoint_reactive, dv, -1.0 / params.dt, added);
    change += added;
  }
  ws.block_system.Solve(change);
  ws.next_velocities += change;
  ws.water_force.swap(ws.midpoint_water_force);
  ws.reactive_force.swap(ws.midpoint_reactive_force);
  ws.fin_force.swap(ws.midpoint_fin_force);
}

int SolveImplicitMidpoint(const FishModel& model, const StepParams& params, const FinCommand& fins,
                          const FishState& state, bool with_added_mass, Workspace& ws) {
  AssembleImplicitMidpoint(model, params, state, with_added_mass, ws);
  if (const int bad = ws.block_system.FactorSolve(ws.next_velocities); bad >= 0) return bad;
  MidpointForcePass(model, params, fins, state, ws);
  return -1;
}

}  // namespace fish::sim
