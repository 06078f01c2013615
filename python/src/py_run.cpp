// fishsim.run: a scenario run to its end, as `fishsim run` does, returning the summary and the
// trajectory as Python objects (docs/python.md).

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <charconv>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "fish/world/run.h"
#include "py_common.h"

namespace fishsim_py {
namespace {

namespace fs = std::filesystem;

// A fresh private folder for a run with no out (removed after its files are read).
fs::path MakeTempFolder() {
  std::string templ = (fs::temp_directory_path() / "fishsim-run-XXXXXX").string();
  if (!mkdtemp(templ.data())) throw std::runtime_error("cannot make a temporary folder");
  return fs::path(templ);
}

// Splits one CSV line at commas (trajectory.csv has no quoted fields).
std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> cells;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) return cells;
    start = comma + 1;
  }
}

// trajectory.csv as {column: numpy array}: float64 for numeric columns, int64 for `fish`, str
// for `action`.
py::dict ReadTrajectory(const fs::path& csv) {
  py::dict out;
  std::ifstream in(csv);
  if (!in) return out;
  std::string line;
  if (!std::getline(in, line)) return out;
  const std::vector<std::string> names = SplitCsv(line);
  std::vector<std::vector<std::string>> cells(names.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::vector<std::string> row = SplitCsv(line);
    if (row.size() != names.size())
      throw std::runtime_error(csv.string() + ": a row has " + std::to_string(row.size()) +
                               " cells, the header " + std::to_string(names.size()));
    for (size_t c = 0; c < row.size(); ++c) cells[c].push_back(row[c]);
  }
  for (size_t c = 0; c < names.size(); ++c) {
    const std::vector<std::string>& col = cells[c];
    std::vector<double> values(col.size());
    bool numeric = true;
    for (size_t r = 0; r < col.size() && numeric; ++r) {
      const char* b = col[r].data();
      const char* e = b + col[r].size();
      const auto res = std::from_chars(b, e, values[r]);
      numeric = res.ec == std::errc() && res.ptr == e;
    }
    if (!numeric) {
      out[py::str(names[c])] = py::array(py::cast(col));
    } else if (names[c] == "fish") {
      py::array_t<std::int64_t> a(static_cast<py::ssize_t>(col.size()));
      auto w = a.mutable_unchecked<1>();
      for (size_t r = 0; r < col.size(); ++r)
        w(static_cast<py::ssize_t>(r)) = static_cast<std::int64_t>(values[r]);
      out[py::str(names[c])] = a;
    } else {
      py::array_t<double> a(static_cast<py::ssize_t>(values.size()), values.data());
      out[py::str(names[c])] = a;
    }
  }
  return out;
}

/// The result of fishsim.run.
struct RunResult {
  py::dict summary;                ///< summary.json's content.
  py::dict trajectory;             ///< trajectory.csv by column (empty when not written).
  int exit_code = 0;               ///< As the CLI's: 0 complete, 3 diverged.
  std::optional<std::string> out;  ///< The output folder, or None when nothing was kept.
};

RunResult Run(const py::object& scenario, const py::object& overrides, const py::object& out,
              int threads) {
  const fish::config::ScenarioDef sc = LoadScenario(scenario, overrides);
  fish::world::RunOptions options;
  options.threads = threads;
  const bool keep = !out.is_none();
  const fs::path folder =
      keep ? fs::path(PathText(out)) : MakeTempFolder();
  options.out_dir = folder.string();
  struct Cleanup {
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      if (!dir.empty()) fs::remove_all(dir, ec);
    }
  } cleanup{keep ? fs::path() : folder};

  fish::sim::Result<fish::world::RunOutcome> outcome = fish::sim::Error{""};
  {
    py::gil_scoped_release release;
    outcome = fish::world::RunScenario(sc, options);
  }
  if (!outcome.ok()) RaiseConfigError(outcome.error().message);
  RunResult r;
  r.summary = JsonToPython(outcome.value().summary.dump()).cast<py::dict>();
  r.trajectory = ReadTrajectory(folder / "trajectory.csv");
  r.exit_code = outcome.value().exit_code;
  if (keep) r.out = folder.string();
  return r;
}

}  // namespace

void BindRun(py::module_& m) {
  py::class_<RunResult>(m, "RunResult", "What fishsim.run produced.")
      .def_readonly("summary", &RunResult::summary,
                    "summary.json as a dict (keys as in docs/cli.md, Outputs)")
      .def_readonly("trajectory", &RunResult::trajectory,
                    "trajectory.csv as {column name: numpy array} (float64; `fish` int64, "
                    "`action` str); empty when the scenario writes no trajectory")
      .def_readonly("exit_code", &RunResult::exit_code,
                    "0 complete, 3 the simulation diverged (summary['failure'] says where)")
      .def_readonly("out", &RunResult::out, "the output folder, or None")
      .def_property_readonly("complete", [](const RunResult& r) { return r.summary["complete"]; })
      .def("__repr__", [](const RunResult& r) {
        return "<fishsim.RunResult exit_code=" + std::to_string(r.exit_code) + ", " +
               std::to_string(r.trajectory.size()) + " columns>";
      });
  m.def("run", &Run, py::arg("scenario"), py::arg("overrides") = py::none(),
        py::arg("out") = py::none(), py::arg("threads") = 1,
        "Runs a scenario to its end as `fishsim run` does. scenario: a path or a dict of the "
        "scenario file's keys; overrides: {'schedule.0.speed': 0.8} (the CLI's --set); out: a "
        "folder for trajectory.csv and summary.json (None: a temporary one, removed); threads: "
        ">= 1, or 0 for every core (same results). Raises ConfigError on bad input. The GIL is "
        "released while it runs.");
}

}  // namespace fishsim_py
