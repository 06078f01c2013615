// The YAML layer: shipped fish files, round trips (config/src).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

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
  EXPECT_EQ(a.fast_contracted_ratio, b.fast_contracted_ratio);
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
  const std::string file = kRoot + "/config/scenarios/lighthill_cruise.yaml";
  auto a = LoadScenarioFile(file);
  ASSERT_TRUE(a.ok()) << a.error().message;
  EXPECT_EQ(a.value().simulation.added_mass_solver, sim::AddedMassSolver::kWoodbury);
  auto b = LoadScenarioFile(file, {"simulation.added_mass_solver=block-band"});
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(b.value().simulation.added_mass_solver, sim::AddedMassSolver::kBlockBand);
  EXPECT_NE(ScenarioToYaml(b.value()).find("added_mass_solver: block-band"), std::string::npos);
}

// Scenarios with many fish (swimmers, school, output.trajectory) -------------------------------

namespace fs = std::filesystem;

// Writes scenarios into a fresh folder: a fixed head (lines 1-6), then the test's text (from
// line 7), then the output line.
class ManyFish : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("config_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "fish");
    fs::copy_file(kRoot + "/config/fish/tu.yaml", dir_ / "fish" / "tu.yaml");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Write(const std::string& text, const std::string& output = "output: {every: 10}\n",
                    bool head = true) const {
    const std::string path = (dir_ / "s.yaml").string();
    std::ofstream(path) << (head ? Head() : "") << text << output;
    return path;
  }
  static std::string Head() {
    return "fish: " + kRoot +
           "/config/fish/tu.yaml\n"                    // 1
           "simulation: {dt: 0.001, duration: 1}\n"    // 2
           "water: {}\n"                               // 3
           "controller: {}\n"                          // 4
           "schedule:\n"                               // 5
           "  - {at: 0, action: swim, speed: 0.6}\n";  // 6
  }
  ScenarioDef Load(const std::string& text, const std::vector<std::string>& overrides = {},
                   const std::string& output = "output: {every: 10}\n") const {
    auto sc = LoadScenarioFile(Write(text, output), overrides);
    EXPECT_TRUE(sc.ok()) << sc.error().message;
    return sc.ok() ? sc.value() : ScenarioDef{};
  }
  // The error of loading the text, with the file's path replaced by "FILE".
  std::string Error(const std::string& text, const std::string& output = "output: {every: 10}\n",
                    const std::vector<std::string>& overrides = {}) const {
    const std::string path = Write(text, output);
    auto sc = LoadScenarioFile(path, overrides);
    if (sc.ok()) return "(loaded)";
    std::string m = sc.error().message;
    for (size_t at; (at = m.find(dir_.string())) != std::string::npos;)
      m.replace(at, dir_.string().size(), "DIR");
    return m;
  }
  fs::path dir_;
};

const char* kSwimmers =
    "swimmers:\n"                                                                  // 7
    "  - fish: fish/tu.yaml\n"                                                     // 8
    "    position: [0, 1, -2.5]\n"                                                 // 9
    "    heading_deg: 30\n"                                                        // 10
    "    speed_delta: -0.25\n"                                                     // 11
    "    schedule: [{at: 0, action: swim, speed: 0.3}, {at: 1, action: glide}]\n"  // 12
    "  - fish: ./fish/../fish/tu.yaml\n"                                           // 13
    "    position: [100, 0, 0]\n"                                                  // 14
    "  - {position: [-100, 0, 0], heading_deg: -360}\n";                           // 15

