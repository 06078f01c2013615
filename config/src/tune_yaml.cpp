// Tune files (fish/config/tune_file.h): parsing and validation against the base scenario.

#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>

#include "fish/config/tune_file.h"
#include "scenario_parse.h"
#include "yaml_doc.h"

namespace fish::config {
namespace {

using internal::ConfigError;
using internal::Doc;
using internal::MapReader;
using internal::ReadNumber;

const std::vector<std::string> kMethods = {"cmaes", "nelder-mead", "sbplx"};

// "FILE:LINE:COL" of a node (1-based), for messages written after parsing.
std::string Where(const Doc& doc, const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return doc.file();
  return doc.file() + ":" + std::to_string(m.line + 1) + ":" + std::to_string(m.column + 1);
}

// A scenario error about one override, without its "--set TEXT: " prefix (the caller names the
// entry instead).
std::string Reason(const std::string& message, const std::string& text) {
  const std::string prefix = "--set " + text + ": ";
  return message.compare(0, prefix.size(), prefix) == 0 ? message.substr(prefix.size()) : message;
}

// The scenario's tree (with the tune file's `set`) and the number at a dotted path, reaching
// into the fish file for fish.*; nullopt when the path is not written or not a number.
std::optional<double> ValueAt(const TuneDef& t, const std::vector<std::string>& path) {
  Doc doc(t.scenario_file);
  YAML::Node root = internal::LoadYamlFile(doc);
  if (!t.scenario_key.empty()) root = internal::EmbeddedScenario(doc, root, t.scenario_key);
  for (const std::string& text : t.sets) {
    auto [keys, value] = internal::SplitOverride(text);
    internal::ApplyOverride(doc, root, text, keys, value);
  }
  YAML::Node cur = root;
  for (size_t k = 0; k < path.size(); ++k) {
    // A fish file named by path: continue in that file's tree.
    if (k == 1 && path[0] == "fish" && cur.IsScalar()) {
      std::filesystem::path p(cur.Scalar());
      if (p.is_relative()) p = std::filesystem::path(t.scenario_file).parent_path() / p;
      Doc fish_doc(p.lexically_normal().string());
      cur.reset(internal::LoadYamlFile(fish_doc));
    }
    YAML::Node next;
    if (cur.IsSequence()) {
      char* end = nullptr;
      const unsigned long idx = std::strtoul(path[k].c_str(), &end, 10);
      if (*end != '\0' || idx >= cur.size()) return std::nullopt;
      next.reset(cur[idx]);
    } else if (cur.IsMap()) {
      bool found = false;
      for (const auto& kv : cur)
        if (kv.first.IsScalar() && kv.first.Scalar() == path[k]) {
          next.reset(kv.second);
          found = true;
        }
      if (!found) return std::nullopt;
    } else {
      return std::nullopt;
    }
    cur.reset(next);
  }
  if (!cur.IsScalar()) return std::nullopt;
  try {
    return cur.as<double>();
  } catch (const YAML::Exception&) {
    return std::nullopt;
  }
}

// Why the scenario does not load with the parameter at value ("" when it does).
std::string ValueError(const TuneDef& t, const TuneParamDef& p, double value) {
  const std::string text = TuneOverride(p, value);
  auto sc = LoadTuneScenario(t, {text});
  return sc.ok() ? "" : Reason(sc.error().message, text);
}

// Fails at the entry when the scenario does not load with the parameter at min, at max or at
// its initial value. A path the scenario does not have (an unknown key, with a "did you mean";
// a list index past the end) fails at every value and is reported at the path; a value outside
// the key's own range at that value's node.
struct Checked {
  double value;
  const char* name;
  YAML::Node node;
};
void CheckValues(const Doc& doc, const TuneDef& t, const TuneParamDef& p,
                 const YAML::Node& path_node, const std::vector<Checked>& checks) {
  std::vector<std::string> why;
  for (const Checked& c : checks) why.push_back(ValueError(t, p, c.value));
  bool all = true;
  for (const std::string& w : why) all = all && !w.empty();
  if (all) doc.Fail(path_node, "parameter " + p.path + ": " + why.front());
  for (size_t k = 0; k < checks.size(); ++k)
    if (!why[k].empty())
      doc.Fail(checks[k].node, "parameter " + p.path + " at " + checks[k].name + " " +
                                   internal::Num(checks[k].value) + ": " + why[k]);
}

TuneParamDef ParseParam(const Doc& doc, const YAML::Node& node, const TuneDef& t, size_t k) {
  const std::string what = "parameters[" + std::to_string(k) + "]";
  MapReader m(doc, node, what, {"path", "min", "max", "scale", "type", "initial"});
  TuneParamDef p;
  p.where = Where(doc, node);
  const YAML::Node path_node = m.Require("path");
  p.path = internal::ReadString(doc, path_node, what + ".path");
  const YAML::Node min_node = m.Require("min"), max_node = m.Require("max");
  p.min = ReadNumber(doc, min_node, what + ".min", -1e300, 1e300);
  p.max = ReadNumber(doc, max_node, what + ".max", -1e300, 1e300);
  if (!(p.max > p.min))
    doc.Fail(max_node, what + ".max (" + internal::Num(p.max) + ") must be above min (" +
                           internal::Num(p.min) + ")");
  if (auto v = m.Get("scale"); v.IsDefined())
    p.log = internal::ReadChoice(doc, v, what + ".scale", {"linear", "log"}) == 1;
  if (p.log && !(p.min > 0))
    doc.Fail(min_node, what + ".min must be > 0 on a log scale (got " + internal::Num(p.min) + ")");
  if (auto v = m.Get("type"); v.IsDefined())
    p.integer = internal::ReadChoice(doc, v, what + ".type", {"real", "integer"}) == 1;
  const YAML::Node initial_node = m.Get("initial");
  m.Done();
  // The path must name a value of the scenario, at both bounds and at the start.
  const std::vector<std::string> keys = internal::SplitOverride(p.path + "=0").first;
  if (initial_node.IsDefined()) {
    p.initial = ReadNumber(doc, initial_node, what + ".initial", p.min, p.max);
    CheckValues(
        doc, t, p, path_node,
        {{p.min, "min", min_node}, {p.max, "max", max_node}, {p.initial, "initial", initial_node}});
    return p;
  }
  CheckValues(doc, t, p, path_node, {{p.min, "min", min_node}, {p.max, "max", max_node}});
  const std::optional<double> v = ValueAt(t, keys);
  if (!v)
    doc.Fail(path_node, "parameter " + p.path +
                            " is not written in the scenario, so its starting value is unknown: "
                            "give initial: VALUE");
  if (*v < p.min || *v > p.max)
    doc.Fail(path_node, "parameter " + p.path + ": the scenario's value " + internal::Num(*v) +
                            " is outside [min, max] = [" + internal::Num(p.min) + ", " +
                            internal::Num(p.max) + "]: widen the bounds or give initial");
  p.initial = *v;
  return p;
}

// Which figure a term scores and how: maximize: F, minimize: F, or figure: F with target or a
// range (min, max).
TuneTermDef ParseTerm(const Doc& doc, const YAML::Node& node, size_t k) {
  const std::string what = "objective[" + std::to_string(k) + "]";
  MapReader m(doc, node, what,
              {"maximize", "minimize", "figure", "target", "min", "max", "weight"});
  TuneTermDef t;
  const YAML::Node mx = m.Get("maximize"), mn = m.Get("minimize"), fig = m.Get("figure");
  const int given = mx.IsDefined() + mn.IsDefined() + fig.IsDefined();
  if (given != 1)
    doc.Fail(node, what +
                       " needs exactly one of maximize: FIGURE, minimize: FIGURE or figure: "
                       "FIGURE (with target or min/max)");
  const YAML::Node name = mx.IsDefined() ? mx : mn.IsDefined() ? mn : fig;
  t.figure = internal::ReadString(doc, name, what + " figure");
  t.where = Where(doc, name);
  const YAML::Node target = m.Get("target"), lo = m.Get("min"), hi = m.Get("max");
  if (fig.IsDefined()) {
    if (target.IsDefined() == (lo.IsDefined() || hi.IsDefined()))
      doc.Fail(node, what + ": figure: needs either target: VALUE or min:/max: (a range)");
    t.kind = target.IsDefined() ? TermKind::kTarget : TermKind::kRange;
    if (target.IsDefined()) t.target = ReadNumber(doc, target, what + ".target", -1e300, 1e300);
    if (lo.IsDefined()) t.lo = ReadNumber(doc, lo, what + ".min", -1e300, 1e300);
    if (hi.IsDefined()) t.hi = ReadNumber(doc, hi, what + ".max", -1e300, 1e300);
    if (t.lo > t.hi) doc.Fail(hi, what + ".max must not be below min");
  } else {
    t.kind = mx.IsDefined() ? TermKind::kMaximize : TermKind::kMinimize;
    const YAML::Node extra = target.IsDefined() ? target : lo.IsDefined() ? lo : hi;
    if (extra.IsDefined())
      doc.Fail(extra, what + ": target, min and max go with figure:, not with maximize/minimize");
  }
  if (auto v = m.Get("weight"); v.IsDefined())
    t.weight = ReadNumber(doc, v, what + ".weight", 0, 1e300);
  m.Done();
  return t;
}

TuneConstraintDef ParseConstraint(const Doc& doc, const YAML::Node& node, size_t k) {
  const std::string what = "constraints[" + std::to_string(k) + "]";
  MapReader m(doc, node, what, {"figure", "min", "max", "penalty"});
  TuneConstraintDef c;
  const YAML::Node fig = m.Require("figure");
  c.figure = internal::ReadString(doc, fig, what + ".figure");
  c.where = Where(doc, fig);
  const YAML::Node lo = m.Get("min"), hi = m.Get("max");
  if (!lo.IsDefined() && !hi.IsDefined()) doc.Fail(node, what + " needs min:, max: or both");
  if (lo.IsDefined()) c.lo = ReadNumber(doc, lo, what + ".min", -1e300, 1e300);
  if (hi.IsDefined()) c.hi = ReadNumber(doc, hi, what + ".max", -1e300, 1e300);
  if (c.lo > c.hi) doc.Fail(hi, what + ".max must not be below min");
  if (auto v = m.Get("penalty"); v.IsDefined())
    c.penalty = ReadNumber(doc, v, what + ".penalty", 0, 1e300, true);
  m.Done();
  return c;
}

TuneOptimizerDef ParseOptimizer(const Doc& doc, const YAML::Node& node) {
  MapReader m(doc, node, "optimizer", {"method", "population", "sigma0", "restarts", "xtol"});
  TuneOptimizerDef o;
  if (auto v = m.Get("method"); v.IsDefined())
    o.method = static_cast<TuneMethod>(internal::ReadChoice(doc, v, "optimizer.method", kMethods));
  const bool cmaes = o.method == TuneMethod::kCmaes;
  auto cmaes_only = [&](const char* key) {
    YAML::Node v = m.Get(key);
    if (v.IsDefined() && !cmaes)
      doc.Fail(v, std::string("optimizer.") + key + " applies to method cmaes only");
    return v;
  };
  if (auto v = cmaes_only("population"); v.IsDefined())
    o.population = internal::ReadInt(doc, v, "optimizer.population", 5, 100000);
  if (auto v = m.Get("restarts"); v.IsDefined())
    o.restarts = internal::ReadBool(doc, v, "optimizer.restarts");
  if (auto v = m.Get("sigma0"); v.IsDefined())
    o.sigma0 = ReadNumber(doc, v, "optimizer.sigma0", 0, 1, true);
  if (auto v = m.Get("xtol"); v.IsDefined())
    o.xtol = ReadNumber(doc, v, "optimizer.xtol", 0, 1, true);
  m.Done();
  return o;
}

// The scenario key: a path (relative to the tune file) or an inline mapping.
void ParseScenarioKey(const Doc& doc, const YAML::Node& node, TuneDef& t) {
  if (node.IsMap()) {
    t.scenario_file = t.file;
    t.scenario_key = "scenario";
    return;
  }
  const std::string s = internal::ReadString(doc, node, "scenario (a file path or a mapping)");
  std::filesystem::path p(s);
  if (p.is_relative()) p = std::filesystem::path(t.file).parent_path() / p;
  t.scenario_file = p.lexically_normal().string();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec))
    doc.Fail(node, "scenario file '" + s + "' not found (looked for " + t.scenario_file + ")");
}

