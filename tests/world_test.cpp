// The world library (world/): one fish through it equals fishsim run; many fish are stepped
// bit-identically whatever the thread count and the order; memory does not grow with the
// simulated time; checkpoints resume exactly, summary included.

#include "fish/world/world.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

#include "exec_util.h"
#include "fish/config/scenario.h"
#include "fish/sim/metrics.h"
#include "fish/world/checkpoint.h"
#include "fish/world/run.h"
#include "fish/world/summary.h"
#include "learned_cycle.h"
#include "malloc_counter.h"  // counts every heap allocation of this binary

namespace fish::world {
namespace {

namespace fs = std::filesystem;
const std::string kScenarios = std::string(FISH_SOURCE_DIR) + "/config/scenarios/";

fs::path TempDir(const std::string& name) {
  return fs::path(::testing::TempDir()) / ("world_" + std::to_string(getpid()) + "_" + name);
}

config::ScenarioDef Load(const std::string& name, const std::vector<std::string>& sets = {}) {
  auto sc = config::LoadScenarioFile(kScenarios + name, sets);
  EXPECT_TRUE(sc.ok()) << (sc.ok() ? "" : sc.error().message);
  return sc.value();
}

// n swimmers of the scenario's body, in a row along z, each turned and sped up a little.
config::ScenarioDef Swimmers(config::ScenarioDef sc, int n) {
  for (int i = 0; i < n; ++i) {
    config::SwimmerDef s;
    s.position = sim::Vec3(0, 0, 40.0 * i);
    s.heading_deg = 7.0 * i - 20.0;
    s.speed_delta = 0.02 * (i % 5) - 0.04;
    sc.swimmers.push_back(s);
  }
  return sc;
}

World Make(const config::ScenarioDef& sc) {
  auto w = World::Create(sc);
  EXPECT_TRUE(w.ok()) << (w.ok() ? "" : w.error().message);
  return std::move(w).value();
}

// A time step far past tu_cruise.yaml's stable one, s (the batch failure test).
constexpr double kBatchTestDt = 0.02;

bool SameState(const sim::FishState& a, const sim::FishState& b) {
  return a.time == b.time && a.step == b.step && a.positions == b.positions &&
         a.velocities == b.velocities && a.activation.values == b.activation.values;
}

TEST(World, OneFishThroughTheLibraryEqualsFishsimRun) {
  const fs::path cli = TempDir("cli"), lib = TempDir("lib");
  const auto r =
      testing::Exec("run " + kScenarios + "tu_turn_left.yaml --quiet --out " + cli.string(),
                    ::testing::TempDir());
  ASSERT_EQ(r.status, 0) << r.err;
  RunOptions opt;
  opt.out_dir = lib.string();
  const auto run = RunScenario(Load("tu_turn_left.yaml"), opt);
  ASSERT_TRUE(run.ok());
  EXPECT_EQ(testing::Slurp(cli / "trajectory.csv"), testing::Slurp(lib / "trajectory.csv"));
  auto a = nlohmann::ordered_json::parse(testing::Slurp(cli / "summary.json"));
  auto b = run.value().summary;
  for (auto* j : {&a, &b}) {
    j->erase("wall_s");
    j->erase("threads");
  }
  EXPECT_EQ(a, b);
}

TEST(World, ManyFishAreBitIdenticalWhateverTheThreadCount) {
  const config::ScenarioDef sc = Swimmers(Load("tu_zigzag.yaml"), 13);
  std::vector<World> worlds;
  for (int threads : {1, 2, 3, 8}) {
    worlds.push_back(Make(sc));
    worlds.back().SetThreads(threads);
  }
  for (int k = 0; k < 400; ++k)
    for (World& w : worlds) ASSERT_TRUE(w.Step().ok());
  for (size_t w = 1; w < worlds.size(); ++w)
    for (int i = 0; i < worlds[0].size(); ++i)
      EXPECT_TRUE(SameState(worlds[0].fish(i).state(), worlds[w].fish(i).state()))
          << "fish " << i << ", world " << w;
  EXPECT_EQ(WorldStateHash(worlds[0]), WorldStateHash(worlds[3]));
}

TEST(World, StepsInARowAreTheSameBitsAsOneAtATime) {
  // World::Step(k) takes each fish's k steps in a row: the fish end where k world steps of one
  // leave them, whatever the batches and the thread count.
  const config::ScenarioDef sc = Swimmers(Load("cruise.yaml"), 6);
  World one = Make(sc), batched = Make(sc);
  batched.SetThreads(2);
  for (int k = 0; k < 100; ++k) ASSERT_TRUE(one.Step().ok());
  for (int steps : {1, 7, 64, 28}) ASSERT_TRUE(batched.Step(steps).ok());
  EXPECT_EQ(batched.step(), 100);
  for (int i = 0; i < one.size(); ++i)
    EXPECT_TRUE(SameState(one.fish(i).state(), batched.fish(i).state())) << "fish " << i;
  EXPECT_EQ(WorldStateHash(one), WorldStateHash(batched));
}

TEST(World, InABatchEachFishStopsAtItsFailureAndTheEarliestIsNamed) {
  // At a time step ten times tu_cruise.yaml's most of these swimmers tear, each at its own
  // step; the slow one at the origin swims on. Each fish stepped alone, one step at a time,
  // gives its failed step (or none), its last state and its last command. In one world batch
  // each fish ends where it ended alone (before its failed step, or at the batch's end; a failed
  // fish tries no step after its failure, so its controller stops where it stopped alone), and
  // the status names the
  // failure at the earliest step, of the fish failing there the lowest-numbered: here not fish
  // 0, which fails later.
  config::ScenarioDef sc = Load("tu_cruise.yaml");
  sc.simulation.dt_s = kBatchTestDt;
  const std::pair<double, double> z_and_delta[] = {{40, 0.0}, {80, -0.3}, {0, -0.7}, {120, -0.5}};
  for (const auto& [z, delta] : z_and_delta) {
    config::SwimmerDef s;
    s.position = sim::Vec3(0, 0, z);
    s.speed_delta = delta;
    sc.swimmers.push_back(s);
  }
  constexpr int kSteps = 400;
  std::vector<sim::FishState> alone;
  std::vector<sim::MuscleCommand> alone_command;
  std::vector<std::int64_t> failed_step;
  for (const config::SwimmerDef& s : sc.swimmers) {
    config::ScenarioDef one = sc;
    one.swimmers = {s};
    World w = Make(one);
    WorldStepStatus st;
    for (int k = 0; k < kSteps && st.ok(); ++k) st = w.Step();
    failed_step.push_back(st.ok() ? -1 : st.status.step);
    alone.push_back(w.fish(0).state());
    alone_command.push_back(w.fish(0).last_command());
    std::printf(
        "fish %zu alone: %s\n", alone.size() - 1,
        st.ok() ? "no failure" : ("fails at step " + std::to_string(st.status.step)).c_str());
  }
  int first = -1;
  for (int i = 0; i < 4; ++i)
    if (failed_step[i] >= 0 && (first < 0 || failed_step[i] < failed_step[first])) first = i;
  ASSERT_GT(first, 0) << "the setup must have a fish other than fish 0 fail first";
  ASSERT_TRUE(std::any_of(failed_step.begin(), failed_step.end(), [&](std::int64_t f) {
    return f != failed_step[first];
  })) << "the setup must have the fish fail at different steps";

  World batched = Make(sc);
  batched.SetThreads(2);
  const WorldStepStatus st = batched.Step(kSteps);
  ASSERT_FALSE(st.ok());
  EXPECT_EQ(st.fish, first);
  EXPECT_EQ(st.status.step, failed_step[first]);
  for (int i = 0; i < 4; ++i) {
    EXPECT_TRUE(SameState(batched.fish(i).state(), alone[static_cast<size_t>(i)])) << "fish " << i;
    EXPECT_EQ(batched.fish(i).last_command(), alone_command[static_cast<size_t>(i)])
        << "fish " << i;
  }
}

TEST(World, AFishsResultDoesNotDependOnItsPlaceInTheWorld) {
  // The same swimmers in reverse order: fish i of one world is fish n-1-i of the other.
  const config::ScenarioDef sc = Swimmers(Load("tu_zigzag.yaml"), 9);
  config::ScenarioDef reversed = sc;
  std::reverse(reversed.swimmers.begin(), reversed.swimmers.end());
  World a = Make(sc), b = Make(reversed);
  b.SetThreads(2);
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(a.Step().ok());
    ASSERT_TRUE(b.Step().ok());
  }
  const int n = a.size();
  for (int i = 0; i < n; ++i)
    EXPECT_TRUE(SameState(a.fish(i).state(), b.fish(n - 1 - i).state())) << i;
  // And a fish alone swims exactly as it does among others.
  config::ScenarioDef alone = sc;
  alone.swimmers = {sc.swimmers[4]};
  World c = Make(alone);
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(c.Step().ok());
  EXPECT_TRUE(SameState(c.fish(0).state(), a.fish(4).state()));
}

TEST(World, SwimmersStartWhereAndHowTheyAreTold) {
  const config::ScenarioDef sc = Swimmers(Load("tu_cruise.yaml"), 4);
  const World w = Make(sc);
  ASSERT_EQ(w.size(), 4);
  for (int i = 0; i < 4; ++i) {
    const Swimmer& f = w.fish(i);
    const sim::Vec3 c = sim::CenterOfMass(f.model(), f.state());
    EXPECT_NEAR((c - *sc.swimmers[static_cast<size_t>(i)].position).norm(), 0, 1e-12);
    EXPECT_NEAR(f.yaw() * 180 / std::numbers::pi, sc.swimmers[static_cast<size_t>(i)].heading_deg,
                1e-9);
  }
  // The fish of one body share one model.
  EXPECT_EQ(w.fish(0).shared_model(), w.fish(3).shared_model());
}

TEST(World, ASpeedDeltaShiftsTheSwimCommand) {
  config::ScenarioDef sc = Load("tu_cruise.yaml");
  config::SwimmerDef slow, fast;
  slow.speed_delta = -0.3;
  fast.position = sim::Vec3(0, 0, 40);
  fast.speed_delta = 0.3;
  sc.swimmers = {slow, fast};
  RunOptions opt;
  opt.out_dir.clear();
  const auto s = RunScenario(sc, opt).value().summary;
  const double u0 = s["per_fish"][0]["mean_speed_bl_per_s"].get<double>();
  const double u1 = s["per_fish"][1]["mean_speed_bl_per_s"].get<double>();
  EXPECT_GT(u1, 1.5 * u0);
  EXPECT_EQ(s["fish"].get<int>(), 2);
  EXPECT_NEAR(s["aggregate"]["mean_speed_bl_per_s"]["mean"].get<double>(), 0.5 * (u0 + u1), 1e-12);
  EXPECT_EQ(s["aggregate"]["mean_speed_bl_per_s"]["max"].get<double>(), u1);
}

long PeakRssKb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

TEST(World, ASwimmingWorldStepAllocatesNothing) {
  if (!fish::testing::kCountingAllocations) GTEST_SKIP() << "allocations are not counted here";
  // Three fish (Tu's water; Lighthill's with the fins), swimming: after the first steps a world
  // step, with its controllers, fins and meters, makes no heap allocation at all.
  for (const char* scenario : {"tu_cruise.yaml", "lighthill_cruise.yaml"}) {
    World w = Make(Swimmers(Load(scenario), 3));
    for (int k = 0; k < 100; ++k) ASSERT_TRUE(w.Step().ok());
    const long before = fish::testing::g_allocations.load();
    for (int k = 0; k < 500; ++k) ASSERT_TRUE(w.Step().ok());
    EXPECT_EQ(fish::testing::g_allocations.load(), before) << scenario;
  }
}

// summary.json's energy budget (docs/energy.md) closes: over the run and per beat, delta_kinetic
// + delta_elastic = the works (muscle, resistive, reactive, fins, damping, integrator) + residual,
// the residual round-off against the muscles' work; and the signs say who gives and who takes.
TEST(World, TheSummarysEnergyBudgetCloses) {
  for (const char* scenario : {"tu_cruise.yaml", "lighthill_cruise.yaml"}) {
    RunOptions opt;
    opt.out_dir.clear();
    const auto r = RunScenario(Load(scenario, {"simulation.duration=6"}), opt);
    ASSERT_EQ(r.value().exit_code, 0);
    const nlohmann::ordered_json& e = r.value().summary["energy"];
    for (const char* part : {"total", "per_beat"}) {
      const nlohmann::ordered_json& b = e[part];
      const double muscle = b["muscle_work"].get<double>();
      double works = 0;
      for (const char* k : {"muscle_work", "resistive_work", "reactive_work", "fin_work",
                            "damping_work", "integrator_work"})
        works += b[k].get<double>();
      const double stored = b["delta_kinetic"].get<double>() + b["delta_elastic"].get<double>();
      EXPECT_GT(muscle, 0) << scenario << " " << part;
      EXPECT_LT(b["resistive_work"].get<double>(), 0) << scenario << " " << part;
      EXPECT_LT(b["damping_work"].get<double>(), 0) << scenario << " " << part;
      EXPECT_LT(std::abs(b["residual"].get<double>()), 1e-9 * muscle) << scenario << " " << part;
      EXPECT_NEAR(stored, works + b["residual"].get<double>(), 1e-9 * muscle)
          << scenario << " " << part;
    }
    const bool lighthill = std::string(scenario) == "lighthill_cruise.yaml";
    EXPECT_EQ(e["total"]["reactive_work"].get<double>() != 0, lighthill) << scenario;
    EXPECT_EQ(e["total"]["fin_work"].get<double>() != 0, lighthill) << scenario;
  }
}

TEST(World, MemoryDoesNotGrowWithSimulatedTime) {
  // 10 s, then 100 times as long (1e6 steps): the peak resident memory must stay within 4 MB
  // (the run loop before the world library kept every step's samples: 14 bytes a step).
  RunOptions opt;
  opt.out_dir.clear();
  ASSERT_EQ(RunScenario(Load("tu_zigzag.yaml", {"simulation.duration=10"}), opt).value().exit_code,
            0);
  const long before = PeakRssKb();
  const auto r = RunScenario(Load("tu_zigzag.yaml", {"simulation.duration=1000"}), opt);
  ASSERT_EQ(r.value().exit_code, 0);
  EXPECT_EQ(r.value().summary["steps"].get<long>(), 500000);
  EXPECT_LT(PeakRssKb() - before, 4096) << "peak RSS grew from " << before << " kB";
}

// Runs sc whole with a checkpoint every `every_s`, resumes from the checkpoint file `name` and
// expects the resumed rows to be the whole run's last rows and the summaries equal.
void ExpectResumeFromCheckpointMatches(const config::ScenarioDef& sc, double every_s,
                                       const std::string& name) {
  const fs::path whole = TempDir("whole"), part = TempDir("part");
  RunOptions opt;
  opt.out_dir = whole.string();
  opt.checkpoint_every_s = every_s;
  const auto full = RunScenario(sc, opt).value();
  ASSERT_EQ(full.exit_code, 0);
  const fs::path ckpt = whole / "checkpoints" / name;
  ASSERT_TRUE(fs::exists(ckpt));
  World w = Make(sc);
  auto c = LoadCheckpoint(ckpt.string(), ScenarioFingerprint(sc), w);
  ASSERT_TRUE(c.ok()) << (c.ok() ? "" : c.error().message);
  ASSERT_TRUE(RestoreCheckpoint(w, c.value()));
  RunOptions o2;
  o2.out_dir = part.string();
  const RunOutcome resumed = fish::world::Run(w, o2);
  ASSERT_EQ(resumed.exit_code, 0);
  // The resumed rows are the uninterrupted run's rows from the checkpoint on.
  const std::string a = testing::Slurp(whole / "trajectory.csv");
  const std::string b = testing::Slurp(part / "trajectory.csv");
  const std::string rows_b = b.substr(b.find('\n') + 1);
  ASSERT_GT(rows_b.size(), 1000u);
  EXPECT_EQ(a.substr(a.size() - rows_b.size()), rows_b);
  auto sa = full.summary, sb = resumed.summary;
  for (auto* j : {&sa, &sb}) j->erase("wall_s");
  EXPECT_EQ(sa, sb);
}

TEST(World, ResumingFromACheckpointGivesTheSameRowsAndSummary) {
  ExpectResumeFromCheckpointMatches(Swimmers(Load("tu_zigzag.yaml", {"simulation.duration=20"}), 3),
                                    9, "ckpt_000000004500.txt");
}

TEST(World, ResumingInTheMiddleOfACStartKeepsItsFastFibres) {
  // The checkpoint at 0.55 s falls inside the stroke (0.5-0.62 s), while the muscles run on
  // their fast fibres: the resumed run must know that, or the step's muscle work (from the
  // previous command's rest lengths) and everything after it differ.
  ExpectResumeFromCheckpointMatches(Load("cstart.yaml", {"simulation.duration=1"}), 0.55,
                                    "ckpt_000000001100.txt");  // 0.55 s at 0.5 ms
}

TEST(World, ResumingInTheMiddleOfALearnedCycleIsBitIdentical) {
  // The checkpoint at 2.5 s falls at 0.425 of the 1.37 Hz cycle's fourth beat: the resumed run
  // must continue its phase, or every row after it differs.
  std::vector<std::string> sets = testing::LearnedCycleSets();
  sets.push_back("simulation.duration=5");
  ExpectResumeFromCheckpointMatches(Load("tu_cruise.yaml", sets), 2.5, "ckpt_000000001250.txt");
}

TEST(World, CheckpointsComeAtTheirOwnStepsWhateverTheBatches) {
  // A checkpoint every 7 steps while rows come every 10: the run's batches end at both, so a
  // checkpoint is written at every multiple of 7 before the end (71 of them in 500 steps).
  const config::ScenarioDef sc = Load("tu_cruise.yaml", {"simulation.duration=1"});
  ASSERT_EQ(sc.output.every, 10);
  const fs::path dir = TempDir("every7");
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.checkpoint_every_s = 7 * sc.simulation.dt_s;
  ASSERT_EQ(RunScenario(sc, opt).value().exit_code, 0);
  int count = 0;
  for (const auto& e : fs::directory_iterator(dir / "checkpoints")) {
    (void)e;
    ++count;
  }
  EXPECT_EQ(count, 71);
  EXPECT_TRUE(fs::exists(dir / "checkpoints" / "ckpt_000000000007.txt"));
  EXPECT_TRUE(fs::exists(dir / "checkpoints" / "ckpt_000000000497.txt"));
}

TEST(World, ACheckpointOfAnotherWorldIsRefused) {
  const config::ScenarioDef sc = Swimmers(Load("tu_cruise.yaml", {"simulation.duration=1"}), 2);
  const fs::path dir = TempDir("refuse");
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.checkpoint_every_s = 0.5;
  ASSERT_EQ(RunScenario(sc, opt).value().exit_code, 0);
  const std::string ckpt = (dir / "checkpoints" / "ckpt_000000000250.txt").string();
  const World three = Make(Swimmers(Load("tu_cruise.yaml", {"simulation.duration=1"}), 3));
  const auto r = LoadCheckpoint(ckpt, ScenarioFingerprint(three.scenario()), three);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("another number of fish"), std::string::npos)
      << r.error().message;
}

