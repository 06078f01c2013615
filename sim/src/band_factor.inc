// BandLdlt's factorisation and the back substitution of rows padded to four doubles, included by
// band_ldlt.cpp twice, after its right-hand-side policies (NoRightHandSide, RowsOfThree,
// PaddedRows): in namespace loops with FISH_UNROLL empty (any skyline, known at run time) and in
// namespace unrolled with FISH_UNROLL a full-unroll pragma, for the section m skyline known at
// compile time, which the compiler turns into straight-line code. No include guard, on purpose.

// Right-looking (outer-product) LDL^T of the band a (n x n, half-bandwidth w, skyline
// first_column) in place, the inverse pivots into inverse_diagonal; w_col is w doubles of scratch.
// Once column k's pivot is known, every entry it updates, A(i,j) -= L(i,k) D(k) L(j,k) for k < j
// <= i <= k + w, is independent of the others. (The left-looking form's inner dot products are
// one long chain of dependent subtractions, which without reassociation (docs/architecture.md
// section 4) runs at floating-point latency, not throughput.) With a right-hand side, the forward
// substitution L y = b of its x, y, z columns as well, column by column: once L's column k
// is known, b_i -= L(i,k) y_k for the rows i > k it reaches, so that every row meets the same
// subtractions in the same order as in SolveRowsLeftLooking's forward loop (the same bits), while
// the factorisation's pivot chain, the longer one, hides them. The right-hand side is rhs, one
// of band_ldlt.cpp's policies (rows of three, or rows padded to four). Returns as
// BandLdlt::Factor.
template <class Rhs>
[[gnu::always_inline]] inline int FactorBand(int n, int w, double* __restrict a,
                                             double* __restrict inverse_diagonal,
                                             double* __restrict w_col, const int* first_column,
                                             Rhs& rhs) {
  auto slot = [w](int row, int col) { return row * (w + 1) + (col - row + w); };
  // The next pivot, carried in a register from the update that makes it: the chain from one
  // pivot to the next (a division, two products and a subtraction) is the factorisation's
  // critical path, and a store and a load on it would add the store-to-load forwarding's
  // latency to every link.
  double next_pivot = a[slot(0, 0)];
  FISH_UNROLL for (int k = 0; k < n; ++k) {
    const double d = next_pivot;
    if (!(std::isfinite(d) && d > 0)) return k;
    const double inv = 1.0 / d;
    inverse_diagonal[k] = inv;
    // The next pivot first, from registers: A(k+1,k+1) -= (A(k+1,k) / D(k)) A(k+1,k), the
    // update the Schur loop below would make (which skips row k + 1).
    if (k + 1 < n) {
      double& pivot = a[slot(k + 1, k + 1)];
      if (first_column[k + 1] <= k) {
        const double w0 = a[slot(k + 1, k)];
        pivot -= (w0 * inv) * w0;
      }
      next_pivot = pivot;
    }
    const int last = std::min(n - 1, k + w);
    FISH_UNROLL for (int i = k + 1; i <= last; ++i) {
      if (first_column[i] > k) {
        w_col[i - k - 1] = 0.0;  // outside the skyline: L(i,k) = 0
        continue;
      }
      double& aik = a[slot(i, k)];
      w_col[i - k - 1] = aik;
      aik *= inv;  // L(i,k)
    }
    if constexpr (Rhs::kSolves) {
      rhs.Pivot(k);  // y_k is final: its last update was at pivot k - 1
      FISH_UNROLL for (int i = k + 1; i <= last; ++i)
        if (first_column[i] <= k) rhs.Update(i, a[slot(i, k)]);
    }
    // Schur complement update of the rest of the trailing envelope (rows with L(i,k) != 0 only).
    FISH_UNROLL for (int i = k + 2; i <= last; ++i) {
      if (first_column[i] > k) continue;
      const double lik = a[slot(i, k)];
      double* __restrict row_i = a + slot(i, k + 1);  // row_i[m] is entry (i, k + 1 + m)
      const int count = i - k;
      FISH_UNROLL for (int m = 0; m < count; ++m) row_i[m] -= lik * w_col[m];
    }
  }
  return -1;
}

#ifdef FISH_AVX2
// BackSubstituteLeftLooking<3>'s operations (band_ldlt.cpp) on rows padded to four doubles
// (PaddedRows), a row to a vector.
[[gnu::always_inline]] inline void BackSubstitutePadded(int n, int w, const double* a,
                                                        const double* inverse_diagonal,
                                                        const int* first_column, double* rows4) {
  using Row = PaddedRows::Row;
  Row prev = {0.0, 0.0, 0.0, 0.0};
  FISH_UNROLL for (int k = n - 1; k >= 0; --k) {
    Row& bk = *reinterpret_cast<Row*>(rows4 + 4 * k);
    Row acc = bk * inverse_diagonal[k];
    const int last = std::min(n - 1, k + w);
    const double* column_k = a + k + w;  // column_k[i w] is entry (i, k)
    FISH_UNROLL for (int i = last; i > k + 1; --i) {
      if (first_column[i] <= k)
        acc = acc - column_k[i * w] * *reinterpret_cast<const Row*>(rows4 + 4 * i);
    }
    if (k + 1 <= last && first_column[k + 1] <= k) acc = acc - column_k[(k + 1) * w] * prev;
    bk = prev = acc;
  }
}
#endif
