#pragma once
// fishsim run: a scenario stepped to its end, with trajectory.csv and summary.json.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "fish/config/scenario.h"
#include "fishsim/checkpoint.h"

namespace fishsim {

/// How to run.
struct ScenarioRunOptions {
  std::string out_dir = "out";  ///< Output folder (created); empty = write no files.
  bool quiet = false;           ///< No progress on stderr.
  bool nodes = false;           ///< Also write every node's position (or output.nodes).
  /// Write DIR/checkpoints/ckpt_<step>.txt every this many simulated seconds (0 = never).
  double checkpoint_every_s = 0;
  /// Continue from this checkpoint instead of the rest pose.
  std::optional<RunCheckpoint> resume;
};

/// What a run produced.
struct RunOutcome {
  int exit_code = 0;               ///< 0 complete, 3 diverged (2 is the caller's, before running).
  nlohmann::ordered_json summary;  ///< summary.json's content.
};

/// Runs a validated scenario. Files are written as DIR/NAME.tmp and renamed into place, so no
/// file is ever left torn; a diverged run keeps its rows and says complete: false. Throws
/// std::exception (std::filesystem::filesystem_error, std::runtime_error) when the output
/// cannot be written.
RunOutcome RunScenario(const fish::config::ScenarioDef& scenario,
                       const ScenarioRunOptions& options);

}  // namespace fishsim
