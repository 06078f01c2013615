#pragma once
// What fish::sim's AVX2 kernels share (unit_force.cpp, water_force.cpp, unit_geometry.cpp,
// energy_unit_terms.cpp, band_ldlt.cpp): FISH_AVX2 when the compiler can target AVX2 (x86-64, GCC
// or clang), whether the processor runs it, the lanes' sum of three products in Eigen's order, the
// nodes' rows padded to four doubles (and back) and the transposes between four such rows and the
// lanes of x, y and z. Each kernel keeps a scalar reference, and its lanes do that reference's
// operations in its order, so the same bits. Internal to fish::sim.

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define FISH_AVX2 1
#endif

#include "fish/sim/types.h"

namespace fish::sim {

// The most nodes a fish may have for the AVX2 kernels that keep its rows, padded to four doubles,
// on the stack (ComputeUnitForces, ComputeWaterForces); larger fish take their references.
inline constexpr int kMaxPaddedNodes = 128;

// The rows of m (n x 3, row-major) as rows of four doubles (x, y, z, 0) into rows4 (4 n doubles,
// 32-byte aligned), so that a node's row is one aligned load.
inline void PadRows(const NodeMatrix& m, double* rows4) {
  for (int k = 0; k < static_cast<int>(m.rows()); ++k) {
    for (int a = 0; a < 3; ++a) rows4[4 * k + a] = m(k, a);
    rows4[4 * k + 3] = 0.0;
  }
}

// PadRows' inverse: the x, y, z of the first n rows of four in rows4 into m's rows 0..n-1.
inline void UnpadRows(const double* rows4, int n, NodeMatrix& m) {
  for (int k = 0; k < n; ++k)
    for (int a = 0; a < 3; ++a) m(k, a) = rows4[4 * k + a];
}

// Whether this processor runs AVX2 (asked once).
inline bool ProcessorHasAvx2() {
#ifdef FISH_AVX2
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
#else
  return false;
#endif
}

#ifdef FISH_AVX2
// (a0 b0 + a1 b1) + a2 b2, lane by lane: Eigen's dot and squaredNorm of a Vector3d, in its order.
__attribute__((target("avx2"))) inline __m256d Dot3(__m256d a0, __m256d a1, __m256d a2, __m256d b0,
                                                    __m256d b1, __m256d b2) {
  return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(a0, b0), _mm256_mul_pd(a1, b1)),
                       _mm256_mul_pd(a2, b2));
}

// Four rows (x, y, z, pad) to the lanes of x, y and z (the pads dropped): a 4 x 4 transpose.
__attribute__((target("avx2"))) inline void RowsToColumns(const __m256d* rows, __m256d* columns) {
  const __m256d xz01 = _mm256_unpacklo_pd(rows[0], rows[1]);  // x0 x1 z0 z1
  const __m256d yp01 = _mm256_unpackhi_pd(rows[0], rows[1]);  // y0 y1 pad pad
  const __m256d xz23 = _mm256_unpacklo_pd(rows[2], rows[3]);
  const __m256d yp23 = _mm256_unpackhi_pd(rows[2], rows[3]);
  columns[0] = _mm256_permute2f128_pd(xz01, xz23, 0x20);
  columns[1] = _mm256_permute2f128_pd(yp01, yp23, 0x20);
  columns[2] = _mm256_permute2f128_pd(xz01, xz23, 0x31);
}

// The lanes of x, y and z back to four rows (x, y, z, 0): RowsToColumns' inverse.
__attribute__((target("avx2"))) inline void ColumnsToRows(const __m256d* columns, __m256d* rows) {
  const __m256d zero = _mm256_setzero_pd();
  const __m256d xy02 = _mm256_unpacklo_pd(columns[0], columns[1]);  // x0 y0 x2 y2
  const __m256d xy13 = _mm256_unpackhi_pd(columns[0], columns[1]);  // x1 y1 x3 y3
  const __m256d z02 = _mm256_unpacklo_pd(columns[2], zero);         // z0 0 z2 0
  const __m256d z13 = _mm256_unpackhi_pd(columns[2], zero);         // z1 0 z3 0
  rows[0] = _mm256_permute2f128_pd(xy02, z02, 0x20);
  rows[1] = _mm256_permute2f128_pd(xy13, z13, 0x20);
  rows[2] = _mm256_permute2f128_pd(xy02, z02, 0x31);
  rows[3] = _mm256_permute2f128_pd(xy13, z13, 0x31);
}
#endif

}  // namespace fish::sim
