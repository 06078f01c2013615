#include "fish/sim/band_ldlt.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "avx2.h"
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
  section_m_ = HasSectionMProfile();
}

void BandLdlt::SetZero() { std::fill(band_.begin(), band_.end(), 0.0); }

Eigen::MatrixXd BandLdlt::ToDense() const {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n_, n_);
  for (int i = 0; i < n_; ++i)
    for (int j = std::max(0, i - w_); j <= i; ++j) a(i, j) = a(j, i) = band_[Slot(i, j)];
  return a;
}

namespace {

// FactorBand's right-hand sides: none (Factor), or n rows of x, y, z whose forward substitution
// runs inside the factorisation. Pivot(k) reads the final y_k, Update(i, l) makes b_i -= l y_k.
struct NoRightHandSide {
  static constexpr bool kSolves = false;
  void Pivot(int) {}
  void Update(int, double) {}
};

// Rows of three doubles (a NodeMatrix's), one column after another.
struct RowsOfThree {
  static constexpr bool kSolves = true;
  double* __restrict b;
  double y[3] = {0.0, 0.0, 0.0};
  void Pivot(int k) {
    for (int c = 0; c < 3; ++c) y[c] = b[3 * k + c];
  }
  void Update(int i, double l) {
    for (int c = 0; c < 3; ++c) b[3 * i + c] -= l * y[c];
  }
};

#ifdef FISH_AVX2
// Rows padded to four doubles (x, y, z, 0), 32-byte aligned, all three columns in one vector of
// GCC's (and clang's) vector extension, an AVX2 register in an AVX2 function: lane by lane
// RowsOfThree's product and subtraction (the pad lane stays zero).
struct PaddedRows {
  using Row = double __attribute__((vector_size(32)));
  static constexpr bool kSolves = true;
  double* __restrict b;
  Row y;
  void Pivot(int k) { y = *reinterpret_cast<const Row*>(b + 4 * k); }
  void Update(int i, double l) {
    Row& bi = *reinterpret_cast<Row*>(b + 4 * i);
    bi = bi - l * y;
  }
};
#endif

// The kernels for a skyline known at run time (loops) and at compile time (unrolled: GCC's and
// clang's full unrolling of loops whose bounds are constants).
namespace loops {
#define FISH_UNROLL
#include "band_factor.inc"
#undef FISH_UNROLL
}  // namespace loops

namespace unrolled {
#if defined(__clang__)
#define FISH_UNROLL _Pragma("clang loop unroll(full)")
#else
#define FISH_UNROLL _Pragma("GCC unroll 32")
#endif
#include "band_factor.inc"
#undef FISH_UNROLL
}  // namespace unrolled

}  // namespace

int BandLdlt::Factor() {
  NoRightHandSide none;
  return loops::FactorBand(n_, w_, band_.data(), inverse_diagonal_.data(), column_.data(),
                           first_column_.data(), none);
}

