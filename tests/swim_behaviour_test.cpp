// How the shipped fish swims under the shipped controllers: speed, heading, turns, glide and
// robustness over the whole command range (the world library's run loop on config/scenarios).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "fish/config/scenario.h"
#include "fish/sim/controller.h"
#include "fish/sim/metrics.h"
#include "fish/sim/step.h"
#include "fish/world/run.h"
#include "fish/world/world.h"

namespace {

namespace fs = std::filesystem;
const std::string kScenarios = std::string(FISH_SOURCE_DIR) + "/config/scenarios/";

// The output folder of the current test's runs (RunScenarioFile): one folder per test, since
// ctest runs the tests of this file in parallel processes.
fs::path CurrentRunDir() {
  return fs::path(::testing::TempDir()) /
         ("swim_behaviour_" + std::to_string(getpid()) + "_" +
          ::testing::UnitTest::GetInstance()->current_test_info()->name());
}

nlohmann::ordered_json RunScenarioFile(const std::string& scenario,
                                       const std::vector<std::string>& sets) {
  auto sc = fish::config::LoadScenarioFile(kScenarios + scenario, sets);
  EXPECT_TRUE(sc.ok()) << (sc.ok() ? "" : sc.error().message);
  fish::world::RunOptions opt;
  opt.out_dir = CurrentRunDir().string();
  return fish::world::RunScenario(sc.value(), opt).value().summary;
}

TEST(SwimBehaviour, SpeedRisesStrictlyWithTheCommand) {
  double prev = 0;
  for (int k = 1; k <= 10; ++k) {
    const double cmd = 0.1 * k;
    const auto s = RunScenarioFile("tu_cruise.yaml", {"schedule.0.speed=" + std::to_string(cmd)});
    ASSERT_TRUE(s["complete"].get<bool>());
    const double u = s["mean_speed_bl_per_s"].get<double>();
    EXPECT_GT(u, prev) << "speed command " << cmd;
    prev = u;
  }
}

TEST(SwimBehaviour, NoAcceptedSpeedCommandTearsTheBody) {
  for (int k = 0; k <= 20; ++k) {
    const auto s =
        RunScenarioFile("tu_sprint.yaml", {"schedule.0.speed=" + std::to_string(0.05 * k)});
    EXPECT_TRUE(s["complete"].get<bool>()) << 0.05 * k << ": " << s.value("failure", "");
  }
}

TEST(SwimBehaviour, TheTailBeatsAtTheDriveFrequency) {
  // The default swim map: 1.2 Hz at speed 0 to 2.0 Hz at speed 1, linearly.
  for (double cmd : {0.3, 0.6, 1.0}) {
    const auto s = RunScenarioFile("tu_cruise.yaml", {"schedule.0.speed=" + std::to_string(cmd)});
    EXPECT_NEAR(s["tail_beat_frequency_hz"].get<double>(), 1.2 + 0.8 * cmd, 0.01) << cmd;
  }
}

TEST(SwimBehaviour, CruiseAndSprintHoldTheirHeading) {
  for (const char* sc : {"tu_cruise.yaml", "tu_sprint.yaml"}) {
    const auto s = RunScenarioFile(sc, {});
    EXPECT_LT(std::abs(s["heading_change_deg"].get<double>()), 2.0) << sc;
  }
}

TEST(SwimBehaviour, TurnsReachTheCommandedAngleBothWays) {
  for (const char* side : {"left", "right"}) {
    for (double angle : {15.0, 30.0, 60.0, 90.0, 135.0, 180.0}) {
      const auto s =
          RunScenarioFile("tu_turn_left.yaml",
                          {"schedule.1.direction=" + std::string(side),
                           "schedule.1.angle=" + std::to_string(angle), "simulation.duration=40"});
      ASSERT_TRUE(s["complete"].get<bool>());
      const auto& turn = s["turns"][0];
      const double sign = std::string(side) == "left" ? 1.0 : -1.0;
      EXPECT_EQ(turn["commanded_deg"].get<double>(), sign * angle);
      EXPECT_NEAR(turn["achieved_deg"].get<double>(), sign * angle, 10.0) << side << " " << angle;
      EXPECT_FALSE(turn["timed_out"].get<bool>());
    }
  }
}

// Issue 11: a straight run has no turn radius (lighthill_cruise.yaml's path, curved by the body's
// sway, read 24.95 body lengths), a turning one has the radius of its turn.
TEST(SwimBehaviour, StraightRunsHaveNoTurnRadiusAndTurnsHaveOne) {
  for (const char* sc : {"lighthill_cruise.yaml", "tu_cruise.yaml", "tu_sprint.yaml"}) {
    const auto s = RunScenarioFile(sc, {});
    ASSERT_TRUE(s["complete"].get<bool>()) << sc;
    EXPECT_TRUE(s["min_turn_radius_bl"].is_null()) << sc << ": " << s["min_turn_radius_bl"];
  }
  const auto s = RunScenarioFile("tu_turn_left.yaml", {});
  ASSERT_TRUE(s["min_turn_radius_bl"].is_number());
  EXPECT_LT(s["min_turn_radius_bl"].get<double>(), 5.0);
}

TEST(SwimBehaviour, MirroredTurnsGiveMirroredHeadings) {
  const auto l = RunScenarioFile("tu_turn_left.yaml", {});
  const auto r = RunScenarioFile("tu_turn_right.yaml", {});
  EXPECT_NEAR(l["heading_change_deg"].get<double>(), -r["heading_change_deg"].get<double>(), 1.0);
  EXPECT_GT(l["heading_change_deg"].get<double>(), 80.0);
}

TEST(SwimBehaviour, GlidingFishCoastsAndSlows) {
  const auto s = RunScenarioFile("tu_glide.yaml", {});
  ASSERT_TRUE(s["complete"].get<bool>());
  const double cruising = s["mean_speed_bl_per_s"].get<double>();
  const double final_speed = s["final_speed_bl_per_s"].get<double>();
  EXPECT_GT(cruising, 0.2);
  // Tu's quadratic face drag at mu = 0.1 slows it gently: about a third in 10 s.
  EXPECT_LT(final_speed, 0.75 * cruising);
  EXPECT_GT(s["distance_bl"].get<double>(), 10 * cruising * 0.9);  // it coasted on
}

// Issue 6's biology targets under Lighthill's reactive water
// (config/scenarios/lighthill_cruise.yaml, its 20 s run: figures over the settled second half):
// over commands 0.3-1.0 (1-3 Hz) Strouhal 0.2-0.4, stride 0.4-0.8 body lengths per beat, tail
// amplitude 0.1-0.3 body lengths peak to peak, speed rising strictly, and the tail beating at the
// drive frequency (no self-excitation).
TEST(SwimBehaviour, LighthillCruiseMeetsTheBiologyTargets) {
  // The scenario's swim map: 1.0 Hz at command 0.3 to 3.0 Hz at 1.0, linearly.
  double prev = 0;
  for (double cmd : {0.3, 0.5, 0.7, 0.85, 1.0}) {
    const auto s =
        RunScenarioFile("lighthill_cruise.yaml", {"schedule.0.speed=" + std::to_string(cmd)});
    ASSERT_TRUE(s["complete"].get<bool>()) << cmd << ": " << s.value("failure", "");
    const double hz = 1.0 + (cmd - 0.3) / 0.7 * 2.0;
    EXPECT_NEAR(s["tail_beat_frequency_hz"].get<double>(), hz, 0.01 * hz) << cmd;
    const double st = s["strouhal"].get<double>();
    const double stride = s["stride_length_bl"].get<double>();
    const double amplitude = s["tail_beat_amplitude_bl"].get<double>();
    EXPECT_GE(st, 0.2) << cmd;
    EXPECT_LE(st, 0.4) << cmd;
    EXPECT_GE(stride, 0.4) << cmd;
    EXPECT_LE(stride, 0.8) << cmd;
    EXPECT_GE(amplitude, 0.1) << cmd;
    EXPECT_LE(amplitude, 0.3) << cmd;
    const double u = s["mean_speed_bl_per_s"].get<double>();
    EXPECT_GT(u, prev) << "speed command " << cmd;
    prev = u;
    EXPECT_LT(std::abs(s["heading_change_deg"].get<double>()), 2.0) << cmd;
  }
}

// Tail beats in [t0, t1] counted independently of the world's meters, from trajectory.csv's
// tail_offset_bl: the peaks of the sampled offset that lie in [t0, t1], each confirmed once the
// offset has fallen by `drop` body lengths from it (and a trough once it has risen by as much
// from it), the classic peak detection with a fixed threshold.
int PeaksOfTheTailOffset(const fs::path& dir, double t0, double t1, double drop = 0.01) {
  std::ifstream in(dir / "trajectory.csv");
  std::string line;
  std::getline(in, line);
  int t_col = -1, tail_col = -1, col = 0;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ','); ++col) {
    if (name == "t") t_col = col;
    if (name == "tail_offset_bl") tail_col = col;
  }
  EXPECT_GE(std::min(t_col, tail_col), 0) << line;
  int peaks = 0;
  bool seeking_peak = true;
  double hi = -1e9, lo = 1e9, hi_t = 0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    double t = 0, x = 0;
    for (int k = 0; std::getline(row, cell, ','); ++k) {
      if (k == t_col) t = std::stod(cell);
      if (k == tail_col) x = std::stod(cell);
    }
    if (t > t1 + 1.0) break;  // a peak just before t1 is confirmed after it
    if (seeking_peak) {
      if (x > hi) {
        hi = x;
        hi_t = t;
      }
      if (x < hi - drop) {
        peaks += hi_t >= t0 && hi_t <= t1;
        seeking_peak = false;
        lo = x;
      }
    } else {
      lo = std::min(lo, x);
      if (x > lo + drop) {
        seeking_peak = true;
        hi = x;
      }
    }
  }
  return peaks;
}

