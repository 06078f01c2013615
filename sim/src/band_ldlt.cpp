#include "fish/sim/band_ldlt.h"

#include <algorithm>
#include <cmath>

#include "fish/sim/result.h"

namespace fish::sim {

BandLdlt::BandLdlt(int n, int half_bandwidth)
    : n_(n),
      w_(half_bandwidth),
      band_(static_cast<size_t>(n * (half_bandwidth + 1)), 0.0),
      inverse_diagonal_(static_cast<size_t>(n), 0.0) {
  FISH_ASSERT(n > 0 && half_bandwidth >= 0 && half_bandwidth < n);
}

void BandLdlt::SetZero() { std::fill(band_.begin(), band_.end(), 0.0); }

Eigen::MatrixXd BandLdlt::ToDense() const {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n_, n_);
  for (int i = 0; i < n_; ++i)
    for (int j = std::max(0, i - w_); j <= i; ++j) a(i, j) = a(j, i) = band_[Slot(i, j)];
  return a;
}

int BandLdlt::Factor() {
  double* a = band_.data();
  for (int i = 0; i < n_; ++i) {
    const int j0 = std::max(0, i - w_);
    double* row_i = a + Slot(i, 0);  // row_i[k] is entry (i, k) for j0 <= k <= i
    // W(i,j) = L(i,j) D(j) = A(i,j) - sum_k W(i,k) L(j,k), over the columns both rows share.
    for (int j = j0; j < i; ++j) {
      const double* row_j = a + Slot(j, 0);
      double s = row_i[j];
      for (int k = std::max(j0, j - w_); k < j; ++k) s -= row_i[k] * row_j[k];
      row_i[j] = s;
    }
    // D(i) = A(i,i) - sum_k W(i,k)^2 / D(k); then L(i,k) = W(i,k) / D(k).
    double d = row_i[i];
    for (int k = j0; k < i; ++k) {
      const double l = row_i[k] * inverse_diagonal_[k];
      d -= row_i[k] * l;
      row_i[k] = l;
    }
    if (!(std::isfinite(d) && d > 0)) return i;
    row_i[i] = d;
    inverse_diagonal_[i] = 1.0 / d;
  }
  return -1;
}

void BandLdlt::Solve(NodeMatrix& rhs) const {
  FISH_ASSERT(rhs.rows() == n_);
  const double* a = band_.data();
  double* b = rhs.data();  // row-major: node i's (x, y, z) at b[3i..3i+2]
  // Forward substitution with the unit lower triangle L.
  for (int i = 0; i < n_; ++i) {
    const double* row_i = a + Slot(i, 0);
    double sx = b[3 * i], sy = b[3 * i + 1], sz = b[3 * i + 2];
    for (int k = std::max(0, i - w_); k < i; ++k) {
      const double l = row_i[k];
      sx -= l * b[3 * k];
      sy -= l * b[3 * k + 1];
      sz -= l * b[3 * k + 2];
    }
    b[3 * i] = sx;
    b[3 * i + 1] = sy;
    b[3 * i + 2] = sz;
  }
  // Diagonal: z = D^-1 y.
  for (int i = 0; i < n_; ++i) {
    const double inv = inverse_diagonal_[i];
    b[3 * i] *= inv;
    b[3 * i + 1] *= inv;
    b[3 * i + 2] *= inv;
  }
  // Back substitution with L^T: x_i = z_i - sum_{k > i} L(k, i) x_k.
  for (int i = n_ - 1; i >= 0; --i) {
    double sx = b[3 * i], sy = b[3 * i + 1], sz = b[3 * i + 2];
    const int k1 = std::min(n_ - 1, i + w_);
    for (int k = i + 1; k <= k1; ++k) {
      const double l = a[Slot(k, i)];
      sx -= l * b[3 * k];
      sy -= l * b[3 * k + 1];
      sz -= l * b[3 * k + 2];
    }
    b[3 * i] = sx;
    b[3 * i + 1] = sy;
    b[3 * i + 2] = sz;
  }
}

}  // namespace fish::sim
