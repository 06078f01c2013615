#pragma once
/// \file
/// Tu's hydrodynamic face force (docs/model.md sections e and m).

#include <cmath>
#include <optional>
#include <string_view>

#include "fish/sim/model.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// Which hydrodynamic force acts on the fish.
enum class WaterModel {
  kTu,         ///< Tu's resistive face law only (docs/model.md section m).
  kLighthill,  ///< Tu's face law plus Lighthill's reactive force on the backbone (section o).
  /// Lighthill's reactive force plus Taylor's resistive force per backbone section (crossflow
  /// drag and skin friction, resistive_force.h), in physical units; no face law.
  kTaylor,
};
/// "tu", "lighthill" or "taylor".
const char* WaterModelName(WaterModel model);
/// Parses a WaterModelName; nullopt for anything else.
std::optional<WaterModel> ParseWaterModel(std::string_view name);
/// True for the models with Lighthill's reactive force and added mass (lighthill, taylor).
inline bool HasReactiveForce(WaterModel model) { return model != WaterModel::kTu; }

/// Flat-plate skin-friction laws: the mean coefficient C_f of a plate of length L at Reynolds
/// number Re = U L / nu.
enum class SkinFrictionLaw {
  kLaminar,    ///< Blasius: C_f = 1.328 Re^-1/2.
  kTurbulent,  ///< Prandtl's one-seventh power law: C_f = 0.074 Re^-1/5.
  /// ITTC 1957 model-ship correlation line: C_f = 0.075 / (log10 Re - 2)^2 (placed above the
  /// turbulent flat plate; it absorbs some form effect).
  kIttc1957,
};
/// "laminar", "turbulent" or "ittc1957".
const char* SkinFrictionLawName(SkinFrictionLaw law);
/// Parses a SkinFrictionLawName; nullopt for anything else.
std::optional<SkinFrictionLaw> ParseSkinFrictionLaw(std::string_view name);

/// Taylor's resistive water (WaterModel::kTaylor; resistive_force.h). Every coefficient is
/// dimensionless; the fish and the water must share one system of units (SI in the shipped
/// fish: metres, kilograms, seconds).
struct TaylorParams {
  /// Kinematic viscosity nu of the water, length units^2 / s (1.0e-6 m^2/s: fresh water at
  /// 20 C); > 0. Sets the Reynolds number of the skin friction.
  double kinematic_viscosity = 1.0e-6;
  /// Crossflow drag coefficient C_D on a section's projected height (1.2: a long circular
  /// cylinder broadside below the drag crisis; 2.0: a long flat plate); >= 0.
  double crossflow_drag = 1.2;
  SkinFrictionLaw friction_law = SkinFrictionLaw::kLaminar;  ///< The flat-plate law for C_f.
  /// Multiplies C_f: the body's form factor and any boundary-layer thinning (1 = a flat plate of
  /// the fish's length); >= 0.
  double friction_factor = 1.0;
  /// The Reynolds number is held at least this, so that C_f stays finite when the tangential
  /// speed is near 0 (the laws are for Re >> 1); > 1.
  double min_reynolds = 1.0e3;
};

/// The water around the fish.
struct WaterParams {
  WaterModel model = WaterModel::kTu;  ///< Force model.
  /// Lighthill: three-dimensional correction beta of the added mass, in [0, 1] (section o: 0.5
  /// was free of self-excitation in the prototype); 0 turns the reactive force off while the
  /// lighthill step (its added-mass solve) still runs.
  double added_mass_beta = 0.5;
  /// Lighthill and Taylor: water density rho, mass units / length units^3 (1000 kg/m^3 for
  /// fresh water in SI); 0 = neutral buoyancy, the fish's
  /// mass over its skin volume (0.312 for the section m fish).
  double density = 0.0;
  /// Viscosity factor mu of the face law, mass units / length units^3 (f = mu A v^2 has units of
  /// force); >= 0, 0 = no water.
  /// Section m's code uses 1 for its fish.
  double viscosity = 1.0;
  Vec3 current = Vec3::Zero();  ///< Uniform water velocity, length units / s.
  TaylorParams taylor;          ///< Taylor's resistive force (WaterModel::kTaylor only).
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
/// distinct corners. Writes water_force (zeroed first), force units. No-op when mu = 0. Four faces
/// to an AVX2 register where the processor has it, else ComputeWaterForcesReference: the same
/// bits either way.
void ComputeWaterForces(const FishModel& model, const NodeMatrix& positions,
                        const NodeMatrix& velocities, const WaterParams& water,
                        NodeMatrix& water_force);

/// The scalar reference of ComputeWaterForces, one face at a time (water_force_test checks the
/// two agree bit for bit); the same arguments and units.
void ComputeWaterForcesReference(const FishModel& model, const NodeMatrix& positions,
                                 const NodeMatrix& velocities, const WaterParams& water,
                                 NodeMatrix& water_force);

}  // namespace fish::sim
