// `base:` in fish and scenario files, and the search path (config/src/base_yaml.cpp,
// config/src/search_path.cpp; docs/scenarios.md, Starting from another file).

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/config/search_path.h"

namespace fish::config {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = FISH_SOURCE_DIR;

class BaseYaml : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("base_yaml_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "sub");
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  // The error of loading path, with the scratch folder written as DIR.
  std::string ErrorOf(const std::string& path) {
    auto r = LoadScenarioFile(path);
    EXPECT_FALSE(r.ok());
    if (r.ok()) return "";
    std::string m = r.error().message;
    for (size_t at; (at = m.find(dir_.string())) != std::string::npos;)
      m.replace(at, dir_.string().size(), "DIR");
    return m;
  }
  fs::path dir_;
};

TEST_F(BaseYaml, AScenarioWithABaseEqualsTheBaseWithItsKeysOverridden) {
  const std::string cruise = (kRoot / "config/scenarios/lighthill_cruise.yaml").string();
  // Only what differs: a mapping merges key by key (dt and integrator stay the base's).
  const std::string mine =
      Write("mine.yaml",
            "base: " + cruise + "\nsimulation: {duration: 2}\ncontroller: {phase_lag_deg: 90}\n");
  auto a = LoadScenarioFile(mine);
  ASSERT_TRUE(a.ok()) << a.error().message;
  auto b = LoadScenarioFile(cruise, {"simulation.duration=2", "controller.phase_lag_deg=90"});
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(ScenarioToYaml(a.value()), ScenarioToYaml(b.value()));
  // The base's fish file was taken from the base's folder, not from this file's.
  EXPECT_EQ(fs::weakly_canonical(a.value().fish_file),
            fs::weakly_canonical(kRoot / "config/fish/tu_lighthill.yaml"));
}

TEST_F(BaseYaml, ABaseIsResolvedRelativeToTheFileAndListsReplaceTheBasesLists) {
  Write("sub/parent.yaml", "base: " + (kRoot / "config/scenarios/lighthill_turn_left.yaml").string() + "\n");
  const std::string child = Write(
      "child.yaml", "base: sub/parent.yaml\nschedule:\n  - {at: 0, action: swim, speed: 0.3}\n");
  auto r = LoadScenarioFile(child);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r.value().schedule.size(), 1u);  // the turn of lighthill_turn_left.yaml is gone
  EXPECT_EQ(r.value().schedule[0].speed, 0.3);
  // Kept from two files up (3 Hz, not the default 2; turn_tail_swing 0.7, not 0).
  EXPECT_EQ(r.value().controller.turn_frequency_hz, 3.0);
  EXPECT_EQ(r.value().controller.turn_tail_swing, 0.7);
}

TEST_F(BaseYaml, AFishFileWithABaseChangesOnlyWhatItWrites) {
  const std::string fish =
      Write("stiff.yaml", "base: " + (kRoot / "config/fish/tu_lighthill.yaml").string() +
                              "\nname: stiff\nclasses: {cross: {stiffness: 40}}\n");
  auto a = LoadFishFile(fish);
  ASSERT_TRUE(a.ok()) << a.error().message;
  auto b = LoadFishFile((kRoot / "config/fish/tu_lighthill.yaml").string());
  ASSERT_TRUE(b.ok());
  // The same as the base with the two values changed, and nothing else.
  sim::FishDef expected = b.value();
  expected.name = "stiff";
  auto& cross = expected.class_constants[static_cast<int>(sim::UnitClass::kCross)];
  ASSERT_NE(cross.stiffness, 40.0);
  cross.stiffness = 40.0;
  EXPECT_EQ(FishToYaml(a.value()), FishToYaml(expected));
}

TEST_F(BaseYaml, ACycleIsRefusedWithTheChainNamed) {
  Write("a.yaml", "base: b.yaml\n");
  Write("b.yaml", "base: c.yaml\n");
  Write("c.yaml", "base: a.yaml\n");
  EXPECT_EQ(ErrorOf((dir_ / "a.yaml").string()),
            "DIR/c.yaml:1:7: base files form a cycle: DIR/a.yaml -> DIR/b.yaml -> DIR/c.yaml -> "
            "DIR/a.yaml");
  Write("self.yaml", "base: self.yaml\n");
  EXPECT_EQ(ErrorOf((dir_ / "self.yaml").string()),
            "DIR/self.yaml:1:7: base files form a cycle: DIR/self.yaml -> DIR/self.yaml");
}

