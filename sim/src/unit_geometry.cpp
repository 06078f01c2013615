#include "unit_geometry.h"

#include <algorithm>
#include <cmath>

#include "avx2.h"

namespace fish::sim {
namespace {

#ifdef FISH_AVX2
// (x x + y y) + z z, lane by lane (Eigen's squaredNorm of a Vector3d, in its order).
__attribute__((target("avx2"))) inline __m256d SquareSum(__m256d x, __m256d y, __m256d z) {
  return Dot3(x, y, z, x, y, z);
}

// UnitGeometriesReference four units at a time: r and rdot gathered by scalar subtractions, then
// the reference's operations lane by lane (sums of squares as (x x + y y) + z z, the threshold as
// (1e-6 |r|) |r|, both of p's candidates and a blend). The scalar loop is bound by the divider:
// four divisions and two square roots a unit, each of which AVX2 does for four units at once.
__attribute__((target("avx2"))) void UnitGeometriesAvx2(const FishModel& model,
                                                        const FishState& state, double dt,
                                                        double* planes) {
  const int n = model.num_units();
  const __m256d half_dt = _mm256_set1_pd(0.5 * dt), one = _mm256_set1_pd(1.0);
  const __m256d tiny = _mm256_set1_pd(1e-6);
  for (int u0 = 0; u0 < n; u0 += 4) {
    const int count = std::min(4, n - u0);
    // The lanes' r and rdot in registers (a vector load of values just stored one by one would
    // wait for store-to-load forwarding); lanes past the last unit: r = (1, 0, 0) at rest.
    double r[3][4], rdot[3][4];
    for (int b = 0; b < 4; ++b) {
      if (b < count) {
        const Unit& unit = model.units[static_cast<size_t>(u0 + b)];
        for (int c = 0; c < 3; ++c) {
          r[c][b] = state.positions(unit.j, c) - state.positions(unit.i, c);
          rdot[c][b] = state.velocities(unit.j, c) - state.velocities(unit.i, c);
        }
      } else {
        for (int c = 0; c < 3; ++c) r[c][b] = rdot[c][b] = 0.0;
        r[0][b] = 1.0;
      }
    }
    __m256d x[3], mid[3];
    for (int c = 0; c < 3; ++c) {
      x[c] = _mm256_set_pd(r[c][3], r[c][2], r[c][1], r[c][0]);
      const __m256d v = _mm256_set_pd(rdot[c][3], rdot[c][2], rdot[c][1], rdot[c][0]);
      mid[c] = _mm256_add_pd(x[c], _mm256_mul_pd(half_dt, v));
    }
    const __m256d length = _mm256_sqrt_pd(SquareSum(x[0], x[1], x[2]));
    const __m256d inv = _mm256_div_pd(one, length);
    const __m256d mid2 = SquareSum(mid[0], mid[1], mid[2]);
    const __m256d use_mid =
        _mm256_cmp_pd(mid2, _mm256_mul_pd(_mm256_mul_pd(tiny, length), length), _CMP_GT_OQ);
    const __m256d mid_length = _mm256_sqrt_pd(mid2);
    const __m256d out[5] = {
        length, inv,
        _mm256_blendv_pd(_mm256_mul_pd(x[0], inv), _mm256_div_pd(mid[0], mid_length), use_mid),
        _mm256_blendv_pd(_mm256_mul_pd(x[1], inv), _mm256_div_pd(mid[1], mid_length), use_mid),
        _mm256_blendv_pd(_mm256_mul_pd(x[2], inv), _mm256_div_pd(mid[2], mid_length), use_mid)};
    if (count == 4) {
      for (int k = 0; k < 5; ++k) _mm256_storeu_pd(planes + k * n + u0, out[k]);
    } else {
      alignas(32) double lanes[4];
      for (int k = 0; k < 5; ++k) {
        _mm256_store_pd(lanes, out[k]);
        for (int b = 0; b < count; ++b) planes[k * n + u0 + b] = lanes[b];
      }
    }
  }
}

// UnitLengthsReference four units at a time: r gathered by scalar subtractions, the sum of
// squares as (x x + y y) + z z, the root and the division lane by lane.
__attribute__((target("avx2"))) void UnitLengthsAvx2(const FishModel& model, const NodeMatrix& x,
                                                     double* lengths) {
  const int n = model.num_units();
  const __m256d one = _mm256_set1_pd(1.0);
  for (int u0 = 0; u0 < n; u0 += 4) {
    const int count = std::min(4, n - u0);
    double r[3][4];  // lanes past the last unit: r = (1, 0, 0)
    for (int b = 0; b < 4; ++b) {
      if (b < count) {
        const Unit& unit = model.units[static_cast<size_t>(u0 + b)];
        for (int c = 0; c < 3; ++c) r[c][b] = x(unit.j, c) - x(unit.i, c);
      } else {
        r[0][b] = 1.0;
        r[1][b] = r[2][b] = 0.0;
      }
    }
    __m256d v[3];
    for (int c = 0; c < 3; ++c) v[c] = _mm256_set_pd(r[c][3], r[c][2], r[c][1], r[c][0]);
    const __m256d length = _mm256_sqrt_pd(SquareSum(v[0], v[1], v[2]));
    const __m256d out[2] = {length, _mm256_div_pd(one, length)};
    alignas(32) double lanes[4];
    for (int k = 0; k < 2; ++k) {
      if (count == 4) {
        _mm256_storeu_pd(lengths + k * n + u0, out[k]);
        continue;
      }
      _mm256_store_pd(lanes, out[k]);
      for (int b = 0; b < count; ++b) lengths[k * n + u0 + b] = lanes[b];
    }
  }
}

// UnitsWithinLimitsReference four units at a time: each unit's r as the difference of two rows,
// the four transposed to x, y, z lanes, then the reference's products and comparisons.
__attribute__((target("avx2"))) bool UnitsWithinLimitsAvx2(const FishModel& model,
                                                           const NodeMatrix& x, double min2,
                                                           double max2) {
  const int n = model.num_units(), full = n - n % 4, nodes = model.num_nodes();
  const Unit* units = model.units.data();
  // The positions with one zero after them, so that every node's row (x, y, z, next) is one
  // unaligned load, the last node's too.
  double xd[3 * kMaxPaddedNodes + 1];
  std::copy(x.data(), x.data() + 3 * nodes, xd);
  xd[3 * nodes] = 0.0;
  const __m256d lo = _mm256_set1_pd(min2), hi = _mm256_set1_pd(max2);
  __m256d outside = _mm256_setzero_pd();
  for (int u0 = 0; u0 < full; u0 += 4) {
    const Unit* g = units + u0;
    __m256d d[4];
    for (int b = 0; b < 4; ++b)
      d[b] = _mm256_sub_pd(_mm256_loadu_pd(xd + 3 * g[b].j), _mm256_loadu_pd(xd + 3 * g[b].i));
    __m256d r[3];
    RowsToColumns(d, r);
    const __m256d l2 = SquareSum(r[0], r[1], r[2]);
    const __m256d rest =
        _mm256_set_pd(g[3].rest_length, g[2].rest_length, g[1].rest_length, g[0].rest_length);
    const __m256d rest2 = _mm256_mul_pd(rest, rest);
    // Outside where l2 > max2 rest2 or l2 < min2 rest2, ordered comparisons as the reference's.
    outside = _mm256_or_pd(outside, _mm256_cmp_pd(l2, _mm256_mul_pd(hi, rest2), _CMP_GT_OQ));
    outside = _mm256_or_pd(outside, _mm256_cmp_pd(l2, _mm256_mul_pd(lo, rest2), _CMP_LT_OQ));
  }
  if (_mm256_movemask_pd(outside) != 0) return false;
  for (int u = full; u < n; ++u)
    if (OutsideLimits(UnitSquaredLength(units[u], x), units[u].rest_length, min2, max2))
      return false;
  return true;
}
#endif

}  // namespace

bool UnitsWithinLimitsReference(const FishModel& model, const NodeMatrix& x, double min2,
                                double max2) {
  for (const Unit& unit : model.units)
    if (OutsideLimits(UnitSquaredLength(unit, x), unit.rest_length, min2, max2)) return false;
  return true;
}

bool UnitsWithinLimits(const FishModel& model, const NodeMatrix& x, double min2, double max2) {
#ifdef FISH_AVX2
  if (ProcessorHasAvx2() && model.num_nodes() <= kMaxPaddedNodes)
    return UnitsWithinLimitsAvx2(model, x, min2, max2);
#endif
  return UnitsWithinLimitsReference(model, x, min2, max2);
}

void UnitLengthsReference(const FishModel& model, const NodeMatrix& x, double* lengths) {
  const int n = model.num_units();
  for (int u = 0; u < n; ++u) {
    const Unit& unit = model.units[static_cast<size_t>(u)];
    const Vec3 r = x.row(unit.j) - x.row(unit.i);
    lengths[u] = std::sqrt(r.squaredNorm());
    lengths[n + u] = 1.0 / lengths[u];
  }
}

void UnitLengths(const FishModel& model, const NodeMatrix& x, double* lengths) {
#ifdef FISH_AVX2
  if (ProcessorHasAvx2()) {
    UnitLengthsAvx2(model, x, lengths);
    return;
  }
#endif
  UnitLengthsReference(model, x, lengths);
}

// The scalar reference: one unit at a time, in Eigen.
void UnitGeometriesReference(const FishModel& model, const FishState& state, double dt,
                             double* planes) {
  const int n = model.num_units();
  for (int u = 0; u < n; ++u) {
    const Unit& unit = model.units[static_cast<size_t>(u)];
    const Vec3 r = state.positions.row(unit.j) - state.positions.row(unit.i);
    const Vec3 rdot = state.velocities.row(unit.j) - state.velocities.row(unit.i);
    const double length = std::sqrt(r.squaredNorm());
    const double inv_length = 1.0 / length;
    const Vec3 r_mid = r + (0.5 * dt) * rdot;
    const double mid2 = r_mid.squaredNorm();
    const Vec3 p =
        mid2 > 1e-6 * length * length ? Vec3(r_mid / std::sqrt(mid2)) : Vec3(r * inv_length);
    planes[u] = length;
    planes[n + u] = inv_length;
    for (int c = 0; c < 3; ++c) planes[(2 + c) * n + u] = p[c];
  }
}

void UnitGeometries(const FishModel& model, const FishState& state, double dt, double* planes) {
#ifdef FISH_AVX2
  if (ProcessorHasAvx2()) {
    UnitGeometriesAvx2(model, state, dt, planes);
    return;
  }
#endif
  UnitGeometriesReference(model, state, dt, planes);
}

}  // namespace fish::sim
