// fishsim.World: the step-level API over fish::world (docs/python.md). Node positions and
// velocities are read-only numpy views of the fish's own state (no copies; they change as the
// world steps), step(n) runs with the GIL released, and save()/restore() take and put back the
// whole running state (a checkpoint in memory).

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fish/sim/controller.h"
#include "fish/sim/fish_def.h"
#include "fish/world/checkpoint.h"
#include "fish/world/summary.h"
#include "fish/world/world.h"
#include "py_common.h"

namespace fishsim_py {
namespace {

namespace fw = fish::world;
namespace fsim = fish::sim;

/// A world and what its Python object needs besides.
struct PyWorld {
  explicit PyWorld(fw::World w) : world(std::move(w)) {}
  fw::World world;
  std::uint64_t fingerprint = 0;  // of its scenario, for its saved states
};

/// A saved running state of a world (World.save()).
struct PyWorldState {
  fw::WorldCheckpoint checkpoint;
  double time = 0.0;
  std::int64_t steps = 0;
};

// The fish a command addresses: one index, or every fish for None.
std::vector<int> Targets(const PyWorld& w, const std::optional<int>& fish) {
  std::vector<int> idx;
  if (!fish) {
    for (int i = 0; i < w.world.size(); ++i) idx.push_back(i);
    return idx;
  }
  if (*fish < 0 || *fish >= w.world.size())
    throw py::index_error("fish " + std::to_string(*fish) + " is not in this world of " +
                          std::to_string(w.world.size()) + " fish");
  idx.push_back(*fish);
  return idx;
}

int CheckedFish(const PyWorld& w, int fish) { return Targets(w, fish).front(); }

// A read-only (N, 3) float64 view of a node matrix owned by the world, kept alive by owner.
py::array NodeView(const fsim::NodeMatrix& m, const py::object& owner) {
  py::array_t<double> a(
      {static_cast<py::ssize_t>(m.rows()), py::ssize_t{3}},
      {static_cast<py::ssize_t>(3 * sizeof(double)), static_cast<py::ssize_t>(sizeof(double))},
      m.data(), owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

void Command(PyWorld& w, const std::optional<int>& fish, const fsim::ScheduleEntry& e) {
  for (int i : Targets(w, fish)) w.world.fish(i).controller().Command(e, w.world.time());
}

fsim::Side ParseSide(const std::string& direction) {
  if (direction == "left") return fsim::Side::kLeft;
  if (direction == "right") return fsim::Side::kRight;
  throw py::value_error("direction must be 'left' or 'right' (got '" + direction + "')");
}

void Step(PyWorld& w, long n) {
  if (n < 0) throw py::value_error("step(n): n must be >= 0 (got " + std::to_string(n) + ")");
  fw::WorldStepStatus st;
  {
    py::gil_scoped_release release;
    // Each fish takes its steps in a row (World::Step(steps)), in chunks that fit an int.
    constexpr long kChunk = 1L << 20;
    for (long k = 0; k < n && st.ok(); k += kChunk)
      st = w.world.Step(static_cast<int>(std::min(kChunk, n - k)));
  }
  if (!st.ok())
    RaiseSimulationError("fish " + std::to_string(st.fish) + ": " +
                         st.status.Describe(w.world.fish(st.fish).model()));
}

}  // namespace

void BindWorld(py::module_& m) {
  py::class_<PyWorldState>(m, "WorldState",
                           "A saved running state of a World (every fish's state, controller "
                           "and meters), for World.restore.")
      .def_readonly("time", &PyWorldState::time, "simulated time when saved, s")
      .def_readonly("steps", &PyWorldState::steps, "steps taken when saved");

  py::class_<PyWorld>(m, "World",
                      "Every fish of a scenario, stepped together (fish::world::World). The "
                      "fish do not interact; the results are the same bits on any thread count.")
      .def(py::init([](const py::object& scenario, const py::object& overrides) {
             const fish::config::ScenarioDef sc = LoadScenario(scenario, overrides);
             auto w = fw::World::Create(sc);
             if (!w.ok()) RaiseConfigError(w.error().message);
             auto pw = std::make_unique<PyWorld>(std::move(w).value());
             pw->fingerprint = fw::ScenarioFingerprint(sc);
             return pw;
           }),
           py::arg("scenario"), py::arg("overrides") = py::none(),
           "A world at the start of a scenario (a path or a dict, with --set-style overrides).")
      .def_property_readonly(
          "size", [](const PyWorld& w) { return w.world.size(); }, "number of fish")
      .def("__len__", [](const PyWorld& w) { return w.world.size(); })
      .def_property_readonly(
          "time", [](const PyWorld& w) { return w.world.time(); }, "simulated time, s")
      .def_property_readonly(
          "steps", [](const PyWorld& w) { return w.world.step(); }, "steps taken")
      .def_property_readonly(
          "dt", [](const PyWorld& w) { return w.world.params().dt; }, "time step, s")
      .def_property_readonly(
          "duration", [](const PyWorld& w) { return w.world.scenario().simulation.duration_s; },
          "the scenario's simulation.duration, s (step() does not stop there)")
      .def_property(
          "threads", [](const PyWorld& w) { return w.world.threads(); },
          [](PyWorld& w, int n) {
            if (n < 0) throw py::value_error("threads must be >= 0 (0 = every core)");
            w.world.SetThreads(n);
          },
          "threads step() uses (>= 1; set 0 for every core)")
      .def("step", &Step, py::arg("n") = 1,
           "Advances every fish by n steps of dt, the GIL released (Python threads may step "
           "other worlds meanwhile). Raises SimulationError, naming the fish, step, time and "
           "node or unit, when a fish's step fails (the earliest failure; of the fish failing at "
           "that step, the lowest-numbered): that fish stays at its failed step, the others "
           "take their steps to the end of the batch (n, or 2^20 at a time) or stop at their "
           "own failure. Each fish takes its steps in a row, with the same bits as n calls of "
           "step().")
      .def(
          "positions",
          [](py::object self, int fish) {
            PyWorld& w = self.cast<PyWorld&>();
            return NodeView(w.world.fish(CheckedFish(w, fish)).state().positions, self);
          },
          py::arg("fish") = 0,
          "Node positions of a fish, length units: a read-only (nodes, 3) view of its state, "
          "updated in place by step() (copy it to keep a value).")
      .def(
          "velocities",
          [](py::object self, int fish) {
            PyWorld& w = self.cast<PyWorld&>();
            return NodeView(w.world.fish(CheckedFish(w, fish)).state().velocities, self);
          },
          py::arg("fish") = 0, "Node velocities, length units / s: a read-only (nodes, 3) view.")
      .def(
          "activations",
          [](const PyWorld& w, int fish) {
            const auto& v = w.world.fish(CheckedFish(w, fish)).state().activation.values;
            return std::vector<double>(v.begin(), v.end());
          },
          py::arg("fish") = 0,
          "The six muscle activations the last step applied, [0, 1], in the order of "
          "trajectory.csv's a_ columns: front, middle, back segment, left then right.")
      .def(
          "swim",
          [](PyWorld& w, double speed, std::optional<int> fish) {
            if (!(speed >= 0.0 && speed <= 1.0))
              throw py::value_error("speed must be in [0, 1] (got " + std::to_string(speed) + ")");
            fsim::ScheduleEntry e;
            e.action = fsim::Action::kSwim;
            e.speed = speed;
            Command(w, fish, e);
          },
          py::arg("speed"), py::arg("fish") = py::none(),
          "Swims at a speed command in [0, 1] from now on (as a schedule entry would; the "
          "schedule's later entries still start at their times). fish: an index, None = all.")
      .def(
          "turn",
          [](PyWorld& w, double angle_deg, const std::string& direction, std::optional<int> fish) {
            if (!(angle_deg > 0.0 && angle_deg <= 360.0))
              throw py::value_error("angle_deg must be in (0, 360] (got " +
                                    std::to_string(angle_deg) + ")");
            fsim::ScheduleEntry e;
            e.action = fsim::Action::kTurn;
            e.angle_deg = angle_deg;
            e.direction = ParseSide(direction);
            Command(w, fish, e);
          },
          py::arg("angle_deg"), py::arg("direction") = "left", py::arg("fish") = py::none(),
          "Turns by angle_deg in (0, 360] to the 'left' or 'right' from now on.")
      .def(
          "glide",
          [](PyWorld& w, std::optional<int> fish) {
            fsim::ScheduleEntry e;
            e.action = fsim::Action::kGlide;
            Command(w, fish, e);
          },
          py::arg("fish") = py::none(), "Relaxes the muscles and coasts from now on.")
      .def(
          "set_activations",
          [](PyWorld& w, const std::optional<std::vector<double>>& values,
             std::optional<int> fish) {
            std::optional<fsim::MuscleCommand> cmd;
            if (values) {
              fsim::MuscleCommand c;
              if (values->size() != c.values.size())
                throw py::value_error("set_activations needs 6 values (got " +
                                      std::to_string(values->size()) + ")");
              for (size_t k = 0; k < c.values.size(); ++k) {
                const double a = (*values)[k];
                if (!(a >= 0.0 && a <= 1.0))
                  throw py::value_error("activation " + std::to_string(k) +
                                        " must be in [0, 1] (got " + std::to_string(a) + ")");
                c.values[k] = a;
              }
              cmd = c;
            }
            for (int i : Targets(w, fish)) w.world.fish(i).SetActivations(cmd);
          },
          py::arg("values"), py::arg("fish") = py::none(),
          "Drives the muscles directly: six activations in [0, 1] (order as activations()) "
          "applied every step from now on instead of the controller's; None gives the fish "
          "back to its controller.")
      .def(
          "save",
          [](const PyWorld& w) {
            PyWorldState s;
            s.checkpoint = fw::TakeCheckpoint(w.world, w.fingerprint);
            s.time = w.world.time();
            s.steps = w.world.step();
            return s;
          },
          "The running state now (every fish: state, controller, heading, meters).")
      .def(
          "restore",
          [](PyWorld& w, const PyWorldState& s) {
            if (s.checkpoint.fingerprint != w.fingerprint ||
                !fw::RestoreCheckpoint(w.world, s.checkpoint))
              RaiseConfigError("restore: the state was saved from a world of another scenario");
          },
          py::arg("state"),
          "Puts back a save() of a world of the same scenario: stepping on gives the same bits "
          "as if it had never left that state.")
      .def(
          "summary", [](const PyWorld& w) { return JsonToPython(fw::Summary(w.world, {}).dump()); },
          "The summary so far, as summary.json's dict (from the streaming meters).")
      .def_property_readonly(
          "state_hash",
          [](const PyWorld& w) {
            char buf[17];
            std::snprintf(buf, sizeof buf, "%016llx",
                          static_cast<unsigned long long>(fw::WorldStateHash(w.world)));
            return std::string(buf);
          },
          "FNV-1a of every fish's state, as in summary.json");
}

}  // namespace fishsim_py
