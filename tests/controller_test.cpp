// Motor controllers (sim/src/controller.cpp) and gait measurements (sim/src/gait.cpp).

#include "fish/sim/controller.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "fish/sim/gait.h"
#include "fish/sim/pectoral_fin.h"
#include "fish/sim/state.h"
#include "test_fish.h"

namespace fish::sim {
namespace {

std::vector<ScheduleEntry> Plan() {
  ScheduleEntry swim{0.0, Action::kSwim, 0.6, Side::kLeft, 0};
  ScheduleEntry turn{2.0, Action::kTurn, 0.6, Side::kLeft, 90};
  ScheduleEntry fast{4.0, Action::kSwim, 1.0, Side::kLeft, 0};
  ScheduleEntry glide{6.0, Action::kGlide, 0, Side::kLeft, 0};
  return {swim, turn, fast, glide};
}

TEST(MotorController, ActivationsAreContinuousThroughEveryActionChange) {
  ControllerParams p;
  MotorController c(p, Plan());
  const double dt = 0.002;
  MuscleCommand prev = c.Update(0, dt, 0.0, 0.0);
  for (double t = dt; t < 8; t += dt) {
    // A heading that moves, so the feedback paths are exercised too.
    const MuscleCommand cmd = c.Update(t, dt, 0.3 * std::sin(t), 0.0);
    for (size_t g = 0; g < cmd.values.size(); ++g) {
      EXPECT_LE(std::abs(cmd.values[g] - prev.values[g]), p.slew_per_s * dt + 1e-12) << t;
      EXPECT_GE(cmd.values[g], 0.0);
      EXPECT_LE(cmd.values[g], 1.0);
    }
    prev = cmd;
  }
  // Gliding relaxes everything.
  for (double a : prev.values) EXPECT_EQ(a, 0.0);
}

TEST(MotorController, SwimSidesAreInAntiphaseAndTheBackLags) {
  ControllerParams p;
  MotorController c(p, {{0.0, Action::kSwim, 1.0, Side::kLeft, 0}});
  const double dt = 0.001;
  std::vector<double> t, mid_left, back_left;
  for (double time = 0; time < 6; time += dt) {
    const MuscleCommand cmd = c.Update(time, dt, 0.0, 0.0);
    if (time > 2) {  // past the slew-limited start
      EXPECT_NEAR(cmd.at(1, Side::kLeft) + cmd.at(1, Side::kRight), 1.0, 1e-9);
      EXPECT_NEAR(cmd.at(2, Side::kLeft) + cmd.at(2, Side::kRight), 1.0, 1e-9);
      t.push_back(time);
      mid_left.push_back(cmd.at(1, Side::kLeft));
      back_left.push_back(cmd.at(2, Side::kLeft));
    }
  }
  // Speed 1 drives at the swim map's top frequency; the back repeats the middle a quarter
  // period (phase_lag 90 degrees) later.
  const Oscillation o = MeasureOscillation(t, mid_left);
  EXPECT_NEAR(o.frequency_hz, 2.0, 1e-3);
  const int quarter = static_cast<int>(std::lround(0.25 / o.frequency_hz / dt));
  for (size_t k = 0; k + quarter < t.size(); k += 97)
    EXPECT_NEAR(back_left[k + quarter], mid_left[k], 1e-2);
}

// Sampled at the step's midpoint (the implicit midpoint's command, CommandSampleFraction 0.5) the
// swim wave is the one at t + dt/2, and at its start (Tu's scheme) the one at t; the rhythm's
// phase advances by whole steps either way, so both runs keep the same phase.
TEST(MotorController, SampledAtTheMidpointTheSwimWaveIsHalfAStepOn) {
  ControllerParams p;
  const std::vector<ScheduleEntry> plan{{0.0, Action::kSwim, 1.0, Side::kLeft, 0}};
  MotorController start(p, plan), midpoint(p, plan);
  const double dt = 0.004;
  const double f = p.swim_map.back().frequency_hz;  // speed 1: the map's top point, depth 1
  for (int k = 0; k < 1500; ++k) {
    const double t = k * dt;
    const MuscleCommand a = start.Update(t, dt, 0.0, 0.0, 0.0);
    const MuscleCommand b = midpoint.Update(t, dt, 0.0, 0.0, 0.5);
    EXPECT_EQ(start.state().phase, midpoint.state().phase);
    if (t < 2) continue;  // past the slew-limited start
    const double wave_at_t = 0.5 * (1.0 + std::sin(2.0 * std::numbers::pi * f * t));
    const double wave_at_mid = 0.5 * (1.0 + std::sin(2.0 * std::numbers::pi * f * (t + 0.5 * dt)));
    ASSERT_NEAR(a.at(1, Side::kLeft), wave_at_t, 1e-9) << t;
    ASSERT_NEAR(b.at(1, Side::kLeft), wave_at_mid, 1e-9) << t;
  }
}

// The front segment (heading hold and turns) is always mirrored; the swim rhythm of the other
// segments is not (both fish start their beat on the left), so they are compared while turning.
TEST(MotorController, MirroredTurnsGiveMirroredCommands) {
  ControllerParams p;
  std::vector<ScheduleEntry> left = Plan(), right = Plan();
  right[1].direction = Side::kRight;
  MotorController a(p, left), b(p, right);
  const double dt = 0.002;
  for (double t = 0; t < 8; t += dt) {
    const double yaw = 0.2 * std::sin(1.3 * t) + 0.01 * t;
    const MuscleCommand ca = a.Update(t, dt, yaw, 0.0);
    const MuscleCommand cb = b.Update(t, dt, -yaw, 0.0);
    const bool turning = a.action() == Action::kTurn && b.action() == Action::kTurn && t > 2.1;
    for (int s = 0; s < (turning ? kNumMuscleSegments : 1); ++s) {
      EXPECT_NEAR(ca.at(s, Side::kLeft), cb.at(s, Side::kRight), 1e-12) << t;
      EXPECT_NEAR(ca.at(s, Side::kRight), cb.at(s, Side::kLeft), 1e-12) << t;
    }
  }
  ASSERT_EQ(a.turns().size(), 1u);
  EXPECT_EQ(a.turns()[0].commanded_deg, 90.0);
  EXPECT_EQ(b.turns()[0].commanded_deg, -90.0);
}

TEST(MotorController, TurnEndsAtItsTargetAndHandsBackToSwimming) {
  ControllerParams p;
  MotorController c(
      p, {{0.0, Action::kSwim, 0.6, Side::kLeft, 0}, {1.0, Action::kTurn, 0.6, Side::kLeft, 30}});
  const double dt = 0.002;
  double yaw = 0;
  for (double t = 0; t < 10; t += dt) {
    c.Update(t, dt, yaw, 0.0);
    if (c.action() == Action::kTurn) yaw += 0.2 * dt;  // a fish turning left at 0.2 rad/s
  }
  EXPECT_EQ(c.action(), Action::kSwim);
  ASSERT_EQ(c.turns().size(), 1u);
  const TurnRecord& r = c.turns()[0];
  EXPECT_NEAR(r.achieved_deg, 30.0 - p.turn_tolerance_deg, 1.0);
  EXPECT_NEAR(r.end_s - r.start_s, (30.0 - p.turn_tolerance_deg) * std::numbers::pi / 180 / 0.2,
              0.05);
}

// Issue 11: achieved_deg is the heading change when the turn ends, frozen then; settled_deg
// follows the filtered heading until the next command starts (here a swim at 6 s), then freezes.
TEST(MotorController, AchievedFreezesAtTheTurnsEndAndSettledAtTheNextCommand) {
  ControllerParams p;
  MotorController c(p, {{0.0, Action::kSwim, 0.6, Side::kLeft, 0},
                        {1.0, Action::kTurn, 0.6, Side::kLeft, 30},
                        {6.0, Action::kSwim, 0.6, Side::kLeft, 0}});
  const double dt = 0.002;
  double yaw = 0, yaw_at_6 = 0;
  for (int k = 0; k * dt < 10; ++k) {
    const double t = k * dt;
    if (k == 3000) yaw_at_6 = yaw;
    c.Update(t, dt, yaw, 0.0);
    // Turning left at 0.2 rad/s (until about 3.36 s), then drifting on at 0.3 rad/s until 4 s,
    // then 0.1 rad/s after the command at 6 s.
    if (c.action() == Action::kTurn) {
      yaw += 0.2 * dt;
    } else if (t > 1.5 && t < 4) {
      yaw += 0.3 * dt;
    } else if (t > 6) {
      yaw += 0.1 * dt;
    }
  }
  ASSERT_EQ(c.turns().size(), 1u);
  const TurnRecord& r = c.turns()[0];
  ASSERT_TRUE(r.ended);
  EXPECT_FALSE(r.interrupted);
  EXPECT_FALSE(r.settling);
  EXPECT_NEAR(r.achieved_deg, 30.0 - p.turn_tolerance_deg, 0.1);
  // The drift after the release (about 11 degrees) is in the settled heading, not in achieved
  // (the filtered heading still lags it by 0.4 degrees at 6 s).
  EXPECT_GT(yaw_at_6 * 180 / std::numbers::pi, r.achieved_deg + 5);
  EXPECT_NEAR(r.settled_deg, yaw_at_6 * 180 / std::numbers::pi, 0.5);
}

TEST(MotorController, ATurnCutShortByTheNextCommandIsInterrupted) {
  ControllerParams p;
  MotorController c(p, {{0.0, Action::kSwim, 0.6, Side::kLeft, 0},
                        {1.0, Action::kTurn, 0.6, Side::kLeft, 90},
                        {3.0, Action::kGlide, 0.6, Side::kLeft, 0}});
  const double dt = 0.002;
  double yaw = 0;
  for (int k = 0; k * dt < 5; ++k) {
    c.Update(k * dt, dt, yaw, 0.0);
    if (c.action() == Action::kTurn) yaw += 0.2 * dt;
  }
  ASSERT_EQ(c.turns().size(), 1u);
  const TurnRecord& r = c.turns()[0];
  EXPECT_TRUE(r.ended);
  EXPECT_TRUE(r.interrupted);
  EXPECT_FALSE(r.timed_out);
  EXPECT_NEAR(r.end_s, 3.0, 1e-9);
  EXPECT_NEAR(r.achieved_deg, 0.2 * 2.0 * 180 / std::numbers::pi, 0.1);  // 22.9 of 90
}

// The held-bend turn (turn_bend, turn_tail_bias): front and middle hold their turn side at
// turn_bend x the depth, the back beats between bias x depth and min(1, (bias + 1) x depth) on the
// turn side, and every far side relaxes.
TEST(MotorController, HeldBendTurnHoldsTheFrontAndBeatsTheTailAroundABias) {
  ControllerParams p;
  p.turn_bend = 0.8;
  p.turn_tail_bias = 0.5;
  p.turn_depth = 0.6;
  p.turn_frequency_hz = 4;
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Side far = side == Side::kLeft ? Side::kRight : Side::kLeft;
    MotorController c(
        p, {{0.0, Action::kSwim, 0.6, Side::kLeft, 0}, {1.0, Action::kTurn, 0.6, side, 90}});
    const double dt = 0.001;
    double lo = 1, hi = 0;
    for (double t = 0; t < 3; t += dt) {
      const MuscleCommand cmd = c.Update(t, dt, 0.0, 0.0);  // never gets there: the turn goes on
      if (t < 1.3) continue;                                // past the slew-limited change
      ASSERT_EQ(c.action(), Action::kTurn);
      for (int seg : {0, 1}) {
        EXPECT_NEAR(cmd.at(seg, side), 0.8 * 0.6, 1e-12) << t;
        EXPECT_EQ(cmd.at(seg, far), 0.0) << t;
      }
      EXPECT_EQ(cmd.at(2, far), 0.0) << t;
      lo = std::min(lo, cmd.at(2, side));
      hi = std::max(hi, cmd.at(2, side));
    }
    EXPECT_NEAR(lo, 0.5 * 0.6, 1e-3);
    EXPECT_NEAR(hi, std::min(1.0, 1.5 * 0.6), 1e-3);
  }
}

// turn_ramp_s eases a turn in: the held bend's depth rises linearly from 0 at the turn's start
// to its full value turn_ramp_s later, and stays there; without it the bend is at full depth as
// soon as the slew limit lets it.
TEST(MotorController, TurnRampEasesTheBendInOverItsTime) {
  ControllerParams p;
  p.turn_bend = 1;
  p.turn_depth = 0.8;
  p.slew_per_s = 1000;  // the ramp, not the slew limit, shapes the onset
  for (double ramp : {0.0, 0.4}) {
    p.turn_ramp_s = ramp;
    MotorController c(
        p, {{0.0, Action::kSwim, 0.6, Side::kLeft, 0}, {1.0, Action::kTurn, 0.6, Side::kLeft, 90}});
    const double dt = 0.001;
    for (int k = 0; k < 2000; ++k) {
      const double t = k * dt;
      const MuscleCommand cmd = c.Update(t, dt, 0.0, 0.0);
      if (t < 1.0 + 0.5 * dt) continue;
      const double since = t - 1.0;
      const double expected = ramp > 0 ? 0.8 * std::min(1.0, since / ramp) : 0.8;
      if (since <= 0.01) continue;  // the first steps, which the slew limit still shapes
      EXPECT_NEAR(cmd.at(0, Side::kLeft), expected, 1e-9) << "ramp " << ramp << " at " << t;
    }
  }
}

// The two-sided tail beat (turn_tail_swing): the back segment's signed activation is
// depth x (bias + swing x sin), its positive part on the turn side and its negative part on the
// other, each at most 1; front and middle still hold the bend.
TEST(MotorController, TailSwingBeatsTheBackToBothSidesAroundTheBias) {
  ControllerParams p;
  p.turn_bend = 0.8;
  p.turn_tail_bias = 0.5;
  p.turn_tail_swing = 1.5;
  p.turn_depth = 0.6;
  p.turn_frequency_hz = 4;
  p.slew_per_s = 1000;  // follow the targets closely
  for (Side side : {Side::kLeft, Side::kRight}) {
    const Side far = side == Side::kLeft ? Side::kRight : Side::kLeft;
    MotorController c(
        p, {{0.0, Action::kSwim, 0.6, Side::kLeft, 0}, {1.0, Action::kTurn, 0.6, side, 90}});
    const double dt = 0.0005;
    double near_hi = 0, far_hi = 0;
    for (double t = 0; t < 3; t += dt) {
      const MuscleCommand cmd = c.Update(t, dt, 0.0, 0.0);  // never gets there: the turn goes on
      if (t < 1.1) continue;                                // past the slew-limited change
      ASSERT_EQ(c.action(), Action::kTurn);
      for (int seg : {0, 1}) {
        EXPECT_NEAR(cmd.at(seg, side), 0.8 * 0.6, 1e-12) << t;
        EXPECT_EQ(cmd.at(seg, far), 0.0) << t;
      }
      EXPECT_EQ(std::min(cmd.at(2, side), cmd.at(2, far)), 0.0) << t;  // one side at a time
      near_hi = std::max(near_hi, cmd.at(2, side));
      far_hi = std::max(far_hi, cmd.at(2, far));
    }
    EXPECT_NEAR(near_hi, std::min(1.0, 0.6 * (0.5 + 1.5)), 1e-3);
    EXPECT_NEAR(far_hi, 0.6 * (1.5 - 0.5), 1e-3);
  }
}

TEST(MotorController, SwimMapInterpolatesLinearly) {
  ControllerParams p;
  p.swim_map = {{0.0, 1.0, 0.0}, {0.5, 2.0, 0.8}, {1.0, 2.5, 1.0}};
  MotorController c(p, {});
  EXPECT_DOUBLE_EQ(c.SwimDrive(0.25).frequency_hz, 1.5);
  EXPECT_DOUBLE_EQ(c.SwimDrive(0.25).depth, 0.4);
  EXPECT_DOUBLE_EQ(c.SwimDrive(0.75).frequency_hz, 2.25);
  EXPECT_DOUBLE_EQ(c.SwimDrive(1.0).depth, 1.0);
}

TEST(MotorController, SwimMapLagIsInterpolatedAndDefaultsToTheSharedLag) {
  ControllerParams p;
  p.phase_lag_deg = 50.0;
  // Point 0 has no lag of its own (NaN): it stands for the shared 50 degrees.
  p.swim_map = {{0.0, 1.0, 0.0}, {0.5, 2.0, 0.8, 20.0}, {1.0, 2.5, 1.0, 40.0}};
  MotorController c(p, {});
  EXPECT_DOUBLE_EQ(c.SwimDrive(0.0).phase_lag_deg, 50.0);
  EXPECT_DOUBLE_EQ(c.SwimDrive(0.25).phase_lag_deg, 35.0);
  EXPECT_DOUBLE_EQ(c.SwimDrive(0.75).phase_lag_deg, 30.0);
  EXPECT_DOUBLE_EQ(c.SwimDrive(1.0).phase_lag_deg, 40.0);
}

TEST(MotorController, SwimWaveLagsTheBackSegmentByTheSwimMapsLag) {
  // A swim at command 0.75 of a map whose lag there is 30 degrees: the back segment's left
  // activation is the middle one's delayed by 30 degrees of the drive's phase, whatever the
  // shared lag (used by turns only).
  ControllerParams p;
  p.phase_lag_deg = 100.0;
  p.slew_per_s = 1e9;
  p.heading_gain_per_deg = 0.0;
  p.swim_map = {{0.0, 1.0, 0.0, 0.0}, {0.5, 2.0, 1.0, 20.0}, {1.0, 2.0, 1.0, 40.0}};
  MotorController c(p, {{0.0, Action::kSwim, 0.75}});
  const double dt = 1e-3;
  for (int i = 0; i < 300; ++i) {
    const double phase =
        2.0 * std::numbers::pi * 2.0 * i * dt;  // the drive's phase before the step
    const MuscleCommand cmd = c.Update(i * dt, dt, 0.0, 0.0);
    EXPECT_NEAR(cmd.at(1, Side::kLeft), 0.5 * (1 + std::sin(phase)), 1e-12) << i;
    EXPECT_NEAR(cmd.at(2, Side::kLeft), 0.5 * (1 + std::sin(phase - 30.0 * std::numbers::pi / 180)),
                1e-12)
        << i;
  }
}

TEST(Gait, KnownSinusoidGivesItsFrequencyAndAmplitude) {
  std::vector<double> t, x;
  for (double s = 0; s < 10; s += 0.001) {
    t.push_back(s);
    x.push_back(3.0 + 0.7 * std::sin(2 * std::numbers::pi * 1.7 * s + 0.4));
  }
  const Oscillation o = MeasureOscillation(t, x);
  EXPECT_NEAR(o.frequency_hz, 1.7, 1e-4);
  EXPECT_NEAR(o.peak_to_peak, 1.4, 1e-4);
  EXPECT_EQ(o.cycles, 16);
  // No oscillation: no frequency.
  EXPECT_EQ(MeasureOscillation(t, std::vector<double>(t.size(), 1.0)).frequency_hz, 0.0);
}

TEST(Gait, CircleHasItsRadiusAndALineHasNone) {
  std::vector<Vec3> circle, line;
  for (double a = 0; a < 2 * std::numbers::pi; a += 0.001) {
    circle.push_back(Vec3(5 * std::cos(a), 0, 5 * std::sin(a)));
    line.push_back(Vec3(a, 0.1, 2 * a));
  }
  EXPECT_NEAR(MinTurnRadius(circle, 0.5), 5.0, 1e-3);
  EXPECT_TRUE(std::isinf(MinTurnRadius(line, 0.5)));
}

TEST(BalanceFins, ARolledFishGetsARestoringDifferentialAngle) {
  const BalanceParams g;  // section g: k_p = 1, k_d = 0.2 s
  // Right side down (roll > 0): the right fin raises its leading edge more than the left.
  const FinCommand c = BalanceFins(g, 0, 0.1, 0, 0);
  EXPECT_DOUBLE_EQ(c.right - c.left, 0.1);
  EXPECT_DOUBLE_EQ(c.right, -c.left);
  // Rolling on toward the right (rate > 0) adds k_d x rate; the mirror gives the mirror.
  const FinCommand r = BalanceFins(g, 0, 0.1, 0, 0.5);
  EXPECT_DOUBLE_EQ(r.right - r.left, 0.1 + 0.2 * 0.5);
  const FinCommand m = BalanceFins(g, 0, -0.1, 0, -0.5);
  EXPECT_DOUBLE_EQ(m.left, r.right);
  EXPECT_DOUBLE_EQ(m.right, r.left);
}

TEST(BalanceFins, NoseUpGivesBothFinsLeadingEdgeDownAndAnglesAreClamped) {
  BalanceParams g;
  g.pitch_gain = 2;
  g.pitch_rate_gain_s = 0.2;
  const FinCommand c = BalanceFins(g, 0.1, 0, 0.5, 0);
  EXPECT_DOUBLE_EQ(c.left, -(2 * 0.1 + 0.2 * 0.5));
  EXPECT_DOUBLE_EQ(c.right, c.left);
  // Far off: both at -45 degrees, the differential cut by the clamp.
  const FinCommand big = BalanceFins(g, 3, 2, 0, 0);
  const double max = std::numbers::pi / 4;
  EXPECT_DOUBLE_EQ(big.left, -max);
  EXPECT_DOUBLE_EQ(big.right, -max);
  g.max_angle_deg = 10;
  EXPECT_DOUBLE_EQ(BalanceFins(g, 0, 5, 0, 0).right, 10 * std::numbers::pi / 180);
}

// The fins' moment about the centre of mass on a fish swimming forward with a given attitude:
// the controller's command must turn it back (the sign of the whole loop: controller, kernel,
// geometry).
Vec3 FinMoment(const FishModel& m, const Eigen::Matrix3d& rot, const BalanceParams& g,
               BodyFrame* frame) {
  FishState s = RestState(m);
  for (int i = 0; i < m.num_nodes(); ++i) {
    s.positions.row(i) = (rot * m.rest_positions[i]).transpose();
    s.velocities.row(i) = (rot * Vec3(30, 0, 0)).transpose();  // forward along the body
  }
  ControllerParams params;
  params.balance = g;
  const MotorController ctl(params, {});
  const FinCommand cmd = ctl.Fins(m, s);
  PectoralFinParams p;
  p.enabled = true;
  NodeMatrix f(m.num_nodes(), 3);
  ComputeFinForces(m, s.positions, s.velocities, Vec3::Zero(), p, cmd, f);
  const Vec3 com = CenterOfMass(m, s);
  Vec3 moment = Vec3::Zero();
  for (int i = 0; i < m.num_nodes(); ++i)
    moment += (s.positions.row(i).transpose() - com).cross(f.row(i).transpose());
  *frame = ComputeBodyFrame(m, s);
  return moment;
}

TEST(BalanceFins, TheFinsTurnARolledOrPitchedFishBack) {
  const FishModel m = testing::DefaultModel();
  BodyFrame f;
  for (double roll : {0.2, -0.2}) {
    const Vec3 mo = FinMoment(m, Eigen::AngleAxisd(roll, Vec3::UnitX()).toRotationMatrix(),
                              BalanceParams{}, &f);
    // Roll is right-handed about forward: a restoring moment has the opposite sign.
    EXPECT_LT(mo.dot(f.forward) * roll, 0) << roll;
  }
  for (double pitch : {0.2, -0.2}) {
    const Vec3 mo = FinMoment(m, Eigen::AngleAxisd(pitch, Vec3::UnitZ()).toRotationMatrix(),
                              BalanceParams{}, &f);
    // Nose-up pitch is right-handed about right.
    EXPECT_LT(mo.dot(f.right) * pitch, 0) << pitch;
  }
}

}  // namespace
}  // namespace fish::sim

