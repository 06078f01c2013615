// Block-banded LDL^T (3 x 3 blocks) against Eigen's dense solve (sim/src/block_band_ldlt.cpp).

#include "fish/sim/block_band_ldlt.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstring>
#include <limits>
#include <random>

#include "fish/sim/band_ldlt.h"
#include "fish/sim/default_fish.h"
#include "fish/sim/model.h"

namespace fish::sim {
namespace {

// A random symmetric positive definite matrix with the block band's shape (inside its skyline):
// random off-diagonal blocks, diagonal blocks made dominant.
void FillRandomSpd(BlockBandLdlt& a, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  a.SetZero();
  const int n = a.size(), w = a.half_bandwidth();
  std::vector<double> row_sum(static_cast<size_t>(3 * n), 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(a.first_column(i), i - w); j <= i; ++j)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
          if (i == j && c >= r) continue;
          const double v = u(rng);
          a.Add(i, j, r, c, v);
          if (i == j) a.Add(i, j, c, r, v);  // diagonal blocks stored whole and symmetric
          row_sum[3 * i + r] += std::abs(v);
          row_sum[3 * j + c] += std::abs(v);
        }
  }
  for (int i = 0; i < n; ++i)
    for (int r = 0; r < 3; ++r) a.Add(i, i, r, r, row_sum[3 * i + r] + 0.5 + std::abs(u(rng)));
}

void ExpectSolvesLikeDense(int n, int w, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  BlockBandLdlt a(n, w);
  FillRandomSpd(a, rng);
  const Eigen::MatrixXd dense = a.ToDense();
  ASSERT_TRUE(dense.isApprox(dense.transpose(), 0.0));
  NodeMatrix b = NodeMatrix::Random(n, 3);
  // The dense right-hand side is the row-major (x, y, z) of each node, stacked.
  Eigen::VectorXd flat = Eigen::Map<const Eigen::VectorXd>(b.data(), 3 * n);
  const Eigen::VectorXd expected = dense.ldlt().solve(flat);
  ASSERT_EQ(a.Factor(), -1);
  a.Solve(b);
  const Eigen::VectorXd got = Eigen::Map<const Eigen::VectorXd>(b.data(), 3 * n);
  EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff())
      << "n=" << n << " w=" << w;
}

TEST(BlockBandLdlt, MatchesDenseSolveOnTheFishShape) {
  // 23 nodes, block half-bandwidth 7: the reactive model's 69 x 69 system.
  for (std::uint64_t seed = 1; seed <= 30; ++seed) ExpectSolvesLikeDense(23, 7, seed);
}

TEST(BlockBandLdlt, MatchesDenseSolveForEveryBandwidth) {
  for (int w = 0; w < 8; ++w) ExpectSolvesLikeDense(8, w, 50 + static_cast<std::uint64_t>(w));
  ExpectSolvesLikeDense(1, 0, 9);
}

TEST(BlockBandLdlt, ReportsTheFirstBlockThatIsNotPositiveDefinite) {
  BlockBandLdlt a(3, 1);
  a.SetZero();
  for (int i = 0; i < 3; ++i)
    for (int r = 0; r < 3; ++r) a.Add(i, i, r, r, 1.0);
  a.Add(1, 0, 0, 0, 2.0);  // makes the second block's Schur complement indefinite
  EXPECT_EQ(a.Factor(), 1);
}

