#include "fish/sim/resistive_force.h"

#include <algorithm>
#include <cmath>

namespace fish::sim {

double SkinFrictionCoefficient(SkinFrictionLaw law, double re, double min_reynolds) {
  const double r = std::max(re, min_reynolds);
  switch (law) {
    case SkinFrictionLaw::kLaminar:
      return 1.328 / std::sqrt(r);  // Blasius (Schlichting, Boundary-Layer Theory, ch. 7)
    case SkinFrictionLaw::kTurbulent:
      return 0.074 * std::pow(r, -0.2);  // Prandtl, 1/7-power velocity profile
    case SkinFrictionLaw::kIttc1957: {
      const double g = std::log10(r) - 2.0;  // ITTC 1957 correlation line
      return 0.075 / (g * g);
    }
  }
  return 0.0;
}

ResistiveAreas StationResistiveAreas(const FishModel& model, const std::vector<Vec3>& c, int j) {
  ResistiveAreas a;
  const int count = static_cast<int>(model.stations.size());
  const BackboneStation& sj = model.stations[j];
  // The half of each neighbouring segment, the size linear along it.
  for (const int k : {j - 1, j + 1}) {
    if (k < 0 || k >= count) continue;
    const BackboneStation& sk = model.stations[k];
    const double w = 0.125 * (c[k] - c[j]).norm();  // (l / 2) / 4
    a.depth += w * (3.0 * sj.depth + sk.depth);
    a.width += w * (3.0 * sj.width + sk.width);
    a.perimeter += w * (3.0 * sj.perimeter + sk.perimeter);
  }
  return a;
}

void ComputeResistiveForces(const FishModel& model, const NodeMatrix& v, const WaterParams& water,
                            const ReactiveScratch& frames, NodeMatrix& force) {
  force.setZero();
  const TaylorParams& p = water.taylor;
  const double half_rho = 0.5 * ReactiveDensity(model, water);
  const double re_per_speed = model.body_length / p.kinematic_viscosity;
  const int count = static_cast<int>(model.stations.size());
  for (int j = 0; j < count; ++j) {
    const std::vector<int>& nodes = model.stations[j].nodes;
    const ResistiveAreas a = StationResistiveAreas(model, frames.c, j);
    const double share = half_rho / static_cast<double>(nodes.size());
    const Vec3& t = frames.t[j];
    const Vec3& n = frames.n[j];
    const Vec3 b = n.cross(t);
    for (const int k : nodes) {
      const Vec3 rel = v.row(k).transpose() - water.current;
      const double vt = rel.dot(t), vn = rel.dot(n), vb = rel.dot(b);
      const double cross_speed = std::sqrt(vn * vn + vb * vb);
      const double speed_t = std::abs(vt);
      const double cf =
          p.friction_factor *
          SkinFrictionCoefficient(p.friction_law, speed_t * re_per_speed, p.min_reynolds);
      // Crossflow drag on the section's projected heights, friction on its wetted perimeter.
      const Vec3 f = p.crossflow_drag * cross_speed * (a.depth * vn * n + a.width * vb * b) +
                     (cf * a.perimeter * speed_t * vt) * t;
      force.row(k) -= share * f.transpose();
    }
  }
}

}  // namespace fish::sim
