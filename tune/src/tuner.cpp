#include "fish/tune/tuner.h"

#include <chrono>

#include "fish/tune/objective.h"
#include "fish/tune/space.h"
#include "fish/world/summary.h"
#include "fish/world/world.h"

namespace fish::tune {

int TuneResult::Count(TrialStatus s) const {
  int n = 0;
  for (const Evaluation& e : evaluations) n += e.trial.status == s ? 1 : 0;
  return n;
}

sim::Result<bool> CheckTune(const config::TuneDef& tune) {
  auto sc = config::LoadTuneScenario(tune);
  if (!sc.ok()) return sc.error();
  auto w = world::World::Create(sc.value());
  if (!w.ok()) return sim::Error{tune.scenario_file + ": " + w.error().message};
  // The summary's keys before the first step, and the effort figures.
  nlohmann::ordered_json skeleton = world::Summary(w.value(), world::RunInfo{});
  for (const std::string& f : kEffortFigures) skeleton[f] = 0.0;
  int turns = 0;
  for (const sim::ScheduleEntry& e : sc.value().schedule)
    turns += e.action == sim::Action::kTurn ? 1 : 0;
  return CheckFigures(tune, skeleton, turns);
}

TuneResult Tune(const config::TuneDef& file, const TuneOptions& o) {
  TuneResult r;
  r.tune = file;
  if (o.budget) r.tune.budget = *o.budget;
  if (o.seed) r.tune.seed = *o.seed;
  const config::TuneDef& tune = r.tune;
  r.threads = o.threads > 0 ? o.threads : world::HardwareThreads();
  const BatchRunner run = o.run_batch ? o.run_batch : [&](const auto& values) {
    return RunTrials(tune, values, o.threads);
  };
  const auto wall0 = std::chrono::steady_clock::now();
  auto seconds = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  // The objective the optimizer sees: a batch of unit-box points run as trials, all recorded.
  int batch = 0;
  BatchObjective objective = [&](const std::vector<std::vector<double>>& us) {
    std::vector<std::vector<double>> values;
    for (const auto& u : us) values.push_back(ToValues(tune.parameters, u));
    const std::vector<Trial> trials = run(values);
    std::vector<double> f;
    for (const Trial& t : trials) {
      if (r.evaluations.empty() || t.objective < r.evaluations[r.best].trial.objective)
        r.best = static_cast<int>(r.evaluations.size());
      r.evaluations.push_back({batch, t});
      f.push_back(t.objective);
    }
    ++batch;
    if (o.progress)
      o.progress({batch, static_cast<int>(r.evaluations.size()), tune.budget,
                  r.evaluations[r.best].trial.objective,
                  static_cast<double>(r.evaluations.size()) / std::max(seconds(), 1e-9)});
    return f;
  };
  SearchOptions so;
  so.method = tune.optimizer.method;
  so.budget = tune.budget;
  so.seed = tune.seed;
  so.population = tune.optimizer.population;
  so.sigma0 = tune.optimizer.sigma0;
  so.restarts = tune.optimizer.restarts;
  so.xtol = tune.optimizer.xtol;
  for (const config::TuneParamDef& p : tune.parameters) so.x0.push_back(ToUnit(p, p.initial));
  so.stop = o.stop;
  r.search = Search(objective, so);
  r.wall_s = seconds();
  return r;
}

}  // namespace fish::tune