TEST_F(ManyFish, SwimmersAreRead) {
  const ScenarioDef sc = Load(kSwimmers);
  ASSERT_EQ(sc.swimmers.size(), 3u);
  const SwimmerDef& a = sc.swimmers[0];
  ASSERT_NE(a.fish, nullptr);
  EXPECT_EQ(a.fish_file, (dir_ / "fish" / "tu.yaml").string());
  EXPECT_EQ(a.fish->time_scale, 8.0);
  EXPECT_EQ(a.position, sim::Vec3(0, 1, -2.5));
  EXPECT_EQ(a.heading_deg, 30);
  EXPECT_EQ(a.speed_delta, -0.25);
  ASSERT_EQ(a.schedule.size(), 2u);
  EXPECT_EQ(a.schedule[0].speed, 0.3);
  EXPECT_EQ(a.schedule[1].action, sim::Action::kGlide);
  // Two spellings of one file: one body.
  EXPECT_EQ(sc.swimmers[1].fish, a.fish);
  EXPECT_EQ(sc.swimmers[1].heading_deg, 0);
  EXPECT_TRUE(sc.swimmers[1].schedule.empty());
  EXPECT_EQ(sc.swimmers[2].fish, nullptr);
  EXPECT_EQ(sc.swimmers[2].fish_file, "");
  EXPECT_EQ(sc.swimmers[2].heading_deg, -360);
  EXPECT_FALSE(sc.school.has_value());
  EXPECT_EQ(sc.output.trajectory, TrajectoryOutput::kAuto);
}

TEST_F(ManyFish, SchoolIsRead) {
  const ScenarioDef sc = Load(
      "school:\n"
      "  count: 12\n"
      "  shape: sphere\n"
      "  center: [1, 2, 3]\n"
      "  radius: 150\n"
      "  heading_deg: -90\n"
      "  heading_spread_deg: 180\n"
      "  speed_spread: 0.5\n"
      "  clearance: 2.5\n"
      "  seed: 9007199254740992\n");
  ASSERT_TRUE(sc.school.has_value());
  const SchoolDef& s = *sc.school;
  EXPECT_EQ(s.count, 12);
  EXPECT_EQ(s.shape, SchoolShape::kSphere);
  EXPECT_EQ(s.center, sim::Vec3(1, 2, 3));
  EXPECT_EQ(s.radius, 150);
  EXPECT_EQ(s.heading_deg, -90);
  EXPECT_EQ(s.heading_spread_deg, 180);
  EXPECT_EQ(s.speed_spread, 0.5);
  EXPECT_EQ(s.clearance, 2.5);
  EXPECT_EQ(s.seed, std::uint64_t{1} << 53);
}

TEST_F(ManyFish, SchoolDefaults) {
  const ScenarioDef sc = Load("school: {count: 3, size: [300, 60, 200]}\n");
  ASSERT_TRUE(sc.school.has_value());
  const SchoolDef& s = *sc.school;
  EXPECT_EQ(s.shape, SchoolShape::kBox);
  EXPECT_EQ(s.size, sim::Vec3(300, 60, 200));
  EXPECT_EQ(s.center, sim::Vec3::Zero());
  EXPECT_EQ(s.heading_deg, 0);
  EXPECT_EQ(s.heading_spread_deg, 0);
  EXPECT_EQ(s.speed_spread, 0);
  EXPECT_EQ(s.clearance, 0);
  EXPECT_EQ(s.seed, 1u);
  EXPECT_EQ(Load("school: {count: 3, size: [300, 60, 200], seed: 1e3}\n").school->seed, 1000u);
}

TEST_F(ManyFish, OutputTrajectoryIsRead) {
  EXPECT_EQ(Load("", {}, "output: {trajectory: auto}\n").output.trajectory,
            TrajectoryOutput::kAuto);
  EXPECT_EQ(Load("", {}, "output: {trajectory: true}\n").output.trajectory, TrajectoryOutput::kOn);
  EXPECT_EQ(Load("", {}, "output: {trajectory: false}\n").output.trajectory,
            TrajectoryOutput::kOff);
}

