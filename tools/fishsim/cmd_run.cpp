// fishsim run: run a scenario file.

#include <filesystem>
#include <iostream>

#include "fish/config/scenario.h"
#include "fishsim/checkpoint.h"
#include "fishsim/cli_options.h"
#include "fishsim/commands.h"
#include "fishsim/scenario_run.h"

namespace fishsim {

void RegisterRun(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "run",
      "run a scenario (YAML; see README 'Scenario files') and write DIR/trajectory.csv and\n"
      "DIR/summary.json; the summary is also printed. Exit 0 done, 2 bad input (nothing is\n"
      "written), 3 the simulation diverged (the rows so far are kept, complete: false).");
  auto* scenario = new std::string();
  auto* opts = new ScenarioRunOptions();
  auto* sets = new std::vector<std::string>();
  cmd->add_option("SCENARIO", *scenario, "scenario file (.yaml)")->required();
  cmd->add_option("--out", opts->out_dir, "output folder (created)")->capture_default_str();
  cmd->add_option("--set", *sets,
                  "override a value, KEY.PATH=VALUE (list indices as numbers: schedule.1.angle=45;"
                  " fish.classes.cross.stiffness=40 reaches into the fish file); repeatable")
      ->take_all();
  cmd->add_flag("--quiet", opts->quiet, "no progress on stderr");
  cmd->add_flag("--nodes", opts->nodes, "also write every node's position (n<i>_x, ...)");
  auto* resume = new std::string();
  cmd->add_option("--checkpoint-every", opts->checkpoint_every_s,
                  "write a checkpoint of the full state to DIR/checkpoints/ every this many "
                  "simulated seconds (ckpt_<step>.txt, sorting in time order)")
      ->check(Positive());
  cmd->add_option("--resume", *resume,
                  "continue from a checkpoint of this scenario: rows and final state_hash are "
                  "bit-identical to the uninterrupted run's from that time on");
  cmd->callback([=] {
    auto sc = fish::config::LoadScenarioFile(*scenario, *sets);
    if (!sc.ok()) {
      std::cerr << sc.error().message << "\n";
      *exit_code = kExitBadInput;
      return;
    }
    if (!resume->empty()) {
      auto c = LoadCheckpoint(*resume, ScenarioFingerprint(sc.value()),
                              static_cast<int>(sc.value().fish.nodes.size()));
      if (!c.ok()) {
        std::cerr << c.error().message << "\n";
        *exit_code = kExitBadInput;
        return;
      }
      if (c.value().state.time >= sc.value().simulation.duration_s) {
        std::cerr << *resume << ": the checkpoint is at t = " << c.value().state.time
                  << " s, not before the scenario's end (simulation.duration = "
                  << sc.value().simulation.duration_s << " s)\n";
        *exit_code = kExitBadInput;
        return;
      }
      opts->resume = c.value();
    }
    // The output folder must be a folder (or not exist yet); checked before anything is written.
    std::error_code ec;
    if (std::filesystem::exists(opts->out_dir, ec) &&
        !std::filesystem::is_directory(opts->out_dir, ec)) {
      std::cerr << "fishsim run: --out " << opts->out_dir << ": exists and is not a folder\n";
      *exit_code = kExitBadInput;
      return;
    }
    RunOutcome r;
    try {
      r = RunScenario(sc.value(), *opts);
    } catch (const std::exception& e) {
      std::cerr << "fishsim run: cannot write the output: " << e.what() << "\n";
      *exit_code = kExitBadInput;
      return;
    }
    std::cout << r.summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    if (r.exit_code != 0)
      std::cerr << "fishsim: simulation diverged: " << r.summary["failure"].get<std::string>()
                << "\n";
    *exit_code = r.exit_code;
  });
}

}  // namespace fishsim
