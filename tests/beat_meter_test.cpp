// The streaming gait meters on synthetic signals with known answers (world/src/beat_meter.cpp,
// path_meter.cpp).

#include "fish/world/beat_meter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "fish/sim/gait.h"
#include "fish/world/path_meter.h"

namespace fish::world {
namespace {

constexpr double kPi = std::numbers::pi;

// A fish swimming along +x at speed(t), its tail swinging at f Hz with peak-to-peak 2 a,
// sampled every dt from dt to t_end; swimming only inside [on, off).
template <typename Speed>
void Feed(BeatMeter& m, double f, double a, Speed speed, double dt, double t_end, double on = 0,
          double off = 1e9) {
  double x = 0;
  for (int k = 1; k * dt <= t_end + 1e-12; ++k) {
    const double t = k * dt;
    x += speed(t) * dt;
    GaitSample s;
    s.t = t;
    s.swimming = t >= on && t < off;
    s.tail_offset = a * std::sin(2 * kPi * f * t - 0.3);
    s.com = sim::Vec3(x, 0, 0);
    s.tail_tip = sim::Vec3(x - 1, 0, s.tail_offset);
    m.Observe(s);
  }
}

// A fish swimming along +x at 1 length unit / s with the given tail offset(t), sampled every
// 1 ms for t_end seconds, swimming when swimming(t).
template <typename Offset, typename Swimming>
void FeedOffset(BeatMeter& m, Offset offset, double t_end, Swimming swimming) {
  for (int k = 1; k * 1e-3 <= t_end + 1e-12; ++k) {
    GaitSample s;
    s.t = k * 1e-3;
    s.swimming = swimming(s.t);
    s.tail_offset = offset(s.t);
    s.com = sim::Vec3(s.t, 0, 0);
    s.tail_tip = s.com;
    m.Observe(s);
  }
}
const auto kAlways = [](double) { return true; };

TEST(BeatMeter, MeasuresASteadyBeatExactly) {
  BeatMeter m;
  Feed(
      m, 2.0, 0.5, [](double) { return 3.0; }, 1e-3, 10.0);
  const StretchFigures g = m.Longest();
  EXPECT_TRUE(g.steady);
  EXPECT_NEAR(g.frequency_hz, 2.0, 1e-6);
  EXPECT_NEAR(g.peak_to_peak, 1.0, 1e-4);
  EXPECT_NEAR(g.excursion, 1.0, 1e-4);  // straight along x: world lateral = z
  EXPECT_NEAR(g.speed, 3.0, 1e-9);
  // Settled from the first beats: the window starts within the first three beats.
  EXPECT_LT(g.window_start_s, 0.2 + 1.5);
  EXPECT_GE(g.beats, 17);
}

TEST(BeatMeter, RunningTotalsAreDifferencedPerBeat) {
  // Ledger entry 0 grows at 3 per second, entry 1 as t^2: per beat of 0.5 s the window's mean
  // is 1.5 and (t1^2 - t0^2) / beats, with the totals interpolated at the crossings.
  BeatMeter m;
  for (int k = 1; k <= 10000; ++k) {
    GaitSample s;
    s.t = k * 1e-3;
    s.swimming = true;
    s.tail_offset = 0.5 * std::sin(2 * kPi * 2.0 * s.t - 0.3);
    s.com = sim::Vec3(s.t, 0, 0);
    s.tail_tip = s.com;
    s.ledger[0] = 3.0 * s.t;
    s.ledger[1] = s.t * s.t;
    m.Observe(s);
  }
  const StretchFigures g = m.Longest();
  ASSERT_TRUE(g.steady);
  EXPECT_NEAR(g.ledger_per_beat[0], 1.5, 1e-9);
  const double t0 = g.window_start_s, t1 = g.window_end_s;
  EXPECT_NEAR(g.ledger_per_beat[1], (t1 * t1 - t0 * t0) / g.beats, 1e-6);
  EXPECT_EQ(g.ledger_per_beat[2], 0.0);
  // Through a checkpoint.
  BeatMeter copy;
  size_t pos = 0;
  const std::vector<double> packed = m.Pack();
  ASSERT_TRUE(copy.Unpack(packed, pos));
  EXPECT_EQ(copy.Longest().ledger_per_beat, g.ledger_per_beat);
}

TEST(BeatMeter, AnAcceleratingFishIsNotSteadyUntilItSettles) {
  // Speed 1 - exp(-t / 4): at 2 Hz the relative change per beat is about
  // e^(-t/4) / (8 (1 - e^(-t/4))), below 1% after 4 ln(13.5) = 10.4 s.
  BeatMeter m;
  Feed(
      m, 2.0, 0.5, [](double t) { return 1.0 - std::exp(-t / 4.0); }, 1e-3, 8.0);
  EXPECT_FALSE(m.Longest().steady);
  EXPECT_EQ(m.Longest().beats, BeatMeter::kTransientBeats);
  BeatMeter longer;
  Feed(
      longer, 2.0, 0.5, [](double t) { return 1.0 - std::exp(-t / 4.0); }, 1e-3, 30.0);
  const StretchFigures g = longer.Longest();
  ASSERT_TRUE(g.steady);
  EXPECT_GT(g.window_start_s, 9.0);
  EXPECT_LT(g.window_start_s, 11.5);
}

TEST(BeatMeter, FollowsABeatThatShrinksAfterABiasedStart) {
  // A start transient (offset -1, amplitude 3, decaying) then a beat of amplitude 0.06: every
  // swing is counted (a crossing level fixed by the first beats would never be reached again).
  BeatMeter m(0.01);
  FeedOffset(
      m,
      [](double t) {
        const double fade = std::exp(-2 * t);
        return -fade + (0.06 + 3 * fade) * std::sin(2 * kPi * 0.93 * t);
      },
      20.0, kAlways);
  // The speed is steady from the start, so the window holds every beat: 18.6 cycles in 20 s,
  // less the part before the first crossing.
  const StretchFigures g = m.Longest();
  ASSERT_TRUE(g.steady);
  EXPECT_GE(g.beats, 17);
  EXPECT_NEAR(g.frequency_hz, 0.93, 0.01);
  EXPECT_LT(g.window_start_s, 1.5);
}

TEST(BeatMeter, ATailBeatingAboutABiasIsMeasured) {
  // 0.5 + 0.3 sin(2 pi 2 t): the offset never goes below zero.
  BeatMeter m(0.01);
  FeedOffset(
      m, [](double t) { return 0.5 + 0.3 * std::sin(2 * kPi * 2 * t); }, 5.0, kAlways);
  EXPECT_NEAR(m.Longest().frequency_hz, 2.0, 1e-6);
  EXPECT_NEAR(m.Longest().peak_to_peak, 0.6, 1e-4);
}

TEST(BeatMeter, WigglesBelowTheHysteresisAreNotBeats) {
  BeatMeter m(0.1);
  Feed(
      m, 2.0, 0.02, [](double) { return 1.0; }, 1e-3, 5.0);
  EXPECT_EQ(m.Longest().beats, 0);
}

TEST(BeatMeter, KeepsTheLongestStretchOfSwimming) {
  // Swimming 1-4 s at 1 Hz, then 5-15 s: the second stretch's figures are kept.
  BeatMeter m;
  Feed(
      m, 1.0, 0.5, [](double) { return 2.0; }, 1e-3, 16.0, 1.0, 4.0);
  BeatMeter n;
  Feed(
      n, 1.0, 0.5, [](double) { return 2.0; }, 1e-3, 16.0, 5.0, 15.0);
  EXPECT_NEAR(n.Longest().start_s, 5.0, 1e-9);
  BeatMeter both;
  double x = 0;
  for (int k = 1; k <= 16000; ++k) {
    const double t = k * 1e-3;
    x += 2.0 * 1e-3;
    GaitSample s;
    s.t = t;
    s.swimming = (t >= 1 && t < 4) || (t >= 5 && t < 15);
    s.tail_offset = 0.5 * std::sin(2 * kPi * t);
    s.com = sim::Vec3(x, 0, 0);
    s.tail_tip = s.com;
    both.Observe(s);
  }
  EXPECT_NEAR(both.Longest().start_s, 5.0, 1e-9);
  EXPECT_NEAR(both.Longest().end_s, n.Longest().end_s, 1e-9);
  EXPECT_EQ(both.Longest().beats, n.Longest().beats);
}

TEST(BeatMeter, PackAndUnpackContinueExactly) {
  BeatMeter a;
  Feed(
      a, 2.0, 0.5, [](double t) { return 1.0 + 0.1 * t; }, 1e-3, 3.0);
  BeatMeter b;
  size_t pos = 0;
  const std::vector<double> packed = a.Pack();
  ASSERT_TRUE(b.Unpack(packed, pos));
  EXPECT_EQ(pos, packed.size());
  EXPECT_EQ(b.Pack(), packed);
}

// The counter follows the beat through a change of rhythm (a turn's faster beat about a bias),
// and the phase difference over a window counts the beats in it, parts at either end included.
TEST(BeatCounter, CountsTheBeatsBetweenTwoMomentsThroughAChangeOfRhythm) {
  // 2 Hz about 0 until 4 s, then 5 Hz about 0.3 (the phase continuous at the switch).
  const auto phase = [](double t) { return t < 4 ? 2 * t : 8 + 5 * (t - 4); };  // beats
  BeatCounter c(0.01);
  double at_3_1 = 0, at_4_5 = 0, at_6_25 = 0;
  for (int k = 0; k <= 7950; ++k) {
    const double t = k * 1e-3;
    c.Observe(t, (t < 4 ? 0 : 0.3) + 0.2 * std::sin(2 * kPi * phase(t)));
    if (k == 3100) at_3_1 = c.Phase(t);
    if (k == 4500) at_4_5 = c.Phase(t);
    if (k == 6250) at_6_25 = c.Phase(t);
  }
  // The level is set by the first peak and trough, so the first crossing is at 0.5 s (phase
  // 1), and each whole beat after it is one more: phase 27 at 7.8 s.
  EXPECT_EQ(c.crossings(), 27);
  EXPECT_NEAR(c.last_period_s(), 0.2, 1e-6);
  // 3.1-4.5 s: 1.8 beats at 2 Hz and 2.5 at 5 Hz; the part cut at the start is read at the
  // rhythm of the beat before it, so it is exact here.
  EXPECT_NEAR(at_4_5 - at_3_1, 0.9 * 2 + 0.5 * 5, 0.02);
  EXPECT_NEAR(at_6_25 - at_4_5, 1.75 * 5, 0.02);
}

TEST(BeatCounter, CountsTheSwingThatTurnsBelowTheLevelWhenTheMeanDrops) {
  // 3 Hz, 0.1 either side of 0; from the trough at 2.917 s the mean falls to -0.12 over 1/6 s
  // (a turn biasing the tail). The next swing peaks at -0.012 (3.063 s), below the level the
  // swing before it set (about 0, midway between its peak and trough), and turns back without
  // crossing it; it is a whole swing all the same. The signal has 12 peaks in 2-6 s.
  const auto mean = [](double t) {
    return t < 2.917 ? 0.0 : -0.12 * std::min(1.0, (t - 2.917) * 6);
  };
  BeatCounter c(0.002);
  double at_2 = 0, at_6 = 0;
  for (int k = 0; k <= 7000; ++k) {
    const double t = k * 1e-3;
    c.Observe(t, mean(t) + 0.1 * std::sin(2 * kPi * 3 * t));
    if (k == 2000) at_2 = c.Phase(t);
    if (k == 6000) at_6 = c.Phase(t);
  }
  EXPECT_NEAR(at_6 - at_2, 12.0, 0.35);
}

TEST(BeatCounter, PackAndUnpackContinueExactly) {
  BeatCounter a(0.01), b(0.01);
  for (int k = 0; k < 2500; ++k) a.Observe(k * 1e-3, 0.2 * std::sin(2 * kPi * 3 * k * 1e-3));
  std::vector<double> packed;
  a.Pack(packed);
  size_t pos = 0;
  ASSERT_TRUE(b.Unpack(packed, pos));
  EXPECT_EQ(pos, packed.size());
  for (int k = 2500; k < 5000; ++k)
    for (BeatCounter* m : {&a, &b}) m->Observe(k * 1e-3, 0.2 * std::sin(2 * kPi * 3 * k * 1e-3));
  EXPECT_EQ(a.crossings(), b.crossings());
  EXPECT_EQ(a.Phase(5.0), b.Phase(5.0));
}

TEST(TurnRadiusMeter, AgreesWithMinTurnRadiusOnACircle) {
  std::vector<sim::Vec3> path;
  for (int k = 0; k <= 2000; ++k) {
    const double a = 0.002 * k;
    path.emplace_back(10 * std::sin(a), 0, 10 * (1 - std::cos(a)));
  }
  TurnRadiusMeter m(0.5, path[0]);
  for (size_t k = 1; k < path.size(); ++k) m.Observe(path[k]);
  EXPECT_EQ(m.MinRadius(), sim::MinTurnRadius(path, 0.5));
  EXPECT_NEAR(m.MinRadius(), 10.0, 1e-3);
  TurnRadiusMeter straight(0.5, sim::Vec3::Zero());
  for (int k = 1; k < 100; ++k) straight.Observe(sim::Vec3(0.1 * k, 0, 0));
  EXPECT_TRUE(std::isinf(straight.MinRadius()));
}

TEST(RecentPath, HoldsASecondAtAnyStep) {
  // dt 6.7 ms: whole-step bins of at least 10 ms (2 steps), so 128 bins still hold 1.28 s.
  const double dt = 0.0067;
  GaitSample s0;
  RecentPath r(dt, s0);
  for (int k = 1; k * dt <= 5.0; ++k) {
    GaitSample s;
    s.t = k * dt;
    s.yaw = 0.1 * s.t;
    r.Observe(s);
  }
  EXPECT_NEAR(r.MeanYaw(1.0), 0.1 * (5.0 - 0.5), 0.002);
}

TEST(RecentPath, SpeedAndHeadingOverTheLastSecond) {
  GaitSample s0;
  RecentPath r(1e-3, s0);
  for (int k = 1; k <= 5000; ++k) {
    GaitSample s;
    s.t = k * 1e-3;
    s.com = sim::Vec3(2.0 * s.t, 0, 0);
    s.yaw = 0.1 * s.t;
    r.Observe(s);
  }
  EXPECT_NEAR(r.Speed(1.0), 2.0, 1e-9);
  // Mean heading over the last second (bin means): about 0.1 x 4.5.
  EXPECT_NEAR(r.MeanYaw(1.0), 0.45, 0.002);
}

// Stations at 0, 1, 2, 3 length units behind the nose.
WaveStations FourStations() {
  WaveStations w;
  w.count = 4;
  w.distance = {0.0, 1.0, 2.0, 3.0};
  return w;
}

// A fish swimming along +x at speed u, its tail beating at f Hz, its four wave stations
// (FourStations) swinging across the path, each behind the one before by the time the body
// wave of speed v takes to reach it, with a lateral sway of the whole body added (sway) and
// a bias of each station (which the wave's mean removes); every dt from first_step x dt to
// t_end.
void FeedWave(BeatMeter& m, double f, double u, double v, double dt, double t_end,
              double sway = 0.0, int first_step = 1) {
  const WaveStations w = FourStations();
  for (int k = first_step; k * dt <= t_end + 1e-12; ++k) {
    const double t = k * dt;
    GaitSample s;
    s.t = t;
    s.swimming = true;
    s.tail_offset = 0.5 * std::sin(2 * kPi * f * t - 0.3);
    s.com = sim::Vec3(u * t, 0, 0);
    s.tail_tip = sim::Vec3(u * t - 3, 0, s.tail_offset);
    s.wave.count = w.count;
    for (int j = 0; j < w.count; ++j) {
      const auto i = static_cast<size_t>(j);
      const double amplitude = 0.1 + 0.1 * j, lag = 2 * kPi * f * w.distance[i] / v;
      s.wave.offset[i] = sim::Vec3(-w.distance[i], 0,
                                   0.05 * j + amplitude * std::sin(2 * kPi * f * t - lag) +
                                       sway * std::cos(2 * kPi * f * t));
    }
    m.Observe(s);
  }
}

TEST(BeatMeter, TheBodyWavesSpeedGivesTheSlip) {
  // Speed 3, wave 5 length units / s at 2 Hz: 0.8 pi between stations (1.6 pi...2.4 pi past
  // the first, so the phases must be unwrapped station to station); slip 0.6.
  BeatMeter m(0.0, FourStations());
  FeedWave(m, 2.0, 3.0, 5.0, 1e-3, 10.0);
  const StretchFigures g = m.Longest();
  ASSERT_TRUE(g.steady);
  EXPECT_NEAR(g.wave_speed, 5.0, 1e-3);
  EXPECT_NEAR(g.speed / g.wave_speed, 0.6, 1e-4);
}

TEST(BeatMeter, AFasterWaveIsASmallerSlipAndASwayOfTheWholeBodyChangesIt) {
  // The same fish with a wave of 10 length units / s: slip 0.3.
  BeatMeter fast(0.0, FourStations());
  FeedWave(fast, 2.0, 3.0, 10.0, 1e-3, 10.0);
  EXPECT_NEAR(fast.Longest().wave_speed, 10.0, 2e-3);
  // A sway of the whole body in phase at every station is no travelling wave: the phases
  // between the stations shrink and the wave speeds up (the measurement sees the body's
  // motion, not a model of it).
  BeatMeter swaying(0.0, FourStations());
  FeedWave(swaying, 2.0, 3.0, 5.0, 1e-3, 10.0, 0.3);
  EXPECT_GT(swaying.Longest().wave_speed, 5.5);
}

TEST(BeatMeter, NoWaveSpeedWithoutStationsOrASteadyState) {
  BeatMeter none;  // no stations
  FeedWave(none, 2.0, 3.0, 5.0, 1e-3, 10.0);
  EXPECT_TRUE(none.Longest().steady);
  EXPECT_EQ(none.Longest().wave_speed, 0.0);
  // Accelerating the whole time: never steady, no wave speed.
  BeatMeter accelerating(0.0, FourStations());
  const WaveStations w = FourStations();
  for (int k = 1; k <= 10000; ++k) {
    GaitSample s;
    s.t = k * 1e-3;
    s.swimming = true;
    s.tail_offset = 0.5 * std::sin(2 * kPi * 2 * s.t);
    s.com = sim::Vec3(s.t * s.t, 0, 0);
    s.tail_tip = s.com;
    s.wave.count = w.count;
    for (int j = 0; j < 4; ++j)
      s.wave.offset[static_cast<size_t>(j)] =
          sim::Vec3(0, 0, std::sin(2 * kPi * 2 * s.t - 0.5 * j));
    accelerating.Observe(s);
  }
  EXPECT_FALSE(accelerating.Longest().steady);
  EXPECT_EQ(accelerating.Longest().wave_speed, 0.0);
}

TEST(BeatMeter, PackAndUnpackContinueTheWaveExactly) {
  BeatMeter whole(0.0, FourStations()), first(0.0, FourStations());
  FeedWave(whole, 2.0, 3.0, 5.0, 1e-3, 6.0);
  FeedWave(first, 2.0, 3.0, 5.0, 1e-3, 3.0);
  BeatMeter second(0.0, FourStations());
  size_t pos = 0;
  ASSERT_TRUE(second.Unpack(first.Pack(), pos));
  // Continue the second from 3 s: the same samples as the whole run's.
  FeedWave(second, 2.0, 3.0, 5.0, 1e-3, 6.0, 0.0, 3001);
  EXPECT_EQ(second.Longest().wave_speed, whole.Longest().wave_speed);
  EXPECT_GT(whole.Longest().wave_speed, 0.0);
}

// A path along +x at 1 length unit / s, then during a turn from 8 to 10 s at 0.8 (8-9 s) and
// 1.2 (9-10 s) length units / s, fed to a RecentPath every 1 ms, with a TurnSpeedMeter started at
// 8 s and fed while the turn runs.
TurnSpeedMeter TurnAtChangingSpeeds(double end_s) {
  GaitSample s0;
  RecentPath path(1e-3, s0);
  TurnSpeedMeter turn;
  double x = 0;
  for (int k = 1; k <= 12000; ++k) {
    const double t = k * 1e-3;
    if (k == 8000 + 1) turn = TurnSpeedMeter(path, 8.0);  // the turn starts after 8 s
    const double u = t <= 8.0 ? 1.0 : (t <= 9.0 ? 0.8 : 1.2);
    x += u * 1e-3;
    GaitSample s;
    s.t = t;
    s.com = sim::Vec3(x, 0, 0);
    if (path.Observe(s) && t > 8.0 && t <= end_s + 1e-9) turn.Observe(path);
  }
  return turn;
}

TEST(TurnSpeedMeter, TheFastestAndSlowestHalfSecondsOfATurnOverTheSecondBefore) {
  const TurnSpeedMeter turn = TurnAtChangingSpeeds(10.0);
  ASSERT_TRUE(turn.measured());
  EXPECT_NEAR(turn.before(), 1.0, 1e-9);
  EXPECT_NEAR(turn.max_ratio(), 1.2, 1e-9);
  EXPECT_NEAR(turn.min_ratio(), 0.8, 1e-9);
  // Windows only wholly inside the turn: ended at 9.2 s, the last window (8.7-9.2 s) mixes
  // 0.8 and 1.2 (0.96), the first (8-8.5 s) is 0.8.
  const TurnSpeedMeter shorter = TurnAtChangingSpeeds(9.2);
  EXPECT_NEAR(shorter.max_ratio(), (0.3 * 0.8 + 0.2 * 1.2) / 0.5, 1e-9);
  EXPECT_NEAR(shorter.min_ratio(), 0.8, 1e-9);
  // A turn shorter than a window has no ratios.
  EXPECT_FALSE(TurnAtChangingSpeeds(8.4).measured());
}

TEST(TurnSpeedMeter, PackAndUnpackRestoreIt) {
  const TurnSpeedMeter turn = TurnAtChangingSpeeds(9.2);
  std::vector<double> v;
  turn.Pack(v);
  TurnSpeedMeter back;
  size_t pos = 0;
  ASSERT_TRUE(back.Unpack(v, pos));
  EXPECT_EQ(pos, v.size());
  EXPECT_EQ(back.max_ratio(), turn.max_ratio());
  EXPECT_EQ(back.min_ratio(), turn.min_ratio());
  EXPECT_EQ(back.before(), turn.before());
}

}  // namespace
}  // namespace fish::world