TEST_F(ManyFish, ScheduleMayBeLeftOutWhenEverySwimmerHasItsOwn) {
  const std::string head = "fish: " + kRoot +
                           "/config/fish/tu.yaml\n"
                           "simulation: {dt: 0.001, duration: 1}\n"
                           "water: {}\n"
                           "controller: {}\n";
  const std::string own =
      "swimmers:\n"
      "  - {position: [0, 0, 0], schedule: [{at: 0, action: glide}]}\n"
      "  - {position: [0, 0, 50], schedule: [{at: 0, action: swim, speed: 1}]}\n";
  auto sc = LoadScenarioFile(Write(head + own, "output: {}\n", false));
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  EXPECT_TRUE(sc.value().schedule.empty());
  // A swimmer without its own, a school, or no fish list at all: the schedule is required.
  const std::string path = (dir_ / "s.yaml").string();
  for (const auto& [text, why] : std::vector<std::pair<std::string, std::string>>{
           {own + "  - {position: [0, 0, 100]}\n", " (swimmers[2] has no schedule of its own)"},
           {own + "school: {count: 2, size: [100, 100, 100], center: [0, 0, 300]}\n",
            " (the school's fish follow it)"},
           {"", ""}}) {
    auto bad = LoadScenarioFile(Write(head + text, "output: {}\n", false));
    ASSERT_FALSE(bad.ok()) << why;
    EXPECT_EQ(bad.error().message, path + ":1:1: scenario: missing required key 'schedule'" + why);
  }
}

TEST_F(ManyFish, OverridesReachSwimmersAndSchool) {
  const ScenarioDef sc = Load(std::string(kSwimmers) +
                                  "school: {count: 5, shape: sphere, radius: 100, center: [0, 0, "
                                  "400]}\n",
                              {"school.count=20", "swimmers.1.heading_deg=30", "school.radius=200",
                               "output.trajectory=false"});
  ASSERT_TRUE(sc.school.has_value());
  EXPECT_EQ(sc.school->count, 20);
  EXPECT_EQ(sc.school->radius, 200);
  EXPECT_EQ(sc.swimmers[1].heading_deg, 30);
  EXPECT_EQ(sc.output.trajectory, TrajectoryOutput::kOff);
  EXPECT_EQ(Error(kSwimmers, "output: {every: 10}\n", {"swimmers.2.heading_deg=400"}),
            "--set swimmers.2.heading_deg=400: swimmers[2].heading_deg (degrees) must be in "
            "[-360, 360] (got 400)");
  EXPECT_EQ(Error("school: {count: 5, size: [300, 60, 300]}\n", "output: {every: 10}\n",
                  {"school.count=1e9"}),
            "--set school.count=1e9: school.count must be in [1, 100000] (got 1e9)");
}

TEST(Scenarios, SavedSwimMapKeepsWhichPointsHaveALagOfTheirOwn) {
  auto a = LoadScenarioFile(kRoot + "/config/scenarios/cruise.yaml");
  ASSERT_TRUE(a.ok()) << a.error().message;
  ScenarioDef sc = a.value();
  for (auto& p : sc.controller.swim_map) p.phase_lag_deg = 30.0;
  sc.controller.swim_map[0].phase_lag_deg = std::numeric_limits<double>::quiet_NaN();
  const std::string path = ::testing::TempDir() + "/scenario_lag_roundtrip.yaml";
  std::ofstream(path) << ScenarioToYaml(sc);
  auto b = LoadScenarioFile(path);
  ASSERT_TRUE(b.ok()) << b.error().message;
  const auto& map = b.value().controller.swim_map;
  ASSERT_EQ(map.size(), sc.controller.swim_map.size());
  EXPECT_TRUE(std::isnan(map[0].phase_lag_deg));  // the shared lag, as before
  for (size_t k = 1; k < map.size(); ++k) EXPECT_EQ(map[k].phase_lag_deg, 30.0) << k;
}

