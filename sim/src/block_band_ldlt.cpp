#include "fish/sim/block_band_ldlt.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fish/sim/band_ldlt.h"
#include "fish/sim/result.h"
#include "target_clones.h"

namespace fish::sim {
namespace {

// Inverse of a symmetric 3 x 3 block; false unless it is positive definite (leading minors > 0).
[[gnu::always_inline]] inline bool InverseSpd(const double* m, double* inv) {
  const double a = m[0], b = m[1], c = m[2], d = m[4], e = m[5], f = m[8];
  const double minor2 = a * d - b * b;
  const double c00 = d * f - e * e, c01 = c * e - b * f, c02 = b * e - c * d;
  const double det = a * c00 + b * c01 + c * c02;
  if (!(a > 0 && minor2 > 0 && det > 0 && std::isfinite(det))) return false;
  const double s = 1.0 / det;
  inv[0] = c00 * s;
  inv[1] = inv[3] = c01 * s;
  inv[2] = inv[6] = c02 * s;
  inv[4] = (a * f - c * c) * s;
  inv[5] = inv[7] = (b * c - a * e) * s;
  inv[8] = minor2 * s;
  return true;
}

using Pair = Eigen::Map<Eigen::Array2d>;
using ConstPair = Eigen::Map<const Eigen::Array2d>;

// Three scalar rows of a block row in the Schur update, two columns at a time (count even):
// t_r[m] -= l[3r] wt_0[m] + l[3r+1] wt_1[m] + l[3r+2] wt_2[m], in that order.
[[gnu::always_inline]] inline void SchurRows(int count, const double* l,
                                             const double* __restrict wt0,
                                             const double* __restrict wt1,
                                             const double* __restrict wt2, double* __restrict t0,
                                             double* __restrict t1, double* __restrict t2) {
  const double l00 = l[0], l01 = l[1], l02 = l[2], l10 = l[3], l11 = l[4], l12 = l[5];
  const double l20 = l[6], l21 = l[7], l22 = l[8];
  // Plain loops the compiler vectorises to the width the clone allows (Factor's avx2 clone:
  // four doubles), elementwise, so the same bits whatever the width.
  for (int m = 0; m < count; ++m) {
    const double w0 = wt0[m], w1 = wt1[m], w2 = wt2[m];
    t0[m] -= l00 * w0 + l01 * w1 + l02 * w2;
    t1[m] -= l10 * w0 + l11 * w1 + l12 * w2;
    t2[m] -= l20 * w0 + l21 * w1 + l22 * w2;
  }
}

std::vector<int> FullBandProfile(int n, int w) {
  std::vector<int> first(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) first[i] = std::max(0, i - w);
  return first;
}

}  // namespace

BlockBandLdlt::BlockBandLdlt(int n, int half_bandwidth)
    : BlockBandLdlt(n, half_bandwidth, FullBandProfile(n, half_bandwidth)) {}

BlockBandLdlt::BlockBandLdlt(int n, int half_bandwidth, std::vector<int> first_column)
    : n_(n),
      w_(half_bandwidth),
      stride_(3 * half_bandwidth + 3),
      storage_(static_cast<size_t>(3 * n * (3 * half_bandwidth + 3)), 0.0),
      inverse_diagonal_(static_cast<size_t>(9 * n), 0.0),
      column_(static_cast<size_t>(9 * half_bandwidth), 0.0),
      first_column_(std::move(first_column)),
      last_row_(static_cast<size_t>(n), 0) {
  FISH_ASSERT(n > 0 && half_bandwidth >= 0 && half_bandwidth < n);
  FISH_ASSERT(static_cast<int>(first_column_.size()) == n);
  for (int i = 0; i < n; ++i)
    FISH_ASSERT(first_column_[i] >= std::max(0, i - w_) && first_column_[i] <= i);
  for (int k = 0; k < n; ++k) {
    last_row_[k] = k;
    for (int i = k + 1; i <= std::min(n - 1, k + w_); ++i)
      if (first_column_[i] <= k) last_row_[k] = i;
  }
}

void BlockBandLdlt::SetZero() { std::fill(storage_.begin(), storage_.end(), 0.0); }

// Writes every entry of the envelope (so no zeroing first): blocks s_ij I (diagonal blocks'
// lower triangles).
void BlockBandLdlt::SetFromScalar(const BandLdlt& scalar) {
  FISH_ASSERT(scalar.size() == n_ && scalar.half_bandwidth() == w_);
  double* a = storage_.data();
  const double* s = scalar.band();
  for (int i = 0; i < n_; ++i) {
    for (int j = std::max(0, i - w_); j < first_column_[i]; ++j)
      FISH_ASSERT(s[scalar.Slot(i, j)] == 0.0);      // nothing outside the envelope
    const double* s_row = s + scalar.Slot(i, 0);     // s_row[j] is entry (i, j)
    double* row0 = a + (3 * i + 1) * (stride_ - 1);  // row_r[C] is entry (3i + r, C)
    double* row1 = row0 + (stride_ - 1);
    double* row2 = row1 + (stride_ - 1);
    for (int c = 3 * first_column_[i]; c < 3 * i; c += 3) {
      const double v = s_row[c / 3];
      row0[c] = v;
      row0[c + 1] = row0[c + 2] = 0.0;
      row1[c] = row1[c + 2] = 0.0;
      row1[c + 1] = v;
      row2[c] = row2[c + 1] = 0.0;
      row2[c + 2] = v;
    }
    const double sii = s_row[i];
    const int c = 3 * i;
    row0[c] = sii;
    row1[c] = 0.0;
    row1[c + 1] = sii;
    row2[c] = row2[c + 1] = 0.0;
    row2[c + 2] = sii;
  }
}

Eigen::MatrixXd BlockBandLdlt::ToDense() const {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3 * n_, 3 * n_);
  for (int row = 0; row < 3 * n_; ++row)
    for (int col = 3 * first_column_[row / 3]; col <= row; ++col)
      a(row, col) = a(col, row) = storage_[static_cast<size_t>(Slot(row, col))];
  return a;
}

