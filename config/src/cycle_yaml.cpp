#include "cycle_yaml.h"

#include <string>
#include <vector>

namespace fish::config::internal {

sim::ActivationCycle ParseCycle(const Doc& doc, const YAML::Node& node) {
  std::vector<std::string> keys = {"frequency_hz"};
  for (int g = 0; g < sim::kNumMuscleGroups; ++g) keys.emplace_back(sim::CycleGroupName(g));
  MapReader m(doc, node, "controller.cycle", keys);
  sim::ActivationCycle c;
  c.frequency_hz = ReadNumber(doc, m.Require("frequency_hz"), "controller.cycle.frequency_hz (Hz)",
                              0, 100, true);
  for (int g = 0; g < sim::kNumMuscleGroups; ++g) {
    const std::string what = std::string("controller.cycle.") + sim::CycleGroupName(g);
    const YAML::Node v = m.Require(sim::CycleGroupName(g));
    RequireSequence(doc, v, what + " (control points over one cycle)");
    const int n = static_cast<int>(v.size());
    if (n < sim::kMinCyclePoints || n > sim::kMaxCyclePoints)
      doc.Fail(v, what + " must have " + std::to_string(sim::kMinCyclePoints) + " to " +
                      std::to_string(sim::kMaxCyclePoints) + " control points (got " +
                      std::to_string(n) + ")");
    if (g > 0 && n != static_cast<int>(c.points[0].size()))
      doc.Fail(v, what + " has " + std::to_string(n) + " control points; every group needs as " +
                      "many as front_left (" + std::to_string(c.points[0].size()) + ")");
    for (int j = 0; j < n; ++j)
      c.points[static_cast<size_t>(g)].push_back(
          ReadNumber(doc, v[j], what + "[" + std::to_string(j) + "]", 0, 1));
  }
  m.Done();
  return c;
}

void EmitCycle(YAML::Emitter& out, const sim::ActivationCycle& cycle) {
  out << YAML::BeginMap << YAML::Key << "frequency_hz" << YAML::Value << Num(cycle.frequency_hz);
  for (int g = 0; g < sim::kNumMuscleGroups; ++g) {
    out << YAML::Key << sim::CycleGroupName(g) << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (double a : cycle.points[static_cast<size_t>(g)]) out << Num(a);
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

}  // namespace fish::config::internal
