#pragma once
/// \file
/// Basic numeric types of fish::sim.

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace fish::sim {

/// A 3-vector in the world frame (x forward, y up, z right at rest).
using Vec3 = Eigen::Vector3d;
/// Per-node 3-vectors, one row per node (row-major so a node's x, y, z are contiguous).
using NodeMatrix = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

/// v / count, the mean of `count` summed values (count >= 1). For a count of 1, 2, 4 or 8 it is
/// v times the exact reciprocal: v / 4 and v x 0.25 are the same real number, so IEEE rounding
/// gives both the same bits, and a product costs a fraction of a division (a face's or a ring's
/// four nodes). Other counts divide.
inline Vec3 DivideByCount(const Vec3& v, int count) {
  switch (count) {
    case 1:
      return v;
    case 2:
      return v * 0.5;
    case 4:
      return v * 0.25;
    case 8:
      return v * 0.125;
    default:
      return v / static_cast<double>(count);
  }
}

}  // namespace fish::sim
