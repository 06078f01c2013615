#pragma once
// The implicit midpoint's and the Rosenbrock-W method's square roots and divisions of every unit
// (Workspace::midpoint_geometry; docs/model.md section f), in a scalar reference and, on x86-64
// processors with AVX2, four units at a time. Internal to fish::sim.

#include "fish/sim/model.h"
#include "fish/sim/state.h"

namespace fish::sim {

// Every unit's |r| (length), 1 / |r| and the dashpot's unit direction p at the state (r = x_j -
// x_i, rdot = v_j - v_i; p is the predicted midpoint r_p = r + (dt / 2) rdot over |r_p|, or r / |r|
// when |r_p|^2 <= 1e-6 |r|^2), into five planes of num_units doubles: |r|, 1 / |r|, p_x, p_y, p_z.
// Four units to an AVX2 register when the processor has it, else UnitGeometriesReference: the
// same bits either way (IEEE square roots and divisions are exact to the bit, and every lane does
// the scalar code's operations in its order).
void UnitGeometries(const FishModel& model, const FishState& state, double dt, double* planes);

// Unit u's five values from the planes of num_units doubles, into geometry[0..4].
inline void UnitGeometryOf(const double* planes, int num_units, int u, double* geometry) {
  for (int k = 0; k < 5; ++k) geometry[k] = planes[k * num_units + u];
}

// The scalar reference of UnitGeometries (unit_geometry_test checks the two agree bit for bit).
void UnitGeometriesReference(const FishModel& model, const FishState& state, double dt,
                             double* planes);

// Every unit's |r| and 1 / |r| at the positions x (r = x_j - x_i, length units) into two planes
// of num_units doubles, lengths[0, n) and lengths[n, 2n) (the Rosenbrock-W method's units, at t
// and at its stage), four units to an AVX2 register when the processor has it, else
// UnitLengthsReference: the same bits either way.
void UnitLengths(const FishModel& model, const NodeMatrix& x, double* lengths);

// The scalar reference of UnitLengths (unit_geometry_test checks the two agree bit for bit).
void UnitLengthsReference(const FishModel& model, const NodeMatrix& x, double* lengths);

// Unit's squared length |r|^2 at x (r = x_j - x_i, (x x + y y) + z z), length units^2.
inline double UnitSquaredLength(const Unit& unit, const NodeMatrix& x) {
  return (x.row(unit.j) - x.row(unit.i)).squaredNorm();
}

// Whether a unit of squared length l2 and rest length l is outside [min2 l^2, max2 l^2].
inline bool OutsideLimits(double l2, double rest_length, double min2, double max2) {
  const double rest2 = rest_length * rest_length;
  return l2 > max2 * rest2 || l2 < min2 * rest2;
}

// Whether every unit's squared length |r|^2 (r = x_j - x_i, as (x x + y y) + z z) lies within
// [min2 l^2, max2 l^2], l its natural rest length (min2 and max2 the stretch limits' squared
// ratios; CheckCandidate in step.cpp finds and reports the first unit outside). Four units to an
// AVX2 register when the processor has it, else UnitsWithinLimitsReference: the same answer
// either way (the same products and comparisons, lane by lane).
bool UnitsWithinLimits(const FishModel& model, const NodeMatrix& x, double min2, double max2);

// The scalar reference of UnitsWithinLimits (unit_geometry_test checks the two agree).
bool UnitsWithinLimitsReference(const FishModel& model, const NodeMatrix& x, double min2,
                                double max2);

}  // namespace fish::sim
