// Block-banded LDL^T (3 x 3 blocks) against Eigen's dense solve (sim/src/block_band_ldlt.cpp).

#include "fish/sim/block_band_ldlt.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <random>

namespace fish::sim {
namespace {

// A random symmetric positive definite matrix with the block band's shape: random off-diagonal
// blocks, diagonal blocks made dominant.
void FillRandomSpd(BlockBandLdlt& a, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  a.SetZero();
  const int n = a.size(), w = a.half_bandwidth();
  std::vector<double> row_sum(static_cast<size_t>(3 * n), 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - w); j <= i; ++j)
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

}  // namespace
}  // namespace fish::sim
