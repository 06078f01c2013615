#pragma once
// The energy account's implicit-midpoint unit terms (energy.cpp's UnitTerms, its fast path) four
// units to an AVX2 register. Internal to fish::sim.

#include <vector>

#include "fish/sim/model.h"
#include "fish/sim/step.h"

namespace fish::sim {

// The per-unit terms: the spring's and the dashpot's work (energy.cpp's FastMidpointUnitWork),
// then the elastic energy, the muscles' work, the elastic change and the integrator's term, as
// UnitTerms adds them.
enum UnitTermPlane { kSpringWork, kDamperWork, kElastic, kMuscle, kElasticChange, kIntegrator };
constexpr int kUnitTermPlanes = 6;

// Whether FourUnitTermsAvx2 can run here (the processor has AVX2).
bool HasFourUnitTerms();

// The terms of units u0 .. u0 + 3 (u0 + 3 < num_units) into terms[4 * k + b] (k a UnitTermPlane,
// b the unit's place in the four), each lane doing the scalar code's operations in its order, so
// the same bits. positions: before and after the step; mean_velocity (v + v') / 2;
// old_rest_lengths those of the activation before the step; ws the step's workspace (its rest
// lengths, geometry, floors). Only where HasFourUnitTerms().
void FourUnitTermsAvx2(const FishModel& model, double dt, int u0, const NodeMatrix& positions,
                       const NodeMatrix& new_positions, const NodeMatrix& mean_velocity,
                       const std::vector<double>& old_rest_lengths, const Workspace& ws,
                       double* terms);

}  // namespace fish::sim
