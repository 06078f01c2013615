// fish::tune's sweep and the trial bytes sent between MPI ranks: --vary parsing (values, ranges,
// each refusal's message), the grid's order, a sweep's rows the same on 1 and 3 threads, and a
// trial's exact round trip through EncodeTrial / DecodeTrial.

#include "fish/tune/sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "fish/tune/ranks.h"
#include "fish/tune/trial.h"

namespace fish::tune {
namespace {

const std::string kCruise = std::string(FISH_SOURCE_DIR) + "/config/scenarios/tu_cruise.yaml";

TEST(Sweep, VaryTakesAListOrAnInclusiveRange) {
  auto list = ParseVary("controller.phase_lag_deg=30,60,90");
  ASSERT_TRUE(list.ok()) << list.error().message;
  EXPECT_EQ(list.value().key, "controller.phase_lag_deg");
  EXPECT_EQ(list.value().values, (std::vector<std::string>{"30", "60", "90"}));
  // 0.2 + 3 x 0.1 is 0.5000000000000001 in doubles; STOP is still reached, not skipped.
  auto range = ParseVary("schedule.0.speed=0.2:0.5:0.1");
  ASSERT_TRUE(range.ok()) << range.error().message;
  EXPECT_EQ(range.value().values.size(), 4u);
  EXPECT_EQ(range.value().values[0], "0.2");
  EXPECT_EQ(range.value().values[2], "0.4");
  auto down = ParseVary("k=3:1:-1");
  ASSERT_TRUE(down.ok());
  EXPECT_EQ(down.value().values, (std::vector<std::string>{"3", "2", "1"}));
  auto text = ParseVary("water.model=taylor,lighthill");  // values need not be numbers
  ASSERT_TRUE(text.ok());
  EXPECT_EQ(text.value().values[1], "lighthill");
}

TEST(Sweep, BadVaryIsRefusedWithItsReason) {
  EXPECT_EQ(ParseVary("speed").error().message,
            "--vary speed: expected KEY=V1,V2,... or KEY=START:STOP:STEP");
  EXPECT_EQ(ParseVary("k=1:2").error().message,
            "--vary k=1:2: a range is START:STOP:STEP (three numbers)");
  EXPECT_EQ(ParseVary("k=1:x:1").error().message,
            "--vary k=1:x:1: START:STOP:STEP must be three numbers");
  EXPECT_EQ(ParseVary("k=1:2:-1").error().message,
            "--vary k=1:2:-1: STEP must be non-zero and lead from START to STOP");
  EXPECT_EQ(ParseVary("k=1,,2").error().message, "--vary k=1,,2: an empty value");
}

TEST(Sweep, TheGridIsTheProductWithTheFirstAxisSlowest) {
  const std::vector<SweepAxis> axes{{"a", {"1", "2"}}, {"b", {"x", "y", "z"}}};
  const auto p = GridPoints(axes);
  ASSERT_EQ(p.size(), 6u);
  EXPECT_EQ(p[0], (std::vector<size_t>{0, 0}));
  EXPECT_EQ(p[2], (std::vector<size_t>{0, 2}));
  EXPECT_EQ(p[3], (std::vector<size_t>{1, 0}));
  SweepDef s{kCruise, {"simulation.duration=1"}, axes};
  EXPECT_EQ(PointOverrides(s, p[4]),
            (std::vector<std::string>{"simulation.duration=1", "a=2", "b=y"}));
}

TEST(Sweep, ABadKeyIsRefusedAtTheScenarioBeforeAnyRun) {
  SweepDef s{kCruise, {}, {ParseVary("controller.phase_lagdeg=30,60").value()}};
  auto ok = CheckSweep(s);
  ASSERT_FALSE(ok.ok());
  EXPECT_NE(ok.error().message.find("unknown key 'phase_lagdeg'"), std::string::npos)
      << ok.error().message;
  EXPECT_NE(ok.error().message.find("did you mean 'phase_lag_deg'?"), std::string::npos);
}

TEST(Sweep, TheRowsAreTheSameOnOneAndThreeThreads) {
  SweepDef s{kCruise,
             {"simulation.duration=3"},
             {ParseVary("schedule.0.speed=0.3:0.7:0.2").value(),
              ParseVary("controller.phase_lag_deg=60,120").value()}};
  ASSERT_TRUE(CheckSweep(s).ok());
  const Ranks ranks;
  const std::vector<SweepRun> one = RunSweep(s, ranks, 1), three = RunSweep(s, ranks, 3);
  ASSERT_EQ(one.size(), 6u);
  EXPECT_EQ(SweepCsv(s, one), SweepCsv(s, three));
  EXPECT_EQ(SweepJson(s, one).dump(), SweepJson(s, three).dump());
  // Each row is that point's run: speed command 0.7 swims faster than 0.3 at the same lag.
  for (const SweepRun& r : one) EXPECT_EQ(r.status, "ok") << r.failure;
  EXPECT_GT(one[4].summary["mean_speed_bl_per_s"].get<double>(),
            one[0].summary["mean_speed_bl_per_s"].get<double>());
}

TEST(TrialBytes, ATrialRoundTripsBitForBit) {
  Trial t;
  t.values = {0.1, -3.5e-300, 7};
  t.objective = -0.123456789012345678;
  t.penalty = 2.5;
  t.feasible = true;
  t.status = TrialStatus::kMissingFigure;
  t.failure = "the summary has no value for turns.0.tail_beats";
  t.figures = {1.0, std::numeric_limits<double>::quiet_NaN(), -0.0};
  t.state_hash = "0123456789abcdef";
  const Trial u = DecodeTrial(EncodeTrial(t));
  EXPECT_EQ(u.values, t.values);
  EXPECT_EQ(std::memcmp(&u.objective, &t.objective, sizeof(double)), 0);
  EXPECT_EQ(u.penalty, t.penalty);
  EXPECT_TRUE(u.feasible);
  EXPECT_EQ(u.status, TrialStatus::kMissingFigure);
  EXPECT_EQ(u.failure, t.failure);
  ASSERT_EQ(u.figures.size(), 3u);
  EXPECT_TRUE(std::isnan(u.figures[1]));
  EXPECT_TRUE(std::signbit(u.figures[2]));
  EXPECT_EQ(u.state_hash, t.state_hash);
  EXPECT_THROW(DecodeTrial(EncodeTrial(t).substr(0, 20)), std::runtime_error);
}

TEST(Ranks, OutsideMpirunAJobIsOneRankThatRunsEveryJob) {
  const Ranks ranks;
  EXPECT_EQ(ranks.size(), 1);
  EXPECT_TRUE(ranks.root());
  EXPECT_TRUE(ranks.Check().ok());
  const auto out = ranks.Spread(3, [](const std::vector<size_t>& mine) {
    std::vector<std::string> r;
    for (size_t k : mine) r.push_back(std::to_string(k * 10));
    return r;
  });
  EXPECT_EQ(out, (std::vector<std::string>{"0", "10", "20"}));
  EXPECT_FALSE(ranks.AnyOf(false));
  EXPECT_TRUE(ranks.AnyOf(true));
}

}  // namespace
}  // namespace fish::tune