namespace {

// Right-looking block LDL^T, one block column (three scalar columns) at a time: with D_k known,
// L(i,k) = W(i,k) D_k^-1 and the trailing entries A(i,j) -= L(i,k) W(j,k)^T for
// k < j <= i <= k + w, W the blocks of column k before scaling. In scalar rows that is, for each
// row R below the pivot block, A(R, C) -= sum_q L(R, 3k+q) W(C, 3k+q) over the contiguous columns
// 3k+3 <= C <= R (only the lower triangle of diagonal blocks): independent updates, no chains.
//
// With Rhs, the forward substitution L y = b of the step's right-hand side b (node i's x, y, z in
// b[3i .. 3i + 2]) as well: once block column k of L is known, y_i -= L(i,k) y_k for the block
// rows i it reaches, each row's sum of three products in Solve's order and each row's updates in
// ascending k, so the same bits as Factor then Solve's forward loop, with the updates hidden by
// the factorisation's longer chain from pivot to pivot.
template <bool Rhs>
[[gnu::always_inline]] inline int FactorBlocks(int n, int w, int stride, const int* first_column,
                                               const int* last_row, double* __restrict a,
                                               double* __restrict inverse_diagonal,
                                               double* __restrict column, double* __restrict b) {
  const int step = stride - 1;      // row R's entry (R, C) is at a[(R + 1) * step + C]
  double* __restrict wt0 = column;  // wt_q[C - 3k - 3] = W(C, 3k + q)
  double* __restrict wt1 = wt0 + 3 * w;
  double* __restrict wt2 = wt1 + 3 * w;
  for (int k = 0; k < n; ++k) {
    const int pivot = 3 * k;
    const double* d0 = a + (pivot + 1) * step + pivot;
    const double* d1 = d0 + step;
    const double* d2 = d1 + step;
    const double dk[9] = {d0[0], d1[0], d2[0], d1[0], d1[1], d2[1], d2[0], d2[1], d2[2]};
    double* inv_k = inverse_diagonal + 9 * k;
    if (!InverseSpd(dk, inv_k)) return k;
    const Eigen::Array2d inv0(inv_k[0], inv_k[1]), inv1(inv_k[3], inv_k[4]),
        inv2(inv_k[6], inv_k[7]);
    const double i02 = inv_k[2], i12 = inv_k[5], i22 = inv_k[8];
    const int last = last_row[k];
    // First every block row's W(i,k) (zero outside the envelope) and L(i,k) = W(i,k) D_k^-1,
    // then the updates of the block rows, row i's needing W(j,k) for k < j <= i only. Apart, so
    // that the updates' vector loads of W do not wait on the scalar stores that wrote it just
    // before (store-to-load forwarding cannot serve a load that spans several stores). No update
    // of column k touches column k, so the order changes no value.
    for (int i = k + 1; i <= last; ++i) {
      const int m0 = 3 * (i - k - 1);
      if (first_column[i] > k) {
        for (int q = 0; q < 3; ++q) wt0[m0 + q] = wt1[m0 + q] = wt2[m0 + q] = 0.0;
        continue;
      }
      double* p = a + (3 * i + 1) * step + pivot;  // (3i + r, 3k ..) at p[r step ..]
      for (int r = 0; r < 3; ++r, p += step) {
        const double w0 = p[0], w1 = p[1], w2 = p[2];
        wt0[m0 + r] = w0;
        wt1[m0 + r] = w1;
        wt2[m0 + r] = w2;
        // L(r, 0..1) as a pair, L(r, 2) alone; each w0 inv(0,q) + w1 inv(1,q) + w2 inv(2,q).
        Pair{p} = w0 * inv0 + w1 * inv1 + w2 * inv2;
        p[2] = w0 * i02 + w1 * i12 + w2 * i22;
      }
    }
    for (int i = k + 1; i <= last; ++i) {
      if (first_column[i] > k) continue;
      const int m0 = 3 * (i - k - 1);
      double* p0 = a + (3 * i + 1) * step + pivot;  // (3i + r, 3k ..) at p_r[0 ..]
      double* p1 = p0 + step;
      double* p2 = p1 + step;
      const double l[9] = {p0[0], p0[1], p0[2], p1[0], p1[1], p1[2], p2[0], p2[1], p2[2]};
      if constexpr (Rhs) {
        const double x0 = b[pivot], x1 = b[pivot + 1], x2 = b[pivot + 2];
        double* __restrict y = b + 3 * i;
        y[0] -= l[0] * x0 + l[1] * x1 + l[2] * x2;
        y[1] -= l[3] * x0 + l[4] * x1 + l[5] * x2;
        y[2] -= l[6] * x0 + l[7] * x1 + l[8] * x2;
      }
      // Columns 3k+3 .. 3i-1 (the blocks between), and column 3i too when that makes the count
      // even (it is in every row's lower triangle); then the rest of the diagonal block.
      double* t0 = p0 + 3;
      double* t1 = p1 + 3;
      double* t2 = p2 + 3;
      const int c = m0, even = m0 + (m0 & 1);
      SchurRows(even, l, wt0, wt1, wt2, t0, t1, t2);
      if (even == c) {  // columns 3i and 3i + 1 left
        t0[c] -= l[0] * wt0[c] + l[1] * wt1[c] + l[2] * wt2[c];
        Pair(t1 + c) -=
            l[3] * ConstPair(wt0 + c) + l[4] * ConstPair(wt1 + c) + l[5] * ConstPair(wt2 + c);
        Pair(t2 + c) -=
            l[6] * ConstPair(wt0 + c) + l[7] * ConstPair(wt1 + c) + l[8] * ConstPair(wt2 + c);
      } else {  // column 3i + 1 left
        t1[c + 1] -= l[3] * wt0[c + 1] + l[4] * wt1[c + 1] + l[5] * wt2[c + 1];
        t2[c + 1] -= l[6] * wt0[c + 1] + l[7] * wt1[c + 1] + l[8] * wt2[c + 1];
      }
      t2[c + 2] -= l[6] * wt0[c + 2] + l[7] * wt1[c + 2] + l[8] * wt2[c + 2];
    }
  }
  return -1;
}

// Solve's diagonal and back substitution, on y (the forward substitution's result) in b.
[[gnu::always_inline]] inline void DiagonalAndBack(int n, int stride, const int* first_column,
                                                   const double* a, const double* inverse_diagonal,
                                                   double* b) {
  const int step = stride - 1;  // row R's entry (R, C) is at a[(R + 1) * step + C]
  // Diagonal: z_i = D_i^-1 y_i.
  for (int i = 0; i < n; ++i) {
    const double* inv = inverse_diagonal + 9 * i;
    const double y0 = b[3 * i], y1 = b[3 * i + 1], y2 = b[3 * i + 2];
    for (int r = 0; r < 3; ++r)
      b[3 * i + r] = inv[3 * r] * y0 + inv[3 * r + 1] * y1 + inv[3 * r + 2] * y2;
  }
  // Back: x_k -= L(i,k)^T x_i once x_i is final; block row i's L spans contiguous columns.
  for (int i = n - 1; i > 0; --i) {
    const double x0 = b[3 * i], x1 = b[3 * i + 1], x2 = b[3 * i + 2];
    const int first = 3 * first_column[i], count = 3 * i - first;
    const double* __restrict l0 = a + (3 * i + 1) * step + first;
    const double* __restrict l1 = l0 + step;
    const double* __restrict l2 = l1 + step;
    double* __restrict x = b + first;
    for (int c = 0; c < count; ++c) x[c] -= l0[c] * x0 + l1[c] * x1 + l2[c] * x2;
  }
}

}  // namespace

