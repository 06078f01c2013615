#pragma once
// Shared by the Python module's files (docs/python.md): the exceptions and how a scenario
// argument (a path or a dict, with --set-style overrides) becomes a validated ScenarioDef.

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

#include "fish/config/scenario.h"

namespace fishsim_py {

namespace py = pybind11;

/// fishsim.ConfigError (a ValueError): bad input, with the CLI's message
/// ("FILE:LINE:COL: what is wrong"). Set by BindErrors.
extern PyObject* g_config_error;
/// fishsim.SimulationError (a RuntimeError): the simulation diverged (the CLI's exit 3).
extern PyObject* g_simulation_error;

/// Raises fishsim.ConfigError with message (a C++ exception pybind11 turns into it).
[[noreturn]] void RaiseConfigError(const std::string& message);
/// Raises fishsim.SimulationError with message.
[[noreturn]] void RaiseSimulationError(const std::string& message);

/// The overrides as "key.path=value" texts: None, a dict {"schedule.0.speed": 0.8} (values:
/// bool, int, float, str or a list, written as YAML), or a list of "k=v" strings.
std::vector<std::string> OverrideTexts(const py::object& overrides);

/// A scenario from a path (str or os.PathLike; relative paths as in the CLI) or a dict (the
/// scenario file's content; relative file names from the current folder), with the overrides
/// applied before validation. Raises ConfigError with the loader's message.
fish::config::ScenarioDef LoadScenario(const py::object& scenario, const py::object& overrides);

/// A path argument (str or os.PathLike) as text (os.fspath).
std::string PathText(const py::object& path);

/// nlohmann JSON text -> a Python object (json.loads).
py::object JsonToPython(const std::string& json_text);

/// Registers ConfigError, SimulationError and search_path().
void BindErrors(py::module_& m);
/// Registers run() and RunResult.
void BindRun(py::module_& m);
/// Registers World and WorldState.
void BindWorld(py::module_& m);
/// Registers compare().
void BindCompare(py::module_& m);
/// Registers render() (built with the program's painter: FISHSIM_PY_RENDER).
void BindRender(py::module_& m);
/// Registers tune().
void BindTune(py::module_& m);

}  // namespace fishsim_py
