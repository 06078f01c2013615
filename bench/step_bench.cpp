// Steps per second for one fish, each integrator, with water and muscles active.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "alternating.h"
#include "dense_tu_peer.h"
#include "fish/config/scenario.h"
#include "fish/sim/default_fish.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/step.h"
#include "fish/sim/unit_force.h"
#include "fish/sim/water_force.h"
#include "semi_implicit.h"

namespace {

using namespace fish::sim;

// Back to the swimming start every kRestartSteps steps (100 s at dt 0.01): the loops measure a
// step of a swimming fish, not thousands of seconds of one trajectory. (The uncalibrated
// lighthill model at this dt on the unscaled fish is not stable over such spans: one rounding of
// its system collapsed the body after 364 s.)
constexpr int kRestartSteps = 10000;

// One fish swimming with the default fish, water and muscles active (all three segments).
struct Swimmer {
  FishModel model = BuildModel(DefaultFishDef()).value();
  StepParams params;
  SineDrive drive;
  Workspace ws{model};
  FishState state = RestState(model);
  FishState start;
  int steps = 0;
  Swimmer(Integrator integrator, WaterModel water,
          AddedMassSolver solver = AddedMassSolver::kWoodbury) {
    params.integrator = integrator;
    params.added_mass_solver = solver;
    params.water.viscosity = 1.0;
    params.water.model = water;
    drive.front_depth = 0.3;
    Start(1000);
  }
  // cruise.yaml's fish (tu_25cm.yaml), water and fins (held at 0) and a 2 Hz swim
  // (implicit_midpoint_test's), at time step dt_s.
  Swimmer(const fish::config::ScenarioDef& cruise, Integrator integrator, double dt_s)
      : model(BuildModel(cruise.fish).value()) {
    params.dt = dt_s;
    params.integrator = integrator;
    params.water = cruise.water;
    params.fins = cruise.fins;
    drive.frequency_hz = 2.0;
    drive.depth = 0.95;
    drive.phase_lag_rad = 50.0 * M_PI / 180.0;
    drive.ramp_s = 0.5;
    drive.front_depth = 0.3;
    Start(static_cast<int>(std::lround(2.0 / dt_s)));  // 2 s: up to speed
  }
  // Start from a swimming, deformed body, not the rest pose.
  void Start(int warm_steps) {
    for (int k = 0; k < warm_steps; ++k)
      Step(model, params, SineDriveCommand(drive, state.time), state, ws);
    start = state;
  }
  // One step; false (and the state back at the start) if it failed, which is never expected.
  bool Advance() {
    if (++steps == kRestartSteps) {
      steps = 0;
      state = start;
    }
    const StepStatus st = Step(model, params, SineDriveCommand(drive, state.time), state, ws);
    benchmark::DoNotOptimize(state.positions.data());
    if (st.ok()) return true;
    state = start;
    return false;
  }
};

void BM_Step(benchmark::State& bench, Integrator integrator, WaterModel water,
             AddedMassSolver solver = AddedMassSolver::kWoodbury) {
  Swimmer fish(integrator, water, solver);
  for (auto _ : bench) {
    if (!fish.Advance()) {
      bench.SkipWithError("a step failed");
      break;
    }
  }
  bench.SetItemsProcessed(bench.iterations());
  bench.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(bench.iterations()), benchmark::Counter::kIsRate);
}

// The lighthill step's cost over the tu step's (issue 6: at most 2x), both semi-implicit, in
// alternating blocks of 2000 steps of each, so that both see the same machine load; the
// counters are the median over the blocks of the ratio and of each step's time (ns).
void BM_LighthillOverTu(benchmark::State& bench) {
  Swimmer tu(Integrator::kSemiImplicit, WaterModel::kTu);
  Swimmer lighthill(Integrator::kSemiImplicit, WaterModel::kLighthill);
  bool failed = false;
  fish::bench::PairedTimes t;
  for (auto _ : bench)
    t = fish::bench::TimeAlternating(
        2000, 151, [&] { failed |= !tu.Advance(); }, [&] { failed |= !lighthill.Advance(); });
  if (failed) bench.SkipWithError("a step failed");
  bench.counters["ratio"] = t.ratio;
  bench.counters["tu_ns"] = t.a_ns;
  bench.counters["lighthill_ns"] = t.b_ns;
}

