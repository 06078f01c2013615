// fishsim tune, sweep and gait-table through the real executable: a bad tune file exits 2 and
// writes nothing; a small run writes its files (convergence.png included), and fishsim run takes
// tuned.yaml as it is; SIGINT stops a run with the best so far written; a sweep writes its rows
// and plot; gait-table prints CSV and JSON.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "exec_util.h"
#include "learned_cycle.h"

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

// The width and height in a PNG's IHDR (0, 0 when the bytes are not a PNG).
std::pair<std::uint32_t, std::uint32_t> PngSize(const std::string& png) {
  if (png.size() < 24 || png.compare(0, 8, "\x89PNG\r\n\x1a\n") != 0) return {0, 0};
  auto be = [&](size_t at) {
    std::uint32_t v = 0;
    for (size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(png[at + k]);
    return v;
  };
  return {be(16), be(20)};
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
  const auto size = PngSize(fish::testing::Slurp(dir / "out" / "convergence.png"));
  EXPECT_EQ(size.first, 960u);
  EXPECT_EQ(size.second, 600u);
  const auto run = Exec(
      "run " + (dir / "out" / "tuned.yaml").string() + " --quiet --out " + (dir / "run").string(),
      dir);
  EXPECT_EQ(run.status, 0) << run.err;
  const auto summary = nlohmann::json::parse(fish::testing::Slurp(dir / "run" / "summary.json"));
  EXPECT_EQ(summary["mean_speed_bl_per_s"].get<double>(),
            report["best_figures"]["mean_speed_bl_per_s"].get<double>());
}

// --keep-base: tuned.yaml is base: (the tune file's scenario) and what the tuning changed; it
// runs to the same figures as the whole file the same search writes without it.
TEST(TuneCli, KeepBaseWritesTunedYamlOverTheScenario) {
  const fs::path dir = Scratch("keep_base");
  const fs::path tune =
      WriteTune(dir, "  - {path: controller.phase_lag_deg, min: 30, max: 180, initial: 90}\n");
  const std::string common = "tune " + tune.string() + " --threads 1 --budget 4 --quiet --out ";
  ASSERT_EQ(Exec(common + (dir / "whole").string(), dir).status, 0);
  const auto t = Exec(common + (dir / "over").string() + " --keep-base", dir);
  ASSERT_EQ(t.status, 0) << t.err;
  const std::string over = fish::testing::Slurp(dir / "over" / "tuned.yaml");
  const fs::path scenario = FISH_SOURCE_DIR "/config/scenarios/tu_cruise.yaml";
  EXPECT_NE(over.find("\nbase: " + scenario.lexically_relative(dir / "over").string() + "\n"),
            std::string::npos)
      << over;
  EXPECT_NE(over.find("phase_lag_deg:"), std::string::npos) << over;
  EXPECT_NE(over.find("duration: 2"), std::string::npos) << over;  // the tune file's set
  EXPECT_EQ(over.find("\nfish:"), std::string::npos) << over;
  EXPECT_EQ(fish::testing::Slurp(dir / "over" / "evaluations.csv"),
            fish::testing::Slurp(dir / "whole" / "evaluations.csv"));
  std::string hashes[2];
  for (int k = 0; k < 2; ++k) {
    const fs::path out = dir / (k == 0 ? "run_whole" : "run_over");
    const auto run = Exec("run " + (dir / (k == 0 ? "whole" : "over") / "tuned.yaml").string() +
                              " --quiet --out " + out.string(),
                          dir);
    ASSERT_EQ(run.status, 0) << run.err;
    hashes[k] = nlohmann::json::parse(fish::testing::Slurp(out / "summary.json"))["state_hash"];
  }
  EXPECT_EQ(hashes[0], hashes[1]);
}

TEST(TuneCli, SigintStopsAfterTheBatchAndWritesTheBestSoFar) {
  const fs::path dir = Scratch("sigint");
  // CMA-ES with restarts spends any budget (Nelder-Mead could converge and end on its own
  // before the signal); 100000 trials of 2 s would take about 20 minutes here.
  const fs::path tune = dir / "tune.yaml";
  std::ofstream(tune) << "scenario: " FISH_SOURCE_DIR "/config/scenarios/tu_cruise.yaml\n"
                      << "set: [simulation.duration=2]\nparameters:\n"
                      << "  - {path: schedule.0.speed, min: 0.2, max: 1}\n"
                      << "objective:\n  - {maximize: mean_speed_bl_per_s}\n"
                      << "optimizer: {method: cmaes, population: 5, restarts: true}\n";
  const fs::path err = dir / "stderr.txt";
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string out = (dir / "out").string(), log = err.string();
    if (!freopen(log.c_str(), "w", stderr) || !freopen("/dev/null", "w", stdout)) _exit(127);
    execl(FISHSIM_EXE, FISHSIM_EXE, "tune", tune.c_str(), "--out", out.c_str(), "--budget",
          "100000", "--threads", "1", static_cast<char*>(nullptr));
    _exit(127);
  }
  ASSERT_GT(pid, 0);
  // Wait for the progress line of the second batch, then interrupt.
  const auto t0 = std::chrono::steady_clock::now();
  while (fish::testing::Slurp(err).find("batch 2 ") == std::string::npos &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  kill(pid, SIGINT);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << fish::testing::Slurp(err);
  const auto report = nlohmann::json::parse(fish::testing::Slurp(dir / "out" / "report.json"));
  EXPECT_TRUE(report["interrupted"].get<bool>());
  const int evaluations = report["evaluations"].get<int>();
  EXPECT_GE(evaluations, 2);
  EXPECT_LT(evaluations, 100000);
  const std::string csv = fish::testing::Slurp(dir / "out" / "evaluations.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), evaluations + 1);
  EXPECT_TRUE(fs::exists(dir / "out" / "tuned.yaml"));
  EXPECT_TRUE(fs::exists(dir / "out" / "convergence.png"));
  EXPECT_FALSE(fs::exists(dir / "out" / "report.json.tmp"));
}

const std::string kCruise = FISH_SOURCE_DIR "/config/scenarios/tu_cruise.yaml";

TEST(SweepCli, AGridWritesOneRowPerRunAndAPlot) {
  const fs::path dir = Scratch("sweep");
  const auto t =
      Exec("sweep " + kCruise +
               " --vary schedule.0.speed=0.4,0.8 --vary controller.phase_lag_deg=60:120:60"
               " --set simulation.duration=1 --threads 2 --out " +
               (dir / "out").string(),
           dir);
  ASSERT_EQ(t.status, 0) << t.err;
  const std::string csv = fish::testing::Slurp(dir / "out" / "sweep.csv");
  EXPECT_EQ(csv.rfind("index,schedule.0.speed,controller.phase_lag_deg,status,", 0), 0u) << csv;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // 2 x 2 runs
  EXPECT_NE(csv.find("\n3,0.8,120,ok,"), std::string::npos) << csv;
  const auto j = nlohmann::json::parse(fish::testing::Slurp(dir / "out" / "sweep.json"));
  ASSERT_EQ(j["runs"].size(), 4u);
  EXPECT_EQ(j["runs"][1]["values"]["controller.phase_lag_deg"], "120");
  EXPECT_EQ(j["runs"][1]["values"]["schedule.0.speed"], "0.4");
  EXPECT_TRUE(j["runs"][3]["summary"]["mean_speed_bl_per_s"].is_number());
  EXPECT_TRUE(j["runs"][3]["summary"]["effort"].is_number());
  EXPECT_EQ(PngSize(fish::testing::Slurp(dir / "out" / "sweep.png")).first, 960u);
}

TEST(SweepCli, BadInputExitsTwoAndWritesNothing) {
  const fs::path dir = Scratch("sweep_bad");
  const std::string out = " --out " + (dir / "out").string();
  auto t = Exec("sweep " + kCruise + " --vary schedule.0.speed=1:0:0.5" + out, dir);
  EXPECT_EQ(t.status, 2);
  EXPECT_EQ(t.err,
            "fishsim sweep: --vary schedule.0.speed=1:0:0.5: STEP must be non-zero and lead from "
            "START to STOP\n");
  t = Exec("sweep " + kCruise + " --vary schedule.0.speed=0.5,1.5" + out, dir);
  EXPECT_EQ(t.status, 2);
  EXPECT_NE(t.err.find("schedule[0].speed must be in [0, 1] (got 1.5)"), std::string::npos)
      << t.err;
  t = Exec("sweep " + kCruise + " --vary schedule.0.speed=0.5 --plot mean_sped" + out, dir);
  EXPECT_EQ(t.status, 2);
  EXPECT_EQ(t.err.rfind("fishsim sweep: --plot mean_sped: not a summary figure", 0), 0u) << t.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(GaitTableCli, PrintsCsvAndJsonWithTheSummaryKeys) {
  const fs::path dir = Scratch("gait");
  const std::string args =
      "gait-table " + kCruise + " --speeds 0.5,0.9 --set simulation.duration=1.5";
  const auto csv = Exec(args + " --csv", dir);
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_EQ(csv.out.rfind("speed_command,mean_speed_bl_per_s,tail_beat_frequency_hz,", 0), 0u)
      << csv.out;
  EXPECT_EQ(std::count(csv.out.begin(), csv.out.end(), '\n'), 3);
  EXPECT_NE(csv.out.find("\n0.9,"), std::string::npos);
  const auto json = Exec(args + " --json", dir);
  ASSERT_EQ(json.status, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[1]["speed_command"].get<double>(), 0.9);
  EXPECT_TRUE(j[1]["tail_beat_frequency_hz"].is_number());
  // The slip too (null here: 1.5 s from rest is no steady state).
  EXPECT_NE(csv.out.find(",strouhal_world,slip,"), std::string::npos) << csv.out;
  ASSERT_TRUE(j[1].contains("slip"));
  EXPECT_TRUE(j[1]["slip"].is_null());
  // The same number in both (the CSV's is the shortest text that reads back exactly).
  EXPECT_EQ(std::stod(csv.out.substr(csv.out.find("\n0.9,") + 5)),
            j[1]["mean_speed_bl_per_s"].get<double>());
  EXPECT_EQ(Exec(args + " --csv --json", dir).status, 2);  // one format at a time
}

}  // namespace

namespace {

// The learned cycle of learned_cycle.h as a scenario file: tu_cruise.yaml's keys with the
// cycle and its schedule, 3 s.
fs::path WriteCycleScenario(const fs::path& dir) {
  const fs::path p = dir / "learned.yaml";
  std::ofstream f(p);
  f << "fish: " FISH_SOURCE_DIR "/config/fish/tu.yaml\n"
    << "simulation: {dt: 0.002, duration: 3, integrator: semi-implicit}\n"
    << "water: {viscosity: 0.1, current: [0, 0, 0]}\n";
  const std::vector<std::string> sets = fish::testing::LearnedCycleSets();
  f << "controller: {cycle: " << sets[0].substr(sets[0].find('=') + 1) << "}\n"
    << "schedule: [{at: 0, action: cycle}]\noutput: {every: 10}\n";
  return p;
}

TEST(FourierCli, TheCompactCycleRunsAndReducesToTheSameHarmonics) {
  const fs::path dir = Scratch("fourier");
  const fs::path learned = WriteCycleScenario(dir), compact = dir / "compact.yaml";
  const auto r = Exec(
      "fourier " + learned.string() + " --harmonics 2 --points 24 --out " + compact.string(), dir);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frequency_hz"].get<double>(), 1.37);
  EXPECT_EQ(j["compact_points"].get<int>(), 24);
  ASSERT_TRUE(fs::exists(compact));
  EXPECT_FALSE(fs::exists(compact.string() + ".tmp"));
  // The middle segment's sides beat in antiphase at the base frequency: the fundamental
  // dominates and the two phases are half a cycle apart.
  const auto& ml = j["groups"]["middle_left"]["harmonics"];
  const auto& mr = j["groups"]["middle_right"]["harmonics"];
  ASSERT_EQ(ml.size(), 2u);
  EXPECT_EQ(ml[0]["order"].get<int>(), 1);
  EXPECT_DOUBLE_EQ(ml[0]["frequency_hz"].get<double>(), 1.37);
  EXPECT_GT(ml[0]["amplitude"].get<double>(), 0.4);
  const double dphase = ml[0]["phase_deg"].get<double>() - mr[0]["phase_deg"].get<double>();
  EXPECT_NEAR(std::abs(std::remainder(dphase, 360.0)), 180.0, 15.0);
  // The compact scenario runs as it is, and its own reduction has the same harmonics.
  const auto run =
      Exec("run " + compact.string() + " --quiet --out " + (dir / "run").string(), dir);
  ASSERT_EQ(run.status, 0) << run.err;
  const auto again = Exec("fourier " + compact.string() + " --harmonics 2", dir);
  ASSERT_EQ(again.status, 0) << again.err;
  const auto k = nlohmann::json::parse(again.out);
  EXPECT_EQ(k["compact_points"].get<int>(), 24);
  for (const auto& [group, g] : j["groups"].items()) {
    const auto& h = k["groups"][group];
    EXPECT_NEAR(h["mean"].get<double>(), g["mean"].get<double>(), 0.01) << group;
    ASSERT_EQ(h["harmonics"].size(), g["harmonics"].size()) << group;
    for (size_t n = 0; n < g["harmonics"].size(); ++n) {
      const auto &a = g["harmonics"][n], &b = h["harmonics"][n];
      EXPECT_EQ(a["order"], b["order"]) << group;
      EXPECT_NEAR(a["amplitude"].get<double>(), b["amplitude"].get<double>(), 0.01) << group;
      EXPECT_NEAR(
          std::remainder(a["phase_deg"].get<double>() - b["phase_deg"].get<double>(), 360.0), 0.0,
          3.0)
          << group;
    }
    EXPECT_GT(h["kept_variance_fraction"].get<double>(), 0.98) << group;
  }
  // fishsim info shows the cycle.
  const auto info = Exec("info " + compact.string(), dir);
  ASSERT_EQ(info.status, 0) << info.err;
  EXPECT_NE(info.out.find("learned cycle:  1.37 Hz, 24 control points per group"),
            std::string::npos)
      << info.out;
}

}  // namespace
