#pragma once
/// \file
/// Fish and scenario files (YAML) <-> sim definitions. Every error is one message
/// "FILE:LINE:COL: what is wrong" (or "--set KEY=VALUE: what is wrong" for an override), with
/// the fix where there is one. No exception leaves this library.

#include <string>
#include <vector>

#include "fish/sim/controller.h"
#include "fish/sim/fish_def.h"
#include "fish/sim/result.h"
#include "fish/sim/step.h"

namespace fish::config {

/// simulation: {dt, duration, integrator, added_mass_solver}.
struct SimulationDef {
  double dt_s = 0.01;                                           ///< Time step, s; > 0.
  double duration_s = 20.0;                                     ///< Simulated time, s; > 0.
  sim::Integrator integrator = sim::Integrator::kSemiImplicit;  ///< Time integrator.
  /// Lighthill only: how the system with the added mass is solved ("woodbury" or "block-band";
  /// both exact, added_mass.h).
  sim::AddedMassSolver added_mass_solver = sim::AddedMassSolver::kWoodbury;
};

/// output: {every, nodes}.
struct OutputDef {
  int every = 10;      ///< Write every Nth step to trajectory.csv; >= 1.
  bool nodes = false;  ///< Also write every node's position.
};

/// A whole scenario, as in the file.
struct ScenarioDef {
  std::string fish_file;  ///< The fish file as resolved (absolute or relative to cwd); "" inline.
  sim::FishDef fish;      ///< The fish body.
  SimulationDef simulation;
  sim::WaterParams water;
  /// fins: the pectoral fins' physics (off by default); their balance gains are in
  /// controller.balance.
  sim::PectoralFinParams fins;
  sim::ControllerParams controller;
  std::vector<sim::ScheduleEntry> schedule;  ///< In non-decreasing time order.
  OutputDef output;
};

/// Loads and validates a fish file. The body is also built (BuildModel) so that a bad body is
/// reported against the file.
sim::Result<sim::FishDef> LoadFishFile(const std::string& path);

/// Loads and validates a scenario file, applying overrides "key.path=value" (list indices as
/// numbers: "schedule.1.angle=45"; "fish.classes.cross.stiffness=40" reaches into the fish file)
/// before validation, so an override is checked exactly like the file.
sim::Result<ScenarioDef> LoadScenarioFile(const std::string& path,
                                          const std::vector<std::string>& overrides = {});

/// What a YAML file holds.
enum class FileKind { kFish, kScenario };
/// A scenario has a top-level 'simulation' or 'schedule' key; anything else is read as a fish.
sim::Result<FileKind> DetectFileKind(const std::string& path);

/// The fish as YAML (the fish file format).
std::string FishToYaml(const sim::FishDef& fish);
/// The scenario as YAML, fish inline; LoadScenarioFile of it gives the same scenario.
std::string ScenarioToYaml(const ScenarioDef& scenario);

}  // namespace fish::config
