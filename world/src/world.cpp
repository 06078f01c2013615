#include "fish/world/world.h"

#include <tbb/blocked_range.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <map>

namespace fish::world {
namespace {

// A swimmer's schedule: its own or the scenario's, with its speed commands shifted.
std::vector<sim::ScheduleEntry> ScheduleOf(const config::ScenarioDef& sc,
                                           const config::SwimmerDef& s) {
  std::vector<sim::ScheduleEntry> schedule = s.schedule.empty() ? sc.schedule : s.schedule;
  if (s.speed_delta != 0.0)
    for (sim::ScheduleEntry& e : schedule)
      if (e.action == sim::Action::kSwim) e.speed = std::clamp(e.speed + s.speed_delta, 0.0, 1.0);
  return schedule;
}

// Fish per parallel task: a few, so a task outweighs its scheduling.
constexpr size_t kChunk = 4;

}  // namespace

// The arena the world's steps run in, kept between steps (making one costs thread start-up).
struct ThreadPool {
  explicit ThreadPool(int n) : arena(n) {}
  tbb::task_arena arena;
};

int HardwareThreads() { return std::max(1, tbb::info::default_concurrency()); }

sim::Result<World> World::Create(const config::ScenarioDef& scenario) {
  auto layout = config::LayOutSwimmers(scenario);
  if (!layout.ok()) return layout.error();
  World w;
  w.scenario_ = std::make_shared<const config::ScenarioDef>(scenario);
  w.params_.dt = scenario.simulation.dt_s;
  w.params_.integrator = scenario.simulation.integrator;
  w.params_.added_mass_solver = scenario.simulation.added_mass_solver;
  w.params_.water = scenario.water;
  w.params_.fins = scenario.fins;
  // One model per body: the scenario's, and one per distinct fish file of the swimmers.
  auto built = sim::BuildModel(scenario.fish);
  if (!built.ok()) return sim::Error{"fish: " + built.error().message};
  const auto shared = std::make_shared<const sim::FishModel>(std::move(built).value());
  std::map<const sim::FishDef*, std::shared_ptr<const sim::FishModel>> models;
  w.fish_.reserve(layout.value().size());
  for (const config::SwimmerDef& s : layout.value()) {
    std::shared_ptr<const sim::FishModel> model = shared;
    if (s.fish) {
      auto& m = models[s.fish.get()];
      if (!m) {
        auto b = sim::BuildModel(*s.fish);
        if (!b.ok()) return sim::Error{s.fish_file + ": " + b.error().message};
        m = std::make_shared<const sim::FishModel>(std::move(b).value());
      }
      model = m;
    }
    sim::FishState initial = PlacedState(*model, s);
    w.fish_.emplace_back(model, scenario.controller, ScheduleOf(scenario, s), std::move(initial),
                         w.params_.dt);
  }
  w.status_.resize(w.fish_.size());
  return w;
}

void World::SetThreads(int n) {
  threads_ = n <= 0 ? HardwareThreads() : n;
  pool_ = threads_ > 1 ? std::make_shared<ThreadPool>(threads_) : nullptr;
}

WorldStepStatus World::Step() { return Step(1); }

WorldStepStatus World::Step(int steps) {
  FISH_ASSERT(steps >= 1);
  const size_t n = fish_.size();
  // Each fish takes its steps in a row, so its state and workspace stay in the core's caches;
  // a fish stops at its first failure, which its status_ then holds.
  auto advance = [this, steps](size_t begin, size_t end) {
    for (size_t i = begin; i < end; ++i)
      for (int k = 0; k < steps; ++k)
        if (!(status_[i] = fish_[i].Advance(params_)).ok()) break;
  };
  if (!pool_ || n <= kChunk) {
    advance(0, n);
  } else {
    // Each fish is independent, so any split gives the same bits; fixed chunks by index.
    pool_->arena.execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<size_t>(0, n, kChunk),
          [&](const tbb::blocked_range<size_t>& r) { advance(r.begin(), r.end()); },
          tbb::simple_partitioner());
    });
  }
  // The failure at the earliest step (by the failed step's index, which holds even for fish
  // that entered the batch out of step); of those, the lowest-numbered fish's.
  WorldStepStatus out;
  for (size_t i = 0; i < n; ++i)
    if (!status_[i].ok() && (out.ok() || status_[i].step < out.status.step)) {
      out.fish = static_cast<int>(i);
      out.status = status_[i];
    }
  return out;
}

}  // namespace fish::world
