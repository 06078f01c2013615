#include "fish/sim/step.h"

#include <cmath>

#include "fish/sim/added_mass.h"
#include "fish/sim/resistive_force.h"
#include "fish/sim/unit_force.h"
#include "implicit_midpoint.h"
#include "rosenbrock_w.h"
#include "semi_implicit.h"
#include "unit_geometry.h"

namespace fish::sim {

// The matrix of Tu's system (semi_implicit.h).
void AssembleScalarMatrix(const FishModel& model, double dt, bool with_stiffness, Workspace& ws) {
  ws.system.SetZero();
  double* a = ws.system.band();
  const int n = model.num_nodes();
  const double inv_dt = 1.0 / dt;
  for (int i = 0; i < n; ++i) a[ws.system.Slot(i, i)] = model.masses[i] * inv_dt;
  if (!with_stiffness) return;
  const int num_units = model.num_units();
  for (int u = 0; u < num_units; ++u) {
    const UnitBandSlots& s = model.band_slots[u];
    const double dk = dt * ws.stiffness[u];
    a[s.ii] += dk;
    a[s.jj] += dk;
    a[s.ij] -= dk;
  }
}

// Tu's system (semi_implicit.h): the matrix above, and
//   B = F_ext + F_units + (M/dt) v,  with F_units = sum_j k_ij r_ij.
void AssembleSemiImplicit(const FishModel& model, double dt, const FishState& state,
                          Workspace& ws) {
  AssembleScalarMatrix(model, dt, true, ws);
  const int n = model.num_nodes();
  const double inv_dt = 1.0 / dt;
  for (int i = 0; i < n; ++i) {
    const double m_over_dt = model.masses[i] * inv_dt;
    ws.next_velocities.row(i) =
        ws.unit_force.row(i) + ws.water_force.row(i) + m_over_dt * state.velocities.row(i);
  }
}

namespace {

// Symplectic Euler velocities: v' = v + dt F / m.
void SymplecticVelocities(const FishModel& model, double dt, const FishState& state,
                          Workspace& ws) {
  const int n = model.num_nodes();
  for (int i = 0; i < n; ++i) {
    const double h = dt * model.inverse_masses[i];
    ws.next_velocities.row(i) =
        state.velocities.row(i) + h * (ws.unit_force.row(i) + ws.water_force.row(i));
  }
}

// Tu's scheme with Lighthill's added mass A (docs/model.md section o; added_mass.h): the system of
// AssembleSemiImplicit with the mass M (x) I_3 replaced by M (x) I_3 + A,
//   (P (x) I_3 + A / dt) v' = F + (M (x) I_3 + A) v / dt,
// P Tu's scalar matrix (M/dt + dt K~). Symplectic Euler is the same system without the
// stiffness (P = M/dt): (M + A)(v' - v) = dt F. A couples x, y and z within each station, so
// the solve is either Woodbury's on P's scalar factor or one 3n x 3n block-banded LDL^T.
// Returns -1 on success, else the row (node; -2 for the capacitance) that was not positive.
int SolveLighthill(const FishModel& model, const StepParams& params, const FishState& state,
                   Workspace& ws) {
  const double dt = params.dt, inv_dt = 1.0 / dt;
  const bool semi = params.integrator == Integrator::kSemiImplicit;
  NodeMatrix& rhs = ws.next_velocities;
  const int n = model.num_nodes();
  for (int i = 0; i < n; ++i)
    rhs.row(i) = ws.unit_force.row(i) + ws.water_force.row(i) + ws.reactive_force.row(i) +
                 (model.masses[i] * inv_dt) * state.velocities.row(i);
  AddAddedMassProduct(model, ws.reactive, state.velocities, inv_dt, rhs);

  if (params.added_mass_solver == AddedMassSolver::kBlockBand) {
    AssembleScalarMatrix(model, dt, semi, ws);
    ws.block_system.SetFromScalar(ws.system);
    AddAddedMassBlocks(model, ws.reactive, inv_dt, ws.block_system);
    if (const int bad = ws.block_system.FactorSolve(rhs); bad >= 0) return bad;
    return -1;
  }
  // Woodbury: P^-1 [b E] with the scalar P in one solve, then the rank-r correction.
  WoodburyScratch& w = ws.woodbury;
  SetWoodburyColumns(model, rhs, w);
  if (semi) {
    AssembleScalarMatrix(model, dt, true, ws);
    if (const int bad = ws.system.Factor(); bad >= 0) return bad;
    ws.system.Solve(w.columns.data(), static_cast<int>(w.columns.cols()), w.leading_chunks.data());
  } else {
    for (int i = 0; i < n; ++i) w.columns.row(i) *= dt * model.inverse_masses[i];
  }
  return WoodburyCorrect(model, ws.reactive, inv_dt, ws.woodbury, rhs) ? -1 : -2;
}

// Each ring's neighbours must stay on the side of its plane they had at rest: the height of
// each neighbouring station's centroid over the plane (along RingPlaneNormal), divided by its
// rest height, must stay positive. A body bent into a C keeps every ratio near 1 (0.74 or more
// in the shipped scenarios); a tail fin swung through its last ring makes one negative.
StepStatus CheckNotInverted(const FishModel& model, const NodeMatrix& x, StepStatus status) {
  const int count = static_cast<int>(model.stations.size());
  // Centroids of the stations behind, at and ahead of ring station j, each computed once.
  Vec3 behind = StationCentroid(x, model.stations[0]), here = StationCentroid(x, model.stations[1]);
  for (int j = 1; j + 1 < count; ++j) {
    const BackboneStation& st = model.stations[j];
    const Vec3 ahead = StationCentroid(x, model.stations[j + 1]);
    const Vec3 normal = RingPlaneNormal(x, model.rings[st.ring]).normalized();
    const double ratios[2] = {(ahead - here).dot(normal) / st.rest_height_ahead,
                              (behind - here).dot(normal) / st.rest_height_behind};
    for (int a = 0; a < 2; ++a) {
      if (!(ratios[a] > 0)) {
        status.kind = FailureKind::kInverted;
        status.station = j;
        status.node = a == 0 ? j + 1 : j - 1;
        status.value = ratios[a];
        return status;
      }
    }
    behind = here;
    here = ahead;
  }
  return status;
}

// Finite-value and unit-length checks on the candidate state at t + dt.
StepStatus CheckCandidate(const FishModel& model, const StretchLimits& limits,
                          const Workspace& ws) {
  StepStatus status;
  const int n = model.num_nodes();
  for (int i = 0; i < n; ++i) {
    const bool finite =
        ws.next_positions.row(i).allFinite() && ws.next_velocities.row(i).allFinite();
    if (!finite) {
      status.kind = FailureKind::kNonFinite;
      status.node = i;
      return status;
    }
  }
  const double max2 = limits.max_ratio * limits.max_ratio;
  const double min2 = limits.min_ratio * limits.min_ratio;
  // The first unit outside the limits, looked for only when UnitsWithinLimits finds one.
  const int num_units =
      UnitsWithinLimits(model, ws.next_positions, min2, max2) ? 0 : model.num_units();
  for (int u = 0; u < num_units; ++u) {
    const Unit& unit = model.units[u];
    const double l2 = UnitSquaredLength(unit, ws.next_positions);
    if (OutsideLimits(l2, unit.rest_length, min2, max2)) {
      const bool stretched = l2 > max2 * (unit.rest_length * unit.rest_length);
      status.kind = stretched ? FailureKind::kOverStretched : FailureKind::kOverCompressed;
      status.unit = u;
      status.value = std::sqrt(l2) / unit.rest_length;
      return status;
    }
  }
  return limits.refuse_inside_out ? CheckNotInverted(model, ws.next_positions, status) : status;
}

}  // namespace

void ComputeExplicitForces(const FishModel& model, const StepParams& params, const FinCommand& fins,
                           const NodeMatrix& positions, const NodeMatrix& velocities,
                           const NodeMatrix& drag_velocities, ReactiveScratch& reactive,
                           NodeMatrix& water_force, NodeMatrix& reactive_force,
                           NodeMatrix& fin_force) {
  if (params.water.model == WaterModel::kTaylor) {
    ComputeReactiveForces(model, positions, velocities, params.water, reactive, reactive_force);
    ComputeResistiveForces(model, drag_velocities, params.water, reactive, water_force);
  } else {
    ComputeWaterForces(model, positions, drag_velocities, params.water, water_force);
    if (HasReactiveForce(params.water.model))
      ComputeReactiveForces(model, positions, velocities, params.water, reactive, reactive_force);
  }
  // Pectoral-fin forces (docs/model.md section g), counted with the water forces.
  if (params.fins.enabled) {
    ComputeFinForces(model, positions, drag_velocities, params.water.current, params.fins, fins,
                     fin_force);
    water_force += fin_force;
  }
}

// Every integrator, in the order IntegratorNames lists them.
constexpr Integrator kIntegrators[] = {Integrator::kSemiImplicit, Integrator::kSymplectic,
                                       Integrator::kImplicitMidpoint, Integrator::kRosenbrockW};

const char* IntegratorName(Integrator integrator) {
  switch (integrator) {
    case Integrator::kSemiImplicit:
      return "semi-implicit";
    case Integrator::kSymplectic:
      return "symplectic";
    case Integrator::kImplicitMidpoint:
      return "implicit-midpoint";
    case Integrator::kRosenbrockW:
      return "rosenbrock-w";
  }
  return "?";
}

std::vector<std::string> IntegratorNames() {
  std::vector<std::string> names;
  for (Integrator i : kIntegrators) names.emplace_back(IntegratorName(i));
  return names;
}

double CommandSampleFraction(Integrator integrator) {
  return integrator == Integrator::kImplicitMidpoint || integrator == Integrator::kRosenbrockW
             ? 0.5
             : 0.0;
}

std::optional<Integrator> ParseIntegrator(std::string_view name) {
  for (Integrator i : kIntegrators)
    if (name == IntegratorName(i)) return i;
  return std::nullopt;
}

std::optional<Error> ValidateStepParams(const StepParams& p) {
  if (!(std::isfinite(p.dt) && p.dt > 0)) return Error{"dt must be > 0 s"};
  const TaylorParams& t = p.water.taylor;
  if (!(std::isfinite(t.kinematic_viscosity) && t.kinematic_viscosity > 0))
    return Error{"water kinematic_viscosity must be > 0"};
  if (!(std::isfinite(t.crossflow_drag) && t.crossflow_drag >= 0))
    return Error{"water crossflow_drag must be finite and >= 0"};
  if (!(std::isfinite(t.friction_factor) && t.friction_factor >= 0))
    return Error{"water friction_factor must be finite and >= 0"};
  if (!(std::isfinite(t.min_reynolds) && t.min_reynolds > 1))
    return Error{"water min_reynolds must be > 1"};
  if (!(std::isfinite(p.water.viscosity) && p.water.viscosity >= 0))
    return Error{"water viscosity must be finite and >= 0"};
  if (!p.water.current.allFinite()) return Error{"water current must be finite"};
  if (!(std::isfinite(p.limits.max_ratio) && p.limits.max_ratio > 1))
    return Error{"stretch limit max_ratio must be > 1"};
  if (!(p.limits.min_ratio >= 0 && p.limits.min_ratio < 1))
    return Error{"stretch limit min_ratio must be in [0, 1)"};
  return std::nullopt;
}

Workspace::Workspace(const FishModel& model)
    : rest_lengths(model.units.size()),
      stiffness(model.units.size(), 0.0),
      unit_force(NodeMatrix::Zero(model.num_nodes(), 3)),
      water_force(NodeMatrix::Zero(model.num_nodes(), 3)),
      next_velocities(NodeMatrix::Zero(model.num_nodes(), 3)),
      next_positions(NodeMatrix::Zero(model.num_nodes(), 3)),
      system(model.num_nodes(), model.half_bandwidth, model.profile_first_column),
      reactive_force(NodeMatrix::Zero(model.num_nodes(), 3)),
      reactive(model),
      woodbury(model),
      block_system(model.num_nodes(), model.half_bandwidth, model.profile_first_column),
      midpoint_floor(model.units.size(), 0.0),
      midpoint_geometry(5 * model.units.size(), 0.0),
      fin_force(NodeMatrix::Zero(model.num_nodes(), 3)),
      midpoint_positions(NodeMatrix::Zero(model.num_nodes(), 3)),
      midpoint_velocities(NodeMatrix::Zero(model.num_nodes(), 3)),
      midpoint_reactive(model),
      midpoint_water_force(NodeMatrix::Zero(model.num_nodes(), 3)),
      midpoint_reactive_force(NodeMatrix::Zero(model.num_nodes(), 3)),
      midpoint_fin_force(NodeMatrix::Zero(model.num_nodes(), 3)),
      midpoint_added_mass_force(NodeMatrix::Zero(model.num_nodes(), 3)),
      w_stage1(NodeMatrix::Zero(model.num_nodes(), 3)),
      w_stage2(NodeMatrix::Zero(model.num_nodes(), 3)),
      w_units(model.units.size(), RosenbrockWUnit{}) {
  for (size_t u = 0; u < model.units.size(); ++u) rest_lengths[u] = model.units[u].rest_length;
}

StepStatus Step(const FishModel& model, const StepParams& params, const MuscleCommand& command,
                FishState& state, Workspace& ws) {
  return Step(model, params, command, FinCommand{}, state, ws);
}

StepStatus Step(const FishModel& model, const StepParams& params, const MuscleCommand& command,
                const FinCommand& fins, FishState& state, Workspace& ws) {
  FISH_ASSERT(state.positions.rows() == model.num_nodes());
  FISH_ASSERT(ws.system.size() == model.num_nodes());
  StepStatus status;
  status.time = state.time;
  status.step = state.step;

  // Muscle rest lengths from the command (activations must lie in [0, 1]).
  for (int g = 0; g < static_cast<int>(command.values.size()); ++g) {
    const double a = command.values[g];
    if (!(a >= 0 && a <= 1)) {
      status.kind = FailureKind::kBadActivation;
      status.muscle_group = g;
      status.value = a;
      return status;
    }
  }
  MuscleRestLengths(model, command, ws.rest_lengths);

  // Tu's unit forces and effective stiffness at t (the implicit midpoint's and the Rosenbrock-W
  // method's assemblies have their own unit terms and need neither).
  const bool midpoint = params.integrator == Integrator::kImplicitMidpoint;
  const bool rosenbrock = params.integrator == Integrator::kRosenbrockW;
  if (!midpoint && !rosenbrock)
    ComputeUnitForces(model, state.positions, state.velocities, ws.rest_lengths, ws.stiffness,
                      ws.unit_force);

  // Water forces at t: Tu's face law, or (taylor) the reactive kernel's station frames and
  // Taylor's resistive force on the sections; the pectoral fins' counted with them.
  const bool reactive = HasReactiveForce(params.water.model);
  ComputeExplicitForces(model, params, fins, state.positions, state.velocities, state.velocities,
                        ws.reactive, ws.water_force, ws.reactive_force, ws.fin_force);

  // A factorisation that met a non-positive pivot fails the step at that node (row).
  auto not_positive_definite = [&status](int row) {
    status.kind = FailureKind::kNotPositiveDefinite;
    status.node = row;
    return status;
  };

  // The velocities at t + dt, with the added mass when the water has the reactive force.
  const double dt = params.dt;
  if (midpoint) {
    if (const int bad_row = SolveImplicitMidpoint(model, params, fins, state, reactive, ws);
        bad_row >= 0)
      return not_positive_definite(bad_row);
  } else if (rosenbrock) {
    if (const int bad_row = SolveRosenbrockW(model, params, fins, state, reactive, ws);
        bad_row >= 0)
      return not_positive_definite(bad_row);
  } else if (reactive) {
    if (const int bad_row = SolveLighthill(model, params, state, ws); bad_row != -1)
      return not_positive_definite(bad_row < 0 ? -1 : bad_row);
  } else if (params.integrator == Integrator::kSemiImplicit) {
    AssembleSemiImplicit(model, dt, state, ws);
    if (const int bad_row = ws.system.FactorSolve(ws.next_velocities); bad_row >= 0)
      return not_positive_definite(bad_row);
  } else {
    SymplecticVelocities(model, dt, state, ws);
  }

  // Positions at t + dt: x + dt v' (Tu's scheme, symplectic Euler) or x + dt (v + v') / 2 (the
  // implicit midpoint; the Rosenbrock-W method's y + (3/2) k1 + (1/2) k2 at gamma = 1/2).
  if (midpoint || rosenbrock)
    ws.next_positions = state.positions + (0.5 * dt) * (state.velocities + ws.next_velocities);
  else
    ws.next_positions = state.positions + dt * ws.next_velocities;

  // Check the candidate; commit only if it is sound.
  StepStatus check = CheckCandidate(model, params.limits, ws);
  if (!check.ok()) {
    check.time = status.time;
    check.step = status.step;
    return check;
  }
  state.positions = ws.next_positions;
  state.velocities = ws.next_velocities;
  state.activation = command;
  state.time = (state.time - static_cast<double>(state.step) * dt) +
               static_cast<double>(state.step + 1) * dt;  // t0 + steps x dt: no drift
  state.step += 1;
  return status;
}

}  // namespace fish::sim