// Issue 6's turn target under Lighthill's reactive water
// (config/scenarios/lighthill_turn_left.yaml: cruise at 0.6, the turn at 8 s, 18 s): 15 to 180
// degrees both ways within 10 degrees, released within the tolerance and settled within 10
// degrees. Issue 6 also asked for 180 degrees in at most 8 tail beats; the quick 5 Hz turn that
// met it by duration x cruise frequency was a sprint balanced on a knife's edge, and the 3 Hz
// turn now shipped takes 14-17 beats (docs/gait.md, Lighthill turns). The beats counted during
// the turn (issue 11) are checked against an independent count of the tail offset's peaks in
// the trajectory.
TEST(SwimBehaviour, LighthillTurnsAreAccurateBothWays) {
  for (const char* side : {"left", "right"}) {
    for (double angle : {15.0, 45.0, 90.0, 180.0}) {
      const auto s = RunScenarioFile("lighthill_turn_left.yaml",
                                     {"schedule.1.direction=" + std::string(side),
                                      "schedule.1.angle=" + std::to_string(angle)});
      ASSERT_TRUE(s["complete"].get<bool>()) << side << " " << angle;
      const auto& turn = s["turns"][0];
      const double sign = std::string(side) == "left" ? 1.0 : -1.0;
      EXPECT_EQ(turn["commanded_deg"].get<double>(), sign * angle);
      EXPECT_NEAR(turn["achieved_deg"].get<double>(), sign * angle, 10.0) << side << " " << angle;
      EXPECT_NEAR(turn["settled_deg"].get<double>(), sign * angle, 10.0) << side << " " << angle;
      EXPECT_FALSE(turn["timed_out"].get<bool>());
      EXPECT_FALSE(turn["interrupted"].get<bool>());
      // The beats counted during the turn agree with the peaks of the tail offset in it, within
      // a beat at either end: the peaks are whole events inside the turn, the beats a continuous
      // count whose first and last beat the turn cuts (the tail's last cruise peak, just after
      // the turn begins, is a peak of the turn and mostly a beat before it).
      const double t0 = turn["start_s"].get<double>();
      const double beats = turn["tail_beats"].get<double>();
      const int peaks =
          PeaksOfTheTailOffset(CurrentRunDir(), t0, t0 + turn["duration_s"].get<double>());
      EXPECT_NEAR(beats, peaks, 2.0) << side << " " << angle;
      EXPECT_GT(beats, 0.0) << side << " " << angle;
      std::printf("turn %s %g: %.3f s, %.2f tail beats, %d peaks, achieved %.2f, settled %.2f\n",
                  side, angle, turn["duration_s"].get<double>(), beats, peaks,
                  turn["achieved_deg"].get<double>(), turn["settled_deg"].get<double>());
    }
  }
}

