#include "fish/sim/unit_force.h"

namespace fish::sim {

void ComputeUnitForces(const FishModel& model, const NodeMatrix& positions,
                       const NodeMatrix& velocities, const std::vector<double>& rest_lengths,
                       std::vector<double>& stiffness, NodeMatrix& spring_force,
                       NodeMatrix& damper_force) {
  spring_force.setZero();
  damper_force.setZero();
  const int num_units = model.num_units();
  for (int u = 0; u < num_units; ++u) {
    const Unit& unit = model.units[u];
    const Vec3 r = positions.row(unit.j) - positions.row(unit.i);
    const Vec3 rdot = velocities.row(unit.j) - velocities.row(unit.i);
    const UnitStiffness k =
        UnitEffectiveStiffness(r, rdot, rest_lengths[u], unit.stiffness, unit.damping);
    stiffness[u] = k.spring + k.damper;
    // f_i = k r, f_j = -k r for each part.
    const Vec3 fs = k.spring * r;
    const Vec3 fd = k.damper * r;
    spring_force.row(unit.i) += fs.transpose();
    spring_force.row(unit.j) -= fs.transpose();
    damper_force.row(unit.i) += fd.transpose();
    damper_force.row(unit.j) -= fd.transpose();
  }
}

}  // namespace fish::sim
