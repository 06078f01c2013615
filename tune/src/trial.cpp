#include "fish/tune/trial.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

#include "effort_meter.h"
#include "fish/tune/objective.h"
#include "fish/tune/space.h"
#include "fish/world/summary.h"
#include "fish/world/world.h"

namespace fish::tune {
namespace {

// Whether any scored figure reads the energy budget (the audit costs 1.3-1.5x per step).
bool NeedsEnergy(const config::TuneDef& tune) {
  for (const auto& t : tune.objective)
    if (t.figure.rfind("energy", 0) == 0) return true;
  for (const auto& c : tune.constraints)
    if (c.figure.rfind("energy", 0) == 0) return true;
  return false;
}

// A failed trial: the failure objective, the reason.
Trial Failed(const config::TuneDef& tune, Trial t, TrialStatus status, std::string why) {
  t.status = status;
  t.failure = std::move(why);
  t.objective = tune.failure_objective;
  t.feasible = false;
  t.penalty = 0.0;
  return t;
}

}  // namespace

const char* TrialStatusName(TrialStatus s) {
  switch (s) {
    case TrialStatus::kOk:
      return "ok";
    case TrialStatus::kDiverged:
      return "diverged";
    case TrialStatus::kInvalid:
      return "invalid";
    case TrialStatus::kMissingFigure:
      return "missing_figure";
  }
  return "?";
}

nlohmann::ordered_json RunWorldSummary(world::World& w, world::RunInfo& info) {
  const double dt = w.params().dt;
  const long long total = std::llround(w.scenario().simulation.duration_s / dt);
  EffortMeter effort(w.size(), dt);
  const auto wall0 = std::chrono::steady_clock::now();
  for (long long k = w.step(); k < total; ++k) {
    const world::WorldStepStatus st = w.Step();
    if (!st.ok()) {
      info.failed_fish = st.fish;
      info.failure = st.status.Describe(w.fish(st.fish).model());
      break;
    }
    effort.Add(w);
  }
  info.complete = info.failure.empty();
  info.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  nlohmann::ordered_json s = world::Summary(w, info);
  effort.AddTo(s);
  return s;
}

Trial RunTrial(const config::TuneDef& tune, const std::vector<double>& values) {
  Trial t;
  t.values = values;
  const std::vector<std::string> report = ReportFigures(tune);
  t.figures.assign(report.size(), std::numeric_limits<double>::quiet_NaN());
  try {
    auto sc = config::LoadTuneScenario(tune, Overrides(tune.parameters, values));
    if (!sc.ok()) return Failed(tune, t, TrialStatus::kInvalid, sc.error().message);
    auto w = world::World::Create(sc.value());
    if (!w.ok()) return Failed(tune, t, TrialStatus::kInvalid, w.error().message);
    w.value().SetEnergyAudit(NeedsEnergy(tune));
    world::RunInfo info;
    const nlohmann::ordered_json s = RunWorldSummary(w.value(), info);
    for (size_t k = 0; k < report.size(); ++k)
      if (auto f = FigureValue(s, report[k])) t.figures[k] = *f;
    t.state_hash = s["state_hash"].get<std::string>();
    if (!info.complete) return Failed(tune, t, TrialStatus::kDiverged, info.failure);
    const Score score = ScoreSummary(tune, s);
    if (!score.missing.empty())
      return Failed(tune, t, TrialStatus::kMissingFigure,
                    "the summary has no value for " + score.missing);
    t.objective = score.objective;
    t.penalty = score.penalty;
    t.feasible = score.feasible;
    return t;
  } catch (const std::exception& e) {  // no trial may end the search
    return Failed(tune, t, TrialStatus::kInvalid, e.what());
  }
}

void ForEachJob(size_t n, int threads, const std::function<void(size_t)>& job) {
  const int t = threads > 0 ? threads : tbb::info::default_concurrency();
  if (t == 1 || n <= 1) {
    for (size_t k = 0; k < n; ++k) job(k);
    return;
  }
  // One task per job; each writes only its own slot, so the order of work does not matter.
  tbb::task_arena arena(t);
  arena.execute([&] {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t k = r.begin(); k < r.end(); ++k) job(k);
                      });
  });
}

std::vector<Trial> RunTrials(const config::TuneDef& tune,
                             const std::vector<std::vector<double>>& values, int threads) {
  std::vector<Trial> out(values.size());
  ForEachJob(values.size(), threads, [&](size_t k) { out[k] = RunTrial(tune, values[k]); });
  return out;
}

}  // namespace fish::tune
