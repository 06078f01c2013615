// How the shipped fish swims under the shipped controllers: speed, heading, turns, glide and
// robustness over the whole command range (tools/fishsim/scenario_run.cpp on config/scenarios).

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "fish/config/scenario.h"
#include "fishsim/scenario_run.h"

namespace {

namespace fs = std::filesystem;
const std::string kScenarios = std::string(FISH_SOURCE_DIR) + "/config/scenarios/";

nlohmann::ordered_json RunScenarioFile(const std::string& scenario,
                                       const std::vector<std::string>& sets) {
  auto sc = fish::config::LoadScenarioFile(kScenarios + scenario, sets);
  EXPECT_TRUE(sc.ok()) << (sc.ok() ? "" : sc.error().message);
  fishsim::ScenarioRunOptions opt;
  // One folder per test: ctest runs the tests of this file in parallel processes.
  opt.out_dir = (fs::path(::testing::TempDir()) /
                 ("swim_behaviour_" + std::to_string(getpid()) + "_" +
                  ::testing::UnitTest::GetInstance()->current_test_info()->name()))
                    .string();
  opt.quiet = true;
  return fishsim::RunScenario(sc.value(), opt).summary;
}

TEST(SwimBehaviour, SpeedRisesStrictlyWithTheCommand) {
  double prev = 0;
  for (int k = 1; k <= 10; ++k) {
    const double cmd = 0.1 * k;
    const auto s = RunScenarioFile("cruise.yaml", {"schedule.0.speed=" + std::to_string(cmd)});
    ASSERT_TRUE(s["complete"].get<bool>());
    const double u = s["mean_speed_bl_per_s"].get<double>();
    EXPECT_GT(u, prev) << "speed command " << cmd;
    prev = u;
  }
}

TEST(SwimBehaviour, NoAcceptedSpeedCommandTearsTheBody) {
  for (int k = 0; k <= 20; ++k) {
    const auto s = RunScenarioFile("sprint.yaml", {"schedule.0.speed=" + std::to_string(0.05 * k)});
    EXPECT_TRUE(s["complete"].get<bool>()) << 0.05 * k << ": " << s.value("failure", "");
  }
}

TEST(SwimBehaviour, TheTailBeatsAtTheDriveFrequency) {
  // The default swim map: 1.2 Hz at speed 0 to 2.0 Hz at speed 1, linearly.
  for (double cmd : {0.3, 0.6, 1.0}) {
    const auto s = RunScenarioFile("cruise.yaml", {"schedule.0.speed=" + std::to_string(cmd)});
    EXPECT_NEAR(s["tail_beat_frequency_hz"].get<double>(), 1.2 + 0.8 * cmd, 0.01) << cmd;
  }
}

TEST(SwimBehaviour, CruiseAndSprintHoldTheirHeading) {
  for (const char* sc : {"cruise.yaml", "sprint.yaml"}) {
    const auto s = RunScenarioFile(sc, {});
    EXPECT_LT(std::abs(s["heading_change_deg"].get<double>()), 2.0) << sc;
  }
}

TEST(SwimBehaviour, TurnsReachTheCommandedAngleBothWays) {
  for (const char* side : {"left", "right"}) {
    for (double angle : {15.0, 30.0, 60.0, 90.0, 135.0, 180.0}) {
      const auto s = RunScenarioFile("turn_left.yaml", {"schedule.1.direction=" + std::string(side),
                                                        "schedule.1.angle=" + std::to_string(angle),
                                                        "simulation.duration=40"});
      ASSERT_TRUE(s["complete"].get<bool>());
      const auto& turn = s["turns"][0];
      const double sign = std::string(side) == "left" ? 1.0 : -1.0;
      EXPECT_EQ(turn["commanded_deg"].get<double>(), sign * angle);
      EXPECT_NEAR(turn["achieved_deg"].get<double>(), sign * angle, 10.0) << side << " " << angle;
      EXPECT_FALSE(turn["timed_out"].get<bool>());
    }
  }
}

TEST(SwimBehaviour, MirroredTurnsGiveMirroredHeadings) {
  const auto l = RunScenarioFile("turn_left.yaml", {});
  const auto r = RunScenarioFile("turn_right.yaml", {});
  EXPECT_NEAR(l["heading_change_deg"].get<double>(), -r["heading_change_deg"].get<double>(), 1.0);
  EXPECT_GT(l["heading_change_deg"].get<double>(), 80.0);
}

TEST(SwimBehaviour, GlidingFishCoastsAndSlows) {
  const auto s = RunScenarioFile("glide.yaml", {});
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

// Issue 6's turn target under Lighthill's reactive water
// (config/scenarios/lighthill_turn_left.yaml: cruise at 0.6, the turn at 8 s, 18 s): 15 to 180
// degrees both ways within 10 degrees, and 180 degrees in at most 8 tail beats, counted at the
// cruise beat frequency (1.86 Hz, measured).
TEST(SwimBehaviour, LighthillTurnsAreAccurateAndQuick) {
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
      EXPECT_FALSE(turn["timed_out"].get<bool>());
      // The beats are counted at the cruise beat frequency of speed 0.6.
      EXPECT_NEAR(s["tail_beat_frequency_hz"].get<double>(), 1.857, 0.02) << side << " " << angle;
      if (angle == 180.0) {
        EXPECT_LE(turn["tail_beats"].get<double>(), 8.0) << side;
        EXPECT_NEAR(turn["tail_beats"].get<double>(),
                    turn["duration_s"].get<double>() * s["tail_beat_frequency_hz"].get<double>(),
                    1e-9);
      }
    }
  }
}

}  // namespace
