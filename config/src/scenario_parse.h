#pragma once
// Scenarios held inside other files (internal to fish::config): a tune file's inline scenario.

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "yaml_doc.h"

namespace fish::config::internal {

/// The mapping under root's key (read without inserting it); an error at root when absent.
inline YAML::Node EmbeddedScenario(const Doc& doc, const YAML::Node& root, const std::string& key) {
  if (root.IsMap())
    for (const auto& kv : root)
      if (kv.first.IsScalar() && kv.first.Scalar() == key) return kv.second;
  doc.Fail(root, "missing required key '" + key + "'");
}

/// LoadScenarioFile of the scenario under the file's top-level key (messages at its lines,
/// fish paths relative to the file).
sim::Result<ScenarioDef> LoadEmbeddedScenario(const std::string& path, const std::string& key,
                                              const std::vector<std::string>& overrides);

}  // namespace fish::config::internal
