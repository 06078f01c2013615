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

}  // namespace fish::sim
