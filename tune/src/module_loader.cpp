#include "module_loader.h"

#include <dlfcn.h>

#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>

namespace fish::tune::internal {
namespace {

namespace fs = std::filesystem;

// The folder of the object that holds this code (the Python module, or the program), or empty.
// For the program dladdr names it as argv[0]: without a '/' it was found on PATH and names no
// file here (ProgramFolder covers it).
fs::path ObjectFolder() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&ModuleCandidates), &info) == 0 || !info.dli_fname ||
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

}  // namespace

std::vector<std::string> ModuleCandidates(const std::string& name, const char* install_path,
                                          const char* build_path) {
  std::vector<std::string> files;
  auto add = [&](const fs::path& p) {
    const std::string s = p.lexically_normal().string();
    for (const std::string& f : files)
      if (f == s) return;
    files.push_back(s);
  };
  for (const fs::path& dir : {ObjectFolder(), ProgramFolder()}) {
    if (dir.empty()) continue;
    add(dir / ".." / "lib" / "fishsim" / name);  // PREFIX/bin
    add(dir / ".." / ".." / "fishsim" / name);   // PREFIX/lib/python3/dist-packages
  }
  if (install_path) add(install_path);
  if (build_path) add(build_path);
  return files;
}

void* LoadModuleEntry(const std::vector<std::string>& candidates, const char* entry,
                      const std::string& what) {
  std::string tried;
  for (const std::string& file : candidates) {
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
    if (void* symbol = dlsym(handle, entry)) return symbol;
    tried += "\n  " + file + ": no " + entry;
  }
  throw std::runtime_error("cannot load the " + what + "; tried:" + tried);
}

}  // namespace fish::tune::internal
