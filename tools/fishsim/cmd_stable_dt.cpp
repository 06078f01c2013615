// fishsim stable-dt: the largest time step at which the built-in swim runs without a failure.

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <vector>

#include "fish/sim/default_fish.h"
#include "fishsim/cli_options.h"
#include "fishsim/commands.h"
#include "fishsim/demo_swim.h"

namespace fishsim {
namespace {

struct Search {
  double largest_stable = 0;    // s; 0 if even dt_min failed
  double smallest_failing = 0;  // s; 0 if nothing up to dt_max failed
  std::string failure;          // how the smallest failing dt failed
  int runs = 0;
};

// Geometric scan upward from dt_min by `growth`, then bisection between the last stable and the
// first failing dt until they are within rel_tol of each other.
Search FindStableDt(const fish::sim::FishModel& model, fish::sim::StepParams params,
                    const fish::sim::SineDrive& drive, double duration, double dt_min,
                    double dt_max, double growth, double rel_tol) {
  Search s;
  auto stable = [&](double dt) {
    params.dt = dt;
    ++s.runs;
    const SwimSummary r = RunDemoSwim(model, params, drive, duration);
    if (!r.complete) s.failure = r.failure;
    return r.complete;
  };
  double lo = 0, hi = 0;
  for (double dt = dt_min; dt <= dt_max * (1 + 1e-12); dt *= growth) {
    if (!stable(dt)) {
      hi = dt;
      break;
    }
    lo = dt;
  }
  if (hi == 0) {
    s.largest_stable = lo;
    return s;
  }
  std::string hi_failure = s.failure;
  if (lo == 0) {
    s.smallest_failing = hi;
    s.failure = hi_failure;
    return s;
  }
  while (hi - lo > rel_tol * lo) {
    const double mid = std::sqrt(lo * hi);
    if (stable(mid)) {
      lo = mid;
    } else {
      hi = mid;
      hi_failure = s.failure;
    }
  }
  s.largest_stable = lo;
  s.smallest_failing = hi;
  s.failure = hi_failure;
  return s;
}

// The options' storage, owned by the callback (which the app keeps until it is destroyed).
struct StableDtArgs {
  RunOptions run;
  double duration = 30.0;
  double dt_min = 0.001;
  double dt_max = 2.0;
  double growth = 1.25;
  double rel_tol = 0.01;
  std::vector<std::string> integrators = fish::sim::IntegratorNames();
};

}  // namespace

void RegisterStableDt(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "stable-dt",
      "measure the largest stable time step of each integrator: the built-in swim (see 'swim')\n"
      "is run for --duration at time steps growing from --dt-min by --growth until one fails,\n"
      "then bisected to --rel-tol. Prints JSON, one entry per integrator.");
  auto a = std::make_shared<StableDtArgs>();
  AddRunOptions(cmd, a->run, /*with_integrator=*/false, /*with_dt=*/false);
  cmd->add_option("--integrators", a->integrators, "integrators to measure (comma-separated)")
      ->delimiter(',')
      ->check(CLI::IsMember(fish::sim::IntegratorNames()))
      ->capture_default_str();
  cmd->add_option("--duration", a->duration, "simulated time of each trial, s")
      ->check(Positive())
      ->check(AtMost(kMaxDurationS))
      ->capture_default_str();
  cmd->add_option("--dt-min", a->dt_min, "first dt tried, s")
      ->check(Positive())
      ->capture_default_str();
  cmd->add_option("--dt-max", a->dt_max, "largest dt tried, s")
      ->check(Positive())
      ->capture_default_str();
  cmd->add_option("--growth", a->growth, "factor between scanned dts")
      ->check(CLI::Range(1.01, 10.0))
      ->capture_default_str();
  cmd->add_option("--rel-tol", a->rel_tol, "relative width of the final bracket")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  cmd->callback([a, exit_code] {
    RunOptions& o = a->run;
    auto model = LoadRunFish(o);
    if (!model) {
      *exit_code = kExitBadInput;
      return;
    }
    o.Resolve();
    nlohmann::ordered_json out;
    out["duration_s"] = a->duration;
    out["water_viscosity"] = o.params.water.viscosity;
    out["drive"] = {{"frequency_hz", o.drive.frequency_hz},
                    {"depth", o.drive.depth},
                    {"phase_lag_deg", o.phase_lag_deg}};
    for (const std::string& name : a->integrators) {
      fish::sim::StepParams p = o.params;
      p.integrator = *fish::sim::ParseIntegrator(name);
      std::fprintf(stderr, "stable-dt: %s ...\n", name.c_str());
      const Search s = FindStableDt(*model, p, o.drive, a->duration, a->dt_min, a->dt_max,
                                    a->growth, a->rel_tol);
      nlohmann::ordered_json e;
      e["largest_stable_dt_s"] = s.largest_stable;
      e["smallest_failing_dt_s"] = s.smallest_failing;
      e["failure"] = s.failure;
      e["trials"] = s.runs;
      out[name] = e;
    }
    std::cout << out.dump(2) << "\n";
    *exit_code = kExitOk;
  });
}

}  // namespace fishsim
