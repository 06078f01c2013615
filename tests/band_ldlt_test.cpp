// Band LDL^T against Eigen's dense solve (sim/src/band_ldlt.cpp).

#include "fish/sim/band_ldlt.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "test_fish.h"

namespace fish::sim {
namespace {

// Fills a random symmetric, diagonally dominant (so positive definite) band matrix.
void FillRandomSpd(BandLdlt& a, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  a.SetZero();
  const int n = a.size(), w = a.half_bandwidth();
  std::vector<double> row_sum(static_cast<size_t>(n), 0.0);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - w); j < i; ++j) {
      const double v = u(rng);
      a.band()[a.Slot(i, j)] = v;
      row_sum[i] += std::abs(v);
      row_sum[j] += std::abs(v);
    }
  for (int i = 0; i < n; ++i) a.band()[a.Slot(i, i)] = row_sum[i] + 0.5 + std::abs(u(rng));
}

void ExpectSolvesLikeDense(int n, int w, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  BandLdlt a(n, w);
  FillRandomSpd(a, rng);
  const Eigen::MatrixXd dense = a.ToDense();
  NodeMatrix b = NodeMatrix::Random(n, 3);
  const Eigen::MatrixXd expected = dense.ldlt().solve(Eigen::MatrixXd(b));
  ASSERT_EQ(a.Factor(), -1);
  a.Solve(b);
  EXPECT_LT((Eigen::MatrixXd(b) - expected).cwiseAbs().maxCoeff(),
            1e-12 * expected.cwiseAbs().maxCoeff())
      << "n=" << n << " w=" << w;
}

TEST(BandLdlt, MatchesDenseSolveOnTheFishShape) {
  for (std::uint64_t seed = 1; seed <= 50; ++seed) ExpectSolvesLikeDense(23, 7, seed);
}

TEST(BandLdlt, MatchesDenseSolveForEveryBandwidth) {
  for (int w = 0; w < 12; ++w) ExpectSolvesLikeDense(12, w, 100 + static_cast<std::uint64_t>(w));
  ExpectSolvesLikeDense(1, 0, 7);
}

// A random skyline inside a band of half-width w, and a random symmetric positive-definite matrix
// that respects it (diagonally dominant); the profile (each row's first column) into first.
BandLdlt RandomSkylineSpd(int n, int w, std::mt19937_64& rng, std::vector<int>& first) {
  first.assign(static_cast<size_t>(n), 0);
  for (int i = 0; i < n; ++i)
    first[i] = std::uniform_int_distribution<int>(std::max(0, i - w), i)(rng);
  BandLdlt a(n, w, first);
  FillRandomSpd(a, rng);
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - w); j < first[i]; ++j) a.band()[a.Slot(i, j)] = 0.0;
  for (int i = 0; i < n; ++i) {
    double off = 0;
    for (int j = 0; j < n; ++j)
      if (j != i) off += std::abs(a.ToDense()(i, j));
    a.band()[a.Slot(i, i)] = off + 1.0;
  }
  return a;
}

TEST(BandLdlt, SkylineProfileMatchesDenseSolve) {
  std::mt19937_64 rng(11);
  const int n = 23, w = 7;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<int> first;
    BandLdlt a = RandomSkylineSpd(n, w, rng, first);
    const Eigen::MatrixXd dense = a.ToDense();
    NodeMatrix b = NodeMatrix::Random(n, 3);
    const Eigen::MatrixXd expected = dense.ldlt().solve(Eigen::MatrixXd(b));
    ASSERT_EQ(a.Factor(), -1);
    a.Solve(b);
    EXPECT_LT((Eigen::MatrixXd(b) - expected).cwiseAbs().maxCoeff(),
              1e-12 * expected.cwiseAbs().maxCoeff());
  }
}

TEST(BandLdlt, FishProfileIsNarrowerThanTheBand) {
  const FishModel m = testing::DefaultModel();
  int narrower = 0;
  for (int i = 0; i < m.num_nodes(); ++i) {
    EXPECT_GE(m.profile_first_column[i], std::max(0, i - m.half_bandwidth));
    EXPECT_LE(m.profile_first_column[i], i);
    narrower += m.profile_first_column[i] > std::max(0, i - m.half_bandwidth);
  }
  EXPECT_GT(narrower, 10);
  // Node 5 (ring 2, top-right) joins ring 1's nodes 1, 2 and 4 but not the nose.
  EXPECT_EQ(m.profile_first_column[5], 1);
}

