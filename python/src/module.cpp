// The Python module `fishsim` (docs/python.md): run(), compare(), render(), tune(), World, and
// the exceptions.

#include "py_common.h"

PYBIND11_MODULE(fishsim, m) {
  m.doc() =
      "fishsim: the Tu & Terzopoulos swimming fish. run() runs a scenario as `fishsim run` does; "
      "compare() compares two trajectories as `fishsim compare` does; render() draws a "
      "picture as `fishsim render --png` does; tune() runs a tune file as `fishsim tune` does; "
      "World steps one or many fish from Python. See docs/python.md.";
  m.attr("__version__") = FISHSIM_VERSION;
  fishsim_py::BindErrors(m);
  fishsim_py::BindRun(m);
  fishsim_py::BindWorld(m);
  fishsim_py::BindCompare(m);
  fishsim_py::BindTune(m);
#ifdef FISHSIM_PY_RENDER
  fishsim_py::BindRender(m);
#endif
}
