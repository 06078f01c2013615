#pragma once
// Comparing two trajectory CSV files within tolerances (fishsim compare and the golden tests).

#include <string>
#include <vector>

namespace fishsim {

/// Tolerances: a value agrees when |actual - expected| <= atol + rtol * |expected|.
struct CompareTolerance {
  double rtol = 1e-7;  ///< Relative tolerance.
  double atol = 1e-9;  ///< Absolute tolerance, in the column's units.
};

/// The largest error found in one column.
struct ColumnError {
  std::string column;
  double max_error = 0;  ///< Largest |actual - expected| (0 for text columns).
  double at_time = 0;    ///< Value of the first column (t) where it occurred.
  long mismatches = 0;   ///< Cells outside the tolerance.
};

/// The outcome of a comparison.
struct CompareResult {
  int status = 0;  ///< 0 agree, 1 differ, 2 cannot be compared.
  std::string
      message;  ///< For status 2: what is wrong with which file; for 1: the first divergence.
  std::vector<ColumnError> columns;  ///< Per compared column (status 0 or 1).
  long rows = 0;                     ///< Data rows compared.
};

/// What to do with columns of the actual file that the expected one does not have.
enum class ExtraColumns {
  kError,   ///< The headers must be equal (same columns, same order).
  kIgnore,  ///< Columns are matched by name; the actual file's extra columns are not compared.
};

/// Compares two CSV files with a header row, column by column (matched by name). columns: the
/// columns to compare (empty = all of the expected file's). Cells that parse as numbers are
/// compared with the tolerance; a column that is text in every row of both files (e.g.
/// `action`) must match exactly. Files that cannot be read, differ in row count, have ragged
/// rows or mix text into a numeric column give status 2, as do headers that differ (kError) or
/// an expected column missing from the actual file (kIgnore).
CompareResult CompareCsv(const std::string& expected_path, const std::string& actual_path,
                         const CompareTolerance& tolerance, const std::vector<std::string>& columns,
                         ExtraColumns extra = ExtraColumns::kError);

}  // namespace fishsim
