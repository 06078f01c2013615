// Writes the default fish (docs/model.md section m, sim/src/default_fish.cpp) as a MuJoCo model
// (MJCF), so that MuJoCo steps the same topology as fishsim's benchmark (tools/bench_mujoco.sh,
// issue 12): every node a point mass on three slide joints, every unit a spatial tendon between
// two sites with the unit's stiffness and damping (rest length: its length at rest), no gravity,
// no contacts, MuJoCo's own fluid drag (density and viscosity set). Muscles are not driven: the
// figure is the cost of a step of the same mass-spring system.
// Usage: fishsim_mjcf FILE.xml [DT]   (DT in s, default 0.01, the built-in swim's)

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "fish/sim/default_fish.h"
#include "fish/sim/model.h"

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::cerr << "usage: fishsim_mjcf FILE.xml [DT]\n";
    return 2;
  }
  const double dt = argc == 3 ? std::atof(argv[2]) : 0.01;
  if (!(dt > 0)) {
    std::cerr << "fishsim_mjcf: DT must be a positive number of seconds\n";
    return 2;
  }
  const auto built = fish::sim::BuildModel(fish::sim::DefaultFishDef());
  if (!built.ok()) {
    std::cerr << "fishsim_mjcf: " << built.error().message << "\n";
    return 1;
  }
  const fish::sim::FishModel& m = built.value();
  std::ofstream out(argv[1]);
  out << "<mujoco model=\"fishsim_default_fish\">\n"
      << "  <option timestep=\"" << dt << "\" integrator=\"Euler\" gravity=\"0 0 0\""
      << " density=\"1\" viscosity=\"0.001\"><flag contact=\"disable\"/></option>\n"
      << "  <worldbody>\n";
  for (int i = 0; i < m.num_nodes(); ++i) {
    const auto& p = m.rest_positions[static_cast<size_t>(i)];
    out << "    <body name=\"n" << i << "\" pos=\"" << p.x() << ' ' << p.y() << ' ' << p.z()
        << "\">";
    for (const char* axis : {"1 0 0", "0 1 0", "0 0 1"})
      out << "<joint type=\"slide\" axis=\"" << axis << "\"/>";
    out << "<geom type=\"sphere\" size=\"0.1\" mass=\"" << m.masses[static_cast<size_t>(i)]
        << "\"/><site name=\"s" << i << "\"/></body>\n";
  }
  out << "  </worldbody>\n  <tendon>\n";
  for (const fish::sim::Unit& u : m.units)
    out << "    <spatial stiffness=\"" << u.stiffness << "\" damping=\"" << u.damping
        << "\"><site site=\"s" << u.i << "\"/><site site=\"s" << u.j << "\"/></spatial>\n";
  out << "  </tendon>\n</mujoco>\n";
  out.close();
  if (!out) {
    std::cerr << "fishsim_mjcf: cannot write " << argv[1] << "\n";
    return 1;
  }
  std::printf("%s: %d nodes, %d units\n", argv[1], m.num_nodes(), m.num_units());
  return 0;
}
