#pragma once
/// \file
/// The viscoelastic (Voigt) unit kernel (docs/model.md section c).

#include <cmath>
#include <vector>

#include "fish/sim/model.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// The two parts of a unit's effective stiffness k = (c e + gamma edot) / |r|, force / length.
struct UnitStiffness {
  double spring = 0.0;  ///< c e / |r|: elastic part.
  double damper = 0.0;  ///< gamma edot / |r|: viscous part.
};

/// Voigt unit between nodes i and j (docs/model.md section c): r = x_j - x_i, e = |r| - l,
/// edot = (v_j - v_i) . r / |r|, k = (c e + gamma edot) / |r|. The force on node i is k r and on
/// node j is -k r (equal and opposite, along the unit). r: length units; rdot: length units / s;
/// rest_length l: length units (> 0); stiffness c; damping gamma.
inline UnitStiffness UnitEffectiveStiffness(const Vec3& r, const Vec3& rdot, double rest_length,
                                            double stiffness, double damping) {
  const double length = std::sqrt(r.squaredNorm());
  const double inv_length = 1.0 / length;
  const double elongation = length - rest_length;
  const double elongation_rate = rdot.dot(r) * inv_length;
  return {stiffness * elongation * inv_length, damping * elongation_rate * inv_length};
}

/// Unit-force kernel over all units. Writes each unit's total effective stiffness k into
/// stiffness (size num_units) and accumulates the units' (elastic + viscous) forces on the nodes
/// into unit_force (zeroed first), force units. rest_lengths: current rest length
/// of every unit (muscles moved by MuscleRestLengths), length units. Four units to an AVX2
/// register where the processor has it, else ComputeUnitForcesReference: the same bits either way.
void ComputeUnitForces(const FishModel& model, const NodeMatrix& positions,
                       const NodeMatrix& velocities, const std::vector<double>& rest_lengths,
                       std::vector<double>& stiffness, NodeMatrix& unit_force);

/// The scalar reference of ComputeUnitForces, one unit at a time (unit_force_test checks the two
/// agree bit for bit); the same arguments and units.
void ComputeUnitForcesReference(const FishModel& model, const NodeMatrix& positions,
                                const NodeMatrix& velocities,
                                const std::vector<double>& rest_lengths,
                                std::vector<double>& stiffness, NodeMatrix& unit_force);

}  // namespace fish::sim
