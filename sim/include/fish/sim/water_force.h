#pragma once
/// \file
/// Tu's hydrodynamic face force (docs/model.md sections e and m).

#include <cmath>

#include "fish/sim/model.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// Which hydrodynamic force acts on the fish.
enum class WaterModel {
  kTu,         ///< Tu's resistive face law only (docs/model.md section m).
  kLighthill,  ///< Tu's face law plus Lighthill's reactive force on the backbone (section o).
};

/// The water around the fish.
struct WaterParams {
  WaterModel model = WaterModel::kTu;  ///< Force model.
  /// Lighthill: three-dimensional correction beta of the added mass, in [0, 1] (section o: 0.5
  /// was free of self-excitation in the prototype); 0 turns the reactive force off while the
  /// lighthill step (its added-mass solve) still runs.
  double added_mass_beta = 0.5;
  /// Lighthill: water density rho, mass units / length units^3; 0 = neutral buoyancy, the fish's
  /// mass over its skin volume (0.312 for the section m fish).
  double density = 0.0;
  /// Viscosity factor mu of the face law, mass units / length units^3 (f = mu A v^2 has units of
  /// force); >= 0, 0 = no water.
  /// Section m's code uses 1 for its fish.
  double viscosity = 1.0;
  Vec3 current = Vec3::Zero();  ///< Uniform water velocity, length units / s.
};

/// Face force (docs/model.md section m): with v the face velocity relative to the water, A its area
/// and n its outward unit normal, f = -mu A |v| (n . v) n when the face moves into the water
/// (n . v > 0), else 0 (no suction). area_vector = A n (FaceAreaVector), so
/// f = -mu |v| (area_vector . v) area_vector / |area_vector|. Returns the whole face's force.
inline Vec3 FaceWaterForce(const Vec3& area_vector, const Vec3& relative_velocity,
                           double viscosity) {
  const double normal_flux = area_vector.dot(relative_velocity);  // A (n . v)
  if (!(normal_flux > 0)) return Vec3::Zero();
  const double speed = std::sqrt(relative_velocity.squaredNorm());
  const double area = std::sqrt(area_vector.squaredNorm());
  return (-viscosity * speed * normal_flux / area) * area_vector;
}

/// Water-force kernel over all faces: each face's force (FaceWaterForce, with the face velocity
/// the mean of its distinct corners' velocities minus the current) is shared equally among its
/// distinct corners. Writes water_force (zeroed first), force units. No-op when mu = 0.
void ComputeWaterForces(const FishModel& model, const NodeMatrix& positions,
                        const NodeMatrix& velocities, const WaterParams& water,
                        NodeMatrix& water_force);

}  // namespace fish::sim