TEST_F(ManyFish, SaveThenLoadKeepsSwimmersSchoolAndTrajectory) {
  const ScenarioDef a =
      Load(std::string(kSwimmers) +
               "school: {count: 4, shape: sphere, radius: 80, center: [0, 0, 400], "
               "heading_spread_deg: 10, speed_spread: 0.2, clearance: 1, seed: 77}\n",
           {}, "output: {every: 5, trajectory: true}\n");
  const std::string path = ::testing::TempDir() + "/scenario_many_roundtrip.yaml";
  std::ofstream(path) << ScenarioToYaml(a);
  auto b = LoadScenarioFile(path);
  ASSERT_TRUE(b.ok()) << b.error().message;
  EXPECT_EQ(ScenarioToYaml(a), ScenarioToYaml(b.value()));
  const ScenarioDef& c = b.value();
  ASSERT_EQ(c.swimmers.size(), 3u);
  EXPECT_EQ(c.swimmers[0].fish, c.swimmers[1].fish);  // still one body
  ASSERT_NE(c.swimmers[0].fish, nullptr);
  ExpectSameFish(*c.swimmers[0].fish, *a.swimmers[0].fish);
  EXPECT_EQ(c.swimmers[2].fish, nullptr);
  for (size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(c.swimmers[k].position, a.swimmers[k].position);
    EXPECT_EQ(c.swimmers[k].heading_deg, a.swimmers[k].heading_deg);
    EXPECT_EQ(c.swimmers[k].speed_delta, a.swimmers[k].speed_delta);
    EXPECT_EQ(c.swimmers[k].schedule.size(), a.swimmers[k].schedule.size());
  }
  ASSERT_TRUE(c.school.has_value());
  EXPECT_EQ(c.school->seed, 77u);
  EXPECT_EQ(c.school->radius, 80);
  EXPECT_EQ(c.output.trajectory, TrajectoryOutput::kOn);
  // The same definition lays out the same fish.
  auto la = LayOutSwimmers(a);
  auto lc = LayOutSwimmers(c);
  ASSERT_TRUE(la.ok() && lc.ok());
  ASSERT_EQ(la.value().size(), lc.value().size());
  for (size_t k = 0; k < la.value().size(); ++k)
    EXPECT_EQ(la.value()[k].position, lc.value()[k].position) << k;
}

TEST_F(ManyFish, InlineSwimmerFishIsSavedInline) {
  ScenarioDef a = Load("");
  SwimmerDef s;
  sim::FishDef body = sim::DefaultFishDef();
  body.time_scale = 3;
  s.fish = std::make_shared<const sim::FishDef>(body);
  a.swimmers = {s};
  const std::string path = (dir_ / "inline.yaml").string();
  std::ofstream(path) << ScenarioToYaml(a);
  auto b = LoadScenarioFile(path);
  ASSERT_TRUE(b.ok()) << b.error().message;
  ASSERT_EQ(b.value().swimmers.size(), 1u);
  const SwimmerDef& back = b.value().swimmers[0];
  ASSERT_NE(back.fish, nullptr);
  EXPECT_EQ(back.fish_file, "");
  EXPECT_EQ(back.fish->time_scale, 3.0);
  ExpectSameFish(*back.fish, body);
}

