// fishsim render and fishsim view in the program: their names and descriptions, and the call
// into the display module (display_commands.h), which is loaded only when one of them runs.

#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>

#include "fishsim/commands.h"
#include "fishsim/display_commands.h"
#include "module_loader.h"  // fish::tune's module lookup (tune/src)

namespace fishsim {
namespace {

// The module's entry, loaded once; throws std::runtime_error naming every file tried.
DisplayMainFn LoadDisplayModule() {
  static const DisplayMainFn entry = [] {
    const char* install = FISHSIM_DISPLAY_INSTALL_PATH;
    const char* build = FISHSIM_DISPLAY_BUILD_PATH;
    const auto files =
        fish::tune::internal::ModuleCandidates("libfishsim_display.so", install, build);
    return reinterpret_cast<DisplayMainFn>(fish::tune::internal::LoadModuleEntry(
        files, "FishsimDisplayMain", "display module libfishsim_display.so (render and view)"));
  }();
  return entry;
}

// `fishsim --help` lists the command; main() hands `fishsim render|view ...` to the module
// before CLI11 parses, so nothing runs here. After `fishsim --help NAME` everything is left
// unparsed, so that its help is the footer's pointer instead of an error.
void RegisterListing(CLI::App& app, const char* name, const char* description) {
  CLI::App* cmd = app.add_subcommand(name, description);
  cmd->footer(std::string("Options: fishsim ") + name + " --help");
  cmd->prefix_command();
  cmd->set_help_flag();
}

}  // namespace

int RunDisplayCommand(int argc, const char* const* argv) {
  DisplayMainFn entry = nullptr;
  try {
    entry = LoadDisplayModule();
  } catch (const std::runtime_error& e) {
    std::cerr << "fishsim " << argv[1] << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  return entry(argc, argv);
}

bool IsDisplayCommand(const char* name) {
  return std::strcmp(name, "render") == 0 || std::strcmp(name, "view") == 0;
}

void RegisterDisplayCommands(CLI::App& app) {
  RegisterListing(app, "render", kRenderDescription);
  RegisterListing(app, "view", kViewDescription);
}

}  // namespace fishsim