TEST_F(BaseYaml, AnErrorKeepsTheFileAndPositionItWasWrittenAt) {
  Write("sub/bad_base.yaml",
        "base: " + (kRoot / "config/scenarios/lighthill_cruise.yaml").string() + "\nsimulation:\n  dt: -1\n");
  const std::string child = Write("child.yaml", "base: sub/bad_base.yaml\noutput: {every: 20}\n");
  EXPECT_EQ(ErrorOf(child),
            "DIR/sub/bad_base.yaml:3:7: simulation.dt (s) must be in (0, 10] (got -1)");
  const std::string typo =
      Write("typo.yaml", "base: sub/bad_base.yaml\nsimulation: {dt: 0.001}\noutptu: {}\n");
  EXPECT_EQ(ErrorOf(typo),
            "DIR/typo.yaml:3:1: unknown key 'outptu' in scenario (did you mean 'output'?)");
  const std::string missing = Write("missing.yaml", "base: nowhere.yaml\n");
  EXPECT_EQ(ErrorOf(missing),
            "DIR/missing.yaml:1:7: base file 'nowhere.yaml' not found (looked for "
            "DIR/nowhere.yaml and in the search path)");
}

TEST_F(BaseYaml, RelativeFilesNotNextToTheFileAreFoundInTheSearchPath) {
  fs::create_directories(dir_ / "data" / "fish");
  fs::copy_file(kRoot / "config/fish/tu_lighthill.yaml", dir_ / "data/fish/mine.yaml");
  const std::string sc =
      Write("sub/s.yaml", "base: " + (kRoot / "config/scenarios/lighthill_cruise.yaml").string() +
                              "\nfish: fish/mine.yaml\n");
  const std::string env = (dir_ / "nowhere").string() + ":" + (dir_ / "data").string();
  ::setenv("FISHSIM_PATH", env.c_str(), 1);
  auto r = LoadScenarioFile(sc);
  const std::vector<std::string> path = SearchPath();
  ::unsetenv("FISHSIM_PATH");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r.value().fish_file, (dir_ / "data/fish/mine.yaml").string());
  ASSERT_FALSE(path.empty());
  EXPECT_EQ(path.front(), (dir_ / "data").string());  // folders that do not exist are left out
  // Without FISHSIM_PATH, the file is not found, and the message says where it looked.
  EXPECT_EQ(ErrorOf(sc),
            "DIR/sub/s.yaml:2:7: fish file 'fish/mine.yaml' not found (looked for "
            "DIR/sub/fish/mine.yaml and in the search path)");
}

// Saving over a base (ScenarioToYamlOverBase): base: and only what changed, and the file loads
// back to the same scenario from where it is saved.
TEST_F(BaseYaml, SavingOverABaseWritesOnlyWhatDiffersAndLoadsBackTheSame) {
  const std::string cruise = (kRoot / "config/scenarios/lighthill_cruise.yaml").string();
  auto sc = LoadScenarioFile(cruise, {"controller.phase_lag_deg=95", "simulation.duration=3",
                                      "schedule.0.speed=0.8"});
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  const std::string saved = (dir_ / "sub" / "saved.yaml").string();
  auto text = ScenarioToYamlOverBase(sc.value(), cruise, saved);
  ASSERT_TRUE(text.ok()) << text.error().message;
  // The base relative to the saved file's folder, and the three changes alone: a mapping key by
  // key (one controller key, one simulation key), the schedule list whole; no fish.
  const std::string rel = fs::path(cruise).lexically_relative(dir_ / "sub").string();
  EXPECT_EQ(text.value().rfind("base: " + rel + "\n", 0), 0u) << text.value();
  EXPECT_NE(text.value().find("phase_lag_deg: 95"), std::string::npos) << text.value();
  EXPECT_NE(text.value().find("duration: 3"), std::string::npos) << text.value();
  EXPECT_NE(text.value().find("speed: 0.8"), std::string::npos) << text.value();
  EXPECT_EQ(text.value().find("fish:"), std::string::npos) << text.value();
  EXPECT_EQ(text.value().find("dt:"), std::string::npos) << text.value();
  EXPECT_LT(text.value().size(), ScenarioToYaml(sc.value()).size() / 10) << text.value();
  std::ofstream(saved) << text.value();
  auto again = LoadScenarioFile(saved);
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(ScenarioToYaml(again.value()), ScenarioToYaml(sc.value()));
  // Unchanged, only the base is written.
  auto same = LoadScenarioFile(cruise);
  ASSERT_TRUE(same.ok());
  EXPECT_EQ(ScenarioToYamlOverBase(same.value(), cruise, saved).value(), "base: " + rel + "\n");
  // A scenario's own base is the file it names; a file without one is its own.
  const std::string mine = Write("mine.yaml", "base: " + cruise + "\noutput: {every: 20}\n");
  EXPECT_EQ(ScenarioBaseFile(mine).value(), cruise);
  EXPECT_EQ(ScenarioBaseFile(cruise).value(), cruise);
}

TEST_F(BaseYaml, SavingOverABaseWithAKeyTheScenarioLacksIsRefused) {
  const std::string school = (kRoot / "config/scenarios/lighthill_school.yaml").string();
  auto cruise = LoadScenarioFile((kRoot / "config/scenarios/lighthill_cruise.yaml").string());
  ASSERT_TRUE(cruise.ok());
  auto text = ScenarioToYamlOverBase(cruise.value(), school, (dir_ / "s.yaml").string());
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().message.find("cannot save over this base: it has school"),
            std::string::npos)
      << text.error().message;
}

}  // namespace
}  // namespace fish::config
