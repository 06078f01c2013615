// fishsim.compare: two trajectory CSV files compared within tolerances, as `fishsim compare` and
// the golden tests do (tools/fishsim/csv_compare.h; docs/python.md).

#include <pybind11/stl.h>

#include <string>
#include <vector>

#include "fishsim/csv_compare.h"
#include "py_common.h"

namespace fishsim_py {
namespace {

py::dict Compare(const py::object& expected, const py::object& actual, double rtol, double atol,
                 const std::vector<std::string>& columns, bool ignore_extra) {
  if (!(rtol >= 0) || !(atol >= 0)) RaiseConfigError("compare: rtol and atol must be >= 0");
  const std::string e = PathText(expected), a = PathText(actual);
  fishsim::CompareResult r;
  {
    py::gil_scoped_release release;
    r = fishsim::CompareCsv(e, a, fishsim::CompareTolerance{rtol, atol}, columns,
                            ignore_extra ? fishsim::ExtraColumns::kIgnore
                                         : fishsim::ExtraColumns::kError);
  }
  // Files that cannot be compared are bad input, as the CLI's exit 2.
  if (r.status == 2) RaiseConfigError(r.message);
  py::dict per_column;
  for (const fishsim::ColumnError& c : r.columns) {
    py::dict d;
    d["max_error"] = c.max_error;
    d["at_time"] = c.at_time;
    d["mismatches"] = c.mismatches;
    per_column[py::str(c.column)] = d;
  }
  py::dict out;
  out["agree"] = r.status == 0;
  out["message"] = r.message;
  out["rows"] = r.rows;
  out["columns"] = per_column;
  return out;
}

}  // namespace

void BindCompare(py::module_& m) {
  m.def("compare", &Compare, py::arg("expected"), py::arg("actual"), py::arg("rtol") = 1e-7,
        py::arg("atol") = 1e-9, py::arg("columns") = std::vector<std::string>{},
        py::arg("ignore_extra") = false,
        "Compares two trajectory CSV files as `fishsim compare` does: a cell agrees when "
        "|actual - expected| <= atol + rtol * |expected| (atol in the column's units); text "
        "columns must match exactly. columns: the columns to compare (empty: all of expected's); "
        "ignore_extra: columns of actual that expected lacks are not compared (otherwise the "
        "headers must be equal). Returns {'agree': bool, 'message': the first divergence or '', "
        "'rows': int, 'columns': {name: {'max_error', 'at_time', 'mismatches'}}}. Raises "
        "ConfigError (the CLI's exit 2) for files that cannot be compared.");
}

}  // namespace fishsim_py
