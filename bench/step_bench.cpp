// Steps per second for one fish, each integrator, with water and muscles active.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <vector>

#include "fish/sim/default_fish.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/step.h"
#include "fish/sim/unit_force.h"
#include "fish/sim/water_force.h"

namespace {

using namespace fish::sim;

void BM_Step(benchmark::State& bench, Integrator integrator, WaterModel water) {
  const FishModel model = BuildModel(DefaultFishDef()).value();
  StepParams params;
  params.integrator = integrator;
  params.water.viscosity = 1.0;
  params.water.model = water;
  SineDrive drive;
  drive.front_depth = 0.3;  // all three segments active
  Workspace ws(model);
  FishState state = RestState(model);
  // Start from a swimming, deformed body, not the rest pose.
  for (int k = 0; k < 1000; ++k)
    Step(model, params, SineDriveCommand(drive, state.time), state, ws);
  const FishState start = state;
  // Back to the swimming start every kRestartSteps steps (100 s at dt 0.01): the loop measures a
  // step of a swimming fish, not thousands of seconds of one trajectory. (The uncalibrated
  // lighthill model at this dt on the unscaled fish is not stable over such spans: one rounding
  // of its system collapsed the body after 364 s.)
  constexpr int kRestartSteps = 10000;
  int steps = 0;
  for (auto _ : bench) {
    if (++steps == kRestartSteps) {
      steps = 0;
      state = start;
    }
    const StepStatus st = Step(model, params, SineDriveCommand(drive, state.time), state, ws);
    if (!st.ok()) {
      state = start;  // never expected; keeps the loop honest if it ever happens
      bench.SkipWithError(st.Describe(model).c_str());
      break;
    }
    benchmark::DoNotOptimize(state.positions.data());
  }
  bench.SetItemsProcessed(bench.iterations());
  bench.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}

// Stage costs, on the same swimming state, to see where a step's time goes.
struct Swimming {
  FishModel model = BuildModel(DefaultFishDef()).value();
  StepParams params;
  Workspace ws{model};
  FishState state = RestState(model);
  Swimming() {
    SineDrive drive;
    drive.front_depth = 0.3;
    for (int k = 0; k < 1000; ++k)
      Step(model, params, SineDriveCommand(drive, state.time), state, ws);
  }
};

void BM_StageUnitForces(benchmark::State& bench) {
  Swimming s;
  for (auto _ : bench) {
    ComputeUnitForces(s.model, s.state.positions, s.state.velocities, s.ws.rest_lengths,
                      s.ws.stiffness, s.ws.unit_force);
    benchmark::DoNotOptimize(s.ws.unit_force.data());
  }
}

void BM_StageWaterForces(benchmark::State& bench) {
  Swimming s;
  for (auto _ : bench) {
    ComputeWaterForces(s.model, s.state.positions, s.state.velocities, s.params.water,
                       s.ws.water_force);
    benchmark::DoNotOptimize(s.ws.water_force.data());
  }
}

void BM_StageFactorSolve(benchmark::State& bench) {
  Swimming s;
  std::vector<double> band(s.ws.system.band(), s.ws.system.band() + (s.model.num_nodes() *
                                                                     (s.model.half_bandwidth + 1)));
  NodeMatrix rhs = s.state.velocities;
  for (auto _ : bench) {
    std::copy(band.begin(), band.end(), s.ws.system.band());
    benchmark::DoNotOptimize(s.ws.system.Factor());
    s.ws.system.Solve(rhs);
    benchmark::DoNotOptimize(rhs.data());
  }
}

BENCHMARK(BM_StageUnitForces);
BENCHMARK(BM_StageWaterForces);
BENCHMARK(BM_StageFactorSolve);
BENCHMARK_CAPTURE(BM_Step, semi_implicit, Integrator::kSemiImplicit, WaterModel::kTu);
BENCHMARK_CAPTURE(BM_Step, symplectic, Integrator::kSymplectic, WaterModel::kTu);
BENCHMARK_CAPTURE(BM_Step, semi_implicit_lighthill, Integrator::kSemiImplicit,
                  WaterModel::kLighthill);
BENCHMARK_CAPTURE(BM_Step, symplectic_lighthill, Integrator::kSymplectic, WaterModel::kLighthill);

}  // namespace

BENCHMARK_MAIN();