TEST(World, ADivergingFishStopsTheRunAndIsNamed) {
  // Fish 1 is torn by a time step far past the stable limit; the run stops after the batch of
  // steps that tore it and names it.
  config::ScenarioDef sc = Swimmers(Load("tu_cruise.yaml"), 2);
  sc.simulation.dt_s = 0.2;
  RunOptions opt;
  opt.out_dir.clear();
  const RunOutcome r = RunScenario(sc, opt).value();
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_FALSE(r.summary["complete"].get<bool>());
  EXPECT_EQ(r.summary["failure"].get<std::string>().rfind("fish ", 0), 0u);
  EXPECT_GE(r.summary["failed_fish"].get<int>(), 0);
}

TEST(World, TrajectoriesOfManyFishGoToOneFileWithAFishColumn) {
  config::ScenarioDef sc = Swimmers(Load("tu_cruise.yaml", {"simulation.duration=0.2"}), 3);
  const fs::path dir = TempDir("columns");
  RunOptions opt;
  opt.out_dir = dir.string();
  ASSERT_EQ(RunScenario(sc, opt).value().exit_code, 0);
  const std::string csv = testing::Slurp(dir / "trajectory.csv");
  EXPECT_EQ(csv.rfind("fish,t,com_x,", 0), 0u);
  // 0.2 s at dt 2 ms, every 10th step: 11 written steps of 3 fish, plus the header.
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 11 * 3);
  // Off: no trajectory, the summary still written.
  sc.output.trajectory = config::TrajectoryOutput::kOff;
  ASSERT_EQ(RunScenario(sc, opt).value().exit_code, 0);
  EXPECT_FALSE(fs::exists(dir / "trajectory.csv"));
  EXPECT_TRUE(fs::exists(dir / "summary.json"));
}