// The same at the top cruise command (1.0, 3 Hz): 180 degrees within 10, the cruise beat kept
// at 3 Hz and the turn's tail beats counted right (docs/gait.md, Lighthill turns).
TEST(SwimBehaviour, LighthillTurnsAreAccurateAtTheTopCommand) {
  for (const char* side : {"left", "right"}) {
    const auto s =
        RunScenarioFile("lighthill_turn_left.yaml",
                        {"schedule.0.speed=1.0", "schedule.1.direction=" + std::string(side)});
    ASSERT_TRUE(s["complete"].get<bool>()) << side;
    const auto& turn = s["turns"][0];
    const double sign = std::string(side) == "left" ? 1.0 : -1.0;
    EXPECT_NEAR(turn["achieved_deg"].get<double>(), sign * 180.0, 10.0) << side;
    EXPECT_FALSE(turn["timed_out"].get<bool>());
    EXPECT_NEAR(s["tail_beat_frequency_hz"].get<double>(), 3.0, 0.03) << side;
    const double t0 = turn["start_s"].get<double>();
    const double beats = turn["tail_beats"].get<double>();
    const int peaks =
        PeaksOfTheTailOffset(CurrentRunDir(), t0, t0 + turn["duration_s"].get<double>());
    EXPECT_NEAR(beats, peaks, 1.0) << side;
    std::printf("turn %s at 1.0: %.3f s, %.2f tail beats, %d peaks\n", side,
                turn["duration_s"].get<double>(), beats, peaks);
  }
}

