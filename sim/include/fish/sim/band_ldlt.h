#pragma once
/// \file
/// LDL^T factorisation of a symmetric banded matrix, in place, without pivoting (reference
/// section f: Tu factors the banded system matrix once per step and back-substitutes for the
/// x, y and z right-hand sides). Storage is allocated once by the constructor; Factor and Solve
/// never allocate.

#include <Eigen/Core>
#include <vector>

#include "fish/sim/types.h"

namespace fish::sim {

/// A symmetric n x n matrix with half-bandwidth w, stored as its lower band, row-major:
/// entry (row, col) with row - w <= col <= row lives at row * (w + 1) + (col - row + w), so the
/// diagonal is the last entry of each row. Entries left of column 0 are unused padding.
class BandLdlt {
 public:
  /// Allocates an n x n matrix of half-bandwidth w (0 <= w < n), all zero.
  BandLdlt(int n, int half_bandwidth);
  /// Same, with a skyline profile inside the band: first_column[i] (in [max(0, i - w), i]) is the
  /// first column of row i that may be nonzero. LDL^T fills in only inside this envelope (Tu's
  /// skyline scheme, docs/model.md section f), so Factor and Solve skip everything left of it.
  BandLdlt(int n, int half_bandwidth, std::vector<int> first_column);

  /// Matrix size.
  int size() const { return n_; }
  /// Half-bandwidth.
  int half_bandwidth() const { return w_; }
  /// Offset of entry (row, col), row - w <= col <= row, into band().
  int Slot(int row, int col) const { return row * (w_ + 1) + (col - row + w_); }
  /// The band storage, for assembly before Factor(); holds L and D afterwards.
  double* band() { return band_.data(); }
  const double* band() const { return band_.data(); }
  /// Sets every entry to zero.
  void SetZero();

  /// The matrix as a dense symmetric matrix; valid before Factor() (for tests and checks).
  Eigen::MatrixXd ToDense() const;

  /// Factors A = L D L^T in place. Returns -1 on success, else the first row whose pivot D is
  /// not finite and positive (the matrix is then not positive definite: a failed step).
  int Factor();

  /// Factor() and Solve(rhs) in one call, with the same bits: the forward substitution runs
  /// inside the factorisation, each row's update as soon as its column of L is known, where the
  /// factorisation's pivot chain hides it. Returns as Factor(); on failure rhs holds a partial
  /// forward substitution. Units: rhs holds B (n x 3) on entry and X = A^-1 B on return (those of
  /// B over A's). On x86-64 builds with an AVX2 processor (and n <= 128) the right-hand side's
  /// rows are padded to four doubles so that each row's update is one vector operation, and the
  /// section m skyline (HasSectionMProfile) takes a kernel unrolled for it: the same bits as
  /// FactorSolveReference.
  int FactorSolve(NodeMatrix& rhs);
  /// FactorSolve with the x, y, z rows as they are, for any processor (the reference the padded
  /// AVX2 path is tested against); units and return value as FactorSolve's.
  int FactorSolveReference(NodeMatrix& rhs);
  /// Whether FactorSolve takes its kernel unrolled at compile time for the skyline of the
  /// docs/model.md section m fish's 23 nodes (the built-in fish's and config/fish's tu.yaml,
  /// tu_lighthill.yaml and tu_original.yaml; tu_25cm.yaml's fin rays widen it): the
  /// matrix has that skyline and fishsim was built for x86-64 (the kernel runs on AVX2
  /// processors; others take the loops).
  bool HasSectionMProfile() const;
  /// Solves A X = B in place for B with n rows and 3 columns (x, y, z); call after Factor().
  void Solve(NodeMatrix& rhs) const;
  /// Solves A X = B in place for B with n rows and cols columns, cols a multiple of 4 (pad with
  /// zero columns), row-major (row i's entries at rhs[cols i .. cols i + cols - 1]); call after
  /// Factor(). Units: those of B over A's. leading_chunks, if given (n entries, non-decreasing,
  /// each in [1, cols / 4]), says that the columns from 4 leading_chunks[k] on are zero in rows
  /// 0..k, so the forward substitution skips them there.
  void Solve(double* rhs, int cols, const int* leading_chunks = nullptr) const;

 private:
  int n_;
  int w_;
  std::vector<double> band_;
  std::vector<double> inverse_diagonal_;
  std::vector<double> column_;     // Factor's scratch: one column of W = L D
  std::vector<int> first_column_;  // skyline profile: first structurally nonzero column per row
  bool section_m_ = false;         // HasSectionMProfile(), asked once
};

}  // namespace fish::sim
