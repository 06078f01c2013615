#pragma once
/// \file
/// Derivative-free minimisation over the unit box [0, 1]^n by library optimizers: pagmo 2's
/// CMA-ES (a generation is one batch; IPOP restarts) and NLopt's Nelder-Mead and Sbplx (one
/// point per batch). The objective is given a whole batch at once, so the caller may evaluate
/// it in parallel; the search depends only on the values returned, never on how they were made,
/// so a seed gives the same search on any number of threads or ranks.

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "fish/config/tune_file.h"

namespace fish::tune {

/// A batch of points of the unit box in, their objective values out (same order, finite).
using BatchObjective = std::function<std::vector<double>(const std::vector<std::vector<double>>&)>;

/// How to search.
struct SearchOptions {
  config::TuneMethod method = config::TuneMethod::kCmaes;  ///< The optimizer.
  int budget = 200;                                        ///< Most objective evaluations, >= 2.
  std::uint64_t seed = 1;  ///< Seed of every random choice of the search.
  int population = 0;      ///< CMA-ES offspring per generation (0 = 4 + 3 ln n, at least 5).
  double sigma0 = 0.3;     ///< Initial step, a fraction of the box's side, (0, 1].
  /// Restart when converged: CMA-ES with twice the population from fresh uniform points (IPOP),
  /// NLopt with a fresh simplex from the best point, while that improves.
  bool restarts = true;
  double xtol = 1e-4;      ///< Converged when steps fall below this (box units).
  std::vector<double> x0;  ///< The starting point (size n, in [0, 1]); evaluated first.
  /// Checked between batches; when it turns true the search stops with what it has.
  const std::atomic<bool>* stop = nullptr;
};

/// What a search found.
struct SearchResult {
  std::vector<double> best_x;  ///< The best point evaluated, in [0, 1]^n.
  double best_f = 0.0;         ///< Its objective.
  int evaluations = 0;         ///< Points evaluated (<= budget).
  int batches = 0;             ///< Calls of the objective.
  int restarts = 0;            ///< Restarts made.
  bool stopped = false;        ///< Ended by SearchOptions::stop.
};

/// The CMA-ES offspring count for n parameters when none is given: max(5, 4 + floor(3 ln n)).
int DefaultPopulation(int n);

/// Minimises f over [0, 1]^n (n = x0.size() >= 1) within the budget.
SearchResult Search(const BatchObjective& f, const SearchOptions& options);

}  // namespace fish::tune
