// CLI tests: run the real fishsim executable.

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include "exec_util.h"

namespace {

// stdout and stderr together.
struct Output {
  int status = -1;
  std::string out;
};

Output Exec(const std::string& args) {
  const fish::testing::ExecResult r =
      fish::testing::Exec(args, std::filesystem::temp_directory_path());
  return {r.status, r.out + r.err};
}

TEST(Cli, HelpListsTheSubcommands) {
  const Output r = Exec("--help");
  EXPECT_EQ(r.status, 0);
  for (const char* s : {"info", "swim", "stable-dt", "bench", "Exit status"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
}

TEST(Cli, VersionPrintsTheVersion) {
  const Output r = Exec("--version");
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind("fishsim ", 0), 0u) << r.out;
}

TEST(Cli, InfoJsonHasTheModelCounts) {
  const Output r = Exec("info --json");
  EXPECT_EQ(r.status, 0);
  for (const char* s : {"\"nodes\": 23", "\"units\"", "\"total\": 91", "\"cross\": 46",
                        "\"muscle\": 12", "\"other\": 33", "\"muscles\"", "\"faces\"",
                        "\"total\": 24", "\"integrator\": \"semi-implicit\"", "\"dt_s\": 0.01"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(Cli, InfoTextHasTheModelCounts) {
  const Output r = Exec("info");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("units:          91 (cross 46, muscle 12, other 33)"), std::string::npos)
      << r.out;
}

TEST(Cli, SwimPrintsACompleteSummary) {
  const Output r = Exec("swim --duration 5 --quiet");
  EXPECT_EQ(r.status, 0) << r.out;
  for (const char* s : {"\"complete\": true", "\"steps\": 500", "\"distance_bl\"",
                        "\"mean_speed_bl_per_s\"", "\"state_hash\""})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

TEST(Cli, SwimThatDivergesExitsThree) {
  const Output r = Exec("swim --duration 5 --dt 1.5 --quiet");
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("\"complete\": false"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("diverged"), std::string::npos) << r.out;
}

// fishsim stable-dt measures every integrator by default, the implicit ones too.
TEST(Cli, StableDtMeasuresEveryIntegrator) {
  const Output r = Exec("stable-dt --duration 2 --dt-min 0.02 --growth 2 --rel-tol 0.2");
  EXPECT_EQ(r.status, 0) << r.out;
  for (const char* s : {"\"semi-implicit\": {", "\"symplectic\": {", "\"implicit-midpoint\": {",
                        "\"rosenbrock-w\": {", "\"largest_stable_dt_s\""})
    EXPECT_NE(r.out.find(s), std::string::npos) << s << "\n" << r.out;
}

// fishsim bench: every key of its JSON, and a figure consistent with the others.
TEST(Cli, BenchJsonHasItsKeys) {
  for (const std::string& args :
       {std::string("bench --json --seconds 0.05"),
        "bench " + std::string(FISH_SOURCE_DIR) +
            "/config/scenarios/tu_cruise.yaml --fish 3 --threads 2 --seconds 0.05 --json"}) {
    const Output r = Exec(args);
    ASSERT_EQ(r.status, 0) << r.out;
    for (const char* k :
         {"\"fish\"", "\"threads\"", "\"integrator\"", "\"water_model\"", "\"dt\"",
          "\"steps_per_s\"", "\"fish_steps_per_s\"", "\"ns_per_fish_step\"", "\"realtime_factor\"",
          "\"peak_rss_kb\"", "\"bytes_per_fish\"", "\"batch\""})
      EXPECT_NE(r.out.find(k), std::string::npos) << k << " in " << r.out;
  }
  // The batch: as fishsim run, the scenario's output.every while it writes trajectory.csv
  // (tu_cruise.yaml: every 10th step; with 3 fish, below), 64 when it does not (9 fish, auto);
  // or as told.
  const Output told = Exec("bench --json --seconds 0.05 --batch 3");
  EXPECT_NE(told.out.find("\"batch\": 3,"), std::string::npos) << told.out;
  const Output nine = Exec("bench " + std::string(FISH_SOURCE_DIR) +
                           "/config/scenarios/tu_cruise.yaml --fish 9 --seconds 0.05 --json");
  EXPECT_NE(nine.out.find("\"batch\": 64,"), std::string::npos) << nine.out;
  const Output three = Exec("bench " + std::string(FISH_SOURCE_DIR) +
                            "/config/scenarios/tu_cruise.yaml --fish 3 --threads 2 --seconds 0.05 "
                            "--json");
  EXPECT_NE(three.out.find("\"fish\": 3"), std::string::npos) << three.out;
  EXPECT_NE(three.out.find("\"batch\": 10,"), std::string::npos) << three.out;
  EXPECT_NE(three.out.find("\"threads\": 2"), std::string::npos) << three.out;
  EXPECT_EQ(Exec("bench /nowhere.yaml").status, 2);
  EXPECT_EQ(Exec("bench --fish 0").status, 2);
}

TEST(Cli, BadOptionValuesExitTwo) {
  EXPECT_EQ(Exec("swim --dt -1").status, 2);
  EXPECT_EQ(Exec("swim --integrator rk4").status, 2);
  EXPECT_EQ(Exec("swim --depth 2").status, 2);
  EXPECT_EQ(Exec("nosuchcommand").status, 2);
  EXPECT_EQ(Exec("").status, 2);
}

}  // namespace
