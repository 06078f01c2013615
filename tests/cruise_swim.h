#pragma once
// The short cruise from rest that the implicit midpoint's and the Rosenbrock-W method's accuracy
// tests share: cruise.yaml's fish and water (with the laminar friction law, as the accuracy
// figures of docs/results.md were measured), a 2 Hz sine drive, the state where it ends.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "fish/config/scenario.h"
#include "fish/sim/metrics.h"
#include "fish/sim/sine_drive.h"
#include "fish/sim/step.h"

namespace fish::sim {
namespace {

// cruise.yaml's fish (tu_25cm.yaml) in Taylor's water with cruise.yaml's coefficients but the
// default, laminar friction law (cruise.yaml's is turbulent), fins on and held at 0: the
// accuracy figures of docs/results.md (the implicit midpoint's second order) were measured so.
inline FishModel CruiseFish() {
  auto def = config::LoadFishFile(std::string(FISH_SOURCE_DIR) + "/config/fish/tu_25cm.yaml");
  EXPECT_TRUE(def.ok()) << (def.ok() ? "" : def.error().message);
  auto m = BuildModel(def.value());
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.value();
}

inline StepParams CruiseParams(Integrator integrator, double dt) {
  StepParams p;
  p.dt = dt;
  p.integrator = integrator;
  p.water.model = WaterModel::kTaylor;
  p.water.viscosity = 0;
  p.water.density = 1000;
  p.water.added_mass_beta = 1;
  p.water.taylor.crossflow_drag = 1.2;
  p.water.taylor.friction_factor = 2;
  p.fins.enabled = true;
  p.fins.coefficient = 940;
  return p;
}

// Where a short cruise ends: the centre of mass and every node at `seconds`.
struct SwimEnd {
  FishState state;
  Vec3 com = Vec3::Zero();
  std::string failure;
};

inline SwimEnd Swim(const FishModel& m, const StepParams& p, double seconds) {
  SineDrive d;
  d.frequency_hz = 2.0;
  d.depth = 0.95;
  d.phase_lag_rad = 50.0 * M_PI / 180.0;
  d.ramp_s = 0.5;
  d.front_depth = 0.3;
  Workspace ws(m);
  SwimEnd end{RestState(m), Vec3::Zero(), ""};
  const long steps = std::lround(seconds / p.dt);
  for (long k = 0; k < steps; ++k) {
    const double at = end.state.time + CommandSampleFraction(p.integrator) * p.dt;
    const StepStatus st = Step(m, p, SineDriveCommand(d, at), end.state, ws);
    if (!st.ok()) {
      end.failure = st.Describe(m);
      break;
    }
  }
  end.com = CenterOfMass(m, end.state);
  return end;
}

}  // namespace
}  // namespace fish::sim
