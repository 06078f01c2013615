// Tuning runs on a short Tu-water cruise (fish::tune): a search improves its objective, the
// result does not depend on the thread count, tuned.yaml runs as it is and reproduces the best
// trial, diverging trials are penalised, and bad tune files are refused with their messages.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fish/config/scenario.h"
#include "fish/config/tune_file.h"
#include "fish/tune/outputs.h"
#include "fish/tune/tuner.h"
#include "fish/world/run.h"

namespace fish::tune {
namespace {

namespace fs = std::filesystem;

const std::string kCruise = std::string(FISH_SOURCE_DIR) + "/config/scenarios/tu_cruise.yaml";

// A scratch folder of this test.
fs::path Scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path d = fs::temp_directory_path() /
                     (std::string("tune_test_") + info->test_suite_name() + "_" + info->name());
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Writes a tune file whose scenario is tu_cruise.yaml cut to 3 s.
std::string Write(const fs::path& dir, const std::string& body,
                  const std::string& set = "[simulation.duration=3]") {
  const fs::path p = dir / "tune.yaml";
  std::ofstream(p) << "scenario: " << kCruise << "\nset: " << set << "\n" << body;
  return p.string();
}

// Phase lag and swim speed command from a poor start (0.03 BL/s), the speed maximised for little
// effort.
const char* kSpeedTune = R"(parameters:
  - {path: controller.phase_lag_deg, min: 0, max: 180, initial: 150}
  - {path: schedule.0.speed, min: 0.2, max: 1.0, initial: 0.3}
objective:
  - {maximize: mean_speed_bl_per_s}
  - {minimize: effort, weight: 0.1}
optimizer: {method: cmaes, population: 6}
budget: 30
seed: 5
)";

config::TuneDef Load(const std::string& path) {
  auto t = config::LoadTuneFile(path);
  EXPECT_TRUE(t.ok()) << t.error().message;
  auto ok = CheckTune(t.value());
  EXPECT_TRUE(ok.ok()) << ok.error().message;
  return t.value();
}

TuneResult RunWith(const config::TuneDef& t, int threads) {
  TuneOptions o;
  o.threads = threads;
  return Tune(t, o);
}

TEST(Tune, ASmallFishTuningRunImprovesItsObjective) {
  const TuneResult r = RunWith(Load(Write(Scratch(), kSpeedTune)), 2);
  ASSERT_EQ(r.evaluations.size(), 30u);
  const Trial& first = r.evaluations[0].trial;
  const Trial& best = r.evaluations[static_cast<size_t>(r.best)].trial;
  EXPECT_EQ(first.values[0], 150.0);
  EXPECT_EQ(first.status, TrialStatus::kOk);
  // Better by a clear margin, and the best is a fish swimming faster than the start.
  EXPECT_LT(best.objective, first.objective - 0.05);
  EXPECT_GT(best.figures[0], first.figures[0] + 0.05);
  EXPECT_EQ(r.Count(TrialStatus::kOk), 30);
}

TEST(Tune, TheResultIsBitIdenticalWhateverTheThreadCount) {
  const config::TuneDef t = Load(Write(Scratch(), kSpeedTune));
  const TuneResult one = RunWith(t, 1), three = RunWith(t, 3);
  ASSERT_EQ(one.evaluations.size(), three.evaluations.size());
  for (size_t k = 0; k < one.evaluations.size(); ++k) {
    const Trial &a = one.evaluations[k].trial, &b = three.evaluations[k].trial;
    EXPECT_EQ(a.values, b.values) << k;
    EXPECT_EQ(a.objective, b.objective) << k;
    EXPECT_EQ(a.state_hash, b.state_hash) << k;
    EXPECT_EQ(one.evaluations[k].batch, three.evaluations[k].batch) << k;
  }
  EXPECT_EQ(one.best, three.best);
  EXPECT_EQ(EvaluationsCsv(one), EvaluationsCsv(three));
}

TEST(Tune, TunedYamlRunsAsItIsAndReproducesTheBestTrial) {
  const fs::path dir = Scratch();
  const TuneResult r = RunWith(Load(Write(dir, kSpeedTune)), 2);
  WriteTuneOutputs(r, (dir / "out").string());
  for (const char* f : {"tuned.yaml", "report.json", "evaluations.csv"})
    EXPECT_TRUE(fs::exists(dir / "out" / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "out" / "tuned.yaml.tmp"));
  auto sc = config::LoadScenarioFile((dir / "out" / "tuned.yaml").string());
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  world::RunOptions opt;
  opt.out_dir.clear();
  auto run = world::RunScenario(sc.value(), opt);
  ASSERT_TRUE(run.ok());
  const Trial& best = r.evaluations[static_cast<size_t>(r.best)].trial;
  EXPECT_EQ(run.value().summary["state_hash"].get<std::string>(), best.state_hash);
  EXPECT_EQ(run.value().summary["mean_speed_bl_per_s"].get<double>(), best.figures[0]);
  // The tuned values are in it, as tuned.
  EXPECT_EQ(sc.value().schedule[0].speed, best.values[1]);
}

TEST(Tune, TheReportHoldsTheRunsAccount) {
  const TuneResult r = RunWith(Load(Write(Scratch(), kSpeedTune)), 2);
  const nlohmann::ordered_json j = TuneReport(r);
  EXPECT_EQ(j["evaluations"].get<int>(), 30);
  EXPECT_EQ(j["seed"].get<int>(), 5);
  EXPECT_EQ(j["initial_objective"].get<double>(), r.evaluations[0].trial.objective);
  EXPECT_EQ(j["best_objective"].get<double>(),
            r.evaluations[static_cast<size_t>(r.best)].trial.objective);
  EXPECT_EQ(j["best_parameters"]["controller.phase_lag_deg"].get<double>(),
            r.evaluations[static_cast<size_t>(r.best)].trial.values[0]);
  EXPECT_EQ(j["diverged"].get<int>(), 0);
  // history: one entry per batch (the first population, then each generation of 6).
  EXPECT_EQ(j["history"].size(), 5u);
  EXPECT_EQ(j["history"].back()["evaluations"].get<int>(), 30);
}

TEST(Tune, ADivergingTrialIsPenalisedAndCountedNotFatal) {
  // Steps of up to 0.3 s: Tu's scheme loses the fish well below that (stable to about 0.06 s).
  const std::string body = R"(parameters:
  - {path: simulation.dt, min: 0.002, max: 0.3, scale: log}
objective:
  - {maximize: mean_speed_bl_per_s}
optimizer: {method: sbplx}
budget: 12
failure_objective: 1000
)";
  const TuneResult r = RunWith(Load(Write(Scratch(), body)), 2);
  EXPECT_EQ(r.evaluations.size(), 12u);
  int diverged = 0;
  for (const Evaluation& e : r.evaluations)
    if (e.trial.status == TrialStatus::kDiverged) {
      ++diverged;
      EXPECT_EQ(e.trial.objective, 1000.0);
      EXPECT_FALSE(e.trial.failure.empty());
    }
  EXPECT_GT(diverged, 0);
  EXPECT_EQ(TuneReport(r)["diverged"].get<int>(), diverged);
  EXPECT_EQ(r.evaluations[static_cast<size_t>(r.best)].trial.status, TrialStatus::kOk);
}