namespace {

// Forward substitution, diagonal and back substitution for right-hand sides stored row-major,
// `chunks` chunks of 4 columns a row, so that the inner loops are fixed-length and vectorise
// (wider right-hand sides than SolveRowsLeftLooking keeps in registers). leading_chunks (may be
// null): at pivot k the forward substitution updates only the first leading_chunks[k] chunks
// (the others are still zero in rows 0..k, so L^-1 leaves them zero there).
[[gnu::always_inline]] inline void SolveRows(int n, int w, const double* a,
                                             const double* inverse_diagonal,
                                             const int* first_column, double* b, int chunks,
                                             const int* leading_chunks) {
  constexpr int kChunk = 4;
  const int width = 4 * chunks;
  const int all = chunks;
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

// Diagonal and back substitution for right-hand sides of Width columns stored row-major (y, the
// forward substitution's result, in b), unknown by unknown from the last: x_k = D_k^-1 y_k -
// sum_i L(i,k) x_i over the rows i > k whose profile reaches column k, for i descending. Each
// unknown's sum is kept in registers and stored once, and the unknown just solved is carried in
// registers (prev), off the store and the load (SolveRowsLeftLooking).
template <int Width>
[[gnu::always_inline]] inline void BackSubstituteLeftLooking(int n, int w, const double* a,
                                                             const double* inverse_diagonal,
                                                             const int* first_column, double* b) {
  double prev[Width] = {};
  for (int k = n - 1; k >= 0; --k) {
    double acc[Width];
    double* __restrict bk = b + Width * k;
    const double inv = inverse_diagonal[k];
    for (int c = 0; c < Width; ++c) acc[c] = bk[c] * inv;
    const int last = std::min(n - 1, k + w);
    auto subtract = [&](int i, const double* __restrict bi) {
      const double l = a[i * (w + 1) + (k - i + w)];
      for (int c = 0; c < Width; ++c) acc[c] -= l * bi[c];
    };
    for (int i = last; i > k + 1; --i)
      if (first_column[i] <= k) subtract(i, b + Width * i);
    if (k + 1 <= last && first_column[k + 1] <= k) subtract(k + 1, prev);
    for (int c = 0; c < Width; ++c) bk[c] = prev[c] = acc[c];
  }
}

// The same solve as SolveRows for right-hand sides of exactly Chunks chunks of Chunk columns (4,
// or one chunk of 3 for the x, y, z of Tu's step), left-looking: each row's (forward) or each
// unknown's (back) sum is kept in registers and stored once, where SolveRows loads, updates and
// stores the rows it touches at every pivot (a chain through memory, each update waiting for the
// last one's store: Tu's step's factorisation and solve took 18 % longer that way). Every entry
// meets the same subtractions in the same order (forward: x_i -= L(i,k) x_k for k ascending, chunks
// at or past leading_chunks[k] skipped; back: x_k = D_k^-1 y_k, then x_k -= L(i,k) x_i for i
// descending), without contraction: the same bits as SolveRows.
template <int Chunks, int Chunk = 4>
[[gnu::always_inline]] inline void SolveRowsLeftLooking(int n, int w, const double* a,
                                                        const double* inverse_diagonal,
                                                        const int* first_column, double* b,
                                                        const int* leading_chunks) {
  constexpr int kWidth = Chunk * Chunks;
  // Each row's (unknown's) last term is the row (unknown) just solved, carried in registers
  // (prev): the chain from one row to the next is the solve's critical path, and a store and a
  // load on it would add the store-to-load forwarding's latency to every link.
  double prev[kWidth] = {};
  // Forward substitution, row by row: y_i = b_i - sum_k L(i,k) y_k.
  for (int i = 0; i < n; ++i) {
    double acc[kWidth];
    double* __restrict bi = b + kWidth * i;
    for (int c = 0; c < kWidth; ++c) acc[c] = bi[c];
    const double* row_i = a + i * (w + 1) + w - i;  // row_i[k] is entry (i, k)
    auto subtract = [&](int k, const double* __restrict bk) {
      const double l = row_i[k];
      const int count = leading_chunks != nullptr ? leading_chunks[k] : Chunks;
      for (int q = 0; q < Chunks; ++q) {
        if (q >= count) break;
        for (int c = 0; c < Chunk; ++c) acc[Chunk * q + c] -= l * bk[Chunk * q + c];
      }
    };
    for (int k = first_column[i]; k < i - 1; ++k) subtract(k, b + kWidth * k);
    if (i > 0 && first_column[i] <= i - 1) subtract(i - 1, prev);
    for (int c = 0; c < kWidth; ++c) bi[c] = prev[c] = acc[c];
  }
  BackSubstituteLeftLooking<kWidth>(n, w, a, inverse_diagonal, first_column, b);
}

}  // namespace

namespace {

#ifdef FISH_AVX2
// FactorSolve with the right-hand side's rows padded to four doubles (x, y, z, 0) in rows4,
// compiled for AVX2: each row's forward update and back-substitution term is then one vector
// product and subtraction, lane by lane the scalar code's operations, so the same bits; the
// factorisation's own operations are unchanged.
__attribute__((target("avx2"))) int FactorSolvePadded(int n, int w, double* a,
                                                      double* inverse_diagonal, double* w_col,
                                                      const int* first_column, double* rows4) {
  PaddedRows rhs{rows4, {}};
  const int bad = loops::FactorBand(n, w, a, inverse_diagonal, w_col, first_column, rhs);
  if (bad >= 0) return bad;
  loops::BackSubstitutePadded(n, w, a, inverse_diagonal, first_column, rows4);
  return -1;
}

// The same on the skyline of the docs/model.md section m fish's 23 nodes (the built-in fish's,
// and config/fish's tu, tu_lighthill and tu_original: each ring of four reaches back to the ring
// before, half-bandwidth 7; tu_25cm's fin rays widen it to 9), unrolled at compile time into
// straight-line code: every entry meets the same operations in the same order, so the same
// bits, without the loops' branches and index arithmetic, and the compiler packs independent
// updates into AVX2 registers (BM_StageFactorSolve 436 -> 250 ns).
constexpr int kSectionMNodes = 23;
constexpr int kSectionMHalfBandwidth = 7;
constexpr int kSectionMProfile[kSectionMNodes] = {0, 0, 0, 0,  0, 1,  1,  2,  1,  5,  5, 6,
                                                  5, 9, 9, 10, 9, 13, 13, 14, 13, 17, 17};

__attribute__((target("avx2"))) int FactorSolveSectionM(double* a, double* inverse_diagonal,
                                                        double* w_col, double* rows4) {
  constexpr int n = kSectionMNodes, w = kSectionMHalfBandwidth;
  PaddedRows rhs{rows4, {}};
  const int bad = unrolled::FactorBand(n, w, a, inverse_diagonal, w_col, kSectionMProfile, rhs);
  if (bad >= 0) return bad;
  unrolled::BackSubstitutePadded(n, w, a, inverse_diagonal, kSectionMProfile, rows4);
  return -1;
}
#endif

}  // namespace

int BandLdlt::FactorSolve(NodeMatrix& rhs) {
  FISH_ASSERT(rhs.rows() == n_);
#ifdef FISH_AVX2
  if (ProcessorHasAvx2() && n_ <= kMaxPaddedNodes) {
    alignas(32) double rows4[4 * kMaxPaddedNodes];
    PadRows(rhs, rows4);
    const int bad = section_m_ ? FactorSolveSectionM(band_.data(), inverse_diagonal_.data(),
                                                     column_.data(), rows4)
                               : FactorSolvePadded(n_, w_, band_.data(), inverse_diagonal_.data(),
                                                   column_.data(), first_column_.data(), rows4);
    UnpadRows(rows4, n_, rhs);
    return bad;
  }
#endif
  return FactorSolveReference(rhs);
}

int BandLdlt::FactorSolveReference(NodeMatrix& rhs) {
  FISH_ASSERT(rhs.rows() == n_);
  RowsOfThree rows{rhs.data()};
  const int bad = loops::FactorBand(n_, w_, band_.data(), inverse_diagonal_.data(), column_.data(),
                                    first_column_.data(), rows);
  if (bad >= 0) return bad;
  BackSubstituteLeftLooking<3>(n_, w_, band_.data(), inverse_diagonal_.data(), first_column_.data(),
                               rhs.data());
  return -1;
}

bool BandLdlt::HasSectionMProfile() const {
#ifdef FISH_AVX2
  return n_ == kSectionMNodes && w_ == kSectionMHalfBandwidth &&
         std::equal(first_column_.begin(), first_column_.end(), kSectionMProfile);
#else
  return false;
#endif
}

void BandLdlt::Solve(NodeMatrix& rhs) const {
  FISH_ASSERT(rhs.rows() == n_);
  SolveRowsLeftLooking<1, 3>(n_, w_, band_.data(), inverse_diagonal_.data(), first_column_.data(),
                             rhs.data(), nullptr);
}

// Compiled for AVX2 and for the baseline, chosen at run time: the same elementwise IEEE
// operations in the same order (no contraction), so the same bits, in half the instructions.
FISH_TARGET_CLONES_AVX2 void BandLdlt::Solve(double* rhs, int cols,
                                             const int* leading_chunks) const {
  FISH_ASSERT(cols >= 0 && cols % 4 == 0);
  // Up to 16 columns (the Woodbury solve's 3 + 13 for the section m fish) in registers.
  const double* a = band_.data();
  const double* inv = inverse_diagonal_.data();
  const int* first = first_column_.data();
  switch (cols / 4) {
    case 1:
      return SolveRowsLeftLooking<1>(n_, w_, a, inv, first, rhs, leading_chunks);
    case 2:
      return SolveRowsLeftLooking<2>(n_, w_, a, inv, first, rhs, leading_chunks);
    case 3:
      return SolveRowsLeftLooking<3>(n_, w_, a, inv, first, rhs, leading_chunks);
    case 4:
      return SolveRowsLeftLooking<4>(n_, w_, a, inv, first, rhs, leading_chunks);
    default:
      break;
  }
  SolveRows(n_, w_, band_.data(), inverse_diagonal_.data(), first_column_.data(), rhs, cols / 4,
            leading_chunks);
}

}  // namespace fish::sim
