#include "fish/config/search_path.h"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace fish::config {
namespace {

namespace fs = std::filesystem;

bool IsFolder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}

bool IsFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

}  // namespace

std::vector<std::string> SearchPath() {
  std::vector<std::string> path;
  auto add = [&](const fs::path& p) {
    if (p.empty() || !IsFolder(p)) return;
    const std::string s = p.lexically_normal().string();
    for (const std::string& q : path)
      if (q == s) return;
    path.push_back(s);
  };
  // FISHSIM_PATH: folders separated by ':' (empty entries skipped).
  if (const char* env = std::getenv("FISHSIM_PATH")) {
    const std::string text(env);
    size_t start = 0;
    while (start <= text.size()) {
      const size_t colon = text.find(':', start);
      add(text.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
  }
  // The installation the running program belongs to: <prefix>/bin/fishsim -> <prefix>/share.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) add(exe.parent_path().parent_path() / "share" / "fishsim");
#ifdef FISH_INSTALL_DATA_DIR
  add(FISH_INSTALL_DATA_DIR);
#endif
#ifdef FISH_SOURCE_DATA_DIR
  add(FISH_SOURCE_DATA_DIR);
#endif
  return path;
}

std::optional<std::string> FindDataFile(const std::string& written, const std::string& folder) {
  const fs::path w(written);
  const fs::path here = w.is_absolute() || folder.empty() ? w : fs::path(folder) / w;
  if (w.is_absolute() || IsFile(here)) return here.lexically_normal().string();
  for (const std::string& dir : SearchPath()) {
    const fs::path p = fs::path(dir) / w;
    if (IsFile(p)) return p.lexically_normal().string();
  }
  return std::nullopt;
}

}  // namespace fish::config
