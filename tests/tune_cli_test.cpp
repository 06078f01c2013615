// fishsim tune through the real executable: a bad tune file exits 2 and writes nothing; a small
// run writes its three files, and fishsim run takes tuned.yaml as it is.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "exec_util.h"

namespace {

namespace fs = std::filesystem;
using fish::testing::Exec;

fs::path Scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("tune_cli_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A tune file on tu_cruise.yaml cut to 2 s.
fs::path WriteTune(const fs::path& dir, const std::string& parameters) {
  const fs::path p = dir / "tune.yaml";
  std::ofstream(p) << "scenario: " FISH_SOURCE_DIR "/config/scenarios/tu_cruise.yaml\n"
                   << "set: [simulation.duration=2]\nparameters:\n"
                   << parameters << "objective:\n  - {maximize: mean_speed_bl_per_s}\n"
                   << "optimizer: {method: nelder-mead}\nbudget: 6\n";
  return p;
}

TEST(TuneCli, ABadTuneFileExitsTwoWithOneMessageAndWritesNothing) {
  const fs::path dir = Scratch("bad");
  const fs::path tune = WriteTune(dir, "  - {path: schedule.0.sped, min: 0.2, max: 1}\n");
  const auto t = Exec("tune " + tune.string() + " --out " + (dir / "out").string(), dir);
  EXPECT_EQ(t.status, 2);
  EXPECT_EQ(t.err, tune.string() +
                       ":4:12: parameter schedule.0.sped: unknown key 'sped' in schedule[0] (did "
                       "you mean 'speed'?)\n");
  EXPECT_TRUE(t.out.empty());
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(TuneCli, ARunWritesItsFilesAndTunedYamlRuns) {
  const fs::path dir = Scratch("run");
  const fs::path tune = WriteTune(dir, "  - {path: schedule.0.speed, min: 0.2, max: 1}\n");
  const auto t = Exec("tune " + tune.string() + " --out " + (dir / "out").string() +
                          " --threads 2 --seed 3 --budget 5 --quiet",
                      dir);
  ASSERT_EQ(t.status, 0) << t.err;
  EXPECT_TRUE(t.err.empty()) << t.err;  // --quiet: no progress line
  const auto report = nlohmann::json::parse(fish::testing::Slurp(dir / "out" / "report.json"));
  // --budget 5 replaces the file's 6 (Nelder-Mead may converge sooner); one CSV row each.
  const int evaluations = report["evaluations"].get<int>();
  EXPECT_GE(evaluations, 2);
  EXPECT_LE(evaluations, 5);
  EXPECT_EQ(report["budget"].get<int>(), 5);
  EXPECT_EQ(report["seed"].get<int>(), 3);
  const std::string csv = fish::testing::Slurp(dir / "out" / "evaluations.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), evaluations + 1);
  const auto run = Exec(
      "run " + (dir / "out" / "tuned.yaml").string() + " --quiet --out " + (dir / "run").string(),
      dir);
  EXPECT_EQ(run.status, 0) << run.err;
  const auto summary = nlohmann::json::parse(fish::testing::Slurp(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["mean_speed_bl_per_s"].get<double>(),
            report["best_figures"]["mean_speed_bl_per_s"].get<double>());
}

}  // namespace
