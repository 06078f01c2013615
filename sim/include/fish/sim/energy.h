#pragma once
/// \file
/// The energy account of one step (issue 11, "Energy audit"): where every joule of the step went,
/// computed from the step's own discrete quantities so that it closes to round-off.
///
/// Energy units throughout: mass units x length units^2 / s^2 (the fish's own units; joules for
/// a fish in SI).
///
/// Why it closes. Every scheme of Step is, per node, M (v' - v) = dt F with F the force the step
/// actually applied (A the Lighthill added mass, taken at t, in the implicit solve):
///   Tu's semi-implicit:  F = F_water(t) + F_fins(t) + sum_units k(t) r_eff,  r_eff = r + dt rdot'
///                        (the implicit dt K~ v' turns each unit's k r into k r at t + dt),
///   symplectic Euler:    F = the same with r_eff = r (everything at t),
///   implicit midpoint:   F = F_water(t) + F_fins(t) + sum_units f_mid, f_mid the unit's
///                        linearised midpoint force (midpoint_unit.h), with x' = x + dt vbar,
///   Rosenbrock-W:        F = every force's mean over the two stages, less half the matrix's
///                        unit blocks on the stages' sum k1 + k2 and half the added mass's
///                        change on k1 (sim/src/rosenbrock_w.cpp), with x' = x + dt vbar,
///   Lighthill (any):     F gains F_reactive(t) (explicit) and the added mass's -A (v' - v) / dt.
/// With the mean velocity vbar = (v + v') / 2, the change in kinetic energy is exactly
///   T' - T = 1/2 sum m (v'^2 - v^2) = sum m (v' - v) . vbar = sum_terms dt F_term . vbar,
/// so each term's work is W = dt F_term . vbar and the works add up to T' - T in exact
/// arithmetic, for every scheme. The added mass's work is -vbar^T A (v' - v) =
/// -(1/2)(v'^T A v' - v^T A v): minus the change in the water's kinetic energy at the step's A.
///
/// The units' force splits into the spring part (c e / |r|) and the dashpot part
/// (gamma edot / |r|). The spring's work is then split again against its energy
/// U = sum 1/2 c (|r| - l0)^2: the muscles move l0 at the start of the step (from the last
/// step's activation to this one's), which changes U at fixed length by the muscles' work
///   W_muscle = U(x, l0_new) - U(x, l0_old),
/// and over the step the spring does W_spring against U(x', l0_new) - U(x, l0_new). A discrete
/// step does not do exactly that: the difference
///   W_integrator = W_spring + (U(x', l0_new) - U(x, l0_new))
/// is the time discretisation's own energy (negative: numerical dissipation), O(dt^2) per step.
/// So the budget of the step is, exactly up to round-off (residual):
///   (T' - T) + (U' - U) = W_muscle + W_damping + W_resistive + W_fins + W_reactive
///                         + W_added_mass + W_integrator + residual.

#include <vector>

#include "fish/sim/model.h"
#include "fish/sim/state.h"
#include "fish/sim/step.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// One step's energy account. Works are done on the body over the step (negative: the body loses
/// energy to that term); energies are at the step's start. Energy units (file comment).
struct StepEnergy {
  double spring = 0.0;     ///< W_spring: the units' elastic forces (springs, rest lengths moved).
  double damping = 0.0;    ///< W_damping: the units' dashpots (dissipation when negative).
  double resistive = 0.0;  ///< W_resistive: ComputeWaterForces' force (the faces; not the fins).
  double fins = 0.0;       ///< W_fins: the pectoral fins (0 while they are off).
  double reactive = 0.0;   ///< W_reactive: Lighthill's explicit reactive force (0 in Tu's water).
  /// W_added_mass: the added mass's inertia, -vbar^T A (v' - v) (0 in Tu's water).
  double added_mass = 0.0;
  /// W_thrust = dt F . (vbar_c - U): the reactive water's whole force F = sum_i (F_reactive,i +
  /// F_added_mass,i) on the centre of mass's mean velocity vbar_c relative to the current U,
  /// the thrust power T U of Lighthill (1971) over the step (0 in Tu's water). Not a separate
  /// force: a part of W_reactive + W_added_mass (below).
  double thrust = 0.0;
  /// W_undulation = dt sum_i F_i . (vbar_i - vbar_c): the same force on the body's motion
  /// about its centre of mass; -W_undulation is the work the undulation does on the water,
  /// Lighthill's P. W_reactive + W_added_mass = W_thrust + W_undulation + dt F . U.
  double undulation = 0.0;
  double muscle = 0.0;  ///< W_muscle = U(x, l0_new) - U(x, l0_old): the muscles' active work.
  /// W_integrator = W_spring + U(x', l0_new) - U(x, l0_new): energy the discrete step makes
  /// (positive) or destroys (negative) beyond the forces' work; O(dt^2) per step.
  double integrator = 0.0;
  double kinetic_change = 0.0;  ///< T' - T, T = 1/2 sum m v^2 (the body).
  double elastic_change = 0.0;  ///< U' - U = U(x', l0_new) - U(x, l0_old).
  /// (T' - T) - (W_spring + W_damping + W_resistive + W_fins + W_reactive + W_added_mass): zero
  /// in exact arithmetic, so round-off of the step's solve and of these sums.
  double residual = 0.0;
  double kinetic = 0.0;  ///< T at the step's start.
  double elastic = 0.0;  ///< U at the step's start (rest lengths of the state's activation).
  /// The water's added-mass kinetic energy at the step's start, 1/2 (v - U)^T A (v - U) with U
  /// the current (Lighthill; 0 in Tu's water).
  double water_kinetic = 0.0;
};

/// Scratch of AccountStepEnergy, allocated once for a model (the account then allocates
/// nothing).
struct EnergyScratch {
  /// Allocates every buffer for the model.
  explicit EnergyScratch(const FishModel& model);
  std::vector<double> old_rest_lengths;  ///< Rest lengths of `before`'s activation, length.
  NodeMatrix mean_velocity;              ///< vbar = (v + v') / 2, length / s.
  NodeMatrix velocity_change;            ///< v' - v, length / s.
  NodeMatrix product;                    ///< A (v' - v) or A (v - U), mass x length / s.
  /// Rosenbrock-W: each unit's |r'| at t + dt (length) and, after those, 1 / |r'|: the roots first,
  /// in a loop of their own (UnitLengths).
  std::vector<double> new_lengths;
  NodeMatrix stage_sum;  ///< Rosenbrock-W: the stages' k1 + k2, length / s.
};

/// The energy account of the step that took `before` to `after` (Step succeeded on them with
/// these params and this workspace, which still holds that step's buffers). Call it right after
/// Step; it reads the workspace and both states and changes nothing but scratch. Allocates
/// nothing. It re-evaluates every unit's spring and dashpot, about the work of ComputeUnitForces;
/// for the implicit midpoint from the step's own |r|, 1 / |r|, dashpot directions and geometric
/// floors in the workspace (Workspace::midpoint_geometry, midpoint_floor), which must therefore
/// be that step's.
StepEnergy AccountStepEnergy(const FishModel& model, const StepParams& params,
                             const FishState& before, const FishState& after, const Workspace& ws,
                             EnergyScratch& scratch);

}  // namespace fish::sim
