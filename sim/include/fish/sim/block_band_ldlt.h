#pragma once
/// \file
/// Block LDL^T of a symmetric matrix banded in 3 x 3 blocks (n x n blocks, block half-bandwidth
/// w, optionally a skyline profile of blocks inside the band), in place, for the reactive water
/// model's 69 x 69 system (docs/model.md section o: the added mass M n n^T per station couples x, y
/// and z, so the scalar 23 x 23 solve with three right-hand sides becomes one solve banded in
/// 3 x 3 blocks; AddedMassSolver::kBlockBand). Storage is allocated once by the constructor;
/// Factor and Solve never allocate.

#include <Eigen/Core>
#include <vector>

#include "fish/sim/band_ldlt.h"
#include "fish/sim/types.h"

namespace fish::sim {

/// A symmetric (3n) x (3n) matrix, dimensionless storage of whatever units the caller assembles
/// (the step's system is in mass / time). Stored as its lower band of scalar rows, row-major:
/// scalar entry (row, col), row - (3w + 2) <= col <= row, lives at Slot(row, col), the diagonal
/// last in each row, so block row i's entries in one scalar row are contiguous. Block (i, j) may
/// be nonzero only for first_column[i] <= j <= i (the skyline profile); only the lower triangle
/// of a diagonal block is stored.
class BlockBandLdlt {
 public:
  /// Allocates n x n blocks of block half-bandwidth w (0 <= w < n), all zero (full band).
  BlockBandLdlt(int n, int half_bandwidth);
  /// Same, with a skyline profile of blocks: first_column[i], in [max(0, i - w), i], is the first
  /// block column of block row i that may be nonzero. LDL^T fills in only inside this envelope,
  /// so Factor and Solve skip everything left of it.
  BlockBandLdlt(int n, int half_bandwidth, std::vector<int> first_column);

  /// Number of block rows (nodes).
  int size() const { return n_; }
  /// Block half-bandwidth.
  int half_bandwidth() const { return w_; }
  /// First block column of block row i inside the envelope.
  int first_column(int i) const { return first_column_[i]; }
  /// Distance between consecutive scalar rows in data() (doubles): Slot(r + 1, c + 1) - Slot(r, c).
  int stride() const { return stride_; }
  /// Offset into data() of scalar entry (row, col), col <= row, inside the envelope.
  int Slot(int row, int col) const { return row * stride_ + (col - row + stride_ - 1); }
  /// The storage, for assembly before Factor(); holds L and D afterwards.
  double* data() { return storage_.data(); }
  /// Sets every entry to zero.
  void SetZero();
  /// Sets the matrix to scalar (x) I_3 (every entry of the envelope written): Tu's system for x,
  /// y and z, to which the step adds the added mass (AddAddedMassBlocks). scalar must have this
  /// size and half-bandwidth and nothing outside this profile. Units: those of scalar.
  void SetFromScalar(const BandLdlt& scalar);
  /// Adds a to the (block-row, block-col) block's entry (r, c); block-row >= block-col, inside
  /// the envelope. In a diagonal block only the lower triangle (c <= r) is stored: adding to an
  /// entry above it does nothing.
  void Add(int row, int col, int r, int c, double a) {
    if (row == col && c > r) return;
    storage_[static_cast<size_t>(Slot(3 * row + r, 3 * col + c))] += a;
  }

  /// The matrix as a dense symmetric matrix; valid before Factor() (for tests and checks).
  Eigen::MatrixXd ToDense() const;

  /// Factors A = L D L^T (L unit block-lower, D block-diagonal) in place. Returns -1 on success,
  /// else the first block row whose diagonal block is not positive definite.
  int Factor();

  /// Solves A x = b in place; b holds node i's (x, y, z) in row i (n rows, 3 columns).
  void Solve(NodeMatrix& rhs) const;

  /// Factor() and Solve(rhs) in one call, with the same bits: the forward substitution runs
  /// inside the factorisation, each block row's update as soon as its block column of L is
  /// known, where the factorisation's chain from pivot to pivot hides it. Returns as Factor();
  /// on failure rhs holds a partial forward substitution.
  int FactorSolve(NodeMatrix& rhs);

 private:
  int n_;
  int w_;
  int stride_;                            // scalar half-bandwidth 3w + 2, plus the diagonal
  std::vector<double> storage_;           // 3n scalar rows of stride_ doubles
  std::vector<double> inverse_diagonal_;  // D_k^-1, 9 doubles per block row
  std::vector<double> column_;            // Factor's scratch: W = A(:, 3k..3k+2), transposed
  std::vector<int> first_column_;         // skyline profile, per block row
  std::vector<int> last_row_;             // last block row inside the envelope, per block column
};

}  // namespace fish::sim
