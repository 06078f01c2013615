// fishsim run on good and malformed scenarios: exit statuses, FILE:LINE messages, the files
// written (or not), overrides and determinism.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "exec_util.h"

namespace {

namespace fs = std::filesystem;

using fish::testing::Exec;
using fish::testing::ExecResult;
using fish::testing::Slurp;

// A fresh temporary folder per test.
class ScenarioCli : public ::testing::Test {
 protected:
  void SetUp() override {
    // A parameterised test's name holds a '/' (Suite/Name/Case): one folder, not two, so that
    // TearDown removes all of it.
    std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    std::replace(name.begin(), name.end(), '/', '_');
    dir_ = fs::temp_directory_path() / ("fishsim_test_" + std::to_string(getpid()) + "_" + name);
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Writes a scenario; "FISH" stands for the shipped default fish file.
  fs::path Write(const std::string& name, std::string text) const {
    const std::string fish = std::string(FISH_SOURCE_DIR) + "/config/fish/tu.yaml";
    for (size_t at; (at = text.find("FISH")) != std::string::npos;) text.replace(at, 4, fish);
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p;
  }
  fs::path dir_;
};

const char* kGood =
    "fish: FISH\n"                                                       // 1
    "simulation: {dt: 0.002, duration: 2, integrator: semi-implicit}\n"  // 2
    "water: {viscosity: 1.0, current: [0, 0, 0]}\n"                      // 3
    "controller: {phase_lag_deg: 90}\n"                                  // 4
    "schedule:\n"                                                        // 5
    "  - {at: 0, action: swim, speed: 0.6}\n"                            // 6
    "  - {at: 1, action: turn, direction: left, angle: 45}\n"            // 7
    "output: {every: 10}\n";                                             // 8

// Whether a CSV is whole: it ends with a newline and every row has the header's cell count.
bool CsvIsWhole(const std::string& csv, std::string* why) {
  if (csv.empty() || csv.back() != '\n') {
    *why = "does not end with a newline";
    return false;
  }
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  const auto cells = std::count(line.begin(), line.end(), ',');
  for (int row = 2; std::getline(in, line); ++row)
    if (std::count(line.begin(), line.end(), ',') != cells || line.empty()) {
      *why = "row " + std::to_string(row) + " is cut: '" + line + "'";
      return false;
    }
  return true;
}

TEST_F(ScenarioCli, GoodScenarioWritesTrajectoryAndSummary) {
  const fs::path sc = Write("good.yaml", kGood);
  const ExecResult r =
      Exec("run " + sc.string() + " --out " + (dir_ / "out").string() + " --quiet", dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv = Slurp(dir_ / "out" / "trajectory.csv");
  EXPECT_EQ(
      csv.rfind("t,com_x,com_y,com_z,yaw_deg,heading_deg,pitch_deg,roll_deg,speed_bl_per_s,tail_x,"
                "tail_y,tail_z",
                0),
      0u);
  // 1000 steps, every 10th plus the initial row, plus the header.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 102);
  const std::string summary = Slurp(dir_ / "out" / "summary.json");
  for (const char* key :
       {"\"complete\": true", "\"steps\": 1000", "\"sim_time_s\"", "\"dt\"", "\"integrator\"",
        "\"body_length\"", "\"distance_bl\"", "\"mean_speed_bl_per_s\"",
        "\"tail_beat_frequency_hz\"", "\"tail_beat_amplitude_bl\"", "\"stride_length_bl\"",
        "\"strouhal\"", "\"heading_change_deg\"", "\"turns\"", "\"commanded_deg\": 45.0",
        "\"achieved_deg\"", "\"min_turn_radius_bl\"", "\"state_hash\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  // Issue 11's turn keys.
  for (const char* key : {"\"settled_deg\"", "\"tail_beats\"", "\"interrupted\""})
    EXPECT_NE(summary.find(key), std::string::npos) << key;
  EXPECT_EQ(r.out, summary);  // the summary is printed too
  EXPECT_FALSE(fs::exists(dir_ / "out" / "trajectory.csv.tmp"));
}

TEST_F(ScenarioCli, EveryShippedScenarioRuns) {
  int count = 0;
  for (const auto& e : fs::directory_iterator(std::string(FISH_SOURCE_DIR) + "/config/scenarios")) {
    const fs::path out = dir_ / e.path().stem();
    const ExecResult r =
        Exec("run " + e.path().string() + " --out " + out.string() + " --quiet", dir_);
    EXPECT_EQ(r.status, 0) << e.path() << ": " << r.err;
    EXPECT_NE(Slurp(out / "summary.json").find("\"complete\": true"), std::string::npos)
        << e.path();
    ++count;
  }
  // cruise, sprint, turn_left, turn_right, zigzag, glide, school (100 fish), cstart (Taylor's
  // water, the 25 cm fish), the same but cstart with the lighthill_ prefix (Lighthill's water) and
  // with the tu_ prefix but school (Tu's model)
  EXPECT_EQ(count, 21);
}

// Everything after a trajectory's header whose t is at least t0.
std::string RowsFrom(const std::string& csv, double t0) {
  std::istringstream in(csv);
  std::string line, out;
  std::getline(in, line);
  out = line + "\n";
  while (std::getline(in, line))
    if (std::stod(line.substr(0, line.find(','))) >= t0 - 1e-9) out += line + "\n";
  return out;
}

std::string Field(const std::string& json, const std::string& key) {
  const size_t at = json.find("\"" + key + "\": ");
  return at == std::string::npos ? "" : json.substr(at, json.find('\n', at) - at);
}

// Ctrl-C stops a long run at a step boundary: exit 130 (143 for SIGTERM), the rows so far whole
// and renamed into place, the summary interrupted, and a checkpoint that --resume continues.
TEST_F(ScenarioCli, ASignalStopsTheRunCleanlyAndItResumes) {
  const std::string scenario = std::string(FISH_SOURCE_DIR) + "/config/scenarios/tu_zigzag.yaml";
  for (const char* sig : {"INT", "TERM"}) {
    const fs::path out = dir_ / sig;
    const ExecResult r = Exec("run " + scenario + " --out " + out.string() +
                                  " --quiet --set simulation.duration=100000 > /dev/null & p=$!;"
                                  " sleep 1; kill -" +
                                  sig + " $p; wait $p; echo rc=$?",
                              dir_);
    EXPECT_EQ(r.out, std::string(sig) == "INT" ? "rc=130\n" : "rc=143\n") << r.err;
    const std::string summary = Slurp(out / "summary.json");
    EXPECT_NE(summary.find("\"complete\": false"), std::string::npos) << summary.substr(0, 200);
    EXPECT_NE(summary.find("\"interrupted\": true"), std::string::npos);
    EXPECT_FALSE(fs::exists(out / "trajectory.csv.tmp"));
    const std::string csv = Slurp(out / "trajectory.csv");
    ASSERT_GT(csv.size(), 1000u);
    EXPECT_EQ(csv.back(), '\n');  // whole rows
    // The checkpoint of the step reached: resumed for one more second it completes, with the
    // state hash and the rows of an uninterrupted run to the same end (bit-identical).
    std::string ckpt;
    for (const auto& e : fs::directory_iterator(out / "checkpoints")) ckpt = e.path().string();
    ASSERT_FALSE(ckpt.empty());
    const long step = std::stol(fs::path(ckpt).stem().string().substr(5));
    const double t_stop = static_cast<double>(step) * 0.002;
    const std::string end = " --set simulation.duration=" + std::to_string(t_stop + 1.0);
    const ExecResult resumed = Exec("run " + scenario + " --out " + (out / "resumed").string() +
                                        " --quiet --resume " + ckpt + end,
                                    dir_);
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    const ExecResult whole =
        Exec("run " + scenario + " --out " + (out / "whole").string() + " --quiet" + end, dir_);
    ASSERT_EQ(whole.status, 0) << whole.err;
    const std::string sr = Slurp(out / "resumed" / "summary.json");
    EXPECT_FALSE(Field(sr, "state_hash").empty());
    EXPECT_EQ(Field(sr, "state_hash"), Field(Slurp(out / "whole" / "summary.json"), "state_hash"));
    EXPECT_EQ(RowsFrom(Slurp(out / "whole" / "trajectory.csv"), t_stop),
              RowsFrom(Slurp(out / "resumed" / "trajectory.csv"), t_stop));
  }
}

// SIGKILL (no handler can run) at many moments of a run, into the same folder each time: every
// final-named file (trajectory.csv, summary.json, checkpoints/ckpt_*.txt) is absent or whole,
// and a rerun into that folder completes and leaves no temporary file.
TEST_F(ScenarioCli, AKilledRunLeavesEveryFileWholeOrAbsent) {
  const std::string scenario = std::string(FISH_SOURCE_DIR) + "/config/scenarios/tu_zigzag.yaml";
  const fs::path out = dir_ / "out";
  const std::string run =
      "run " + scenario + " --out " + out.string() + " --quiet --checkpoint-every 20";
  int killed = 0;
  // 300 s of tu_zigzag take about 1 s here (15 checkpoints, 5 MB of rows): kills from before the
  // first row to after the renames.
  for (const char* delay :
       {"0.02", "0.05", "0.1", "0.15", "0.2", "0.3", "0.4", "0.5", "0.7", "1.0"}) {
    const ExecResult r = Exec(run + " --set simulation.duration=300 > /dev/null & p=$!; sleep " +
                                  delay + "; kill -KILL $p 2>/dev/null; wait $p; echo rc=$?",
                              dir_);
    killed += r.out == "rc=137\n";
    if (fs::exists(out / "summary.json")) {
      const std::string summary = Slurp(out / "summary.json");
      ASSERT_FALSE(summary.empty()) << "killed after " << delay << " s";
      EXPECT_EQ(summary.front(), '{');
      EXPECT_EQ(summary.substr(summary.size() - 2), "}\n") << "killed after " << delay << " s";
    }
    std::string why;
    if (fs::exists(out / "trajectory.csv")) {
      EXPECT_TRUE(CsvIsWhole(Slurp(out / "trajectory.csv"), &why))
          << "killed after " << delay << " s: trajectory.csv " << why;
    }
    if (fs::exists(out / "checkpoints"))
      for (const auto& e : fs::directory_iterator(out / "checkpoints")) {
        if (e.path().extension() != ".txt") continue;  // a .tmp being written when killed
        const std::string ckpt = Slurp(e.path());
        EXPECT_NE(ckpt.rfind("checksum "), std::string::npos)
            << "killed after " << delay << " s: " << e.path() << " has no checksum line";
      }
  }
  EXPECT_GE(killed, 3) << "most kills must land while the run is going";
  // The rerun into the same folder, killed runs' leftovers and all (41 s: checkpoints at 20 and
  // 40 s even where the killed runs wrote none, as under the sanitizers).
  const ExecResult rerun = Exec(run + " --set simulation.duration=41", dir_);
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  std::string why;
  EXPECT_TRUE(CsvIsWhole(Slurp(out / "trajectory.csv"), &why)) << why;
  EXPECT_NE(Slurp(out / "summary.json").find("\"complete\": true"), std::string::npos);
  EXPECT_FALSE(fs::exists(out / "trajectory.csv.tmp"));
  EXPECT_FALSE(fs::exists(out / "summary.json.tmp"));
  // The newest checkpoint in the folder (a killed run's when one got further) resumes: it is
  // whole, not only named so. One more simulated second from its step (dt 2 ms).
  std::string last;
  for (const auto& e : fs::directory_iterator(out / "checkpoints"))
    if (e.path().extension() == ".txt") last = std::max(last, e.path().string());
  ASSERT_FALSE(last.empty());
  const long step = std::stol(fs::path(last).stem().string().substr(5));
  const ExecResult resumed = Exec(
      "run " + scenario + " --out " + (dir_ / "resumed").string() + " --quiet --resume " + last +
          " --set simulation.duration=" + std::to_string(static_cast<double>(step) * 0.002 + 1.0),
      dir_);
  EXPECT_EQ(resumed.status, 0) << resumed.err;
}

TEST_F(ScenarioCli, RunsAreByteIdentical) {
  const fs::path sc = Write("good.yaml", kGood);
  ASSERT_EQ(
      Exec("run " + sc.string() + " --out " + (dir_ / "a").string() + " --quiet", dir_).status, 0);
  ASSERT_EQ(
      Exec("run " + sc.string() + " --out " + (dir_ / "b").string() + " --quiet", dir_).status, 0);
  EXPECT_EQ(Slurp(dir_ / "a" / "trajectory.csv"), Slurp(dir_ / "b" / "trajectory.csv"));
}

// The implicit midpoint runs the shipped cruise (Taylor's water, the 25 cm fish) at 2 ms, four
// times the 0.5 ms of Tu's scheme.
TEST_F(ScenarioCli, ImplicitMidpointRunsTheCruiseAtTwoMilliseconds) {
  const std::string cruise = std::string(FISH_SOURCE_DIR) + "/config/scenarios/cruise.yaml";
  const ExecResult r = Exec("run " + cruise + " --out " + (dir_ / "m").string() +
                                " --quiet --set simulation.integrator=implicit-midpoint"
                                " --set simulation.dt=0.002 --set simulation.duration=2",
                            dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"integrator\": \"implicit-midpoint\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"complete\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"steps\": 1000"), std::string::npos) << r.out;
}

TEST_F(ScenarioCli, SetOverridesAValueAndNodesAddsColumns) {
  const fs::path sc = Write("good.yaml", kGood);
  const ExecResult r =
      Exec("run " + sc.string() + " --out " + (dir_ / "o").string() +
               " --quiet --nodes --set simulation.integrator=symplectic --set schedule.1.angle=30",
           dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"integrator\": \"symplectic\""), std::string::npos);
  EXPECT_NE(r.out.find("\"commanded_deg\": 30.0"), std::string::npos);
  const std::string csv = Slurp(dir_ / "o" / "trajectory.csv");
  EXPECT_NE(csv.find(",n22_z"), std::string::npos);
}

// A step that blows up: caught at that step, exit 3, a message with the time, the step and the
// node or unit, and a hint with this run's dt and the stable-dt command for the fish; the rows up
// to that step kept whole, the summary incomplete at that step.
TEST_F(ScenarioCli, DivergingRunExitsThreeAndKeepsItsRows) {
  const fs::path sc = Write("good.yaml", kGood);
  const ExecResult r = Exec("run " + sc.string() + " --out " + (dir_ / "o").string() +
                                " --quiet --set simulation.dt=0.02 --set output.every=1",
                            dir_);
  EXPECT_EQ(r.status, 3) << r.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      r.err, m,
      std::regex(
          "simulation diverged: step ([0-9]+) \\(t = ([0-9.e-]+) s\\): .*(node|unit) [0-9]+")))
      << r.err;
  const long step = std::stol(m[1].str());
  const double t = std::stod(m[2].str());
  EXPECT_NEAR(t, static_cast<double>(step) * 0.02, 1e-12);
  EXPECT_NE(r.err.find("hint: this run's dt is 0.02 s; try --set simulation.dt=0.005, or measure "
                       "the stable dt range of this body with `fishsim stable-dt --fish " +
                       std::string(FISH_SOURCE_DIR) + "/config/fish/tu.yaml`"),
            std::string::npos)
      << r.err;
  const std::string summary = Slurp(dir_ / "o" / "summary.json");
  EXPECT_NE(summary.find("\"complete\": false"), std::string::npos);
  EXPECT_NE(summary.find("\"steps\": " + std::to_string(step) + ","), std::string::npos) << summary;
  // Every step's row up to the failed step's start, whole; none after.
  const std::string csv = Slurp(dir_ / "o" / "trajectory.csv");
  std::string why;
  EXPECT_TRUE(CsvIsWhole(csv, &why)) << why;
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), step + 2) << csv;  // header, steps 0..step
  const std::string last = csv.substr(csv.rfind('\n', csv.size() - 2) + 1);
  EXPECT_NEAR(std::stod(last.substr(0, last.find(','))), t, 1e-12) << last;
}

