#pragma once
// Options shared by the subcommands that step the fish: integrator, dt, water and the drive.

#include <CLI/CLI.hpp>
#include <cmath>
#include <numbers>
#include <string>

#include "fish/sim/sine_drive.h"
#include "fish/sim/step.h"

namespace fishsim {

/// Values of the shared options; defaults are the sim library's own.
struct RunOptions {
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
inline void AddRunOptions(CLI::App* cmd, RunOptions& o, bool with_integrator = true) {
  if (with_integrator)
    cmd->add_option("--integrator", o.integrator, "semi-implicit (Tu's scheme) or symplectic")
        ->check(CLI::IsMember({"semi-implicit", "symplectic"}))
        ->capture_default_str();
  cmd->add_option("--dt", o.params.dt, "time step, s")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--viscosity", o.params.water.viscosity,
                  "water viscosity factor mu of Tu's face law (mass / length^3); 0 = no water")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--frequency", o.drive.frequency_hz, "drive (tail-beat) frequency, Hz")
      ->check(CLI::PositiveNumber)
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

}  // namespace fishsim
