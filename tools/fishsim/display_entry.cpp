// The display module's entry (display_commands.h): fishsim render and fishsim view with their
// full options, parsed here as the program parses its other subcommands.

#include <CLI/CLI.hpp>
#include <type_traits>

#include "fishsim/app_main.h"
#include "fishsim/commands.h"
#include "fishsim/display_commands.h"

namespace {

// argv is the program's own: its name, then "render" or "view" and that subcommand's arguments.
int DisplayMain(int argc, const char* const* argv) {
  CLI::App app{"fishsim's display commands"};
  app.require_subcommand(1);
  int exit_code = fishsim::kExitOk;
  fishsim::RegisterRender(app, &exit_code);
  fishsim::RegisterView(app, &exit_code);
  return fishsim::ParseAndRun(app, argc, argv, &exit_code);
}

}  // namespace

extern "C" [[gnu::visibility("default")]] int FishsimDisplayMain(int argc,
                                                                 const char* const* argv) {
  return DisplayMain(argc, argv);
}
// The entry has the type the program calls it through (display_commands.h).
static_assert(std::is_same_v<decltype(&FishsimDisplayMain), fishsim::DisplayMainFn>);
