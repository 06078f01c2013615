#include "fish/sim/midpoint_unit.h"

#include <algorithm>
#include <cmath>

namespace fish::sim {

// The spring (docs/model.md section c), f_i = c (|r| - l) r^, at the midpoint r_mid = r + (dt/4)
// (rdot + rdot'), linearised about r: f_i(r_mid) = f_i(r) + H (r_mid - r) with its Jacobian
//   H = c [r^ r^T + g (I - r^ r^T)],  g = e / |r|        (Baraff & Witkin 1998, section 5),
// so the block is (dt / 4) H. A compressed unit's geometric term g < 0 is a negative transverse
// stiffness c g; the midpoint rule on a negative stiffness -s is singular at s dt^2 / 4 = m, and
// near it the step overshoots (a perturbed passive fish tears at dt 4 ms). Baraff & Witkin
// clamp g at 0, which makes the force first order (2.7 % of the distance swum at dt 2 ms against
// 0.04 %, docs/decisions.md); here g is floored at -kFloor m_red / (c dt^2), m_red the unit's
// reduced mass, so that a unit's negative block is at most kFloor m_red / (4 dt). kFloor = 1/4 by
// measurement (implicit_midpoint_test, energy_test's NoSelfExcitation): at 1 and 0.35 perturbed
// passive fish tear at dt 4 ms, at 0.3-0.2 none does, at 0.1 the cruise's error at 4 ms grows
// from 0.08 % to 1.3 % of the distance swum; at dt <= 2 ms it does not change that cruise.
// The dashpot: f_i = gamma (p . rdot_mid) p at the midpoint, rdot_mid = (rdot + rdot') / 2, with
// p the direction of the predicted midpoint r + (dt / 2) rdot (the midpoint's r to O(dt^2)); the
// block is (gamma / 2) p p^T on rdot + rdot'.
MidpointUnit MidpointUnitTerms(const Vec3& r, const Vec3& rdot, double rest_length,
                               double stiffness, double damping, double reduced_mass, double dt) {
  MidpointUnit out;
  const double length = std::sqrt(r.squaredNorm());
  const double inv_length = 1.0 / length;
  const Vec3 axis = r * inv_length;
  const double elongation = length - rest_length;
  out.spring_force = (stiffness * elongation * inv_length) * r;
  const double geometric =
      std::max(elongation * inv_length, MidpointGeometricFloor(stiffness, reduced_mass, dt));
  const Mat3 along = axis * axis.transpose();
  out.spring_block = (0.25 * dt * stiffness) * (along + geometric * (Mat3::Identity() - along));

  // The dashpot's direction at the predicted midpoint; r's own if that is degenerate.
  const Vec3 r_mid = r + (0.5 * dt) * rdot;
  const double mid2 = r_mid.squaredNorm();
  const Vec3 p = mid2 > 1e-6 * length * length ? Vec3(r_mid / std::sqrt(mid2)) : axis;
  out.damper_block = (0.5 * damping) * (p * p.transpose());
  return out;
}

}  // namespace fish::sim
