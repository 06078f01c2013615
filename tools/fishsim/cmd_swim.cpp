// fishsim swim: the built-in swim of the default fish, printing its summary.

#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fish/sim/default_fish.h"
#include "fishsim/cli_options.h"
#include "fishsim/commands.h"
#include "fishsim/demo_swim.h"

namespace fishsim {
namespace {

std::string Hex(std::uint64_t h) {
  char buf[19];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

nlohmann::ordered_json SummaryJson(const SwimSummary& s, const RunOptions& o, double body_length) {
  nlohmann::ordered_json j;
  j["complete"] = s.complete;
  if (!s.complete) j["failure"] = s.failure;
  j["steps"] = s.steps;
  j["sim_time_s"] = s.sim_time_s;
  j["dt"] = o.params.dt;
  j["integrator"] = fish::sim::IntegratorName(o.params.integrator);
  j["body_length"] = body_length;
  j["water_viscosity"] = o.params.water.viscosity;
  j["drive"] = {{"frequency_hz", o.drive.frequency_hz},
                {"depth", o.drive.depth},
                {"phase_lag_deg", o.phase_lag_deg}};
  j["distance_bl"] = s.distance_bl;
  j["mean_speed_bl_per_s"] = s.mean_speed_bl_per_s;
  j["heading_change_deg"] = s.heading_change_deg;
  j["tail_amplitude_bl"] = s.tail_amplitude_bl;
  j["wall_s"] = s.wall_s;
  j["steps_per_s"] = s.wall_s > 0 ? static_cast<double>(s.steps) / s.wall_s : 0.0;
  j["state_hash"] = Hex(s.state_hash);
  return j;
}

// The options' storage, owned by the callback (which the app keeps until it is destroyed).
struct SwimArgs {
  RunOptions run;
  double duration = 30.0;
  bool quiet = false;
};

}  // namespace

void RegisterSwim(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "swim",
      "swim the default fish from rest under a fixed sinusoidal drive of the middle and back\n"
      "muscle segments (left and right in antiphase, the back segment lagging), and print a\n"
      "summary (JSON): distance and speed in body lengths, heading change, tail amplitude.");
  auto a = std::make_shared<SwimArgs>();
  AddRunOptions(cmd, a->run);
  cmd->add_option("--duration", a->duration, "simulated time, s")
      ->check(Positive())
      ->check(AtMost(kMaxDurationS))
      ->capture_default_str();
  cmd->add_flag("--quiet", a->quiet, "no progress on stderr");
  cmd->callback([a, exit_code] {
    RunOptions& o = a->run;
    o.Resolve();
    auto model = LoadRunFish(o);
    if (!model) {
      *exit_code = kExitBadInput;
      return;
    }
    auto progress = [](double f) {
      std::fprintf(stderr, "\rswim: %3d%%", static_cast<int>(100 * f + 0.5));
      std::fflush(stderr);
    };
    const SwimSummary s = RunDemoSwim(
        *model, o.params, o.drive, a->duration,
        a->quiet ? std::function<void(double)>{} : std::function<void(double)>(progress));
    if (!a->quiet) std::fprintf(stderr, "\n");
    std::cout << SummaryJson(s, o, model->body_length).dump(2) << "\n";
    if (!s.complete) std::cerr << "fishsim: simulation diverged: " << s.failure << "\n";
    *exit_code = s.complete ? kExitOk : kExitDiverged;
  });
}

}  // namespace fishsim
