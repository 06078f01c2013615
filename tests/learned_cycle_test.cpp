// Learned muscle cycles through the scenario files, the world and the tuner (issue 13,
// Grzeszczuk & Terzopoulos 1995): a scenario holding a cycle saves and loads to the same cycle
// and plays back to the same bits, --set and tune paths reach every control point, and a tiny
// tuning run over the control points improves its objective.

#include "learned_cycle.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fish/config/scenario.h"
#include "fish/config/tune_file.h"
#include "fish/tune/tuner.h"
#include "fish/world/run.h"

namespace fish::tune {
namespace {

namespace fs = std::filesystem;

const std::string kCruise = std::string(FISH_SOURCE_DIR) + "/config/scenarios/tu_cruise.yaml";

config::ScenarioDef Load(std::vector<std::string> sets) {
  auto sc = config::LoadScenarioFile(kCruise, sets);
  EXPECT_TRUE(sc.ok()) << (sc.ok() ? "" : sc.error().message);
  return sc.value();
}

nlohmann::ordered_json Summary(const config::ScenarioDef& sc) {
  world::RunOptions opt;
  opt.out_dir.clear();
  auto run = world::RunScenario(sc, opt);
  EXPECT_TRUE(run.ok());
  nlohmann::ordered_json s = run.value().summary;
  s.erase("wall_s");
  return s;
}

std::vector<std::string> WithDuration(const std::string& seconds) {
  std::vector<std::string> sets = testing::LearnedCycleSets();
  sets.push_back("simulation.duration=" + seconds);
  return sets;
}

TEST(LearnedCycle, SavedAndLoadedItPlaysBackBitIdentically) {
  const config::ScenarioDef sc = Load(WithDuration("4"));
  ASSERT_TRUE(sc.controller.cycle.defined());
  EXPECT_EQ(sc.controller.cycle.frequency_hz, 1.37);
  EXPECT_EQ(sc.schedule.at(0).action, sim::Action::kCycle);
  const std::string text = config::ScenarioToYaml(sc);
  auto again = config::LoadScenarioText(text, "saved.yaml", {});
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(again.value().controller.cycle, sc.controller.cycle);
  EXPECT_EQ(config::ScenarioToYaml(again.value()), text);
  const nlohmann::ordered_json a = Summary(sc), b = Summary(again.value());
  EXPECT_EQ(a, b);
  // And it swims: the cycle is a travelling wave of the sides in antiphase.
  EXPECT_GT(a["distance_bl"].get<double>(), 0.1) << a.dump();
  EXPECT_GT(a["tail_beat_frequency_hz"].get<double>(), 1.2) << a.dump();
  EXPECT_LT(a["tail_beat_frequency_hz"].get<double>(), 1.55) << a.dump();
}

TEST(LearnedCycle, SetReachesEveryControlPointAndTheFrequency) {
  std::vector<std::string> sets = WithDuration("1");
  sets.push_back("controller.cycle.back_left.3=0.25");
  sets.push_back("controller.cycle.frequency_hz=2.5");
  const config::ScenarioDef sc = Load(sets);
  EXPECT_EQ(sc.controller.cycle.points[4][3], 0.25);
  EXPECT_EQ(sc.controller.cycle.points[4][2], 0.5);
  EXPECT_EQ(sc.controller.cycle.frequency_hz, 2.5);
  sets.push_back("controller.cycle.back_left.8=0.25");
  auto bad = config::LoadScenarioFile(kCruise, sets);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().message,
            "--set controller.cycle.back_left.8=0.25: index 8 is past the end of a list of 8");
  // A changed point changes the run.
  EXPECT_NE(Summary(sc)["state_hash"], Summary(Load(WithDuration("1")))["state_hash"]);
}

TEST(LearnedCycle, ATinyTuningRunOverTheControlPointsImprovesItsObjective) {
  // From rest (every point 0): the middle and back segments' 16 points and the frequency, 3 s
  // trials.
  const fs::path dir = fs::temp_directory_path() / "learned_cycle_test_tune";
  fs::create_directories(dir);
  std::ofstream f(dir / "tune.yaml");
  f << "scenario: " << kCruise << "\nset:\n  - simulation.duration=3\n"
    << "  - \"schedule=[{at: 0, action: cycle}]\"\n"
    << "  - \"controller.cycle={frequency_hz: 1.5, front_left: [0, 0, 0, 0], front_right: [0, "
       "0, 0, 0], middle_left: [0, 0, 0, 0], middle_right: [0, 0, 0, 0], back_left: [0, 0, 0, "
       "0], back_right: [0, 0, 0, 0]}\"\n"
    << "parameters:\n";
  for (const char* g : {"middle_left", "middle_right", "back_left", "back_right"})
    for (int j = 0; j < 4; ++j)
      f << "  - {path: controller.cycle." << g << "." << j << ", min: 0, max: 1}\n";
  f << "  - {path: controller.cycle.frequency_hz, min: 0.5, max: 3}\n"
    << "objective:\n  - {maximize: distance_bl}\n"
    << "optimizer: {method: cmaes, population: 8}\nbudget: 48\nseed: 3\n";
  f.close();
  auto t = config::LoadTuneFile((dir / "tune.yaml").string());
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_TRUE(CheckTune(t.value()).ok());
  TuneOptions o;
  o.threads = 2;
  const TuneResult r = Tune(t.value(), o);
  ASSERT_EQ(r.evaluations.size(), 48u);
  const Trial& first = r.evaluations[0].trial;
  const Trial& best = r.evaluations[static_cast<size_t>(r.best)].trial;
  EXPECT_EQ(first.status, TrialStatus::kOk);
  for (size_t k = 0; k < 16; ++k) EXPECT_EQ(first.values[k], 0.0);  // the fish at rest
  EXPECT_NEAR(first.objective, 0.0, 0.01);  // minus the distance: the resting fish stays put
  EXPECT_LT(best.objective, first.objective - 0.05);  // it learned to move
}

}  // namespace
}  // namespace fish::tune

namespace fish::tune {
namespace {

TEST(LearnedCycle, TheShippedLearnSwimFileStartsFromRest) {
  // config/tune/learn_swim.yaml: the frequency and 24 control points, every point starting at 0
  // (the fish at rest), on a scenario that plays the cycle.
  auto t = config::LoadTuneFile(std::string(FISH_SOURCE_DIR) + "/config/tune/learn_swim.yaml");
  ASSERT_TRUE(t.ok()) << t.error().message;
  ASSERT_TRUE(CheckTune(t.value()).ok());
  ASSERT_EQ(t.value().parameters.size(), 25u);
  EXPECT_EQ(t.value().parameters[0].path, "controller.cycle.frequency_hz");
  for (size_t k = 1; k < t.value().parameters.size(); ++k)
    EXPECT_EQ(t.value().parameters[k].initial, 0.0) << t.value().parameters[k].path;
  auto sc = config::LoadTuneScenario(t.value());
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  EXPECT_EQ(sc.value().schedule.at(0).action, sim::Action::kCycle);
  EXPECT_EQ(sc.value().controller.cycle.points[0].size(), 4u);
}

}  // namespace
}  // namespace fish::tune
