#pragma once
/// \file
/// The objective of a tune file scored on a run's summary: figures named by dotted paths into
/// summary.json (plus the tuner's effort figures), weighted terms and constraint penalties.
/// Lower is better.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fish/config/tune_file.h"
#include "fish/sim/result.h"

namespace fish::tune {

/// The tuner's own figures, added to a trial's summary: the mean over steps and muscle groups
/// of the activation squared (`effort`, 0..1), of its rate squared (`activation_rate`, 1/s^2)
/// and of its second time derivative squared (`activation_accel`, 1/s^4): the effort and
/// smoothness terms of Grzeszczuk & Terzopoulos 1995.
inline const std::vector<std::string> kEffortFigures = {"effort", "activation_rate",
                                                        "activation_accel"};

/// The summary figures every trial reports (evaluations.csv's columns), then the effort ones.
inline const std::vector<std::string> kReportFigures = {"mean_speed_bl_per_s",
                                                        "tail_beat_frequency_hz",
                                                        "tail_beat_amplitude_bl",
                                                        "stride_length_bl",
                                                        "strouhal",
                                                        "tail_excursion_bl",
                                                        "strouhal_world",
                                                        "slip",
                                                        "heading_change_deg",
                                                        "min_turn_radius_bl",
                                                        "final_speed_bl_per_s",
                                                        "distance_bl",
                                                        "effort",
                                                        "activation_rate",
                                                        "activation_accel"};

/// The figures a tuning run reports for every trial: kReportFigures, then each figure the tune
/// file scores that is not among them (turns.0.tail_beats, ...), in the file's order.
std::vector<std::string> ReportFigures(const config::TuneDef& tune);

/// The number at a dotted path of a summary ("turns.0.tail_beats"); nullopt when the path is
/// absent, null or not a number (booleans read as 0 / 1).
std::optional<double> FigureValue(const nlohmann::ordered_json& summary, const std::string& path);

/// Checks every figure the tune file names against `skeleton`, the summary of the base
/// scenario's world before its first step (with the effort figures): each path must lead to a
/// number, or through a list or a null the run fills later (turns.N needs N below `turns`, the
/// number of turn commands of the schedule). The error is "FILE:LINE:COL: unknown figure ...
/// (did you mean ...)" at the figure.
sim::Result<bool> CheckFigures(const config::TuneDef& tune, const nlohmann::ordered_json& skeleton,
                               int turns);

/// A trial's score.
struct Score {
  double objective = 0.0;  ///< The weighted terms plus the penalties (lower is better).
  double penalty = 0.0;    ///< The constraints' part of it.
  bool feasible = true;    ///< Every constraint held.
  std::string missing;     ///< A figure the summary lacks (the trial then failed), or "".
};

/// Scores a summary (with the effort figures) by the tune file's objective and constraints.
Score ScoreSummary(const config::TuneDef& tune, const nlohmann::ordered_json& summary);

}  // namespace fish::tune
