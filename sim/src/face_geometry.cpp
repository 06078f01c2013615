#include "fish/sim/face_geometry.h"

namespace fish::sim {

Vec3 FaceAreaVector(const NodeMatrix& positions, const Face& face) {
  const auto& c = face.corners;
  const Vec3 d02 = positions.row(c[2]) - positions.row(c[0]);
  const Vec3 d13 = positions.row(c[3]) - positions.row(c[1]);
  return 0.5 * d02.cross(d13);
}

Vec3 FaceMean(const NodeMatrix& values, const Face& face) {
  Vec3 sum = Vec3::Zero();
  for (int k = 0; k < face.num_corners; ++k) sum += values.row(face.corners[k]).transpose();
  return sum / static_cast<double>(face.num_corners);
}

}  // namespace fish::sim