// Runs a scenario into a fresh folder under the test temp dir; its summary and the folder.
std::pair<nlohmann::ordered_json, std::string> RunIntoTempDir(const fish::config::ScenarioDef& sc,
                                                              const std::string& name) {
  fish::world::RunOptions opt;
  opt.out_dir =
      (fs::path(::testing::TempDir()) / ("swim_behaviour_" + std::to_string(getpid()) + "_" + name))
          .string();
  return {fish::world::RunScenario(sc, opt).value().summary, opt.out_dir};
}

// The largest |pitch| and |roll| (degrees) in trajectory.csv of a run in dir from time t0 on.
std::pair<double, double> MaxPitchRoll(const std::string& dir, double t0 = 0) {
  std::ifstream in(fs::path(dir) / "trajectory.csv");
  std::string line;
  std::getline(in, line);
  int t_col = -1, pitch_col = -1, roll_col = -1, col = 0;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ','); ++col) {
    if (name == "t") t_col = col;
    if (name == "pitch_deg") pitch_col = col;
    if (name == "roll_deg") roll_col = col;
  }
  EXPECT_GE(std::min({t_col, pitch_col, roll_col}), 0) << line;
  double pitch = 0, roll = 0;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    double t = 0, p = 0, r = 0;
    for (int k = 0; std::getline(row, cell, ','); ++k) {
      if (k == t_col) t = std::stod(cell);
      if (k == pitch_col) p = std::stod(cell);
      if (k == roll_col) r = std::stod(cell);
    }
    if (t < t0) continue;
    pitch = std::max(pitch, std::abs(p));
    roll = std::max(roll, std::abs(r));
  }
  return {pitch, roll};
}

// Without fins the lighthill fish pitches over from round-off (docs/decisions.md: e-folding
// 0.8 s at command 1, 68 degrees at 32 s); with the pectoral fins and the balance controller
// of docs/model.md section g it stays level and upright for 60 s.
TEST(SwimBehaviour, LighthillSprintWithFinsStaysLevelAndUprightFor60s) {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  auto sc = fish::config::LoadScenarioFile(kScenarios + "lighthill_sprint.yaml",
                                           {"simulation.duration=60"});
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  ASSERT_TRUE(sc.value().fins.enabled);
  const auto [s, out_dir] = RunIntoTempDir(sc.value(), name);
  ASSERT_TRUE(s["complete"].get<bool>()) << s.value("failure", "");
  const auto [pitch, roll] = MaxPitchRoll(out_dir);
  EXPECT_LT(pitch, 2.0);
  EXPECT_LT(roll, 2.0);
  EXPECT_LT(std::abs(s["heading_change_deg"].get<double>()), 2.0);
}

