#include <cmath>
#include <filesystem>
#include <map>
#include <optional>

#include "cycle_yaml.h"
#include "fish/config/scenario.h"
#include "fish/config/search_path.h"
#include "fish_yaml.h"
#include "layout.h"
#include "scenario_parse.h"
#include "schedule_yaml.h"
#include "swimmers_yaml.h"
#include "yaml_doc.h"

namespace fish::config {
namespace {

using internal::ConfigError;
using internal::Doc;
using internal::MapReader;
using internal::ReadChoice;
using internal::ReadInt;
using internal::ReadNumber;
using internal::RequireSequence;

const std::vector<std::string> kAddedMassSolvers = {"woodbury", "block-band"};

SimulationDef ParseSimulation(const Doc& doc, const YAML::Node& node) {
  SimulationDef s;
  MapReader m(doc, node, "simulation", {"dt", "duration", "integrator", "added_mass_solver"});
  s.dt_s = ReadNumber(doc, m.Require("dt"), "simulation.dt (s)", 0, 10, true);
  s.duration_s = ReadNumber(doc, m.Require("duration"), "simulation.duration (s)", 0, 1e7, true);
  if (auto v = m.Get("integrator"); v.IsDefined()) {
    const std::vector<std::string> names = sim::IntegratorNames();
    s.integrator = *sim::ParseIntegrator(
        names[static_cast<size_t>(ReadChoice(doc, v, "simulation.integrator", names))]);
  }
  if (auto v = m.Get("added_mass_solver"); v.IsDefined())
    s.added_mass_solver = ReadChoice(doc, v, "simulation.added_mass_solver", kAddedMassSolvers) == 0
                              ? sim::AddedMassSolver::kWoodbury
                              : sim::AddedMassSolver::kBlockBand;
  m.Done();
  if (s.duration_s / s.dt_s > 1e9) doc.Fail(node, "simulation: duration / dt exceeds 1e9 steps");
  if (s.duration_s < s.dt_s) doc.Fail(node, "simulation: duration is shorter than one step (dt)");
  return s;
}

// A fish that states its calibration: water.model defaults to the fish's; other water or a larger
// step than it was checked at is a warning.
void CheckCalibration(const YAML::Node& water_node, ScenarioDef& sc) {
  if (!sc.fish.calibration) return;
  const sim::FishCalibration& cal = *sc.fish.calibration;
  const bool stated = water_node.IsMap() && water_node["model"].IsDefined();
  if (!stated) {
    if (auto model = sim::ParseWaterModel(cal.water_model)) sc.water.model = *model;
  } else if (cal.water_model != sim::WaterModelName(sc.water.model)) {
    sc.warnings.push_back("fish '" + sc.fish.name + "' was calibrated for water.model " +
                          cal.water_model + "; this scenario runs it in " +
                          sim::WaterModelName(sc.water.model) +
                          " water, where its gait is not the documented one");
  }
  const char* integrator = sim::IntegratorName(sc.simulation.integrator);
  if (const double largest = cal.LargestDt(integrator); sc.simulation.dt_s > largest)
    sc.warnings.push_back(
        "fish '" + sc.fish.name + "' was calibrated at dt <= " + internal::Num(largest) + " s (" +
        sim::IntegratorName(sc.simulation.integrator) + "); this scenario steps it at " +
        internal::Num(sc.simulation.dt_s) + " s");
}

// Taylor's resistive water (water.model: taylor): its keys are refused under the other models,
// which have no such force.
void ParseTaylor(const Doc& doc, MapReader& m, bool taylor, sim::TaylorParams& t) {
  auto get = [&](const char* key) {
    YAML::Node v = m.Get(key);
    if (v.IsDefined() && !taylor)
      doc.Fail(v, std::string("water.") + key + " applies to water.model taylor only");
    return v;
  };
  if (auto v = get("kinematic_viscosity"); v.IsDefined())
    t.kinematic_viscosity =
        ReadNumber(doc, v, "water.kinematic_viscosity (length^2/s)", 0, 1e12, true);
  if (auto v = get("crossflow_drag"); v.IsDefined())
    t.crossflow_drag = ReadNumber(doc, v, "water.crossflow_drag", 0, 100);
  if (auto v = get("skin_friction"); v.IsDefined())
    t.friction_law = static_cast<sim::SkinFrictionLaw>(
        ReadChoice(doc, v, "water.skin_friction",
                   {sim::SkinFrictionLawName(sim::SkinFrictionLaw::kLaminar),
                    sim::SkinFrictionLawName(sim::SkinFrictionLaw::kTurbulent),
                    sim::SkinFrictionLawName(sim::SkinFrictionLaw::kIttc1957)}));
  if (auto v = get("friction_factor"); v.IsDefined())
    t.friction_factor = ReadNumber(doc, v, "water.friction_factor", 0, 100);
  if (auto v = get("min_reynolds"); v.IsDefined())
    t.min_reynolds = ReadNumber(doc, v, "water.min_reynolds", 1, 1e12, true);
}

sim::WaterParams ParseWater(const Doc& doc, const YAML::Node& node) {
  sim::WaterParams w;
  MapReader m(doc, node, "water",
              {"model", "viscosity", "current", "added_mass_beta", "density", "kinematic_viscosity",
               "crossflow_drag", "skin_friction", "friction_factor", "min_reynolds"});
  if (auto v = m.Get("model"); v.IsDefined())
    w.model = static_cast<sim::WaterModel>(
        ReadChoice(doc, v, "water.model", internal::WaterModelNames()));
  const bool taylor = w.model == sim::WaterModel::kTaylor;
  if (auto v = m.Get("added_mass_beta"); v.IsDefined())
    w.added_mass_beta = ReadNumber(doc, v, "water.added_mass_beta", 0, 1);
  if (auto v = m.Get("density"); v.IsDefined())
    w.density =
        ReadNumber(doc, v, "water.density (mass / length^3; 0 = neutral buoyancy)", 0, 1e12);
  if (auto v = m.Get("viscosity"); v.IsDefined()) {
    if (taylor)
      doc.Fail(v,
               "water.viscosity is Tu's face-law factor; the taylor model has no face law (its "
               "water is water.kinematic_viscosity, crossflow_drag, skin_friction)");
    w.viscosity = ReadNumber(doc, v, "water.viscosity", 0, 1e12);
  }
  if (taylor) w.viscosity = 0;
  if (auto v = m.Get("current"); v.IsDefined()) {
    RequireSequence(doc, v, "water.current ([x, y, z], length units/s)", 3);
    for (int q = 0; q < 3; ++q)
      w.current[q] = ReadNumber(doc, v[q], "water.current component", -1e12, 1e12);
  }
  ParseTaylor(doc, m, taylor, w.taylor);
  m.Done();
  return w;
}

// controller.speed_targets: [[command, body lengths/s], ...], commands increasing from 0 to 1.
void ParseSpeedTargets(const Doc& doc, const YAML::Node& v, std::vector<sim::SpeedTarget>& out) {
  if (!v.IsDefined()) return;
  RequireSequence(doc, v, "controller.speed_targets");
  if (v.size() < 2)
    doc.Fail(v, "controller.speed_targets needs at least 2 points [speed, body lengths/s]");
  out.clear();
  for (size_t k = 0; k < v.size(); ++k) {
    const std::string what = "controller.speed_targets[" + std::to_string(k) + "]";
    RequireSequence(doc, v[k], what + " ([speed, body lengths/s])", 2);
    sim::SpeedTarget p;
    p.speed = ReadNumber(doc, v[k][0], what + " speed", 0, 1);
    p.bl_per_s = ReadNumber(doc, v[k][1], what + " body lengths/s", 0, 1e3);
    if (k > 0 && !(p.speed > out.back().speed))
      doc.Fail(v[k][0], what + " speed must be larger than the previous point's");
    out.push_back(p);
  }
  if (out.front().speed != 0 || out.back().speed != 1)
    doc.Fail(v, "controller.speed_targets must run from speed 0 to speed 1");
}

sim::ControllerParams ParseController(const Doc& doc, const YAML::Node& node) {
  sim::ControllerParams c;
  MapReader m(
      doc, node, "controller",
      {"swim_map",          "phase_lag_deg",          "slew_per_s",        "heading_gain_per_deg",
       "heading_max",       "heading_filter_s",       "turn_gain_per_deg", "turn_depth",
       "turn_frequency_hz", "turn_tolerance_deg",     "turn_lead_s",       "turn_timeout_s",
       "turn_bend",         "turn_tail_bias",         "turn_tail_swing",   "cstart_stage1_s",
       "cstart_stage2_s",   "cstart_depth",           "speed_hold_gain",   "speed_hold_filter_s",
       "speed_targets",     "cstart_return_fraction", "turn_ramp_s",       "cycle"});
  if (auto v = m.Get("swim_map"); v.IsDefined()) {
    RequireSequence(doc, v, "controller.swim_map");
    if (v.size() < 2)
      doc.Fail(v, "controller.swim_map needs at least 2 points [speed, frequency_hz, depth]");
    c.swim_map.clear();
    for (size_t k = 0; k < v.size(); ++k) {
      const std::string what = "controller.swim_map[" + std::to_string(k) + "]";
      // Three entries, or four: the point's own phase lag.
      RequireSequence(doc, v[k], what);
      if (v[k].size() != 3 && v[k].size() != 4)
        doc.Fail(v[k], what +
                           " must be [speed, frequency_hz, depth] or [speed, frequency_hz, "
                           "depth, phase_lag_deg] (got " +
                           std::to_string(v[k].size()) + " entries)");
      sim::SwimMapPoint p;
      p.speed = ReadNumber(doc, v[k][0], what + " speed", 0, 1);
      p.frequency_hz = ReadNumber(doc, v[k][1], what + " frequency_hz", 0, 1e3, true);
      p.depth = ReadNumber(doc, v[k][2], what + " depth", 0, 1);
      if (v[k].size() == 4)
        p.phase_lag_deg = ReadNumber(doc, v[k][3], what + " phase_lag_deg", -360, 360);
      if (k > 0 && !(p.speed > c.swim_map.back().speed))
        doc.Fail(v[k][0], what + " speed must be larger than the previous point's");
      c.swim_map.push_back(p);
    }
    if (c.swim_map.front().speed != 0 || c.swim_map.back().speed != 1)
      doc.Fail(v, "controller.swim_map must run from speed 0 to speed 1");
  }
  auto number = [&](const char* key, double& out, double lo, double hi, bool open_lo = false) {
    if (auto v = m.Get(key); v.IsDefined())
      out = ReadNumber(doc, v, std::string("controller.") + key, lo, hi, open_lo);
  };
  number("phase_lag_deg", c.phase_lag_deg, -360, 360);
  number("slew_per_s", c.slew_per_s, 0, 1e6, true);
  number("heading_gain_per_deg", c.heading_gain_per_deg, 0, 1e3);
  number("heading_max", c.heading_max, 0, 1);
  number("heading_filter_s", c.heading_filter_s, 0, 1e3, true);
  number("turn_gain_per_deg", c.turn_gain_per_deg, 0, 1e3, true);
  number("turn_depth", c.turn_depth, 0, 1);
  number("turn_tolerance_deg", c.turn_tolerance_deg, 0, 90);
  number("turn_frequency_hz", c.turn_frequency_hz, 0, 1e3, true);
  number("turn_lead_s", c.turn_lead_s, 0, 1e3);
  number("turn_ramp_s", c.turn_ramp_s, 0, 1e3);
  number("turn_timeout_s", c.turn_timeout_s, 0, 1e7, true);
  number("turn_bend", c.turn_bend, 0, 1);
  number("turn_tail_bias", c.turn_tail_bias, 0, 1);
  number("turn_tail_swing", c.turn_tail_swing, 0, 4);
  number("cstart_stage1_s", c.cstart_stage1_s, 0, 10, true);
  number("cstart_stage2_s", c.cstart_stage2_s, 0, 10);
  number("cstart_depth", c.cstart_depth, 0, 1, true);
  number("cstart_return_fraction", c.cstart_return_fraction, 0, 1);
  number("speed_hold_gain", c.speed_hold_gain, 0, 1e3);
  number("speed_hold_filter_s", c.speed_hold_filter_s, 0, 1e3, true);
  ParseSpeedTargets(doc, m.Get("speed_targets"), c.speed_targets);
  if (auto v = m.Get("cycle"); v.IsDefined()) c.cycle = internal::ParseCycle(doc, v);
  if (c.speed_hold_gain > 0 && c.speed_targets.empty())
    doc.Fail(m.Get("speed_hold_gain"),
             "controller.speed_hold_gain > 0 needs controller.speed_targets ([[speed, "
             "body lengths/s], ...] from speed 0 to 1; measure them with fishsim gait-table)");
  m.Done();
  return c;
}

// fins: the pectoral fins' physics (into fins) and the balance controller's gains (into
// balance). Optional; absent = fins off.
void ParseFins(const Doc& doc, const YAML::Node& node, sim::PectoralFinParams& fins,
               sim::BalanceParams& balance) {
  MapReader m(doc, node, "fins",
              {"enabled", "area", "coefficient", "roll_gain", "roll_rate_gain_s", "pitch_gain",
               "pitch_rate_gain_s", "max_angle_deg"});
  if (auto v = m.Get("enabled"); v.IsDefined())
    fins.enabled = internal::ReadBool(doc, v, "fins.enabled");
  auto number = [&](const char* key, const std::string& what, double& out, double lo, double hi) {
    if (auto v = m.Get(key); v.IsDefined()) out = ReadNumber(doc, v, what, lo, hi);
  };
  number("area", "fins.area (body lengths^2)", fins.area_bl2, 0, 1);
  number("coefficient", "fins.coefficient (mass / (length^2 s))", fins.coefficient, 0, 1e12);
  number("roll_gain", "fins.roll_gain (rad / rad)", balance.roll_gain, 0, 1e3);
  number("roll_rate_gain_s", "fins.roll_rate_gain_s (s)", balance.roll_rate_gain_s, 0, 1e3);
  number("pitch_gain", "fins.pitch_gain (rad / rad)", balance.pitch_gain, 0, 1e3);
  number("pitch_rate_gain_s", "fins.pitch_rate_gain_s (s)", balance.pitch_rate_gain_s, 0, 1e3);
  number("max_angle_deg", "fins.max_angle_deg (degrees)", balance.max_angle_deg, 0, 45);
  m.Done();
}

// output.trajectory as written: auto, true or false.
const char* TrajectoryName(TrajectoryOutput t) {
  switch (t) {
    case TrajectoryOutput::kOn:
      return "true";
    case TrajectoryOutput::kOff:
      return "false";
    case TrajectoryOutput::kAuto:
      break;
  }
  return "auto";
}

// output.trajectory: auto, true or false.
TrajectoryOutput ReadTrajectory(const Doc& doc, const YAML::Node& node) {
  const std::string what = "output.trajectory must be auto, true or false";
  if (!node.IsScalar()) doc.Fail(node, what);
  if (node.Scalar() == "auto") return TrajectoryOutput::kAuto;
  try {
    return node.as<bool>() ? TrajectoryOutput::kOn : TrajectoryOutput::kOff;
  } catch (const YAML::Exception&) {
    doc.Fail(node, what + " (got '" + node.Scalar() + "')");
  }
}

OutputDef ParseOutput(const Doc& doc, const YAML::Node& node) {
  OutputDef out;
  MapReader o(doc, node, "output", {"every", "nodes", "trajectory"});
  if (auto v = o.Get("every"); v.IsDefined())
    out.every = ReadInt(doc, v, "output.every", 1, 1 << 30);
  if (auto v = o.Get("nodes"); v.IsDefined())
    out.nodes = internal::ReadBool(doc, v, "output.nodes");
  if (auto v = o.Get("trajectory"); v.IsDefined()) out.trajectory = ReadTrajectory(doc, v);
  o.Done();
  return out;
}

// Why the top-level schedule is needed (" (what follows it)", or "" for the single fish), or
// nullopt when it is not: no school, and every swimmer has a schedule of its own.
std::optional<std::string> ScheduleUser(const ScenarioDef& sc) {
  if (sc.school) return " (the school's fish follow it)";
  if (sc.swimmers.empty()) return "";
  for (size_t k = 0; k < sc.swimmers.size(); ++k)
    if (sc.swimmers[k].schedule.empty())
      return " (swimmers[" + std::to_string(k) + "] has no schedule of its own)";
  return std::nullopt;
}

// Where to report a key of a mapping: the key (or its value when an override made it).
YAML::Node KeyNode(const YAML::Node& map, const std::string& key) {
  for (const auto& kv : map)
    if (kv.first.Scalar() == key) return MapReader::Locate(kv);
  return map;
}

// The layout of every fish, its failure reported at the school key or the offending swimmer.
void CheckLayout(const Doc& doc, const YAML::Node& root, const ScenarioDef& sc) {
  const internal::Layout layout = internal::LayOut(sc);
  if (!layout.failure) return;
  const internal::LayoutFailure& f = *layout.failure;
  if (f.swimmer != internal::kLayoutSchool) {
    const YAML::Node swimmers = KeyNode(root, "swimmers");
    const YAML::Node list = root["swimmers"];
    doc.Fail(list.IsSequence() ? YAML::Node(list[f.swimmer]) : swimmers, f.message);
  }
  doc.Fail(KeyNode(root, sc.school ? "school" : "fish"), f.message);
}

ScenarioDef Parse(Doc& doc, const std::vector<std::string>& overrides, const std::string& key) {
  YAML::Node root = internal::LoadYamlFile(doc);
  // A scenario held under a key of a bigger file (a tune file's inline scenario).
  if (!key.empty()) root = internal::EmbeddedScenario(doc, root, key);
  if (!root.IsMap())
    doc.Fail(root,
             "a scenario must be a mapping with keys fish, simulation, water, controller, "
             "schedule, output");

  // Overrides of the fish key itself come first: they decide which fish file is read.
  std::vector<std::string> rest;
  for (const std::string& text : overrides) {
    auto [keys, value] = internal::SplitOverride(text);
    if (keys.size() == 1 && keys[0] == "fish")
      internal::ApplyOverride(doc, root, text, keys, value);
    else
      rest.push_back(text);
  }

  // The fish: a path relative to the scenario (or absolute), or an inline mapping.
  ScenarioDef sc;
  std::unique_ptr<Doc> fish_doc;
  YAML::Node fish_root;
  {
    // Find the fish key without marking anything (MapReader below does the checks).
    YAML::Node fish_node;
    for (const auto& kv : root)
      if (kv.first.IsScalar() && kv.first.Scalar() == "fish") fish_node = kv.second;
    if (fish_node.IsDefined() && fish_node.IsScalar()) {
      // Relative to the file that wrote the key (a base scenario's own folder), then the
      // search path (search_path.h).
      sc.fish_file = internal::FindFishFile(doc, fish_node, fish_node.Scalar(), "");
      fish_doc = std::make_unique<Doc>(sc.fish_file);
      fish_root = internal::LoadYamlFile(*fish_doc);
    }
  }

  // Overrides, validated exactly like the file because they edit the tree before parsing.
  for (const std::string& text : rest) {
    auto [keys, value] = internal::SplitOverride(text);
    if (keys.size() > 1 && keys[0] == "fish" && fish_doc) {
      keys.erase(keys.begin());
      internal::ApplyOverride(*fish_doc, fish_root, text, keys, value);
    } else {
      internal::ApplyOverride(doc, root, text, keys, value);
    }
  }

  MapReader m(doc, root, "scenario",
              {"fish", "simulation", "water", "fins", "controller", "schedule", "output",
               "swimmers", "school"});
  const YAML::Node fish_node = m.Require("fish");
  if (fish_doc) {
    sc.fish = internal::ParseFish(*fish_doc, fish_root);
  } else if (fish_node.IsMap()) {
    sc.fish = internal::ParseFish(doc, fish_node);
  } else {
    doc.Fail(fish_node, "fish must be a fish file path or a mapping");
  }
  sc.simulation = ParseSimulation(doc, m.Require("simulation"));
  const YAML::Node water_node = m.Require("water");
  sc.water = ParseWater(doc, water_node);
  CheckCalibration(water_node, sc);
  sc.controller = ParseController(doc, m.Require("controller"));
  if (auto v = m.Get("fins"); v.IsDefined()) ParseFins(doc, v, sc.fins, sc.controller.balance);
  if (auto v = m.Get("swimmers"); v.IsDefined())
    sc.swimmers = internal::ParseSwimmers(doc, v, sc.controller.cycle.defined());
  if (auto v = m.Get("school"); v.IsDefined())
    sc.school = internal::ParseSchool(doc, v, static_cast<int>(sc.swimmers.size()));
  // The schedule may be left out when every fish has its own.
  if (auto v = m.Get("schedule"); v.IsDefined())
    sc.schedule = internal::ParseSchedule(doc, v, "schedule", sc.controller.cycle.defined());
  else if (auto user = ScheduleUser(sc))
    doc.Fail(root, "scenario: missing required key 'schedule'" + *user);
  sc.output = ParseOutput(doc, m.Require("output"));
  m.Done();
  CheckLayout(doc, root, sc);
  return sc;
}

// The boundary of fish::config: every exception becomes one error message.
template <typename T, typename Fn>
sim::Result<T> Guard(const std::string& path, Fn&& fn) {
  try {
    return fn();
  } catch (const ConfigError& e) {
    return sim::Error{e.what()};
  } catch (const std::exception& e) {  // yaml-cpp, std::filesystem, ...
    return sim::Error{path + ": " + e.what()};
  }
}

// A file named on the command line: from the current folder, else the search path.
std::string CommandLineFile(const std::string& path) {
  return FindDataFile(path, "").value_or(path);
}

}  // namespace

sim::Result<sim::FishDef> LoadFishFile(const std::string& path) {
  return Guard<sim::FishDef>(path, [&] {
    Doc doc(CommandLineFile(path));
    return internal::ParseFish(doc, internal::LoadYamlFile(doc));
  });
}

sim::Result<ScenarioDef> LoadScenarioFile(const std::string& path,
                                          const std::vector<std::string>& overrides) {
  return Guard<ScenarioDef>(path, [&] {
    Doc doc(CommandLineFile(path));
    return Parse(doc, overrides, "");
  });
}

sim::Result<ScenarioDef> LoadScenarioText(const std::string& yaml, const std::string& name,
                                          const std::vector<std::string>& overrides) {
  return Guard<ScenarioDef>(name, [&] {
    Doc doc(name, yaml);
    return Parse(doc, overrides, "");
  });
}

sim::Result<ScenarioDef> internal::LoadEmbeddedScenario(const std::string& path,
                                                        const std::string& key,
                                                        const std::vector<std::string>& overrides) {
  return Guard<ScenarioDef>(path, [&] {
    Doc doc(CommandLineFile(path));
    return Parse(doc, overrides, key);
  });
}

sim::Result<FileKind> DetectFileKind(const std::string& path) {
  return Guard<FileKind>(path, [&] {
    Doc doc(CommandLineFile(path));
    const YAML::Node root = internal::LoadYamlFile(doc);
    if (root.IsMap())
      for (const auto& kv : root)
        if (kv.first.IsScalar() &&
            (kv.first.Scalar() == "simulation" || kv.first.Scalar() == "schedule"))
          return FileKind::kScenario;
    return FileKind::kFish;
  });
}

std::string FishToYaml(const sim::FishDef& fish) {
  YAML::Emitter out;
  internal::EmitFish(out, fish);
  return std::string(out.c_str()) + "\n";
}

std::string ScenarioToYaml(const ScenarioDef& sc) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "fish" << YAML::Value;
  internal::EmitFish(out, sc.fish);
  out << YAML::Key << "simulation" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "dt" << YAML::Value << internal::Num(sc.simulation.dt_s) << YAML::Key << "duration"
      << YAML::Value << internal::Num(sc.simulation.duration_s) << YAML::Key << "integrator"
      << YAML::Value << sim::IntegratorName(sc.simulation.integrator) << YAML::Key
      << "added_mass_solver" << YAML::Value
      << sim::AddedMassSolverName(sc.simulation.added_mass_solver) << YAML::EndMap;
  out << YAML::Key << "water" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key << "model"
      << YAML::Value << sim::WaterModelName(sc.water.model) << YAML::Key << "added_mass_beta"
      << YAML::Value << internal::Num(sc.water.added_mass_beta) << YAML::Key << "density"
      << YAML::Value << internal::Num(sc.water.density);
  if (sc.water.model == sim::WaterModel::kTaylor) {
    const sim::TaylorParams& t = sc.water.taylor;
    out << YAML::Key << "kinematic_viscosity" << YAML::Value << internal::Num(t.kinematic_viscosity)
        << YAML::Key << "crossflow_drag" << YAML::Value << internal::Num(t.crossflow_drag)
        << YAML::Key << "skin_friction" << YAML::Value << sim::SkinFrictionLawName(t.friction_law)
        << YAML::Key << "friction_factor" << YAML::Value << internal::Num(t.friction_factor)
        << YAML::Key << "min_reynolds" << YAML::Value << internal::Num(t.min_reynolds);
  } else {
    out << YAML::Key << "viscosity" << YAML::Value << internal::Num(sc.water.viscosity);
  }
  out << YAML::Key << "current" << YAML::Value << YAML::Flow << YAML::BeginSeq
      << internal::Num(sc.water.current.x()) << internal::Num(sc.water.current.y())
      << internal::Num(sc.water.current.z()) << YAML::EndSeq << YAML::EndMap;
  const sim::BalanceParams& b = sc.controller.balance;
  out << YAML::Key << "fins" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "enabled" << YAML::Value << sc.fins.enabled << YAML::Key << "area" << YAML::Value
      << internal::Num(sc.fins.area_bl2) << YAML::Key << "coefficient" << YAML::Value
      << internal::Num(sc.fins.coefficient) << YAML::Key << "roll_gain" << YAML::Value
      << internal::Num(b.roll_gain) << YAML::Key << "roll_rate_gain_s" << YAML::Value
      << internal::Num(b.roll_rate_gain_s) << YAML::Key << "pitch_gain" << YAML::Value
      << internal::Num(b.pitch_gain) << YAML::Key << "pitch_rate_gain_s" << YAML::Value
      << internal::Num(b.pitch_rate_gain_s) << YAML::Key << "max_angle_deg" << YAML::Value
      << internal::Num(b.max_angle_deg) << YAML::EndMap;
  const sim::ControllerParams& c = sc.controller;
  out << YAML::Key << "controller" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "swim_map" << YAML::Value << YAML::BeginSeq;
  for (const sim::SwimMapPoint& p : c.swim_map) {
    out << YAML::Flow << YAML::BeginSeq << internal::Num(p.speed) << internal::Num(p.frequency_hz)
        << internal::Num(p.depth);
    if (!std::isnan(p.phase_lag_deg)) out << internal::Num(p.phase_lag_deg);  // its own lag
    out << YAML::EndSeq;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "phase_lag_deg" << YAML::Value << internal::Num(c.phase_lag_deg);
  out << YAML::Key << "slew_per_s" << YAML::Value << internal::Num(c.slew_per_s);
  out << YAML::Key << "heading_gain_per_deg" << YAML::Value
      << internal::Num(c.heading_gain_per_deg);
  out << YAML::Key << "heading_max" << YAML::Value << internal::Num(c.heading_max);
  out << YAML::Key << "heading_filter_s" << YAML::Value << internal::Num(c.heading_filter_s);
  out << YAML::Key << "turn_gain_per_deg" << YAML::Value << internal::Num(c.turn_gain_per_deg);
  out << YAML::Key << "turn_depth" << YAML::Value << internal::Num(c.turn_depth);
  out << YAML::Key << "turn_tolerance_deg" << YAML::Value << internal::Num(c.turn_tolerance_deg);
  out << YAML::Key << "turn_frequency_hz" << YAML::Value << internal::Num(c.turn_frequency_hz);
  out << YAML::Key << "turn_lead_s" << YAML::Value << internal::Num(c.turn_lead_s);
  out << YAML::Key << "turn_ramp_s" << YAML::Value << internal::Num(c.turn_ramp_s);
  out << YAML::Key << "turn_timeout_s" << YAML::Value << internal::Num(c.turn_timeout_s);
  out << YAML::Key << "turn_bend" << YAML::Value << internal::Num(c.turn_bend);
  out << YAML::Key << "turn_tail_bias" << YAML::Value << internal::Num(c.turn_tail_bias);
  out << YAML::Key << "turn_tail_swing" << YAML::Value << internal::Num(c.turn_tail_swing);
  out << YAML::Key << "cstart_stage1_s" << YAML::Value << internal::Num(c.cstart_stage1_s);
  out << YAML::Key << "cstart_stage2_s" << YAML::Value << internal::Num(c.cstart_stage2_s);
  out << YAML::Key << "cstart_depth" << YAML::Value << internal::Num(c.cstart_depth);
  out << YAML::Key << "cstart_return_fraction" << YAML::Value
      << internal::Num(c.cstart_return_fraction);
  out << YAML::Key << "speed_hold_gain" << YAML::Value << internal::Num(c.speed_hold_gain);
  out << YAML::Key << "speed_hold_filter_s" << YAML::Value << internal::Num(c.speed_hold_filter_s);
  if (!c.speed_targets.empty()) {
    out << YAML::Key << "speed_targets" << YAML::Value << YAML::BeginSeq;
    for (const sim::SpeedTarget& p : c.speed_targets)
      out << YAML::Flow << YAML::BeginSeq << internal::Num(p.speed) << internal::Num(p.bl_per_s)
          << YAML::EndSeq;
    out << YAML::EndSeq;
  }
  if (c.cycle.defined()) {
    out << YAML::Key << "cycle" << YAML::Value;
    internal::EmitCycle(out, c.cycle);
  }
  out << YAML::EndMap;
  out << YAML::Key << "schedule" << YAML::Value;
  internal::EmitSchedule(out, sc.schedule);
  if (!sc.swimmers.empty()) {
    out << YAML::Key << "swimmers" << YAML::Value;
    internal::EmitSwimmers(out, sc.swimmers);
  }
  if (sc.school) {
    out << YAML::Key << "school" << YAML::Value;
    internal::EmitSchool(out, *sc.school);
  }
  out << YAML::Key << "output" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
      << "every" << YAML::Value << sc.output.every << YAML::Key << "nodes" << YAML::Value
      << sc.output.nodes << YAML::Key << "trajectory" << YAML::Value
      << TrajectoryName(sc.output.trajectory) << YAML::EndMap;
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace fish::config
