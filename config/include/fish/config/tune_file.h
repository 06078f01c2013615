#pragma once
/// \file
/// Tune files (YAML, docs/tuning.md): what `fishsim tune` searches (scenario values named by
/// dotted `--set` paths, with bounds), what "better" means (a weighted sum of summary figures,
/// plus constraints) and how to search (optimizer, budget, seed). Validated like scenarios:
/// every error is one "FILE:LINE:COL: message". The figures' names are checked by fish::tune
/// (they are the world library's summary keys), at the positions kept in `where`.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/sim/result.h"

namespace fish::config {

/// One tuned value: a scenario value named by a dotted path, searched within [min, max].
struct TuneParamDef {
  std::string path;      ///< Dotted path as for --set ("controller.swim_map.2.1").
  double min = 0.0;      ///< Lower bound, in the key's unit; < max.
  double max = 1.0;      ///< Upper bound, in the key's unit.
  bool log = false;      ///< Searched on a log scale (min > 0).
  bool integer = false;  ///< Rounded to the nearest whole number before use.
  double initial = 0.0;  ///< The starting value (given, or the scenario's own), in [min, max].
  std::string where;     ///< "FILE:LINE:COL" of the entry, for later messages.
};

/// How one objective term scores its figure f (the objective is minimised).
enum class TermKind {
  kMaximize,  ///< -weight x f
  kMinimize,  ///< +weight x f
  kTarget,    ///< weight x (f - target)^2
  kRange,     ///< weight x (distance of f outside [lo, hi])^2
};

/// One weighted term of the objective.
struct TuneTermDef {
  TermKind kind = TermKind::kMinimize;  ///< How f is scored.
  std::string figure;   ///< A summary key, dotted ("turns.0.tail_beats"), or effort figure.
  double weight = 1.0;  ///< Weight, >= 0.
  double target = 0.0;  ///< kTarget: the value sought, in the figure's unit.
  double lo = -std::numeric_limits<double>::infinity();  ///< kRange: lower end.
  double hi = std::numeric_limits<double>::infinity();   ///< kRange: upper end.
  std::string where;                                     ///< "FILE:LINE:COL" of the figure.
};

/// A constraint: figure within [lo, hi]; a violation v (figure units) adds penalty x v.
struct TuneConstraintDef {
  std::string figure;                                    ///< As in TuneTermDef.
  double lo = -std::numeric_limits<double>::infinity();  ///< Lower end (absent: none).
  double hi = std::numeric_limits<double>::infinity();   ///< Upper end (absent: none).
  double penalty = 100.0;  ///< Objective added per unit of violation, > 0.
  std::string where;       ///< "FILE:LINE:COL" of the figure.
};

/// The search method.
enum class TuneMethod {
  kCmaes,       ///< pagmo 2's CMA-ES, a generation per batch, IPOP restarts.
  kNelderMead,  ///< NLopt's Nelder-Mead simplex (one evaluation at a time).
  kSbplx,       ///< NLopt's Sbplx (Nelder-Mead on subspaces; one at a time).
};

/// optimizer: {method, population, sigma0, restarts, xtol}.
struct TuneOptimizerDef {
  TuneMethod method = TuneMethod::kCmaes;  ///< Search method.
  int population = 0;   ///< CMA-ES population (0 = 4 + 3 ln n, at least 5); per restart x2.
  double sigma0 = 0.3;  ///< Initial step, as a fraction of each parameter's range, (0, 1].
  /// Restart when converged: CMA-ES with a doubled population from fresh points, NLopt with a
  /// fresh simplex from the best point (while that improves).
  bool restarts = true;
  double xtol = 1e-4;  ///< Convergence: step below this fraction of the range.
};

/// A whole tune file.
struct TuneDef {
  std::string file;           ///< The tune file, as given.
  std::string scenario_file;  ///< The base scenario file (the tune file itself when inline).
  /// Where the scenario sits in scenario_file: "" (the whole file) or "scenario" (inline).
  std::string scenario_key;
  std::vector<std::string> sets;               ///< Fixed overrides applied to the base, KEY=VALUE.
  std::vector<TuneParamDef> parameters;        ///< At least one.
  std::vector<TuneTermDef> objective;          ///< At least one term.
  std::vector<TuneConstraintDef> constraints;  ///< May be empty.
  TuneOptimizerDef optimizer;                  ///< How to search.
  int budget = 200;                            ///< Simulations to run, >= 2.
  std::uint64_t seed = 1;                      ///< Seed of the search.
  /// Objective given to a trial that diverged, could not be built or lacks a figure.
  double failure_objective = 1e6;
};

/// Loads and validates a tune file: its keys, the base scenario (with `set`), every parameter's
/// path (the scenario with the parameter at its initial value, at min and at max must load:
/// a path the scenario does not have or a bound outside the key's own range is refused at the
/// entry). Does not check figure names (fish::tune does, against the summary).
sim::Result<TuneDef> LoadTuneFile(const std::string& path);

/// The base scenario of a tune file with its `set` overrides, then `overrides` (KEY=VALUE).
sim::Result<ScenarioDef> LoadTuneScenario(const TuneDef& tune,
                                          const std::vector<std::string>& overrides = {});

/// The override text "PATH=VALUE" for a parameter value (integers without a fraction, others
/// in shortest round-trip form).
std::string TuneOverride(const TuneParamDef& param, double value);

}  // namespace fish::config
