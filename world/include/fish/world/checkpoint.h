#pragma once
/// \file
/// Checkpoints of a world: the full running state of every fish at one step (state, controller,
/// heading unwrapping, meters), to resume from bit-identically.

#include <cstdint>
#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/sim/result.h"
#include "fish/world/world.h"

namespace fish::world {

/// Format version written into every checkpoint; a reader refuses any other. Version 9 (issue
/// 11) adds the tail-beat counters' missed-swing flag (TurningPoints), and (issue 13) the gait
/// meter's body-wave sums (the slip) and each turn's speed meter. Version 8 (issue 13) adds the
/// controller's learned-cycle phase. Version 7 (issue
/// 11) adds whether the state's, the controller's and the last step's muscle commands recruit
/// the fast fibres (a C-start in progress). Version 6 (issue 11) adds the energy ledgers' thrust
/// and undulation works. Version 5 (issue 11) adds the controller's filtered speed (the speed
/// hold). Version 4 (issue 11) adds the controller's C-start start time. Version 3 (issue 11) adds
/// each turn's interrupted, settled_deg and settling, and the swimmer's per-turn tail beats and
/// straightness meter; version 2 (issue 10) held any number of fish and their meters; version 1
/// held one fish and no meters.
inline constexpr int kCheckpointVersion = 9;

/// Everything a world needs to continue exactly as if it had never stopped.
struct WorldCheckpoint {
  std::uint64_t fingerprint = 0;        ///< ScenarioFingerprint of the run's scenario.
  std::vector<Swimmer::Snapshot> fish;  ///< Every fish, in world order.
};

/// FNV-1a of the scenario as YAML (every body inline, the swimmers' own fish files too) with its
/// duration and output settings cleared:
/// the model and everything that shapes the trajectory, but not how long it runs or how often it
/// is written, so a run may be resumed for longer or written differently.
std::uint64_t ScenarioFingerprint(const config::ScenarioDef& scenario);

/// The world's running state now.
WorldCheckpoint TakeCheckpoint(const World& world, std::uint64_t fingerprint);
/// Puts a checkpoint's state into a world made from the same scenario; false when it does not
/// fit (another number of fish or nodes, or meters of another size), and then nothing changed.
bool RestoreCheckpoint(World& world, const WorldCheckpoint& checkpoint);

/// The checkpoint as text: a version line, fields with doubles in hexadecimal (exact), and a
/// last line with the FNV-1a checksum of everything before it.
std::string SerializeCheckpoint(const WorldCheckpoint& ckpt);

/// Reads a checkpoint file and checks its version, checksum (corruption, truncation), shape
/// (the world's number of fish and their node counts) and fingerprint against the scenario's.
/// Errors name the file and what is wrong.
sim::Result<WorldCheckpoint> LoadCheckpoint(const std::string& path, std::uint64_t fingerprint,
                                            const World& world);

}  // namespace fish::world
