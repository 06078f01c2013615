#pragma once
// The fish file format (internal to fish::config).

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "fish/sim/fish_def.h"
#include "yaml_doc.h"

namespace fish::config::internal {

/// Parses and validates a fish mapping (also building the model, so that a bad body is reported
/// at the fish's own node).
sim::FishDef ParseFish(const Doc& doc, const YAML::Node& node);
/// Writes the fish mapping into an emitter.
void EmitFish(YAML::Emitter& out, const sim::FishDef& fish);

/// The water models' names in enum order (sim::WaterModelName), for ReadChoice.
const std::vector<std::string>& WaterModelNames();

}  // namespace fish::config::internal
