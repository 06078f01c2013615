// The display's trails (tools/fishsim/trails.h): every fish sampled at common times, and the
// memory bound: full trails are thinned by halves, so a long run holds at most capacity points
// per fish, spread over the whole run, the start kept.

#include "fishsim/trails.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fishsim {
namespace {

using fish::sim::Vec3;

// Feeds n fish stepped at dt for duration seconds, each fish's x = its index + t.
void Feed(Trails& trails, int n, double dt, double duration) {
  std::vector<Vec3> com(static_cast<size_t>(n));
  std::vector<double> yaw(com.size());
  for (long k = 0; static_cast<double>(k) * dt <= duration + 1e-12; ++k) {
    const double t = static_cast<double>(k) * dt;
    if (!trails.Due(t)) continue;
    for (int i = 0; i < n; ++i) {
      com[static_cast<size_t>(i)] = Vec3(i + t, 0, 0);
      yaw[static_cast<size_t>(i)] = 0.1 * i;
    }
    trails.Record(t, com, yaw);
  }
}

TEST(Trails, SamplesEveryFishAtCommonTimes) {
  Trails trails(3, 0.1, 64);
  Feed(trails, 3, 0.002, 1.0);
  ASSERT_EQ(trails.time().size(), 11u);  // 0, 0.1, ..., 1.0
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(trails.points(i).size(), 11u);
    for (size_t k = 0; k < 11; ++k) {
      // The first step at or after each 0.1 s (the schedule is summed, so it may be one late).
      EXPECT_NEAR(trails.time()[k], 0.1 * static_cast<double>(k), 0.002 + 1e-9);
      EXPECT_DOUBLE_EQ(trails.points(i)[k].x(), i + trails.time()[k]);
      EXPECT_DOUBLE_EQ(trails.yaw(i)[k], 0.1 * i);
    }
  }
}

TEST(Trails, MemoryStaysFlatOverALongRun) {
  // 64 samples at most: an hour at 0.1 s would be 36,001. Thinned, the trail still starts at
  // 0, ends near the end and is evenly spaced (every_s doubled each time it filled).
  Trails trails(2, 0.1, 64);
  Feed(trails, 2, 0.01, 3600.0);
  const std::vector<double>& t = trails.time();
  EXPECT_LE(t.size(), 64u);
  EXPECT_GE(t.size(), 32u);
  EXPECT_EQ(trails.points(1).size(), t.size());
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_GT(t.back(), 3600.0 - trails.every_s() - 1e-6);
  EXPECT_NEAR(trails.every_s(), 0.1 * std::pow(2.0, 10), 1e-9);  // 36,001 / 64 -> 2^10
  for (size_t k = 1; k < t.size(); ++k) EXPECT_NEAR(t[k] - t[k - 1], trails.every_s(), 1e-6);
}

TEST(Trails, ClearStartsAgain) {
  Trails trails(1, 0.1, 8);
  Feed(trails, 1, 0.01, 10.0);
  trails.Clear();
  EXPECT_TRUE(trails.time().empty());
  EXPECT_TRUE(trails.Due(0.0));
  EXPECT_DOUBLE_EQ(trails.every_s(), 0.1);
}

TEST(Trails, CapacityShrinksForHugeWorlds) {
  EXPECT_EQ(TrailCapacity(1), 2048);
  EXPECT_EQ(TrailCapacity(100), 2048);
  EXPECT_EQ(TrailCapacity(512), 2048);
  EXPECT_EQ(TrailCapacity(100000), 16);
  EXPECT_LE(static_cast<long>(TrailCapacity(4096)) * 4096, 1L << 20);
}

}  // namespace
}  // namespace fishsim
