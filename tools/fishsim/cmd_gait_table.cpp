// fishsim gait-table: the gait figures of a swim scenario over a range of speed commands.

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/world/run.h"
#include "fishsim/commands.h"

namespace fishsim {
namespace {

// The options' storage, owned by the callback (which the app keeps until it is destroyed).
struct GaitTableArgs {
  std::string scenario;
  std::vector<double> speeds{0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  std::vector<std::string> sets;
};

}  // namespace

void RegisterGaitTable(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "gait-table",
      "run a swim scenario once per speed command (overriding schedule.0.speed) and print a\n"
      "Markdown table of steady-swimming speed, tail-beat frequency and amplitude (body frame),\n"
      "stride, Strouhal number, the tail's world-frame excursion and the Strouhal number from\n"
      "it, the net heading change and when the gait settled (no files are written)");
  auto a = std::make_shared<GaitTableArgs>();
  cmd->add_option("SCENARIO", a->scenario, "swim scenario whose schedule entry 0 is a swim")
      ->required();
  cmd->add_option("--speeds", a->speeds, "speed commands, each in [0, 1] (comma-separated)")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--set", a->sets, "override a value, KEY.PATH=VALUE, as for run")->take_all();
  cmd->callback([a, exit_code] {
    const std::string& scenario = a->scenario;
    const std::vector<std::string>& sets = a->sets;
    // Check the scenario once before printing anything.
    {
      auto sc = fish::config::LoadScenarioFile(scenario, sets);
      if (!sc.ok()) {
        std::cerr << sc.error().message << "\n";
        *exit_code = kExitBadInput;
        return;
      }
      PrintScenarioWarnings(sc.value());
      if (sc.value().schedule.empty() ||
          sc.value().schedule[0].action != fish::sim::Action::kSwim) {
        std::cerr << scenario << ": gait-table needs a scenario whose schedule entry 0 is a swim\n";
        *exit_code = kExitBadInput;
        return;
      }
    }
    std::printf(
        "| speed command | speed (BL/s) | tail beat (Hz) | amplitude (BL p-p) | stride (BL/beat) | "
        "Strouhal | excursion, world (BL p-p) | Strouhal, world | heading change (deg) | steady "
        "from (s) |\n");
    std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
    for (double v : a->speeds) {
      std::vector<std::string> all = sets;
      std::ostringstream os;
      os.precision(17);
      os << "schedule.0.speed=" << v;
      all.push_back(os.str());
      auto sc = fish::config::LoadScenarioFile(scenario, all);
      if (!sc.ok()) {
        std::cerr << sc.error().message << "\n";
        *exit_code = kExitBadInput;
        return;
      }
      fish::world::RunOptions opt;
      opt.out_dir.clear();
      auto run = fish::world::RunScenario(sc.value(), opt);
      if (!run.ok()) {
        std::cerr << scenario << ": " << run.error().message << "\n";
        *exit_code = kExitBadInput;
        return;
      }
      const fish::world::RunOutcome& r = run.value();
      const auto& s = r.summary;
      if (r.exit_code != 0) {
        std::printf("| %.2f | diverged: %s | | | | | | | | |\n", v,
                    s["failure"].get<std::string>().c_str());
        *exit_code = kExitDiverged;
        continue;
      }
      // The window's start, or "not steady" (the figures are then the last beats').
      char steady[32] = "not steady";
      if (s["steady"].get<bool>())
        std::snprintf(steady, sizeof steady, "%.1f", s["steady_window_s"][0].get<double>());
      std::printf("| %.2f | %.3f | %.2f | %.3f | %.3f | %.2f | %.3f | %.2f | %.2f | %s |\n", v,
                  s["mean_speed_bl_per_s"].get<double>(), s["tail_beat_frequency_hz"].get<double>(),
                  s["tail_beat_amplitude_bl"].get<double>(), s["stride_length_bl"].get<double>(),
                  s["strouhal"].get<double>(), s["tail_excursion_bl"].get<double>(),
                  s["strouhal_world"].get<double>(), s["heading_change_deg"].get<double>(), steady);
    }
  });
}

}  // namespace fishsim
