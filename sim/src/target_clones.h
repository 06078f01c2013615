#pragma once
// FISH_TARGET_CLONES_AVX2: compile a function for AVX2 and for the baseline, chosen at run time
// (GCC's and clang's target_clones). Clang-14 does not link it on a member function called from
// another translation unit: step.cpp's call of BandLdlt::Solve stays an undefined reference
// (seen building the fuzz targets). So with clang before 15 its users (BandLdlt::Solve,
// WoodburyCorrect, BlockBandLdlt::Factor, FactorSolve and Solve) are compiled once, for the
// baseline: the same elementwise IEEE operations in the same order, so the same bits, only slower.
// GCC builds (the release, the test suite, the goldens) are unchanged.

#if defined(__clang__) && __clang_major__ < 15
#define FISH_TARGET_CLONES_AVX2
#else
#define FISH_TARGET_CLONES_AVX2 __attribute__((target_clones("avx2", "default")))
#endif
