#pragma once
// The scenarios `fishsim init` writes (scenario_templates.cpp): complete, commented, and each
// runs as it is (tests/cli_test.cpp runs them).

#include <string>

namespace fishsim {

/// The fish file the templates name, found through the search path (fish/config/search_path.h).
inline constexpr const char* kTemplateFish = "fish/tu_25cm.yaml";

/// The scenario text of a kind ("cruise", "turn", "school"), or null for another word.
const std::string* ScenarioTemplate(const std::string& kind);

/// The kinds, "cruise, turn, school", for messages.
std::string ScenarioTemplateKinds();

}  // namespace fishsim
