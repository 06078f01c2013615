#pragma once
/// \file
/// One time step of the fish (docs/architecture.md section 2): muscle rest lengths -> unit forces
/// and effective stiffness -> water forces -> assemble -> solve -> update -> check.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fish/sim/added_mass.h"
#include "fish/sim/band_ldlt.h"
#include "fish/sim/block_band_ldlt.h"
#include "fish/sim/model.h"
#include "fish/sim/muscle.h"
#include "fish/sim/pectoral_fin.h"
#include "fish/sim/reactive_force.h"
#include "fish/sim/result.h"
#include "fish/sim/state.h"
#include "fish/sim/water_force.h"

namespace fish::sim {

/// Time integrators.
enum class Integrator {
  /// Tu's semi-implicit Euler (docs/model.md section f): the effective stiffness of every unit
  /// taken at t, the velocities at t + dt from (M/dt + dt K~) v' = F_ext + F_units + (M/dt) v, one
  /// symmetric banded solve with three right-hand sides, then x' = x + dt v'.
  kSemiImplicit,
  /// Symplectic (explicit) Euler: v' = v + dt F(x, v) / m, then x' = x + dt v'.
  kSymplectic,
  /// The implicit midpoint rule, second order in the units (docs/model.md section f): x' = x +
  /// dt (v + v') / 2 and (M + A)(v' - v) = dt F, the units' force at t + dt/2 linearised in v'
  /// with its full 3 x 3 Jacobian (one Newton step; midpoint_unit.h); then the explicit forces
  /// again with the body at the midpoint the first solve predicts (the reactive force and the
  /// added mass there, the drag's faces and frames there at the velocities of t; a second solve
  /// with the same factor), and the command at t + dt/2 (CommandSampleFraction): second order
  /// but for the drag's velocity dependence (docs/results.md); symmetric solves banded in 3 x 3
  /// blocks (BlockBandLdlt).
  kImplicitMidpoint,
  /// A two-stage Rosenbrock-W method, second order whatever its matrix (docs/model.md section
  /// f): two linear solves with one factor of the implicit midpoint's matrix (the units' Jacobian
  /// with the geometric term clamped at 0, Lighthill's added mass at t), every force (the units',
  /// the water's, the fins' and the reactive force) evaluated in full at t and at the state
  /// the first solve predicts for t + dt, x' = x + dt (v + v') / 2, and the command at t + dt/2
  /// (CommandSampleFraction). Its stability function on a linear system is the midpoint's.
  kRosenbrockW,
};
/// "semi-implicit", "symplectic", "implicit-midpoint" or "rosenbrock-w".
const char* IntegratorName(Integrator integrator);
/// Every IntegratorName, in the enum's order (for choice lists and error messages).
std::vector<std::string> IntegratorNames();
/// Parses an IntegratorName; nullopt for anything else.
std::optional<Integrator> ParseIntegrator(std::string_view name);
/// Where in a step the integrator takes the muscle command, as a fraction of dt: 0.5 for the
/// implicit midpoint and the Rosenbrock-W method (their command is the one at t + dt/2), 0 for
/// the others (at t).
double CommandSampleFraction(Integrator integrator);

/// Limits on unit lengths, as ratios of the current length to the natural rest length. A step
/// that leaves any unit outside them has failed (the body is tearing or collapsing).
struct StretchLimits {
  double max_ratio = 2.0;  ///< Over-stretched above this; > 1.
  double min_ratio = 0.2;  ///< Over-compressed below this; in [0, 1).
  /// Fail a step that turns the body inside out (FailureKind::kInverted).
  bool refuse_inside_out = true;
};

/// Integration parameters.
struct StepParams {
  double dt = 0.01;                                   ///< Time step, s; > 0.
  Integrator integrator = Integrator::kSemiImplicit;  ///< Which scheme.
  WaterParams water;                                  ///< The water.
  StretchLimits limits;                               ///< Failure thresholds.
  PectoralFinParams fins;                             ///< The pectoral fins (off by default).
  /// Lighthill: how the system with the added mass is solved (both exact; added_mass.h).
  AddedMassSolver added_mass_solver = AddedMassSolver::kWoodbury;
};

/// Checks dt > 0, finite water values, viscosity >= 0 and sensible limits.
std::optional<Error> ValidateStepParams(const StepParams& params);

/// Why a step failed.
enum class FailureKind {
  kNone,                 ///< The step succeeded.
  kBadActivation,        ///< An activation is not finite or outside [0, 1].
  kNonFinite,            ///< A node position or velocity became NaN or infinite.
  kOverStretched,        ///< A unit's length exceeded max_ratio x its natural length.
  kOverCompressed,       ///< A unit's length fell below min_ratio x its natural length.
  kNotPositiveDefinite,  ///< The step's system matrix lost positive definiteness.
  /// The body turned inside out: a station's centroid crossed to the other side of a
  /// neighbouring ring's plane (BackboneStation::rest_height_ahead). No unit need change its
  /// length for that (the tail fin can swing through its last ring like a hinge), so the
  /// stretch limits alone do not see it.
  kInverted,
};

/// The outcome of a step. On failure the state is left exactly as it was before the step.
struct StepStatus {
  FailureKind kind = FailureKind::kNone;  ///< kNone on success.
  int node = -1;                          ///< Offending node (kNonFinite, kNotPositiveDefinite).
  int unit = -1;                          ///< Offending unit (stretch failures).
  int muscle_group = -1;                  ///< Offending MuscleCommand index (kBadActivation).
  /// kInverted: index into FishModel::stations of the ring whose plane was crossed; `node` is
  /// then the index of the station that crossed it, and `value` its height over the rest height.
  int station = -1;
  double value = 0.0;     ///< Offending value (a ratio, an activation, ...).
  double time = 0.0;      ///< Time at the start of the failed step, s.
  std::int64_t step = 0;  ///< Index of the failed step.

