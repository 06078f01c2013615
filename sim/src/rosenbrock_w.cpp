#include "rosenbrock_w.h"

#include <algorithm>
#include <cmath>

#include "block_write.h"
#include "fish/sim/added_mass.h"
#include "unit_geometry.h"

namespace fish::sim {
namespace {

// A unit's two forces on node i (docs/model.md section c) at r = x_j - x_i and rdot, given |r|
// and 1 / |r|: the spring's c e r^ and the dashpot's gamma (r^ . rdot) r^ (Tu's k r, split),
// with r^ and the geometric term e / |r|.
struct VoigtForces {
  double spring[3];
  double damper[3];
  double axis[3];
  double geometric;
};

inline VoigtForces Voigt(const double* r, const double* rdot, double length, double inv_length,
                         double rest_length, double stiffness, double damping) {
  VoigtForces f;
  const double elongation = length - rest_length;
  const double spring = stiffness * elongation * inv_length;
  for (int c = 0; c < 3; ++c) f.axis[c] = r[c] * inv_length;
  const double rate = damping * (rdot[0] * f.axis[0] + rdot[1] * f.axis[1] + rdot[2] * f.axis[2]);
  for (int c = 0; c < 3; ++c) {
    f.spring[c] = spring * r[c];
    f.damper[c] = rate * f.axis[c];
  }
  f.geometric = elongation * inv_length;
  return f;
}

// Unit u's r = x_j - x_i and rdot = v_j - v_i.
inline void UnitDifferences(const Unit& unit, const NodeMatrix& x, const NodeMatrix& v, double* r,
                            double* rdot) {
  for (int c = 0; c < 3; ++c) {
    r[c] = x(unit.j, c) - x(unit.i, c);
    rdot[c] = v(unit.j, c) - v(unit.i, c);
  }
}

// Adds t to node i's row of rhs and subtracts it from node j's.
inline void AddPair(const double* t, int i, int j, NodeMatrix& rhs) {
  for (int c = 0; c < 3; ++c) {
    rhs(i, c) += t[c];
    rhs(j, c) -= t[c];
  }
}

// The matrix S = (M (x) I_3 + A) / dt + L_G, L_G the graph Laplacian of the units' blocks
// G = gamma D + gamma^2 dt H, and the first stage's right-hand side F(x, v) - gamma dt L_H v
// (docs/model.md section f; on node i of each unit + gamma dt H rdot) into ws.w_stage1. Each unit's
// Jacobians at t: the spring's H = c [r^ r^T + max(g, 0)(I - r^ r^T)] (Baraff & Witkin 1998,
// section 5, with their clamp of the geometric term g = e / |r| at 0, which keeps S positive
// definite and costs a W-method no order) and the dashpot's D = gamma_u r^ r^T.
void AssembleFirstStage(const FishModel& model, double dt, const FishState& state,
                        bool with_added_mass, Workspace& ws) {
  constexpr double g = kRosenbrockWGamma;
  const double inv_dt = 1.0 / dt;
  BlockBandLdlt& system = ws.block_system;
  system.SetZero();
  double* a = system.data();
  const int step = system.stride() - 1;  // scalar row R + 1 starts step doubles after row R
  NodeMatrix& rhs = ws.w_stage1;
  rhs = ws.water_force;
  for (int i = 0; i < model.num_nodes(); ++i) {
    double* d = a + system.Slot(3 * i, 3 * i);
    for (int c = 0; c < 3; ++c) d[c * (step + 1)] += model.masses[i] * inv_dt;
  }
  if (with_added_mass) {
    rhs += ws.reactive_force;
    AddAddedMassBlocks(model, ws.reactive, inv_dt, system);
  }
  const double spring_weight = g * g * dt, forward = g * dt;
  const int n = model.num_units();
  double* lengths = ws.midpoint_geometry.data();
  UnitLengths(model, state.positions, lengths);
  for (int u = 0; u < n; ++u) {
    const Unit& unit = model.units[u];
    double r[3], rdot[3];
    UnitDifferences(unit, state.positions, state.velocities, r, rdot);
    const VoigtForces f = Voigt(r, rdot, lengths[u], lengths[n + u], ws.rest_lengths[u],
                                unit.stiffness, unit.damping);
    // H = alpha r^ r^T + beta I, alpha = c (1 - g+), beta = c g+ (g+ = max(e / |r|, 0)); the
    // block G = (gamma^2 dt alpha + gamma gamma_u) r^ r^T + gamma^2 dt beta I.
    RosenbrockWUnit& kept = ws.w_units[u];
    const double geometric = std::max(f.geometric, 0.0);
    kept.along = unit.stiffness * (1.0 - geometric);
    kept.across = unit.stiffness * geometric;
    kept.length = lengths[u];
    const double outer = spring_weight * kept.along + g * unit.damping;
    const double diagonal = spring_weight * kept.across;
    double block[9];
    for (int row = 0; row < 3; ++row)
      for (int col = 0; col <= row; ++col)
        block[3 * row + col] = block[3 * col + row] =
            outer * (f.axis[row] * f.axis[col]) + (row == col ? diagonal : 0.0);
    // H rdot = alpha (r^ . rdot) r^ + beta rdot, kept for the second stage.
    const double rate = f.axis[0] * rdot[0] + f.axis[1] * rdot[1] + f.axis[2] * rdot[2];
    double t[3];
    for (int c = 0; c < 3; ++c) {
      kept.jacobian_rdot[c] = kept.along * rate * f.axis[c] + kept.across * rdot[c];
      t[c] = f.spring[c] + f.damper[c] + forward * kept.jacobian_rdot[c];
      kept.axis[c] = f.axis[c];
      kept.spring_sum[c] = f.spring[c];
      kept.damper_sum[c] = f.damper[c];
    }
    AddPair(t, unit.i, unit.j, rhs);
    const int hi = std::max(unit.i, unit.j), lo = std::min(unit.i, unit.j);
    AddLowerTriangle(block, step, a + system.Slot(3 * unit.i, 3 * unit.i));
    AddLowerTriangle(block, step, a + system.Slot(3 * unit.j, 3 * unit.j));
    SubtractBlock(block, step, a + system.Slot(3 * hi, 3 * lo));
  }
}

// The second stage's right-hand side into ws.w_stage2, from the first stage k1 (ws.w_stage1):
// F at the stage's state x + dt v + gamma dt k1, v + k1 (the water's, fins' and reactive forces
// and the units'), less 2 (M (x) I_3 + A) k1 / dt, less the added mass's change
// (A(stage) - A(t)) k1 / dt, less gamma L_H b_x with b_x = dt (-v + (1 - 2 gamma) k1) = -dt v.
// Leaves the added mass's part of the applied force, -(A(stage) - A(t)) k1 / (2 dt), in
// ws.midpoint_added_mass_force.
void SecondStageRightHandSide(const FishModel& model, const StepParams& params,
                              const FinCommand& fins, const FishState& state, bool with_added_mass,
                              Workspace& ws) {
  static_assert(kRosenbrockWGamma == 0.5, "b_x = -dt v holds for gamma = 1/2 only");
  const double dt = params.dt, inv_dt = 1.0 / dt;
  const NodeMatrix& k1 = ws.w_stage1;
  NodeMatrix& x2 = ws.midpoint_positions;
  NodeMatrix& v2 = ws.midpoint_velocities;
  x2 = state.positions + dt * (state.velocities + kRosenbrockWGamma * k1);
  v2 = state.velocities + k1;
  ComputeExplicitForces(model, params, fins, x2, v2, v2, ws.midpoint_reactive,
                        ws.midpoint_water_force, ws.midpoint_reactive_force, ws.midpoint_fin_force);
  NodeMatrix& rhs = ws.w_stage2;
  rhs = ws.midpoint_water_force;
  for (int i = 0; i < model.num_nodes(); ++i)
    rhs.row(i) -= (2.0 * model.masses[i] * inv_dt) * k1.row(i);
  const double back = kRosenbrockWGamma * dt;
  const int n = model.num_units();
  double* lengths = ws.midpoint_geometry.data();
  UnitLengths(model, x2, lengths);
  for (int u = 0; u < n; ++u) {
    const Unit& unit = model.units[u];
    double r[3], rdot[3];
    UnitDifferences(unit, x2, v2, r, rdot);
    const VoigtForces f = Voigt(r, rdot, lengths[u], lengths[n + u], ws.rest_lengths[u],
                                unit.stiffness, unit.damping);
    RosenbrockWUnit& kept = ws.w_units[u];
    double t[3];
    for (int c = 0; c < 3; ++c) {
      t[c] = f.spring[c] + f.damper[c] - back * kept.jacobian_rdot[c];
      kept.spring_sum[c] += f.spring[c];
      kept.damper_sum[c] += f.damper[c];
    }
    AddPair(t, unit.i, unit.j, rhs);
  }
  if (!with_added_mass) return;
  rhs += ws.midpoint_reactive_force;
  // A(t) k1 / dt and A(stage) k1 / dt (into x2, no longer needed).
  NodeMatrix& at_t = ws.midpoint_added_mass_force;
  NodeMatrix& at_stage = x2;
  at_t.setZero();
  at_stage.setZero();
  AddAddedMassProduct(model, ws.reactive, k1, inv_dt, at_t);
  AddAddedMassProduct(model, ws.midpoint_reactive, k1, inv_dt, at_stage);
  rhs -= at_t + at_stage;
  at_t = 0.5 * (at_t - at_stage);
}

}  // namespace

// The two-stage W-method (Steihaug & Wolfbrandt 1979; Verwer, Spee, Blom & Hundsdorfer 1999's
// ROS2 with gamma = 1/2) on y = (x, v), y' = F(y) = (v, (M + A)^-1 f(x, v)):
//   (I - gamma dt J) k1 = dt F(y),  (I - gamma dt J) k2 = dt F(y + k1) - 2 k1,
//   y' = y + (3/2) k1 + (1/2) k2,
// second order for any matrix J (so the units' Jacobian with the geometric term clamped at 0, the
// added mass at t and the drag left out lose nothing). J's blocks: dx/dv = I, and
// -(M + A)^-1 times the units' stiffness L_H and damping L_D. Eliminating the positions' part,
// each stage is one solve S k_v = b in the velocities, S = (M + A)/dt + gamma L_D + gamma^2 dt L_H
// (docs/model.md section f), both with one factor of S; at gamma = 1/2 the positions come out as
// x' = x + dt (v + v') / 2 (Step).
int SolveRosenbrockW(const FishModel& model, const StepParams& params, const FinCommand& fins,
                     const FishState& state, bool with_added_mass, Workspace& ws) {
  AssembleFirstStage(model, params.dt, state, with_added_mass, ws);
  if (const int bad = ws.block_system.FactorSolve(ws.w_stage1); bad >= 0) return bad;
  SecondStageRightHandSide(model, params, fins, state, with_added_mass, ws);
  ws.block_system.Solve(ws.w_stage2);
  ws.next_velocities = state.velocities + 1.5 * ws.w_stage1 + 0.5 * ws.w_stage2;
  // The forces applied: each term's mean over the stages (docs/model.md section f).
  ws.water_force = 0.5 * (ws.water_force + ws.midpoint_water_force);
  ws.fin_force = 0.5 * (ws.fin_force + ws.midpoint_fin_force);
  if (with_added_mass) ws.reactive_force = 0.5 * (ws.reactive_force + ws.midpoint_reactive_force);
  return -1;
}

}  // namespace fish::sim