// The reactive step's system, A = S (x) I_3 + blockdiag(B_i) with S a random SPD matrix in the
// fish's skyline profile and B_i random SPD 3 x 3 blocks: SetFromScalar and Add give the same
// matrix as entry-by-entry assembly, and the skyline factorisation solves it like a dense LDL^T.
TEST(BlockBandLdlt, SetFromScalarAndSkylineSolveMatchDenseOnTheFishProfile) {
  const FishModel model = BuildModel(DefaultFishDef()).value();
  const int n = model.num_nodes(), w = model.half_bandwidth;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    BandLdlt scalar(n, w, model.profile_first_column);
    scalar.SetZero();
    std::vector<double> row_sum(static_cast<size_t>(n), 0.0);
    for (const Unit& unit : model.units) {
      const int hi = std::max(unit.i, unit.j), lo = std::min(unit.i, unit.j);
      const double v = u(rng);
      scalar.band()[scalar.Slot(hi, lo)] += v;
      row_sum[hi] += std::abs(v);
      row_sum[lo] += std::abs(v);
    }
    for (int i = 0; i < n; ++i) scalar.band()[scalar.Slot(i, i)] = row_sum[i] + 0.1;
    std::vector<double> blocks(static_cast<size_t>(9 * n));
    for (int i = 0; i < n; ++i) {
      Eigen::Matrix3d g = Eigen::Matrix3d::Random();
      Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(blocks.data() + 9 * i) =
          g * g.transpose();
    }
    const double scale = 0.5 + std::abs(u(rng));
    BlockBandLdlt a(n, w, model.profile_first_column);
    a.SetFromScalar(scalar);
    for (int i = 0; i < n; ++i)
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) a.Add(i, i, r, c, blocks[9 * i + 3 * r + c] * scale);
    BlockBandLdlt b(n, w, model.profile_first_column);
    b.SetZero();
    for (int i = 0; i < n; ++i) {
      for (int j = model.profile_first_column[i]; j <= i; ++j)
        for (int r = 0; r < 3; ++r) b.Add(i, j, r, r, scalar.band()[scalar.Slot(i, j)]);
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c <= r; ++c) b.Add(i, i, r, c, blocks[9 * i + 3 * r + c] * scale);
    }
    const Eigen::MatrixXd dense = a.ToDense();
    EXPECT_EQ((dense - b.ToDense()).cwiseAbs().maxCoeff(), 0.0);
    NodeMatrix rhs = NodeMatrix::Random(n, 3);
    Eigen::VectorXd flat = Eigen::Map<const Eigen::VectorXd>(rhs.data(), 3 * n);
    const Eigen::VectorXd expected = dense.ldlt().solve(flat);
    ASSERT_EQ(a.Factor(), -1);
    a.Solve(rhs);
    const Eigen::VectorXd got = Eigen::Map<const Eigen::VectorXd>(rhs.data(), 3 * n);
    EXPECT_LT((got - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());
  }
}

// FactorSolve (the implicit midpoint's, the W-method's and the block-band Lighthill step's: the
// forward substitution inside the factorisation) gives Factor then Solve's bits, factor and
// solution: on full bands of every block half-width up to 7, and on the fish's skyline.
TEST(BlockBandLdlt, FactorSolveKeepsFactorThenSolveBits) {
  const FishModel model = BuildModel(DefaultFishDef()).value();
  std::mt19937_64 rng(53);
  int trials = 0;
  for (int w = 0; w <= 8; ++w) {
    for (int trial = 0; trial < 10; ++trial, ++trials) {
      const bool fish = w == 8;  // the fish's own profile, half-width 7
      BlockBandLdlt separate =
          fish ? BlockBandLdlt(model.num_nodes(), model.half_bandwidth, model.profile_first_column)
               : BlockBandLdlt(23, w);
      FillRandomSpd(separate, rng);
      const int n = separate.size();
      // Entries left of the envelope NaN: a forward update that did not skip them would show.
      for (int i = 0; i < n; ++i)
        for (int row = 3 * i; row < 3 * i + 3; ++row)
          for (int col = std::max(0, row - (separate.stride() - 1));
               col < 3 * separate.first_column(i); ++col)
            separate.data()[separate.Slot(row, col)] = std::numeric_limits<double>::quiet_NaN();
      BlockBandLdlt fused = separate;
      NodeMatrix b = NodeMatrix::Random(n, 3);
      NodeMatrix x_separate = b, x_fused = b;
      ASSERT_EQ(separate.Factor(), -1);
      separate.Solve(x_separate);
      ASSERT_EQ(fused.FactorSolve(x_fused), -1);
      const int entries = separate.Slot(3 * n - 1, 3 * n - 1) + 1;
      EXPECT_EQ(std::memcmp(separate.data(), fused.data(), entries * sizeof(double)), 0)
          << "w " << w << " trial " << trial;
      ASSERT_EQ(std::memcmp(x_separate.data(), x_fused.data(), 3 * n * sizeof(double)), 0)
          << "w " << w << " trial " << trial;
    }
  }
  EXPECT_EQ(trials, 90);
}

}  // namespace
}  // namespace fish::sim