TEST(BandLdlt, ToDenseIsSymmetricAndKeepsTheBand) {
  std::mt19937_64 rng(3);
  BandLdlt a(10, 2);
  FillRandomSpd(a, rng);
  const Eigen::MatrixXd d = a.ToDense();
  EXPECT_EQ(d, d.transpose());
  for (int i = 0; i < 10; ++i)
    for (int j = 0; j < 10; ++j)
      if (std::abs(i - j) > 2) {
        EXPECT_EQ(d(i, j), 0.0);
      }
}

// The multi-column solve as it was written before the left-looking one (right-looking: each
// pivot's row updates the rows below it in memory, then the diagonal, then each row updates the
// rows above it): the order of operations the left-looking solve must keep, bit for bit.
void ReferenceSolve(const BandLdlt& a, const std::vector<int>& first, double* b, int cols,
                    const int* leading_chunks) {
  const int n = a.size(), w = a.half_bandwidth(), chunks = cols / 4;
  const double* l = a.band();
  for (int k = 0; k < n; ++k) {
    const int count = leading_chunks != nullptr ? leading_chunks[k] : chunks;
    for (int i = k + 1; i <= std::min(n - 1, k + w); ++i) {
      if (first[i] > k) continue;
      for (int c = 0; c < 4 * count; ++c) b[cols * i + c] -= l[a.Slot(i, k)] * b[cols * k + c];
    }
  }
  for (int i = 0; i < n; ++i) {
    const double inv = 1.0 / l[a.Slot(i, i)];
    for (int c = 0; c < cols; ++c) b[cols * i + c] *= inv;
  }
  for (int i = n - 1; i >= 0; --i)
    for (int k = first[i]; k < i; ++k)
      for (int c = 0; c < cols; ++c) b[cols * k + c] -= l[a.Slot(i, k)] * b[cols * i + c];
}

// Solve(double*, cols, leading_chunks) gives the reference's bits (the step's hashes rest on it)
// on random skylines, for 1 to 5 chunks of columns, with and without leading_chunks, and solves
// the system (against Eigen's dense LDL^T).
TEST(BandLdlt, MultiColumnSolveKeepsTheReferenceBits) {
  std::mt19937_64 rng(29);
  const int n = 23, w = 7;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<int> first;
    BandLdlt a = RandomSkylineSpd(n, w, rng, first);
    const Eigen::MatrixXd dense = a.ToDense();
    ASSERT_EQ(a.Factor(), -1);
    const int chunks = 1 + trial % 5, cols = 4 * chunks;
    // Chunk q is zero above row start[q] (start non-decreasing, chunk 0 full): leading[k] counts
    // the chunks that may be nonzero in rows 0..k.
    std::vector<int> start(static_cast<size_t>(chunks), 0), leading(static_cast<size_t>(n));
    for (int q = 1; q < chunks; ++q)
      start[q] = std::uniform_int_distribution<int>(start[q - 1], n - 1)(rng);
    for (int k = 0; k < n; ++k)
      leading[k] = static_cast<int>(
          std::count_if(start.begin(), start.end(), [k](int s) { return s <= k; }));
    std::vector<double> b(static_cast<size_t>(n * cols));
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < cols; ++c) b[cols * i + c] = i >= start[c / 4] ? u(rng) : 0.0;
    const bool with_leading = trial % 2 == 0;
    const int* lead = with_leading ? leading.data() : nullptr;
    std::vector<double> fast = b, reference = b;
    a.Solve(fast.data(), cols, lead);
    ReferenceSolve(a, first, reference.data(), cols, lead);
    for (size_t e = 0; e < b.size(); ++e)
      ASSERT_EQ(std::memcmp(&fast[e], &reference[e], sizeof(double)), 0)
          << "trial " << trial << " entry " << e << ": " << fast[e] << " vs " << reference[e];
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
        x(fast.data(), n, cols), rhs(b.data(), n, cols);
    const Eigen::MatrixXd expected = dense.ldlt().solve(Eigen::MatrixXd(rhs));
    EXPECT_LT((Eigen::MatrixXd(x) - expected).cwiseAbs().maxCoeff(),
              1e-12 * expected.cwiseAbs().maxCoeff())
        << "trial " << trial;
  }
}

