#include "fish/sim/unit_force.h"

#include <algorithm>

#include "avx2.h"

namespace fish::sim {
namespace {

// Unit u's force on its node i, k r (node j's is -k r), with its k into stiffness[u]
// (UnitEffectiveStiffness at r = x_j - x_i, rdot = v_j - v_i): the reference's body, and the
// AVX2 kernel's for the units after its last full register.
inline Vec3 UnitForceOnI(const Unit& unit, const NodeMatrix& x, const NodeMatrix& v,
                         double rest_length, double& stiffness) {
  const Vec3 r = x.row(unit.j) - x.row(unit.i);
  const Vec3 rdot = v.row(unit.j) - v.row(unit.i);
  const UnitStiffness k =
      UnitEffectiveStiffness(r, rdot, rest_length, unit.stiffness, unit.damping);
  stiffness = k.spring + k.damper;
  return stiffness * r;
}

#ifdef FISH_AVX2
// Rows i and j's difference for four units, as the columns x, y, z of r (rows as AVX2 registers
// of (x, y, z, pad) from the padded copy nodes4): each lane's r_a = node_j,a - node_i,a, the
// reference's subtraction.
__attribute__((target("avx2"))) inline void Differences(const double* nodes4, const int* i,
                                                        const int* j, __m256d* r) {
  __m256d d[4];
  for (int b = 0; b < 4; ++b)
    d[b] = _mm256_sub_pd(_mm256_load_pd(nodes4 + 4 * j[b]), _mm256_load_pd(nodes4 + 4 * i[b]));
  RowsToColumns(d, r);
}

// ComputeUnitForcesReference four units at a time: each lane does UnitEffectiveStiffness's
// operations in its order (|r| = sqrt((x x + y y) + z z), q = 1 / |r|, edot = ((rdot_x r_x +
// rdot_y r_y) + rdot_z r_z) q, k = (c e) q + (gamma edot) q, f = k r), and each node's force
// sums its units' in the reference's order, one unit after another: the same bits. The nodes'
// positions and velocities are copied once into rows of four doubles, so that a unit's r is one
// subtraction of two registers; the sums are kept in rows of four too and copied out at the end.
__attribute__((target("avx2"))) void ComputeUnitForcesAvx2(const FishModel& model,
                                                           const NodeMatrix& x, const NodeMatrix& v,
                                                           const double* rest_lengths,
                                                           double* stiffness, NodeMatrix& force) {
  const int num_nodes = model.num_nodes(), n = model.num_units();
  alignas(32) double x4[4 * kMaxPaddedNodes], v4[4 * kMaxPaddedNodes], f4[4 * kMaxPaddedNodes];
  PadRows(x, x4);
  PadRows(v, v4);
  std::fill(f4, f4 + 4 * num_nodes, 0.0);
  const __m256d one = _mm256_set1_pd(1.0);
  const Unit* units = model.units.data();
  const int full = n - n % 4;
  for (int u0 = 0; u0 < full; u0 += 4) {
    const Unit* g = units + u0;
    const int i[4] = {g[0].i, g[1].i, g[2].i, g[3].i}, j[4] = {g[0].j, g[1].j, g[2].j, g[3].j};
    __m256d r[3], rdot[3];
    Differences(x4, i, j, r);
    Differences(v4, i, j, rdot);
    const __m256d length = _mm256_sqrt_pd(Dot3(r[0], r[1], r[2], r[0], r[1], r[2]));
    const __m256d inv = _mm256_div_pd(one, length);
    const __m256d elongation = _mm256_sub_pd(length, _mm256_loadu_pd(rest_lengths + u0));
    const __m256d rate = _mm256_mul_pd(Dot3(rdot[0], rdot[1], rdot[2], r[0], r[1], r[2]), inv);
    const __m256d c = _mm256_set_pd(g[3].stiffness, g[2].stiffness, g[1].stiffness, g[0].stiffness);
    const __m256d gamma = _mm256_set_pd(g[3].damping, g[2].damping, g[1].damping, g[0].damping);
    const __m256d spring = _mm256_mul_pd(_mm256_mul_pd(c, elongation), inv);
    const __m256d damper = _mm256_mul_pd(_mm256_mul_pd(gamma, rate), inv);
    const __m256d k = _mm256_add_pd(spring, damper);
    _mm256_storeu_pd(stiffness + u0, k);
    // f = k r back to rows (f_x, f_y, f_z, 0), one per unit: the transpose's inverse.
    const __m256d f_columns[3] = {_mm256_mul_pd(k, r[0]), _mm256_mul_pd(k, r[1]),
                                  _mm256_mul_pd(k, r[2])};
    __m256d rows[4];
    ColumnsToRows(f_columns, rows);
    for (int b = 0; b < 4; ++b) {
      double* fi = f4 + 4 * i[b];
      double* fj = f4 + 4 * j[b];
      _mm256_store_pd(fi, _mm256_add_pd(_mm256_load_pd(fi), rows[b]));
      _mm256_store_pd(fj, _mm256_sub_pd(_mm256_load_pd(fj), rows[b]));
    }
  }
  // The last n % 4 units one at a time, in the reference's operations.
  for (int u = full; u < n; ++u) {
    const Unit& unit = units[u];
    const Vec3 f = UnitForceOnI(unit, x, v, rest_lengths[u], stiffness[u]);
    for (int a = 0; a < 3; ++a) {
      f4[4 * unit.i + a] += f[a];
      f4[4 * unit.j + a] -= f[a];
    }
  }
  UnpadRows(f4, num_nodes, force);
}
#endif

}  // namespace

void ComputeUnitForcesReference(const FishModel& model, const NodeMatrix& positions,
                                const NodeMatrix& velocities,
                                const std::vector<double>& rest_lengths,
                                std::vector<double>& stiffness, NodeMatrix& unit_force) {
  unit_force.setZero();
  const int num_units = model.num_units();
  for (int u = 0; u < num_units; ++u) {
    const Unit& unit = model.units[u];
    // f_i = k r, f_j = -k r.
    const Vec3 f = UnitForceOnI(unit, positions, velocities, rest_lengths[u], stiffness[u]);
    unit_force.row(unit.i) += f.transpose();
    unit_force.row(unit.j) -= f.transpose();
  }
}

void ComputeUnitForces(const FishModel& model, const NodeMatrix& positions,
                       const NodeMatrix& velocities, const std::vector<double>& rest_lengths,
                       std::vector<double>& stiffness, NodeMatrix& unit_force) {
#ifdef FISH_AVX2
  if (ProcessorHasAvx2() && model.num_nodes() <= kMaxPaddedNodes) {
    ComputeUnitForcesAvx2(model, positions, velocities, rest_lengths.data(), stiffness.data(),
                          unit_force);
    return;
  }
#endif
  ComputeUnitForcesReference(model, positions, velocities, rest_lengths, stiffness, unit_force);
}

}  // namespace fish::sim
