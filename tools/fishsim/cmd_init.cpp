// fishsim init: writes a complete, commented scenario that runs as it is (docs/cli.md, init).

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "fish/config/search_path.h"
#include "fishsim/commands.h"
#include "fishsim/scenario_templates.h"

namespace fishsim {
namespace {

struct InitArgs {
  std::string file;
  std::string kind = "cruise";
  bool force = false;
};

int Init(const InitArgs& a) {
  namespace fs = std::filesystem;
  const std::string* text = ScenarioTemplate(a.kind);
  if (!text) {
    std::cerr << "fishsim init: --kind must be one of " << ScenarioTemplateKinds() << " (got '"
              << a.kind << "')\n";
    return kExitBadInput;
  }
  std::error_code ec;
  if (!a.force && fs::exists(a.file, ec)) {
    std::cerr << "fishsim init: " << a.file << " exists; pass --force to replace it\n";
    return kExitBadInput;
  }
  // The template names its fish through the search path; it must resolve from where it goes.
  const std::string folder = fs::path(a.file).parent_path().string();
  if (!fish::config::FindDataFile(kTemplateFish, folder)) {
    std::cerr << "fishsim init: the shipped fish file " << kTemplateFish
              << " is not in the search path (set FISHSIM_PATH to the folder holding fish/; "
                 "docs/install.md)\n";
    return kExitBadInput;
  }
  // Written to FILE.tmp and renamed, so a failed write leaves nothing behind.
  const std::string tmp = a.file + ".tmp";
  {
    std::ofstream out(tmp);
    out << *text;
    if (!out.flush()) {
      fs::remove(tmp, ec);
      std::cerr << "fishsim init: cannot write " << a.file << "\n";
      return kExitBadInput;
    }
  }
  fs::rename(tmp, a.file, ec);
  if (ec) {
    fs::remove(tmp, ec);
    std::cerr << "fishsim init: cannot write " << a.file << "\n";
    return kExitBadInput;
  }
  std::cout << "wrote " << a.file << " (" << a.kind << "): fishsim run " << a.file << "\n";
  return kExitOk;
}

}  // namespace

void RegisterInit(CLI::App& app, int* exit_code) {
  auto args = std::make_shared<InitArgs>();
  CLI::App* cmd = app.add_subcommand(
      "init", "Write a complete, commented scenario that runs as it is (edit it from there)");
  cmd->add_option("FILE", args->file, "Scenario file to write")->required();
  cmd->add_option("--kind", args->kind,
                  "cruise (one fish swims straight), turn (cruise, a 90 degree turn, cruise) or "
                  "school (10 fish in a box)")
      ->capture_default_str();
  cmd->add_flag("--force", args->force, "Replace FILE if it exists");
  cmd->callback([args, exit_code] { *exit_code = Init(*args); });
}

}  // namespace fishsim
