#include "fish/sim/unit_force.h"

namespace fish::sim {

void ComputeUnitForces(const FishModel& model, const NodeMatrix& positions,
                       const NodeMatrix& velocities, const std::vector<double>& rest_lengths,
                       std::vector<double>& stiffness, NodeMatrix& unit_force) {
  unit_force.setZero();
  const int num_units = model.num_units();
  for (int u = 0; u < num_units; ++u) {
    const Unit& unit = model.units[u];
    const Vec3 r = positions.row(unit.j) - positions.row(unit.i);
    const Vec3 rdot = velocities.row(unit.j) - velocities.row(unit.i);
    const UnitStiffness k =
        UnitEffectiveStiffness(r, rdot, rest_lengths[u], unit.stiffness, unit.damping);
    const double kk = k.spring + k.damper;
    stiffness[u] = kk;
    // f_i = k r, f_j = -k r.
    const Vec3 f = kk * r;
    unit_force.row(unit.i) += f.transpose();
    unit_force.row(unit.j) -= f.transpose();
  }
}

}  // namespace fish::sim
