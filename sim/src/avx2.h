#pragma once
// What fish::sim's AVX2 kernels share (unit_geometry.cpp, energy_unit_terms.cpp): FISH_AVX2 when
// the compiler can target AVX2 (x86-64, GCC or clang), whether the processor runs it, and the
// lanes' sum of three products in Eigen's order. Each kernel keeps a scalar reference, and its
// lanes do that reference's operations in its order, so the same bits. Internal to fish::sim.

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#define FISH_AVX2 1
#endif

namespace fish::sim {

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
#endif

}  // namespace fish::sim
