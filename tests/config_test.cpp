// The YAML layer: shipped fish files, round trips (config/src).

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "fish/config/scenario.h"
#include "fish/sim/default_fish.h"
#include "fish/sim/model.h"

namespace fish::config {
namespace {

const std::string kRoot = FISH_SOURCE_DIR;

void ExpectSameFish(const sim::FishDef& a, const sim::FishDef& b) {
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (size_t k = 0; k < a.nodes.size(); ++k) {
    EXPECT_EQ(a.nodes[k].position, b.nodes[k].position) << k;
    EXPECT_EQ(a.nodes[k].mass, b.nodes[k].mass) << k;
  }
  ASSERT_EQ(a.units.size(), b.units.size());
  for (size_t k = 0; k < a.units.size(); ++k) {
    EXPECT_EQ(a.units[k].i, b.units[k].i);
    EXPECT_EQ(a.units[k].j, b.units[k].j);
    EXPECT_EQ(a.units[k].unit_class, b.units[k].unit_class);
    EXPECT_EQ(a.units[k].stiffness, b.units[k].stiffness);
    EXPECT_EQ(a.units[k].damping, b.units[k].damping);
  }
  ASSERT_EQ(a.muscles.size(), b.muscles.size());
  for (size_t k = 0; k < a.muscles.size(); ++k) {
    EXPECT_EQ(a.muscles[k].unit, b.muscles[k].unit);
    EXPECT_EQ(a.muscles[k].segment, b.muscles[k].segment);
    EXPECT_EQ(a.muscles[k].side, b.muscles[k].side);
  }
  ASSERT_EQ(a.faces.size(), b.faces.size());
  for (size_t k = 0; k < a.faces.size(); ++k) EXPECT_EQ(a.faces[k].corners, b.faces[k].corners);
  for (int c = 0; c < sim::kNumUnitClasses; ++c) {
    EXPECT_EQ(a.class_constants[c].stiffness, b.class_constants[c].stiffness);
    EXPECT_EQ(a.class_constants[c].damping, b.class_constants[c].damping);
  }
  EXPECT_EQ(a.rings, b.rings);
  EXPECT_EQ(a.nose, b.nose);
  EXPECT_EQ(a.tail, b.tail);
  EXPECT_EQ(a.contracted_ratio, b.contracted_ratio);
  EXPECT_EQ(a.body_length, b.body_length);
}

TEST(FishFiles, TuOriginalIsSectionM) {
  auto f = LoadFishFile(kRoot + "/config/fish/tu_original.yaml");
  ASSERT_TRUE(f.ok()) << f.error().message;
  ExpectSameFish(f.value(), sim::DefaultFishDef());
  EXPECT_EQ(f.value().time_scale, 1.0);
}

TEST(FishFiles, TuIsSectionMScaledInTime) {
  auto f = LoadFishFile(kRoot + "/config/fish/tu.yaml");
  ASSERT_TRUE(f.ok()) << f.error().message;
  ExpectSameFish(f.value(), sim::DefaultFishDef());
  EXPECT_EQ(f.value().time_scale, 8.0);
  // time_scale multiplies stiffness by s^2 and damping by s.
  const sim::FishModel m = sim::BuildModel(f.value()).value();
  const sim::FishModel base = sim::BuildModel(sim::DefaultFishDef()).value();
  for (int u = 0; u < m.num_units(); ++u) {
    EXPECT_DOUBLE_EQ(m.units[u].stiffness, 64.0 * base.units[u].stiffness);
    EXPECT_DOUBLE_EQ(m.units[u].damping, 8.0 * base.units[u].damping);
  }
}

TEST(FishFiles, SaveThenLoadGivesTheSameFish) {
  sim::FishDef def = sim::DefaultFishDef();
  def.units[3].stiffness = 12.5;
  def.body_length = 1.0;
  def.time_scale = 3.0;
  const std::string path = ::testing::TempDir() + "/fish_roundtrip.yaml";
  std::ofstream(path) << FishToYaml(def);
  auto back = LoadFishFile(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ExpectSameFish(back.value(), def);
  EXPECT_EQ(back.value().time_scale, 3.0);
}

TEST(Scenarios, LoadSaveLoadGivesTheSameScenario) {
  for (const auto& entry : std::filesystem::directory_iterator(kRoot + "/config/scenarios")) {
    auto a = LoadScenarioFile(entry.path().string());
    ASSERT_TRUE(a.ok()) << a.error().message;
    const std::string path = ::testing::TempDir() + "/scenario_roundtrip.yaml";
    std::ofstream(path) << ScenarioToYaml(a.value());
    auto b = LoadScenarioFile(path);
    ASSERT_TRUE(b.ok()) << entry.path() << ": " << b.error().message;
    // Saving the reloaded scenario gives the same text: nothing was lost or changed.
    EXPECT_EQ(ScenarioToYaml(a.value()), ScenarioToYaml(b.value())) << entry.path();
    ExpectSameFish(a.value().fish, b.value().fish);
  }
}

TEST(Scenarios, AddedMassSolverIsReadAndSaved) {
  const std::string file = kRoot + "/config/scenarios/cruise.yaml";
  auto a = LoadScenarioFile(file);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a.value().simulation.added_mass_solver, sim::AddedMassSolver::kWoodbury);
  auto b = LoadScenarioFile(file, {"simulation.added_mass_solver=block-band"});
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b.value().simulation.added_mass_solver, sim::AddedMassSolver::kBlockBand);
  EXPECT_NE(ScenarioToYaml(b.value()).find("added_mass_solver: block-band"), std::string::npos);
}

}  // namespace
}  // namespace fish::config
