// fishsim info: the model's counts and figures.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "fish/config/scenario.h"
#include "fish/sim/activation_cycle.h"
#include "fish/sim/default_fish.h"
#include "fish/sim/model.h"
#include "fish/sim/step.h"
#include "fishsim/commands.h"

namespace fishsim {
namespace {

using fish::sim::FishModel;
using fish::sim::Side;
using fish::sim::UnitClass;

// The water's model and its constants (the ones that model reads).
nlohmann::ordered_json WaterJson(const fish::sim::WaterParams& w) {
  nlohmann::ordered_json j;
  j["model"] = fish::sim::WaterModelName(w.model);
  if (w.model != fish::sim::WaterModel::kTaylor) j["viscosity"] = w.viscosity;
  if (fish::sim::HasReactiveForce(w.model)) {
    j["added_mass_beta"] = w.added_mass_beta;
    j["density"] = w.density;
  }
  if (w.model == fish::sim::WaterModel::kTaylor) {
    j["kinematic_viscosity"] = w.taylor.kinematic_viscosity;
    j["crossflow_drag"] = w.taylor.crossflow_drag;
    j["skin_friction"] = fish::sim::SkinFrictionLawName(w.taylor.friction_law);
    j["friction_factor"] = w.taylor.friction_factor;
  }
  return j;
}

nlohmann::ordered_json InfoJson(const FishModel& m, const fish::sim::StepParams& p,
                                const std::string& fish_name) {
  nlohmann::ordered_json j;
  j["fish"] = fish_name;
  j["nodes"] = m.num_nodes();
  j["units"] = {{"total", m.num_units()},
                {"cross", m.CountUnits(UnitClass::kCross)},
                {"muscle", m.CountUnits(UnitClass::kMuscle)},
                {"other", m.CountUnits(UnitClass::kOther)}};
  nlohmann::ordered_json muscles;
  muscles["total"] = m.muscles.size();
  for (int s = 0; s < fish::sim::kNumMuscleSegments; ++s)
    muscles[fish::sim::SegmentName(s)] = {{"left", m.CountMuscles(s, Side::kLeft)},
                                          {"right", m.CountMuscles(s, Side::kRight)}};
  if (!m.muscles.empty()) {  // rest length at full activation over the natural length
    const fish::sim::Muscle& first = m.muscles.front();
    muscles["contracted_ratio"] = first.contracted_length / first.relaxed_length;
    muscles["fast_contracted_ratio"] = first.fast_contracted_length / first.relaxed_length;
  }
  j["muscles"] = muscles;
  int triangles = 0;
  for (const auto& f : m.faces) triangles += f.num_corners == 3;
  j["faces"] = {{"total", m.faces.size()},
                {"triangles", triangles},
                {"quads", static_cast<int>(m.faces.size()) - triangles}};
  j["total_mass"] = m.total_mass;
  j["body_length"] = m.body_length;
  j["skin_volume"] = m.skin_volume;
  j["wetted_area"] = m.skin_area;
  j["half_bandwidth"] = m.half_bandwidth;
  j["integrator"] = fish::sim::IntegratorName(p.integrator);
  j["dt_s"] = p.dt;
  j["water_viscosity"] = p.water.viscosity;
  j["water"] = WaterJson(p.water);
  j["fins"] = p.fins.enabled ? nlohmann::ordered_json{{"area_bl2", p.fins.area_bl2},
                                                      {"coefficient", p.fins.coefficient}}
                             : nlohmann::ordered_json("off");
  return j;
}

// The learned cycle (controller.cycle): its frequency, points per group, and each group's
// control points.
nlohmann::ordered_json CycleJson(const fish::sim::ActivationCycle& c) {
  nlohmann::ordered_json groups;
  for (int g = 0; g < fish::sim::kNumMuscleGroups; ++g)
    groups[fish::sim::CycleGroupName(g)] = c.points[static_cast<size_t>(g)];
  return {{"frequency_hz", c.frequency_hz},
          {"points_per_group", c.points[0].size()},
          {"groups", groups}};
}

void PrintText(const nlohmann::ordered_json& j) {
  const auto& u = j["units"];
  const auto& mu = j["muscles"];
  const auto& f = j["faces"];
  std::cout << "fish:           " << j["fish"].get<std::string>() << "\n"
            << "nodes:          " << j["nodes"] << "\n"
            << "units:          " << u["total"] << " (cross " << u["cross"] << ", muscle "
            << u["muscle"] << ", other " << u["other"] << ")\n"
            << "muscles:        " << mu["total"] << " (left/right: front " << mu["front"]["left"]
            << "/" << mu["front"]["right"] << ", middle " << mu["middle"]["left"] << "/"
            << mu["middle"]["right"] << ", back " << mu["back"]["left"] << "/"
            << mu["back"]["right"] << ")\n";
  if (mu.contains("contracted_ratio"))
    std::cout << "contraction:    " << mu["contracted_ratio"].get<double>()
              << " x natural length at full activation (fast fibres, a C-start: "
              << mu["fast_contracted_ratio"].get<double>() << ")\n";
  std::cout << "faces:          " << f["total"] << " (" << f["triangles"] << " triangles, "
            << f["quads"] << " quads)\n"
            << "time scale:     " << j["time_scale"] << " (stiffness x s^2, damping x s)\n"
            << "total mass:     " << j["total_mass"].get<double>() << " mass units\n"
            << "body length:    " << j["body_length"] << " length units\n"
            << "skin volume:    " << j["skin_volume"].get<double>() << " length units^3 ("
            << j["skin_volume"].get<double>() / std::pow(j["body_length"].get<double>(), 3)
            << " L^3)\n"
            << "wetted area:    " << j["wetted_area"].get<double>() << " length units^2 ("
            << j["wetted_area"].get<double>() / std::pow(j["body_length"].get<double>(), 2)
            << " L^2, the skin's faces)\n"
            << "half-bandwidth: " << j["half_bandwidth"] << "\n"
            << "integrator:     " << j["integrator"].get<std::string>() << "\n"
            << "dt:             "
            << (j["dt_s"].is_null() ? std::string("(set by a scenario)") : j["dt_s"].dump() + " s")
            << "\n"
            << "water:          "
            << (j["water"].is_null() ? std::string("(set by a scenario)") : j["water"].dump())
            << "\n"
            << "fins:           "
            << (j["fins"].is_null() ? std::string("(set by a scenario)") : j["fins"].dump()) << "\n"
            << "calibrated for: "
            << (j["calibration"].is_null() ? std::string("(not stated by the fish file)")
                                           : j["calibration"].dump())
            << "\n"
            << "fish in world:  "
            << (j["world_fish"].is_null() ? std::string("(set by a scenario)")
                                          : j["world_fish"].dump())
            << " (the scenario's body above; swimmers may have their own)\n";
  if (j.contains("cycle")) {
    const auto& c = j["cycle"];
    std::cout << "learned cycle:  " << c["frequency_hz"].get<double>() << " Hz, "
              << c["points_per_group"] << " control points per group (controller.cycle)\n";
    for (const auto& [group, points] : c["groups"].items())
      std::cout << "  " << group << ": " << points.dump() << "\n";
  }
}

}  // namespace

void RegisterInfo(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "info",
      "print the model's counts and figures: of the built-in section m fish, or of a fish or\n"
      "scenario file (a scenario also gives its integrator, dt and water)");
  // The options' storage, owned by the callback (which the app keeps until it is destroyed).
  struct InfoArgs {
    bool json = false;
    std::string file;
  };
  auto a = std::make_shared<InfoArgs>();
  cmd->add_option("FILE", a->file,
                  "fish file or scenario file (.yaml); default: the built-in fish");
  cmd->add_flag("--json", a->json, "print JSON (keys nodes, units, muscles, faces, ...)");
  cmd->callback([a, exit_code] {
    const std::string& file = a->file;
    fish::sim::FishDef def = fish::sim::DefaultFishDef();
    fish::sim::StepParams params;
    std::string name = "built-in (docs/model.md section m)";
    bool fish_only = false;
    int fish_count = 1;            // fish in the scenario's world
    nlohmann::ordered_json cycle;  // the scenario's learned cycle, if it has one
    if (!file.empty()) {
      auto kind = fish::config::DetectFileKind(file);
      if (!kind.ok()) {
        std::cerr << kind.error().message << "\n";
        *exit_code = kExitBadInput;
        return;
      }
      if (kind.value() == fish::config::FileKind::kScenario) {
        auto sc = fish::config::LoadScenarioFile(file);
        if (!sc.ok()) {
          std::cerr << sc.error().message << "\n";
          *exit_code = kExitBadInput;
          return;
        }
        def = sc.value().fish;
        PrintScenarioWarnings(sc.value());
        fish_count = static_cast<int>(sc.value().swimmers.size()) +
                     (sc.value().school ? sc.value().school->count : 0);
        fish_count = std::max(fish_count, 1);
        params.dt = sc.value().simulation.dt_s;
        params.integrator = sc.value().simulation.integrator;
        params.added_mass_solver = sc.value().simulation.added_mass_solver;
        params.water = sc.value().water;
        params.fins = sc.value().fins;
        if (sc.value().controller.cycle.defined()) cycle = CycleJson(sc.value().controller.cycle);
      } else {
        auto f = fish::config::LoadFishFile(file);
        if (!f.ok()) {
          std::cerr << f.error().message << "\n";
          *exit_code = kExitBadInput;
          return;
        }
        def = f.value();
        fish_only = true;
      }
      name = def.name + " (" + file + ")";
    }
    auto model = fish::sim::BuildModel(def);
    if (!model) {
      std::cerr << "fishsim: " << name << ": " << model.error().message << "\n";
      *exit_code = kExitBadInput;
      return;
    }
    auto j = InfoJson(model.value(), params, name);
    if (fish_only) {
      // A fish file says nothing about the integration: show the built-in swim's defaults as such.
      j["integrator"] =
          std::string(j["integrator"]) + " (fishsim swim's default; a scenario sets it)";
      j["water_viscosity"] = nullptr;
      j["water"] = nullptr;
      j["fins"] = nullptr;
      j["dt_s"] = nullptr;
    }
    j["time_scale"] = def.time_scale;
    j["calibration"] =
        def.calibration ? nlohmann::ordered_json{{"water_model", def.calibration->water_model},
                                                 {"dt_s", def.calibration->dt_s},
                                                 {"midpoint_dt_s",
                                                  def.calibration->LargestDt("implicit-midpoint")},
                                                 {"rosenbrock_w_dt_s",
                                                  def.calibration->LargestDt("rosenbrock-w")}}
                        : nlohmann::ordered_json(nullptr);
    j["world_fish"] =
        fish_only ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(fish_count);
    if (!cycle.is_null()) j["cycle"] = cycle;
    if (a->json)
      std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    else
      PrintText(j);
    *exit_code = kExitOk;
  });
}

}  // namespace fishsim
