#include "fish/tune/outputs.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "fish/config/scenario.h"
#include "fish/tune/objective.h"
#include "fish/tune/space.h"

namespace fish::tune {
namespace {

namespace fs = std::filesystem;

const char* MethodName(config::TuneMethod m) {
  switch (m) {
    case config::TuneMethod::kCmaes:
      return "cmaes";
    case config::TuneMethod::kNelderMead:
      return "nelder-mead";
    case config::TuneMethod::kSbplx:
      return "sbplx";
  }
  return "?";
}

// Shortest round-trip text of a number; "" for NaN (an absent figure).
std::string Num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// A number, or null when absent.
nlohmann::ordered_json JsonNum(double v) {
  return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(nullptr);
}

// Per batch: evaluations so far, best so far, the mean of the batch's trials that ran (the
// failed ones' failure_objective would swamp it; null when none ran) and how many failed.
nlohmann::ordered_json History(const TuneResult& r) {
  nlohmann::ordered_json h = nlohmann::ordered_json::array();
  double best = INFINITY, sum = 0;
  int count = 0, failed = 0;
  for (size_t k = 0; k < r.evaluations.size(); ++k) {
    const Evaluation& e = r.evaluations[k];
    best = std::min(best, e.trial.objective);
    if (e.trial.status == TrialStatus::kOk) {
      sum += e.trial.objective;
      ++count;
    } else {
      ++failed;
    }
    if (k + 1 == r.evaluations.size() || r.evaluations[k + 1].batch != e.batch) {
      h.push_back({{"batch", e.batch},
                   {"evaluations", k + 1},
                   {"best", best},
                   {"mean", count > 0 ? nlohmann::ordered_json(sum / count) : nullptr},
                   {"failed", failed}});
      sum = 0;
      count = 0;
      failed = 0;
    }
  }
  return h;
}

void WriteWhole(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

}  // namespace

nlohmann::ordered_json TuneReport(const TuneResult& r) {
  const config::TuneDef& t = r.tune;
  nlohmann::ordered_json j;
  j["tune_file"] = t.file;
  j["scenario"] = t.scenario_key.empty() ? t.scenario_file : t.file + " (inline)";
  j["method"] = MethodName(t.optimizer.method);
  j["budget"] = t.budget;
  j["seed"] = t.seed;
  const Trial* best = r.evaluations.empty() ? nullptr : &r.evaluations[r.best].trial;
  j["initial_objective"] = r.evaluations.empty()
                               ? nlohmann::ordered_json(nullptr)
                               : nlohmann::ordered_json(r.evaluations[0].trial.objective);
  j["best_objective"] = best ? nlohmann::ordered_json(best->objective) : nullptr;
  j["best_feasible"] = best ? best->feasible : false;
  j["best_evaluation"] = r.best;
  nlohmann::ordered_json params, initial, figures;
  for (size_t i = 0; i < t.parameters.size(); ++i) {
    initial[t.parameters[i].path] = t.parameters[i].initial;
    if (best) params[t.parameters[i].path] = best->values[i];
  }
  const std::vector<std::string> names = ReportFigures(t);
  if (best)
    for (size_t k = 0; k < names.size(); ++k) figures[names[k]] = JsonNum(best->figures[k]);
  j["initial_parameters"] = initial;
  j["best_parameters"] = params;
  j["best_figures"] = figures;
  j["evaluations"] = r.evaluations.size();
  j["batches"] = r.search.batches;
  j["restarts"] = r.search.restarts;
  j["diverged"] = r.Count(TrialStatus::kDiverged);
  j["invalid"] = r.Count(TrialStatus::kInvalid);
  j["missing_figure"] = r.Count(TrialStatus::kMissingFigure);
  j["interrupted"] = r.search.stopped;
  j["threads"] = r.threads;
  j["wall_s"] = r.wall_s;
  j["evaluations_per_s"] =
      r.wall_s > 0 ? static_cast<double>(r.evaluations.size()) / r.wall_s : 0.0;
  j["history"] = History(r);
  return j;
}

sim::Result<std::string> TunedScenarioYaml(const TuneResult& r, const std::string& over_base_at) {
  const Trial& best = r.evaluations.at(static_cast<size_t>(r.best)).trial;
  const std::vector<std::string> sets = Overrides(r.tune.parameters, best.values);
  auto sc = config::LoadTuneScenario(r.tune, sets);
  if (!sc.ok()) return sc.error();
  std::string head = "# Tuned by fishsim tune " + r.tune.file + " (seed " +
                     std::to_string(r.tune.seed) + ", objective " + Num(best.objective) +
                     "): the base scenario with\n";
  for (const std::string& s : sets) head += "#   " + s + "\n";
  if (over_base_at.empty()) return head + config::ScenarioToYaml(sc.value());
  if (!r.tune.scenario_key.empty())
    return sim::Error{r.tune.file + ": the scenario is inline in the tune file, so tuned.yaml "
                                    "cannot start from it (base:); save it whole"};
  auto over = config::ScenarioToYamlOverBase(sc.value(), r.tune.scenario_file, over_base_at);
  if (!over.ok()) return over.error();
  return head + over.value();
}

std::string EvaluationsCsv(const TuneResult& r) {
  std::string s = "index,batch";
  for (const auto& p : r.tune.parameters) s += "," + p.path;
  s += ",objective,status,feasible,penalty";
  for (const std::string& f : ReportFigures(r.tune)) s += "," + f;
  s += ",state_hash\n";
  for (size_t k = 0; k < r.evaluations.size(); ++k) {
    const Evaluation& e = r.evaluations[k];
    s += std::to_string(k) + "," + std::to_string(e.batch);
    for (double v : e.trial.values) s += "," + Num(v);
    s += "," + Num(e.trial.objective) + "," + TrialStatusName(e.trial.status) + "," +
         (e.trial.feasible ? "true" : "false") + "," + Num(e.trial.penalty);
    for (double v : e.trial.figures) s += "," + Num(v);
    s += "," + e.trial.state_hash + "\n";
  }
  return s;
}

void WriteTuneOutputs(const TuneResult& r, const std::string& dir, bool keep_base) {
  fs::create_directories(dir);
  const fs::path d(dir);
  WriteWhole(d / "evaluations.csv", EvaluationsCsv(r));
  if (!r.evaluations.empty()) {
    auto yaml = TunedScenarioYaml(r, keep_base ? (d / "tuned.yaml").string() : std::string());
    if (!yaml.ok()) throw std::runtime_error(yaml.error().message);
    WriteWhole(d / "tuned.yaml", yaml.value());
  }
  WriteWhole(d / "report.json", TuneReport(r).dump(2) + "\n");
}

}  // namespace fish::tune
