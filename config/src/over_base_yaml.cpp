// A scenario saved over a base file (docs/scenarios.md, Starting from another file): `base:` and
// only the keys that differ from what the base gives, so the saved file shows the change.

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <string>

#include "fish/config/scenario.h"
#include "fish/config/search_path.h"

namespace fish::config {
namespace {

namespace fs = std::filesystem;

// Whether two YAML trees print the same (both come from ScenarioToYaml, so numbers are written
// the same way).
bool Same(const YAML::Node& a, const YAML::Node& b) { return YAML::Dump(a) == YAML::Dump(b); }

// The keys of `full` that differ from `base`: mappings key by key, at every depth (as base:
// merges them); a list, a value, or the fish (whose file is read after merging, so it is laid
// over a base's fish path as a whole) whole. A key of base that full lacks cannot be written
// (base: has no deletion): its dotted path goes to *missing.
YAML::Node Diff(const YAML::Node& full, const YAML::Node& base, const std::string& path,
                std::string* missing) {
  YAML::Node out(YAML::NodeType::Map);
  for (const auto& kv : base)
    if (!full[kv.first.Scalar()] && missing->empty()) *missing = path + kv.first.Scalar();
  for (const auto& kv : full) {
    const std::string key = kv.first.Scalar();
    const YAML::Node b = base[key];
    if (!b) {
      out[key] = kv.second;
    } else if (kv.second.IsMap() && b.IsMap() && !(path.empty() && key == "fish")) {
      YAML::Node d = Diff(kv.second, b, path + key + ".", missing);
      if (d.size() > 0) out[key] = d;
    } else if (!Same(kv.second, b)) {
      out[key] = kv.second;
    }
  }
  return out;
}

// `base: FILE` and the differences, as YAML text.
std::string Text(const std::string& base_written, const YAML::Node& diff) {
  YAML::Emitter e;
  e << YAML::BeginMap << YAML::Key << "base" << YAML::Value << base_written;
  for (const auto& kv : diff) e << YAML::Key << kv.first << YAML::Value << kv.second;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

}  // namespace

sim::Result<std::string> ScenarioToYamlOverBase(const ScenarioDef& scenario,
                                                const std::string& base_file,
                                                const std::string& saved_file) {
  auto base = LoadScenarioFile(base_file);
  if (!base.ok()) return base.error();
  const std::string full_text = ScenarioToYaml(scenario);
  std::string missing;
  const YAML::Node diff =
      Diff(YAML::Load(full_text), YAML::Load(ScenarioToYaml(base.value())), "", &missing);
  if (!missing.empty())
    return sim::Error{base_file + ": cannot save over this base: it has " + missing +
                      ", which the scenario has not (a base's keys cannot be removed)"};
  // base: relative to the saved file's folder (absolute when there is no relative way).
  std::error_code ec;
  const fs::path absolute_base = fs::absolute(base_file, ec);
  const fs::path folder = fs::absolute(saved_file, ec).parent_path();
  fs::path rel = absolute_base.lexically_relative(folder);
  if (rel.empty()) rel = absolute_base;
  // The file must load back to the same scenario (checked with the base's absolute path,
  // since the text is not yet where it will be saved).
  auto again = LoadScenarioText(Text(absolute_base.string(), diff), saved_file);
  if (!again.ok()) return sim::Error{"cannot save over " + base_file + ": " + again.error().message};
  if (ScenarioToYaml(again.value()) != full_text)
    return sim::Error{"cannot save over " + base_file +
                      ": the file would not load back to this scenario"};
  return Text(rel.string(), diff);
}

sim::Result<std::string> ScenarioBaseFile(const std::string& scenario_file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(scenario_file);
  } catch (const YAML::Exception& e) {
    return sim::Error{scenario_file + ": " + e.what()};
  }
  if (!root.IsMap() || !root["base"] || !root["base"].IsScalar()) return scenario_file;
  // Resolved as the loader resolves base: (its file's folder, then the search path).
  const std::string written = root["base"].Scalar();
  const auto found = FindDataFile(written, fs::path(scenario_file).parent_path().string());
  if (!found) return sim::Error{scenario_file + ": its base " + written + " is not found"};
  return *found;
}

}  // namespace fish::config
