#pragma once
/// \file
/// A parameter sweep (`fishsim sweep`, docs/tuning.md, Sweeps): a scenario run once per point of
/// a grid, the product of `--vary KEY=V1,V2,...` or `KEY=START:STOP:STEP` axes, each run a trial
/// of the tuner's machinery (a world run through the world library, the effort figures added)
/// spread over threads and MPI ranks. Every run's row holds its varied values and every figure
/// of its summary.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fish/sim/result.h"
#include "fish/tune/ranks.h"

namespace fish::tune {

/// One --vary: a dotted key (as for --set) and its values, as --set text.
struct SweepAxis {
  std::string key;                  ///< "controller.phase_lag_deg".
  std::vector<std::string> values;  ///< At least one.
};

/// Parses "KEY=V1,V2,..." (values as written) or "KEY=START:STOP:STEP" (numbers START,
/// START+STEP, ... up to STOP included when within 1e-9 steps of it; STEP > 0 and STOP >=
/// START, or STEP < 0 and STOP <= START; at most 100000 values). The error is "--vary TEXT: why".
sim::Result<SweepAxis> ParseVary(const std::string& text);

/// What to sweep.
struct SweepDef {
  std::string scenario;           ///< The scenario file.
  std::vector<std::string> sets;  ///< Fixed overrides (KEY=VALUE), applied before the axes.
  std::vector<SweepAxis> axes;    ///< At least one.
};

/// The grid: every combination of one value per axis, the first axis slowest (row-major); each
/// point is the value index on each axis.
std::vector<std::vector<size_t>> GridPoints(const std::vector<SweepAxis>& axes);

/// The overrides of grid point `point`: the fixed sets, then KEY=VALUE per axis.
std::vector<std::string> PointOverrides(const SweepDef& sweep, const std::vector<size_t>& point);

/// Checks the sweep before any run: the scenario loads and its world builds with each axis at
/// each of its values (the others at their first); the error is the loader's FILE:LINE:COL one.
sim::Result<bool> CheckSweep(const SweepDef& sweep);

/// One run of a sweep.
struct SweepRun {
  std::string status = "ok";       ///< ok, diverged (a step failed) or invalid (did not build).
  std::string failure;             ///< Why not ok ("" when ok).
  nlohmann::ordered_json summary;  ///< summary.json's content without wall_s, plus the effort
                                   ///< figures; null when invalid.
};

/// Runs the scenario with these overrides to its end (never throws).
SweepRun RunSweepPoint(const SweepDef& sweep, const std::vector<std::string>& overrides);

/// Runs every grid point, spread over the ranks (a collective call) and `threads` threads each
/// (0 = every core); the runs in grid order, the same on any thread or rank count.
std::vector<SweepRun> RunSweep(const SweepDef& sweep, const Ranks& ranks, int threads);

/// The dotted paths of every number, boolean and string in a summary ("turns.0.tail_beats"),
/// in the summary's order, with their values.
std::vector<std::pair<std::string, nlohmann::ordered_json>> FlattenSummary(
    const nlohmann::ordered_json& summary);

/// sweep.csv: index, each axis's key, status, then every figure any run has (the union in
/// first-seen order; empty where a run lacks it).
std::string SweepCsv(const SweepDef& sweep, const std::vector<SweepRun>& runs);

/// sweep.json: scenario, sets, vary [{key, values}], runs [{index, values {key: text}, status,
/// failure, summary}].
nlohmann::ordered_json SweepJson(const SweepDef& sweep, const std::vector<SweepRun>& runs);

}  // namespace fish::tune
