#include "fish/sim/step.h"

#include <Eigen/Cholesky>
#include <cmath>

#include "fish/sim/unit_force.h"

namespace fish::sim {
namespace {

// Assembles the matrix of Tu's system (reference sections f and m), divided through by dt,
// into workspace.system: A = M/dt + dt K~,  K~_ii = sum_j k_ij, K~_ij = -k_ij.
void AssembleScalarMatrix(const FishModel& model, double dt, Workspace& ws) {
  ws.system.SetZero();
  double* a = ws.system.band();
  const int n = model.num_nodes();
  const double inv_dt = 1.0 / dt;
  for (int i = 0; i < n; ++i) a[ws.system.Slot(i, i)] = model.masses[i] * inv_dt;
  const int num_units = model.num_units();
  for (int u = 0; u < num_units; ++u) {
    const UnitBandSlots& s = model.band_slots[u];
    const double dk = dt * ws.stiffness[u];
    a[s.ii] += dk;
    a[s.jj] += dk;
    a[s.ij] -= dk;
  }
}

// Assembles Tu's system: the matrix above, and
//   B = F_ext + F_units + (M/dt) v,  with F_units = sum_j k_ij r_ij,
// written into workspace.next_velocities (solved in place).
void AssembleSemiImplicit(const FishModel& model, double dt, const FishState& state,
                          Workspace& ws) {
  AssembleScalarMatrix(model, dt, ws);
  const int n = model.num_nodes();
  const double inv_dt = 1.0 / dt;
  for (int i = 0; i < n; ++i) {
    const double m_over_dt = model.masses[i] * inv_dt;
    ws.next_velocities.row(i) =
        ws.unit_force.row(i) + ws.water_force.row(i) + m_over_dt * state.velocities.row(i);
  }
}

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

// Tu's scheme with the added mass of the reactive model (reference section o): the same system
// as AssembleSemiImplicit with each node's mass m_i I replaced by m_i I + A_i (A_i its 3 x 3
// added-mass block), so x, y and z couple and the solve is one 3n x 3n system banded in 3 x 3
// blocks: A = S (x) I_3 + blockdiag(A_i / dt), S Tu's scalar matrix (diagonal m_i/dt + dt sum_j
// k_ij, off-diagonal -dt k_ij); right-hand side F + (m_i I + A_i) v_i / dt.
void AssembleLighthill(const FishModel& model, double dt, const FishState& state, Workspace& ws) {
  AssembleScalarMatrix(model, dt, ws);
  const double inv_dt = 1.0 / dt;
  ws.block_system.SetFromScalar(ws.system, ws.added_mass.data(), inv_dt);
  const int n = model.num_nodes();
  for (int i = 0; i < n; ++i) {
    const double* am = ws.added_mass.data() + 9 * i;
    const Vec3 vi = state.velocities.row(i).transpose();
    Vec3 momentum = model.masses[i] * vi;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) momentum[r] += am[3 * r + c] * vi[c];
    ws.next_velocities.row(i) = ws.unit_force.row(i) + ws.water_force.row(i) +
                                ws.reactive_force.row(i) + inv_dt * momentum.transpose();
  }
}

// Symplectic Euler with the added mass: (m_i I + A_i)(v' - v) = dt F_i, one 3 x 3 solve a node.
bool SymplecticLighthillVelocities(const FishModel& model, double dt, const FishState& state,
                                   Workspace& ws) {
  for (int i = 0; i < model.num_nodes(); ++i) {
    Eigen::Matrix3d mass = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
        ws.added_mass.data() + 9 * i);
    mass.diagonal().array() += model.masses[i];
    const Vec3 f =
        (ws.unit_force.row(i) + ws.water_force.row(i) + ws.reactive_force.row(i)).transpose();
    const Eigen::LLT<Eigen::Matrix3d> llt(mass);
    if (llt.info() != Eigen::Success) return false;
    ws.next_velocities.row(i) = state.velocities.row(i) + dt * llt.solve(f).transpose();
  }
  return true;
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
  const int num_units = model.num_units();
  for (int u = 0; u < num_units; ++u) {
    const Unit& unit = model.units[u];
    const double l2 = (ws.next_positions.row(unit.j) - ws.next_positions.row(unit.i)).squaredNorm();
    const double rest2 = unit.rest_length * unit.rest_length;
    if (l2 > max2 * rest2 || l2 < min2 * rest2) {
      status.kind = l2 > max2 * rest2 ? FailureKind::kOverStretched : FailureKind::kOverCompressed;
      status.unit = u;
      status.value = std::sqrt(l2) / unit.rest_length;
      return status;
    }
  }
  return status;
}

}  // namespace

const char* IntegratorName(Integrator integrator) {
  return integrator == Integrator::kSemiImplicit ? "semi-implicit" : "symplectic";
}

std::optional<Integrator> ParseIntegrator(std::string_view name) {
  if (name == "semi-implicit") return Integrator::kSemiImplicit;
  if (name == "symplectic") return Integrator::kSymplectic;
  return std::nullopt;
}

std::optional<Error> ValidateStepParams(const StepParams& p) {
  if (!(std::isfinite(p.dt) && p.dt > 0)) return Error{"dt must be > 0 s"};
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
      added_mass(static_cast<size_t>(9 * model.num_nodes()), 0.0),
      reactive(model),
      block_system(model.num_nodes(), model.half_bandwidth, model.profile_first_column),
      fin_force(NodeMatrix::Zero(model.num_nodes(), 3)) {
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

  // Unit forces and effective stiffness at t.
  ComputeUnitForces(model, state.positions, state.velocities, ws.rest_lengths, ws.stiffness,
                    ws.unit_force);

  // Water forces at t.
  ComputeWaterForces(model, state.positions, state.velocities, params.water, ws.water_force);

  // Pectoral-fin forces at t (reference section g), counted with the water forces.
  if (params.fins.enabled) {
    ComputeFinForces(model, state.positions, state.velocities, params.water.current, params.fins,
                     fins, ws.fin_force);
    ws.water_force += ws.fin_force;
  }

  // A factorisation that met a non-positive pivot fails the step at that node (row).
  auto not_positive_definite = [&status](int row) {
    status.kind = FailureKind::kNotPositiveDefinite;
    status.node = row;
    return status;
  };

  // Reactive forces at t (Lighthill only).
  const double dt = params.dt;
  if (params.water.model == WaterModel::kLighthill) {
    ComputeReactiveForces(model, state.positions, state.velocities, params.water, ws.reactive,
                          ws.reactive_force, ws.added_mass);
    // Velocities at t + dt with the added mass: block solve or per-node 3 x 3 solves.
    if (params.integrator == Integrator::kSemiImplicit) {
      AssembleLighthill(model, dt, state, ws);
      if (const int bad_row = ws.block_system.Factor(); bad_row >= 0)
        return not_positive_definite(bad_row);
      ws.block_system.Solve(ws.next_velocities);
    } else if (!SymplecticLighthillVelocities(model, dt, state, ws)) {
      return not_positive_definite(-1);
    }
  } else if (params.integrator == Integrator::kSemiImplicit) {
    AssembleSemiImplicit(model, dt, state, ws);
    if (const int bad_row = ws.system.Factor(); bad_row >= 0) return not_positive_definite(bad_row);
    ws.system.Solve(ws.next_velocities);
  } else {
    SymplecticVelocities(model, dt, state, ws);
  }

  // Positions at t + dt.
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
  state.time += dt;
  state.step += 1;
  return status;
}

}  // namespace fish::sim
