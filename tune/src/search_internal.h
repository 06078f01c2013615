#pragma once
// The optimizers behind Search (internal to fish::tune): each calls a Tracker, which counts the
// evaluations, keeps the best point and enforces the budget.

#include <limits>
#include <vector>

#include "fish/tune/search.h"

namespace fish::tune::internal {

/// Wraps the caller's objective: counts, keeps the best (the first of equal values), and says
/// how much of the budget is left. Its one out-of-line call is virtual, so that the CMA-ES
/// module (loaded at run time, cmaes_module.h) reaches it through the object, not by a symbol
/// of the program.
class Tracker {
 public:
  Tracker(const BatchObjective& f, const SearchOptions& o) : f_(f), o_(o) {}
  virtual ~Tracker() = default;
  /// Evaluates a batch (points in [0, 1]^n) and returns its values.
  virtual std::vector<double> operator()(const std::vector<std::vector<double>>& xs);
  /// Evaluations still allowed.
  int left() const { return o_.budget - result_.evaluations; }
  /// True when the caller asked to stop.
  bool stop_requested() const { return o_.stop && o_.stop->load(); }
  const SearchOptions& options() const { return o_; }  ///< The options.
  SearchResult& result() { return result_; }           ///< Best so far, counts.

 private:
  const BatchObjective& f_;
  const SearchOptions& o_;
  SearchResult result_{{}, std::numeric_limits<double>::infinity()};
};

/// pagmo's CMA-ES with IPOP restarts, population offspring in the first run (search_cmaes.cpp,
/// in the module that cmaes_module.h loads; call it through LoadSearchCmaes()).
void SearchCmaes(Tracker& t, int population);
/// NLopt's Nelder-Mead or Sbplx (search_nlopt.cpp).
void SearchNlopt(Tracker& t);

}  // namespace fish::tune::internal
