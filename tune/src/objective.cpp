#include "fish/tune/objective.h"

#include <algorithm>
#include <cmath>

#include "fish/config/suggest.h"

namespace fish::tune {
namespace {

// Splits "a.b.c" at the dots.
std::vector<std::string> Split(const std::string& path) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t dot = path.find('.', start);
    out.push_back(path.substr(start, dot - start));
    if (dot == std::string::npos) return out;
    start = dot + 1;
  }
}

// A whole number written in decimal digits, or -1.
long Index(const std::string& s) {
  if (s.empty() || s.size() > 9 || !std::all_of(s.begin(), s.end(), ::isdigit)) return -1;
  return std::stol(s);
}

// Why `key` is not a key of object `o` (with the closest key), for figure messages.
std::string UnknownKey(const nlohmann::ordered_json& o, const std::string& key,
                       const std::string& figure) {
  std::vector<std::string> keys;
  for (const auto& [k, v] : o.items()) keys.push_back(k);
  const std::string best = config::ClosestName(key, keys, 4);
  std::string msg = "unknown figure '" + figure + "': no key '" + key + "'";
  if (!best.empty()) return msg + " (did you mean '" + best + "'?)";
  msg += "; keys:";
  for (const auto& [k, v] : o.items()) msg += " " + k;
  return msg;
}

// The turn record's keys (summary.json's turns entries).
const std::vector<std::string> kTurnKeys = {
    "commanded_deg", "achieved_deg",          "settled_deg",     "start_s",         "duration_s",
    "tail_beats",    "speed_before_bl_per_s", "speed_ratio_max", "speed_ratio_min", "timed_out",
    "interrupted"};

// "" when the figure path is valid in the skeleton, else why not.
std::string CheckPath(const nlohmann::ordered_json& skeleton, const std::string& figure,
                      int turns) {
  const std::vector<std::string> keys = Split(figure);
  const nlohmann::ordered_json* cur = &skeleton;
  for (size_t k = 0; k < keys.size(); ++k) {
    if (cur->is_null()) return "";  // filled by the run (energy.per_beat, ...)
    if (cur->is_array()) {
      // turns.N.KEY: N must be a turn of the schedule, KEY a turn record's key.
      const long n = Index(keys[k]);
      if (n < 0 || n >= turns)
        return "unknown figure '" + figure + "': '" + keys[k] +
               "' is not a turn (the schedule has " + std::to_string(turns) + " turn command" +
               (turns == 1 ? "" : "s") + ")";
      if (k + 2 != keys.size() ||
          std::find(kTurnKeys.begin(), kTurnKeys.end(), keys[k + 1]) == kTurnKeys.end()) {
        std::string msg = "unknown figure '" + figure + "': a turn's figures are";
        for (const std::string& t : kTurnKeys) msg += " " + t;
        return msg;
      }
      return "";
    }
    if (!cur->is_object() || !cur->contains(keys[k]))
      return cur->is_object()
                 ? UnknownKey(*cur, keys[k], figure)
                 : "unknown figure '" + figure + "': '" + keys[k - 1] + "' is a single value";
    cur = &(*cur)[keys[k]];
  }
  if (cur->is_number() || cur->is_boolean() || cur->is_null()) return "";
  return "figure '" + figure + "' is not a number (name one of its entries)";
}

}  // namespace

std::vector<std::string> ReportFigures(const config::TuneDef& tune) {
  std::vector<std::string> out = kReportFigures;
  auto add = [&](const std::string& f) {
    if (std::find(out.begin(), out.end(), f) == out.end()) out.push_back(f);
  };
  for (const config::TuneTermDef& t : tune.objective) add(t.figure);
  for (const config::TuneConstraintDef& c : tune.constraints) add(c.figure);
  return out;
}

std::optional<double> FigureValue(const nlohmann::ordered_json& summary, const std::string& path) {
  const nlohmann::ordered_json* cur = &summary;
  for (const std::string& key : Split(path)) {
    if (cur->is_object() && cur->contains(key)) {
      cur = &(*cur)[key];
    } else if (cur->is_array() && Index(key) >= 0 &&
               static_cast<size_t>(Index(key)) < cur->size()) {
      cur = &(*cur)[static_cast<size_t>(Index(key))];
    } else {
      return std::nullopt;
    }
  }
  if (cur->is_boolean()) return cur->get<bool>() ? 1.0 : 0.0;
  if (!cur->is_number()) return std::nullopt;
  const double v = cur->get<double>();
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

sim::Result<bool> CheckFigures(const config::TuneDef& tune, const nlohmann::ordered_json& skeleton,
                               int turns) {
  auto check = [&](const std::string& figure, const std::string& where) -> std::string {
    const std::string why = CheckPath(skeleton, figure, turns);
    return why.empty() ? "" : where + ": " + why;
  };
  for (const config::TuneTermDef& t : tune.objective)
    if (std::string e = check(t.figure, t.where); !e.empty()) return sim::Error{e};
  for (const config::TuneConstraintDef& c : tune.constraints)
    if (std::string e = check(c.figure, c.where); !e.empty()) return sim::Error{e};
  return true;
}

Score ScoreSummary(const config::TuneDef& tune, const nlohmann::ordered_json& summary) {
  Score s;
  for (const config::TuneTermDef& t : tune.objective) {
    const std::optional<double> f = FigureValue(summary, t.figure);
    if (!f) {
      s.missing = t.figure;
      return s;
    }
    switch (t.kind) {
      case config::TermKind::kMaximize:
        s.objective -= t.weight * *f;
        break;
      case config::TermKind::kMinimize:
        s.objective += t.weight * *f;
        break;
      case config::TermKind::kTarget:
        s.objective += t.weight * (*f - t.target) * (*f - t.target);
        break;
      case config::TermKind::kRange: {
        const double d = *f < t.lo ? t.lo - *f : *f > t.hi ? *f - t.hi : 0.0;
        s.objective += t.weight * d * d;
        break;
      }
    }
  }
  // Constraints: an exact (linear) penalty per unit of violation.
  for (const config::TuneConstraintDef& c : tune.constraints) {
    const std::optional<double> f = FigureValue(summary, c.figure);
    if (!f) {
      s.missing = c.figure;
      return s;
    }
    const double v = *f < c.lo ? c.lo - *f : *f > c.hi ? *f - c.hi : 0.0;
    if (v > 0) s.feasible = false;
    s.penalty += c.penalty * v;
  }
  s.objective += s.penalty;
  return s;
}

}  // namespace fish::tune
