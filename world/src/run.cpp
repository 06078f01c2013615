#include "fish/world/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "fish/world/summary.h"
#include "fish/world/trajectory_writer.h"

namespace fish::world {
namespace {

namespace fs = std::filesystem;

// Writes text to tmp; throws std::runtime_error when it cannot be written whole.
void WriteTemp(const fs::path& tmp, const std::string& text) {
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  out << text;
  out.flush();
  if (!out) throw std::runtime_error("cannot write " + tmp.string());
}

// DIR/checkpoints/ckpt_<step>.txt, written whole then renamed.
void WriteCheckpoint(const fs::path& dir, const World& world, std::uint64_t fingerprint) {
  char name[40];
  std::snprintf(name, sizeof name, "ckpt_%012lld.txt", static_cast<long long>(world.step()));
  fs::create_directories(dir);
  const fs::path path = dir / name;
  WriteTemp(path.string() + ".tmp", SerializeCheckpoint(TakeCheckpoint(world, fingerprint)));
  fs::rename(path.string() + ".tmp", path);
}

}  // namespace

std::string FailureHint(const World& world, int fish, sim::FailureKind kind) {
  if (kind == sim::FailureKind::kInverted)
    return "hint: the muscles bent the body further than its mesh folds, which no time step "
           "fixes; lower the drive (controller.cstart_depth, the swim map's depth, turn_depth)";
  const config::ScenarioDef& sc = world.scenario();
  // The failed fish's body: a swimmer's own fish file, or the scenario's (school fish too).
  const sim::FishDef* def = &sc.fish;
  std::string file = sc.fish_file;
  if (fish >= 0 && static_cast<size_t>(fish) < sc.swimmers.size() &&
      sc.swimmers[static_cast<size_t>(fish)].fish) {
    def = sc.swimmers[static_cast<size_t>(fish)].fish.get();
    file = sc.swimmers[static_cast<size_t>(fish)].fish_file;
  }
  std::ostringstream os;
  os.precision(6);
  const double dt = sc.simulation.dt_s;
  os << "hint: this run's dt is " << dt << " s";
  if (def->calibration) {
    const char* integrator = sim::IntegratorName(sc.simulation.integrator);
    os << "; its fish file states it stable up to dt = " << def->calibration->LargestDt(integrator)
       << " s (" << def->calibration->water_model << " water, "
       << sim::IntegratorName(sc.simulation.integrator) << ", calibration."
       << def->calibration->LargestDtKey(integrator) << ")";
  }
  os << "; try --set simulation.dt=" << dt / 4 << ", or measure the stable dt range of this body "
     << "with `fishsim stable-dt" << (file.empty() ? "" : " --fish " + file) << "`";
  return os.str();
}

bool WritesTrajectory(const World& world) {
  switch (world.scenario().output.trajectory) {
    case config::TrajectoryOutput::kOn:
      return true;
    case config::TrajectoryOutput::kOff:
      return false;
    case config::TrajectoryOutput::kAuto:
      break;
  }
  return world.size() <= config::kAutoTrajectoryFish;
}

int MaxStepsInARow(const World& world) {
  return std::clamp(kMaxFishStepsInARow / std::max(1, world.size()), 1, kMaxStepsInARow);
}

int StepsInARow(const World& world) {
  const int most = MaxStepsInARow(world);
  return WritesTrajectory(world) ? std::min(world.scenario().output.every, most) : most;
}

RunOutcome Run(World& world, const RunOptions& opt) {
  const config::ScenarioDef& sc = world.scenario();
  world.SetThreads(opt.threads);
  const double dt = world.params().dt;
  const bool files = !opt.out_dir.empty();
  const bool rows = files && WritesTrajectory(world);
  const fs::path dir(opt.out_dir);
  const fs::path csv_path = dir / "trajectory.csv", csv_tmp = csv_path.string() + ".tmp";
  const fs::path summary_path = dir / "summary.json";
  std::ofstream csv;
  if (files) {
    fs::create_directories(dir);
    // Files left from an earlier run must not sit next to this run's.
    fs::remove(summary_path);
    if (!rows) fs::remove(csv_path);
  }
  if (rows) {
    csv.open(csv_tmp, std::ios::binary | std::ios::trunc);
    if (!csv) throw std::runtime_error("cannot write " + csv_tmp.string());
  }
  TrajectoryWriter writer(csv, world, world.size() > 1, opt.nodes || sc.output.nodes);
  if (rows) writer.Header();

  // The scenario's fingerprint, for the checkpoints only: taken when the first one is written
  // (it writes the whole scenario out as YAML, a quarter of a short run's instructions).
  std::optional<std::uint64_t> fingerprint_once;
  auto fingerprint = [&fingerprint_once, &sc] {
    if (!fingerprint_once) fingerprint_once = ScenarioFingerprint(sc);
    return *fingerprint_once;
  };
  const std::int64_t checkpoint_steps =
      opt.checkpoint_every_s > 0
          ? std::max<std::int64_t>(1, std::llround(opt.checkpoint_every_s / dt))
          : 0;
  const std::int64_t total = std::llround(sc.simulation.duration_s / dt);
  const std::int64_t every = sc.output.every;
  const auto wall0 = std::chrono::steady_clock::now();
  RunInfo info;
  sim::FailureKind failure_kind = sim::FailureKind::kNone;
  // The first row: the state now (a resumed run's only if the uninterrupted run wrote it).
  if (rows && world.step() % every == 0) writer.Rows(world);
  // Steps in batches that end where the loop looks at the fish (a row, a checkpoint, progress;
  // at most MaxStepsInARow, so that a stop is seen soon): World::Step(steps) keeps each fish in
  // the caches across its steps, with the same bits as one step at a time.
  constexpr std::int64_t kProgressEvery = 64;  // steps between progress reports
  const std::int64_t most = MaxStepsInARow(world);
  auto batch_from = [&](std::int64_t k) {
    std::int64_t next = std::min(total, k + most);
    auto until = [&next, k](std::int64_t period) {
      if (period > 0) next = std::min(next, (k / period + 1) * period);
    };
    if (rows) until(every);
    if (files) until(checkpoint_steps);
    if (opt.progress) until(kProgressEvery);
    return static_cast<int>(next - k);
  };
  for (std::int64_t k = world.step(); k < total; k = world.step()) {
    if (opt.stop && opt.stop->load(std::memory_order_relaxed)) {
      info.interrupted = true;
      break;
    }
    const WorldStepStatus st = world.Step(batch_from(k));
    if (!st.ok()) {
      info.failed_fish = st.fish;
      failure_kind = st.status.kind;
      info.failure = st.status.Describe(world.fish(st.fish).model());
      if (world.size() > 1) info.failure = "fish " + std::to_string(st.fish) + ": " + info.failure;
      break;
    }
    const std::int64_t step = world.step();
    if (rows && step % every == 0) writer.Rows(world);
    if (files && checkpoint_steps > 0 && step % checkpoint_steps == 0 && step < total)
      WriteCheckpoint(dir / "checkpoints", world, fingerprint());
    if (opt.progress && (step % kProgressEvery == 0 || step == total))
      opt.progress(world, static_cast<double>(step) / static_cast<double>(total));
  }
  // Interrupted: a checkpoint of the step reached, so --resume can continue from it.
  if (files && info.interrupted) WriteCheckpoint(dir / "checkpoints", world, fingerprint());
  if (rows) {
    csv.flush();
    if (!csv) throw std::runtime_error("cannot write " + csv_tmp.string() + " (disk full?)");
    csv.close();
  }
  info.complete = info.failure.empty() && !info.interrupted;
  info.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  RunOutcome outcome;
  outcome.summary = Summary(world, info);
  // Every file complete as .tmp, then renamed: never a torn file, never a stale summary.
  if (files) {
    const fs::path summary_tmp = summary_path.string() + ".tmp";
    WriteTemp(summary_tmp, outcome.summary.dump(2) + "\n");
    if (rows) fs::rename(csv_tmp, csv_path);
    fs::rename(summary_tmp, summary_path);
  }
  outcome.exit_code = info.interrupted ? 130 : info.failure.empty() ? 0 : 3;
  outcome.failure_kind = failure_kind;
  return outcome;
}

sim::Result<RunOutcome> RunScenario(const config::ScenarioDef& scenario,
                                    const RunOptions& options) {
  auto world = World::Create(scenario);
  if (!world.ok()) return world.error();
  return Run(world.value(), options);
}

}  // namespace fish::world
