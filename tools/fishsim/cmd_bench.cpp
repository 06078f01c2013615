// fishsim bench: how fast the world steps a scenario's fish (or the built-in section m fish), as
// world steps and fish-steps per second, real-time factor and memory, on T threads.

#include <malloc.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "fish/config/scenario.h"
#include "fish/sim/default_fish.h"
#include "fish/world/run.h"
#include "fish/world/world.h"
#include "fishsim/cli_options.h"
#include "fishsim/commands.h"

namespace fishsim {
namespace {

struct BenchArgs {
  std::string scenario;
  std::vector<std::string> sets;
  int fish = 1;
  int threads = 0;
  std::string integrator;
  double seconds = 3.0;
  int batch = 0;  // 0: as fishsim run (fish::world::StepsInARow)
  bool json = false;
};

// The built-in fish (docs/model.md section m) swimming in Tu's water at dt 0.01 s with the built-in
// swim's drive (0.25 Hz, full depth): the setting of bench/step_bench.cpp.
fish::config::ScenarioDef BuiltInScenario() {
  fish::config::ScenarioDef sc;
  sc.fish = fish::sim::DefaultFishDef();
  sc.simulation.dt_s = 0.01;
  sc.simulation.duration_s = 1e6;
  sc.controller.swim_map = {{0.0, 0.25, 1.0}, {1.0, 0.25, 1.0}};
  sc.schedule = {{0.0, fish::sim::Action::kSwim, 1.0}};
  return sc;
}

double HeapBytes() {
  const struct mallinfo2 m = mallinfo2();
  return static_cast<double>(m.uordblks + m.hblkhd);
}

long PeakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

int Run(const BenchArgs& a) {
  fish::config::ScenarioDef sc = BuiltInScenario();
  if (!a.scenario.empty()) {
    auto loaded = fish::config::LoadScenarioFile(a.scenario, a.sets);
    if (!loaded.ok()) {
      std::cerr << loaded.error().message << "\n";
      return kExitBadInput;
    }
    sc = loaded.value();
    PrintScenarioWarnings(sc);
  }
  if (!a.integrator.empty()) sc.simulation.integrator = *fish::sim::ParseIntegrator(a.integrator);
  // --fish N: N fish of the scenario's body on its schedule, in a row two body lengths apart.
  if (a.fish > 0) {
    const double spacing = 2.0 * fish::sim::BuildModel(sc.fish).value().body_length;
    sc.school.reset();
    sc.swimmers.assign(static_cast<size_t>(a.fish), {});
    for (int i = 0; i < a.fish; ++i)
      sc.swimmers[static_cast<size_t>(i)].position = fish::sim::Vec3(0, 0, spacing * i);
  }
  const double heap0 = HeapBytes();
  auto made = fish::world::World::Create(sc);
  if (!made.ok()) {
    std::cerr << "fishsim bench: " << made.error().message << "\n";
    return kExitBadInput;
  }
  fish::world::World& world = made.value();
  const double bytes_per_fish = (HeapBytes() - heap0) / world.size();
  world.SetThreads(a.threads);
  world.SetEnergyAudit(false);  // time the step itself, not the summary's energy account
  // Warm up (the fish start to swim, the threads start), then step for about --seconds.
  for (int k = 0; k < 20; ++k)
    if (!world.Step().ok()) return kExitDiverged;
  const int batch = a.batch > 0 ? a.batch : fish::world::StepsInARow(world);
  std::int64_t steps = 0;
  const auto t0 = std::chrono::steady_clock::now();
  double wall = 0;
  do {
    const auto st = world.Step(batch);
    if (!st.ok()) {
      std::cerr << "fishsim bench: fish " << st.fish
                << " diverged: " << st.status.Describe(world.fish(st.fish).model()) << "\n";
      return kExitDiverged;
    }
    steps += batch;
    wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  } while (wall < a.seconds || steps < 10);
  const double fish_steps = static_cast<double>(steps) * world.size();
  nlohmann::ordered_json j;
  j["scenario"] =
      a.scenario.empty() ? "built-in (docs/model.md section m, Tu's water, dt 0.01 s)" : a.scenario;
  j["fish"] = world.size();
  j["threads"] = world.threads();
  j["integrator"] = fish::sim::IntegratorName(world.params().integrator);
  j["water_model"] = fish::sim::WaterModelName(world.params().water.model);
  j["dt"] = world.params().dt;
  j["batch"] = batch;
  j["steps"] = steps;
  j["wall_s"] = wall;
  j["steps_per_s"] = static_cast<double>(steps) / wall;
  j["fish_steps_per_s"] = fish_steps / wall;
  j["ns_per_fish_step"] = 1e9 * wall / fish_steps;
  j["realtime_factor"] = static_cast<double>(steps) * world.params().dt / wall;
  j["peak_rss_kb"] = PeakRssKb();
  j["bytes_per_fish"] = bytes_per_fish;
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf(
        "%s\n%d fish, %d threads, %s, %s water, dt %g s, %d steps a batch: %.0f world steps/s, "
        "%.0f fish-steps/s (%.0f ns each), %.3g x real time; peak RSS %ld kB, %.1f kB per fish\n",
        j["scenario"].get<std::string>().c_str(), world.size(), world.threads(),
        j["integrator"].get<std::string>().c_str(), j["water_model"].get<std::string>().c_str(),
        world.params().dt, batch, j["steps_per_s"].get<double>(),
        j["fish_steps_per_s"].get<double>(), j["ns_per_fish_step"].get<double>(),
        j["realtime_factor"].get<double>(), j["peak_rss_kb"].get<long>(), bytes_per_fish / 1024);
  }
  return kExitOk;
}

}  // namespace

