#include "energy_unit_terms.h"

#include "avx2.h"
#include "fish/sim/result.h"

namespace fish::sim {

#ifdef FISH_AVX2
namespace {

// Lane b of the result is v(units[u0 + b].j) - v(units[u0 + b].i), component c; the lanes are
// set in registers (a vector load of values just stored one by one would stall on
// store-to-load forwarding).
__attribute__((target("avx2"))) inline __m256d UnitDifference(const Unit* units,
                                                              const NodeMatrix& v, int c) {
  return _mm256_set_pd(v(units[3].j, c) - v(units[3].i, c), v(units[2].j, c) - v(units[2].i, c),
                       v(units[1].j, c) - v(units[1].i, c), v(units[0].j, c) - v(units[0].i, c));
}

__attribute__((target("avx2"))) inline __m256d Add(__m256d a, __m256d b) {
  return _mm256_add_pd(a, b);
}
__attribute__((target("avx2"))) inline __m256d Sub(__m256d a, __m256d b) {
  return _mm256_sub_pd(a, b);
}
__attribute__((target("avx2"))) inline __m256d Mul(__m256d a, __m256d b) {
  return _mm256_mul_pd(a, b);
}

// b m for a row-major 3 x 3 block b: rows 0 and 1 left to right, row 2 its last two first
// (energy.cpp's times_mean, Eigen's order).
__attribute__((target("avx2"))) inline void TimesMean(const __m256d* b, const __m256d* m,
                                                      __m256d* out) {
  out[0] = Add(Add(Mul(b[0], m[0]), Mul(b[1], m[1])), Mul(b[2], m[2]));
  out[1] = Add(Add(Mul(b[3], m[0]), Mul(b[4], m[1])), Mul(b[5], m[2]));
  out[2] = Add(Mul(b[6], m[0]), Add(Mul(b[7], m[1]), Mul(b[8], m[2])));
}

// (a . b) as Eigen sums a Vector3d's products (avx2.h).
__attribute__((target("avx2"))) inline __m256d Dot(const __m256d* a, const __m256d* b) {
  return Dot3(a[0], a[1], a[2], b[0], b[1], b[2]);
}

}  // namespace

// energy.cpp's FastMidpointUnitWork and UnitTerms' four energy terms, lane by lane.
__attribute__((target("avx2"))) void FourUnitTermsAvx2(const FishModel& model, double dt, int u0,
                                                       const NodeMatrix& positions,
                                                       const NodeMatrix& new_positions,
                                                       const NodeMatrix& mean_velocity,
                                                       const std::vector<double>& old_rest_lengths,
                                                       const Workspace& ws, double* terms) {
  const int n = model.num_units();
  const Unit* g = model.units.data() + u0;
  __m256d r[3], m[3], r_new[3];
  for (int c = 0; c < 3; ++c) {
    r[c] = UnitDifference(g, positions, c);
    m[c] = UnitDifference(g, mean_velocity, c);
    r_new[c] = UnitDifference(g, new_positions, c);
  }
  const double* geometry = ws.midpoint_geometry.data() + u0;  // planes |r|, 1/|r|, p_x, p_y, p_z
  const __m256d length = _mm256_loadu_pd(geometry);
  const __m256d inv = _mm256_loadu_pd(geometry + n);
  const __m256d p[3] = {_mm256_loadu_pd(geometry + 2 * n), _mm256_loadu_pd(geometry + 3 * n),
                        _mm256_loadu_pd(geometry + 4 * n)};
  const __m256d rest = _mm256_loadu_pd(ws.rest_lengths.data() + u0);
  const __m256d floor = _mm256_loadu_pd(ws.midpoint_floor.data() + u0);
  const __m256d stiffness =
      _mm256_set_pd(g[3].stiffness, g[2].stiffness, g[1].stiffness, g[0].stiffness);
  const __m256d damping = _mm256_set_pd(g[3].damping, g[2].damping, g[1].damping, g[0].damping);
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  const __m256d two = _mm256_set1_pd(2.0), half = _mm256_set1_pd(0.5);

  // FastMidpointUnitWork, lane by lane.
  const __m256d axis[3] = {Mul(r[0], inv), Mul(r[1], inv), Mul(r[2], inv)};
  const __m256d elongation = Sub(length, rest);
  const __m256d spring_scale = Mul(Mul(stiffness, elongation), inv);
  // std::max(e / |r|, floor) is (e / |r| < floor) ? floor : e / |r|, which maxpd(floor, e / |r|)
  // is for signed zeros and NaNs too.
  const __m256d geometric = _mm256_max_pd(floor, Mul(elongation, inv));
  const __m256d s = Mul(_mm256_set1_pd(0.25 * dt), stiffness);
  const __m256d dg = Mul(half, damping);
  __m256d spring_block[9], damper_block[9];
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) {
      const __m256d along = Mul(axis[row], axis[col]);
      const __m256d across = Sub(row == col ? one : zero, along);
      spring_block[3 * row + col] = Mul(s, Add(along, Mul(geometric, across)));
      damper_block[3 * row + col] = Mul(Mul(dg, p[row]), p[col]);
    }
  }
  __m256d spring_mean[3], damper_mean[3], spring[3], damper[3];
  TimesMean(spring_block, m, spring_mean);
  TimesMean(damper_block, m, damper_mean);
  for (int c = 0; c < 3; ++c) {
    spring[c] = Add(Mul(spring_scale, r[c]), Mul(two, spring_mean[c]));
    damper[c] = Mul(two, damper_mean[c]);
  }
  const __m256d minus_dt = _mm256_set1_pd(-dt);
  const __m256d spring_work = Mul(minus_dt, Dot(spring, m));
  const __m256d damper_work = Mul(minus_dt, Dot(damper, m));

  // The elastic energy and the muscles' work (UnitTerms): 1/2 c (a - b)(a + b) of the lengths.
  const __m256d half_c = Mul(half, stiffness);
  const __m256d e_old = Sub(length, _mm256_loadu_pd(old_rest_lengths.data() + u0));
  const __m256d e_mid = elongation;
  const __m256d e_new = Sub(_mm256_sqrt_pd(Dot(r_new, r_new)), rest);
  const __m256d out[kUnitTermPlanes] = {
      spring_work,
      damper_work,
      Mul(Mul(half_c, e_old), e_old),
      Mul(Mul(half_c, Sub(e_mid, e_old)), Add(e_mid, e_old)),
      Mul(Mul(half_c, Sub(e_new, e_old)), Add(e_new, e_old)),
      Add(spring_work, Mul(Mul(half_c, Sub(e_new, e_mid)), Add(e_new, e_mid)))};
  for (int k = 0; k < kUnitTermPlanes; ++k) _mm256_storeu_pd(terms + 4 * k, out[k]);
}
#endif

bool HasFourUnitTerms() { return ProcessorHasAvx2(); }

#ifndef FISH_AVX2
void FourUnitTermsAvx2(const FishModel&, double, int, const NodeMatrix&, const NodeMatrix&,
                       const NodeMatrix&, const std::vector<double>&, const Workspace&, double*) {
  FISH_ASSERT(false);  // only where HasFourUnitTerms()
}
#endif

}  // namespace fish::sim