// A body turned inside out (a C-start too short and strong for the peduncle, which folds ring 5
// through ring 4): exit 3, the ring named, and a hint that names the drive rather than dt,
// which does not help there.
TEST_F(ScenarioCli, ABodyTurnedInsideOutExitsThreeAndHintsAtTheDrive) {
  const ExecResult r = Exec("run " + std::string(FISH_SOURCE_DIR) +
                                "/config/scenarios/cstart.yaml --out " + (dir_ / "o").string() +
                                " --quiet --set controller.cstart_stage1_s=0.05"
                                " --set controller.cstart_stage2_s=0.06"
                                " --set controller.cstart_return_fraction=1",
                            dir_);
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("the body turned inside out: ring 5 crossed the plane of ring 4"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("hint: the muscles bent the body further than its mesh folds, which no "
                       "time step fixes; lower the drive"),
            std::string::npos)
      << r.err;
  EXPECT_NE(Slurp(dir_ / "o" / "summary.json").find("\"complete\": false"), std::string::npos);
}

// Each malformed scenario: exit 2, "FILE:LINE:" (or the --set text) in the message, nothing
// written.
struct BadCase {
  const char* name;
  std::string text;    // replaces lines of kGood by line number (1-based) when line > 0
  int line;            // the line the message must name; 0 = not a file position
  const char* expect;  // a part of the message
  std::string extra_args = "";
};