void RegisterBench(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "bench",
      "time the world's step: without SCENARIO the built-in section m fish in Tu's water at dt\n"
      "0.01 s (bench/step_bench.cpp's setting), with one that scenario's fish, water, dt and\n"
      "controller. Prints world steps and fish-steps per second, ns per fish-step, the real-time\n"
      "factor (simulated seconds per wall second), peak RSS and heap bytes per fish. Machines are\n"
      "shared and noisy: compare figures from one run (bench/ has the Google Benchmark targets).");
  auto a = std::make_shared<BenchArgs>();
  cmd->add_option("SCENARIO", a->scenario, "scenario file (.yaml); default: the built-in fish");
  cmd->add_option("--set", a->sets, "override a scenario value, KEY.PATH=VALUE (as in run)")
      ->take_all();
  cmd->add_option("--fish", a->fish,
                  "fish in the world: N fish of the scenario's body on its schedule, in a row two "
                  "body lengths apart (replacing its swimmers and school)")
      ->check(CLI::Range(1, fish::config::kMaxFish))
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "threads to step the fish on (0 = every core)")
      ->check(CLI::Range(0, 1024))
      ->default_str("0 (every core)");
  cmd->add_option("--integrator", a->integrator,
                  "semi-implicit (Tu's scheme), symplectic, implicit-midpoint or rosenbrock-w; "
                  "default: the scenario's")
      ->check(CLI::IsMember(fish::sim::IntegratorNames()));
  cmd->add_option(
         "--seconds", a->seconds,
         "wall-clock seconds to measure for (after 20 steps of warm-up; at least 10 steps)")
      ->check(CLI::Range(0.0, 3600.0))
      ->capture_default_str();
  cmd->add_option("--batch", a->batch,
                  "steps each fish takes in a row per world step call (World::Step(K): its data "
                  "stays in the caches), as fishsim run takes them between its looks at the fish")
      ->check(CLI::Range(1, 100000))
      ->default_str(
          "as fishsim run: the scenario's output.every while it writes trajectory.csv (10 for "
          "the built-in fish), else 64 (output.trajectory auto and more than 8 fish), and at "
          "most 65536 / fish above 1024 fish");
  cmd->add_flag("--json", a->json,
                "print JSON: scenario, fish, threads, integrator, water_model, dt, batch, steps, "
                "wall_s, "
                "steps_per_s, fish_steps_per_s, ns_per_fish_step, realtime_factor, peak_rss_kb, "
                "bytes_per_fish");
  cmd->callback([a, exit_code] { *exit_code = Run(*a); });
}

}  // namespace fishsim
