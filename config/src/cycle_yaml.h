#pragma once
// controller.cycle: the learned muscle cycle's YAML (internal to fish::config).

#include <yaml-cpp/yaml.h>

#include "fish/sim/activation_cycle.h"
#include "yaml_doc.h"

namespace fish::config::internal {

/// Parses controller.cycle: {frequency_hz, front_left, front_right, middle_left, middle_right,
/// back_left, back_right}, every key required, each group a list of kMinCyclePoints to
/// kMaxCyclePoints activations in [0, 1], all six of the same length.
sim::ActivationCycle ParseCycle(const Doc& doc, const YAML::Node& node);
/// Writes a defined cycle as a block mapping (one flow list per group).
void EmitCycle(YAML::Emitter& out, const sim::ActivationCycle& cycle);

}  // namespace fish::config::internal
