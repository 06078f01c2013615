// fishsim init (tools/fishsim/cmd_init.cpp): every kind writes a scenario that runs as it is.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "exec_util.h"

namespace {

namespace fs = std::filesystem;
using fish::testing::Exec;
using fish::testing::Slurp;

class InitCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("init_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "elsewhere");
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(InitCli, EveryKindWritesACommentedScenarioThatRunsAsItIs) {
  for (const std::string kind : {"cruise", "turn", "school"}) {
    SCOPED_TRACE(kind);
    // Written into a folder with no fish files: the shipped fish comes from the search path.
    const fs::path file = dir_ / "elsewhere" / (kind + ".yaml");
    const auto init = Exec("init --kind " + kind + " " + file.string(), dir_);
    ASSERT_EQ(init.status, 0) << init.err;
    const std::string text = Slurp(file);
    EXPECT_NE(text.find("# "), std::string::npos);
    EXPECT_NE(text.find("fish: fish/tu_25cm.yaml"), std::string::npos);
    const fs::path out = dir_ / ("out_" + kind);
    const auto run = Exec("run " + file.string() + " --quiet --out " + out.string(), dir_);
    ASSERT_EQ(run.status, 0) << run.err;
    const std::string summary = Slurp(out / "summary.json");
    EXPECT_NE(summary.find("\"complete\": true"), std::string::npos) << summary;
    if (kind == "turn") {
      EXPECT_NE(summary.find("\"commanded_deg\": 90"), std::string::npos);
    }
    if (kind == "school") {
      EXPECT_NE(summary.find("\"fish\": 10"), std::string::npos);
    }
  }
}

// The cruise kind has cruise.yaml's fish, water and controller (its comment says so): the same
// swim gives the same final state, at a command below the cruise's too, where the swim map's
// slow points and the speed hold's targets act.
TEST_F(InitCli, TheCruiseKindSwimsAsCruiseYamlDoes) {
  const fs::path file = dir_ / "elsewhere" / "cruise.yaml";
  ASSERT_EQ(Exec("init --kind cruise " + file.string(), dir_).status, 0);
  auto state_hash = [&](const std::string& scenario, const std::string& out) {
    const auto run = Exec("run " + scenario +
                              " --quiet --set simulation.duration=3 --set schedule.0.speed=0.45"
                              " --out " +
                              (dir_ / out).string(),
                          dir_);
    EXPECT_EQ(run.status, 0) << run.err;
    const auto at = run.out.find("\"state_hash\"");
    return at == std::string::npos ? std::string() : run.out.substr(at, 31);  // key and hash
  };
  const std::string shipped =
      state_hash(std::string(FISH_SOURCE_DIR) + "/config/scenarios/cruise.yaml", "shipped");
  EXPECT_FALSE(shipped.empty());
  EXPECT_EQ(state_hash(file.string(), "template"), shipped);
}

TEST_F(InitCli, AnExistingFileOrAnUnknownKindIsRefusedAndNothingWritten) {
  const fs::path file = dir_ / "mine.yaml";
  { std::ofstream(file) << "# mine\n"; }
  const auto again = Exec("init " + file.string(), dir_);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("exists; pass --force"), std::string::npos) << again.err;
  EXPECT_EQ(Slurp(file), "# mine\n");
  const auto forced = Exec("init --force " + file.string(), dir_);
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_NE(Slurp(file).find("action: swim"), std::string::npos);

  const fs::path other = dir_ / "other.yaml";
  const auto bad = Exec("init --kind spiral " + other.string(), dir_);
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err, "fishsim init: --kind must be one of cruise, turn, school (got 'spiral')\n");
  EXPECT_FALSE(fs::exists(other));
  EXPECT_FALSE(fs::exists(other.string() + ".tmp"));
}

}  // namespace