// The numbers of trajectory.csv's columns `names`, row by row.
std::vector<std::vector<double>> CsvColumns(const fs::path& csv,
                                            const std::vector<std::string>& names) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<int> idx(names.size(), -1);
  std::stringstream header(line);
  int col = 0;
  for (std::string name; std::getline(header, name, ','); ++col)
    for (size_t k = 0; k < names.size(); ++k)
      if (name == names[k]) idx[k] = col;
  for (size_t k = 0; k < names.size(); ++k) EXPECT_GE(idx[k], 0) << names[k];
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    std::vector<double> r;
    for (int c : idx) r.push_back(std::stod(cells[static_cast<size_t>(c)]));
    rows.push_back(r);
  }
  return rows;
}

// Issue 11: every written time is step x dt exactly (the sum of 40 steps of 0.25 ms read
// 0.010000000000000007), and so are the summary's.
TEST(World, WrittenTimesAreStepTimesDt) {
  const fs::path dir = TempDir("times");
  RunOptions opt;
  opt.out_dir = dir.string();
  const RunOutcome r =
      RunScenario(Load("lighthill_cruise.yaml",
                       {"simulation.duration=1", "simulation.integrator=semi-implicit",
                        "simulation.dt=0.00025", "output.every=40"}),
                  opt)
          .value();
  ASSERT_EQ(r.exit_code, 0);
  const auto rows = CsvColumns(dir / "trajectory.csv", {"t"});
  ASSERT_EQ(rows.size(), 101u);  // every 40th step of 4000, and the start
  for (size_t k = 0; k < rows.size(); ++k)
    EXPECT_EQ(rows[k][0], static_cast<double>(40 * k) * 0.00025) << k;
  EXPECT_EQ(r.summary["sim_time_s"].get<double>(), 1.0);
  EXPECT_NE(testing::Slurp(dir / "trajectory.csv").find("\n0.01,"), std::string::npos);
}