// fishsim's Tu step (semi-implicit, Tu's water, muscles on) against the straightforward peer's
// (bench/dense_tu_peer.h: dense LDL^T, per-node drag) on the same body at the same dt (0.01 s,
// the built-in swim's), in 151 alternating pairs of 2000-step blocks: the counters are the
// median of the peer's time over fishsim's (issue 12's target: at least 3) and each one's ns
// per step. Both restart every kRestartSteps steps (fishsim's swimmer from its swimming state,
// the peer from rest; the peer drives its muscles at full depth with no ramp): their costs do
// not depend on the state.
void BM_PeerOverFishsim(benchmark::State& bench) {
  Swimmer fishsim(Integrator::kSemiImplicit, WaterModel::kTu);
  const fish::bench::DenseTuPeer rest(fishsim.model, fishsim.params.dt);
  fish::bench::DenseTuPeer peer = rest;
  int peer_steps = 0;
  bool failed = false;
  fish::bench::PairedTimes t;
  for (auto _ : bench)
    t = fish::bench::TimeAlternating(
        2000, 151, [&] { failed |= !fishsim.Advance(); },
        [&] {
          if (++peer_steps == kRestartSteps) peer = rest, peer_steps = 0;
          peer.Step();
          benchmark::DoNotOptimize(peer);
        });
  if (failed || !std::isfinite(peer.nose_x())) bench.SkipWithError("a step failed");
  bench.counters["ratio"] = t.ratio;
  bench.counters["fishsim_ns"] = t.a_ns;
  bench.counters["peer_ns"] = t.b_ns;
}

// cruise.yaml as loaded (its fish, water and fins), once.
const fish::config::ScenarioDef& CruiseScenario() {
  static const fish::config::ScenarioDef sc =
      fish::config::LoadScenarioFile(std::string(FISH_SOURCE_DIR) + "/config/scenarios/cruise.yaml")
          .value();
  return sc;
}

// One step of cruise.yaml's fish swimming at 2 Hz (Swimmer's cruise constructor).
void BM_CruiseStep(benchmark::State& bench, Integrator integrator, double dt_s) {
  Swimmer fish(CruiseScenario(), integrator, dt_s);
  for (auto _ : bench) {
    if (!fish.Advance()) {
      bench.SkipWithError("a step failed");
      break;
    }
  }
  bench.SetItemsProcessed(bench.iterations());
}

// One scheme's cruise step over another's (issue 12), on cruise.yaml's fish, water and a 2 Hz
// swim, in alternating blocks of steps of each as in BM_LighthillOverTu (2000 steps, 101
// pairs); counters: the medians over the blocks of the ratio b / a and of each step's time (ns,
// `a_ns` and `b_ns` under the given names), and b's real-time factor (simulated s per wall s)
// from its median.
void CruiseStepOver(benchmark::State& bench, Integrator a_integrator, double a_dt,
                    Integrator b_integrator, double b_dt, const char* a_name, const char* b_name) {
  Swimmer a(CruiseScenario(), a_integrator, a_dt);
  Swimmer b(CruiseScenario(), b_integrator, b_dt);
  bool failed = false;
  fish::bench::PairedTimes t;
  for (auto _ : bench)
    t = fish::bench::TimeAlternating(
        2000, 101, [&] { failed |= !a.Advance(); }, [&] { failed |= !b.Advance(); });
  if (failed) bench.SkipWithError("a step failed");
  bench.counters["ratio"] = t.ratio;
  bench.counters[std::string(a_name) + "_ns"] = t.a_ns;
  bench.counters[std::string(b_name) + "_ns"] = t.b_ns;
  bench.counters[std::string(b_name) + "_realtime"] = b_dt / (1e-9 * t.b_ns);
}

// The implicit midpoint's step at dt 4 ms over Tu's scheme's at its old 0.5 ms.
void BM_MidpointOverTu(benchmark::State& bench) {
  CruiseStepOver(bench, Integrator::kSemiImplicit, 0.0005, Integrator::kImplicitMidpoint, 0.004,
                 "tu", "midpoint");
}

// The Rosenbrock-W method's step at its shipped 8 ms over the implicit midpoint's at 4 ms.
void BM_RosenbrockWOverMidpoint(benchmark::State& bench) {
  CruiseStepOver(bench, Integrator::kImplicitMidpoint, 0.004, Integrator::kRosenbrockW, 0.008,
                 "midpoint", "rosenbrock_w");
}

// Stage costs, on the same swimming state, to see where a step's time goes.
struct Swimming {
  FishModel model = BuildModel(DefaultFishDef()).value();
  StepParams params;
  Workspace ws{model};
  FishState state = RestState(model);
  Swimming() {
    SineDrive drive;
    drive.front_depth = 0.3;
    for (int k = 0; k < 1000; ++k)
      Step(model, params, SineDriveCommand(drive, state.time), state, ws);
  }
};

void BM_StageUnitForces(benchmark::State& bench) {
  Swimming s;
  for (auto _ : bench) {
    ComputeUnitForces(s.model, s.state.positions, s.state.velocities, s.ws.rest_lengths,
                      s.ws.stiffness, s.ws.unit_force);
    benchmark::DoNotOptimize(s.ws.unit_force.data());
  }
}