FISH_TARGET_CLONES_AVX2 int BlockBandLdlt::Factor() {
  return FactorBlocks<false>(n_, w_, stride_, first_column_.data(), last_row_.data(),
                             storage_.data(), inverse_diagonal_.data(), column_.data(), nullptr);
}

FISH_TARGET_CLONES_AVX2 int BlockBandLdlt::FactorSolve(NodeMatrix& rhs) {
  FISH_ASSERT(rhs.rows() == n_);
  const int bad =
      FactorBlocks<true>(n_, w_, stride_, first_column_.data(), last_row_.data(), storage_.data(),
                         inverse_diagonal_.data(), column_.data(), rhs.data());
  if (bad >= 0) return bad;
  DiagonalAndBack(n_, stride_, first_column_.data(), storage_.data(), inverse_diagonal_.data(),
                  rhs.data());
  return -1;
}

FISH_TARGET_CLONES_AVX2 void BlockBandLdlt::Solve(NodeMatrix& rhs) const {
  FISH_ASSERT(rhs.rows() == n_);
  const double* a = storage_.data();
  const int step = stride_ - 1;  // row R's entry (R, C) is at a[(R + 1) * step + C]
  double* b = rhs.data();        // row-major: node i's (x, y, z) at b[3i..3i+2]
  // Forward: y_i -= L(i,k) y_k for k = first(i), ..., i - 1 in turn (y_k final by then).
  for (int i = 1; i < n_; ++i) {
    const double* p0 = a + (3 * i + 1) * step;
    const double* p1 = p0 + step;
    const double* p2 = p1 + step;
    double y0 = b[3 * i], y1 = b[3 * i + 1], y2 = b[3 * i + 2];
    for (int c = 3 * first_column_[i]; c < 3 * i; c += 3) {
      const double x0 = b[c], x1 = b[c + 1], x2 = b[c + 2];
      y0 -= p0[c] * x0 + p0[c + 1] * x1 + p0[c + 2] * x2;
      y1 -= p1[c] * x0 + p1[c + 1] * x1 + p1[c + 2] * x2;
      y2 -= p2[c] * x0 + p2[c + 1] * x1 + p2[c + 2] * x2;
    }
    b[3 * i] = y0;
    b[3 * i + 1] = y1;
    b[3 * i + 2] = y2;
  }
  DiagonalAndBack(n_, stride_, first_column_.data(), a, inverse_diagonal_.data(), b);
}

}  // namespace fish::sim
