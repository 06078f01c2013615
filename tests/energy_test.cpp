// The energy account of a step (sim/src/energy.cpp): it closes to round-off for every water
// model and integrator, its energies are the states' own, and a passive fish in still water
// never gains mechanical energy over a beat (no self-excitation).

#include "fish/sim/energy.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/sim/metrics.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/step.h"
#include "malloc_counter.h"  // counts every heap allocation of this binary
#include "test_fish.h"

namespace fish::sim {
namespace {

// A shipped fish file (config/fish/NAME.yaml), built.
FishModel ShippedModel(const std::string& name) {
  auto def = config::LoadFishFile(std::string(FISH_SOURCE_DIR) + "/config/fish/" + name + ".yaml");
  EXPECT_TRUE(def.ok()) << (def.ok() ? "" : def.error().message);
  auto m = BuildModel(def.value());
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.value();
}

// The water of the shipped scenarios: cruise.yaml's (taylor), lighthill_cruise.yaml's
// (lighthill, mu 0.02) or tu_cruise.yaml's.
StepParams ShippedParams(WaterModel model, Integrator integrator, double dt) {
  StepParams p;
  p.dt = dt;
  p.integrator = integrator;
  p.water.model = model;
  p.water.viscosity = model == WaterModel::kLighthill ? 0.02 : 0.1;
  if (model == WaterModel::kTaylor) {  // cruise.yaml's water and fins, in SI units
    p.water.viscosity = 0;
    p.water.density = 1000;
    p.water.added_mass_beta = 1;
    p.water.taylor.friction_law = SkinFrictionLaw::kTurbulent;
    p.water.taylor.friction_factor = 2;
    p.fins.coefficient = 940;
  }
  return p;
}

// The sum of the works and energies of many steps.
struct Totals {
  StepEnergy sum;
  double largest = 0;      // max over steps and terms of |term|
  double worst_ratio = 0;  // max over steps of |residual| / the step's largest term
  void Add(const StepEnergy& e) {
    const double terms[] = {e.spring,   e.damping,    e.resistive,      e.fins,
                            e.reactive, e.added_mass, e.kinetic_change, e.muscle};
    double step_largest = 0;
    for (double t : terms) step_largest = std::max(step_largest, std::abs(t));
    largest = std::max(largest, step_largest);
    if (step_largest > 0) worst_ratio = std::max(worst_ratio, std::abs(e.residual) / step_largest);
    sum.spring += e.spring;
    sum.damping += e.damping;
    sum.resistive += e.resistive;
    sum.fins += e.fins;
    sum.reactive += e.reactive;
    sum.added_mass += e.added_mass;
    sum.thrust += e.thrust;
    sum.undulation += e.undulation;
    sum.muscle += e.muscle;
    sum.integrator += e.integrator;
    sum.kinetic_change += e.kinetic_change;
    sum.elastic_change += e.elastic_change;
    sum.residual += e.residual;
  }
};

struct Case {
  const char* fish;
  WaterModel water;
  Integrator integrator;
  AddedMassSolver solver;
  double dt;
  bool fins;
};

std::string CaseName(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  // The implicit midpoint and the Rosenbrock-W method always solve in 3 x 3 blocks.
  const bool blocks =
      c.integrator == Integrator::kImplicitMidpoint || c.integrator == Integrator::kRosenbrockW;
  std::string s = std::string(c.fish) + "_" + WaterModelName(c.water) + "_" +
                  (c.integrator == Integrator::kImplicitMidpoint ? "midpoint"
                   : c.integrator == Integrator::kRosenbrockW    ? "rosenbrockw"
                   : c.integrator == Integrator::kSemiImplicit   ? "semi"
                                                                 : "symplectic");
  if (HasReactiveForce(c.water) && !blocks)
    s += c.solver == AddedMassSolver::kWoodbury ? "_woodbury" : "_blockband";
  if (c.fins) s += "_fins";
  return s;
}

// Named in test output by its fish, water and scheme (not its bytes).
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.fish << " dt " << c.dt << (c.fins ? " fins" : "");
}

class EnergyClosure : public ::testing::TestWithParam<Case> {};

// Swims 3 s under a drive of all three segments (fins set at small angles when on), accounting
// every step: each step's residual is round-off against its largest term, the run's summed
// residual round-off against the largest summed term, and the account's energies at the step's
// start are the states' own (metrics.h), the next step's start its end.
TEST_P(EnergyClosure, ResidualIsRoundOffWhileSwimming) {
  const Case& c = GetParam();
  const FishModel m = ShippedModel(c.fish);
  StepParams p = ShippedParams(c.water, c.integrator, c.dt);
  p.added_mass_solver = c.solver;
  p.fins.enabled = c.fins;
  Workspace ws(m);
  EnergyScratch scratch(m);
  SineDrive d;
  d.frequency_hz = 1.8;
  d.ramp_s = 0.5;
  d.front_depth = 0.3;
  FishState s = RestState(m), before = s;
  Totals t;
  std::vector<double> rest = NaturalRestLengths(m);
  double prev_end_kinetic = -1, prev_end_elastic = -1, worst_state_gap = 0;
  const int steps = static_cast<int>(std::llround(3.0 / c.dt));
  for (int k = 0; k < steps; ++k) {
    before = s;
    const StepStatus st = Step(m, p, SineDriveCommand(d, s.time), FinCommand{0.1, -0.05}, s, ws);
    ASSERT_TRUE(st.ok()) << st.Describe(m);
    const StepEnergy e = AccountStepEnergy(m, p, before, s, ws, scratch);
    t.Add(e);
    // The account's start energies are the state's; start + change is the next start.
    MuscleRestLengths(m, before.activation, rest);
    const double scale = e.kinetic + e.elastic;
    worst_state_gap =
        std::max({worst_state_gap, std::abs(e.kinetic - KineticEnergy(m, before)) / scale,
                  std::abs(e.elastic - ElasticEnergy(m, before, rest)) / scale});
    if (prev_end_kinetic >= 0)
      worst_state_gap = std::max({worst_state_gap, std::abs(e.kinetic - prev_end_kinetic) / scale,
                                  std::abs(e.elastic - prev_end_elastic) / scale});
    prev_end_kinetic = e.kinetic + e.kinetic_change;
    prev_end_elastic = e.elastic + e.elastic_change;
  }
  const StepEnergy& sum = t.sum;
  const double largest_total =
      std::max({std::abs(sum.muscle), std::abs(sum.damping), std::abs(sum.resistive),
                std::abs(sum.spring), std::abs(sum.reactive), std::abs(sum.added_mass)});
  std::printf(
      "%s: muscle %.6g spring %.6g damping %.6g resistive %.6g fins %.6g reactive %.6g "
      "added_mass %.6g integrator %.6g dT %.6g dU %.6g residual %.3g (worst step ratio %.3g)\n",
      CaseName({c, 0}).c_str(), sum.muscle, sum.spring, sum.damping, sum.resistive, sum.fins,
      sum.reactive, sum.added_mass, sum.integrator, sum.kinetic_change, sum.elastic_change,
      sum.residual, t.worst_ratio);
  // The fish really swims: the muscles work and the water takes it.
  EXPECT_GT(sum.muscle, 0);
  EXPECT_LT(sum.resistive, 0);
  EXPECT_LT(sum.damping, 0);
  if (c.fins) {
    EXPECT_NE(sum.fins, 0);
  }
  if (HasReactiveForce(c.water)) {
    EXPECT_NE(sum.reactive, 0);
    EXPECT_NE(sum.added_mass, 0);
    // The reactive water's work splits into the thrust's (positive: the fish is pushed ahead)
    // and the undulation's (negative: the body works on the water), exactly (no current).
    EXPECT_GT(sum.thrust, 0);
    EXPECT_LT(sum.undulation, 0);
    EXPECT_LT(std::abs(sum.reactive + sum.added_mass - sum.thrust - sum.undulation),
              1e-10 * largest_total);
  } else {
    EXPECT_EQ(sum.thrust, 0);
    EXPECT_EQ(sum.undulation, 0);
  }
  EXPECT_LT(t.worst_ratio, 1e-9);
  EXPECT_LT(std::abs(sum.residual), 1e-10 * largest_total);
  // The budget form: dT + dU = the sources and sinks, to the same residual.
  const double budget = sum.muscle + sum.damping + sum.resistive + sum.fins + sum.reactive +
                        sum.added_mass + sum.integrator;
  EXPECT_LT(std::abs(sum.kinetic_change + sum.elastic_change - budget - sum.residual),
            1e-10 * largest_total);
  EXPECT_LT(worst_state_gap, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    EveryWaterModelAndIntegrator, EnergyClosure,
    ::testing::Values(Case{"tu", WaterModel::kTu, Integrator::kSemiImplicit,
                           AddedMassSolver::kWoodbury, 0.002, false},
                      Case{"tu", WaterModel::kTu, Integrator::kSymplectic,
                           AddedMassSolver::kWoodbury, 0.0005, false},
                      Case{"tu", WaterModel::kTu, Integrator::kSemiImplicit,
                           AddedMassSolver::kWoodbury, 0.002, true},
                      Case{"tu_lighthill", WaterModel::kLighthill, Integrator::kSemiImplicit,
                           AddedMassSolver::kWoodbury, 0.00025, true},
                      Case{"tu_lighthill", WaterModel::kLighthill, Integrator::kSemiImplicit,
                           AddedMassSolver::kBlockBand, 0.00025, false},
                      Case{"tu_lighthill", WaterModel::kLighthill, Integrator::kSymplectic,
                           AddedMassSolver::kWoodbury, 0.0001, true},
                      Case{"tu_lighthill", WaterModel::kLighthill, Integrator::kSymplectic,
                           AddedMassSolver::kBlockBand, 0.0001, false},
                      Case{"tu_25cm", WaterModel::kTaylor, Integrator::kSemiImplicit,
                           AddedMassSolver::kWoodbury, 0.00025, true},
                      Case{"tu_25cm", WaterModel::kTaylor, Integrator::kSymplectic,
                           AddedMassSolver::kWoodbury, 0.0001, false},
                      Case{"tu", WaterModel::kTu, Integrator::kImplicitMidpoint,
                           AddedMassSolver::kWoodbury, 0.004, true},
                      Case{"tu_lighthill", WaterModel::kLighthill, Integrator::kImplicitMidpoint,
                           AddedMassSolver::kWoodbury, 0.001, true},
                      Case{"tu_25cm", WaterModel::kTaylor, Integrator::kImplicitMidpoint,
                           AddedMassSolver::kWoodbury, 0.002, true},
                      Case{"tu_25cm", WaterModel::kTaylor, Integrator::kImplicitMidpoint,
                           AddedMassSolver::kWoodbury, 0.004, false},
                      Case{"tu", WaterModel::kTu, Integrator::kRosenbrockW,
                           AddedMassSolver::kWoodbury, 0.004, true},
                      Case{"tu_lighthill", WaterModel::kLighthill, Integrator::kRosenbrockW,
                           AddedMassSolver::kWoodbury, 0.001, true},
                      Case{"tu_25cm", WaterModel::kTaylor, Integrator::kRosenbrockW,
                           AddedMassSolver::kWoodbury, 0.004, true},
                      Case{"tu_25cm", WaterModel::kTaylor, Integrator::kRosenbrockW,
                           AddedMassSolver::kWoodbury, 0.008, false}),
    CaseName);

// The closure is no identity: the same step accounted as another scheme would have applied its
// forces (the semi-implicit units' k r' taken as symplectic Euler's k r; Lighthill's step without
// its added mass and reactive force) leaves a residual far above round-off.
TEST(EnergyAccount, AnAccountOfAnotherSchemeDoesNotClose) {
  for (const char* fish : {"tu", "tu_lighthill"}) {
    const bool lighthill = std::string(fish) == "tu_lighthill";
    const FishModel m = ShippedModel(fish);
    const StepParams p = ShippedParams(lighthill ? WaterModel::kLighthill : WaterModel::kTu,
                                       Integrator::kSemiImplicit, lighthill ? 0.00025 : 0.002);
    Workspace ws(m);
    EnergyScratch scratch(m);
    SineDrive d;
    d.frequency_hz = 1.8;
    d.ramp_s = 0.5;
    FishState s = RestState(m);
    const int warmup = lighthill ? 4000 : 500;
    for (int k = 0; k < warmup; ++k)
      ASSERT_TRUE(Step(m, p, SineDriveCommand(d, s.time), s, ws).ok());
    const FishState before = s;
    ASSERT_TRUE(Step(m, p, SineDriveCommand(d, s.time), s, ws).ok());
    const StepEnergy right = AccountStepEnergy(m, p, before, s, ws, scratch);
    StepParams other = p;
    if (lighthill)
      other.water.model = WaterModel::kTu;
    else
      other.integrator = Integrator::kSymplectic;
    const StepEnergy wrong = AccountStepEnergy(m, other, before, s, ws, scratch);
    EXPECT_GT(std::abs(wrong.residual), 1e4 * std::abs(right.residual)) << fish;
    EXPECT_GT(std::abs(wrong.residual), 1e-6 * std::abs(right.kinetic_change)) << fish;
  }
}

// Lighthill's water with Tu's scheme, and the shipped Taylor water with the Rosenbrock-W method.
TEST(EnergyAccount, AllocatesNothing) {
  if (!fish::testing::kCountingAllocations) GTEST_SKIP() << "allocations are not counted here";
  for (const bool shipped : {false, true}) {
    const FishModel m = ShippedModel(shipped ? "tu_25cm" : "tu_lighthill");
    StepParams p = shipped
                       ? ShippedParams(WaterModel::kTaylor, Integrator::kRosenbrockW, 0.008)
                       : ShippedParams(WaterModel::kLighthill, Integrator::kSemiImplicit, 0.00025);
    p.fins.enabled = true;
    Workspace ws(m);
    EnergyScratch scratch(m);
    FishState s = RestState(m), before = s;
    SineDrive d;
    double sum = 0;
    const long start = fish::testing::g_allocations.load();
    for (int k = 0; k < 200; ++k) {
      before = s;
      ASSERT_TRUE(Step(m, p, SineDriveCommand(d, s.time), s, ws).ok());
      sum += AccountStepEnergy(m, p, before, s, ws, scratch).muscle;
    }
    EXPECT_EQ(fish::testing::g_allocations.load(), start) << sum << (shipped ? " taylor" : "");
  }
}

// A held activation does no muscle work; a change at fixed shape does exactly the spring
// energy's change.
TEST(EnergyAccount, MuscleWorkIsTheSpringEnergyChangeOfTheRestLengths) {
  const FishModel m = ShippedModel("tu");
  const StepParams p = ShippedParams(WaterModel::kTu, Integrator::kSemiImplicit, 0.002);
  Workspace ws(m);
  EnergyScratch scratch(m);
  FishState s = RestState(m);
  MuscleCommand held;
  held.at(1, Side::kLeft) = 0.7;
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(Step(m, p, held, s, ws).ok());
  FishState before = s;
  ASSERT_TRUE(Step(m, p, held, s, ws).ok());
  EXPECT_EQ(AccountStepEnergy(m, p, before, s, ws, scratch).muscle, 0.0);
  MuscleCommand next = held;
  next.at(2, Side::kRight) = 0.4;
  before = s;
  ASSERT_TRUE(Step(m, p, next, s, ws).ok());
  const StepEnergy e = AccountStepEnergy(m, p, before, s, ws, scratch);
  std::vector<double> old_rest = NaturalRestLengths(m), new_rest = old_rest;
  MuscleRestLengths(m, held, old_rest);
  MuscleRestLengths(m, next, new_rest);
  const double expected = ElasticEnergy(m, before, new_rest) - ElasticEnergy(m, before, old_rest);
  EXPECT_GT(expected, 0);
  EXPECT_NEAR(e.muscle, expected, 1e-10 * std::abs(expected));
}

// ---- No self-excitation -------------------------------------------------------------------

// A passive fish: the rest pose bent into a C, every node moved by up to 1 % of the body length
// and kicked by up to 0.1 body lengths / s (seeded), gliding forward at `glide_bl` BL/s.
FishState PerturbedState(const FishModel& m, unsigned seed, double glide_bl) {
  FishState s = RestState(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double L = m.body_length;
  for (int i = 0; i < m.num_nodes(); ++i) {
    const double along = -s.positions(i, 0) / L;  // 0 at the nose, 1 at the tail edge
    s.positions(i, 2) += 0.05 * L * along * along;
    for (int a = 0; a < 3; ++a) {
      s.positions(i, a) += 0.01 * L * u(rng);
      s.velocities(i, a) = 0.1 * L * u(rng);
    }
    s.velocities(i, 0) += glide_bl * L;
  }
  return s;
}

// The largest gain of mechanical energy E = T + U + T_water over any window of `window_s`
// (E sampled at every step's start), relative to E at the start; the run fails (returns +inf)
// if a step fails.
struct PassiveRun {
  double worst_gain = -INFINITY;       // max over t of (E(t + window) - E(t)) / E(t)
  double worst_step_gain = -INFINITY;  // the same over one step
  double final_ratio = 0;              // E(end) / E(0)
  std::string failure;
};

PassiveRun RunPassive(const FishModel& m, const StepParams& p, double seconds, double window_s,
                      unsigned seed, double glide_bl) {
  PassiveRun r;
  Workspace ws(m);
  EnergyScratch scratch(m);
  FishState s = PerturbedState(m, seed, glide_bl), before = s;
  const int steps = static_cast<int>(std::llround(seconds / p.dt));
  const int window = static_cast<int>(std::llround(window_s / p.dt));
  std::vector<double> e(static_cast<size_t>(steps));
  for (int k = 0; k < steps; ++k) {
    before = s;
    const StepStatus st = Step(m, p, MuscleCommand{}, s, ws);
    if (!st.ok()) {
      r.failure = st.Describe(m);
      r.worst_gain = INFINITY;
      return r;
    }
    const StepEnergy a = AccountStepEnergy(m, p, before, s, ws, scratch);
    e[static_cast<size_t>(k)] = a.kinetic + a.elastic + a.water_kinetic;
  }
  const double e0 = e.front();
  for (int k = 0; k + 1 < steps; ++k) {
    const auto i = static_cast<size_t>(k);
    r.worst_step_gain = std::max(r.worst_step_gain, (e[i + 1] - e[i]) / e[i]);
    if (k + window < steps)
      r.worst_gain = std::max(r.worst_gain, (e[i + static_cast<size_t>(window)] - e[i]) / e[i]);
  }
  r.final_ratio = e.back() / e0;
  return r;
}

struct PassiveCase {
  const char* fish;
  WaterModel water;
  Integrator integrator;
  std::vector<double> dts;
  std::vector<double> betas;
};

// The property over a grid: for each dt and beta, a fish gliding at 1 BL/s (seed 1) and one
// without a glide (seed 2, only the bend and the kicks), E never rises over a beat-length window
// (0.5 s: the shipped cruises beat at 1.7-1.9 Hz) by more than 1e-9 of E at the window's start,
// and falls overall. Single steps may gain (the schemes take the springs' elongation at t: up to
// 55 % in one step at dt 0.75 ms in Lighthill's water), windows never do. The grids end below
// each scheme's stability limit for these states: beyond it the first steps tear the body
// (docs/energy.md, No self-excitation), which is instability, not self-excitation.
void ExpectNoSelfExcitation(const PassiveCase& c) {
  const FishModel m = ShippedModel(c.fish);
  for (double dt : c.dts)
    for (double beta : c.betas)
      for (unsigned seed : {1u, 2u}) {
        StepParams p = ShippedParams(c.water, c.integrator, dt);
        p.water.added_mass_beta = beta;
        const double glide_bl = seed == 1 ? 1.0 : 0.0;
        const PassiveRun r = RunPassive(m, p, 3.0, 0.5, seed, glide_bl);
        std::printf(
            "%s %s %s dt %.6g beta %.2f glide %.0f BL/s: window gain %.3g, step gain "
            "%.3g, E(3 s)/E(0) %.4f %s\n",
            c.fish, WaterModelName(c.water), IntegratorName(c.integrator), dt, beta, glide_bl,
            r.worst_gain, r.worst_step_gain, r.final_ratio, r.failure.c_str());
        EXPECT_TRUE(r.failure.empty()) << r.failure;
        EXPECT_LE(r.worst_gain, 1e-9) << "dt " << dt << " beta " << beta << " seed " << seed;
        EXPECT_LT(r.final_ratio, 1.0);
      }
}

TEST(NoSelfExcitation, PassiveFishInTusWaterSemiImplicit) {
  ExpectNoSelfExcitation({"tu",
                          WaterModel::kTu,
                          Integrator::kSemiImplicit,
                          {0.0005, 0.001, 0.002, 0.004, 0.006},
                          {0.0}});
}

TEST(NoSelfExcitation, PassiveFishInTusWaterSymplectic) {
  ExpectNoSelfExcitation({"tu",
                          WaterModel::kTu,
                          Integrator::kSymplectic,
                          {0.0001, 0.00025, 0.0005, 0.001, 0.002, 0.003},
                          {0.0}});
}

TEST(NoSelfExcitation, PassiveFishInLighthillsWaterSemiImplicit) {
  ExpectNoSelfExcitation({"tu_lighthill",
                          WaterModel::kLighthill,
                          Integrator::kSemiImplicit,
                          {0.0000625, 0.000125, 0.00025, 0.0005, 0.00075},
                          {0.0, 0.25, 0.5, 0.75, 1.0}});
}

TEST(NoSelfExcitation, PassiveFishInTusWaterImplicitMidpoint) {
  ExpectNoSelfExcitation({"tu",
                          WaterModel::kTu,
                          Integrator::kImplicitMidpoint,
                          {0.0005, 0.001, 0.002, 0.004, 0.006},
                          {0.0}});
}

TEST(NoSelfExcitation, PassiveFishInLighthillsWaterImplicitMidpoint) {
  ExpectNoSelfExcitation({"tu_lighthill",
                          WaterModel::kLighthill,
                          Integrator::kImplicitMidpoint,
                          {0.00025, 0.0005, 0.001, 0.002, 0.004},
                          {0.0, 0.5, 1.0}});
}

TEST(NoSelfExcitation, PassiveFishInTaylorsWaterImplicitMidpoint) {
  ExpectNoSelfExcitation({"tu_25cm",
                          WaterModel::kTaylor,
                          Integrator::kImplicitMidpoint,
                          {0.0005, 0.001, 0.002, 0.004},
                          {1.0}});
}

// The Rosenbrock-W method in each water: to 10 ms in Taylor's (the implicit midpoint's passive
// fish tears from 6 ms there, docs/results.md).
TEST(NoSelfExcitation, PassiveFishInTaylorsWaterRosenbrockW) {
  ExpectNoSelfExcitation({"tu_25cm",
                          WaterModel::kTaylor,
                          Integrator::kRosenbrockW,
                          {0.0005, 0.001, 0.002, 0.004, 0.006, 0.008, 0.010},
                          {1.0}});
}

TEST(NoSelfExcitation, PassiveFishInTusWaterRosenbrockW) {
  ExpectNoSelfExcitation({"tu",
                          WaterModel::kTu,
                          Integrator::kRosenbrockW,
                          {0.0005, 0.001, 0.002, 0.004, 0.006, 0.008},
                          {0.0}});
}

TEST(NoSelfExcitation, PassiveFishInLighthillsWaterRosenbrockW) {
  ExpectNoSelfExcitation({"tu_lighthill",
                          WaterModel::kLighthill,
                          Integrator::kRosenbrockW,
                          {0.00025, 0.0005, 0.001, 0.002, 0.004, 0.006},
                          {0.0, 0.5, 1.0}});
}

TEST(NoSelfExcitation, PassiveFishInLighthillsWaterSymplectic) {
  ExpectNoSelfExcitation({"tu_lighthill",
                          WaterModel::kLighthill,
                          Integrator::kSymplectic,
                          {0.0000625, 0.000125, 0.00025, 0.0005},
                          {0.0, 0.5, 1.0}});
}

}  // namespace
}  // namespace fish::sim
