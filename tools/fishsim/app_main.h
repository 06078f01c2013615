#pragma once
// What the program's main and the display module's entry share: one-line usage errors that name
// the subcommand, and the exit status of a parse (tools/fishsim/main.cpp, display_entry.cpp).

#include <CLI/CLI.hpp>
#include <string>

#include "fishsim/commands.h"

namespace fishsim {

/// Parses argv into app (whose subcommands' callbacks store their exit status in *exit_code)
/// and returns the process's exit status: 0 after --help or --version, kExitBadInput for a usage
/// error (one line, "fishsim SUBCOMMAND: why (see fishsim SUBCOMMAND --help)"), else *exit_code.
inline int ParseAndRun(CLI::App& app, int argc, const char* const* argv, const int* exit_code) {
  app.failure_message([](const CLI::App* a, const CLI::Error& e) {
    std::string who = "fishsim";
    for (const CLI::App* sub : a->get_subcommands()) who += " " + sub->get_name();
    return who + ": " + e.what() + " (see " + who + " --help)\n";
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    // CLI11 returns 0 for --help/--version; usage errors are bad input (2).
    return rc == 0 ? 0 : kExitBadInput;
  }
  return *exit_code;
}

}  // namespace fishsim