std::string ReplaceLine(int line, const std::string& with) {
  std::istringstream in(kGood);
  std::string out, l;
  for (int k = 1; std::getline(in, l); ++k) out += (k == line ? with : l) + "\n";
  return out;
}

class MalformedScenario : public ScenarioCli, public ::testing::WithParamInterface<BadCase> {};

TEST_P(MalformedScenario, ExitsTwoNamesTheLineAndWritesNothing) {
  const BadCase& c = GetParam();
  const fs::path sc = Write("bad.yaml", c.text);
  const fs::path out = dir_ / "out";
  const ExecResult r =
      Exec("run " + sc.string() + " --out " + out.string() + " --quiet " + c.extra_args, dir_);
  EXPECT_EQ(r.status, 2) << r.err;
  if (c.line > 0) {
    EXPECT_NE(r.err.find("bad.yaml:" + std::to_string(c.line) + ":"), std::string::npos) << r.err;
  }
  EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << "one message: " << r.err;
  EXPECT_FALSE(fs::exists(out)) << "nothing may be written";
  EXPECT_TRUE(r.out.empty());
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedScenario,
    ::testing::Values(
        BadCase{"UnknownTopLevelKey", ReplaceLine(4, "controler: {phase_lag_deg: 90}"), 4,
                "did you mean 'controller'"},
        BadCase{"UnknownNestedKey", ReplaceLine(3, "water: {viscocity: 1.0}"), 3,
                "unknown key 'viscocity' in water (did you mean 'viscosity'?)"},
        BadCase{"DuplicateKey", ReplaceLine(3, "water: {viscosity: 1.0, viscosity: 2.0}"), 3,
                "duplicate key 'viscosity'"},
        BadCase{"WrongTypeNumber", ReplaceLine(2, "simulation: {dt: fast, duration: 2}"), 2,
                "simulation.dt (s) must be a number"},
        BadCase{"NegativeDt", ReplaceLine(2, "simulation: {dt: -0.01, duration: 2}"), 2,
                "simulation.dt (s) must be in (0"},
        BadCase{"NaNDt", ReplaceLine(2, "simulation: {dt: .nan, duration: 2}"), 2,
                "must be finite"},
        BadCase{"InfiniteDuration", ReplaceLine(2, "simulation: {dt: 0.002, duration: .inf}"), 2,
                "must be finite"},
        BadCase{"MissingDuration", ReplaceLine(2, "simulation: {dt: 0.002}"), 2,
                "missing required key 'duration'"},
        BadCase{"UnknownIntegrator",
                ReplaceLine(2, "simulation: {dt: 0.002, duration: 2, integrator: rk4}"), 2,
                "simulation.integrator must be one of semi-implicit, symplectic, "
                "implicit-midpoint"},
        BadCase{"UnknownAddedMassSolver",
                ReplaceLine(2, "simulation: {dt: 0.002, duration: 2, added_mass_solver: dense}"), 2,
                "simulation.added_mass_solver must be one of woodbury, block-band"},
        BadCase{"ScheduleGoesBack",
                ReplaceLine(7, "  - {at: -1, action: turn, direction: left, angle: 45}"), 7,
                "must be in [0"},
        BadCase{"ScheduleBackwards", ReplaceLine(6, "  - {at: 1.5, action: swim, speed: 0.6}"), 7,
                "goes back in time"},
        BadCase{"UnknownAction", ReplaceLine(6, "  - {at: 0, action: dive}"), 6,
                "must be one of swim, turn, glide"},
        BadCase{"TurnWithoutDirection", ReplaceLine(7, "  - {at: 1, action: turn, angle: 45}"), 7,
                "missing required key 'direction'"},
        BadCase{"TurnAngleZero",
                ReplaceLine(7, "  - {at: 1, action: turn, direction: left, angle: 0}"), 7,
                "angle (degrees) must be in (0, 360]"},
        BadCase{"SpeedTooHigh", ReplaceLine(6, "  - {at: 0, action: swim, speed: 1.5}"), 6,
                "speed must be in [0, 1]"},
        BadCase{"KeyOfAnotherAction", ReplaceLine(6, "  - {at: 0, action: glide, speed: 0.5}"), 6,
                "unknown key 'speed'"},
        BadCase{"MissingFishFile", ReplaceLine(1, "fish: nowhere/fish.yaml"), 1,
                "fish file 'nowhere/fish.yaml' not found"},
        BadCase{"SyntaxError", ReplaceLine(3, "water: {viscosity: 1.0, current: [0, 0, 0}"), 3,
                "YAML syntax error"},
        BadCase{"OutputEveryZero", ReplaceLine(8, "output: {every: 0}"), 8,
                "output.every must be in [1"},
        BadCase{"CurrentWrongLength", ReplaceLine(3, "water: {current: [0, 0]}"), 3,
                "must have 3 entries"},
        BadCase{"SwimMapNotIncreasing",
                ReplaceLine(4, "controller: {swim_map: [[0, 1, 0], [0, 2, 1]]}"), 4,
                "larger than the previous"},
        BadCase{"SpeedHoldWithoutTargets", ReplaceLine(4, "controller: {speed_hold_gain: 0.5}"), 4,
                "controller.speed_hold_gain > 0 needs controller.speed_targets"},
        BadCase{"SpeedTargetsNotFromZero",
                ReplaceLine(4, "controller: {speed_targets: [[0.2, 0.3], [1, 3]]}"), 4,
                "controller.speed_targets must run from speed 0 to speed 1"},
        BadCase{"TurnBendTooLarge", ReplaceLine(4, "controller: {turn_bend: 1.5}"), 4,
                "controller.turn_bend must be in [0, 1]"},
        BadCase{"TurnTailBiasNegative", ReplaceLine(4, "controller: {turn_tail_bias: -0.1}"), 4,
                "controller.turn_tail_bias must be in [0, 1]"},
        BadCase{"TurnTailSwingTooLarge", ReplaceLine(4, "controller: {turn_tail_swing: 5}"), 4,
                "controller.turn_tail_swing must be in [0, 4]"},
        BadCase{"FinAngleTooLarge",
                ReplaceLine(4, "controller: {}\nfins: {enabled: true, max_angle_deg: 50}"), 5,
                "fins.max_angle_deg (degrees) must be in [0, 45]"},
        BadCase{"FinUnknownKey", ReplaceLine(4, "controller: {}\nfins: {enable: true}"), 5,
                "enabled"},
        BadCase{"FinEnabledNotABool", ReplaceLine(4, "controller: {}\nfins: {enabled: 3}"), 5,
                "fins.enabled"},
        BadCase{"FinCoefficientNegative", ReplaceLine(4, "controller: {}\nfins: {coefficient: -1}"),
                5, "fins.coefficient (mass / (length^2 s)) must be in [0"},
        BadCase{"SwimMapPointOfFiveEntries",
                ReplaceLine(4, "controller: {swim_map: [[0, 1, 0, 40, 1], [1, 2, 1]]}"), 4,
                "controller.swim_map[0] must be [speed, frequency_hz, depth] or [speed, "
                "frequency_hz, depth, phase_lag_deg] (got 5 entries)"},
        BadCase{"SwimMapLagOutOfRange",
                ReplaceLine(4, "controller: {swim_map: [[0, 1, 0], [1, 2, 1, 400]]}"), 4,
                "controller.swim_map[1] phase_lag_deg must be in [-360, 360]"},
        BadCase{"SwimMapNotCovering",
                ReplaceLine(4, "controller: {swim_map: [[0, 1, 0], [0.5, 2, 1]]}"), 4,
                "from speed 0 to speed 1"},
        BadCase{"ScheduleNotAList",
                "fish: FISH\nsimulation: {dt: 0.002, duration: 2}\nwater: {}\ncontroller: {}\n"
                "schedule: now\noutput: {every: 10}\n",
                5, "schedule must be a list"},
        BadCase{"MissingSection", ReplaceLine(8, ""), 1, "missing required key 'output'"},
        BadCase{"NegativeViscosity", ReplaceLine(3, "water: {viscosity: -1}"), 3,
                "water.viscosity must be in [0"},
        BadCase{"NotAMapping", "- 1\n- 2\n", 1, "a scenario must be a mapping"},
        BadCase{"SetIndexPastEnd", kGood, 0, "--set schedule.5.angle=30: index 5 is past the end",
                "--set schedule.5.angle=30"},
        BadCase{"SetBadValue", kGood, 0,
                "--set schedule.0.speed=fast: schedule[0].speed must be a number",
                "--set schedule.0.speed=fast"},
        // Many fish (issue 10): a school too large to allocate, one that cannot be laid out,
        // a misspelt key, a swimmer's missing fish file.
        BadCase{"AbsurdSchool", ReplaceLine(8, "output: {}\nschool: {count: 1e9, size: [9, 9, 9]}"),
                9, "school.count must be in [1, 100000] (got 1e9)"},
        BadCase{"SchoolThatDoesNotFit",
                ReplaceLine(8, "output: {}\nschool: {count: 3, size: [1, 1, 1]}"), 9,
                "school: cannot place fish 2 of 3 without overlap"},
        BadCase{"MisspeltSchoolKey",
                ReplaceLine(8, "output: {}\nschool: {count: 3, sise: [1, 1, 1]}"), 9,
                "did you mean 'size'?"},
        BadCase{"SwimmerFishFileMissing",
                ReplaceLine(8, "output: {}\nswimmers: [{fish: nowhere.yaml}]"), 9,
                "fish file 'nowhere.yaml' not found"},
        // A quoted number is a string; a key missing its unit suffix gets the suffixed name.
        BadCase{"QuotedNumber", ReplaceLine(2, "simulation: {dt: 0.002, duration: \"2\"}"), 2,
                "must be a number, not the quoted string \"2\""},
        BadCase{"QuotedInteger", ReplaceLine(8, "output: {every: '10'}"), 8,
                "must be an integer, not the quoted string \"10\""},
        BadCase{"SetKeyWithoutItsUnit", kGood, 0,
                "--set controller.phase_lag=90: unknown key 'phase_lag' in controller (did you "
                "mean 'phase_lag_deg'?)",
                "--set controller.phase_lag=90"},
        BadCase{"SetIntoFishFile", kGood, 0,
                "--set fish.classes.cross.stiffness=-5: classes.cross.stiffness must be in [0",
                "--set fish.classes.cross.stiffness=-5"}),
    [](const ::testing::TestParamInfo<BadCase>& param_info) {
      return std::string(param_info.param.name);
    });

