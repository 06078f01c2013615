// fishsim tune: search scenario values for an objective (fish::tune; docs/tuning.md).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "fish/config/tune_file.h"
#include "fish/tune/outputs.h"
#include "fish/tune/tuner.h"
#include "fishsim/commands.h"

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
};

// "tune: batch 12  evaluations 96/200  best -1.23456  3.1 evaluations/s" on stderr.
void ProgressLine(const fish::tune::BatchProgress& p) {
  std::fprintf(stderr, "\rtune: batch %d  evaluations %d/%d  best %.6g  %.2f evaluations/s",
               p.batch, p.evaluations, p.budget, p.best_objective, p.evaluations_per_s);
}

int Tune(const TuneArgs& a) {
  auto def = fish::config::LoadTuneFile(a.tune_file);
  if (!def.ok()) {
    std::cerr << def.error().message << "\n";
    return kExitBadInput;
  }
  if (auto ok = fish::tune::CheckTune(def.value()); !ok.ok()) {
    std::cerr << ok.error().message << "\n";
    return kExitBadInput;
  }
  std::error_code ec;
  if (std::filesystem::exists(a.out, ec) && !std::filesystem::is_directory(a.out, ec)) {
    std::cerr << "fishsim tune: --out " << a.out << ": exists and is not a folder\n";
    return kExitBadInput;
  }
  fish::tune::TuneOptions opt;
  opt.budget = a.budget;
  opt.seed = a.seed;
  opt.threads = a.threads;
  opt.stop = &g_stop;
  if (!a.quiet) opt.progress = ProgressLine;
  std::signal(SIGINT, OnTuneSignal);
  std::signal(SIGTERM, OnTuneSignal);
  const fish::tune::TuneResult r = fish::tune::Tune(def.value(), opt);
  if (!a.quiet) std::fprintf(stderr, "\n");
  try {
    fish::tune::WriteTuneOutputs(r, a.out);
  } catch (const std::exception& e) {
    std::cerr << "fishsim tune: cannot write the output: " << e.what() << "\n";
    return kExitBadInput;
  }
  nlohmann::ordered_json report = fish::tune::TuneReport(r);
  report.erase("history");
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
      "any number of threads. Writes DIR/tuned.yaml (runs as it is), DIR/evaluations.csv and\n"
      "DIR/report.json, and prints the report. Exit 0 done, 2 bad input (nothing is written),\n"
      "130 stopped by SIGINT/SIGTERM after a batch (the outputs hold the best so far).");
  auto a = std::make_shared<TuneArgs>();
  cmd->add_option("TUNE", a->tune_file, "tune file (.yaml)")->required();
  cmd->add_option("--out", a->out, "output folder (created)")->capture_default_str();
  cmd->add_option("--budget", a->budget, "simulations to run (replaces the file's budget)")
      ->check(CLI::Range(2, 10000000));
  cmd->add_option("--seed", a->seed, "seed of the search (replaces the file's seed)");
  cmd->add_option("--threads", a->threads,
                  "threads to run trials on (0 = every core); the result does not depend on it")
      ->check(CLI::Range(0, 1024))
      ->default_str("0 (every core)");
  cmd->add_flag("--quiet", a->quiet, "no progress line on stderr");
  cmd->callback([a, exit_code] { *exit_code = Tune(*a); });
}

}  // namespace fishsim