TEST_F(ManyFish, MalformedDefinitionsAreRefusedAtTheirPlace) {
  const std::string box = "  size: [300, 50, 300]\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"school:\n  cout: 10\n" + box,
       "DIR/s.yaml:8:3: unknown key 'cout' in school (did you mean 'count'?)"},
      {"school:\n  count: 0\n" + box,
       "DIR/s.yaml:8:10: school.count must be in [1, 100000] (got 0)"},
      {"school:\n  count: 1e9\n" + box,
       "DIR/s.yaml:8:10: school.count must be in [1, 100000] (got 1e9)"},
      {"school:\n  count: 2.5\n" + box,
       "DIR/s.yaml:8:10: school.count must be an integer (got 2.5)"},
      {"school:\n  count: 10\n  size: [300, -50, 300]\n",
       "DIR/s.yaml:9:15: school.size y must be in (0, 1e+09] (got -50)"},
      {"school:\n  count: 10\n  shape: sphere\n  radius: 100\n  size: [1, 1, 1]\n",
       "DIR/s.yaml:11:9: school.size applies to a box; a sphere takes radius"},
      {"school:\n  count: 10\n  shape: sphere\n",
       "DIR/s.yaml:8:3: school: a sphere needs radius (length units, > 0)"},
      {"school:\n  count: 10\n  radius: 100\n",
       "DIR/s.yaml:9:11: school.radius applies to a sphere; a box takes size [x, y, z]"},
      {"school:\n  count: 10\n  shape: cube\n" + box,
       "DIR/s.yaml:9:10: school.shape must be one of box, sphere (got 'cube')"},
      {"school:\n  count: 10\n  heading_spread_deg: 200\n" + box,
       "DIR/s.yaml:9:23: school.heading_spread_deg (degrees) must be in [0, 180] (got 200)"},
      {"school:\n  count: 10\n  seed: -1\n" + box,
       "DIR/s.yaml:9:9: school.seed must be in [0, 9007199254740992] (got -1)"},
      {"school:\n  count: 2\n  size: [1, 1, 1]\n",
       "DIR/s.yaml:7:1: school: cannot place fish 2 of 2 without overlap in a box of 1 x 1 x 1 "
       "length units after 1000 tries; make the box larger or count smaller"},
      {"swimmers:\n  - position: [0, .nan, 0]\n",
       "DIR/s.yaml:8:19: swimmers[0].position y must be finite (got .nan)"},
      {"swimmers:\n  - position: [0, 0, 2e9]\n",
       "DIR/s.yaml:8:22: swimmers[0].position z must be in [-1e+09, 1e+09] (got 2e9)"},
      {"swimmers:\n  - {position: [0, 0, 0]}\n  - fish: missing.yaml\n",
       "DIR/s.yaml:9:11: swimmers[1].fish: fish file 'missing.yaml' not found (looked for "
       "DIR/missing.yaml and in the search path)"},
      {"swimmers:\n  - headng_deg: 30\n",
       "DIR/s.yaml:8:5: unknown key 'headng_deg' in swimmers[0] (did you mean 'heading_deg'?)"},
      {"swimmers:\n  - speed_delta: 2\n",
       "DIR/s.yaml:8:18: swimmers[0].speed_delta must be in [-1, 1] (got 2)"},
      {"swimmers:\n  - schedule: [{at: 0, action: fly}]\n",
       "DIR/s.yaml:8:32: swimmers[0].schedule[0].action must be one of swim, turn, glide, c_start, "
       "cycle (got 'fly')"},
      {"swimmers: {position: [0, 0, 0]}\n", "DIR/s.yaml:7:11: swimmers must be a list"},
      {"swimmers:\n  - {position: [0, 0, 0]}\n  - {position: [5, 0, 0]}\n",
       "DIR/s.yaml:9:5: swimmers[1] overlaps swimmers[0]: the axes of their bounding capsules "
       "(nose to tail tip) are 0 length units apart, less than their radii 4.24264 + 4.24264; "
       "move them apart (position) or turn them (heading_deg)"},
  };
  for (const auto& [text, message] : cases) EXPECT_EQ(Error(text), message) << text;
  EXPECT_EQ(Error("", "output: {trajectory: maybe}\n"),
            "DIR/s.yaml:7:22: output.trajectory must be auto, true or false (got 'maybe')");
}

TEST_F(ManyFish, SwimmersFishFileErrorsPointIntoThatFile) {
  std::ofstream(dir_ / "fish" / "bad.yaml") << "name: bad\nnodes: 3\n";
  EXPECT_EQ(Error("swimmers:\n  - fish: fish/bad.yaml\n"),
            "DIR/fish/bad.yaml:1:1: fish: missing required key 'classes'");
}

