// fishsim render and fishsim view in the program: their names and descriptions, the arguments
// handed to the display module (display_commands.h), which is loaded only when one of them runs.

#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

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

void RegisterPassThrough(CLI::App& app, const char* name, const char* description, int* exit_code) {
  CLI::App* cmd = app.add_subcommand(name, description);
  cmd->footer(std::string("Options: fishsim ") + name + " --help");
  // main() hands `fishsim render|view ...` to the module before parsing; here only what
  // reaches the subcommand otherwise: everything after its name, --help included.
  cmd->prefix_command();
  cmd->set_help_flag();
  cmd->callback([&app, cmd, name, exit_code] {
    const std::string program = app.get_name();
    const std::vector<std::string> args = cmd->remaining();
    std::vector<const char*> argv{program.c_str(), name};
    for (const std::string& a : args) argv.push_back(a.c_str());
    *exit_code = RunDisplayCommand(static_cast<int>(argv.size()), argv.data());
  });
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

void RegisterDisplayCommands(CLI::App& app, int* exit_code) {
  RegisterPassThrough(app, "render", kRenderDescription, exit_code);
  RegisterPassThrough(app, "view", kViewDescription, exit_code);
}

}  // namespace fishsim
