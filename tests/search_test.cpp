// The optimizers of fish::tune (tune/src/search*.cpp) on standard functions over the unit box.

#include "fish/tune/search.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fish::tune {
namespace {

using config::TuneMethod;

// The sphere centred at 0.3 in every coordinate: minimum 0 there.
double Sphere(const std::vector<double>& x) {
  double s = 0;
  for (double c : x) s += (c - 0.3) * (c - 0.3);
  return s;
}

// Rosenbrock's function on z = 4x - 2 (the box is [-2, 2]^n): minimum 0 at z = 1, x = 0.75.
double Rosenbrock(const std::vector<double>& x) {
  double s = 0;
  for (size_t i = 0; i + 1 < x.size(); ++i) {
    const double a = 4 * x[i] - 2, b = 4 * x[i + 1] - 2;
    s += 100 * (b - a * a) * (b - a * a) + (1 - a) * (1 - a);
  }
  return s;
}

// A batch objective from a point function, counting batch sizes.
BatchObjective Batch(double (*f)(const std::vector<double>&), std::vector<size_t>* sizes) {
  return [f, sizes](const std::vector<std::vector<double>>& xs) {
    if (sizes) sizes->push_back(xs.size());
    std::vector<double> v;
    for (const auto& x : xs) v.push_back(f(x));
    return v;
  };
}

SearchOptions Options(TuneMethod m, int n, int budget) {
  SearchOptions o;
  o.method = m;
  o.budget = budget;
  o.seed = 7;
  o.x0.assign(static_cast<size_t>(n), 0.9);
  return o;
}

class EveryMethod : public ::testing::TestWithParam<TuneMethod> {};

TEST_P(EveryMethod, FindsTheSphereMinimumIn4D) {
  const SearchResult r = Search(Batch(Sphere, nullptr), Options(GetParam(), 4, 1500));
  EXPECT_LT(r.best_f, 1e-6);
  for (double c : r.best_x) EXPECT_NEAR(c, 0.3, 1e-3);
  EXPECT_LE(r.evaluations, 1500);
}

TEST_P(EveryMethod, FindsTheRosenbrockMinimumIn2D) {
  const SearchResult r = Search(Batch(Rosenbrock, nullptr), Options(GetParam(), 2, 3000));
  EXPECT_LT(r.best_f, 1e-4);
  for (double c : r.best_x) EXPECT_NEAR(c, 0.75, 0.01);
}

TEST_P(EveryMethod, KeepsToTheBudgetAndTheBox) {
  std::vector<size_t> sizes;
  double lo = 1, hi = 0;
  BatchObjective f = [&](const std::vector<std::vector<double>>& xs) {
    sizes.push_back(xs.size());
    for (const auto& x : xs)
      for (double c : x) lo = std::min(lo, c), hi = std::max(hi, c);
    return std::vector<double>(xs.size(), 1.0);  // flat: converges at once, restarts
  };
  const SearchResult r = Search(f, Options(GetParam(), 3, 57));
  size_t total = 0;
  for (size_t s : sizes) total += s;
  EXPECT_EQ(static_cast<int>(total), r.evaluations);
  EXPECT_LE(r.evaluations, 57);
  EXPECT_GE(lo, 0.0);
  EXPECT_LE(hi, 1.0);
}

TEST_P(EveryMethod, EvaluatesTheStartingPointFirst) {
  std::vector<double> first;
  BatchObjective f = [&](const std::vector<std::vector<double>>& xs) {
    if (first.empty()) first = xs.front();
    return std::vector<double>(xs.size(), 0.0);
  };
  SearchOptions o = Options(GetParam(), 3, 20);
  o.x0 = {0.1, 0.5, 0.7};
  Search(f, o);
  EXPECT_EQ(first, o.x0);
}

INSTANTIATE_TEST_SUITE_P(Search, EveryMethod,
                         ::testing::Values(TuneMethod::kCmaes, TuneMethod::kNelderMead,
                                           TuneMethod::kSbplx));

TEST(Cmaes, AGenerationIsOneBatchOfThePopulation) {
  std::vector<size_t> sizes;
  SearchOptions o = Options(TuneMethod::kCmaes, 4, 10 * 9);
  o.population = 9;
  o.restarts = false;
  const SearchResult r = Search(Batch(Sphere, &sizes), o);
  ASSERT_EQ(sizes.size(), 10u);
  for (size_t s : sizes) EXPECT_EQ(s, 9u);
  EXPECT_EQ(r.batches, 10);
}

TEST(Cmaes, TheSameSeedGivesTheSameSearchAndAnotherSeedAnother) {
  auto points = [](std::uint64_t seed) {
    std::vector<std::vector<double>> all;
    BatchObjective f = [&](const std::vector<std::vector<double>>& xs) {
      all.insert(all.end(), xs.begin(), xs.end());
      return Batch(Rosenbrock, nullptr)(xs);
    };
    SearchOptions o = Options(TuneMethod::kCmaes, 3, 200);
    o.seed = seed;
    Search(f, o);
    return all;
  };
  EXPECT_EQ(points(3), points(3));
  EXPECT_NE(points(3), points(4));
}

TEST(Cmaes, RestartsWithADoubledPopulationWhenItConverges) {
  std::vector<size_t> sizes;
  SearchOptions o = Options(TuneMethod::kCmaes, 2, 2000);
  o.population = 6;
  o.xtol = 1e-3;
  const SearchResult r = Search(Batch(Sphere, &sizes), o);
  EXPECT_GE(r.restarts, 1);
  bool doubled = false;
  for (size_t s : sizes) doubled = doubled || s == 12;
  EXPECT_TRUE(doubled);
}

TEST(Search, StopsBetweenBatchesWhenAsked) {
  std::atomic<bool> stop{false};
  int batches = 0;
  BatchObjective f = [&](const std::vector<std::vector<double>>& xs) {
    if (++batches == 3) stop = true;
    return Batch(Sphere, nullptr)(xs);
  };
  SearchOptions o = Options(TuneMethod::kCmaes, 3, 1000);
  o.stop = &stop;
  const SearchResult r = Search(f, o);
  EXPECT_TRUE(r.stopped);
  EXPECT_EQ(r.batches, 3);
}

}  // namespace
}  // namespace fish::tune
