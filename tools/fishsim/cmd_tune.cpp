// fishsim tune: search scenario values for an objective (fish::tune; docs/tuning.md).

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "fish/config/tune_file.h"
#include "fish/tune/outputs.h"
#include "fish/tune/ranks.h"
#include "fish/tune/tuner.h"
#include "fish/world/world.h"
#include "fishsim/commands.h"
#include "fishsim/line_chart.h"

namespace fishsim {
namespace {

// SIGINT / SIGTERM: the search stops after the batch running and writes what it has.
std::atomic<bool> g_stop{false};
extern "C" void OnTuneSignal(int) { g_stop.store(true); }

struct TuneArgs {
  std::string tune_file;
  std::string out = "tune_out";
  std::optional<int> budget;
  std::optional<std::uint64_t> seed;
  int threads = 0;
  bool quiet = false;
  bool keep_base = false;
};

// "tune: batch 12  evaluations 96/200  best -1.23456  3.1 evaluations/s" on stderr.
void ProgressLine(const fish::tune::BatchProgress& p) {
  std::fprintf(stderr, "\rtune: batch %d  evaluations %d/%d  best %.6g  %.2f evaluations/s",
               p.batch, p.evaluations, p.budget, p.best_objective, p.evaluations_per_s);
}

// DIR/convergence.png: per batch, the best objective so far and the mean of the batch's trials
// that ran, against the evaluations so far.
fish::render::Image ConvergenceChart(const fish::tune::TuneResult& r) {
  const nlohmann::ordered_json history = fish::tune::TuneReport(r)["history"];
  ChartSeries mean{"batch mean (trials that ran)", {}, {}, SeriesColour(1)};
  ChartSeries best{"best so far", {}, {}, SeriesColour(0)};
  for (const auto& h : history) {
    const double n = h["evaluations"].get<double>();
    mean.x.push_back(n);
    mean.y.push_back(h["mean"].is_null() ? NAN : h["mean"].get<double>());
    best.x.push_back(n);
    best.y.push_back(h["best"].get<double>());
  }
  ChartSpec spec;
  spec.title = "fishsim tune " + r.tune.file + " (seed " + std::to_string(r.tune.seed) + ")";
  spec.x_label = "evaluations";
  spec.y_label = "objective (lower is better)";
  spec.series = {mean, best};
  return LineChart(spec);
}

// Every rank validates and searches; rank 0 alone prints and writes.
int Tune(const TuneArgs& a) {
  fish::tune::Ranks ranks;
  auto say = [&](const std::string& msg) {
    if (ranks.root()) std::cerr << msg << "\n";
  };
  if (auto ok = ranks.Check(); !ok.ok()) {
    say("fishsim tune: " + ok.error().message);
    return kExitBadInput;
  }
  auto def = fish::config::LoadTuneFile(a.tune_file);
  if (!def.ok()) {
    say(def.error().message);
    return kExitBadInput;
  }
  if (auto ok = fish::tune::CheckTune(def.value()); !ok.ok()) {
    say(ok.error().message);
    return kExitBadInput;
  }
  // tuned.yaml over the base: tried on the starting scenario before any trial.
  if (a.keep_base) {
    if (!def.value().scenario_key.empty()) {
      say("fishsim tune: --keep-base: " + a.tune_file +
          " holds its scenario inline, so tuned.yaml cannot start from it (base:)");
      return kExitBadInput;
    }
    auto start = fish::config::LoadTuneScenario(def.value());
    if (!start.ok()) {
      say(start.error().message);
      return kExitBadInput;
    }
    auto over = fish::config::ScenarioToYamlOverBase(
        start.value(), def.value().scenario_file,
        (std::filesystem::path(a.out) / "tuned.yaml").string());
    if (!over.ok()) {
      say("fishsim tune: --keep-base: " + over.error().message);
      return kExitBadInput;
    }
  }
  std::error_code ec;
  if (std::filesystem::exists(a.out, ec) && !std::filesystem::is_directory(a.out, ec)) {
    say("fishsim tune: --out " + a.out + ": exists and is not a folder");
    return kExitBadInput;
  }
  // The folder before the trials, so an output that cannot be written is known at once (rank 0
  // creates it; every rank learns whether it could).
  if (ranks.root()) std::filesystem::create_directories(a.out, ec);
  if (ranks.AnyOf(static_cast<bool>(ec))) {
    say("fishsim tune: --out " + a.out + ": cannot create the folder (" + ec.message() + ")");
    return kExitBadInput;
  }
  fish::tune::TuneOptions opt;
  opt.budget = a.budget;
  opt.seed = a.seed;
  opt.threads = a.threads;
  // Under MPI the ranks agree after each batch whether any was signalled.
  std::atomic<bool> agreed_stop{false};
  opt.stop = &g_stop;
  if (ranks.size() > 1) {
    opt.run_batch =
        fish::tune::RankedBatchRunner(ranks, def.value(), a.threads, &g_stop, &agreed_stop);
    opt.stop = &agreed_stop;
  }
  if (!a.quiet && ranks.root()) opt.progress = ProgressLine;
  std::signal(SIGINT, OnTuneSignal);
  std::signal(SIGTERM, OnTuneSignal);
  fish::tune::TuneResult r;
  try {
    r = fish::tune::Tune(def.value(), opt);
  } catch (const std::exception& e) {
    // Not the input's fault: an installation without the CMA-ES module (cmaes_module.h).
    std::cerr << "fishsim tune: " << e.what() << "\n";
    return 1;
  }
  if (ranks.size() > 1)
    r.threads = ranks.size() * (a.threads > 0 ? a.threads : fish::world::HardwareThreads());
  if (!ranks.root()) return r.search.stopped ? 130 : kExitOk;
  if (!a.quiet) std::fprintf(stderr, "\n");
  try {
    fish::tune::WriteTuneOutputs(r, a.out, a.keep_base);
    auto png = fish::render::WritePng((std::filesystem::path(a.out) / "convergence.png").string(),
                                      ConvergenceChart(r));
    if (!png.ok()) throw std::runtime_error(png.error().message);
  } catch (const std::exception& e) {
    std::cerr << "fishsim tune: cannot write the output: " << e.what() << "\n";
    return kExitBadInput;
  }
  nlohmann::ordered_json report = fish::tune::TuneReport(r);
  report.erase("history");
  report["ranks"] = ranks.size();
  std::cout << report.dump(2) << "\n";
  if (r.search.stopped) {
    std::cerr << "fishsim tune: interrupted after " << r.evaluations.size()
              << " evaluations; the outputs hold the best so far\n";
    return 130;
  }
  return kExitOk;
}

}  // namespace

void RegisterTune(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "tune",
      "search scenario values for an objective (a tune file: docs/tuning.md): the parameters\n"
      "(dotted --set paths with bounds), the objective (weighted summary figures, effort,\n"
      "constraints), the optimizer (CMA-ES from pagmo, Nelder-Mead or Sbplx from NLopt), the\n"
      "budget and the seed. Trials run in parallel; the result for a seed is bit-identical on\n"
      "any number of threads or MPI ranks (mpirun -np N fishsim tune ...: each batch spread\n"
      "over the ranks, rank 0 writes). Writes DIR/tuned.yaml (runs as it is),\n"
      "DIR/evaluations.csv, DIR/report.json and DIR/convergence.png, and prints the report.\n"
      "Exit 0 done, 2 bad input (nothing is written), 130 stopped by SIGINT/SIGTERM after a\n"
      "batch (the outputs hold the best so far).");
  auto a = std::make_shared<TuneArgs>();
  cmd->add_option("TUNE", a->tune_file, "tune file (.yaml)")->required();
  cmd->add_option("--out", a->out, "output folder (created)")->capture_default_str();
  cmd->add_option("--budget", a->budget, "simulations to run (replaces the file's budget)")
      ->check(CLI::Range(2, 10000000));
  cmd->add_option("--seed", a->seed, "seed of the search (replaces the file's seed), >= 0")
      ->check(CLI::Validator(
          [](const std::string& v) {
            return v.find('-') == std::string::npos ? std::string()
                                                    : "Value " + v + " is not a whole number >= 0";
          },
          "UINT"));
  cmd->add_option("--threads", a->threads,
                  "threads to run trials on, per MPI rank (0 = every core); the result does not "
                  "depend on it")
      ->check(CLI::Range(0, 1024))
      ->default_str("0 (every core)");
  cmd->add_flag("--quiet", a->quiet, "no progress line on stderr");
  cmd->add_flag("--keep-base", a->keep_base,
                "write tuned.yaml as base: (the tune file's scenario) and only what the tuning "
                "changed, instead of the whole scenario");
  cmd->callback([a, exit_code] { *exit_code = Tune(*a); });
}

}  // namespace fishsim
