// CLI tests: run the real fishsim executable.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace {

struct ExecResult {
  int status = -1;
  std::string out;  // stdout and stderr together
};

ExecResult Exec(const std::string& args) {
  ExecResult r;
  const std::string cmd = std::string(FISHSIM_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int rc = pclose(p);
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  return r;
}

TEST(Cli, HelpListsTheSubcommands) {
  const ExecResult r = Exec("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* s : {"info", "swim", "stable-dt", "Exit status"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(Cli, VersionPrintsTheVersion) {
  const ExecResult r = Exec("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("fishsim ", 0), 0u) << r.out;
}

TEST(Cli, InfoJsonHasTheModelCounts) {
  const ExecResult r = Exec("info --json");
  EXPECT_EQ(r.status, 0);
  for (const char* s : {"\"nodes\": 23", "\"units\"", "\"total\": 91", "\"cross\": 46",
                        "\"muscle\": 12", "\"other\": 33", "\"muscles\"", "\"faces\"",
                        "\"total\": 24", "\"integrator\": \"semi-implicit\"", "\"dt_s\": 0.01"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(Cli, InfoTextHasTheModelCounts) {
  const ExecResult r = Exec("info");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("units:          91 (cross 46, muscle 12, other 33)"), std::string::npos)
      << r.out;
}

TEST(Cli, SwimPrintsACompleteSummary) {
  const ExecResult r = Exec("swim --duration 5 --quiet");
  EXPECT_EQ(r.status, 0) << r.out;
  for (const char* s : {"\"complete\": true", "\"steps\": 500", "\"distance_bl\"",
                        "\"mean_speed_bl_per_s\"", "\"state_hash\""})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(Cli, SwimThatDivergesExitsThree) {
  const ExecResult r = Exec("swim --duration 5 --dt 1.5 --quiet");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("\"complete\": false"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("diverged"), std::string::npos) << r.out;
}

TEST(Cli, BadOptionValuesExitTwo) {
  EXPECT_EQ(Exec("swim --dt -1").status, 2);
  EXPECT_EQ(Exec("swim --integrator rk4").status, 2);
  EXPECT_EQ(Exec("swim --depth 2").status, 2);
  EXPECT_EQ(Exec("nosuchcommand").status, 2);
  EXPECT_EQ(Exec("").status, 2);
}

}  // namespace