  /// True when the step succeeded.
  bool ok() const { return kind == FailureKind::kNone; }
  /// One sentence: what failed, where and when, e.g.
  /// "step 812 (t = 8.12 s): unit 86 (other, nodes 21-22) stretched to 2.31 x its rest length".
  std::string Describe(const FishModel& model) const;
};

/// Rosenbrock-W: one unit's terms of the last step, which the energy account reads
/// (sim/src/rosenbrock_w.cpp).
struct RosenbrockWUnit {
  /// The spring's Jacobian at t is H = along r^ r^T + across I: along = c (1 - g+) and
  /// across = c g+, g+ = max(e / |r|, 0) (force / length).
  double along;
  double across;            ///< See `along`, force / length.
  double length;            ///< |r| at t, length.
  double axis[3];           ///< The unit's direction r^ at t (unit vector).
  double jacobian_rdot[3];  ///< H rdot at t, force / time.
  double spring_sum[3];  ///< The spring's force on node i at the two stages, summed, force units.
  double damper_sum[3];  ///< The dashpot's force on node i at the two stages, summed, force units.
};

/// Per-step scratch and per-term force buffers, allocated once for a model; Step never
/// allocates. Lifetime: tied to the model it was made for. Buffers hold the last step's values.
struct Workspace {
  /// Allocates every buffer for the model.
  explicit Workspace(const FishModel& model);