TEST_F(ScenarioCli, CompareExitStatuses) {
  auto write = [&](const char* name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return (dir_ / name).string();
  };
  const std::string e = write("e.csv", "t,x,action\n0,1.0,swim\n0.5,2.0,turn\n");
  const std::string same = write("same.csv", "t,x,action\n0,1.0,swim\n0.5,2.0000000001,turn\n");
  const std::string off = write("off.csv", "t,x,action\n0,1.0,swim\n0.5,2.001,turn\n");
  const std::string text = write("text.csv", "t,x,action\n0,1.0,swim\n0.5,2.0,glide\n");
  const std::string header = write("header.csv", "t,y,action\n0,1.0,swim\n0.5,2.0,turn\n");
  const std::string rows = write("rows.csv", "t,x,action\n0,1.0,swim\n");
  const std::string nan = write("nan.csv", "t,x,action\n0,1.0,swim\n0.5,abc,turn\n");
  const std::string ragged = write("ragged.csv", "t,x,action\n0,1.0\n0.5,2.0,turn\n");
  EXPECT_EQ(Exec("compare " + e + " " + same, dir_).status, 0);
  const ExecResult r = Exec("compare " + e + " " + off, dir_);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(
      r.out.find("first divergence at t = 0.5 (row 3), column 'x': expected 2.0, actual 2.001"),
      std::string::npos)
      << r.out;
  EXPECT_EQ(Exec("compare " + e + " " + off + " --rtol 1e-2", dir_).status, 0);
  EXPECT_EQ(Exec("compare " + e + " " + off + " --columns t,action", dir_).status, 0);
  EXPECT_EQ(Exec("compare " + e + " " + text, dir_).status, 1);
  // The first divergence is the earliest row, whatever column it is in.
  const std::string two = write("two.csv", "t,x,y\n0,1,1\n1,1,1\n2,1,1\n");
  const std::string both = write("both.csv", "t,x,y\n0,1,1\n1,1,5\n2,5,5\n");
  EXPECT_NE(Exec("compare " + two + " " + both, dir_).out.find("at t = 1 (row 3), column 'y'"),
            std::string::npos);
  // CRLF line endings compare like LF ones.
  const std::string crlf = write("crlf.csv", "t,x,action\r\n0,1.0,swim\r\n0.5,2.0,turn\r\n");
  EXPECT_EQ(Exec("compare " + e + " " + crlf, dir_).status, 0);
  for (const std::string& bad : {header, rows, nan, ragged, (dir_ / "missing.csv").string()}) {
    const ExecResult b = Exec("compare " + e + " " + bad, dir_);
    EXPECT_EQ(b.status, 2) << bad;
    EXPECT_EQ(std::count(b.err.begin(), b.err.end(), '\n'), 1) << b.err;
  }
  EXPECT_NE(
      Exec("compare " + e + " " + nan, dir_).err.find("nan.csv:3: column 'x' is not a number"),
      std::string::npos);
  // --ignore-extra-columns: matched by name, the actual file's extra column skipped; a missing
  // expected column still cannot be compared.
  const std::string extra =
      write("extra.csv", "t,h,x,action\n0,9,1.0,swim\n0.5,9,2.0000000001,turn\n");
  const std::string extra_off =
      write("extra_off.csv", "t,h,x,action\n0,9,1.0,swim\n0.5,9,2.001,turn\n");
  EXPECT_EQ(Exec("compare " + e + " " + extra, dir_).status, 2);
  EXPECT_EQ(Exec("compare " + e + " " + extra + " --ignore-extra-columns", dir_).status, 0);
  EXPECT_EQ(Exec("compare " + e + " " + extra_off + " --ignore-extra-columns", dir_).status, 1);
  EXPECT_EQ(Exec("compare " + e + " " + header + " --ignore-extra-columns", dir_).status, 2);
}

