#include "fish/sim/band_ldlt.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "fish/sim/result.h"
#include "target_clones.h"

namespace fish::sim {

namespace {

std::vector<int> FullBandProfile(int n, int w) {
  std::vector<int> first(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) first[i] = std::max(0, i - w);
  return first;
}

}  // namespace

BandLdlt::BandLdlt(int n, int half_bandwidth)
    : BandLdlt(n, half_bandwidth, FullBandProfile(n, half_bandwidth)) {}

BandLdlt::BandLdlt(int n, int half_bandwidth, std::vector<int> first_column)
    : n_(n),
      w_(half_bandwidth),
      band_(static_cast<size_t>(n * (half_bandwidth + 1)), 0.0),
      inverse_diagonal_(static_cast<size_t>(n), 0.0),
      column_(static_cast<size_t>(half_bandwidth), 0.0),
      first_column_(std::move(first_column)) {
  FISH_ASSERT(n > 0 && half_bandwidth >= 0 && half_bandwidth < n);
  FISH_ASSERT(static_cast<int>(first_column_.size()) == n);
  for (int i = 0; i < n; ++i)
    FISH_ASSERT(first_column_[i] >= std::max(0, i - w_) && first_column_[i] <= i);
}

void BandLdlt::SetZero() { std::fill(band_.begin(), band_.end(), 0.0); }

Eigen::MatrixXd BandLdlt::ToDense() const {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n_, n_);
  for (int i = 0; i < n_; ++i)
    for (int j = std::max(0, i - w_); j <= i; ++j) a(i, j) = a(j, i) = band_[Slot(i, j)];
  return a;
}

// Right-looking (outer-product) LDL^T: once column k's pivot is known, every entry it updates,
// A(i,j) -= L(i,k) D(k) L(j,k) for k < j <= i <= k + w, is independent of the others. (The
// left-looking form's inner dot products are one long chain of dependent subtractions, which
// without reassociation (docs/architecture.md section 4) runs at floating-point latency, not
// throughput.)
int BandLdlt::Factor() {
  double* __restrict a = band_.data();
  double* __restrict w_col = column_.data();  // W(i) = A(i,k) = L(i,k) D(k), for i = k+1 .. k+w
  for (int k = 0; k < n_; ++k) {
    const double d = a[Slot(k, k)];
    if (!(std::isfinite(d) && d > 0)) return k;
    const double inv = 1.0 / d;
    inverse_diagonal_[k] = inv;
    const int last = std::min(n_ - 1, k + w_);
    for (int i = k + 1; i <= last; ++i) {
      if (first_column_[i] > k) {
        w_col[i - k - 1] = 0.0;  // outside the skyline: L(i,k) = 0
        continue;
      }
      double& aik = a[Slot(i, k)];
      w_col[i - k - 1] = aik;
      aik *= inv;  // L(i,k)
    }
    // Schur complement update of the trailing envelope (rows with L(i,k) != 0 only).
    for (int i = k + 1; i <= last; ++i) {
      if (first_column_[i] > k) continue;
      const double lik = a[Slot(i, k)];
      double* __restrict row_i = a + Slot(i, k + 1);  // row_i[m] is entry (i, k + 1 + m)
      const int count = i - k;
      for (int m = 0; m < count; ++m) row_i[m] -= lik * w_col[m];
    }
  }
  return -1;
}

namespace {

// Forward substitution, diagonal and back substitution for right-hand sides stored row-major,
// `width` doubles a row: Width > 0 fixes the width at compile time (the x, y, z columns of
// every step); Width == 0 takes `chunks` chunks of 4 columns a row, so that the inner loops are
// fixed-length and vectorise. leading_chunks (Width == 0, may be null): at pivot k the forward
// substitution updates only the first leading_chunks[k] chunks (the others are still zero in
// rows 0..k, so L^-1 leaves them zero there).
template <int Width>
[[gnu::always_inline]] inline void SolveRows(int n, int w, const double* a,
                                             const double* inverse_diagonal,
                                             const int* first_column, double* b, int chunks,
                                             const int* leading_chunks) {
  constexpr int kChunk = Width > 0 ? Width : 4;
  const int width = Width > 0 ? Width : 4 * chunks;
  const int all = Width > 0 ? 1 : chunks;
  auto slot = [w](int row, int col) { return row * (w + 1) + (col - row + w); };
  // dst -= l src over the first `count` chunks of one row of the right-hand sides.
  auto axpy = [](int count, double l, const double* __restrict src, double* __restrict dst) {
    for (int q = 0; q < count; ++q)
      for (int c = 0; c < kChunk; ++c) dst[kChunk * q + c] -= l * src[kChunk * q + c];
  };
  // Forward substitution with the unit lower triangle L, column by column (independent updates).
  for (int k = 0; k < n; ++k) {
    const int count = leading_chunks != nullptr ? leading_chunks[k] : all;
    const int last = std::min(n - 1, k + w);
    for (int i = k + 1; i <= last; ++i) {
      if (first_column[i] > k) continue;
      axpy(count, a[slot(i, k)], b + width * k, b + width * i);
    }
  }
  // Diagonal: z = D^-1 y.
  for (int i = 0; i < n; ++i) {
    const double inv = inverse_diagonal[i];
    double* bi = b + width * i;
    for (int c = 0; c < width; ++c) bi[c] *= inv;
  }
  // Back substitution with L^T, column by column: once x_i is final, x_k -= L(i,k) x_i for k < i.
  for (int i = n - 1; i >= 0; --i) {
    const double* row_i = a + slot(i, 0);
    for (int k = first_column[i]; k < i; ++k) axpy(all, row_i[k], b + width * i, b + width * k);
  }
}

}  // namespace

void BandLdlt::Solve(NodeMatrix& rhs) const {
  FISH_ASSERT(rhs.rows() == n_);
  SolveRows<3>(n_, w_, band_.data(), inverse_diagonal_.data(), first_column_.data(), rhs.data(), 1,
               nullptr);
}

// Compiled for AVX2 and for the baseline, chosen at run time: the same elementwise IEEE
// operations in the same order (no contraction), so the same bits, in half the instructions.
FISH_TARGET_CLONES_AVX2 void BandLdlt::Solve(double* rhs, int cols,
                                             const int* leading_chunks) const {
  FISH_ASSERT(cols >= 0 && cols % 4 == 0);
  SolveRows<0>(n_, w_, band_.data(), inverse_diagonal_.data(), first_column_.data(), rhs, cols / 4,
               leading_chunks);
}

}  // namespace fish::sim
