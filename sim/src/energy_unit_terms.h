#pragma once
// The energy account's implicit-midpoint unit terms (energy.cpp's UnitTerms, its fast path) four
// units to an AVX2 register. Internal to fish::sim.

#include <vector>

#include "fish/sim/model.h"
#include "fish/sim/step.h"

namespace fish::sim {

// The per-unit terms, one plane of num_units doubles each: the spring's and the dashpot's work
// (energy.cpp's FastMidpointUnitWork), then the elastic energy, the muscles' work, the elastic
// change and the integrator's term, as UnitTerms adds them.
enum UnitTermPlane { kSpringWork, kDamperWork, kElastic, kMuscle, kElasticChange, kIntegrator };
constexpr int kUnitTermPlanes = 6;

// Fills planes[k * num_units + u] (k a UnitTermPlane) for every unit u below the count it
// returns: a multiple of 4, or 0 when the processor has no AVX2 (the caller does the rest
// unit by unit). Each lane does the scalar code's operations in its order, so the same bits.
// positions: before and after the step; mean_velocity (v + v') / 2; old_rest_lengths those of
// the activation before the step; ws the step's workspace (its rest lengths, geometry, floors).
int MidpointUnitTermsAvx2(const FishModel& model, double dt, const NodeMatrix& positions,
                          const NodeMatrix& new_positions, const NodeMatrix& mean_velocity,
                          const std::vector<double>& old_rest_lengths, const Workspace& ws,
                          double* planes);

}  // namespace fish::sim
