#include <sstream>
#include <string>

#include "fish/sim/step.h"

namespace fish::sim {

std::string StepStatus::Describe(const FishModel& model) const {
  std::ostringstream os;
  os << "step " << step << " (t = " << time << " s): ";
  auto unit_name = [&](int u) {
    std::ostringstream us;
    const Unit& x = model.units[u];
    us << "unit " << u << " (" << UnitClassName(x.unit_class) << ", nodes " << x.i << "-" << x.j
       << ")";
    return us.str();
  };
  switch (kind) {
    case FailureKind::kNone:
      os << "ok";
      break;
    case FailureKind::kBadActivation:
      os << "muscle activation " << value << " of the " << SegmentName(muscle_group / 2) << " "
         << SideName(static_cast<Side>(muscle_group % 2)) << " group is outside [0, 1]";
      break;
    case FailureKind::kNonFinite:
      os << "node " << node << " position or velocity became non-finite (the simulation diverged;"
         << " reduce dt)";
      break;
    case FailureKind::kOverStretched:
      os << unit_name(unit) << " stretched to " << value
         << " x its rest length (the body is tearing; reduce dt or the muscle drive)";
      break;
    case FailureKind::kOverCompressed:
      os << unit_name(unit) << " compressed to " << value
         << " x its rest length (the body is collapsing; reduce dt or the muscle drive)";
      break;
    case FailureKind::kInverted: {
      auto station_name = [&](int j) {
        const BackboneStation& st = model.stations[j];
        if (st.ring >= 0) return "ring " + std::to_string(st.ring + 1);
        return std::string(j == 0 ? "the tail fin's edge" : "the nose");
      };
      os << "the body turned inside out: " << station_name(node) << " crossed the plane of "
         << station_name(station) << " (height " << value
         << " x its rest height; a bend too sharp for the mesh: reduce the muscle drive, or dt)";
      break;
    }
    case FailureKind::kNotPositiveDefinite:
      os << "the step's system matrix is not positive definite at node " << node << " (reduce dt)";
      break;
  }
  return os.str();
}

}  // namespace fish::sim
