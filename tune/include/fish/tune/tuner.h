#pragma once
/// \file
/// A tuning run (docs/tuning.md): the tune file's parameters searched by its optimizer, each
/// batch of trials run in parallel (threads, or MPI ranks through TuneOptions::run_batch), every
/// trial recorded. The search depends only on the trials' objectives, which do not depend on
/// where they ran, so a seed gives the same run on any number of threads or ranks.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fish/config/tune_file.h"
#include "fish/sim/result.h"
#include "fish/tune/search.h"
#include "fish/tune/trial.h"

namespace fish::tune {

/// Runs a batch of trials (parameter values in, trials out, same order).
using BatchRunner = std::function<std::vector<Trial>(const std::vector<std::vector<double>>&)>;

/// What one batch did, for progress lines.
struct BatchProgress {
  int batch = 0;                 ///< Batches so far (1 = the first).
  int evaluations = 0;           ///< Trials so far.
  int budget = 0;                ///< The budget.
  double best_objective = 0;     ///< Best so far.
  double evaluations_per_s = 0;  ///< Trials per wall-clock second so far.
};

/// How to run.
struct TuneOptions {
  std::optional<int> budget;          ///< Replaces the file's budget (>= 2).
  std::optional<std::uint64_t> seed;  ///< Replaces the file's seed.
  int threads = 0;                    ///< Threads for the default runner (0 = every core).
  /// Runs each batch; empty = RunTrials on `threads` threads.
  BatchRunner run_batch;
  /// Called after each batch; may be empty.
  std::function<void(const BatchProgress&)> progress;
  /// Checked between batches: when it turns true the search stops with what it has.
  const std::atomic<bool>* stop = nullptr;
};

/// One evaluation of the run.
struct Evaluation {
  int batch = 0;  ///< Its batch (0-based; CMA-ES: 0 is the first population).
  Trial trial;    ///< What it gave.
};

/// What a tuning run did.
struct TuneResult {
  config::TuneDef tune;                 ///< The tune file, with the budget and seed used.
  std::vector<Evaluation> evaluations;  ///< Every trial, in the order the search asked.
  int best = 0;                         ///< Index of the best evaluation (the first of equals).
  SearchResult search;                  ///< The optimizer's account.
  double wall_s = 0.0;                  ///< Wall-clock time, s.
  int threads = 1;                      ///< Threads (or ranks x threads) that ran trials.
  /// The number of evaluations whose status is s.
  int Count(TrialStatus s) const;
};

/// Checks what LoadTuneFile cannot: every figure the file names against the summary keys of
/// the base scenario's world (the error at the figure's FILE:LINE:COL), and that the world
/// builds.
sim::Result<bool> CheckTune(const config::TuneDef& tune);

/// Runs the search. The first evaluation is the parameters' initial values.
TuneResult Tune(const config::TuneDef& tune, const TuneOptions& options);

}  // namespace fish::tune
