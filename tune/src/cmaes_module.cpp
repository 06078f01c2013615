#include "cmaes_module.h"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace fish::tune::internal {
namespace {

namespace fs = std::filesystem;

constexpr const char* kModuleName = "libfish_tune_cmaes.so";

// The folder of the object that holds this code (the Python module, or the program), or empty.
// For the program dladdr names it as argv[0]: without a '/' it was found on PATH and names no
// file here (ProgramFolder covers it).
fs::path ObjectFolder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&CmaesModuleCandidates), &info) == 0 || !info.dli_fname ||
      !std::strchr(info.dli_fname, '/'))
    return {};
  std::error_code ec;
  const fs::path p = fs::canonical(info.dli_fname, ec);
  return ec ? fs::path{} : p.parent_path();
}

// The folder of the running program, or empty.
fs::path ProgramFolder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path{} : exe.parent_path();
}

// Loads the module and finds its entry; throws when no candidate loads.
SearchCmaesFn Load() {
  std::string tried;
  for (const std::string& file : CmaesModuleCandidates()) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) {
      tried += "\n  " + file + " (no such file)";
      continue;
    }
    void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      tried += "\n  " + file + ": " + dlerror();
      continue;
    }
    if (void* entry = dlsym(handle, "FishTuneSearchCmaes"))
      return reinterpret_cast<SearchCmaesFn>(entry);
    tried += "\n  " + file + ": no FishTuneSearchCmaes";
  }
  throw std::runtime_error(std::string("cannot load the CMA-ES module ") + kModuleName +
                           " (pagmo); tried:" + tried);
}

}  // namespace

std::vector<std::string> CmaesModuleCandidates() {
  std::vector<std::string> files;
  auto add = [&](const fs::path& p) {
    const std::string s = p.lexically_normal().string();
    for (const std::string& f : files)
      if (f == s) return;
    files.push_back(s);
  };
  for (const fs::path& dir : {ObjectFolder(), ProgramFolder()}) {
    if (dir.empty()) continue;
    add(dir / ".." / "lib" / "fishsim" / kModuleName);  // PREFIX/bin
    add(dir / ".." / ".." / "fishsim" / kModuleName);   // PREFIX/lib/python3/dist-packages
  }
#ifdef FISH_TUNE_CMAES_INSTALL_PATH
  add(FISH_TUNE_CMAES_INSTALL_PATH);
#endif
#ifdef FISH_TUNE_CMAES_BUILD_PATH
  add(FISH_TUNE_CMAES_BUILD_PATH);
#endif
  return files;
}

SearchCmaesFn LoadSearchCmaes() {
  static const SearchCmaesFn entry = Load();
  return entry;
}

}  // namespace fish::tune::internal