TEST(Tune, AConstraintPenaltyIsAddedAndMarksTheTrialInfeasible) {
  const std::string body = R"(parameters:
  - {path: schedule.0.speed, min: 0.2, max: 1.0}
objective:
  - {maximize: mean_speed_bl_per_s}
constraints:
  - {figure: tail_beat_frequency_hz, max: 1.0, penalty: 10}
optimizer: {method: nelder-mead}
budget: 3
)";
  const TuneResult r = RunWith(Load(Write(Scratch(), body)), 1);
  const Trial& t = r.evaluations[0].trial;  // speed 0.6: the tail beats at 1.68 Hz
  EXPECT_FALSE(t.feasible);
  const double hz = t.figures[1];
  EXPECT_GT(hz, 1.0);
  EXPECT_DOUBLE_EQ(t.penalty, 10 * (hz - 1.0));
  EXPECT_DOUBLE_EQ(t.objective, -t.figures[0] + t.penalty);
}

// The message of a bad tune file (from LoadTuneFile, then CheckTune), with the file's path
// written as FILE.
std::string Refusal(const std::string& body, const std::string& set = "[simulation.duration=3]") {
  const fs::path dir = Scratch();
  const std::string path = Write(dir, body, set);
  std::string msg;
  auto t = config::LoadTuneFile(path);
  if (!t.ok()) {
    msg = t.error().message;
  } else if (auto ok = CheckTune(t.value()); !ok.ok()) {
    msg = ok.error().message;
  }
  for (size_t at; (at = msg.find(path)) != std::string::npos;) msg.replace(at, path.size(), "FILE");
  return msg;
}

