// Taylor's water against real fish (issue 11; docs/water.md, Targets): the glide, the steady
// cruise, a routine turn and the C-start, each on the shipped Taylor-water scenario it names
// (robustness to a millionth of a body length, of every shipped scenario: robustness_test.cpp).

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/sim/metrics.h"
#include "fish/world/run.h"
#include "fish/world/summary.h"
#include "fish/world/world.h"

namespace {

const std::string kScenarios = std::string(FISH_SOURCE_DIR) + "/config/scenarios/";

fish::config::ScenarioDef Load(const std::string& name) {
  auto sc = fish::config::LoadScenarioFile(kScenarios + name);
  EXPECT_TRUE(sc.ok()) << (sc.ok() ? "" : sc.error().message);
  EXPECT_TRUE(sc.value().warnings.empty());
  return sc.value();
}

// The fish's centre of mass, tail offset and heading every 10 ms of a whole run.
struct Trace {
  bool complete = false;
  double body_length = 0;
  double sample_dt = 0.01;  // s between samples
  std::vector<double> t;
  std::vector<fish::sim::Vec3> com;
  std::vector<double> tail_offset_bl;  // the tail's offset from the body's axis
  std::vector<double> yaw_deg;         // the body frame's heading, unwrapped
  std::vector<fish::sim::TurnRecord> turns;
  nlohmann::ordered_json summary;  // the fish's summary figures at the end

  // Tail beats up to time b: the tail's swings from below -0.01 to above +0.01 BL.
  int BeatsUntil(double b) const {
    int beats = 0;
    bool armed = false;
    for (size_t k = 0; k < t.size() && t[k] <= b; ++k) {
      if (tail_offset_bl[k] < -0.01) armed = true;
      if (armed && tail_offset_bl[k] > 0.01) {
        ++beats;
        armed = false;
      }
    }
    return beats;
  }

