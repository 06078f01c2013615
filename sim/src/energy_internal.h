#pragma once
// The energy account's two ways with the implicit midpoint's units (energy.cpp). Internal to
// fish::sim; the tests compare them.

#include "fish/sim/energy.h"

namespace fish::sim {

// How AccountStepEnergy computes the implicit midpoint's unit works (the other schemes' have one
// way).
enum class MidpointWork {
  // From what the step kept in the workspace: each unit's |r|, 1 / |r|, the dashpot's direction
  // (Workspace::midpoint_geometry) and geometric floor (Workspace::midpoint_floor), with the
  // blocks in scalars. What the public AccountStepEnergy does.
  kFromStep,
  // The reference: every unit's terms recomputed by MidpointUnitTerms.
  kRecomputed,
};

// AccountStepEnergy with the implicit midpoint's unit works computed the given way; both give the
// same bits (implicit_midpoint_assembly_test).
StepEnergy AccountStepEnergy(const FishModel& model, const StepParams& params,
                             const FishState& before, const FishState& after, const Workspace& ws,
                             EnergyScratch& scratch, MidpointWork unit_work);

}  // namespace fish::sim
