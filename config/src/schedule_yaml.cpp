#include "schedule_yaml.h"

namespace fish::config::internal {
namespace {

const std::vector<std::string> kActions = {"swim", "turn", "glide", "c_start", "cycle"};
const std::vector<std::string> kSides = {"left", "right"};

}  // namespace

std::vector<sim::ScheduleEntry> ParseSchedule(const Doc& doc, const YAML::Node& node,
                                              const std::string& what_list, bool cycle_defined) {
  std::vector<sim::ScheduleEntry> out;
  RequireSequence(doc, node, what_list);
  for (size_t k = 0; k < node.size(); ++k) {
    const std::string what = what_list + "[" + std::to_string(k) + "]";
    MapReader m(doc, node[k], what, {"at", "action", "speed", "direction", "angle"});
    sim::ScheduleEntry e;
    const YAML::Node at = m.Require("at");
    e.at_s = ReadNumber(doc, at, what + ".at (s)", 0, 1e7);
    if (!out.empty() && e.at_s < out.back().at_s)
      doc.Fail(at, what + ".at goes back in time (" + Num(e.at_s) + " s after " +
                       Num(out.back().at_s) + " s); list the schedule in time order");
    const YAML::Node action = m.Require("action");
    e.action = static_cast<sim::Action>(ReadChoice(doc, action, what + ".action", kActions));
    switch (e.action) {
      case sim::Action::kSwim:
        e.speed = ReadNumber(doc, m.Require("speed"), what + ".speed", 0, 1);
        break;
      case sim::Action::kTurn:
        e.direction = static_cast<sim::Side>(
            ReadChoice(doc, m.Require("direction"), what + ".direction", kSides));
        e.angle_deg = ReadNumber(doc, m.Require("angle"), what + ".angle (degrees)", 0, 360, true);
        break;
      case sim::Action::kGlide:
        break;
      case sim::Action::kCStart:
        e.direction = static_cast<sim::Side>(
            ReadChoice(doc, m.Require("direction"), what + ".direction", kSides));
        break;
      case sim::Action::kCycle:
        if (!cycle_defined)
          doc.Fail(action, what + ".action cycle plays controller.cycle, which this scenario " +
                               "does not have (frequency_hz and six lists of control points)");
        break;
    }
    m.Done();
    out.push_back(e);
  }
  return out;
}

void EmitSchedule(YAML::Emitter& out, const std::vector<sim::ScheduleEntry>& schedule) {
  out << YAML::BeginSeq;
  for (const sim::ScheduleEntry& e : schedule) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "at" << YAML::Value << Num(e.at_s)
        << YAML::Key << "action" << YAML::Value << sim::ActionName(e.action);
    if (e.action == sim::Action::kSwim) out << YAML::Key << "speed" << YAML::Value << Num(e.speed);
    if (e.action == sim::Action::kCStart)
      out << YAML::Key << "direction" << YAML::Value << sim::SideName(e.direction);
    if (e.action == sim::Action::kTurn)
      out << YAML::Key << "direction" << YAML::Value << sim::SideName(e.direction) << YAML::Key
          << "angle" << YAML::Value << Num(e.angle_deg);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

}  // namespace fish::config::internal
