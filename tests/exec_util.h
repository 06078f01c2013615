#pragma once
// Running the real fishsim executable from a test.

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fish::testing {

/// The whole content of a file ("" if unreadable).
inline std::string Slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// What a run of fishsim printed, and its exit status (-1 if it did not exit normally).
struct ExecResult {
  int status = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs `FISHSIM_EXE args` through the shell; stderr goes through a file in scratch_dir.
inline ExecResult Exec(const std::string& args, const std::filesystem::path& scratch_dir) {
  ExecResult r;
  const std::filesystem::path err = scratch_dir / ("stderr_" + std::to_string(getpid()) + ".txt");
  const std::string cmd = std::string(FISHSIM_EXE) + " " + args + " 2>" + err.string();
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int rc = pclose(p);
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  r.err = Slurp(err);
  std::filesystem::remove(err);
  return r;
}

}  // namespace fish::testing
