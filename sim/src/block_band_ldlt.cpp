#include "fish/sim/block_band_ldlt.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fish/sim/result.h"

namespace fish::sim {
namespace {

// Inverse of a symmetric 3 x 3 block; false unless it is positive definite (leading minors > 0).
bool InverseSpd(const double* m, double* inv) {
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
      first_column_(std::move(first_column)) {
  FISH_ASSERT(n > 0 && half_bandwidth >= 0 && half_bandwidth < n);
  FISH_ASSERT(static_cast<int>(first_column_.size()) == n);
  for (int i = 0; i < n; ++i)
    FISH_ASSERT(first_column_[i] >= std::max(0, i - w_) && first_column_[i] <= i);
}

void BlockBandLdlt::SetZero() {
  for (int i = 0; i < n_; ++i)
    for (int r = 0; r < 3; ++r) {
      const int row = 3 * i + r;
      double* first = storage_.data() + Slot(row, 3 * first_column_[i]);
      std::fill(first, storage_.data() + Slot(row, row) + 1, 0.0);
    }
}

Eigen::MatrixXd BlockBandLdlt::ToDense() const {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3 * n_, 3 * n_);
  for (int row = 0; row < 3 * n_; ++row)
    for (int col = 3 * first_column_[row / 3]; col <= row; ++col)
      a(row, col) = a(col, row) = storage_[static_cast<size_t>(Slot(row, col))];
  return a;
}

// Right-looking block LDL^T, one block column (three scalar columns) at a time: with D_k known,
// L(i,k) = W(i,k) D_k^-1 and the trailing entries A(i,j) -= L(i,k) W(j,k)^T for
// k < j <= i <= k + w, W the blocks of column k before scaling. In scalar rows that is, for each
// row R below the pivot block, A(R, C) -= sum_q L(R, 3k+q) W(C, 3k+q) over the contiguous columns
// 3k+3 <= C <= R (only the lower triangle of diagonal blocks): independent updates, no chains.
int BlockBandLdlt::Factor() {
  double* __restrict a = storage_.data();
  const int rows = 3 * w_;
  double* __restrict wt0 = column_.data();  // wt_q[C - 3k - 3] = W(C, 3k + q)
  double* __restrict wt1 = wt0 + rows;
  double* __restrict wt2 = wt1 + rows;
  for (int k = 0; k < n_; ++k) {
    const int pivot = 3 * k;
    const double* d0 = a + Slot(pivot, pivot);
    const double* d1 = a + Slot(pivot + 1, pivot);
    const double* d2 = a + Slot(pivot + 2, pivot);
    const double dk[9] = {d0[0], d1[0], d2[0], d1[0], d1[1], d2[1], d2[0], d2[1], d2[2]};
    double* inv = inverse_diagonal_.data() + 9 * k;
    if (!InverseSpd(dk, inv)) return k;
    const int last = std::min(n_ - 1, k + w_);
    // W and L = W D_k^-1 for the block rows below (zero W outside the envelope).
    for (int i = k + 1; i <= last; ++i) {
      const bool inside = first_column_[i] <= k;
      for (int r = 0; r < 3; ++r) {
        const int row = 3 * i + r, m = row - pivot - 3;
        if (!inside) {
          wt0[m] = wt1[m] = wt2[m] = 0.0;
          continue;
        }
        double* l = a + Slot(row, pivot);
        const double w0 = l[0], w1 = l[1], w2 = l[2];
        wt0[m] = w0;
        wt1[m] = w1;
        wt2[m] = w2;
        for (int q = 0; q < 3; ++q) l[q] = w0 * inv[q] + w1 * inv[3 + q] + w2 * inv[6 + q];
      }
    }
    // Schur complement update of the trailing envelope.
    for (int i = k + 1; i <= last; ++i) {
      if (first_column_[i] > k) continue;
      for (int r = 0; r < 3; ++r) {
        const int row = 3 * i + r;
        const double* l = a + Slot(row, pivot);
        const double l0 = l[0], l1 = l[1], l2 = l[2];
        double* __restrict target = a + Slot(row, pivot + 3);
        const int count = row - pivot - 2;
        for (int m = 0; m < count; ++m) target[m] -= l0 * wt0[m] + l1 * wt1[m] + l2 * wt2[m];
      }
    }
  }
  return -1;
}

void BlockBandLdlt::Solve(NodeMatrix& rhs) const {
  FISH_ASSERT(rhs.rows() == n_);
  const double* a = storage_.data();
  double* b = rhs.data();  // row-major: node i's (x, y, z) at b[3i..3i+2]
  // Forward: y_i -= L(i,k) y_k once y_k is final (block column by block column).
  for (int k = 0; k < n_; ++k) {
    const double y0 = b[3 * k], y1 = b[3 * k + 1], y2 = b[3 * k + 2];
    const int last = std::min(n_ - 1, k + w_);
    for (int i = k + 1; i <= last; ++i) {
      if (first_column_[i] > k) continue;
      for (int r = 0; r < 3; ++r) {
        const double* l = a + Slot(3 * i + r, 3 * k);
        b[3 * i + r] -= l[0] * y0 + l[1] * y1 + l[2] * y2;
      }
    }
  }
  // Diagonal: z_i = D_i^-1 y_i.
  for (int i = 0; i < n_; ++i) {
    const double* inv = inverse_diagonal_.data() + 9 * i;
    const double y0 = b[3 * i], y1 = b[3 * i + 1], y2 = b[3 * i + 2];
    for (int r = 0; r < 3; ++r)
      b[3 * i + r] = inv[3 * r] * y0 + inv[3 * r + 1] * y1 + inv[3 * r + 2] * y2;
  }
  // Back: x_k -= L(i,k)^T x_i once x_i is final; block row i's L spans contiguous columns.
  for (int i = n_ - 1; i >= 0; --i) {
    const double x0 = b[3 * i], x1 = b[3 * i + 1], x2 = b[3 * i + 2];
    const int first = 3 * first_column_[i], count = 3 * i - first;
    const double* __restrict l0 = a + Slot(3 * i, first);
    const double* __restrict l1 = a + Slot(3 * i + 1, first);
    const double* __restrict l2 = a + Slot(3 * i + 2, first);
    double* __restrict x = b + first;
    for (int c = 0; c < count; ++c) x[c] -= l0[c] * x0 + l1[c] * x1 + l2[c] * x2;
  }
}

}  // namespace fish::sim
