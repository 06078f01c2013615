#include "fish/sim/block_band_ldlt.h"

#include <algorithm>
#include <cmath>

#include "fish/sim/result.h"

namespace fish::sim {
namespace {

// 3 x 3 row-major helpers: c = a b, c = a b^T, c -= a b^T.
void Mul(const double* a, const double* b, double* c) {
  for (int r = 0; r < 3; ++r)
    for (int q = 0; q < 3; ++q)
      c[3 * r + q] = a[3 * r] * b[q] + a[3 * r + 1] * b[3 + q] + a[3 * r + 2] * b[6 + q];
}
void SubMulTransposed(const double* a, const double* b, double* c) {
  for (int r = 0; r < 3; ++r)
    for (int q = 0; q < 3; ++q)
      c[3 * r + q] -=
          a[3 * r] * b[3 * q] + a[3 * r + 1] * b[3 * q + 1] + a[3 * r + 2] * b[3 * q + 2];
}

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

}  // namespace

BlockBandLdlt::BlockBandLdlt(int n, int half_bandwidth)
    : n_(n),
      w_(half_bandwidth),
      blocks_(static_cast<size_t>(9 * n * (half_bandwidth + 1)), 0.0),
      inverse_diagonal_(static_cast<size_t>(9 * n), 0.0),
      column_(static_cast<size_t>(9 * half_bandwidth), 0.0) {
  FISH_ASSERT(n > 0 && half_bandwidth >= 0 && half_bandwidth < n);
}

void BlockBandLdlt::SetZero() { std::fill(blocks_.begin(), blocks_.end(), 0.0); }

Eigen::MatrixXd BlockBandLdlt::ToDense() const {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(3 * n_, 3 * n_);
  for (int i = 0; i < n_; ++i)
    for (int j = std::max(0, i - w_); j <= i; ++j)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          const double v = blocks_[BlockSlot(i, j) + 3 * r + c];
          if (i == j && c > r) continue;  // the diagonal block's lower half is the stored one
          a(3 * i + r, 3 * j + c) = a(3 * j + c, 3 * i + r) = v;
        }
  return a;
}

// Right-looking block LDL^T: with D_k known, L(i,k) = W(i,k) D_k^-1 and the trailing blocks
// A(i,j) -= L(i,k) W(j,k)^T for k < j <= i <= k + w, W the blocks of column k before scaling.
int BlockBandLdlt::Factor() {
  double* a = blocks_.data();
  for (int k = 0; k < n_; ++k) {
    double* dk = a + BlockSlot(k, k);
    // Use the lower triangle of the diagonal block (the one assembled and updated).
    dk[1] = dk[3];
    dk[2] = dk[6];
    dk[5] = dk[7];
    double* inv = inverse_diagonal_.data() + 9 * k;
    if (!InverseSpd(dk, inv)) return k;
    const int last = std::min(n_ - 1, k + w_);
    for (int i = k + 1; i <= last; ++i) {
      double* aik = a + BlockSlot(i, k);
      double* w = column_.data() + 9 * (i - k - 1);
      std::copy(aik, aik + 9, w);
      Mul(w, inv, aik);  // L(i,k)
    }
    for (int i = k + 1; i <= last; ++i) {
      const double* lik = a + BlockSlot(i, k);
      for (int j = k + 1; j <= i; ++j)
        SubMulTransposed(lik, column_.data() + 9 * (j - k - 1), a + BlockSlot(i, j));
    }
  }
  return -1;
}

void BlockBandLdlt::Solve(NodeMatrix& rhs) const {
  FISH_ASSERT(rhs.rows() == n_);
  const double* a = blocks_.data();
  double* b = rhs.data();  // row-major: node i's (x, y, z) at b[3i..3i+2]
  // Forward: y_i -= L(i,k) y_k once y_k is final.
  for (int k = 0; k < n_; ++k) {
    const double* yk = b + 3 * k;
    for (int i = k + 1; i <= std::min(n_ - 1, k + w_); ++i) {
      const double* l = a + BlockSlot(i, k);
      for (int r = 0; r < 3; ++r)
        b[3 * i + r] -= l[3 * r] * yk[0] + l[3 * r + 1] * yk[1] + l[3 * r + 2] * yk[2];
    }
  }
  // Diagonal: z_i = D_i^-1 y_i.
  for (int i = 0; i < n_; ++i) {
    const double* inv = inverse_diagonal_.data() + 9 * i;
    const double y0 = b[3 * i], y1 = b[3 * i + 1], y2 = b[3 * i + 2];
    for (int r = 0; r < 3; ++r)
      b[3 * i + r] = inv[3 * r] * y0 + inv[3 * r + 1] * y1 + inv[3 * r + 2] * y2;
  }
  // Back: x_k -= L(i,k)^T x_i once x_i is final.
  for (int i = n_ - 1; i >= 0; --i) {
    const double* xi = b + 3 * i;
    for (int k = std::max(0, i - w_); k < i; ++k) {
      const double* l = a + BlockSlot(i, k);
      for (int c = 0; c < 3; ++c)
        b[3 * k + c] -= l[c] * xi[0] + l[3 + c] * xi[1] + l[6 + c] * xi[2];
    }
  }
}

}  // namespace fish::sim
