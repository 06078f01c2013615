#pragma once
/// \file
/// Fish and scenario files (YAML) <-> sim definitions. Every error is one message
/// "FILE:LINE:COL: what is wrong" (or "--set KEY=VALUE: what is wrong" for an override), with
/// the fix where there is one. No exception leaves this library.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fish/sim/controller.h"
#include "fish/sim/fish_def.h"
#include "fish/sim/result.h"
#include "fish/sim/step.h"
#include "fish/sim/types.h"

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

/// Whether trajectory.csv is written.
enum class TrajectoryOutput {
  kAuto,  ///< Written for up to kAutoTrajectoryFish fish, not for more.
  kOn,    ///< Always written (one file, a `fish` column when there are several fish).
  kOff,   ///< Never written (the summary still is).
};
/// output.trajectory: auto writes trajectory.csv for at most this many fish.
inline constexpr int kAutoTrajectoryFish = 8;

/// output: {every, nodes, trajectory}.
struct OutputDef {
  int every = 10;      ///< Write every Nth step to trajectory.csv; >= 1.
  bool nodes = false;  ///< Also write every node's position.
  TrajectoryOutput trajectory = TrajectoryOutput::kAuto;  ///< Whether to write trajectory.csv.
};

/// One fish of a scenario's `swimmers` list (or one laid out by a school): its body, where it
/// starts, which way it faces and what it is told to do. Fish do not interact: each is an
/// independent body in one world.
struct SwimmerDef {
  /// The body: null = the scenario's `fish`; otherwise this swimmer's own fish file, one object
  /// shared by every swimmer that names the same file (so the world builds one model for them).
  std::shared_ptr<const sim::FishDef> fish;
  std::string fish_file;  ///< The swimmer's own fish file as resolved; "" = the scenario's fish.
  /// Where its centre of mass starts, length units; absent = where the fish file puts it.
  std::optional<sim::Vec3> position;
  /// Initial heading: the fish-file pose turned about the vertical through its centre of mass,
  /// degrees, left positive (yaw, metrics.h); 0 = as in the fish file.
  double heading_deg = 0.0;
  /// Its own schedule; empty = the scenario's schedule.
  std::vector<sim::ScheduleEntry> schedule;
  /// Added to every swim speed command of its schedule, the sum clamped to [0, 1] (a school's
  /// per-fish variation); 0 = the commands as written.
  double speed_delta = 0.0;
};

/// The region a school fills.
enum class SchoolShape { kBox, kSphere };

/// school: `count` fish of the scenario's body, centres of mass placed uniformly at random
/// (seeded) in a box or a sphere so that no two fish overlap, with per-fish variation of the
/// initial heading and the swim speed command. Each fish's random numbers come from its own
/// generator seeded by (seed, fish index), so a layout depends only on the definition.
struct SchoolDef {
  int count = 0;                          ///< Number of fish, [1, kMaxFish].
  SchoolShape shape = SchoolShape::kBox;  ///< Box or sphere.
  sim::Vec3 center = sim::Vec3::Zero();   ///< Centre of the region, length units.
  sim::Vec3 size = sim::Vec3::Zero();     ///< Box: edge lengths along x, y, z, length units; > 0.
  double radius = 0.0;                    ///< Sphere: radius, length units; > 0.
  double heading_deg = 0.0;               ///< Mean initial heading, degrees, left positive.
  double heading_spread_deg = 0.0;  ///< Each heading is heading_deg + U(-spread, spread), [0, 180].
  /// Each fish's SwimmerDef::speed_delta is U(-spread, spread); [0, 1].
  double speed_spread = 0.0;
  /// Smallest gap between two fish's bounding capsules (the nose-to-tail segment of the rest
  /// pose, radius the farthest node from it), length units; >= 0.
  double clearance = 0.0;
  std::uint64_t seed = 1;  ///< Seed of the layout and the variation (recorded in the summary).
};

/// The most fish a scenario may hold (swimmers and school together).
inline constexpr int kMaxFish = 100000;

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
  /// swimmers: fish placed one by one (optional; with neither swimmers nor a school the world
  /// holds one fish of `fish`, in the fish file's pose, on `schedule`).
  std::vector<SwimmerDef> swimmers;
  std::optional<SchoolDef> school;  ///< school: many fish of `fish` laid out at random.
  /// What the loader found suspicious but valid, one sentence each (the front ends print them
  /// to stderr): a fish run in water or at a step it was not calibrated for.
  std::vector<std::string> warnings;
};