TEST_F(ScenarioCli, ResumeFromACheckpointIsBitIdentical) {
  const std::string sc = std::string(FISH_SOURCE_DIR) + "/config/scenarios/tu_zigzag.yaml";
  const fs::path full = dir_ / "full", resumed = dir_ / "resumed";
  ASSERT_EQ(Exec("run " + sc + " --quiet --checkpoint-every 5 --out " + full.string(), dir_).status,
            0);
  // Checkpoints every 5 s, named so that they sort in time order.
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(full / "checkpoints"))
    names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  ASSERT_EQ(names.size(), 7u);
  EXPECT_EQ(names.front(), "ckpt_000000002500.txt");
  EXPECT_EQ(names.back(), "ckpt_000000017500.txt");
  // Resume at 15 s, in the middle of the second turn (it starts at 14 s).
  const ExecResult r =
      Exec("run " + sc + " --quiet --resume " + (full / "checkpoints" / names[2]).string() +
               " --out " + resumed.string(),
           dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string a = Slurp(full / "trajectory.csv"), b = Slurp(resumed / "trajectory.csv");
  EXPECT_EQ(RowsFrom(a, 15.0), b);
  EXPECT_GT(std::count(b.begin(), b.end(), '\n'), 1000);
  const std::string sa = Slurp(full / "summary.json"), sb = Slurp(resumed / "summary.json");
  EXPECT_EQ(Field(sa, "state_hash"), Field(sb, "state_hash"));
  EXPECT_FALSE(Field(sa, "state_hash").empty());
}

