#pragma once
// Options shared by the subcommands that step the fish: integrator, dt, water and the drive.

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <numbers>
#include <optional>
#include <string>

#include "fish/config/scenario.h"
#include "fish/sim/default_fish.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/step.h"

namespace fishsim {

/// A validator for finite numbers above lo (strict) or from lo on, with a short message
/// (CLI::PositiveNumber's prints DBL_MAX in full).
inline CLI::Validator NumberFrom(double lo, bool strict) {
  const std::string bound = (strict ? "> " : ">= ") + CLI::detail::to_string(lo);
  return CLI::Validator(
      [lo, strict, bound](std::string& text) -> std::string {
        double v = 0;
        try {
          v = std::stod(text);
        } catch (const std::exception&) {
          return "'" + text + "' is not a number";
        }
        const bool ok = std::isfinite(v) && (strict ? v > lo : v >= lo);
        return ok ? "" : "must be " + bound + " (got " + text + ")";
      },
      bound);
}
/// Numbers > 0.
inline CLI::Validator Positive() { return NumberFrom(0.0, true); }
/// Numbers up to hi (a bound on absurd values: a duration, s, at most a scenario's 1e7).
inline CLI::Validator AtMost(double hi) {
  const std::string bound = "<= " + CLI::detail::to_string(hi);
  return CLI::Validator(
      [hi, bound](std::string& text) -> std::string {
        double v = 0;
        try {
          v = std::stod(text);
        } catch (const std::exception&) {
          return "'" + text + "' is not a number";
        }
        return v <= hi ? "" : "must be " + bound + " (got " + text + ")";
      },
      bound);
}
/// The longest simulated time a command accepts, s (as a scenario's simulation.duration).
inline constexpr double kMaxDurationS = 1e7;
/// Numbers >= 0.
inline CLI::Validator NonNegative() { return NumberFrom(0.0, false); }

/// Values of the shared options; defaults are the sim library's own.
struct RunOptions {
  std::string fish_file;  ///< Fish file; empty = the built-in section m fish.
  fish::sim::StepParams params;
  fish::sim::SineDrive drive;
  double phase_lag_deg = 90.0;
  std::string integrator = fish::sim::IntegratorName(fish::sim::StepParams{}.integrator);

  /// Copies the CLI-facing values (degrees, names) into params and drive.
  void Resolve() {
    params.integrator = *fish::sim::ParseIntegrator(integrator);
    drive.phase_lag_rad = phase_lag_deg * std::numbers::pi / 180.0;
  }
};

/// Adds --integrator (unless with_integrator is false), --dt, --viscosity and the drive options.
inline void AddRunOptions(CLI::App* cmd, RunOptions& o, bool with_integrator = true,
                          bool with_dt = true) {
  cmd->add_option(
      "--fish", o.fish_file,
      "fish file (.yaml, e.g. config/fish/tu.yaml); default: the built-in section m fish");
  if (with_integrator)
    cmd->add_option("--integrator", o.integrator,
                    "semi-implicit (Tu's scheme), symplectic, implicit-midpoint or rosenbrock-w")
        ->check(CLI::IsMember(fish::sim::IntegratorNames()))
        ->capture_default_str();
  if (with_dt)
    cmd->add_option("--dt", o.params.dt, "time step, s")->check(Positive())->capture_default_str();
  cmd->add_option("--viscosity", o.params.water.viscosity,
                  "water viscosity factor mu of Tu's face law (mass / length^3); 0 = no water")
      ->check(NonNegative())
      ->capture_default_str();
  cmd->add_option("--frequency", o.drive.frequency_hz, "drive (tail-beat) frequency, Hz")
      ->check(Positive())
      ->capture_default_str();
  cmd->add_option("--depth", o.drive.depth,
                  "peak muscle activation of the middle and back segments, 0..1 (1 = contracted "
                  "to contracted_ratio x natural length)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--phase-lag-deg", o.phase_lag_deg,
                  "phase lag of the back segment behind the middle one, degrees")
      ->check(CLI::Range(-360.0, 360.0))
      ->capture_default_str();
}

/// The fish of --fish (or the built-in one); on error prints the message and returns nullopt.
inline std::optional<fish::sim::FishModel> LoadRunFish(const RunOptions& o) {
  fish::sim::FishDef def = fish::sim::DefaultFishDef();
  if (!o.fish_file.empty()) {
    auto f = fish::config::LoadFishFile(o.fish_file);
    if (!f.ok()) {
      std::cerr << f.error().message << "\n";
      return std::nullopt;
    }
    def = f.value();
  }
  auto model = fish::sim::BuildModel(def);
  if (!model.ok()) {
    std::cerr << "fishsim: fish: " << model.error().message << "\n";
    return std::nullopt;
  }
  return model.value();
}

}  // namespace fishsim
