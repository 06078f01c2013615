// fishsim render and fishsim view in the program: their names and descriptions, the arguments
// handed to the display module (display_commands.h), which is loaded only when one of them runs.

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
        files, "FishsimDisplayMain", "display module (fishsim render and view)"));
  }();
  return entry;
}

// Runs `program name ARGS...` in the module; a module that does not load is exit 2 with one
// message naming the files tried.
int RunInModule(const std::string& program, const char* name,
                const std::vector<std::string>& args) {
  DisplayMainFn entry = nullptr;
  try {
    entry = LoadDisplayModule();
  } catch (const std::runtime_error& e) {
    std::cerr << "fishsim " << name << ": " << e.what() << "\n";
    return kExitBadInput;
  }
  std::vector<const char*> argv{program.c_str(), name};
  for (const std::string& a : args) argv.push_back(a.c_str());
  return entry(static_cast<int>(argv.size()), argv.data());
}

void RegisterPassThrough(CLI::App& app, const char* name, const char* description, int* exit_code) {
  CLI::App* cmd = app.add_subcommand(name, description);
  // Everything after the name, --help included, is the module's to parse.
  cmd->prefix_command();
  cmd->set_help_flag();
  cmd->allow_extras();
  cmd->callback([&app, cmd, name, exit_code] {
    *exit_code = RunInModule(app.get_name(), name, cmd->remaining());
  });
}

}  // namespace

void RegisterDisplayCommands(CLI::App& app, int* exit_code) {
  RegisterPassThrough(app, "render", kRenderDescription, exit_code);
  RegisterPassThrough(app, "view", kViewDescription, exit_code);
}

}  // namespace fishsim