// Solve(NodeMatrix&), the x, y, z columns of Tu's step, gives the reference's bits too: each
// column meets the same operations as in a four-column solve (the fourth column zero).
TEST(BandLdlt, ThreeColumnSolveKeepsTheReferenceBits) {
  std::mt19937_64 rng(31);
  const int n = 23, w = 7;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<int> first;
    BandLdlt a = RandomSkylineSpd(n, w, rng, first);
    ASSERT_EQ(a.Factor(), -1);
    NodeMatrix fast(n, 3);
    std::vector<double> reference(static_cast<size_t>(4 * n), 0.0);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) fast(i, c) = reference[4 * i + c] = u(rng);
    a.Solve(fast);
    ReferenceSolve(a, first, reference.data(), 4, nullptr);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(std::memcmp(&fast(i, c), &reference[4 * i + c], sizeof(double)), 0)
            << "trial " << trial << " row " << i << " column " << c << ": " << fast(i, c) << " vs "
            << reference[4 * i + c];
  }
}

// FactorSolve (Tu's step: the forward substitution inside the factorisation) gives Factor then
// Solve's bits, factor and solution, on random skylines in bands of every width up to 7 and on
// the fish's own profile; so does FactorSolveReference (on an AVX2 processor FactorSolve pads the
// right-hand side's rows to four doubles, the reference keeps them as they are).
TEST(BandLdlt, FactorSolveKeepsFactorThenSolveBits) {
  std::mt19937_64 rng(47);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const FishModel fish = testing::DefaultModel();
  int trials = 0;
  for (int w = 0; w <= 7; ++w) {
    for (int trial = 0; trial < 20; ++trial, ++trials) {
      std::vector<int> first;
      const int n = w == 7 && trial == 0 ? fish.num_nodes() : 23;
      BandLdlt separate = RandomSkylineSpd(n, w, rng, first);
      if (w == 7 && trial == 0) {  // the fish's profile, the random matrix's entries inside it
        ASSERT_EQ(fish.half_bandwidth, w);
        first = fish.profile_first_column;
        BandLdlt shaped(n, fish.half_bandwidth, first);
        for (int i = 0; i < n; ++i)
          for (int j = first[i]; j <= i; ++j)
            shaped.band()[shaped.Slot(i, j)] = separate.band()[separate.Slot(i, j)];
        separate = shaped;
      }
      // Entries outside the profile NaN: a forward update that did not skip them would show.
      for (int i = 0; i < n; ++i)
        for (int j = std::max(0, i - w); j < first[i]; ++j)
          separate.band()[separate.Slot(i, j)] = std::numeric_limits<double>::quiet_NaN();
      BandLdlt fused = separate, reference = separate;
      NodeMatrix b(n, 3);
      for (int i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) b(i, c) = u(rng);
      NodeMatrix x_separate = b, x_fused = b, x_reference = b;
      ASSERT_EQ(separate.Factor(), -1);
      separate.Solve(x_separate);
      ASSERT_EQ(fused.FactorSolve(x_fused), -1);
      ASSERT_EQ(reference.FactorSolveReference(x_reference), -1);
      const int entries = n * (separate.half_bandwidth() + 1);
      EXPECT_EQ(std::memcmp(separate.band(), fused.band(), entries * sizeof(double)), 0)
          << "w " << w << " trial " << trial;
      EXPECT_EQ(std::memcmp(separate.band(), reference.band(), entries * sizeof(double)), 0)
          << "w " << w << " trial " << trial;
      ASSERT_EQ(std::memcmp(x_separate.data(), x_fused.data(), 3 * n * sizeof(double)), 0)
          << "w " << w << " trial " << trial;
      ASSERT_EQ(std::memcmp(x_separate.data(), x_reference.data(), 3 * n * sizeof(double)), 0)
          << "w " << w << " trial " << trial;
    }
  }
  EXPECT_EQ(trials, 160);
}

