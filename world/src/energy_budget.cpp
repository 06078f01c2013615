#include "fish/world/energy_budget.h"

namespace fish::world {

const char* EnergyTermKey(EnergyTerm term) {
  switch (term) {
    case EnergyTerm::kMuscle:
      return "muscle_work";
    case EnergyTerm::kResistive:
      return "resistive_work";
    case EnergyTerm::kReactive:
      return "reactive_work";
    case EnergyTerm::kAddedMass:
      return "reactive_added_mass_work";
    case EnergyTerm::kThrust:
      return "thrust_work";
    case EnergyTerm::kUndulation:
      return "undulation_work";
    case EnergyTerm::kFins:
      return "fin_work";
    case EnergyTerm::kDamping:
      return "damping_work";
    case EnergyTerm::kIntegrator:
      return "integrator_work";
    case EnergyTerm::kDeltaKinetic:
      return "delta_kinetic";
    case EnergyTerm::kDeltaElastic:
      return "delta_elastic";
    case EnergyTerm::kResidual:
      return "residual";
  }
  return "";
}

void AddStepEnergy(const sim::StepEnergy& e, Ledger& totals) {
  At(totals, EnergyTerm::kMuscle) += e.muscle;
  At(totals, EnergyTerm::kResistive) += e.resistive;
  // The reactive water: its explicit force and the added mass's inertia, both.
  At(totals, EnergyTerm::kReactive) += e.reactive + e.added_mass;
  At(totals, EnergyTerm::kAddedMass) += e.added_mass;
  At(totals, EnergyTerm::kThrust) += e.thrust;
  At(totals, EnergyTerm::kUndulation) += e.undulation;
  At(totals, EnergyTerm::kFins) += e.fins;
  At(totals, EnergyTerm::kDamping) += e.damping;
  At(totals, EnergyTerm::kIntegrator) += e.integrator;
  At(totals, EnergyTerm::kDeltaKinetic) += e.kinetic_change;
  At(totals, EnergyTerm::kDeltaElastic) += e.elastic_change;
  At(totals, EnergyTerm::kResidual) += e.residual;
}

}  // namespace fish::world
