#pragma once
/// \file
/// One trial of a tuning run: the base scenario with the parameters set, run to its end through
/// the world library (no files), scored. A trial that diverges, cannot be built or lacks a
/// figure gets the tune file's failure_objective and says why; it never throws.

#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fish/config/tune_file.h"
#include "fish/world/summary.h"
#include "fish/world/world.h"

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

/// A trial as bytes, for sending between MPI ranks: every field, doubles bit for bit (NaN
/// figures included). DecodeTrial(EncodeTrial(t)) equals t exactly.
std::string EncodeTrial(const Trial& trial);

/// The trial of EncodeTrial's bytes. Throws std::runtime_error on bytes too short.
Trial DecodeTrial(const std::string& bytes);

/// Steps a world from its current step to the end of its scenario's duration, feeding the
/// tuner's effort meter; returns the summary (summary.json's content) with the effort figures
/// added. info says whether the run completed and why not. Thread-safe for distinct worlds.
nlohmann::ordered_json RunWorldSummary(world::World& world, world::RunInfo& info);

/// Calls job(k) for k in 0..n-1 on `threads` threads (0 = every core; oneTBB, one task per
/// job). Each job must write only its own results, so the outcome does not depend on the
/// thread count.
void ForEachJob(size_t n, int threads, const std::function<void(size_t)>& job);

}  // namespace fish::tune
