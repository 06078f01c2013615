// Robust, not balanced on a knife's edge (issue 11; docs/water.md, Robustness): every shipped
// scenario in config/scenarios, whatever its water, completes with every fish's pitch and roll
// under 2 degrees when several nodes start up to a millionth of a body length off their places.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/sim/metrics.h"
#include "fish/world/world.h"

namespace {

namespace fs = std::filesystem;
const fs::path kScenarios = fs::path(FISH_SOURCE_DIR) / "config" / "scenarios";

// Every shipped scenario's name (the file's stem), sorted: a new file is covered without a list.
std::vector<std::string> ShippedScenarios() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kScenarios))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The largest |pitch| and |roll| of any fish, degrees, sampled every 10 ms; complete is false
// when a step failed.
struct Tilt {
  bool complete = false;
  double pitch_deg = 0, roll_deg = 0;
};

Tilt RunTilt(const fish::config::ScenarioDef& sc) {
  Tilt tilt;
  auto created = fish::world::World::Create(sc);
  EXPECT_TRUE(created.ok()) << (created.ok() ? "" : created.error().message);
  if (!created.ok()) return tilt;
  fish::world::World& w = created.value();
  const double dt = w.params().dt;
  const auto every = std::max<std::int64_t>(1, std::lround(0.01 / dt));
  const auto steps = static_cast<std::int64_t>(std::llround(sc.simulation.duration_s / dt));
  const double deg = 180 / std::numbers::pi;
  for (std::int64_t k = 1; k <= steps; ++k) {
    if (!w.Step().ok()) return tilt;
    if (k % every != 0) continue;
    for (int i = 0; i < w.size(); ++i) {
      const auto& f = w.fish(i);
      const auto a = fish::sim::ComputeAttitude(fish::sim::ComputeBodyFrame(f.model(), f.state()));
      tilt.pitch_deg = std::max(tilt.pitch_deg, std::abs(a.pitch) * deg);
      tilt.roll_deg = std::max(tilt.roll_deg, std::abs(a.roll) * deg);
    }
  }
  tilt.complete = true;
  return tilt;
}

class Robustness : public ::testing::TestWithParam<std::string> {};

TEST_P(Robustness, AMillionthOfABodyLengthOffInAnyDirectionLeavesPitchAndRollUnderTwoDegrees) {
  auto loaded = fish::config::LoadScenarioFile((kScenarios / (GetParam() + ".yaml")).string());
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  fish::config::ScenarioDef sc = loaded.value();
  // The body's length in the fish file's own coordinates (body_length scales the SI ones): the
  // nodes' extent along x, nose (node 0, on the axis) to tail tip; 26 in every shipped file.
  auto& nodes = sc.fish.nodes;
  ASSERT_EQ(nodes.size(), 23u);
  const auto [lo, hi] = std::minmax_element(
      nodes.begin(), nodes.end(), [](auto& a, auto& b) { return a.position[0] < b.position[0]; });
  const double bl = hi->position[0] - lo->position[0];
  // The nose up (the case that folded the earlier lighthill turns), then six seeded offsets of
  // up to 1e-6 BL on seeded nodes and axes.
  nodes[0].position[1] += 1e-6 * bl;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> offset(-1e-6, 1e-6);
  std::uniform_int_distribution<int> node(0, static_cast<int>(nodes.size()) - 1);
  for (int k = 0; k < 6; ++k) nodes[node(rng)].position[k % 3] += offset(rng) * bl;
  const Tilt tilt = RunTilt(sc);
  EXPECT_TRUE(tilt.complete);
  EXPECT_LT(tilt.pitch_deg, 2.0);
  EXPECT_LT(tilt.roll_deg, 2.0);
  std::printf("%s: pitch %.3g deg, roll %.3g deg\n", GetParam().c_str(), tilt.pitch_deg,
              tilt.roll_deg);
}

std::string Name(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

INSTANTIATE_TEST_SUITE_P(ShippedScenarios, Robustness, ::testing::ValuesIn(ShippedScenarios()),
                         Name);

}  // namespace