/// Every fish of a scenario, in world order: the swimmers as listed, then the school's fish; or
/// one SwimmerDef{} (the scenario's fish as in its file) when there are neither. Each result has
/// its position and heading resolved (school fish get position, heading_deg and speed_delta from
/// the layout). Fails when the school cannot be placed without overlap (the region is too small
/// for count fish with the clearance) or when two swimmers overlap; the message names the
/// school or the swimmer, and LoadScenarioFile reports it at the key's FILE:LINE:COL.
///
/// Details (layout.cpp): swimmers are returned as written (one without a position keeps its
/// fish file's centre of mass) and must not overlap each other (clearance 0). Each school fish
/// draws up to 1000 candidates from its own std::mt19937_64, seeded with SplitMix64 of
/// (SplitMix64(seed) xor its index in the school); doubles are the top 53 bits. A candidate is
/// a centre of mass uniform in the region (box: x, y, z; sphere: points of the cube [-1, 1)^3
/// until one lies in the ball) and a heading; it is kept when its capsule is at least the
/// clearance from every fish placed before it, swimmers included; then speed_delta is drawn.
/// Only the centre of mass is inside the region, not the whole body. Capsules come from the
/// model's rest positions (body_length applied), rotated about the vertical through the rest
/// centre of mass. 10,000 fish take 50-80 ms (docs/decisions.md).
sim::Result<std::vector<SwimmerDef>> LayOutSwimmers(const ScenarioDef& scenario);

/// Loads and validates a fish file. The body is also built (BuildModel) so that a bad body is
/// reported against the file. A relative path not found from the current folder is looked for
/// in the search path (search_path.h); so are the files that fish and scenario files name
/// (`fish:`, `base:`, a swimmer's `fish:`), first from the folder of the file naming them.
sim::Result<sim::FishDef> LoadFishFile(const std::string& path);

/// Loads and validates a scenario file, applying overrides "key.path=value" (list indices as
/// numbers: "schedule.1.angle=45"; "fish.classes.cross.stiffness=40" reaches into the fish file)
/// before validation, so an override is checked exactly like the file.
sim::Result<ScenarioDef> LoadScenarioFile(const std::string& path,
                                          const std::vector<std::string>& overrides = {});

/// LoadScenarioFile of a scenario held in memory (YAML text; JSON is YAML): `name` is what its
/// messages call it ("NAME:LINE:COL: ..."), and relative file names in it are taken from the
/// current folder, then the search path (search_path.h).
sim::Result<ScenarioDef> LoadScenarioText(const std::string& yaml, const std::string& name,
                                          const std::vector<std::string>& overrides = {});

/// What a YAML file holds.
enum class FileKind { kFish, kScenario };
/// A scenario has a top-level 'simulation' or 'schedule' key; anything else is read as a fish.
sim::Result<FileKind> DetectFileKind(const std::string& path);

/// The fish as YAML (the fish file format).
std::string FishToYaml(const sim::FishDef& fish);
/// The scenario as YAML, the scenario's fish inline and each swimmer's fish file as an absolute
/// path (so swimmers of one file still share it); LoadScenarioFile of it gives the same scenario.
std::string ScenarioToYaml(const ScenarioDef& scenario);

/// The scenario as YAML over a base scenario file: `base: base_file` (relative to the folder of
/// saved_file, where the text is to be written) and only the keys whose values differ from what
/// the base gives (mappings compared key by key; a list, a value or the fish written whole).
/// Checked: loaded where it will be saved, the text gives this scenario (the same
/// ScenarioToYaml). Fails when the base does not load or has a key the scenario lacks.
sim::Result<std::string> ScenarioToYamlOverBase(const ScenarioDef& scenario,
                                                const std::string& base_file,
                                                const std::string& saved_file);

/// The file a scenario file starts from: its `base:` resolved as the loader does (its folder,
/// then the search path), or the file itself when it has none.
sim::Result<std::string> ScenarioBaseFile(const std::string& scenario_file);

}  // namespace fish::config