// Issue 11: heading_deg, the heading averaged over the last tail beat, follows yaw_deg without
// its sway with the beat: at steady cruise it moves far less than yaw_deg and has its mean.
TEST(World, TheHeadingColumnIsTheYawWithoutTheBeatsSway) {
  const fs::path dir = TempDir("heading");
  RunOptions opt;
  opt.out_dir = dir.string();
  ASSERT_EQ(
      RunScenario(Load("lighthill_cruise.yaml", {"simulation.duration=8", "output.every=1"}), opt)
          .value()
          .exit_code,
      0);
  double yaw_lo = 1e9, yaw_hi = -1e9, head_lo = 1e9, head_hi = -1e9, yaw_sum = 0, head_sum = 0;
  int n = 0;
  for (const auto& r : CsvColumns(dir / "trajectory.csv", {"t", "yaw_deg", "heading_deg"})) {
    if (r[0] < 4.0) continue;  // the last 4 s: some 7 beats
    yaw_lo = std::min(yaw_lo, r[1]);
    yaw_hi = std::max(yaw_hi, r[1]);
    head_lo = std::min(head_lo, r[2]);
    head_hi = std::max(head_hi, r[2]);
    yaw_sum += r[1];
    head_sum += r[2];
    ++n;
  }
  ASSERT_GT(n, 900);                // every 4 ms step
  EXPECT_GT(yaw_hi - yaw_lo, 2.0);  // the head sways with every beat
  EXPECT_LT(head_hi - head_lo, 0.2 * (yaw_hi - yaw_lo));
  EXPECT_NEAR(head_sum / n, yaw_sum / n, 0.1 * (yaw_hi - yaw_lo));
}

}  // namespace
}  // namespace fish::world

