#pragma once
/// \file
/// Block LDL^T of a symmetric matrix banded in 3 x 3 blocks (n x n blocks, block half-bandwidth
/// w), in place, for the reactive water model's 69 x 69 system (reference section o: the added
/// mass m n n^T per station couples x, y and z, so the scalar 23 x 23 solve with three
/// right-hand sides becomes one solve banded in 3 x 3 blocks). Storage is allocated once by the
/// constructor; Factor and Solve never allocate.

#include <Eigen/Core>
#include <vector>

#include "fish/sim/types.h"

namespace fish::sim {

/// A symmetric (3n) x (3n) matrix stored as its lower band of 3 x 3 blocks: block (row, col)
/// with row - w <= col <= row lives at BlockSlot(row, col), 9 doubles row-major.
class BlockBandLdlt {
 public:
  /// Allocates n x n blocks of block half-bandwidth w (0 <= w < n), all zero.
  BlockBandLdlt(int n, int half_bandwidth);

  /// Number of block rows (nodes).
  int size() const { return n_; }
  /// Block half-bandwidth.
  int half_bandwidth() const { return w_; }
  /// Offset of block (row, col), row - w <= col <= row, into blocks().
  int BlockSlot(int row, int col) const { return 9 * (row * (w_ + 1) + (col - row + w_)); }
  /// The block storage, for assembly before Factor(); holds L and D afterwards.
  double* blocks() { return blocks_.data(); }
  /// Sets every entry to zero.
  void SetZero();
  /// Adds a to the (block-row, block-col) block's entry (r, c); block-row >= block-col.
  void Add(int row, int col, int r, int c, double a) {
    blocks_[BlockSlot(row, col) + 3 * r + c] += a;
  }

  /// The matrix as a dense symmetric matrix; valid before Factor() (for tests and checks).
  Eigen::MatrixXd ToDense() const;

  /// Factors A = L D L^T (L unit block-lower, D block-diagonal) in place. Returns -1 on success,
  /// else the first block row whose diagonal block is not positive definite.
  int Factor();

  /// Solves A x = b in place; b holds node i's (x, y, z) in row i (n rows, 3 columns).
  void Solve(NodeMatrix& rhs) const;

 private:
  int n_;
  int w_;
  std::vector<double> blocks_;
  std::vector<double> inverse_diagonal_;  // D_k^-1, 9 doubles per block row
  std::vector<double> column_;            // Factor's scratch: W = A(i, k) for one column
};

}  // namespace fish::sim
