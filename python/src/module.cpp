// The Python module `fishsim` (docs/python.md): run(), compare(), World, and the exceptions.

#include "py_common.h"

PYBIND11_MODULE(fishsim, m) {
  m.doc() =
      "fishsim: the Tu & Terzopoulos swimming fish. run() runs a scenario as `fishsim run` does; "
      "compare() compares two trajectories as `fishsim compare` does; World steps one or many "
      "fish from Python. See docs/python.md.";
  m.attr("__version__") = FISHSIM_VERSION;
  fishsim_py::BindErrors(m);
  fishsim_py::BindRun(m);
  fishsim_py::BindWorld(m);
  fishsim_py::BindCompare(m);
}
