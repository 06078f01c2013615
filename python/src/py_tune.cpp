// fishsim.tune: a tune file's search, as `fishsim tune` runs it, returning report.json's content
// and the tuned scenario (docs/python.md, docs/tuning.md).

#include <pybind11/stl.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "fish/config/tune_file.h"
#include "fish/tune/outputs.h"
#include "fish/tune/tuner.h"
#include "py_common.h"

namespace fishsim_py {
namespace {

namespace fs = std::filesystem;

py::dict Tune(const py::object& tune_file, const py::object& out, std::optional<int> budget,
              std::optional<std::int64_t> seed, int threads) {
  const std::string path = PathText(tune_file);
  if (budget && (*budget < 2 || *budget > 10000000))
    RaiseConfigError("tune: budget " + std::to_string(*budget) + " must be in [2, 10000000]");
  if (seed && *seed < 0) RaiseConfigError("tune: seed " + std::to_string(*seed) + " must be >= 0");
  if (threads < 0) RaiseConfigError("tune: threads must be >= 0 (0 = every core)");
  auto def = fish::config::LoadTuneFile(path);
  if (!def.ok()) RaiseConfigError(def.error().message);
  if (auto ok = fish::tune::CheckTune(def.value()); !ok.ok()) RaiseConfigError(ok.error().message);
  std::optional<std::string> dir;
  if (!out.is_none()) {
    dir = PathText(out);
    std::error_code ec;
    if (fs::exists(*dir, ec) && !fs::is_directory(*dir, ec))
      RaiseConfigError("tune: out " + *dir + ": exists and is not a folder");
    fs::create_directories(*dir, ec);
    if (ec) RaiseConfigError("tune: out " + *dir + ": cannot create the folder (" + ec.message() + ")");
  }
  fish::tune::TuneOptions options;
  options.budget = budget;
  if (seed) options.seed = static_cast<std::uint64_t>(*seed);
  options.threads = threads;
  fish::tune::TuneResult r;
  {
    py::gil_scoped_release release;
    r = fish::tune::Tune(def.value(), options);
  }
  auto tuned = fish::tune::TunedScenarioYaml(r);
  if (!tuned.ok()) RaiseConfigError(tuned.error().message);
  if (dir) {
    try {
      fish::tune::WriteTuneOutputs(r, *dir);
    } catch (const std::exception& e) {
      RaiseConfigError("tune: cannot write the output: " + std::string(e.what()));
    }
  }
  py::dict result;
  result["report"] = JsonToPython(fish::tune::TuneReport(r).dump());
  result["tuned_yaml"] = tuned.value();
  result["out"] = dir ? py::object(py::str(*dir)) : py::object(py::none());
  return result;
}

}  // namespace

void BindTune(py::module_& m) {
  m.def("tune", &Tune, py::arg("tune_file"), py::arg("out") = py::none(),
        py::arg("budget") = py::none(), py::arg("seed") = py::none(), py::arg("threads") = 0,
        "Runs a tune file's search as `fishsim tune` does (docs/tuning.md): budget (simulations, "
        ">= 2) and seed replace the file's; threads trials at once (0 = every core; the result "
        "is bit-identical whatever the count). Returns {'report': report.json's content (with "
        "its per-batch 'history'), 'tuned_yaml': the base scenario with the best values as "
        "YAML text, 'out': the folder or None}. With out=DIR also writes DIR/tuned.yaml, "
        "DIR/evaluations.csv and DIR/report.json (not convergence.png, which the CLI draws). "
        "Raises ConfigError (the CLI's exit 2) for a bad tune file or argument; a trial that "
        "diverges is penalised and counted, never raised.");
}

}  // namespace fishsim_py
