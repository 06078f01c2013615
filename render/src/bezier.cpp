#include "fish/render/bezier.h"

#include <array>
#include <cmath>

namespace fish::render {

double Bernstein(int n, int i, double t) {
  if (i < 0 || i > n) return 0.0;
  double c = 1.0;  // C(n, i)
  for (int k = 1; k <= i; ++k) c = c * (n - i + k) / k;
  return c * std::pow(t, i) * std::pow(1.0 - t, n - i);
}

void BernsteinAll(int n, double t, double* b, double* db) {
  // de Casteljau's triangle: degree d values from degree d - 1 ones, B_i,d = (1-t) B_i,d-1 +
  // t B_i-1,d-1. The derivative is n (B_i-1,n-1 - B_i,n-1), taken from the last but one row.
  constexpr int kMax = 16;
  std::array<double, kMax + 1> lower{};
  b[0] = 1.0;
  for (int d = 1; d <= n; ++d) {
    if (d == n)
      for (int i = 0; i < n; ++i) lower[static_cast<size_t>(i)] = b[i];
    double prev = 0.0;
    for (int i = 0; i < d; ++i) {
      const double bi = b[i];
      b[i] = (1.0 - t) * bi + prev;
      prev = t * bi;
    }
    b[d] = prev;
  }
  if (db == nullptr) return;
  if (n == 0) {
    db[0] = 0.0;
    return;
  }
  for (int i = 0; i <= n; ++i) {
    const double left = i > 0 ? lower[static_cast<size_t>(i - 1)] : 0.0;
    const double right = i < n ? lower[static_cast<size_t>(i)] : 0.0;
    db[i] = n * (left - right);
  }
}

PatchSample Evaluate(const BezierPatch& patch, double u, double v) {
  constexpr int kMax = 17;
  double bu[kMax], dbu[kMax], bv[kMax], dbv[kMax];
  BernsteinAll(patch.cols - 1, u, bu, dbu);
  BernsteinAll(patch.rows - 1, v, bv, dbv);
  PatchSample s{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  for (int j = 0; j < patch.rows; ++j)
    for (int k = 0; k < patch.cols; ++k) {
      const Vec3& p = patch.at(j, k);
      s.p += bv[j] * bu[k] * p;
      s.pu += bv[j] * dbu[k] * p;
      s.pv += dbv[j] * bu[k] * p;
    }
  return s;
}

}  // namespace fish::render
