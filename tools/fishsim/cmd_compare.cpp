// fishsim compare: do two trajectories agree within tolerances?

#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "fishsim/cli_options.h"
#include "fishsim/commands.h"
#include "fishsim/csv_compare.h"

namespace fishsim {
namespace {

// The options' storage, owned by the callback (which the app keeps until it is destroyed).
struct CompareArgs {
  std::string expected;
  std::string actual;
  CompareTolerance tol;
  std::vector<std::string> columns;
  bool ignore_extra = false;
};

}  // namespace

void RegisterCompare(CLI::App& app, int* exit_code) {
  auto* cmd = app.add_subcommand(
      "compare",
      "compare two trajectory CSV files cell by cell: a value agrees when\n"
      "|actual - expected| <= atol + rtol |expected|; text columns (action) must match exactly.\n"
      "Exit 0 all agree, 1 some differ (the first divergence and the largest error per column\n"
      "are printed), 2 the files cannot be compared (unreadable, malformed, different headers or\n"
      "row counts, non-numeric cells). With --ignore-extra-columns, columns are matched by name\n"
      "and ACTUAL's columns that EXPECTED lacks are not compared (a newer trajectory against an\n"
      "older golden).");
  auto a = std::make_shared<CompareArgs>();
  cmd->add_option("EXPECTED", a->expected, "the reference trajectory.csv")->required();
  cmd->add_option("ACTUAL", a->actual, "the trajectory.csv to check")->required();
  cmd->add_option("--rtol", a->tol.rtol, "relative tolerance")
      ->check(NonNegative())
      ->capture_default_str();
  cmd->add_option("--atol", a->tol.atol, "absolute tolerance, in each column's units")
      ->check(NonNegative())
      ->capture_default_str();
  cmd->add_option("--columns", a->columns, "compare only these columns (comma-separated)")
      ->delimiter(',');
  cmd->add_flag("--ignore-extra-columns", a->ignore_extra,
                "match columns by name and skip ACTUAL's columns that EXPECTED does not have");
  cmd->callback([a, exit_code] {
    const CompareResult r =
        CompareCsv(a->expected, a->actual, a->tol, a->columns,
                   a->ignore_extra ? ExtraColumns::kIgnore : ExtraColumns::kError);
    if (r.status == 2) {
      std::cerr << "fishsim compare: " << r.message << "\n";
      *exit_code = kExitBadInput;
      return;
    }
    std::printf("%ld rows, %zu columns compared (rtol %g, atol %g): %s\n", r.rows, r.columns.size(),
                a->tol.rtol, a->tol.atol, r.status == 0 ? "all agree" : "they differ");
    if (r.status == 1) std::printf("%s\n", r.message.c_str());
    std::printf("%-16s %14s %12s %10s\n", "column", "max error", "at t", "mismatches");
    for (const ColumnError& c : r.columns)
      std::printf("%-16s %14.6g %12.6g %10ld\n", c.column.c_str(), c.max_error, c.at_time,
                  c.mismatches);
    *exit_code = r.status;
  });
}

}  // namespace fishsim
