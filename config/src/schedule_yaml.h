#pragma once
// Schedules: timed commands, of the scenario and of each swimmer (internal to fish::config).

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "fish/sim/controller.h"
#include "yaml_doc.h"

namespace fish::config::internal {

/// Parses a schedule list (entries {at, action, speed | direction, angle}, at non-decreasing);
/// what names it in messages ("schedule", "swimmers[2].schedule"). A cycle entry is refused
/// unless cycle_defined (the controller holds a learned cycle to play).
std::vector<sim::ScheduleEntry> ParseSchedule(const Doc& doc, const YAML::Node& node,
                                              const std::string& what, bool cycle_defined);
/// Writes a schedule list into an emitter (one flow mapping per entry).
void EmitSchedule(YAML::Emitter& out, const std::vector<sim::ScheduleEntry>& schedule);

}  // namespace fish::config::internal
