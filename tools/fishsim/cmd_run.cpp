// fishsim run: run a scenario file through the world library (fish::world::Run).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "fish/config/scenario.h"
#include "fish/world/checkpoint.h"
#include "fish/world/run.h"
#include "fishsim/cli_options.h"
#include "fishsim/commands.h"

namespace fishsim {
namespace {

// SIGINT / SIGTERM: the run stops at the end of its batch of steps and writes what it has.
std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "the signal handler only stores to lock-free atomics");
extern "C" void OnStopSignal(int sig) {
  g_signal.store(sig);
  g_stop.store(true);
}

struct RunArgs {
  std::string scenario;
  std::vector<std::string> sets;
  std::string resume;
  bool quiet = false;
  fish::world::RunOptions options;
};

// "run:  42.0%  t = 8.40 s" on stderr, at most four times a second.
std::function<void(const fish::world::World&, double)> ProgressLine() {
  auto last = std::make_shared<std::chrono::steady_clock::time_point>();
  return [last](const fish::world::World& world, double done) {
    const auto now = std::chrono::steady_clock::now();
    if (now - *last < std::chrono::milliseconds(250) && done < 1.0) return;
    *last = now;
    std::fprintf(stderr, "\rrun: %5.1f%%  t = %.2f s", 100.0 * done, world.time());
  };
}

// The summary as printed: with many fish, per_fish stays in summary.json.
nlohmann::ordered_json Printed(const nlohmann::ordered_json& summary) {
  if (!summary.contains("per_fish") ||
      summary["fish"].get<int>() <= fish::config::kAutoTrajectoryFish)
    return summary;
  nlohmann::ordered_json s = summary;
  s["per_fish"] = "(" + std::to_string(summary["fish"].get<int>()) + " fish: see summary.json)";
  return s;
}

int Run(RunArgs& a) {
  auto sc = fish::config::LoadScenarioFile(a.scenario, a.sets);
  if (!sc.ok()) {
    std::cerr << sc.error().message << "\n";
    return kExitBadInput;
  }
  PrintScenarioWarnings(sc.value());
  auto world = fish::world::World::Create(sc.value());
  if (!world.ok()) {
    std::cerr << a.scenario << ": " << world.error().message << "\n";
    return kExitBadInput;
  }
  if (!a.resume.empty()) {
    auto c = fish::world::LoadCheckpoint(a.resume, fish::world::ScenarioFingerprint(sc.value()),
                                         world.value());
    if (!c.ok()) {
      std::cerr << c.error().message << "\n";
      return kExitBadInput;
    }
    const double t = c.value().fish.front().state.time;
    if (t >= sc.value().simulation.duration_s) {
      std::cerr << a.resume << ": the checkpoint is at t = " << t
                << " s, not before the scenario's end (simulation.duration = "
                << sc.value().simulation.duration_s << " s)\n";
      return kExitBadInput;
    }
    // Resuming into the run the checkpoint came from would replace its rows before the
    // checkpoint with none: a resumed run writes its own folder.
    std::error_code ec;
    const auto run_dir = std::filesystem::path(a.resume).parent_path().parent_path();
    if (std::filesystem::exists(a.options.out_dir, ec) &&
        std::filesystem::equivalent(run_dir.empty() ? "." : run_dir, a.options.out_dir, ec)) {
      std::cerr << "fishsim run: --out " << a.options.out_dir
                << " is the folder the checkpoint belongs to; resuming there would replace its "
                   "rows before the checkpoint: give another --out\n";
      return kExitBadInput;
    }
    if (!fish::world::RestoreCheckpoint(world.value(), c.value())) {
      std::cerr << a.resume << ": the checkpoint does not fit this scenario's fish\n";
      return kExitBadInput;
    }
  }
  // The output folder must be a folder (or not exist yet); checked before anything is written.
  std::error_code ec;
  const std::string& out = a.options.out_dir;
  if (std::filesystem::exists(out, ec) && !std::filesystem::is_directory(out, ec)) {
    std::cerr << "fishsim run: --out " << out << ": exists and is not a folder\n";
    return kExitBadInput;
  }
  // The output folder must be creatable (a missing parent is made, as the run would).
  if (std::filesystem::create_directories(out, ec); ec) {
    std::cerr << "fishsim run: --out " << out << ": cannot create the folder (" << ec.message()
              << ")\n";
    return kExitBadInput;
  }
  if (!a.quiet) a.options.progress = ProgressLine();
  a.options.stop = &g_stop;
  std::signal(SIGINT, OnStopSignal);
  std::signal(SIGTERM, OnStopSignal);
  fish::world::RunOutcome r;
  try {
    r = fish::world::Run(world.value(), a.options);
  } catch (const std::exception& e) {
    if (!a.quiet) std::fprintf(stderr, "\n");
    std::cerr << "fishsim run: cannot write the output: " << e.what() << "\n";
    return kExitBadInput;
  }
  if (!a.quiet) std::fprintf(stderr, "\n");
  std::cout << Printed(r.summary).dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
            << "\n";
  if (r.exit_code == kExitDiverged) {
    const int fish = r.summary.contains("failed_fish") ? r.summary["failed_fish"].get<int>() : 0;
    std::cerr << "fishsim: simulation diverged: " << r.summary["failure"].get<std::string>() << "\n"
              << "fishsim: " << fish::world::FailureHint(world.value(), fish, r.failure_kind)
              << "\n";
  }
  if (r.exit_code == 130) {
    std::cerr << "fishsim run: interrupted at t = " << r.summary["sim_time_s"].get<double>()
              << " s; the rows so far, summary.json and a checkpoint are written (--resume)\n";
    if (g_signal.load() == SIGTERM) return 143;
  }
  return r.exit_code;
}

}  // namespace

