// fishsim.ConfigError, fishsim.SimulationError, and the scenario argument of run() and World.

#include <pybind11/stl.h>

#include "fish/config/search_path.h"
#include "py_common.h"

namespace fishsim_py {

PyObject* g_config_error = nullptr;
PyObject* g_simulation_error = nullptr;

namespace {

// C++ carriers of the two Python exceptions (translated in BindErrors).
struct ConfigException {
  std::string message;
};
struct SimulationException {
  std::string message;
};

// One override value as YAML text: Python's bool as true/false, numbers by repr (which reads
// back exactly), anything else (a str, a list) as JSON, which is YAML: a str is a quoted YAML
// string, so "20" where a number belongs is refused as in a file, and "tu" is the word tu.
std::string ValueText(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::int_>(v) || py::isinstance<py::float_>(v)) return py::repr(v);
  return py::module_::import("json").attr("dumps")(v).cast<std::string>();
}

}  // namespace

void RaiseConfigError(const std::string& message) { throw ConfigException{message}; }
void RaiseSimulationError(const std::string& message) { throw SimulationException{message}; }

std::vector<std::string> OverrideTexts(const py::object& overrides) {
  std::vector<std::string> texts;
  if (overrides.is_none()) return texts;
  if (py::isinstance<py::dict>(overrides)) {
    for (const auto& [k, v] : overrides.cast<py::dict>())
      texts.push_back(py::str(k).cast<std::string>() + "=" + ValueText(v));
    return texts;
  }
  if (py::isinstance<py::str>(overrides))
    throw py::type_error("overrides must be a dict or a list of 'key=value' strings, not a str");
  for (const auto& item : overrides) texts.push_back(py::str(item).cast<std::string>());
  return texts;
}

fish::config::ScenarioDef LoadScenario(const py::object& scenario, const py::object& overrides) {
  const std::vector<std::string> sets = OverrideTexts(overrides);
  if (py::isinstance<py::dict>(scenario)) {
    // One key per line, so that the messages' line numbers point into this text.
    const std::string text = py::module_::import("json")
                                 .attr("dumps")(scenario, py::arg("indent") = 1)
                                 .cast<std::string>();
    auto sc = fish::config::LoadScenarioText(text, "<dict>", sets);
    if (!sc.ok()) RaiseConfigError(sc.error().message);
    return std::move(sc).value();
  }
  auto sc = fish::config::LoadScenarioFile(PathText(scenario), sets);
  if (!sc.ok()) RaiseConfigError(sc.error().message);
  return std::move(sc).value();
}

std::string PathText(const py::object& path) {
  return py::module_::import("os").attr("fspath")(path).cast<std::string>();
}

py::object JsonToPython(const std::string& json_text) {
  return py::module_::import("json").attr("loads")(json_text);
}

void BindErrors(py::module_& m) {
  g_config_error = PyErr_NewExceptionWithDoc(
      "fishsim.ConfigError",
      "Bad input: a scenario or fish file, an override or an argument; the message is the "
      "command line's (FILE:LINE:COL: what is wrong).",
      PyExc_ValueError, nullptr);
  g_simulation_error = PyErr_NewExceptionWithDoc(
      "fishsim.SimulationError",
      "The simulation diverged: the step, time and node or unit that failed.", PyExc_RuntimeError,
      nullptr);
  m.attr("ConfigError") = py::handle(g_config_error);
  m.attr("SimulationError") = py::handle(g_simulation_error);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigException& e) {
      PyErr_SetString(g_config_error, e.message.c_str());
    } catch (const SimulationException& e) {
      PyErr_SetString(g_simulation_error, e.message.c_str());
    }
  });
  m.def("search_path", &fish::config::SearchPath,
        "The folders where relative fish and scenario file names are looked for after the "
        "naming file's own folder: FISHSIM_PATH, then the installed share/fishsim, then the "
        "source tree's config/ (docs/install.md).");
}

}  // namespace fishsim_py