  // The sample nearest time s (s >= 0).
  size_t Index(double s) const {
    return std::min(t.size() - 1, static_cast<size_t>(std::lround(s / sample_dt)));
  }
  // Mean horizontal speed over [a, b], body lengths / s.
  double Speed(double a, double b) const {
    const auto at = [&](double s) { return Index(s); };
    const fish::sim::Vec3 d = com[at(b)] - com[at(a)];
    return std::hypot(d.x(), d.z()) / (t[at(b)] - t[at(a)]) / body_length;
  }
};

Trace RunTrace(const fish::config::ScenarioDef& sc) {
  auto world = fish::world::World::Create(sc);
  EXPECT_TRUE(world.ok());
  fish::world::World& w = world.value();
  const double dt = w.params().dt;
  // A sample every 10 ms where the step divides it, else every step.
  auto every = std::max<std::int64_t>(1, std::llround(0.01 / dt));
  if (std::abs(static_cast<double>(every) * dt - 0.01) > 1e-12) every = 1;
  const auto steps = static_cast<std::int64_t>(std::llround(sc.simulation.duration_s / dt));
  Trace tr;
  tr.sample_dt = static_cast<double>(every) * dt;
  tr.body_length = w.fish(0).model().body_length;
  double prev_yaw = 0;  // radians, the last sample's yaw
  for (std::int64_t k = 0; k <= steps; ++k) {
    if (k > 0 && !w.Step().ok()) return tr;
    if (k % every != 0) continue;
    const fish::sim::FishState& s = w.fish(0).state();
    const auto& m = w.fish(0).model();
    const fish::sim::Attitude a = fish::sim::ComputeAttitude(fish::sim::ComputeBodyFrame(m, s));
    tr.t.push_back(static_cast<double>(k) * dt);
    tr.com.push_back(fish::sim::CenterOfMass(m, s));
    tr.tail_offset_bl.push_back(fish::sim::TailLateralOffset(m, s) / tr.body_length);
    const double deg = 180 / std::numbers::pi;
    tr.yaw_deg.push_back(tr.yaw_deg.empty()
                             ? a.yaw * deg
                             : tr.yaw_deg.back() + fish::sim::AngleStep(prev_yaw, a.yaw) * deg);
    prev_yaw = a.yaw;
  }
  tr.turns = w.fish(0).controller().turns();
  tr.summary = fish::world::FishSummary(w, 0);
  tr.complete = true;
  return tr;
}

TEST(TaylorWater, GlideFromCruiseNearOneBodyLengthPerSecondHalvesInTwoToSevenSeconds) {
  // Real fish of this shape (drag coefficient on wetted area 0.0075-0.03): 2-7 s.
  const Trace tr = RunTrace(Load("glide.yaml"));
  ASSERT_TRUE(tr.complete);
  const double u0 = tr.Speed(11, 12);  // the last second of the cruise; the glide starts at 12 s
  EXPECT_GT(u0, 0.8);
  EXPECT_LT(u0, 1.2);
  double half = -1;
  for (double s = 12.25; s + 0.25 <= 22; s += 0.05)
    if (tr.Speed(s - 0.25, s + 0.25) < 0.5 * u0) {
      half = s - 12;
      break;
    }
  EXPECT_GE(half, 2.0) << "from " << u0 << " BL/s";
  EXPECT_LE(half, 7.0) << "from " << u0 << " BL/s";
}

TEST(TaylorWater, AStartFromRestReachesNinetyPercentOfCruiseWithinThreeSecondsAndSixBeats) {
  // Issue 11's start target; real fish reach cruise within a few beats (routine accelerations
  // about 1-1.5 BL/s^2 in eels). The speed hold makes it (docs/water.md, Start); open loop the
  // same fish takes 5.1 s.
  fish::config::ScenarioDef sc = Load("cruise.yaml");
  sc.simulation.duration_s = 8;
  const Trace tr = RunTrace(sc);
  ASSERT_TRUE(tr.complete);
  const double cruise = tr.Speed(6, 8);
  EXPECT_GT(cruise, 1.0);  // it is cruising (1.55 BL/s at 6-8 s)
  double t90 = -1;
  for (double s = 0.25; s + 0.25 <= 8; s += 0.05)
    if (tr.Speed(s - 0.25, s + 0.25) >= 0.9 * cruise) {
      t90 = s;
      break;
    }
  ASSERT_GT(t90, 0);
  EXPECT_LE(t90, 3.0) << "cruise " << cruise << " BL/s";
  EXPECT_LE(tr.BeatsUntil(t90), 6) << "at " << t90 << " s";
  // And it settles there rather than overshooting: never more than 5 % above the cruise.
  for (double s = 0.25; s + 0.25 <= 8; s += 0.05)
    EXPECT_LE(tr.Speed(s - 0.25, s + 0.25), 1.05 * cruise) << "at " << s << " s";
}

TEST(TaylorWater, RoutineTurnIsNotASprint) {
  // Issue 11 asks 0.5-1.1 x the speed before the turn (lighthill's turn_left reaches 3.6 x).
  // With the turn eased in over 0.25 s it stays in 0.82-1.08 x over half-second windows, each
  // way (docs/water.md, Targets; without the ease the onset alone reaches up to 1.3 x).
  for (const char* name : {"turn_left.yaml", "turn_right.yaml"}) {
    const auto sc = Load(name);
    const Trace tr = RunTrace(sc);
    ASSERT_TRUE(tr.complete) << name;
    ASSERT_EQ(tr.turns.size(), 1u) << name;
    const fish::sim::TurnRecord& turn = tr.turns[0];
    ASSERT_TRUE(turn.ended) << name;
    ASSERT_GT(turn.end_s, turn.start_s + 1) << name;  // the windows below cover a real turn
    EXPECT_NEAR(std::abs(turn.achieved_deg), 180, 5) << name;
    const double before = tr.Speed(turn.start_s - 1, turn.start_s);
    // Speed over each half second of the turn (a cruising tail beat).
    double lo = 1e9, hi = 0;
    for (double s = turn.start_s + 0.25; s + 0.25 <= turn.end_s; s += 0.1) {
      const double u = tr.Speed(s - 0.25, s + 0.25);
      EXPECT_GE(u, 0.5 * before) << name << " at " << s << " s";
      EXPECT_LE(u, 1.1 * before) << name << " at " << s << " s";
      lo = std::min(lo, u / before);
      hi = std::max(hi, u / before);
    }
    // The summary's figures measure the same, over a window ending at every 10 ms bin instead
    // of every 0.1 s here: as wide a range or a little wider, within 0.01. With 4 ms steps a bin
    // closes at the first step past its end, so the summary's windows sit up to a step (4 ms)
    // from these: the speed before within 1e-4 of it (measured 1e-5), the range's ends within
    // 0.002 (measured 0.0009).
    const auto& t = tr.summary["turns"][0];
    ASSERT_TRUE(t["speed_ratio_max"].is_number()) << name;
    EXPECT_NEAR(t["speed_before_bl_per_s"].get<double>(), before, 1e-4 * before) << name;
    const double max = t["speed_ratio_max"], min = t["speed_ratio_min"];
    EXPECT_GE(max, hi - 0.002) << name;
    EXPECT_LE(max, hi + 0.01) << name;
    EXPECT_LE(min, lo + 0.002) << name;
    EXPECT_GE(min, lo - 0.01) << name;
    EXPECT_LE(max, 1.1) << name;
    EXPECT_GE(min, 0.5) << name;
    // The turn's duration is steps x dt, like every time (end minus start read
    // 2.8435000000000006 s in turn_left.yaml).
    const double dt = sc.simulation.dt_s, d = t["duration_s"];
    EXPECT_EQ(d, static_cast<double>(std::llround(d / dt)) * dt) << std::setprecision(17) << d;
  }
}

TEST(TaylorWater, CStartTurnsThirtyToOneEightyDegreesNearsPeakSpeedWithinTwoTenthsOfASecond) {
  // Domenici & Blake 1997: a heading change of 30-180 degrees, peak speed within about 0.2 s of
  // the start, the centre of mass on a radius under 0.3 BL in stages 1-2 (docs/water.md,
  // C-start). The stroke starts at 0.5 s; speeds are 10 ms chords. After the stroke the fish
  // coasts on a plateau that wobbles by about 2 % with the tail, so "peak" is when the speed
  // first comes within 5 % of its largest value in the first second. The turn is the heading's
  // mean over the last 0.3 s of the 2 s run, once the fish coasts straight, from its start.
  const Trace tr = RunTrace(Load("cstart.yaml"));
  ASSERT_TRUE(tr.complete) << "the C-start must keep the body right side out";
  const double t0 = 0.5;
  double peak = 0;
  for (double s = t0; s + 0.01 <= t0 + 1.0; s += 0.01) peak = std::max(peak, tr.Speed(s, s + 0.01));
  double at = -1;
  for (double s = t0; s + 0.01 <= t0 + 1.0 && at < 0; s += 0.01)
    if (tr.Speed(s, s + 0.01) >= 0.95 * peak) at = s + 0.005 - t0;
  EXPECT_GT(peak, 2.0);
  EXPECT_LE(at, 0.2) << "peak " << peak << " BL/s";
  // Circumradius of the centre of mass at 0, 0.1 and 0.2 s after the start, in the horizontal.
  const auto p = [&](double s) {
    const fish::sim::Vec3& c = tr.com[tr.Index(s)];
    return std::array<double, 2>{c.x(), c.z()};
  };
  const auto a = p(t0), b = p(t0 + 0.1), c = p(t0 + 0.2);
  const auto dist = [](std::array<double, 2> u, std::array<double, 2> v) {
    return std::hypot(u[0] - v[0], u[1] - v[1]);
  };
  const double area2 = std::abs((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]));
  ASSERT_GT(area2, 0);
  const double radius = dist(a, b) * dist(b, c) * dist(a, c) / (2 * area2) / tr.body_length;
  EXPECT_LT(radius, 0.3);
  const size_t start = tr.Index(t0);
  double coast = 0;
  int n = 0;
  for (size_t k = 0; k < tr.t.size(); ++k)
    if (tr.t[k] >= tr.t.back() - 0.3) coast += tr.yaw_deg[k], ++n;
  const double turn = coast / n - tr.yaw_deg[start];
  EXPECT_GE(turn, 30.0);
  EXPECT_LE(turn, 180.0);
}

