// Steps per second for one fish, each integrator, with water and muscles active.

#include <benchmark/benchmark.h>

#include "fish/sim/default_fish.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/step.h"

namespace {

using namespace fish::sim;

void BM_Step(benchmark::State& bench, Integrator integrator) {
  const FishModel model = BuildModel(DefaultFishDef()).value();
  StepParams params;
  params.integrator = integrator;
  params.water.viscosity = 1.0;
  SineDrive drive;
  drive.front_depth = 0.3;  // all three segments active
  Workspace ws(model);
  FishState state = RestState(model);
  // Start from a swimming, deformed body, not the rest pose.
  for (int k = 0; k < 1000; ++k) Step(model, params, SineDriveCommand(drive, state.time), state, ws);
  const FishState start = state;
  for (auto _ : bench) {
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

BENCHMARK_CAPTURE(BM_Step, semi_implicit, Integrator::kSemiImplicit);
BENCHMARK_CAPTURE(BM_Step, symplectic, Integrator::kSymplectic);

}  // namespace

BENCHMARK_MAIN();