void RegisterRun(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "run",
      "run a scenario (YAML; see docs/scenarios.md; one fish, swimmers or a school)\n"
      "through the world library and write DIR/trajectory.csv (auto: up to 8 fish) and\n"
      "DIR/summary.json; the summary is also printed (without per_fish above 8 fish). Exit 0\n"
      "done, 2 bad input (nothing is written), 3 the simulation diverged (the rows so far are\n"
      "kept, complete: false), 130 / 143 stopped by SIGINT / SIGTERM at the end of a batch of\n"
      "steps (at most 64, and 65536 fish-steps of work; rows, summary with interrupted:\n"
      "true, and a checkpoint to --resume from).");
  auto a = std::make_shared<RunArgs>();
  cmd->add_option("SCENARIO", a->scenario, "scenario file (.yaml)")->required();
  cmd->add_option("--out", a->options.out_dir, "output folder (created)")->capture_default_str();
  cmd->add_option("--set", a->sets,
                  "override a value, KEY.PATH=VALUE (list indices as numbers: schedule.1.angle=45;"
                  " fish.classes.cross.stiffness=40 reaches into the fish file); repeatable")
      ->take_all();
  cmd->add_flag("--quiet", a->quiet, "no progress on stderr");
  cmd->add_flag("--nodes", a->options.nodes, "also write every node's position (n<i>_x, ...)");
  a->options.threads = 0;
  cmd->add_option("--threads", a->options.threads,
                  "threads to step the fish on (0 = every core); the results are bit-identical "
                  "whatever the number")
      ->check(CLI::Range(0, 1024))
      ->default_str("0 (every core)");
  cmd->add_option("--checkpoint-every", a->options.checkpoint_every_s,
                  "write a checkpoint of the full state to DIR/checkpoints/ every this many "
                  "simulated seconds (ckpt_<step>.txt, sorting in time order)")
      ->check(Positive());
  cmd->add_option("--resume", a->resume,
                  "continue from a checkpoint of this scenario: rows, summary and final "
                  "state_hash are bit-identical to the uninterrupted run's from that time on");
  cmd->callback([a, exit_code] { *exit_code = Run(*a); });
}

}  // namespace fishsim
