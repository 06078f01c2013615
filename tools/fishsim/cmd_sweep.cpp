// fishsim sweep: a scenario run over a grid of values (fish::tune's sweep; docs/tuning.md).

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "fish/config/scenario.h"
#include "fish/tune/objective.h"
#include "fish/tune/sweep.h"
#include "fish/world/summary.h"
#include "fish/world/world.h"
#include "fishsim/commands.h"
#include "fishsim/line_chart.h"

namespace fishsim {
namespace {

namespace fs = std::filesystem;

struct SweepArgs {
  std::string scenario;
  std::vector<std::string> vary;
  std::vector<std::string> sets;
  std::string out = "sweep_out";
  std::string plot = "mean_speed_bl_per_s";
  int threads = 0;
};

bool IsNumber(const std::string& s, double& v) {
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  return r.ec == std::errc() && r.ptr == s.data() + s.size();
}

// Whether `figure` names a summary figure: a key of the base world's summary before its first
// step (with the tuner's effort figures), or a path through a list the run fills (turns.0...).
bool KnownFigure(const fish::tune::SweepDef& s, const std::string& figure) {
  auto sc = fish::config::LoadScenarioFile(s.scenario, s.sets);
  if (!sc.ok()) return false;
  auto w = fish::world::World::Create(sc.value());
  if (!w.ok()) return false;
  nlohmann::ordered_json skeleton = fish::world::Summary(w.value(), fish::world::RunInfo{});
  for (const std::string& f : fish::tune::kEffortFigures) skeleton[f] = 0.0;
  for (const auto& [key, value] : fish::tune::FlattenSummary(skeleton))
    if (key == figure) return true;
  const std::string head = figure.substr(0, figure.find('.'));
  return skeleton.contains(head) && (skeleton[head].is_array() || skeleton[head].is_null());
}

// DIR/sweep.png: the figure against the first axis, one curve per combination of the others.
fish::render::Image SweepChart(const fish::tune::SweepDef& s,
                               const std::vector<fish::tune::SweepRun>& runs,
                               const std::string& figure) {
  const auto points = fish::tune::GridPoints(s.axes);
  const size_t per_curve = s.axes[0].values.size(), curves = runs.size() / per_curve;
  ChartSpec spec;
  spec.title = "fishsim sweep " + s.scenario;
  spec.x_label = s.axes[0].key;
  spec.y_label = figure;
  for (size_t c = 0; c < curves; ++c) {
    ChartSeries series;
    series.colour = SeriesColour(c);
    // Points of one curve share every axis but the first: index = i * curves + c.
    for (size_t a = 1; a < s.axes.size(); ++a)
      series.label += (a > 1 ? ", " : "") + s.axes[a].key + "=" + s.axes[a].values[points[c][a]];
    if (series.label.empty()) series.label = figure;
    for (size_t i = 0; i < per_curve; ++i) {
      const size_t k = i * curves + c;
      double x = 0;
      IsNumber(s.axes[0].values[i], x);
      const auto f = fish::tune::FigureValue(runs[k].summary, figure);
      series.x.push_back(x);
      series.y.push_back(runs[k].status == "ok" && f ? *f : NAN);
    }
    spec.series.push_back(series);
  }
  return LineChart(spec);
}

void WriteWhole(const fs::path& path, const std::string& text) {
  const fs::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  fs::rename(tmp, path);
}

int Sweep(const SweepArgs& a) {
  fish::tune::Ranks ranks;
  auto fail = [&](const std::string& msg) {
    if (ranks.root()) std::cerr << msg << "\n";
    return kExitBadInput;
  };
  if (auto ok = ranks.Check(); !ok.ok()) return fail("fishsim sweep: " + ok.error().message);
  fish::tune::SweepDef s{a.scenario, a.sets, {}};
  for (const std::string& v : a.vary) {
    auto axis = fish::tune::ParseVary(v);
    if (!axis.ok()) return fail("fishsim sweep: " + axis.error().message);
    s.axes.push_back(axis.value());
  }
  if (auto ok = fish::tune::CheckSweep(s); !ok.ok()) return fail(ok.error().message);
  if (!KnownFigure(s, a.plot))
    return fail("fishsim sweep: --plot " + a.plot +
                ": not a summary figure (a key of summary.json, dotted, or effort, "
                "activation_rate, activation_accel)");
  bool numeric = true;
  for (const std::string& v : s.axes[0].values) {
    double x;
    numeric = numeric && IsNumber(v, x);
  }
  std::error_code ec;
  if (fs::exists(a.out, ec) && !fs::is_directory(a.out, ec))
    return fail("fishsim sweep: --out " + a.out + ": exists and is not a folder");
  const auto wall0 = std::chrono::steady_clock::now();
  const std::vector<fish::tune::SweepRun> runs = fish::tune::RunSweep(s, ranks, a.threads);
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (!ranks.root()) return kExitOk;
  int diverged = 0, invalid = 0;
  for (const auto& r : runs) {
    diverged += r.status == "diverged" ? 1 : 0;
    invalid += r.status == "invalid" ? 1 : 0;
  }
  try {
    fs::create_directories(a.out);
    WriteWhole(fs::path(a.out) / "sweep.csv", fish::tune::SweepCsv(s, runs));
    WriteWhole(fs::path(a.out) / "sweep.json", fish::tune::SweepJson(s, runs).dump(2) + "\n");
    if (numeric) {
      auto png = fish::render::WritePng((fs::path(a.out) / "sweep.png").string(),
                                        SweepChart(s, runs, a.plot));
      if (!png.ok()) throw std::runtime_error(png.error().message);
    }
  } catch (const std::exception& e) {
    std::cerr << "fishsim sweep: cannot write the output: " << e.what() << "\n";
    return kExitBadInput;
  }
  std::printf("sweep: %zu runs (%d diverged, %d invalid) in %.1f s on %d rank(s); wrote %s/%s\n",
              runs.size(), diverged, invalid, wall_s, ranks.size(), a.out.c_str(),
              numeric ? "sweep.csv, sweep.json, sweep.png" : "sweep.csv, sweep.json");
  if (!numeric)
    std::cerr << "fishsim sweep: no sweep.png: the first --vary key's values are not all "
                 "numbers\n";
  return kExitOk;
}

}  // namespace

void RegisterSweep(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "sweep",
      "run a scenario over a grid of values (docs/tuning.md, Sweeps): the product of every\n"
      "--vary, in parallel over --threads and MPI ranks (mpirun -np N fishsim sweep ...). Writes\n"
      "DIR/sweep.csv and DIR/sweep.json (one row per run: the varied values, the status and\n"
      "every summary figure) and DIR/sweep.png (--plot's figure against the first --vary key,\n"
      "one curve per combination of the others). The files are the same on any number of\n"
      "threads or ranks. Exit 0 done (diverged runs are rows), 2 bad input (nothing written).");
  auto a = std::make_shared<SweepArgs>();
  cmd->add_option("SCENARIO", a->scenario, "scenario file")->required();
  cmd->add_option("--vary", a->vary,
                  "KEY=V1,V2,... or KEY=START:STOP:STEP (STOP included); repeat for a grid")
      ->required()
      ->take_all();
  cmd->add_option("--set", a->sets, "fixed override KEY.PATH=VALUE, as for run")->take_all();
  cmd->add_option("--out", a->out, "output folder (created)")->capture_default_str();
  cmd->add_option("--plot", a->plot, "the summary figure sweep.png plots")->capture_default_str();
  cmd->add_option("--threads", a->threads,
                  "threads to run on, per MPI rank (0 = every core); the files do not depend on it")
      ->check(CLI::Range(0, 1024))
      ->default_str("0 (every core)");
  cmd->callback([a, exit_code] { *exit_code = Sweep(*a); });
}

}  // namespace fishsim
