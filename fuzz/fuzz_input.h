#pragma once
// The fuzz targets' input file: libFuzzer gives bytes, the loaders take a path. The bytes are
// written to TMP/fishsim_fuzz_<pid>/scenarios/input.yaml (or another name), whose ../fish links to
// the source tree's config/fish, so the shipped scenarios (the seed corpus) find their fish files
// as they do in config/scenarios. The folder is removed at exit.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fish::fuzz {

/// Writes the input to TMP/fishsim_fuzz_<pid>/scenarios/NAME and returns its path.
inline std::string WriteInput(const std::uint8_t* data, std::size_t size,
                              const char* name = "input.yaml") {
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("fishsim_fuzz_" + std::to_string(getpid()));
    fs::create_directories(d / "scenarios");
    std::error_code ec;
    fs::create_directory_symlink(fs::path(FISH_SOURCE_DIR) / "config" / "fish", d / "fish", ec);
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    });
    return d;
  }();
  const fs::path file = dir / "scenarios" / name;
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) std::abort();  // the fuzzer's own failure, not the loader's
  return file.string();
}

/// Writes text to the file next to the input (the saved copy of a round trip).
inline std::string WriteSibling(const std::string& input, const std::string& text) {
  const std::string file = input + ".saved.yaml";
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) std::abort();
  return file;
}

}  // namespace fish::fuzz