namespace fish::world {
namespace {

// config/scenarios/lighthill_school.yaml: 100 fish laid out without overlap, each cruising on its
// own speed command, the same bits on one thread and on two.
TEST(School, TheShippedSchoolCruisesFishByFish) {
  const config::ScenarioDef sc = Load("lighthill_school.yaml", {"simulation.duration=3"});
  const auto layout = config::LayOutSwimmers(sc);
  ASSERT_TRUE(layout.ok());
  ASSERT_EQ(layout.value().size(), 100u);
  RunOptions opt;
  opt.out_dir.clear();
  opt.threads = 2;
  const RunOutcome two = RunScenario(sc, opt).value();
  opt.threads = 1;
  const RunOutcome one = RunScenario(sc, opt).value();
  ASSERT_EQ(two.exit_code, 0);
  EXPECT_EQ(two.summary["state_hash"], one.summary["state_hash"]);
  EXPECT_EQ(two.summary["per_fish"], one.summary["per_fish"]);
  ASSERT_EQ(two.summary["fish"].get<int>(), 100);
  // Every fish swims off along its own heading (held by its controller), and the fish told to
  // swim faster do: the speed ranks follow the commands' (Spearman's rank correlation).
  std::vector<double> speed, delta;
  for (int i = 0; i < 100; ++i) {
    const auto& f = two.summary["per_fish"][static_cast<size_t>(i)];
    EXPECT_GT(f["distance_bl"].get<double>(), 1.0) << i;
    EXPECT_LT(std::abs(f["heading_change_deg"].get<double>()), 2.0) << i;
    speed.push_back(f["final_speed_bl_per_s"].get<double>());
    delta.push_back(layout.value()[static_cast<size_t>(i)].speed_delta);
  }
  auto ranks = [](const std::vector<double>& v) {
    std::vector<size_t> idx(v.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
    std::vector<double> r(v.size());
    for (size_t k = 0; k < idx.size(); ++k) r[idx[k]] = static_cast<double>(k);
    return r;
  };
  const std::vector<double> rs = ranks(speed), rd = ranks(delta);
  double d2 = 0;
  for (size_t k = 0; k < rs.size(); ++k) d2 += (rs[k] - rd[k]) * (rs[k] - rd[k]);
  const double rho = 1 - 6 * d2 / (100.0 * (100.0 * 100.0 - 1));
  EXPECT_GT(rho, 0.95);
}

}  // namespace
}  // namespace fish::world

// Found by review: each of these failed before its fix.
namespace fish::world {
namespace {

TEST(Checkpoint, AChangedSwimmerFishFileChangesTheFingerprint) {
  const fs::path dir = TempDir("fp");
  fs::create_directories(dir);
  fs::copy_file(std::string(FISH_SOURCE_DIR) + "/config/fish/tu.yaml", dir / "own.yaml",
                fs::copy_options::overwrite_existing);
  std::string text = testing::Slurp(kScenarios + "tu_cruise.yaml");
  text.replace(text.find("fish: ../fish/tu.yaml"), 21,
               "fish: " + std::string(FISH_SOURCE_DIR) + "/config/fish/tu.yaml");
  text += "swimmers:\n  - {}\n  - {fish: own.yaml, position: [0, 0, 100]}\n";
  std::ofstream(dir / "two.yaml") << text;
  auto load = [&] { return config::LoadScenarioFile((dir / "two.yaml").string()).value(); };
  const std::uint64_t before = ScenarioFingerprint(load());
  std::string fish = testing::Slurp(dir / "own.yaml");
  fish.replace(fish.find("stiffness: 38"), 13, "stiffness: 5");
  std::ofstream(dir / "own.yaml") << fish;
  EXPECT_NE(ScenarioFingerprint(load()), before);
}

TEST(Checkpoint, RestoreKeepsWhereTheFishStartedAndChangesNothingWhenItDoesNotFit) {
  // A fish Reset to another pose: its figures are measured from there, after a restore too.
  config::ScenarioDef sc = Load("tu_cruise.yaml");
  World a = Make(sc);
  config::SwimmerDef turned;
  turned.heading_deg = 40;
  turned.position = sim::Vec3(5, 0, 5);
  a.fish(0).Reset(PlacedState(a.fish(0).model(), turned));
  for (int k = 0; k < 500; ++k) ASSERT_TRUE(a.Step().ok());
  World b = Make(sc);
  const WorldCheckpoint c = TakeCheckpoint(a, 0);
  ASSERT_TRUE(RestoreCheckpoint(b, c));
  EXPECT_EQ(FishSummary(a, 0), FishSummary(b, 0));
  // A snapshot whose meters are cut short is refused and leaves the fish as it was.
  WorldCheckpoint bad = c;
  bad.fish[0].meters.pop_back();
  World fresh = Make(sc);
  const std::string untouched = SerializeCheckpoint(TakeCheckpoint(fresh, 0));
  EXPECT_FALSE(RestoreCheckpoint(fresh, bad));
  EXPECT_EQ(SerializeCheckpoint(TakeCheckpoint(fresh, 0)), untouched);
  // A checkpoint of a world that has not stepped is the same text every time.
  EXPECT_EQ(SerializeCheckpoint(TakeCheckpoint(Make(sc), 0)), untouched);
}

TEST(World, NodeColumnsOfBodiesWithDifferentNodeCountsStayRectangular) {
  // A second body with one node more (tied to the head by five units).
  config::ScenarioDef sc = Load("tu_cruise.yaml", {"simulation.duration=0.1"});
  auto big = std::make_shared<sim::FishDef>(sc.fish);
  big->nodes.push_back({{2, 0, 0}, 0.1});
  for (int j = 0; j < 5; ++j) big->units.push_back({23, j, sim::UnitClass::kOther, {}, {}});
  config::SwimmerDef a, b;
  b.fish = big;
  b.position = sim::Vec3(0, 0, 100);
  sc.swimmers = {a, b};
  const fs::path dir = TempDir("nodes");
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.nodes = true;
  ASSERT_EQ(RunScenario(sc, opt).value().exit_code, 0);
  std::istringstream csv(testing::Slurp(dir / "trajectory.csv"));
  std::string line;
  std::getline(csv, line);
  const auto fields = std::count(line.begin(), line.end(), ',');
  EXPECT_NE(line.find("n23_z"), std::string::npos);
  int rows = 0;
  for (; std::getline(csv, line); ++rows)
    EXPECT_EQ(std::count(line.begin(), line.end(), ','), fields) << line.substr(0, 20);
  EXPECT_EQ(rows, 2 * 6);
}

}  // namespace
}  // namespace fish::world
