#include "fish/sim/water_force.h"

#include "fish/sim/face_geometry.h"

namespace fish::sim {

const char* WaterModelName(WaterModel model) {
  switch (model) {
    case WaterModel::kTu:
      return "tu";
    case WaterModel::kLighthill:
      return "lighthill";
    case WaterModel::kTaylor:
      return "taylor";
  }
  return "?";
}

std::optional<WaterModel> ParseWaterModel(std::string_view name) {
  for (const WaterModel m : {WaterModel::kTu, WaterModel::kLighthill, WaterModel::kTaylor})
    if (name == WaterModelName(m)) return m;
  return std::nullopt;
}

const char* SkinFrictionLawName(SkinFrictionLaw law) {
  switch (law) {
    case SkinFrictionLaw::kLaminar:
      return "laminar";
    case SkinFrictionLaw::kTurbulent:
      return "turbulent";
    case SkinFrictionLaw::kIttc1957:
      return "ittc1957";
  }
  return "?";
}

std::optional<SkinFrictionLaw> ParseSkinFrictionLaw(std::string_view name) {
  for (const SkinFrictionLaw l :
       {SkinFrictionLaw::kLaminar, SkinFrictionLaw::kTurbulent, SkinFrictionLaw::kIttc1957})
    if (name == SkinFrictionLawName(l)) return l;
  return std::nullopt;
}

void ComputeWaterForces(const FishModel& model, const NodeMatrix& positions,
                        const NodeMatrix& velocities, const WaterParams& water,
                        NodeMatrix& water_force) {
  water_force.setZero();
  if (water.viscosity == 0) return;
  for (const Face& face : model.faces) {
    const Vec3 area_vector = FaceAreaVector(positions, face);
    const Vec3 relative_velocity = FaceMean(velocities, face) - water.current;
    const Vec3 f = FaceWaterForce(area_vector, relative_velocity, water.viscosity);
    // Share among the distinct corners.
    const Vec3 share = DivideByCount(f, face.num_corners);
    for (int k = 0; k < face.num_corners; ++k)
      water_force.row(face.corners[k]) += share.transpose();
  }
}

}  // namespace fish::sim