TEST(TaylorWater, WithoutItsFinRaysTheCStartFoldsTheTailFinThroughItsRingAndIsRefused) {
  // tu_25cm.yaml's last four units are the fin rays (ring 4 to the fin's far edge). Without them
  // the shipped stroke swings the tail fin's edge through the plane of ring 5 and folds it
  // forward against the body (a cell turned inside out; no unit changes its length): the step
  // fails there.
  fish::config::ScenarioDef sc = Load("cstart.yaml");
  for (int k = 0; k < 4; ++k) {
    const auto& u = sc.fish.units.back();
    ASSERT_TRUE(u.i >= 13 && u.i <= 16 && (u.j == 21 || u.j == 22)) << "a fin ray";
    sc.fish.units.pop_back();
  }
  auto world = fish::world::World::Create(sc);
  ASSERT_TRUE(world.ok());
  fish::world::WorldStepStatus st;
  while (world.value().time() < 1.0 && (st = world.value().Step()).ok()) {
  }
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.status.kind, fish::sim::FailureKind::kInverted);
  EXPECT_EQ(st.status.node, 0) << "the tail fin's edge";
  EXPECT_GT(st.status.time, 0.5);
  EXPECT_LT(st.status.time, 0.7) << "within the stroke";
}

TEST(TaylorWater, SteadySwimsHaveTheStrideStrouhalAmplitudeSlipAndFroudeEfficiencyOfARealFish) {
  // Real fish (docs/water.md, Targets): stride 0.5-0.8 BL per beat, Strouhal 0.2-0.4 from the
  // tail tip's world-frame excursion, excursion 0.1-0.3 BL, slip 0.6-0.85, Froude efficiency
  // 0.6-0.9; at a detected steady state; at every shipped swim command: the cruise's (0.6), the
  // glide's cruise (0.45) and the sprint's (1).
  for (const char* name : {"cruise.yaml", "glide.yaml", "sprint.yaml"}) {
    fish::world::RunOptions opt;
    opt.out_dir = (std::filesystem::path(::testing::TempDir()) /
                   ("water_targets_" + std::to_string(getpid()) + "_" + name))
                      .string();
    const auto s = fish::world::RunScenario(Load(name), opt).value().summary;
    ASSERT_TRUE(s["complete"].get<bool>()) << name;
    ASSERT_TRUE(s["steady"].get<bool>()) << name;
    const double stride = s["stride_length_bl"], st = s["strouhal_world"];
    const double excursion = s["tail_excursion_bl"];
    EXPECT_GE(stride, 0.5) << name;
    EXPECT_LE(stride, 0.8) << name;
    EXPECT_GE(st, 0.2) << name;
    EXPECT_LE(st, 0.4) << name;
    EXPECT_GE(excursion, 0.1) << name;
    EXPECT_LE(excursion, 0.3) << name;
    ASSERT_TRUE(s["slip"].is_number()) << name;
    EXPECT_GE(s["slip"].get<double>(), 0.6) << name;
    EXPECT_LE(s["slip"].get<double>(), 0.85) << name;
    ASSERT_TRUE(s["energy"]["froude_efficiency"].is_number()) << name;
    const double froude = s["energy"]["froude_efficiency"];
    EXPECT_GE(froude, 0.6) << name;
    EXPECT_LE(froude, 0.9) << name;
  }
}

