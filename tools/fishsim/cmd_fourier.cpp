// fishsim fourier: the dominant Fourier components of a scenario's learned cycle, and the
// compact cycle they make (Grzeszczuk & Terzopoulos's second stage; docs/tuning.md, Learned
// muscle actions).

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "fish/sim/cycle_fourier.h"
#include "fishsim/commands.h"

namespace fishsim {
namespace {

struct FourierArgs {
  std::string scenario;
  std::vector<std::string> sets;
  int harmonics = 3;
  int points = 0;  // 0: as many as the learned cycle has
  std::string out;
};

// The report: the base frequency and, per group, its mean and kept harmonics (phases in
// degrees), with the share of the activation's variance they carry.
nlohmann::ordered_json ReductionJson(const FourierArgs& a, const fish::sim::CycleReduction& r,
                                     int points) {
  nlohmann::ordered_json j;
  j["scenario"] = a.scenario;
  j["frequency_hz"] = r.frequency_hz;
  j["harmonics_kept"] = a.harmonics;
  j["compact_points"] = points;
  nlohmann::ordered_json groups;
  for (int g = 0; g < fish::sim::kNumMuscleGroups; ++g) {
    const fish::sim::GroupReduction& gr = r.groups[static_cast<size_t>(g)];
    nlohmann::ordered_json hs = nlohmann::ordered_json::array();
    for (const fish::sim::Harmonic& h : gr.kept)
      hs.push_back({{"order", h.order},
                    {"frequency_hz", h.frequency_hz},
                    {"amplitude", h.amplitude},
                    {"phase_deg", h.phase_rad * 180.0 / std::numbers::pi}});
    groups[fish::sim::CycleGroupName(g)] = {{"mean", gr.mean},
                                            {"variance", gr.variance},
                                            {"kept_variance_fraction", gr.kept_variance_fraction},
                                            {"harmonics", hs}};
  }
  j["groups"] = groups;
  return j;
}

// FILE.tmp written whole, then renamed: a failed write leaves nothing behind.
bool WriteText(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const std::string tmp = path + ".tmp";
  std::error_code ec;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) {
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) fs::remove(tmp, ec);
  return !ec;
}

int Fourier(const FourierArgs& a) {
  auto loaded = fish::config::LoadScenarioFile(a.scenario, a.sets);
  if (!loaded.ok()) {
    std::cerr << loaded.error().message << "\n";
    return kExitBadInput;
  }
  fish::config::ScenarioDef sc = loaded.value();
  const fish::sim::ActivationCycle& learned = sc.controller.cycle;
  if (!learned.defined()) {
    std::cerr << "fishsim fourier: " << a.scenario
              << ": the scenario has no controller.cycle (a learned cycle) to reduce\n";
    return kExitBadInput;
  }
  const int points = a.points > 0 ? a.points : static_cast<int>(learned.points[0].size());
  const fish::sim::CycleReduction r = fish::sim::ReduceCycle(learned, a.harmonics);
  if (!a.out.empty()) {
    sc.controller.cycle = fish::sim::CompactCycle(r, points);
    std::string text = "# The compact cycle of " + a.scenario + " (fishsim fourier --harmonics " +
                       std::to_string(a.harmonics) + " --points " + std::to_string(points) +
                       "):\n# each group's " + std::to_string(a.harmonics) +
                       " dominant Fourier harmonics and its mean, resampled at " +
                       std::to_string(points) + " control points.\n";
    text += fish::config::ScenarioToYaml(sc);
    if (!WriteText(a.out, text)) {
      std::cerr << "fishsim fourier: cannot write " << a.out << "\n";
      return kExitBadInput;
    }
  }
  std::cout << ReductionJson(a, r, points).dump(2) << "\n";
  return kExitOk;
}

}  // namespace

void RegisterFourier(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "fourier",
      "the dominant Fourier components of a scenario's learned cycle (controller.cycle): per\n"
      "muscle group its mean and the --harmonics largest harmonics of the base (cycle)\n"
      "frequency, with amplitudes and phases (a = mean + sum A sin(2 pi k f t + phase)), as\n"
      "JSON. With --out, writes the scenario with the compact cycle: the kept series resampled\n"
      "at --points control points (Grzeszczuk & Terzopoulos's second stage; docs/tuning.md).");
  auto a = std::make_shared<FourierArgs>();
  cmd->add_option("SCENARIO", a->scenario, "scenario file with a controller.cycle (.yaml)")
      ->required();
  cmd->add_option("--set", a->sets, "override a value, KEY.PATH=VALUE, as for run")->take_all();
  cmd->add_option("--harmonics", a->harmonics, "harmonics to keep per group (the largest)")
      ->check(CLI::Range(1, fish::sim::kMaxCyclePoints / 2))
      ->capture_default_str();
  cmd->add_option("--points", a->points,
                  "control points per group of the compact cycle (default: as many as the "
                  "learned cycle has)")
      ->check(CLI::Range(fish::sim::kMinCyclePoints, fish::sim::kMaxCyclePoints));
  cmd->add_option("--out", a->out, "write the scenario with the compact cycle here (.yaml)");
  cmd->callback([a, exit_code] { *exit_code = Fourier(*a); });
}

}  // namespace fishsim
