#pragma once
/// \file
/// The files of a tuning run (docs/tuning.md, Outputs): DIR/tuned.yaml (the base scenario with
/// the best values, runnable by `fishsim run` as it is), DIR/evaluations.csv (one row per
/// trial) and DIR/report.json. Each is written whole as NAME.tmp, then renamed.

#include <nlohmann/json.hpp>
#include <string>

#include "fish/sim/result.h"
#include "fish/tune/tuner.h"

namespace fish::tune {

/// report.json's content: tune_file, scenario, method, budget, seed, initial_objective,
/// best_objective, best_feasible, best_evaluation, best_parameters {path: value},
/// best_figures, evaluations, batches, restarts, diverged, invalid, missing_figure, interrupted,
/// threads, wall_s, evaluations_per_s, history (per batch: batch, evaluations, best, mean).
nlohmann::ordered_json TuneReport(const TuneResult& result);

/// The scenario of the best evaluation as YAML (a header comment names the tune file and the
/// values); fails when the scenario does not load (it loaded for the trial, so only when the
/// files changed meanwhile).
/// With over_base_at (the path it is to be saved at), the scenario is written over the tune
/// file's base scenario instead (`base:` and only what the tuning changed;
/// config::ScenarioToYamlOverBase); an inline scenario cannot be.
sim::Result<std::string> TunedScenarioYaml(const TuneResult& result,
                                           const std::string& over_base_at = "");

/// evaluations.csv: index, batch, each parameter (by path), objective, status, feasible,
/// penalty, ReportFigures (the scored ones after the standard ones), state_hash.
std::string EvaluationsCsv(const TuneResult& result);

/// Writes the three files into dir (created). Throws std::runtime_error (or a filesystem
/// error) when a file cannot be written.
/// keep_base: tuned.yaml over the base scenario (TunedScenarioYaml's over_base_at).
void WriteTuneOutputs(const TuneResult& result, const std::string& dir, bool keep_base = false);

}  // namespace fish::tune