TEST(BandLdlt, ReportsTheFirstNonPositivePivot) {
  BandLdlt a(4, 1);
  a.SetZero();
  for (int i = 0; i < 4; ++i) a.band()[a.Slot(i, i)] = 1.0;
  a.band()[a.Slot(2, 1)] = 2.0;  // makes the leading 3 x 3 minor indefinite
  BandLdlt fused = a, reference = a;
  EXPECT_EQ(a.Factor(), 2);
  NodeMatrix b = NodeMatrix::Ones(4, 3), c = b;
  EXPECT_EQ(fused.FactorSolve(b), 2);
  EXPECT_EQ(reference.FactorSolveReference(c), 2);
}

// The kernel unrolled for the section m fish's skyline (FactorSolve on an x86-64 build with an
// AVX2 processor) gives FactorSolveReference's loops' bits: the factor, the inverse pivots' effect
// on the solution and the solution itself, and on a bad pivot the same row, the same partial
// factor and the same partial forward substitution. Random matrices with the fish's profile,
// every entry inside it random and nonzero, those outside it NaN.
TEST(BandLdlt, SectionMKernelKeepsTheReferenceBits) {
  const FishModel fish = testing::DefaultModel();
  const int n = fish.num_nodes(), w = fish.half_bandwidth;
  const std::vector<int>& first = fish.profile_first_column;
#if defined(__x86_64__)
  ASSERT_TRUE(BandLdlt(n, w, first).HasSectionMProfile());
#else
  ASSERT_FALSE(BandLdlt(n, w, first).HasSectionMProfile());
#endif
  // Another skyline, or the full band, takes the loops.
  std::vector<int> other = first;
  other[9] = 4;
  EXPECT_FALSE(BandLdlt(n, w, other).HasSectionMProfile());
  EXPECT_FALSE(BandLdlt(n, w).HasSectionMProfile());
#if defined(__x86_64__)
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2: FactorSolve is the reference";
#else
  GTEST_SKIP() << "not x86-64: FactorSolve is the reference";
#endif

  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double kNaN = std::numeric_limits<double>::quiet_NaN();
  const double kInf = std::numeric_limits<double>::infinity();
  // Good matrices first, then a bad pivot at the first, a middle and the last row, each of
  // negative, zero, infinite and NaN.
  const int bad_rows[] = {0, 11, n - 1};
  const double bad_values[] = {-1.0, 0.0, kInf, kNaN};
  const int good_trials = 60, trials = good_trials + 3 * 4;
  for (int trial = 0; trial < trials; ++trial) {
    BandLdlt kernel(n, w, first);
    for (int i = 0; i < n; ++i)
      for (int j = std::max(0, i - w); j <= i; ++j)
        kernel.band()[kernel.Slot(i, j)] = j < first[i] ? kNaN : u(rng);
    // Diagonally dominant (each row's off-diagonal entries, left and below), so positive definite.
    for (int i = 0; i < n; ++i) {
      double off = 0.0;
      for (int j = 0; j < n; ++j) {
        const int r = std::max(i, j), c = std::min(i, j);
        if (j != i && c >= first[r] && r - c <= w)
          off += std::abs(kernel.band()[kernel.Slot(r, c)]);
      }
      kernel.band()[kernel.Slot(i, i)] = off + 1.0;
    }
    int bad_row = -1;
    if (trial >= good_trials) {
      const int t = trial - good_trials;
      bad_row = bad_rows[t / 4];
      kernel.band()[kernel.Slot(bad_row, bad_row)] = bad_values[t % 4];
    }
    BandLdlt reference = kernel;
    NodeMatrix x_kernel(n, 3);
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) x_kernel(i, c) = u(rng);
    NodeMatrix x_reference = x_kernel;
    const int kernel_result = kernel.FactorSolve(x_kernel);
    ASSERT_EQ(kernel_result, reference.FactorSolveReference(x_reference)) << "trial " << trial;
    ASSERT_EQ(kernel_result, bad_row) << "trial " << trial;
    // The whole band: the NaN outside the profile must be left as it was, as the loops leave it.
    ASSERT_EQ(std::memcmp(kernel.band(), reference.band(), n * (w + 1) * sizeof(double)), 0)
        << "trial " << trial;
    ASSERT_EQ(std::memcmp(x_kernel.data(), x_reference.data(), 3 * n * sizeof(double)), 0)
        << "trial " << trial;
  }
}

}  // namespace
}  // namespace fish::sim
