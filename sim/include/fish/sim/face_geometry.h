#pragma once
/// \file
/// Geometry of the outer faces (docs/model.md section e). Inline: they run in every step.

#include "fish/sim/model.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// Area vector of a face: n = 1/2 (P2 - P0) x (P3 - P1), so |n| is the area (length units^2) and
/// n / |n| the unit normal, outward for counter-clockwise corners. Exact for triangles stored
/// with a repeated first corner (docs/model.md section e).
inline Vec3 FaceAreaVector(const NodeMatrix& positions, const Face& face) {
  const auto& c = face.corners;
  const Vec3 d02 = positions.row(c[2]) - positions.row(c[0]);
  const Vec3 d13 = positions.row(c[3]) - positions.row(c[1]);
  return 0.5 * d02.cross(d13);
}

/// Mean of the face's distinct corner values (a velocity or a position), in their units.
inline Vec3 FaceMean(const NodeMatrix& values, const Face& face) {
  Vec3 sum = values.row(face.corners[0]).transpose();
  for (int k = 1; k < face.num_corners; ++k) sum += values.row(face.corners[k]).transpose();
  return DivideByCount(sum, face.num_corners);
}

}  // namespace fish::sim
