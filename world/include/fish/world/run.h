#pragma once
/// \file
/// A run: a world stepped to its scenario's end, with trajectory.csv streamed, checkpoints, and
/// summary.json. The front ends (fishsim run, gait-table, tests, and later tune and Python) call
/// this; they parse arguments and print.

#include <atomic>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "fish/config/scenario.h"
#include "fish/sim/result.h"
#include "fish/world/checkpoint.h"
#include "fish/world/world.h"

namespace fish::world {

/// How to run.
struct RunOptions {
  std::string out_dir = "out";  ///< Output folder (created); empty = write no files.
  bool nodes = false;           ///< Also write every node's position (or output.nodes).
  /// Write DIR/checkpoints/ckpt_<step>.txt every this many simulated seconds (0 = never).
  double checkpoint_every_s = 0;
  /// Threads to step the fish on: >= 1, or 0 for every core. The results do not depend on it.
  int threads = 1;
  /// Called about every 64 steps and after the last, with the world and the fraction done in
  /// [0, 1] (for progress lines); may be empty.
  std::function<void(const World&, double)> progress;
  /// When set and it turns true, the run stops at the end of the batch of steps in progress
  /// (MaxStepsInARow): the rows so far are kept, a checkpoint of that step is written (with
  /// files), and the summary says complete: false, interrupted: true.
  const std::atomic<bool>* stop = nullptr;
};

/// What a run produced.
struct RunOutcome {
  int exit_code = 0;               ///< 0 complete, 3 diverged, 130 interrupted.
  nlohmann::ordered_json summary;  ///< summary.json's content.
  /// Why the failed fish's step failed (kNone unless exit_code is 3).
  sim::FailureKind failure_kind = sim::FailureKind::kNone;
};

/// Runs a world from its current step (0, or a restored checkpoint's) to its scenario's
/// simulation.duration. The first row written is the current state when its step is a
/// multiple of output.every, so a resumed run's rows agree with the uninterrupted run's. Files
/// are written as DIR/NAME.tmp and renamed into place, so no file is ever left torn; a diverged
/// run keeps its rows and says complete: false. Throws std::exception
/// (std::filesystem::filesystem_error, std::runtime_error) when the output cannot be written.
RunOutcome Run(World& world, const RunOptions& options);

/// World::Create of the scenario, then Run.
sim::Result<RunOutcome> RunScenario(const config::ScenarioDef& scenario, const RunOptions& options);

/// A hint for a run whose fish `fish` (world index) failed its step for `kind`. A body turned
/// inside out (sim::FailureKind::kInverted) was bent too far by its muscles, which no time step
/// fixes: the hint names the drive. Otherwise: this run's dt (s), the stable dt its fish file
/// states (calibration.dt, s) when it states one, and the command that measures the stable dt
/// range of that body (fishsim stable-dt). One sentence, no newline.
std::string FailureHint(const World& world, int fish, sim::FailureKind kind);

/// Whether a run of this world writes trajectory.csv (output.trajectory; auto: up to
/// config::kAutoTrajectoryFish fish).
bool WritesTrajectory(const World& world);

/// The most steps Run lets each fish take in a row (World::Step(steps)) before it looks at the
/// fish again: kMaxStepsInARow, and in worlds of more than 1024 fish kMaxFishStepsInARow / fish
/// (at least 1), so that a stop request is seen within that many fish-steps of work (about half
/// a second for cruise.yaml's fish on one core). A row of trajectory.csv, a checkpoint or a
/// progress report due sooner ends a batch sooner.
inline constexpr int kMaxStepsInARow = 64;
inline constexpr int kMaxFishStepsInARow = 65536;  ///< See kMaxStepsInARow.
int MaxStepsInARow(const World& world);

/// The steps in a row a run of this world takes when only its rows stop it: output.every (at most
/// MaxStepsInARow) when it writes trajectory.csv, else MaxStepsInARow. fishsim bench's default
/// batch.
int StepsInARow(const World& world);

}  // namespace fish::world
