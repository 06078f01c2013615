#pragma once
/// \file
/// The energy budget of a run (summary.json's `energy`): every step's sim::StepEnergy added into
/// running totals, which the BeatMeter also differences per beat (Ledger). Energy in the fish's
/// units, mass units x length units^2 / s^2 (docs/energy.md).

#include "fish/sim/energy.h"
#include "fish/world/beat_meter.h"

namespace fish::world {

/// The budget's terms, in the order of their Ledger entries and of the summary's keys. Works are
/// done on the body (negative: it loses energy to the term). Over any stretch of steps
///   delta_kinetic + delta_elastic = muscle + resistive + reactive + fins + damping + integrator
///                                   + residual,
/// with residual round-off (sim/include/fish/sim/energy.h), and reactive = thrust + undulation
/// (+ the reactive force's work on the current, when there is one).
enum class EnergyTerm {
  kMuscle,     ///< muscle_work: the muscles' rest-length changes (sim::StepEnergy::muscle).
  kResistive,  ///< resistive_work: the resistive water (face law; not the fins).
  kReactive,   ///< reactive_work: Lighthill's explicit reactive force plus the added mass.
  kAddedMass,  ///< reactive_added_mass_work: the added mass's inertia, a part of kReactive.
  /// thrust_work: the reactive water's force on the centre of mass's motion relative to the
  /// water (T U dt; a part of kReactive, sim::StepEnergy::thrust).
  kThrust,
  /// undulation_work: the reactive water's force on the motion about the centre of mass (minus
  /// the undulation's work on the water, Lighthill's P; a part of kReactive).
  kUndulation,
  kFins,          ///< fin_work: the pectoral fins.
  kDamping,       ///< damping_work: the units' dashpots (minus the dissipation).
  kIntegrator,    ///< integrator_work: the time discretisation's own energy.
  kDeltaKinetic,  ///< delta_kinetic: change of the body's kinetic energy.
  kDeltaElastic,  ///< delta_elastic: change of the units' elastic energy.
  kResidual,      ///< residual: the budget's left side minus its right, round-off.
};

static_assert(static_cast<int>(EnergyTerm::kResidual) + 1 == kLedgerSize,
              "one Ledger entry per EnergyTerm");

/// The summary key of a term (e.g. "muscle_work").
const char* EnergyTermKey(EnergyTerm term);

/// A term's entry in a Ledger.
inline double& At(Ledger& ledger, EnergyTerm term) { return ledger[static_cast<size_t>(term)]; }

/// Adds one step's account to running totals.
void AddStepEnergy(const sim::StepEnergy& e, Ledger& totals);

}  // namespace fish::world
