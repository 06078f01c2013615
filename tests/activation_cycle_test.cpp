// The learned muscle cycle (sim/src/activation_cycle.cpp) and the controller's cycle action:
// the periodic spline passes through its control points and is periodic and smooth, the played
// activations are clamped, and the cycle action plays the cycle at its running phase.

#include "fish/sim/activation_cycle.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fish/sim/controller.h"

namespace fish::sim {
namespace {

const std::vector<double> kPoints = {0.1, 0.9, 0.4, 0.0, 0.7, 0.25, 1.0};  // N = 7

TEST(PeriodicCatmullRom, PassesThroughEveryControlPoint) {
  for (size_t j = 0; j < kPoints.size(); ++j) {
    const double u = static_cast<double>(j) / static_cast<double>(kPoints.size());
    EXPECT_NEAR(PeriodicCatmullRom(kPoints, u), kPoints[j], 1e-12) << j;
    // And again one and three cycles on and one back: the phase is taken modulo 1.
    EXPECT_NEAR(PeriodicCatmullRom(kPoints, u + 1.0), kPoints[j], 1e-12) << j;
    EXPECT_NEAR(PeriodicCatmullRom(kPoints, u + 3.0), kPoints[j], 1e-12) << j;
    EXPECT_NEAR(PeriodicCatmullRom(kPoints, u - 1.0), kPoints[j], 1e-12) << j;
  }
  EXPECT_EQ(PeriodicCatmullRom(kPoints, 0.0), kPoints[0]);
}

TEST(PeriodicCatmullRom, IsPeriodicAndSmoothAcrossTheWrap) {
  for (double u = 0.0; u < 1.0; u += 0.0123)
    EXPECT_NEAR(PeriodicCatmullRom(kPoints, u), PeriodicCatmullRom(kPoints, u + 1.0), 1e-12) << u;
  // Continuous at the end of the cycle, and with the same slope on both sides of it (C1): the
  // one-sided differences just before 1 and just after 0 agree to O(h).
  const double h = 1e-6;
  const double before = PeriodicCatmullRom(kPoints, 1.0 - h);
  const double at = PeriodicCatmullRom(kPoints, 0.0);
  const double after = PeriodicCatmullRom(kPoints, h);
  EXPECT_NEAR(before, at, 1e-4);
  EXPECT_NEAR((at - before) / h, (after - at) / h, 1e-3);
  // The slope at a point is the central difference of its neighbours per interval:
  // (p[1] - p[N-1]) / 2 per 1/N of a cycle.
  const double n = static_cast<double>(kPoints.size());
  EXPECT_NEAR((after - before) / (2 * h), 0.5 * (kPoints[1] - kPoints.back()) * n, 1e-4);
}

TEST(PeriodicCatmullRom, IsC1AtEveryInteriorPoint) {
  const double n = static_cast<double>(kPoints.size()), h = 1e-7;
  for (size_t j = 1; j < kPoints.size(); ++j) {
    const double u = static_cast<double>(j) / n;
    const double left = (PeriodicCatmullRom(kPoints, u) - PeriodicCatmullRom(kPoints, u - h)) / h;
    const double right = (PeriodicCatmullRom(kPoints, u + h) - PeriodicCatmullRom(kPoints, u)) / h;
    EXPECT_NEAR(left, right, 1e-3) << j;
  }
}

ActivationCycle Overshooting() {
  ActivationCycle c;
  c.frequency_hz = 2.0;
  // Two full points in a row overshoot 1 between them; two zeros undershoot 0.
  for (auto& g : c.points) g = {0.0, 1.0, 1.0, 0.0, 0.0, 0.5};
  return c;
}

TEST(CycleCommand, ClampsTheSplineToTheActivationRange) {
  const ActivationCycle c = Overshooting();
  double lo = 1, hi = 0, raw_hi = 0, raw_lo = 1;
  for (double u = 0; u < 1; u += 0.001) {
    const MuscleCommand m = CycleCommand(c, u);
    for (double a : m.values) {
      lo = std::min(lo, a);
      hi = std::max(hi, a);
    }
    raw_hi = std::max(raw_hi, PeriodicCatmullRom(c.points[0], u));
    raw_lo = std::min(raw_lo, PeriodicCatmullRom(c.points[0], u));
  }
  EXPECT_GT(raw_hi, 1.0);  // the spline does overshoot here
  EXPECT_LT(raw_lo, 0.0);
  EXPECT_EQ(hi, 1.0);
  EXPECT_EQ(lo, 0.0);
}

TEST(CycleCommand, GroupsFollowMuscleCommandOrder) {
  ActivationCycle c;
  for (int g = 0; g < kNumMuscleGroups; ++g)
    c.points[static_cast<size_t>(g)] = {0.1 * (g + 1), 0.1 * (g + 1), 0.1 * (g + 1)};
  const MuscleCommand m = CycleCommand(c, 0.3);
  EXPECT_NEAR(m.at(0, Side::kLeft), 0.1, 1e-15);
  EXPECT_NEAR(m.at(0, Side::kRight), 0.2, 1e-15);
  EXPECT_NEAR(m.at(2, Side::kRight), 0.6, 1e-15);
  EXPECT_STREQ(CycleGroupName(MuscleCommand::Index(1, Side::kRight)), "middle_right");
  EXPECT_STREQ(CycleGroupName(MuscleCommand::Index(2, Side::kLeft)), "back_left");
}

TEST(MotorController, TheCycleActionPlaysTheCycleAtItsRunningPhase) {
  ControllerParams p;
  p.cycle = Overshooting();
  p.cycle.points[4] = {0.2, 0.6, 0.9, 0.3, 0.05, 0.4};  // back left differs from the rest
  p.slew_per_s = 1e6;                                   // no slew limit in the way
  MotorController c(p, {{0.0, Action::kCycle, 0, Side::kLeft, 0}});
  const double dt = 0.001;
  double phase = 0.0;
  for (int k = 0; k < 2500; ++k) {  // 5 cycles of 0.5 s
    const MuscleCommand m = c.Update(k * dt, dt, 0.2 * std::sin(k * dt), 0.0);
    EXPECT_EQ(c.action(), Action::kCycle);
    const MuscleCommand expected = CycleCommand(p.cycle, phase);
    // (Through the slew stage: current + (target - current), equal to the target to rounding.)
    for (size_t g = 0; g < m.values.size(); ++g)
      EXPECT_NEAR(m.values[g], expected.values[g], 1e-15) << k;
    phase += p.cycle.frequency_hz * dt;
    phase -= std::floor(phase);
    EXPECT_EQ(c.state().cycle_phase, phase);
  }
}

TEST(MotorController, TheCycleStartsFromRestThroughTheSlewLimit) {
  ControllerParams p;
  p.cycle = Overshooting();
  MotorController c(p, {{0.5, Action::kGlide, 0, Side::kLeft, 0},
                        {1.0, Action::kCycle, 0, Side::kLeft, 0},
                        {3.0, Action::kGlide, 0, Side::kLeft, 0}});
  const double dt = 0.002;
  MuscleCommand prev = c.Update(0, dt, 0.0, 0.0);
  bool played = false;
  for (int k = 1; k < 2000; ++k) {
    const MuscleCommand m = c.Update(k * dt, dt, 0.0, 0.0);
    for (size_t g = 0; g < m.values.size(); ++g)
      EXPECT_LE(std::abs(m.values[g] - prev.values[g]), p.slew_per_s * dt + 1e-12) << k;
    played = played || (c.action() == Action::kCycle && m.values[1] > 0.9);
    prev = m;
  }
  EXPECT_TRUE(played);
  for (double a : prev.values) EXPECT_EQ(a, 0.0);  // relaxed again by the glide
  EXPECT_STREQ(ActionName(Action::kCycle), "cycle");
}

}  // namespace
}  // namespace fish::sim
