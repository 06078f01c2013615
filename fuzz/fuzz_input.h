#pragma once
// The fuzz targets' input file: libFuzzer gives bytes, the loaders take a path. The bytes are
// written to TMP/fishsim_fuzz_<pid>/FOLDER/input.yaml (or another name; FOLDER scenarios or tune),
// laid out like the source tree's config/: ../fish links to config/fish and scenarios/ holds a
// link to each shipped scenario, so the shipped scenarios and tune files (the seed corpus) find
// their fish files and base scenarios as they do in config/. The folder is removed at exit.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace fish::fuzz {

/// Writes the input to TMP/fishsim_fuzz_<pid>/FOLDER/NAME and returns its path.
inline std::string WriteInput(const std::uint8_t* data, std::size_t size,
                              const char* name = "input.yaml", const char* folder = "scenarios") {
  namespace fs = std::filesystem;
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("fishsim_fuzz_" + std::to_string(getpid()));
    const fs::path config = fs::path(FISH_SOURCE_DIR) / "config";
    fs::create_directories(d / "scenarios");
    fs::create_directories(d / "tune");
    std::error_code ec;
    fs::create_directory_symlink(config / "fish", d / "fish", ec);
    for (const auto& e : fs::directory_iterator(config / "scenarios"))
      fs::create_symlink(e.path(), d / "scenarios" / e.path().filename(), ec);
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(dir, ignored);
    });
    return d;
  }();
  const fs::path file = dir / folder / name;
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
