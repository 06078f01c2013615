// Golden trajectories: every shipped scenario against tests/golden through the same comparison
// as `fishsim compare`; a 1e-6 change of one constant must be caught; runs are deterministic.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "fish/config/scenario.h"
#include "fish/world/run.h"
#include "fishsim/csv_compare.h"

namespace {

namespace fs = std::filesystem;
const std::string kRoot = FISH_SOURCE_DIR;

// The tolerance of the golden comparison (tests/golden/README.md says why).
// rtol as fishsim compare's default; atol 1e-7 (not its 1e-9): raising the nose by 1e-12 body
// lengths tilts the fish by about 1e-10 degrees, which grows to 1e-8 in the pitch, roll and
// com_y columns of Tu's runs over 20-30 s (GoldenRoundOff; tests/golden/README.md).
fishsim::CompareTolerance GoldenTolerance() { return {1e-7, 1e-7}; }

std::string Slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The overrides a golden was made with, from its provenance (tools/update_goldens.sh samples a
// scenario at a fixed interval of simulated time: a row every 0.1 s, a C-start's every 0.01 s, a
// school's every 1 s with its trajectory on).
std::vector<std::string> GoldenOverrides(const std::string& name) {
  std::ifstream in(kRoot + "/tests/golden/" + name + ".provenance.json");
  const nlohmann::json p = nlohmann::json::parse(in, nullptr, false);
  std::vector<std::string> sets;
  if (!p.is_discarded() && p.contains("overrides") && p.at("overrides").is_array())
    for (const auto& s : p.at("overrides")) sets.push_back(s.get<std::string>());
  EXPECT_FALSE(sets.empty()) << name << ".provenance.json has no overrides";
  return sets;
}

// Runs a shipped scenario as its golden was made (GoldenOverrides, then `sets`); returns the
// folder written.
fs::path RunGoldenScenario(const std::string& name, std::vector<std::string> sets,
                           const std::string& tag) {
  std::vector<std::string> all = GoldenOverrides(name);
  all.insert(all.end(), sets.begin(), sets.end());
  sets = std::move(all);
  auto sc = fish::config::LoadScenarioFile(kRoot + "/config/scenarios/" + name + ".yaml", sets);
  EXPECT_TRUE(sc.ok()) << (sc.ok() ? "" : sc.error().message);
  fish::world::RunOptions opt;
  opt.threads = 0;  // every core: the results do not depend on it
  opt.out_dir = (fs::path(::testing::TempDir()) /
                 ("golden_" + std::to_string(getpid()) + "_" + name + "_" + tag))
                    .string();
  EXPECT_EQ(fish::world::RunScenario(sc.value(), opt).value().exit_code, 0);
  return opt.out_dir;
}

const char* kScenarios[] = {"cruise",
                            "sprint",
                            "turn_left",
                            "turn_right",
                            "zigzag",
                            "glide",
                            "school",
                            "cstart",
                            "lighthill_cruise",
                            "lighthill_sprint",
                            "lighthill_turn_left",
                            "lighthill_turn_right",
                            "lighthill_zigzag",
                            "lighthill_glide",
                            "lighthill_school",
                            "tu_cruise",
                            "tu_sprint",
                            "tu_turn_left",
                            "tu_turn_right",
                            "tu_zigzag",
                            "tu_glide"};

TEST(Golden, EveryShippedScenarioHasAGolden) {
  for (const auto& e : fs::directory_iterator(kRoot + "/config/scenarios")) {
    if (e.path().extension() != ".yaml") continue;
    const std::string name = e.path().stem().string();

    EXPECT_TRUE(std::find_if(std::begin(kScenarios), std::end(kScenarios),
                             [&](const char* k) { return name == k; }) != std::end(kScenarios))
        << name << " is shipped but not in golden_test's list";
    EXPECT_TRUE(fs::exists(kRoot + "/tests/golden/" + name + ".csv")) << name;
  }
}

class Golden : public ::testing::TestWithParam<const char*> {};

TEST_P(Golden, ScenarioMatchesItsGolden) {
  const std::string name = GetParam();
  const fs::path golden = kRoot + "/tests/golden/" + name + ".csv";
  ASSERT_TRUE(fs::exists(golden)) << "regenerate with tools/update_goldens.sh";
  const fs::path out = RunGoldenScenario(name, {}, "golden");
  // Columns matched by name: a column added since the golden was made is not compared.
  const fishsim::CompareResult r =
      fishsim::CompareCsv(golden.string(), (out / "trajectory.csv").string(), GoldenTolerance(), {},
                          fishsim::ExtraColumns::kIgnore);
  EXPECT_EQ(r.status, 0) << r.message;
  EXPECT_GT(r.rows, 100);
}

TEST_P(Golden, RunsAreByteIdenticalWithTheSameStateHash) {
  const std::string name = GetParam();
  const fs::path a = RunGoldenScenario(name, {}, "a"), b = RunGoldenScenario(name, {}, "b");
  EXPECT_EQ(Slurp(a / "trajectory.csv"), Slurp(b / "trajectory.csv"));
  const std::string sa = Slurp(a / "summary.json"), sb = Slurp(b / "summary.json");
  const auto hash = [](const std::string& s) { return s.substr(s.find("\"state_hash\"")); };
  EXPECT_EQ(hash(sa), hash(sb));
}

// Tests named by scenario (Golden.ScenarioMatchesItsGolden/cruise), so filters can name them.
std::string ScenarioName(const ::testing::TestParamInfo<const char*>& param_info) {
  return param_info.param;
}

INSTANTIATE_TEST_SUITE_P(ShippedScenarios, Golden, ::testing::ValuesIn(kScenarios), ScenarioName);

// The tolerance is meant to pass round-off and catch real changes: the nose raised by 1e-12 body
// lengths (every shipped fish file has a 26-long body at its nose, node 0, at y = 0) must stay
// inside it in every shipped scenario. One that amplified round-off past it would be balanced on
// a knife's edge, as the lighthill turns were before their turn wave went from 5 to 3 Hz
// (docs/water.md, Robustness).
class GoldenRoundOff : public ::testing::TestWithParam<const char*> {};

TEST_P(GoldenRoundOff, ATrillionthOfABodyLengthStaysInsideTheTolerance) {
  const std::string name = GetParam();
  const fs::path golden = kRoot + "/tests/golden/" + name + ".csv";
  const fs::path out = RunGoldenScenario(name, {"fish.nodes.0.1=2.6e-11"}, "roundoff");
  const fishsim::CompareResult r =
      fishsim::CompareCsv(golden.string(), (out / "trajectory.csv").string(), GoldenTolerance(), {},
                          fishsim::ExtraColumns::kIgnore);
  EXPECT_EQ(r.status, 0) << r.message;
}

INSTANTIATE_TEST_SUITE_P(ShippedScenarios, GoldenRoundOff, ::testing::ValuesIn(kScenarios),
                         ScenarioName);

// Mutation check: one physical constant changed by 1e-6 relative must fail the comparison.
TEST(GoldenMutation, AMillionthChangeOfOneConstantIsCaught) {
  const fs::path golden = kRoot + "/tests/golden/tu_cruise.csv";
  for (const char* mutation : {"fish.classes.cross.stiffness=38.000038", "fish.nodes.0.3=1.1000011",
                               "water.viscosity=0.1000001"}) {
    const fs::path out = RunGoldenScenario("tu_cruise", {mutation}, "mutant");
    const fishsim::CompareResult r =
        fishsim::CompareCsv(golden.string(), (out / "trajectory.csv").string(), GoldenTolerance(),
                            {}, fishsim::ExtraColumns::kIgnore);
    EXPECT_EQ(r.status, 1) << mutation << " went unnoticed";
  }
  // The same for an SI golden, whose tolerance is in metres (4e-7 body lengths, against 4e-9 in
  // Tu's 26-long units): the friction factor, the crossflow drag and a node 1e-6 relative off.
  const fs::path si = kRoot + "/tests/golden/cruise.csv";
  for (const char* mutation : {"water.friction_factor=2.000002", "water.crossflow_drag=1.2000012",
                               "fish.nodes.0.3=1.1000011"}) {
    const fs::path out = RunGoldenScenario("cruise", {mutation}, "mutant");
    const fishsim::CompareResult r =
        fishsim::CompareCsv(si.string(), (out / "trajectory.csv").string(), GoldenTolerance(), {},
                            fishsim::ExtraColumns::kIgnore);
    EXPECT_EQ(r.status, 1) << mutation << " went unnoticed in cruise";
  }
}

}  // namespace
