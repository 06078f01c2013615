#pragma once
/// \file
/// One trial of a tuning run: the base scenario with the parameters set, run to its end through
/// the world library (no files), scored. A trial that diverges, cannot be built or lacks a
/// figure gets the tune file's failure_objective and says why; it never throws.

#include <string>
#include <vector>

#include "fish/config/tune_file.h"

namespace fish::tune {

/// How a trial ended.
enum class TrialStatus {
  kOk,             ///< Ran to the end and was scored.
  kDiverged,       ///< The simulation failed a step (non-finite, over-stretched, ...).
  kInvalid,        ///< The scenario with these values does not load or build.
  kMissingFigure,  ///< The summary lacks a scored figure (no turn made, a straight run's radius).
};

/// The name of a status as in the outputs: ok, diverged, invalid, missing_figure.
const char* TrialStatusName(TrialStatus s);

/// The result of one trial.
struct Trial {
  std::vector<double> values;  ///< Parameter values run, in the tune file's order and units.
  double objective = 0.0;      ///< Score (failure_objective unless status is kOk).
  double penalty = 0.0;        ///< The constraints' part of it.
  bool feasible = false;       ///< Every constraint held (false unless kOk).
  TrialStatus status = TrialStatus::kOk;  ///< How it ended.
  std::string failure;                    ///< Why it failed ("" for kOk).
  std::vector<double> figures;            ///< ReportFigures' values (NaN when absent).
  std::string state_hash;                 ///< The final state's hash (summary.json's).
};

/// Runs the base scenario of `tune` with the parameters at `values` and scores it. Thread-safe
/// (each call builds its own world, stepped on one thread).
Trial RunTrial(const config::TuneDef& tune, const std::vector<double>& values);

/// Runs the trials of a batch on `threads` threads (0 = every core), in parallel over trials;
/// the results are in the batch's order and do not depend on the thread count.
std::vector<Trial> RunTrials(const config::TuneDef& tune,
                             const std::vector<std::vector<double>>& values, int threads);

}  // namespace fish::tune