// A list of entries, each parsed by fn(node, index).
template <typename T, typename Fn>
std::vector<T> ParseList(const Doc& doc, const YAML::Node& node, const std::string& what,
                         bool non_empty, Fn&& fn) {
  internal::RequireSequence(doc, node, what);
  if (non_empty && node.size() == 0) doc.Fail(node, what + " must not be empty");
  std::vector<T> out;
  for (size_t k = 0; k < node.size(); ++k) out.push_back(fn(YAML::Node(node[k]), k));
  return out;
}

TuneDef Parse(const std::string& path) {
  Doc doc(path);
  const YAML::Node root = internal::LoadYamlFile(doc);
  MapReader m(doc, root, "tune file",
              {"scenario", "set", "parameters", "objective", "constraints", "optimizer", "budget",
               "seed", "failure_objective"});
  TuneDef t;
  t.file = path;
  ParseScenarioKey(doc, m.Require("scenario"), t);
  if (auto v = m.Get("set"); v.IsDefined()) {
    t.sets = ParseList<std::string>(doc, v, "set", false, [&](const YAML::Node& n, size_t) {
      return internal::ReadString(doc, n, "set entry (KEY.PATH=VALUE)");
    });
    for (size_t k = 0; k < t.sets.size(); ++k) internal::SplitOverride(t.sets[k]);
  }
  // The base scenario must load before any parameter is checked against it.
  if (auto base = LoadTuneScenario(t); !base.ok()) throw ConfigError(base.error().message);
  const YAML::Node params = m.Require("parameters");
  t.parameters = ParseList<TuneParamDef>(
      doc, params, "parameters", true,
      [&](const YAML::Node& n, size_t k) { return ParseParam(doc, n, t, k); });
  for (size_t a = 0; a < t.parameters.size(); ++a)
    for (size_t b = 0; b < a; ++b)
      if (t.parameters[a].path == t.parameters[b].path)
        doc.Fail(params[a], "parameter " + t.parameters[a].path + " is listed twice");
  t.objective =
      ParseList<TuneTermDef>(doc, m.Require("objective"), "objective", true,
                             [&](const YAML::Node& n, size_t k) { return ParseTerm(doc, n, k); });
  if (auto v = m.Get("constraints"); v.IsDefined())
    t.constraints = ParseList<TuneConstraintDef>(
        doc, v, "constraints", false,
        [&](const YAML::Node& n, size_t k) { return ParseConstraint(doc, n, k); });
  if (auto v = m.Get("optimizer"); v.IsDefined()) t.optimizer = ParseOptimizer(doc, v);
  if (auto v = m.Get("budget"); v.IsDefined())
    t.budget = internal::ReadInt(doc, v, "budget (simulations)", 2, 10000000);
  if (auto v = m.Get("seed"); v.IsDefined())
    t.seed = static_cast<std::uint64_t>(
        internal::ReadWholeNumber(doc, v, "seed", 0, std::int64_t{1} << 62));
  if (auto v = m.Get("failure_objective"); v.IsDefined())
    t.failure_objective = ReadNumber(doc, v, "failure_objective", -1e300, 1e300);
  m.Done();
  return t;
}

}  // namespace

std::string TuneOverride(const TuneParamDef& param, double value) {
  if (param.integer) return param.path + "=" + std::to_string(std::llround(value));
  return param.path + "=" + internal::Num(value);
}

sim::Result<ScenarioDef> LoadTuneScenario(const TuneDef& tune,
                                          const std::vector<std::string>& overrides) {
  std::vector<std::string> all = tune.sets;
  all.insert(all.end(), overrides.begin(), overrides.end());
  if (tune.scenario_key.empty()) return LoadScenarioFile(tune.scenario_file, all);
  return internal::LoadEmbeddedScenario(tune.scenario_file, tune.scenario_key, all);
}

sim::Result<TuneDef> LoadTuneFile(const std::string& path) {
  try {
    return Parse(path);
  } catch (const ConfigError& e) {
    return sim::Error{e.what()};
  } catch (const std::exception& e) {  // yaml-cpp, std::filesystem, ...
    return sim::Error{path + ": " + e.what()};
  }
}

}  // namespace fish::config
