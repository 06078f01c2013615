#pragma once
/// \file
/// Bernstein polynomials and tensor-product Bezier patches (docs/model.md section h):
/// P(u,v) = sum_j sum_k p_jk B_j,m(v) B_k,n(u), with m = rows - 1 and n = cols - 1. Pure CPU code.

#include <vector>

#include "fish/sim/types.h"

namespace fish::render {

using sim::Vec3;

/// Bernstein polynomial B_i,n(t) = C(n,i) t^i (1-t)^(n-i), for 0 <= i <= n and t in [0, 1].
double Bernstein(int n, int i, double t);

/// All n + 1 Bernstein values of degree n at t, and their derivatives d/dt, into b[0..n] and
/// db[0..n] (by de Casteljau's triangle: exact for every n >= 0; db may be null).
void BernsteinAll(int n, double t, double* b, double* db);

/// A tensor-product Bezier patch: rows x cols control points, row-major, row j along v and
/// column k along u (length units).
struct BezierPatch {
  int rows = 0;              ///< Control points along v (degree m = rows - 1).
  int cols = 0;              ///< Control points along u (degree n = cols - 1).
  std::vector<Vec3> points;  ///< rows * cols control points, p_jk at j * cols + k.

  /// The control point of row j (v), column k (u).
  const Vec3& at(int j, int k) const { return points[static_cast<size_t>(j * cols + k)]; }
};

/// A point of a patch and its partial derivatives at (u, v) in [0,1]^2 (length units).
struct PatchSample {
  Vec3 p;   ///< P(u, v).
  Vec3 pu;  ///< dP/du.
  Vec3 pv;  ///< dP/dv.
};

/// Evaluates a patch at (u, v) directly from its Bernstein form.
PatchSample Evaluate(const BezierPatch& patch, double u, double v);

}  // namespace fish::render
