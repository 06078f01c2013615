// LayOutSwimmers for scenarios without a school: the swimmers as listed, or the one default fish.
// (The school's layout arrives with the school's parser.)
#include "fish/config/scenario.h"

namespace fish::config {

sim::Result<std::vector<SwimmerDef>> LayOutSwimmers(const ScenarioDef& sc) {
  if (sc.school) return sim::Error{"school: not supported yet"};
  std::vector<SwimmerDef> out = sc.swimmers;
  if (out.empty()) out.push_back(SwimmerDef{});
  return out;
}

}  // namespace fish::config