TEST_F(ScenarioCli, ResumeWithTheSpeedHoldIsBitIdentical) {
  // The speed hold's filtered speed is part of the controller's state: resumed at 2 s, while
  // the fish is still accelerating, the run goes on exactly as it would have.
  const std::string sc = std::string(FISH_SOURCE_DIR) + "/config/scenarios/cruise.yaml";
  const std::string set = " --quiet --set simulation.duration=3 --set output.every=4";
  const fs::path full = dir_ / "full", resumed = dir_ / "resumed";
  ASSERT_EQ(Exec("run " + sc + set + " --checkpoint-every 2 --out " + full.string(), dir_).status,
            0);
  const fs::path ckpt = full / "checkpoints" / "ckpt_000000000250.txt";  // 2 s at 8 ms
  ASSERT_TRUE(fs::exists(ckpt));
  const ExecResult r =
      Exec("run " + sc + set + " --resume " + ckpt.string() + " --out " + resumed.string(), dir_);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(RowsFrom(Slurp(full / "trajectory.csv"), 2.0), Slurp(resumed / "trajectory.csv"));
  const std::string sa = Slurp(full / "summary.json"), sb = Slurp(resumed / "summary.json");
  EXPECT_EQ(Field(sa, "state_hash"), Field(sb, "state_hash"));
}

