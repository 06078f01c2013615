// The world library: one world step of N fish (1, 100, 10,000) on 1 and 2 threads (for the shipped
// default also 5 steps a call, World::Step(5): each fish its 5 in a row, as a run writing every
// 5th step does), against the
// bare sim::Step of the same fish in the same run (so the ratio is the world's overhead:
// controller, fins, heading and the streaming meters). Fish of config/scenarios/tu_cruise.yaml
// (Tu's water, dt 2 ms), lighthill_cruise.yaml (Lighthill's, dt 0.25 ms) and cruise.yaml (the
// shipped default: Taylor's water, the 25 cm fish, the Rosenbrock-W method at dt 8 ms), swimming
// when measured.
// Run: build/release/bench/fishsim_world_bench (docs/world.md, Speed).

#include <benchmark/benchmark.h>
#include <malloc.h>
#include <sys/resource.h>

#include <string>

#include "fish/config/scenario.h"
#include "fish/world/run.h"
#include "fish/world/world.h"

namespace {

using fish::world::World;

// n fish of a shipped scenario in a row 2 body lengths apart, 200 steps into their swim (the
// activations reach their rhythm within 0.05 s: slew 20/s).
World MakeWorld(const std::string& scenario, int n) {
  auto sc =
      fish::config::LoadScenarioFile(std::string(FISH_SOURCE_DIR) + "/config/scenarios/" + scenario)
          .value();
  for (int i = 0; i < n; ++i) {
    fish::config::SwimmerDef s;
    s.position = fish::sim::Vec3(0, 0, 52.0 * i);
    sc.swimmers.push_back(s);
  }
  World w = World::Create(sc).value();
  w.SetThreads(2);
  for (int k = 0; k < 200; ++k) w.Step();
  return w;
}

// Bytes the heap holds now (glibc: small blocks and mmapped ones).
double HeapBytes() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

// args: fish, threads, steps a call (World::Step(steps)).
void BM_World(benchmark::State& state, const char* scenario) {
  const int n = static_cast<int>(state.range(0));
  const int steps = static_cast<int>(state.range(2));
  const double heap0 = HeapBytes();
  World w = MakeWorld(scenario, n);
  const double heap1 = HeapBytes();
  w.SetThreads(static_cast<int>(state.range(1)));
  for (auto _ : state) {
    const auto st = w.Step(steps);
    benchmark::DoNotOptimize(st);
    if (!st.ok()) state.SkipWithError("a fish failed");
  }
  const double world_steps = static_cast<double>(state.iterations()) * steps;
  const double fish_steps = world_steps * n;
  state.counters["fish_steps_per_s"] = benchmark::Counter(fish_steps, benchmark::Counter::kIsRate);
  state.counters["ns_per_fish_step"] = benchmark::Counter(
      fish_steps * 1e-9, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["realtime_factor"] =
      benchmark::Counter(world_steps * w.params().dt, benchmark::Counter::kIsRate);
  // The heap the world holds, per fish (the shared model counted once).
  state.counters["bytes_per_fish"] = (heap1 - heap0) / n;
}
BENCHMARK_CAPTURE(BM_World, tu, "tu_cruise.yaml")
    ->ArgsProduct({{1, 100, 10000}, {1, 2}, {1}})
    ->ArgNames({"fish", "threads", "steps"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_World, lighthill, "lighthill_cruise.yaml")
    ->ArgsProduct({{1, 100, 10000}, {1, 2}, {1}})
    ->ArgNames({"fish", "threads", "steps"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_World, taylor, "cruise.yaml")
    ->ArgsProduct({{1, 100, 10000}, {1, 2}, {1, 5}})
    ->ArgNames({"fish", "threads", "steps"})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

// The same fish stepped by sim::Step alone (fish 0 of the world, its controller's command held):
// the floor the world's per-fish cost is compared with.
void BM_BareStep(benchmark::State& state, const char* scenario) {
  World w = MakeWorld(scenario, 1);
  const fish::sim::FishModel& model = w.fish(0).model();
  fish::sim::FishState s = w.fish(0).state();
  fish::sim::Workspace ws(model);
  const fish::sim::MuscleCommand cmd = w.fish(0).last_command();
  const fish::sim::FishState start = s;
  int k = 0;
  for (auto _ : state) {
    if (++k == 2000) {  // back to the swimming start: a step of a swimming fish
      k = 0;
      s = start;
    }
    benchmark::DoNotOptimize(fish::sim::Step(model, w.params(), cmd, s, ws));
  }
  state.counters["ns_per_fish_step"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(BM_BareStep, tu, "tu_cruise.yaml")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BareStep, lighthill, "lighthill_cruise.yaml")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_BareStep, taylor, "cruise.yaml")->Unit(benchmark::kMicrosecond);

// Peak resident memory of the process so far, kB.
double PeakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss);
}

// Memory against simulated time (issue 14): a whole run of tu_zigzag.yaml (the library's Run,
// no files) for arg seconds, 10 then 1000 (100x). peak_rss_kb is the process's peak after the
// run, peak_rss_growth_kb how far the run raised it (0 once an earlier, shorter run set it):
// streaming meters keep both flat.
void BM_RunMemory(benchmark::State& state) {
  auto sc = fish::config::LoadScenarioFile(
                std::string(FISH_SOURCE_DIR) + "/config/scenarios/tu_zigzag.yaml",
                {"simulation.duration=" + std::to_string(state.range(0))})
                .value();
  fish::world::RunOptions opt;
  opt.out_dir.clear();
  const double before = PeakRssKb();
  for (auto _ : state) {
    const auto r = fish::world::RunScenario(sc, opt);
    if (!r.ok() || r.value().exit_code != 0) state.SkipWithError("the run failed");
  }
  state.counters["peak_rss_kb"] = PeakRssKb();
  state.counters["peak_rss_growth_kb"] = PeakRssKb() - before;
  state.counters["simulated_s"] = static_cast<double>(state.range(0));
}
BENCHMARK(BM_RunMemory)->Arg(10)->Arg(1000)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