namespace fish::sim {
namespace {

TEST(MotorController, CStartContractsOneSideThenTheOtherThenResumes) {
  ControllerParams p;
  p.cstart_stage1_s = 0.1;
  p.cstart_stage2_s = 0.05;
  p.cstart_depth = 0.8;
  MotorController c(
      p, {{0.0, Action::kSwim, 0.5, Side::kLeft, 0}, {1.0, Action::kCStart, 0.6, Side::kRight, 0}});
  const double dt = 0.001;
  for (int k = 0; k < 1000; ++k) c.Update(k * dt, dt, 0.0, 0.0);
  auto side = [](const MuscleCommand& m, Side s) {
    double lo = 1, hi = 0;
    for (int seg = 0; seg < kNumMuscleSegments; ++seg) {
      lo = std::min(lo, m.at(seg, s));
      hi = std::max(hi, m.at(seg, s));
    }
    return std::pair{lo, hi};
  };
  // Stage 1: every right segment at the depth at once (no slew), the left relaxed.
  for (int k = 1000; k < 1100; ++k) {
    const MuscleCommand m = c.Update(k * dt, dt, 0.0, 0.0);
    EXPECT_EQ(side(m, Side::kRight), std::pair(0.8, 0.8)) << k;
    EXPECT_EQ(side(m, Side::kLeft), std::pair(0.0, 0.0)) << k;
    EXPECT_EQ(c.state().action, Action::kCStart);
    EXPECT_TRUE(m.fast_fibres) << "a fast-start recruits the fast fibres";
  }
  // Stage 2: the left side, the return stroke.
  for (int k = 1100; k < 1150; ++k) {
    const MuscleCommand m = c.Update(k * dt, dt, 0.2, 0.0);
    EXPECT_EQ(side(m, Side::kLeft), std::pair(0.8, 0.8)) << k;
    EXPECT_EQ(side(m, Side::kRight), std::pair(0.0, 0.0)) << k;
    EXPECT_TRUE(m.fast_fibres) << k;
  }
  // Then the swim resumes on the slow fibres from relaxed muscles (one slew step from zero),
  // holding the heading the fish has at the end (0.3 rad here).
  const MuscleCommand after = c.Update(1.15, dt, 0.3, 0.0);
  EXPECT_EQ(c.state().action, Action::kSwim);
  EXPECT_DOUBLE_EQ(c.state().heading_ref, 0.3);
  EXPECT_FALSE(after.fast_fibres);
  for (double a : after.values) EXPECT_LE(a, p.slew_per_s * dt + 1e-15);
}

// A swim at command 0.6 whose steady speed is 1.5 BL/s, with the speed hold at gain 0.5.
ControllerParams SpeedHeld() {
  ControllerParams p;
  p.speed_hold_gain = 0.5;
  p.speed_hold_filter_s = 0.25;
  p.speed_targets = {{0.0, 0.0}, {0.6, 1.5}, {1.0, 3.0}};
  return p;
}

TEST(MotorController, SpeedHoldRaisesTheDriveWhenSlowAndLowersItWhenFast) {
  const double dt = 0.001;
  // The drive command after a second at a constant observed speed (BL/s).
  auto drive_at = [&](double speed) {
    MotorController c(SpeedHeld(), {{0.0, Action::kSwim, 0.6, Side::kLeft, 0}});
    for (int k = 0; k < 1000; ++k) c.Update(k * dt, dt, 0.0, speed);
    return c.DriveCommand();
  };
  EXPECT_DOUBLE_EQ(drive_at(1.5), 0.6);                // at the target: the swim map's own drive
  EXPECT_NEAR(drive_at(1.1), 0.6 + 0.5 * 0.4, 1e-12);  // slower: more
  EXPECT_NEAR(drive_at(1.8), 0.6 - 0.5 * 0.3, 1e-12);  // faster: less
  EXPECT_DOUBLE_EQ(drive_at(0.0), 1.0);                // from rest: all it has (clamped)
  EXPECT_DOUBLE_EQ(drive_at(9.0), 0.0);                // far too fast: nothing (clamped)
}

TEST(MotorController, SpeedHoldFiltersTheSpeedItActsOn) {
  // A step in the observed speed reaches the hold through the first-order filter: after one
  // time constant the drive has moved 1 - 1/e of the way.
  const double dt = 1e-4;
  MotorController c(SpeedHeld(), {{0.0, Action::kSwim, 0.6, Side::kLeft, 0}});
  c.Update(0, dt, 0.0, 1.5);
  for (int k = 1; k <= 2500; ++k) c.Update(k * dt, dt, 0.0, 0.5);
  EXPECT_NEAR(c.state().filtered_speed, 1.5 - (1.0 - std::exp(-1.0)), 1e-3);
}

TEST(MotorController, SpeedHoldOffLeavesTheSwimMapAlone) {
  // With gain 0 the observed speed changes nothing, targets or not.
  ControllerParams off = SpeedHeld();
  off.speed_hold_gain = 0;
  MotorController a(off, Plan()), b(ControllerParams{}, Plan());
  const double dt = 0.002;
  for (double t = 0; t < 8; t += dt) {
    const MuscleCommand ca = a.Update(t, dt, 0.0, 0.37 * t);
    const MuscleCommand cb = b.Update(t, dt, 0.0, 0.0);
    ASSERT_EQ(ca.values, cb.values) << t;
  }
}

TEST(MotorController, SpeedHoldSpeedsTheSwimAndTheTurnRhythm) {
  // Slow (0.5 of 1.5 BL/s), the swim beats at the held command's frequency; so does the
  // turn's wave, scaled by the same ratio.
  const double dt = 1e-3;
  ControllerParams p = SpeedHeld();
  p.swim_map = {{0.0, 1.0, 0.0}, {1.0, 3.0, 1.0}};
  MotorController c(
      p, {{0.0, Action::kSwim, 0.6, Side::kLeft, 0}, {1.0, Action::kTurn, 0.6, Side::kLeft, 170}});
  for (int k = 0; k < 1000; ++k) c.Update(k * dt, dt, 0.0, 0.5);
  // Held command 0.6 + 0.5 (1.5 - 0.5) = 1.0 -> 3 Hz instead of 2.2 Hz.
  EXPECT_NEAR(c.state().phase, 2 * std::numbers::pi * 3.0 * 1.0, 0.05);
  for (int k = 1000; k < 2000; ++k) c.Update(k * dt, dt, 0.0, 0.5);
  EXPECT_EQ(c.action(), Action::kTurn);
  EXPECT_NEAR(c.state().turn_phase, 2 * std::numbers::pi * p.turn_frequency_hz * 3.0 / 2.2, 0.05);
}

}  // namespace
}  // namespace fish::sim