// The unit-force kernel (four units to an AVX2 register where the processor has it) over its
// scalar reference, in alternating blocks (2000 calls, 101 pairs): the median ratio of the
// reference's time over the kernel's.
void BM_UnitForcesOverReference(benchmark::State& bench) {
  Swimming s;
  std::vector<double> stiffness = s.ws.stiffness;
  NodeMatrix force = s.ws.unit_force;
  fish::bench::PairedTimes t;
  for (auto _ : bench)
    t = fish::bench::TimeAlternating(
        2000, 101,
        [&] {
          ComputeUnitForces(s.model, s.state.positions, s.state.velocities, s.ws.rest_lengths,
                            s.ws.stiffness, s.ws.unit_force);
          benchmark::DoNotOptimize(s.ws.unit_force.data());
        },
        [&] {
          ComputeUnitForcesReference(s.model, s.state.positions, s.state.velocities,
                                     s.ws.rest_lengths, stiffness, force);
          benchmark::DoNotOptimize(force.data());
        });
  bench.counters["ratio"] = t.ratio;
  bench.counters["kernel_ns"] = t.a_ns;
  bench.counters["reference_ns"] = t.b_ns;
}

void BM_StageWaterForces(benchmark::State& bench) {
  Swimming s;
  for (auto _ : bench) {
    ComputeWaterForces(s.model, s.state.positions, s.state.velocities, s.params.water,
                       s.ws.water_force);
    benchmark::DoNotOptimize(s.ws.water_force.data());
  }
}

// Tu's factorisation and solve of the swimming fish's system, as the step does them
// (fused = BandLdlt::FactorSolve, the forward substitution inside the factorisation) or as
// Factor then Solve. The system is assembled once at the swimming state by the step's own
// assembly (AssembleSemiImplicit), and both are restored every iteration (solved in place again
// and again, b would decay to subnormals and zeros, which time differently; the workspace's band
// after a step holds its factor, not the matrix).
void StageFactorSolve(benchmark::State& bench, bool fused) {
  Swimming s;
  const FishModel& m = s.model;
  ComputeUnitForces(m, s.state.positions, s.state.velocities, s.ws.rest_lengths, s.ws.stiffness,
                    s.ws.unit_force);
  ComputeWaterForces(m, s.state.positions, s.state.velocities, s.params.water, s.ws.water_force);
  AssembleSemiImplicit(m, s.params.dt, s.state, s.ws);
  BandLdlt& system = s.ws.system;
  const NodeMatrix b = s.ws.next_velocities;
  const std::vector<double> band(system.band(),
                                 system.band() + m.num_nodes() * (m.half_bandwidth + 1));
  NodeMatrix rhs = b;
  if (system.FactorSolve(rhs) != -1) bench.SkipWithError("the system is not positive definite");
  for (auto _ : bench) {
    std::copy(band.begin(), band.end(), system.band());
    rhs = b;
    if (fused) {
      benchmark::DoNotOptimize(system.FactorSolve(rhs));
    } else {
      benchmark::DoNotOptimize(system.Factor());
      system.Solve(rhs);
    }
    benchmark::DoNotOptimize(rhs.data());
  }
}
void BM_StageFactorSolve(benchmark::State& bench) { StageFactorSolve(bench, true); }
void BM_StageFactorThenSolve(benchmark::State& bench) { StageFactorSolve(bench, false); }

BENCHMARK(BM_StageUnitForces);
BENCHMARK(BM_UnitForcesOverReference)->Iterations(1);
BENCHMARK(BM_StageWaterForces);
BENCHMARK(BM_StageFactorSolve);
BENCHMARK(BM_StageFactorThenSolve);
BENCHMARK_CAPTURE(BM_Step, semi_implicit, Integrator::kSemiImplicit, WaterModel::kTu);
BENCHMARK_CAPTURE(BM_Step, symplectic, Integrator::kSymplectic, WaterModel::kTu);
BENCHMARK_CAPTURE(BM_Step, semi_implicit_lighthill, Integrator::kSemiImplicit,
                  WaterModel::kLighthill);
BENCHMARK_CAPTURE(BM_Step, symplectic_lighthill, Integrator::kSymplectic, WaterModel::kLighthill);
BENCHMARK_CAPTURE(BM_Step, semi_implicit_lighthill_block_band, Integrator::kSemiImplicit,
                  WaterModel::kLighthill, AddedMassSolver::kBlockBand);
BENCHMARK(BM_LighthillOverTu)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PeerOverFishsim)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_CruiseStep, semi_implicit_0_5ms, Integrator::kSemiImplicit, 0.0005);
BENCHMARK_CAPTURE(BM_CruiseStep, implicit_midpoint_4ms, Integrator::kImplicitMidpoint, 0.004);
BENCHMARK_CAPTURE(BM_CruiseStep, rosenbrock_w_8ms, Integrator::kRosenbrockW, 0.008);
BENCHMARK(BM_MidpointOverTu)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RosenbrockWOverMidpoint)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
