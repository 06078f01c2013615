// embed: fishsim as a library. Loads a scenario, steps its world for a while through
// fish::world, prints fish 0's node positions, then runs the scenario to its end (no files)
// and prints the summary. Usage: embed SCENARIO.yaml [STEPS]
// (docs/install.md, Using the libraries from C++).

#include <cstdio>
#include <cstdlib>
#include <string>

#include "fish/config/scenario.h"
#include "fish/world/run.h"
#include "fish/world/world.h"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: embed SCENARIO.yaml [STEPS]\n");
    return 2;
  }
  const long steps = argc > 2 ? std::atol(argv[2]) : 1000;

  // A scenario file (relative fish files resolved from it, then the search path).
  auto scenario = fish::config::LoadScenarioFile(argv[1]);
  if (!scenario.ok()) {
    std::fprintf(stderr, "%s\n", scenario.error().message.c_str());
    return 2;
  }

  // Step the world and look at a fish.
  auto world = fish::world::World::Create(scenario.value());
  if (!world.ok()) {
    std::fprintf(stderr, "%s\n", world.error().message.c_str());
    return 2;
  }
  fish::world::World& w = world.value();
  for (long k = 0; k < steps; ++k) {
    const fish::world::WorldStepStatus st = w.Step();
    if (!st.ok()) {
      std::fprintf(stderr, "fish %d: %s\n", st.fish,
                   st.status.Describe(w.fish(st.fish).model()).c_str());
      return 3;
    }
  }
  const fish::sim::FishState& s = w.fish(0).state();
  std::printf("t = %.4f s, fish 0 of %d, %d nodes (x y z, length units):\n", w.time(), w.size(),
              static_cast<int>(s.positions.rows()));
  for (int i = 0; i < s.positions.rows(); ++i)
    std::printf("%2d %10.4f %10.4f %10.4f\n", i, s.positions(i, 0), s.positions(i, 1),
                s.positions(i, 2));

  // The whole run, as fishsim run does it, without files: the summary.
  fish::world::RunOptions options;
  options.out_dir = "";
  auto outcome = fish::world::RunScenario(scenario.value(), options);
  if (!outcome.ok()) {
    std::fprintf(stderr, "%s\n", outcome.error().message.c_str());
    return 2;
  }
  std::printf("%s\n", outcome.value().summary.dump(2).c_str());
  return outcome.value().exit_code;
}