TEST_F(ScenarioCli, BadCheckpointsAreRefused) {
  const std::string sc = std::string(FISH_SOURCE_DIR) + "/config/scenarios/tu_cruise.yaml";
  const fs::path full = dir_ / "full";
  ASSERT_EQ(
      Exec("run " + sc + " --quiet --checkpoint-every 10 --out " + full.string(), dir_).status, 0);
  const fs::path ckpt = full / "checkpoints" / "ckpt_000000005000.txt";
  const std::string good = Slurp(ckpt);
  auto refused = [&](const std::string& text, const std::string& args, const std::string& why) {
    std::ofstream(dir_ / "bad.txt") << text;
    const ExecResult r = Exec("run " + sc + " --quiet --resume " + (dir_ / "bad.txt").string() +
                                  " --out " + (dir_ / "out").string() + " " + args,
                              dir_);
    EXPECT_EQ(r.status, 2) << why;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "out")) << why;
  };
  // Another model: the fingerprint differs.
  refused(good, "--set fish.classes.cross.stiffness=39", "made for another model or scenario");
  refused(good, "--set water.viscosity=0.2", "made for another model or scenario");
  // Corrupted: one digit changed.
  std::string corrupt = good;
  corrupt[corrupt.find("positions") + 14] ^= 1;
  refused(corrupt, "", "checksum mismatch");
  // Truncated.
  refused(good.substr(0, good.size() / 2), "", "truncated");
  // Not a checkpoint at all.
  refused("hello\n", "", "truncated");
  // A checkpoint at or past the scenario's end is refused.
  {
    const ExecResult r = Exec("run " + sc + " --quiet --resume " + ckpt.string() +
                                  " --set simulation.duration=5 --out " + (dir_ / "short").string(),
                              dir_);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("not before the scenario's end"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir_ / "short"));
  }
  // A longer run may resume from it (duration and output are not part of the fingerprint).
  EXPECT_EQ(Exec("run " + sc + " --quiet --resume " + ckpt.string() +
                     " --set simulation.duration=25 --out " + (dir_ / "longer").string(),
                 dir_)
                .status,
            0);
}

TEST_F(ScenarioCli, BadFishFileIsReportedAtItsOwnLine) {
  std::string fish = Slurp(std::string(FISH_SOURCE_DIR) + "/config/fish/tu.yaml");
  const size_t at = fish.find("  - [0, 0, 0, 1.1]");
  ASSERT_NE(at, std::string::npos);
  fish.replace(at, 18, "  - [0, 0, 0, -1.1]");
  const int line =
      static_cast<int>(std::count(fish.begin(), fish.begin() + static_cast<long>(at), '\n')) + 1;
  std::ofstream(dir_ / "badfish.yaml") << fish;
  std::string sc = kGood;
  sc.replace(0, sc.find('\n'), "fish: badfish.yaml");
  std::ofstream(dir_ / "sc.yaml") << sc;
  const ExecResult r =
      Exec("run " + (dir_ / "sc.yaml").string() + " --out " + (dir_ / "out").string(), dir_);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("badfish.yaml:" + std::to_string(line) + ":"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("mass must be in (0"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

}  // namespace