TEST(TaylorWater, AFishRunInWaterItWasNotCalibratedForIsWarnedAbout) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                                    ("water_targets_" + std::to_string(getpid()) + "_warn");
  std::filesystem::create_directories(dir);
  const std::string fish = std::string(FISH_SOURCE_DIR) + "/config/fish/tu_25cm.yaml";
  auto load = [&](const std::string& water, double dt) {
    std::ofstream(dir / "s.yaml") << "fish: " << fish << "\nsimulation: {dt: " << dt
                                  << ", duration: 1}\nwater: " << water
                                  << "\ncontroller: {}\nschedule: [{at: 0, action: glide}]\n"
                                     "output: {every: 100}\n";
    auto sc = fish::config::LoadScenarioFile((dir / "s.yaml").string());
    EXPECT_TRUE(sc.ok()) << (sc.ok() ? "" : sc.error().message);
    return sc.value();
  };
  // Its own water at its own step: no warning; the model defaults to the fish's.
  const auto own = load("{density: 1000}", 0.0005);
  EXPECT_EQ(own.water.model, fish::sim::WaterModel::kTaylor);
  EXPECT_TRUE(own.warnings.empty());
  const auto other = load("{model: lighthill, viscosity: 64}", 0.0005);
  ASSERT_EQ(other.warnings.size(), 1u);
  EXPECT_NE(other.warnings[0].find("calibrated for water.model taylor"), std::string::npos);
  const auto coarse = load("{model: taylor}", 0.001);
  ASSERT_EQ(coarse.warnings.size(), 1u);
  EXPECT_NE(coarse.warnings[0].find("dt <= 5e-04 s"), std::string::npos) << coarse.warnings[0];
}

}  // namespace
