#pragma once
// fish::tune's modules (shared objects loaded with dlopen when first needed, so that a process
// that does not use them does not pay for loading their libraries at start): where they are
// looked for and how their entry is found. Internal to the project: fish::tune's modules and
// the program's display module (tools/fishsim/cmd_display.cpp) use it; not installed.

#include <string>
#include <vector>

namespace fish::tune::internal {

/// The files tried for the module `name` (a file name such as "libfish_tune_cmaes.so"), in
/// order: beside the object holding fish::tune, then beside the running program
/// (PREFIX/lib/python3/dist-packages/fishsim*.so and PREFIX/bin/fishsim both find
/// PREFIX/lib/fishsim/NAME), then install_path and build_path (either may be null: the
/// configured installation's file and the build tree's).
std::vector<std::string> ModuleCandidates(const std::string& name, const char* install_path,
                                          const char* build_path);

/// Loads the first of `candidates` that loads and holds `entry`, and returns that symbol's
/// address. Throws std::runtime_error("cannot load the " + what + ...) naming every file tried
/// and the loader's message when none does. Modules are never unloaded.
void* LoadModuleEntry(const std::vector<std::string>& candidates, const char* entry,
                      const std::string& what);

}  // namespace fish::tune::internal
