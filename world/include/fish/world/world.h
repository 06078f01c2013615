#pragma once
/// \file
/// The world (docs/architecture.md section 11): every fish of a scenario, one clock, one water,
/// stepped together. Fish do not interact (not through the water, not by sight): each is an
/// independent body, so a world step advances each fish exactly as it would advance alone, and the
/// results are bit-identical whatever the number of threads and whatever order the fish are stepped
/// in.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/sim/result.h"
#include "fish/sim/step.h"
#include "fish/world/swimmer.h"

namespace fish::world {

/// The outcome of a world step.
struct WorldStepStatus {
  /// The fish whose step failed, -1 when all went: of the failures the one at the earliest step,
  /// of the fish failing there the lowest-numbered.
  int fish = -1;
  sim::StepStatus status;  ///< That fish's failure.
  /// True when every fish stepped.
  bool ok() const { return fish < 0; }
};

/// Every fish of a scenario. Not copyable (each fish owns its workspace); movable.
class World {
 public:
  /// The world of a validated scenario at its start: one model per body (shared by the fish of
  /// that body), each fish placed by config::LayOutSwimmers, on its own schedule (its speed
  /// commands shifted by its speed_delta). Fails when a body does not build or the layout fails.
  static sim::Result<World> Create(const config::ScenarioDef& scenario);

  World(World&&) = default;
  World& operator=(World&&) = default;
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Advances every fish by one dt: Step(1).
  WorldStepStatus Step();
  /// Advances every fish by `steps` dt (>= 1), each fish its steps in a row: its state and
  /// workspace stay in the core's caches across them, so a fish-step in a world of thousands
  /// costs about what it costs alone (docs/world.md, Speed). Each fish's result is the same bits
  /// as `steps` calls of Step(). With threads() > 1 the fish are stepped in parallel (oneTBB,
  /// fixed chunks by index); the result does not depend on it. A fish that fails keeps its state
  /// from before the failed step (its controller has moved on) and takes no more steps; the
  /// others take all theirs, so after a failure they may be up to steps - 1 steps past it (one
  /// step a call: none). The status names the failure at the earliest step, of the fish failing
  /// there the lowest-numbered, with the failed step and its time: a run should stop there.
  /// time() and step() are fish 0's clock. Callers step between the points where they look at
  /// the fish (rows of output, checkpoints: Run in run.h does).
  WorldStepStatus Step(int steps);

  /// How many threads Step uses (>= 1; default 1).
  int threads() const { return threads_; }
  /// Sets the thread count: n >= 1, or 0 for every core.
  void SetThreads(int n);
  /// Turns every fish's energy budget on or off (Swimmer::SetEnergyAudit; on by default).
  void SetEnergyAudit(bool on) {
    for (Swimmer& f : fish_) f.SetEnergyAudit(on);
  }

  int size() const { return static_cast<int>(fish_.size()); }     ///< Number of fish.
  Swimmer& fish(int i) { return fish_[static_cast<size_t>(i)]; }  ///< Fish i, in world order.
  const Swimmer& fish(int i) const { return fish_[static_cast<size_t>(i)]; }  ///< Fish i.
  const sim::StepParams& params() const { return params_; }  ///< dt, integrator, water, fins.
  /// Step settings (the viewer edits them live; dt must stay the same for every fish).
  sim::StepParams& params() { return params_; }
  /// Simulated time, s: step() x dt after the steps so far (fish 0's clock).
  double time() const { return fish_.front().state().time; }
  /// Steps taken.
  std::int64_t step() const { return fish_.front().state().step; }
  /// The scenario it was made from.
  const config::ScenarioDef& scenario() const { return *scenario_; }

 private:
  World() = default;

  std::shared_ptr<const config::ScenarioDef> scenario_;
  sim::StepParams params_;
  std::vector<Swimmer> fish_;
  std::vector<sim::StepStatus> status_;  // per fish, the last step's
  int threads_ = 1;
  std::shared_ptr<struct ThreadPool> pool_;  // the oneTBB arena of threads_ (null for 1)
};

/// The number of cores (at least 1).
int HardwareThreads();

}  // namespace fish::world