  std::vector<double> rest_lengths;  ///< Current rest length of each unit, length units.
  /// Tu's scheme and symplectic Euler: the effective stiffness k of each unit at t, force units
  /// per length unit (the implicit midpoint and the Rosenbrock-W method leave it alone).
  std::vector<double> stiffness;
  /// Tu's scheme and symplectic Euler: the viscoelastic unit forces at t, force units (the
  /// implicit midpoint and the Rosenbrock-W method leave them alone: their units' forces are in
  /// their systems' right-hand sides).
  NodeMatrix unit_force;
  /// Hydrodynamic face forces at t (the implicit midpoint and the Rosenbrock-W method: as
  /// applied, the latter the two stages' mean), force units.
  NodeMatrix water_force;
  NodeMatrix next_velocities;  ///< Right-hand side, then the solved velocities at t + dt.
  NodeMatrix next_positions;   ///< Positions at t + dt.
  BandLdlt system;             ///< The semi-implicit system matrix (band storage).
  /// Lighthill: explicit reactive forces at t (the implicit midpoint and the Rosenbrock-W method:
  /// as applied, the latter the two stages' mean), force units.
  NodeMatrix reactive_force;
  /// Lighthill: per-station scratch, with each station's added mass and normal at t.
  ReactiveScratch reactive;
  WoodburyScratch woodbury;  ///< Lighthill, AddedMassSolver::kWoodbury: the r x r solve.
  /// Lighthill, kBlockBand, the implicit midpoint and the Rosenbrock-W method: the 3n x 3n system
  /// in 3 x 3 blocks.
  BlockBandLdlt block_system;
  /// Implicit midpoint: each unit's geometric floor (MidpointGeometricFloor, dimensionless) for
  /// the time step midpoint_floor_dt, kept while dt stays the same (it depends on the model and
  /// dt only).
  std::vector<double> midpoint_floor;
  double midpoint_floor_dt = 0.0;  ///< The dt of midpoint_floor, s; 0 until the first step.
  /// Implicit midpoint, scratch: each unit's |r| (length), 1 / |r| and the dashpot's unit
  /// direction p at t, in five planes of num_units doubles (|r|, 1 / |r|, p_x, p_y, p_z); the
  /// Rosenbrock-W method's |r| and 1 / |r| (UnitLengths) in the first two planes.
  std::vector<double> midpoint_geometry;
  /// Pectoral-fin forces at t, force units (zero while the fins are off). Step adds them to
  /// water_force, which then holds the faces' and the fins' hydrodynamic forces together.
  NodeMatrix fin_force;
  /// Implicit midpoint, the forces' second pass (scratch): the predicted midpoint's positions
  /// and velocities, the reactive kernel's stations there, and the water's, fins' and reactive
  /// forces there, force units (after the step: those at t). The Rosenbrock-W method's second
  /// stage uses them the same way (after its step: the second stage's forces; the positions
  /// buffer then holds A(stage) k1 / dt).
  NodeMatrix midpoint_positions, midpoint_velocities;
  ReactiveScratch midpoint_reactive;
  NodeMatrix midpoint_water_force, midpoint_reactive_force, midpoint_fin_force;
  /// Implicit midpoint with the added mass: the right-hand side's (A(t) - A(t + dt/2)) (v' - v)
  /// / dt that takes the added mass to the midpoint, force units (the energy audit counts its
  /// work with the added mass's).
  NodeMatrix midpoint_added_mass_force;
  /// Rosenbrock-W: the stages' velocity increments k1 and k2 (velocity units; v' = v + (3/2) k1 +
  /// (1/2) k2) and each unit's terms. The method also uses the midpoint's buffers above: the
  /// second stage's state and forces, and midpoint_added_mass_force for the added mass's
  /// correction -(A(stage) - A(t)) k1 / (2 dt).
  NodeMatrix w_stage1, w_stage2;
  std::vector<RosenbrockWUnit> w_units;
};

/// The explicit forces on the nodes at `positions`: the water's (Tu's face law, or under taylor
/// Taylor's resistive force on the reactive kernel's sections) and, when params.fins.enabled, the
/// pectoral fins' at the angles `fins` into water_force (fin_force holds the fins' part), both at
/// drag_velocities, and, when the water has it, Lighthill's explicit reactive force at
/// `velocities` into reactive_force with the stations' frames and added mass in `reactive`. Force
/// units; allocates nothing. Step takes them at t (both velocities those of t); the implicit
/// midpoint's second pass takes them at the predicted midpoint, its velocities for the reactive
/// force and those of t for the drag.
void ComputeExplicitForces(const FishModel& model, const StepParams& params, const FinCommand& fins,
                           const NodeMatrix& positions, const NodeMatrix& velocities,
                           const NodeMatrix& drag_velocities, ReactiveScratch& reactive,
                           NodeMatrix& water_force, NodeMatrix& reactive_force,
                           NodeMatrix& fin_force);

/// Advances state by params.dt under the given muscle command. On success the state holds the
/// new time, step, positions, velocities and activation; on failure it is unchanged and the
/// status says what went wrong. The workspace must have been made for this model.
StepStatus Step(const FishModel& model, const StepParams& params, const MuscleCommand& command,
                FishState& state, Workspace& workspace);

/// The same with the pectoral fins set at the given angles (used when params.fins.enabled; the
/// overload above passes both fins at 0).
StepStatus Step(const FishModel& model, const StepParams& params, const MuscleCommand& command,
                const FinCommand& fins, FishState& state, Workspace& workspace);

}  // namespace fish::sim
