#include "fish/tune/sweep.h"

#include <charconv>
#include <cmath>
#include <exception>

#include "fish/config/scenario.h"
#include "fish/tune/trial.h"
#include "fish/world/world.h"

namespace fish::tune {
namespace {

// Shortest round-trip text of a number.
std::string Num(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// The whole of s as a finite number.
bool ParseNumber(const std::string& s, double& v) {
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, v);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(v);
}

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  size_t at = 0;
  for (size_t k; (k = s.find(sep, at)) != std::string::npos; at = k + 1)
    out.push_back(s.substr(at, k - at));
  out.push_back(s.substr(at));
  return out;
}

void Flatten(const nlohmann::ordered_json& j, const std::string& prefix,
             std::vector<std::pair<std::string, nlohmann::ordered_json>>& out) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end(); ++it)
      Flatten(it.value(), prefix.empty() ? it.key() : prefix + "." + it.key(), out);
  } else if (j.is_array()) {
    for (size_t k = 0; k < j.size(); ++k)
      Flatten(j[k], prefix.empty() ? std::to_string(k) : prefix + "." + std::to_string(k), out);
  } else if (!j.is_null()) {
    out.emplace_back(prefix, j);
  }
}

}  // namespace

sim::Result<SweepAxis> ParseVary(const std::string& text) {
  auto bad = [&](const std::string& why) { return sim::Error{"--vary " + text + ": " + why}; };
  const size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    return bad("expected KEY=V1,V2,... or KEY=START:STOP:STEP");
  SweepAxis axis;
  axis.key = text.substr(0, eq);
  const std::string rhs = text.substr(eq + 1);
  const std::vector<std::string> range = Split(rhs, ':');
  if (range.size() == 3) {
    double start, stop, step;
    if (!ParseNumber(range[0], start) || !ParseNumber(range[1], stop) ||
        !ParseNumber(range[2], step))
      return bad("START:STOP:STEP must be three numbers");
    if (step == 0 || (stop - start) * step < 0)
      return bad("STEP must be non-zero and lead from START to STOP");
    const double n = std::floor((stop - start) / step + 1e-9);
    if (n >= 100000) return bad("more than 100000 values");
    for (long long k = 0; k <= static_cast<long long>(n); ++k)
      axis.values.push_back(Num(start + static_cast<double>(k) * step));
    return axis;
  }
  if (range.size() != 1) return bad("a range is START:STOP:STEP (three numbers)");
  for (const std::string& v : Split(rhs, ',')) {
    if (v.empty()) return bad("an empty value");
    axis.values.push_back(v);
  }
  return axis;
}

std::vector<std::vector<size_t>> GridPoints(const std::vector<SweepAxis>& axes) {
  std::vector<std::vector<size_t>> points{{}};
  for (const SweepAxis& a : axes) {
    std::vector<std::vector<size_t>> next;
    for (const auto& p : points)
      for (size_t k = 0; k < a.values.size(); ++k) {
        next.push_back(p);
        next.back().push_back(k);
      }
    points = std::move(next);
  }
  return points;
}

std::vector<std::string> PointOverrides(const SweepDef& s, const std::vector<size_t>& point) {
  std::vector<std::string> o = s.sets;
  for (size_t a = 0; a < s.axes.size(); ++a)
    o.push_back(s.axes[a].key + "=" + s.axes[a].values[point[a]]);
  return o;
}

sim::Result<bool> CheckSweep(const SweepDef& s) {
  for (size_t a = 0; a < s.axes.size(); ++a)
    for (size_t k = 0; k < s.axes[a].values.size(); ++k) {
      std::vector<size_t> point(s.axes.size(), 0);
      point[a] = k;
      auto sc = config::LoadScenarioFile(s.scenario, PointOverrides(s, point));
      if (!sc.ok()) {
        // The loader names an override --set; this one came from --vary.
        const std::string set = "--set " + s.axes[a].key + "=";
        const std::string& m = sc.error().message;
        return sim::Error{m.rfind(set, 0) == 0 ? "--vary " + m.substr(6) : m};
      }
      auto w = world::World::Create(sc.value());
      if (!w.ok())
        return sim::Error{s.scenario + ": with " + s.axes[a].key + "=" + s.axes[a].values[k] +
                          ": " + w.error().message};
    }
  return true;
}

SweepRun RunSweepPoint(const SweepDef& s, const std::vector<std::string>& overrides) {
  SweepRun r;
  try {
    auto sc = config::LoadScenarioFile(s.scenario, overrides);
    if (!sc.ok()) {
      r.status = "invalid";
      r.failure = sc.error().message;
      return r;
    }
    auto w = world::World::Create(sc.value());
    if (!w.ok()) {
      r.status = "invalid";
      r.failure = w.error().message;
      return r;
    }
    world::RunInfo info;
    r.summary = RunWorldSummary(w.value(), info);
    r.summary.erase("wall_s");  // the one figure that depends on the machine's load
    if (!info.complete) {
      r.status = "diverged";
      r.failure = info.failure;
    }
  } catch (const std::exception& e) {  // no run may end the sweep
    r.status = "invalid";
    r.failure = e.what();
  }
  return r;
}

std::vector<SweepRun> RunSweep(const SweepDef& s, const Ranks& ranks, int threads) {
  const std::vector<std::vector<size_t>> points = GridPoints(s.axes);
  const std::vector<std::string> bytes =
      ranks.Spread(points.size(), [&](const std::vector<size_t>& mine) {
        std::vector<std::string> out(mine.size());
        ForEachJob(mine.size(), threads, [&](size_t j) {
          const SweepRun r = RunSweepPoint(s, PointOverrides(s, points[mine[j]]));
          out[j] =
              nlohmann::ordered_json{
                  {"status", r.status}, {"failure", r.failure}, {"summary", r.summary}}
                  .dump();
        });
        return out;
      });
  std::vector<SweepRun> runs;
  for (const std::string& b : bytes) {
    const auto j = nlohmann::ordered_json::parse(b);
    runs.push_back({j["status"].get<std::string>(), j["failure"].get<std::string>(), j["summary"]});
  }
  return runs;
}

std::vector<std::pair<std::string, nlohmann::ordered_json>> FlattenSummary(
    const nlohmann::ordered_json& summary) {
  std::vector<std::pair<std::string, nlohmann::ordered_json>> out;
  Flatten(summary, "", out);
  return out;
}

}  // namespace fish::tune
