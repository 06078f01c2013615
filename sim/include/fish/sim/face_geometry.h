#pragma once
/// \file
/// Geometry of the outer faces (reference section e).

#include "fish/sim/model.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// Area vector of a face: n = 1/2 (P2 - P0) x (P3 - P1), so |n| is the area (length units^2) and
/// n / |n| the unit normal, outward for counter-clockwise corners. Exact for triangles stored
/// with a repeated first corner (reference section e).
Vec3 FaceAreaVector(const NodeMatrix& positions, const Face& face);

/// Mean of the face's distinct corner values (a velocity or a position), in their units.
Vec3 FaceMean(const NodeMatrix& values, const Face& face);

}  // namespace fish::sim