// Every shipped tune file loads and passes CheckTune (its figures exist in its scenario's
// summary, its paths and bounds are the scenario's): docs/tuning.md runs each of them.
TEST(TuneFile, EveryShippedTuneFileLoadsAndChecks) {
  int count = 0;
  for (const auto& e : fs::directory_iterator(std::string(FISH_SOURCE_DIR) + "/config/tune")) {
    auto t = config::LoadTuneFile(e.path().string());
    ASSERT_TRUE(t.ok()) << e.path() << ": " << t.error().message;
    auto ok = CheckTune(t.value());
    EXPECT_TRUE(ok.ok()) << e.path() << ": " << (ok.ok() ? "" : ok.error().message);
    ++count;
  }
  // calibrate_cruise, calibrate_slow, calibrate_sprint, calibrate_turn, cruise_speed, learn_swim,
  // target_speed, turn_90
  EXPECT_EQ(count, 8);
}

const char* kObjective = "objective:\n  - {maximize: mean_speed_bl_per_s}\n";

TEST(TuneFile, AnUnknownKeyIsRefusedWithASuggestion) {
  EXPECT_EQ(Refusal(std::string("paramters: []\n") + kObjective),
            "FILE:3:1: unknown key 'paramters' in tune file (did you mean 'parameters'?)");
}

TEST(TuneFile, APathTheScenarioDoesNotHaveIsRefusedAtThePath) {
  EXPECT_EQ(Refusal(std::string("parameters:\n  - {path: controller.phase_lagdeg, min: 10, "
                                "max: 90, initial: 30}\n") +
                    kObjective),
            "FILE:4:12: parameter controller.phase_lagdeg: unknown key 'phase_lagdeg' in "
            "controller (did you mean 'phase_lag_deg'?)");
  EXPECT_EQ(Refusal(std::string("parameters:\n  - {path: schedule.3.speed, min: 0, max: 1, "
                                "initial: 0.5}\n") +
                    kObjective),
            "FILE:4:12: parameter schedule.3.speed: index 3 is past the end of a list of 1");
}

TEST(TuneFile, ABoundOutsideTheKeysOwnRangeIsRefusedAtTheBound) {
  EXPECT_EQ(Refusal(std::string("parameters:\n  - {path: schedule.0.speed, min: 0.2, max: 1.5}\n") +
                    kObjective),
            "FILE:4:45: parameter schedule.0.speed at max 1.5: schedule[0].speed must be in "
            "[0, 1] (got 1.5)");
}

TEST(TuneFile, BadBoundsAreRefused) {
  EXPECT_EQ(Refusal(std::string("parameters:\n  - {path: schedule.0.speed, min: 0.8, max: 0.4}\n") +
                    kObjective),
            "FILE:4:45: parameters[0].max (0.4) must be above min (0.8)");
  EXPECT_EQ(Refusal(std::string("parameters:\n  - {path: schedule.0.speed, min: 0, max: 1, "
                                "scale: log}\n") +
                    kObjective),
            "FILE:4:35: parameters[0].min must be > 0 on a log scale (got 0)");
}

TEST(TuneFile, AValueTheScenarioLeavesToItsDefaultNeedsAnInitialValue) {
  EXPECT_EQ(Refusal(std::string("parameters:\n  - {path: controller.phase_lag_deg, min: 10, "
                                "max: 170}\n") +
                    kObjective),
            "FILE:4:12: parameter controller.phase_lag_deg is not written in the scenario, so its "
            "starting value is unknown: give initial: VALUE");
}

TEST(TuneFile, AnUnknownFigureIsRefusedWithASuggestion) {
  EXPECT_EQ(Refusal("parameters:\n  - {path: schedule.0.speed, min: 0.2, max: 1}\n"
                    "objective:\n  - {maximize: mean_sped_bl_per_s}\n"),
            "FILE:6:16: unknown figure 'mean_sped_bl_per_s': no key 'mean_sped_bl_per_s' (did "
            "you mean 'mean_speed_bl_per_s'?)");
  EXPECT_EQ(Refusal("parameters:\n  - {path: schedule.0.speed, min: 0.2, max: 1}\n"
                    "objective:\n  - {minimize: turns.0.tail_beats}\n"),
            "FILE:6:16: unknown figure 'turns.0.tail_beats': '0' is not a turn (the schedule has "
            "0 turn commands)");
}

TEST(TuneFile, AnObjectiveTermNeedsOneFigureAndOneGoal) {
  EXPECT_EQ(Refusal("parameters:\n  - {path: schedule.0.speed, min: 0.2, max: 1}\n"
                    "objective:\n  - {figure: strouhal}\n"),
            "FILE:6:5: objective[0]: figure: needs either target: VALUE or min:/max: (a range)");
}

}  // namespace
}  // namespace fish::tune
