// sweep.csv and sweep.json (docs/tuning.md, Sweeps).

#include <charconv>
#include <cmath>

#include "fish/tune/sweep.h"

namespace fish::tune {
namespace {

// A CSV field: quoted when it holds a comma, a quote or a line break.
std::string Field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// A summary value as CSV text: numbers in shortest round-trip form, booleans true/false.
std::string Text(const nlohmann::ordered_json& v) {
  if (v.is_string()) return Field(v.get<std::string>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number_unsigned()) return std::to_string(v.get<unsigned long long>());
  if (v.is_number()) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v.get<double>());
    return std::string(buf, r.ptr);
  }
  return "";
}

}  // namespace

std::string SweepCsv(const SweepDef& s, const std::vector<SweepRun>& runs) {
  // The union of every run's figures, in first-seen order.
  std::vector<std::string> columns;
  std::vector<std::vector<std::pair<std::string, nlohmann::ordered_json>>> flat;
  for (const SweepRun& r : runs) {
    flat.push_back(FlattenSummary(r.summary));
    for (const auto& [key, value] : flat.back()) {
      bool seen = false;
      for (const std::string& c : columns) seen = seen || c == key;
      if (!seen) columns.push_back(key);
    }
  }
  std::string out = "index";
  for (const SweepAxis& a : s.axes) out += "," + Field(a.key);
  out += ",status";
  for (const std::string& c : columns) out += "," + Field(c);
  out += "\n";
  const std::vector<std::vector<size_t>> points = GridPoints(s.axes);
  for (size_t k = 0; k < runs.size(); ++k) {
    out += std::to_string(k);
    for (size_t a = 0; a < s.axes.size(); ++a) out += "," + Field(s.axes[a].values[points[k][a]]);
    out += "," + runs[k].status;
    for (const std::string& c : columns) {
      out += ",";
      for (const auto& [key, value] : flat[k])
        if (key == c) {
          out += Text(value);
          break;
        }
    }
    out += "\n";
  }
  return out;
}

nlohmann::ordered_json SweepJson(const SweepDef& s, const std::vector<SweepRun>& runs) {
  nlohmann::ordered_json j;
  j["scenario"] = s.scenario;
  j["sets"] = s.sets;
  j["vary"] = nlohmann::ordered_json::array();
  for (const SweepAxis& a : s.axes) j["vary"].push_back({{"key", a.key}, {"values", a.values}});
  j["runs"] = nlohmann::ordered_json::array();
  const std::vector<std::vector<size_t>> points = GridPoints(s.axes);
  for (size_t k = 0; k < runs.size(); ++k) {
    nlohmann::ordered_json values;
    for (size_t a = 0; a < s.axes.size(); ++a)
      values[s.axes[a].key] = s.axes[a].values[points[k][a]];
    j["runs"].push_back({{"index", k},
                         {"values", values},
                         {"status", runs[k].status},
                         {"failure", runs[k].failure},
                         {"summary", runs[k].summary}});
  }
  return j;
}

}  // namespace fish::tune
