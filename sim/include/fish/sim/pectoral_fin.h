#pragma once
/// \file
/// The pectoral fins as a functional hydrofoil model (docs/model.md section g, "Functional model"
/// and "Proposed implementation"): two flat plates rooted at the first ring's left and right
/// sides, set at angles the balance controller commands every step.

#include "fish/sim/model.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// Fin angles, the controller's command to Step besides the MuscleCommand. Radians, positive =
/// leading edge up (the fin normal tilts backward); Step uses them as given, the controller
/// clamps them (BalanceParams::max_angle_deg, at most 45 degrees).
struct FinCommand {
  double left = 0.0;   ///< Left fin angle phi_L, radians.
  double right = 0.0;  ///< Right fin angle phi_R, radians.
  friend bool operator==(const FinCommand&, const FinCommand&) = default;
};

/// The fins' physical parameters (scenario key `fins`). Off by default: with enabled = false
/// Step never reads the fins and every result is bit-identical to a fish without them.
struct PectoralFinParams {
  bool enabled = false;  ///< Fins on.
  /// Area of each fin, in units of body_length^2 (docs/model.md section g: 0.01 L^2); >= 0.
  double area_bl2 = 0.01;
  /// Coefficient k of the linear plate law f = -k A (n . v) n, mass / (length^2 s); >= 0.
  /// Section g writes the water's mu here; the law is linear in v, so k is not Tu's mu. By thin
  /// aerofoil theory (lift 2 pi alpha x 1/2 rho U^2 A on a plate at incidence alpha) a plate
  /// moving at speed U has k = pi rho U; the default, 30, is that for the lighthill fish
  /// (rho = 0.312) at about its cruise speed, 1.2 BL/s = 31 length units/s (docs/model.md section
  /// g).
  double coefficient = 30.0;
};

/// Where the fins are and how they are oriented at an instant (world frame).
struct FinGeometry {
  Vec3 lateral;        ///< Unit span axis z_b, toward the fish's right.
  Vec3 up;             ///< Unit body-up axis y_b, orthogonal to lateral.
  Vec3 forward;        ///< up x lateral: unit axis toward the nose.
  int left_nodes[2];   ///< The left fin's root nodes (ring 1's top-left and bottom-left).
  int right_nodes[2];  ///< The right fin's root nodes (ring 1's top-right and bottom-right).
};

/// Section g's geometry: the span axis z_b is the normalised mean of the right-minus-left
/// vectors of rings 1 and 2 (model.rings[0], [1]); y_b is their mean top-minus-bottom vector
/// made orthogonal to z_b; the roots are the midpoints of ring 1's left and right edges.
FinGeometry ComputeFinGeometry(const FishModel& model, const NodeMatrix& positions);

/// Normal of a fin at angle phi (radians): y_b rotated about z_b by phi,
/// n = cos(phi) y_b - sin(phi) x_b (x_b = y_b x z_b, forward), so phi > 0 raises the leading edge.
Vec3 FinNormal(const FinGeometry& g, double phi);

/// Force on one fin (docs/model.md section g), wetted on both sides:
/// f = -k A (n . v) n, with n the fin's unit normal, v the root's velocity relative to the water,
/// A the fin area (length^2) and k the coefficient (PectoralFinParams). No force edge-on
/// (n . v = 0); linear in v, so the fin also damps heave, pitch and roll at small amplitude.
inline Vec3 FinForce(const Vec3& normal, const Vec3& relative_velocity, double coefficient,
                     double area) {
  return (-coefficient * area * normal.dot(relative_velocity)) * normal;
}

/// Fin-force kernel: for each fin, FinForce at its root (the mean of its two root nodes'
/// velocities minus the current, A = area_bl2 x body_length^2), half of it added to each root
/// node. Writes fin_force whole (zeroed first), force units. Allocates nothing.
void ComputeFinForces(const FishModel& model, const NodeMatrix& positions,
                      const NodeMatrix& velocities, const Vec3& current,
                      const PectoralFinParams& params, const FinCommand& command,
                      NodeMatrix& fin_force);

}  // namespace fish::sim