// --set is checked like the file (issue 15): a misspelt key gets the closest valid one, and a
// quoted string where a number belongs is refused, in the file and in --set.
TEST_F(ManyFish, OverrideAndQuotedNumberMessages) {
  const std::string out = "output: {every: 10}\n";
  const std::vector<std::pair<std::vector<std::string>, std::string>> sets = {
      {{"controller.phase_lag=90"},
       "--set controller.phase_lag=90: unknown key 'phase_lag' in controller (did you mean "
       "'phase_lag_deg'?)"},
      {{"controler.phase_lag_deg=90"},
       "--set controler.phase_lag_deg=90: unknown key 'controler' in scenario (did you mean "
       "'controller'?)"},
      {{"simulation.duraton=5"},
       "--set simulation.duraton=5: unknown key 'duraton' in simulation (did you mean "
       "'duration'?)"},
      {{"schedule.0.sped=0.5"},
       "--set schedule.0.sped=0.5: unknown key 'sped' in schedule[0] (did you mean 'speed'?)"},
      {{"fish.time_scal=2"},
       "--set fish.time_scal=2: unknown key 'time_scal' in fish (did you mean 'time_scale'?)"},
      {{"simulation.duration=\"20\""},
       "--set simulation.duration=\"20\": simulation.duration (s) must be a number, not the "
       "quoted string \"20\" (write it without quotes)"},
      {{"output.every='10'"},
       "--set output.every='10': output.every must be an integer, not the quoted string \"10\" "
       "(write it without quotes)"},
      {{"fish.time_scale=\"2\""},
       "--set fish.time_scale=\"2\": time_scale must be a number, not the quoted string \"2\" "
       "(write it without quotes)"},
      {{"fins.enabled='true'"},
       "--set fins.enabled='true': fins.enabled must be true or false, not the quoted string "
       "\"true\" (write it without quotes)"},
  };
  for (const auto& [overrides, message] : sets)
    EXPECT_EQ(Error("", out, overrides), message) << overrides[0];
  // Unquoted, the same override loads; quoted in a file (the scenario's, a fish file reached
  // through base:), a value is refused at its FILE:LINE:COL.
  EXPECT_EQ(Error("", out, {"simulation.duration=20"}), "(loaded)");
  const std::string path = Write("", "output: {every: \"10\"}\n");
  auto sc = LoadScenarioFile(path);
  ASSERT_FALSE(sc.ok());
  EXPECT_EQ(sc.error().message,
            path +
                ":7:17: output.every must be an integer, not the quoted string \"10\" (write "
                "it without quotes)");
  Write("", out);  // s.yaml valid again, as the base of a scenario whose fish has a quoted value
  std::ofstream(dir_ / "fish" / "quoted.yaml") << "base: tu.yaml\ntime_scale: '2'\n";
  const std::string quoted = (dir_ / "quoted.yaml").string();
  std::ofstream(quoted) << "base: s.yaml\nfish: fish/quoted.yaml\n";
  auto fq = LoadScenarioFile(quoted);
  ASSERT_FALSE(fq.ok());
  EXPECT_EQ(fq.error().message, (dir_ / "fish" / "quoted.yaml").string() +
                                    ":2:13: time_scale must be a number, not the quoted string "
                                    "\"2\" (write it without quotes)");
}

TEST(Scenarios, ShippedSchoolLoadsAndLaysOut) {
  auto sc = LoadScenarioFile(kRoot + "/config/scenarios/lighthill_school.yaml");
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  ASSERT_TRUE(sc.value().school.has_value());
  EXPECT_EQ(sc.value().school->count, 100);
  auto fish = LayOutSwimmers(sc.value());
  ASSERT_TRUE(fish.ok()) << fish.error().message;
  EXPECT_EQ(fish.value().size(), 100u);
}

}  // namespace
}  // namespace fish::config
