#pragma once
// Checkpoints of a scenario run: the full simulation state at one step, to resume from.

#include <cstdint>
#include <string>

#include "fish/config/scenario.h"
#include "fish/sim/controller.h"
#include "fish/sim/result.h"
#include "fish/sim/state.h"

namespace fishsim {

/// Format version written into every checkpoint; a reader refuses any other.
inline constexpr int kCheckpointVersion = 1;

/// Everything a run needs to continue exactly as if it had never stopped.
struct RunCheckpoint {
  std::uint64_t fingerprint = 0;  ///< ScenarioFingerprint of the run's scenario.
  fish::sim::FishState state;     ///< Fish state: time, step, positions, velocities, activation.
  fish::sim::ControllerState controller;   ///< Controller state, schedule position included.
  double yaw_prev = 0, yaw = 0, yaw0 = 0;  ///< The run's heading unwrapping (radians).
  fish::sim::Action last_action = fish::sim::Action::kGlide;  ///< Action of the last step.
};

/// FNV-1a of the scenario as YAML (fish inline) with its duration and output settings cleared:
/// the model and everything that shapes the trajectory, but not how long it runs or how often it
/// is written, so a run may be resumed for longer or written differently.
std::uint64_t ScenarioFingerprint(const fish::config::ScenarioDef& scenario);

/// The checkpoint as text: a version line, fields with doubles in hexadecimal (exact), and a
/// last line with the FNV-1a checksum of everything before it.
std::string SerializeCheckpoint(const RunCheckpoint& ckpt);

/// Reads a checkpoint file and checks its version, checksum (corruption, truncation), shape
/// (num_nodes) and fingerprint against the scenario's. Errors name the file and what is wrong.
fish::sim::Result<RunCheckpoint> LoadCheckpoint(const std::string& path, std::uint64_t fingerprint,
                                                int num_nodes);

}  // namespace fishsim
