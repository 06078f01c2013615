#pragma once
// Many fish in one scenario: the swimmers list and the school (internal to fish::config).

#include <yaml-cpp/yaml.h>

#include <vector>

#include "fish/config/scenario.h"
#include "yaml_doc.h"

namespace fish::config::internal {

/// The fish file a scenario names at node (written as given): relative to the folder of the file
/// that wrote node, then the search path (search_path.h). A folder or a missing file fails at
/// node with prefix before the message ("" for the scenario's fish key).
std::string FindFishFile(const Doc& doc, const YAML::Node& node, const std::string& written,
                         const std::string& prefix);
/// Parses the swimmers list. A swimmer's fish path is relative to the scenario file (doc.file())
/// or absolute; swimmers naming the same file (after resolving, symbolic links followed) share
/// one FishDef object. A fish mapping instead of a path gives that swimmer its own inline body.
/// cycle_defined: the scenario's controller has a learned cycle (schedules may play it).
std::vector<SwimmerDef> ParseSwimmers(const Doc& doc, const YAML::Node& node, bool cycle_defined);
/// Parses the school mapping; num_swimmers counts toward kMaxFish with the school's count.
SchoolDef ParseSchool(const Doc& doc, const YAML::Node& node, int num_swimmers);

/// Writes the swimmers list: a swimmer's fish file as an absolute path (so the text loads from
/// any folder and swimmers of one file still share it), an inline fish inline.
void EmitSwimmers(YAML::Emitter& out, const std::vector<SwimmerDef>& swimmers);
/// Writes the school mapping (size for a box, radius for a sphere).
void EmitSchool(YAML::Emitter& out, const SchoolDef& school);

}  // namespace fish::config::internal