// The fish tilted at the start (rigidly rotated about its centre of mass, 10 degrees of roll
// and 5 of pitch), swimming at command `speed`: the largest |pitch| and |roll| (degrees) over
// [t_from, t_to] s, with the sprint scenario's fish, water and fins.
std::pair<double, double> RecoveryFromATilt(double speed, double t_from, double t_to,
                                            const std::vector<std::string>& sets = {}) {
  namespace sim = fish::sim;
  auto sc = fish::config::LoadScenarioFile(kScenarios + "lighthill_sprint.yaml", sets);
  EXPECT_TRUE(sc.ok()) << sc.error().message;
  fish::config::ScenarioDef def = sc.value();
  def.schedule = {{0.0, sim::Action::kSwim, speed}};
  fish::world::World world = fish::world::World::Create(def).value();
  // Fish 0 starts rigidly rotated about its centre of mass.
  const sim::FishModel& model = world.fish(0).model();
  sim::FishState state = world.fish(0).state();
  const sim::Vec3 com = sim::CenterOfMass(model, state);
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(5 * std::numbers::pi / 180, sim::Vec3::UnitZ()) *
                               Eigen::AngleAxisd(10 * std::numbers::pi / 180, sim::Vec3::UnitX()))
                                  .toRotationMatrix();
  for (int i = 0; i < model.num_nodes(); ++i)
    state.positions.row(i) = (com + rot * (model.rest_positions[i] - com)).transpose();
  world.fish(0).Reset(state);
  double pitch = 0, roll = 0;
  while (world.time() < t_to) {
    const fish::world::WorldStepStatus st = world.Step();
    EXPECT_TRUE(st.ok()) << st.status.Describe(model);
    if (!st.ok()) break;
    const sim::Attitude a =
        sim::ComputeAttitude(sim::ComputeBodyFrame(model, world.fish(0).state()));
    if (world.time() >= t_from) {
      pitch = std::max(pitch, std::abs(a.pitch) * 180 / std::numbers::pi);
      roll = std::max(roll, std::abs(a.roll) * 180 / std::numbers::pi);
    }
  }
  return {pitch, roll};
}

// A tilted fish (10 degrees of roll, 5 of pitch) rights itself with its fins at the slow end
// of the lighthill range (command 0.3, 1 Hz: the fins' lift grows with speed) and at full speed.
TEST(SwimBehaviour, LighthillFinsRightATiltedFish) {
  for (double speed : {0.3, 1.0}) {
    const auto [pitch, roll] = RecoveryFromATilt(speed, 5.0, 10.0);
    EXPECT_LT(pitch, 1.0) << speed;
    EXPECT_LT(roll, 1.0) << speed;
  }
}

// The same under Lighthill's water (lighthill_glide.yaml: 10 s at 0.6, then 10 s of coasting): the
// face drag at mu = 0.02 slows it by about a third, and the fins keep it level and on course.
TEST(SwimBehaviour, LighthillGlidingFishCoastsAndSlows) {
  const std::string name = "lighthill_glide";
  auto sc = fish::config::LoadScenarioFile(kScenarios + "lighthill_glide.yaml", {});
  ASSERT_TRUE(sc.ok()) << sc.error().message;
  const auto [s, out_dir] = RunIntoTempDir(sc.value(), name);
  ASSERT_TRUE(s["complete"].get<bool>());
  const double cruising = s["mean_speed_bl_per_s"].get<double>();
  const double final_speed = s["final_speed_bl_per_s"].get<double>();
  EXPECT_GT(cruising, 0.5);
  EXPECT_LT(final_speed, 0.85 * cruising);
  EXPECT_GT(final_speed, 0.3 * cruising);  // coasting, not stopped
  EXPECT_LT(std::abs(s["heading_change_deg"].get<double>()), 5.0);
  const auto [pitch, roll] = MaxPitchRoll(out_dir);
  EXPECT_LT(pitch, 1.0);
  EXPECT_LT(roll, 1.0);
}

}  // namespace
