// The malformed-input corpus (issue 14): every subcommand of the real fishsim on bad files and bad
// command-line values. Each case must exit 2 with exactly the expected message on stderr (one
// line; FILE:LINE:COL where a file is involved), print nothing on stdout, write nothing anywhere
// in its working folder, and stay small (no absurd allocation before the refusal).
//
// Each case runs in a fresh folder holding a copy of tests/malformed/ as `malformed/` and of
// config/fish/ as `fish/` (the corpus's scenarios name `../fish/tu.yaml`, as the shipped ones do).

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>

#include "exec_util.h"

namespace {

namespace fs = std::filesystem;

/// One malformed input: the fishsim arguments (run in the case's folder) and the whole stderr.
struct MalformedCase {
  const char* name;
  const char* args;
  const char* message;  ///< stderr without its final newline
};

/// Peak resident memory a refusal may use, kB: a few times fishsim's own (12-60 MB; Mesa's
/// driver for render), far below any absurd request. ASan's shadow memory needs more.
#if defined(__SANITIZE_ADDRESS__)
constexpr long kMaxRssKb = 1024 * 1024;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr long kMaxRssKb = 1024 * 1024;
#else
constexpr long kMaxRssKb = 256 * 1024;
#endif
#else
constexpr long kMaxRssKb = 256 * 1024;
#endif

/// Every file and folder under dir with its size and modification time.
std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> Tree(const fs::path& dir) {
  std::map<std::string, std::pair<std::uintmax_t, fs::file_time_type>> t;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::uintmax_t size = e.is_regular_file() ? e.file_size() : 0;
    t[fs::relative(e.path(), dir).string()] = {size, e.last_write_time()};
  }
  return t;
}

struct Outcome {
  int status = -1;  ///< exit status, -1 if killed by a signal
  int signal = 0;   ///< the signal that killed it
  long max_rss_kb = 0;
  std::string out, err;
};

/// Runs `fishsim ARGS` through /bin/sh in cwd (the shell execs fishsim, so the rusage is its),
/// stdout and stderr to files in io_dir, without DISPLAY (view must not find a display).
Outcome RunIn(const fs::path& cwd, const fs::path& io_dir, const std::string& args) {
  const fs::path out = io_dir / "stdout", err = io_dir / "stderr";
  const std::string cmd = std::string("exec ") + FISHSIM_EXE + " " + args;
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(125);
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0 || dup2(o, 1) < 0 || dup2(e, 2) < 0) _exit(125);
    unsetenv("DISPLAY");
    unsetenv("WAYLAND_DISPLAY");
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(126);
  }
  Outcome r;
  int wstatus = 0;
  rusage usage{};
  if (pid < 0 || wait4(pid, &wstatus, 0, &usage) != pid) return r;
  if (WIFEXITED(wstatus)) r.status = WEXITSTATUS(wstatus);
  if (WIFSIGNALED(wstatus)) r.signal = WTERMSIG(wstatus);
  r.max_rss_kb = usage.ru_maxrss;
  r.out = fish::testing::Slurp(out);
  r.err = fish::testing::Slurp(err);
  return r;
}

class MalformedInput : public ::testing::TestWithParam<MalformedCase> {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("fishsim_malformed_" + std::to_string(getpid()) + "_" + GetParam().name);
    fs::remove_all(root_);
    fs::create_directories(root_ / "io");
    fs::create_directories(work());
    fs::copy(fs::path(FISH_SOURCE_DIR) / "tests" / "malformed", work() / "malformed",
             fs::copy_options::recursive);
    fs::copy(fs::path(FISH_SOURCE_DIR) / "config" / "fish", work() / "fish",
             fs::copy_options::recursive);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path work() const { return root_ / "work"; }
  fs::path root_;
};

TEST_P(MalformedInput, ExitsTwoWithItsMessageAndWritesNothing) {
  const MalformedCase& c = GetParam();
  const auto before = Tree(work());
  const Outcome r = RunIn(work(), root_ / "io", c.args);
  EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << ": " << r.err;
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err, std::string(c.message) + "\n");
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(Tree(work()) == before) << "nothing may be written";
  EXPECT_LT(r.max_rss_kb, kMaxRssKb) << "peak RSS of a refusal";
}

// The corpus. The messages are the program's, checked by hand for being one clear sentence that
// names the file position or the option.
const MalformedCase kCases[] = {
    {"RunEmptyFile", "run malformed/empty.yaml", "malformed/empty.yaml:1:1: the file is empty"},
    {"RunCommentsOnly", "run malformed/comments_only.yaml",
     "malformed/comments_only.yaml:1:1: the file is empty"},
    {"RunBinaryGarbage", "run malformed/garbage.yaml",
     "malformed/garbage.yaml:2:20: YAML syntax error: unknown escape character: \\x90"},
    // The file holds 0.0, NUL, 02: yaml-cpp 0.7's reader drops the byte after a NUL.
    {"RunNulBytes", "run malformed/nul_bytes.yaml",
     "malformed/nul_bytes.yaml:2:18: simulation.dt (s) must be a number (got '0.0\\x002')"},
    {"RunSyntaxError", "run malformed/syntax_unclosed.yaml",
     "malformed/syntax_unclosed.yaml:3:42: YAML syntax error: illegal flow end"},
    {"RunTabIndentation", "run malformed/tab_indent.yaml",
     "malformed/tab_indent.yaml:6:2: YAML syntax error: illegal block entry"},
    {"RunBadIndentation", "run malformed/bad_indent.yaml",
     "malformed/bad_indent.yaml:5:2: YAML syntax error: end of map not found"},
    {"RunListNotMapping", "run malformed/list_not_mapping.yaml",
     "malformed/list_not_mapping.yaml:1:1: a scenario must be a mapping with keys fish, "
     "simulation, water, controller, schedule, output"},
    {"RunScalarNotMapping", "run malformed/scalar_not_mapping.yaml",
     "malformed/scalar_not_mapping.yaml:1:1: a scenario must be a mapping with keys fish, "
     "simulation, water, controller, schedule, output"},
    {"RunUnknownKey", "run malformed/unknown_key.yaml",
     "malformed/unknown_key.yaml:4:1: unknown key 'controler' in scenario (did you mean "
     "'controller'?)"},
    {"RunDuplicateKey", "run malformed/duplicate_key.yaml",
     "malformed/duplicate_key.yaml:3:25: duplicate key 'viscosity' in water (first at line 3)"},
    {"RunDuplicateSection", "run malformed/duplicate_section.yaml",
     "malformed/duplicate_section.yaml:8:1: duplicate key 'output' in scenario (first at line 7)"},
    {"RunWrongTypeDt", "run malformed/wrong_type_dt.yaml",
     "malformed/wrong_type_dt.yaml:2:18: simulation.dt (s) must be a number (got 'fast')"},
    {"RunWrongTypeSection", "run malformed/wrong_type_section.yaml",
     "malformed/wrong_type_section.yaml:2:13: simulation must be a mapping of keys to values"},
    {"RunWrongTypeSchedule", "run malformed/wrong_type_schedule.yaml",
     "malformed/wrong_type_schedule.yaml:5:11: schedule must be a list"},
    {"RunNaNDt", "run malformed/nan_dt.yaml",
     "malformed/nan_dt.yaml:2:18: simulation.dt (s) must be finite (got .nan)"},
    {"RunInfiniteDuration", "run malformed/inf_duration.yaml",
     "malformed/inf_duration.yaml:2:35: simulation.duration (s) must be finite (got .inf)"},
    {"RunNaNCurrent", "run malformed/nan_current.yaml",
     "malformed/nan_current.yaml:3:35: water.current component must be finite (got .nan)"},
    {"RunNegativeDuration", "run malformed/negative_duration.yaml",
     "malformed/negative_duration.yaml:2:35: simulation.duration (s) must be in (0, 1e+07] (got "
     "-1)"},
    {"RunAbsurdDuration", "run malformed/absurd_duration.yaml",
     "malformed/absurd_duration.yaml:2:35: simulation.duration (s) must be in (0, 1e+07] (got "
     "1e12)"},
    {"RunAbsurdDt", "run malformed/absurd_dt.yaml",
     "malformed/absurd_dt.yaml:2:18: simulation.dt (s) must be in (0, 10] (got 1e9)"},
    {"RunAbsurdSchool", "run malformed/absurd_school.yaml",
     "malformed/absurd_school.yaml:8:17: school.count must be in [1, 100000] (got 1e9)"},
    {"RunNegativeSchool", "run malformed/school_negative.yaml",
     "malformed/school_negative.yaml:8:17: school.count must be in [1, 100000] (got -3)"},
    {"RunAbsurdOutputEvery", "run malformed/absurd_every.yaml",
     "malformed/absurd_every.yaml:7:17: output.every must be an integer (got '1e30')"},
    {"RunNumberOverflows", "run malformed/huge_viscosity.yaml",
     "malformed/huge_viscosity.yaml:3:20: water.viscosity must be a number (got '1e400')"},
    {"RunFishIsADirectory", "run malformed/fish_is_directory.yaml",
     "malformed/fish_is_directory.yaml:1:7: fish file '../fish' is a folder, not a file (fish)"},
    {"RunFishMissing", "run malformed/fish_missing.yaml",
     "malformed/fish_missing.yaml:1:7: fish file '../fish/nowhere.yaml' not found (looked for "
     "fish/nowhere.yaml and in the search path)"},
    {"RunFishIsGarbage", "run malformed/fish_is_garbage.yaml",
     "malformed/garbage.yaml:2:20: YAML syntax error: unknown escape character: \\x90"},
    {"RunFishNotAString", "run malformed/fish_not_a_string.yaml",
     "malformed/fish_not_a_string.yaml:1:7: fish must be a fish file path or a mapping"},
    {"RunUnknownAction", "run malformed/unknown_action.yaml",
     "malformed/unknown_action.yaml:6:21: schedule[0].action must be one of swim, turn, glide, "
     "c_start, cycle (got 'dive')"},
    {"RunSpeedOutOfRange", "run malformed/speed_out_of_range.yaml",
     "malformed/speed_out_of_range.yaml:6:34: schedule[0].speed must be in [0, 1] (got 7)"},
    {"RunTimeGoesBack", "run malformed/time_backwards.yaml",
     "malformed/time_backwards.yaml:7:10: schedule[1].at goes back in time (0.05 s after 0.1 s); "
     "list the schedule in time order"},
    {"RunUnknownWaterModel", "run malformed/unknown_water_model.yaml",
     "malformed/unknown_water_model.yaml:3:16: water.model must be one of tu, lighthill, taylor "
     "(got 'honey')"},
    // The learned cycle (controller.cycle, the cycle action; issue 13).
    {"RunCycleUnknownKey", "run malformed/cycle_unknown_key.yaml",
     "malformed/cycle_unknown_key.yaml:8:5: unknown key 'front_rigth' in controller.cycle (did "
     "you mean 'front_right'?)"},
    {"RunCyclePointOutOfRange", "run malformed/cycle_point_out_of_range.yaml",
     "malformed/cycle_point_out_of_range.yaml:11:25: controller.cycle.back_left[2] must be in "
     "[0, 1] (got 1.5)"},
    {"RunCycleGroupsOfUnequalLength", "run malformed/cycle_group_length.yaml",
     "malformed/cycle_group_length.yaml:12:17: controller.cycle.back_right has 3 control points; "
     "every group needs as many as front_left (4)"},
    {"RunCycleTooFewPoints", "run malformed/cycle_too_few_points.yaml",
     "malformed/cycle_too_few_points.yaml:7:17: controller.cycle.front_left must have 3 to 256 "
     "control points (got 2)"},
    {"RunCycleZeroFrequency", "run malformed/cycle_zero_frequency.yaml",
     "malformed/cycle_zero_frequency.yaml:6:19: controller.cycle.frequency_hz (Hz) must be in (0, "
     "100] (got 0)"},
    {"RunCycleActionWithoutACycle", "run malformed/cycle_not_defined.yaml",
     "malformed/cycle_not_defined.yaml:7:23: schedule[1].action cycle plays controller.cycle, "
     "which this scenario does not have (frequency_hz and six lists of control points)"},
    {"RunCyclePointPastTheEnd",
     "run malformed/cycle_point_out_of_range.yaml --set controller.cycle.front_left.4=0.5",
     "--set controller.cycle.front_left.4=0.5: index 4 is past the end of a list of 4"},
    {"FourierWithoutACycle", "fourier malformed/good.yaml",
     "fishsim fourier: malformed/good.yaml: the scenario has no controller.cycle (a learned "
     "cycle) to reduce"},
    {"FourierBadCycle", "fourier malformed/cycle_group_length.yaml --out compact.yaml",
     "malformed/cycle_group_length.yaml:12:17: controller.cycle.back_right has 3 control points; "
     "every group needs as many as front_left (4)"},
    {"FourierNoHarmonics", "fourier malformed/good.yaml --harmonics 0",
     "fishsim fourier: --harmonics: Value 0 not in range 1 to 128 (see fishsim fourier --help)"},
    {"RunAliasLoop", "run malformed/alias_loop.yaml",
     "malformed/alias_loop.yaml:4:13: controller.phase_lag_deg must be a number"},
    {"RunMergeKey", "run malformed/anchor_merge.yaml",
     "malformed/anchor_merge.yaml:4:1: unknown key 'defaults' in scenario; valid keys: fish "
     "simulation water fins controller schedule output swimmers school"},
    {"RunDeepNesting", "run malformed/deep_nesting.yaml",
     "malformed/deep_nesting.yaml:4:6013: YAML syntax error: bad file"},
    {"RunSwimmerPositionTooShort", "run malformed/swimmer_position_short.yaml",
     "malformed/swimmer_position_short.yaml:8:23: swimmers[0].position ([x, y, z], length units) "
     "must have 3 entries (got 2)"},
    {"RunTrajectoryNotAChoice", "run malformed/trajectory_bad.yaml",
     "malformed/trajectory_bad.yaml:7:22: output.trajectory must be auto, true or false (got "
     "'sometimes')"},
    {"RunScenarioIsADirectory", "run malformed", "malformed: not a readable file (does it exist?)"},
    {"RunScenarioMissing", "run malformed/nowhere.yaml",
     "malformed/nowhere.yaml: not a readable file (does it exist?)"},
    {"RunNoScenario", "run", "fishsim run: SCENARIO is required (see fishsim run --help)"},
    {"RunOutIsAFile", "run malformed/good.yaml --out malformed/ok.csv",
     "fishsim run: --out malformed/ok.csv: exists and is not a folder"},
    {"RunOutUnwritable", "run malformed/good.yaml --out /proc/fishsim_out",
     "fishsim run: --out /proc/fishsim_out: cannot create the folder (No such file or directory)"},
    {"RunThreadsNegative", "run malformed/good.yaml --threads -1",
     "fishsim run: --threads: Value -1 not in range 0 to 1024 (see fishsim run --help)"},
    {"RunThreadsNotANumber", "run malformed/good.yaml --threads many",
     "fishsim run: --threads: Value many not in range 0 to 1024 (see fishsim run --help)"},
    {"RunCheckpointEveryNegative", "run malformed/good.yaml --checkpoint-every -1",
     "fishsim run: --checkpoint-every: must be > 0 (got -1) (see fishsim run --help)"},
    {"RunCheckpointEveryNaN", "run malformed/good.yaml --checkpoint-every nan",
     "fishsim run: --checkpoint-every: must be > 0 (got nan) (see fishsim run --help)"},
    {"RunResumeMissing", "run malformed/good.yaml --resume malformed/nowhere.txt",
     "malformed/nowhere.txt: cannot read the checkpoint"},
    {"RunResumeNotACheckpoint", "run malformed/good.yaml --resume malformed/checkpoint_garbage.txt",
     "malformed/checkpoint_garbage.txt: not a complete fishsim checkpoint (no checksum line; "
     "truncated?)"},
    {"RunResumeADirectory", "run malformed/good.yaml --resume malformed",
     "malformed: is a folder, not a checkpoint file"},
    {"RunSetWithoutValue", "run malformed/good.yaml --set simulation.dt",
     "--set simulation.dt: expected KEY.PATH=VALUE, e.g. schedule.1.angle=45"},
    {"RunSetUnknownKey", "run malformed/good.yaml --set simulation.dtt=0.001",
     "--set simulation.dtt=0.001: unknown key 'dtt' in simulation (did you mean 'dt'?)"},
    {"RunSetNaN", "run malformed/good.yaml --set simulation.dt=.nan",
     "--set simulation.dt=.nan: simulation.dt (s) must be finite (got .nan)"},
    {"RunUnknownOption", "run malformed/good.yaml --frobnicate",
     "fishsim run: The following argument was not expected: --frobnicate (see fishsim run --help)"},
    {"CompareMissingFile", "compare malformed/nowhere.csv malformed/ok.csv",
     "fishsim compare: malformed/nowhere.csv: cannot read the file"},
    {"CompareDirectory", "compare malformed malformed/ok.csv",
     "fishsim compare: malformed: is a folder, not a CSV file"},
    {"CompareEmptyFile", "compare malformed/ok.csv malformed/empty.csv",
     "fishsim compare: malformed/empty.csv:1: no header row"},
    {"CompareBinaryGarbage", "compare malformed/ok.csv malformed/garbage.csv",
     "fishsim compare: malformed/garbage.csv:2: 1 cells, the header has 2"},
    {"CompareRaggedRow", "compare malformed/ok.csv malformed/ragged.csv",
     "fishsim compare: malformed/ragged.csv:3: 2 cells, the header has 3"},
    {"CompareNotANumber", "compare malformed/ok.csv malformed/not_a_number.csv",
     "fishsim compare: malformed/not_a_number.csv:3: column 'x' is not a number ('two')"},
    {"CompareOtherHeader", "compare malformed/ok.csv malformed/other_header.csv",
     "fishsim compare: the headers differ: malformed/ok.csv and malformed/other_header.csv do not "
     "have the same columns in the same order"},
    {"CompareFewerRows", "compare malformed/ok.csv malformed/fewer_rows.csv",
     "fishsim compare: the row counts differ: 2 in malformed/ok.csv, 1 in "
     "malformed/fewer_rows.csv"},
    {"CompareNegativeRtol", "compare malformed/ok.csv malformed/ok.csv --rtol -1",
     "fishsim compare: --rtol: must be >= 0 (got -1) (see fishsim compare --help)"},
    {"CompareNaNAtol", "compare malformed/ok.csv malformed/ok.csv --atol nan",
     "fishsim compare: --atol: must be >= 0 (got nan) (see fishsim compare --help)"},
    {"CompareRtolNotANumber", "compare malformed/ok.csv malformed/ok.csv --rtol tight",
     "fishsim compare: --rtol: 'tight' is not a number (see fishsim compare --help)"},
    {"CompareUnknownColumn", "compare malformed/ok.csv malformed/ok.csv --columns x,zz",
     "fishsim compare: no column 'zz' in malformed/ok.csv"},
    {"CompareOneFile", "compare malformed/ok.csv",
     "fishsim compare: ACTUAL is required (see fishsim compare --help)"},
    {"RenderHugePicture", "render malformed/good.yaml --size 100000x100000 --png out.png",
     "fishsim render: --size 100000x100000: expected WIDTHxHEIGHT in pixels, each 16 to 8192 (e.g. "
     "1280x720)"},
    {"RenderZeroSize", "render malformed/good.yaml --size 0x0 --png out.png",
     "fishsim render: --size 0x0: expected WIDTHxHEIGHT in pixels, each 16 to 8192 (e.g. "
     "1280x720)"},
    {"RenderSizeNotWxH", "render malformed/good.yaml --size large --png out.png",
     "fishsim render: --size large: expected WIDTHxHEIGHT in pixels, each 16 to 8192 (e.g. "
     "1280x720)"},
    {"RenderOddVideoSize", "render malformed/good.yaml --size 1281x720 --video out.mp4",
     "fishsim render: --size 1281x720: a video needs an even width and height (H.264, yuv420p)"},
    {"RenderTimeNegative", "render malformed/good.yaml --time -1 --png out.png",
     "fishsim render: --time: must be >= 0 (got -1) (see fishsim render --help)"},
    {"RenderTimeAfterTheEnd", "render malformed/good.yaml --time 99 --png out.png",
     "fishsim render: --time 99 is after the scenario's end (simulation.duration = 0.2 s)"},
    {"RenderTimeNaN", "render malformed/good.yaml --time nan --png out.png",
     "fishsim render: --time: must be >= 0 (got nan) (see fishsim render --help)"},
    {"RenderFpsZero", "render malformed/good.yaml --fps 0 --video out.mp4",
     "fishsim render: --fps: Value 0 not in range 1.000000 to 240.000000 (see fishsim render "
     "--help)"},
    {"RenderFpsAbsurd", "render malformed/good.yaml --fps 1e9 --video out.mp4",
     "fishsim render: --fps: Value 1e9 not in range 1.000000 to 240.000000 (see fishsim render "
     "--help)"},
    {"RenderDurationNegative", "render malformed/good.yaml --duration -1 --video out.mp4",
     "fishsim render: --duration: must be > 0 (got -1) (see fishsim render --help)"},
    {"RenderDurationAbsurd", "render malformed/good.yaml --duration 1e12 --video out.mp4",
     "fishsim render: --duration 1e+12 is longer than the scenario (simulation.duration = 0.2 s)"},
    {"RenderPngIntoMissingFolder", "render malformed/good.yaml --png nowhere/out.png",
     "fishsim render: --png nowhere/out.png: the folder nowhere does not exist"},
    {"RenderPngIsADirectory", "render malformed/good.yaml --png malformed",
     "fishsim render: --png malformed: is a folder; give a file name"},
    {"RenderPngUnwritable", "render malformed/good.yaml --png /proc/fishsim.png",
     "fishsim render: --png /proc/fishsim.png: cannot write (No such file or directory)"},
    {"RenderTextureMissing",
     "render malformed/good.yaml --texture malformed/nowhere.png --png out.png",
     "fishsim: --texture malformed/nowhere.png: cannot read the image (no such file); PNG and JPEG "
     "are supported"},
    {"RenderTextureGarbage",
     "render malformed/good.yaml --texture malformed/garbage.yaml --png out.png",
     "fishsim: --texture malformed/garbage.yaml: cannot read the image (unknown image type); PNG "
     "and JPEG are supported"},
    {"RenderTessellationZero", "render malformed/good.yaml --tessellation 0 --png out.png",
     "fishsim render: --tessellation: Value 0 not in range 1 to 100 (see fishsim render --help)"},
    {"RenderSamplesZero", "render malformed/good.yaml --samples 0 --png out.png",
     "fishsim render: --samples: Value 0 not in range 1 to 16 (see fishsim render --help)"},
    {"RenderDistanceNegative", "render malformed/good.yaml --distance -1 --png out.png",
     "fishsim render: --distance: must be > 0 (got -1) (see fishsim render --help)"},
    {"RenderUnknownView", "render malformed/good.yaml --view sideways --png out.png",
     "fishsim render: --view: sideways not in {side,top,front,follow} (see fishsim render --help)"},
    {"RenderBadScenario", "render malformed/empty.yaml --png out.png",
     "malformed/empty.yaml:1:1: the file is empty"},
    {"RenderNothingAsked", "render malformed/good.yaml",
     "fishsim render: nothing to write: give --png FILE, --video FILE.mp4 and/or --plot FILE (see "
     "fishsim render --help)"},
    {"InfoEmptyFile", "info malformed/empty.yaml", "malformed/empty.yaml:1:1: the file is empty"},
    {"InfoBinaryGarbage", "info malformed/garbage.yaml",
     "malformed/garbage.yaml:2:20: YAML syntax error: unknown escape character: \\x90"},
    {"InfoDirectory", "info malformed", "malformed: not a readable file (does it exist?)"},
    {"InfoMissingFile", "info malformed/nowhere.yaml",
     "malformed/nowhere.yaml: not a readable file (does it exist?)"},
    {"InfoNegativeMass", "info malformed/fish_negative_mass.yaml",
     "malformed/fish_negative_mass.yaml:20:15: nodes[0] mass must be in (0, 1e+300] (got -1.1)"},
    {"InfoUnitOutOfRange", "info malformed/fish_unit_out_of_range.yaml",
     "malformed/fish_unit_out_of_range.yaml:44:9: units[0] node j must be in [0, 22] (got 99)"},
    {"InfoFastFibresContractingLessThanTheSlowOnes",
     "info malformed/fish_fast_ratio_above_slow.yaml",
     "malformed/fish_fast_ratio_above_slow.yaml:15:24: fast_contracted_ratio must be in (0, 0.75] "
     "(got 0.9)"},
    {"InfoNoNodes", "info malformed/fish_no_nodes.yaml",
     "malformed/fish_no_nodes.yaml:1:1: fish: missing required key 'classes'"},
    {"InfoBadScenarioJson", "info malformed/nan_dt.yaml --json",
     "malformed/nan_dt.yaml:2:18: simulation.dt (s) must be finite (got .nan)"},
    {"GaitTableSpeedOutOfRange", "gait-table malformed/good.yaml --speeds 2",
     "fishsim gait-table: --speeds: Value 2 not in range 0.000000 to 1.000000 (see fishsim "
     "gait-table --help)"},
    {"GaitTableSpeedsNotNumbers", "gait-table malformed/good.yaml --speeds a,b",
     "fishsim gait-table: --speeds: Value a not in range 0.000000 to 1.000000 (see fishsim "
     "gait-table --help)"},
    {"GaitTableNoSpeeds", "gait-table malformed/good.yaml --speeds ''",
     "fishsim gait-table: --speeds: Value  not in range 0.000000 to 1.000000 (see fishsim "
     "gait-table --help)"},
    {"GaitTableBadScenario", "gait-table malformed/syntax_unclosed.yaml",
     "malformed/syntax_unclosed.yaml:3:42: YAML syntax error: illegal flow end"},
    {"BenchNoFish", "bench --fish 0",
     "fishsim bench: --fish: Value 0 not in range 1 to 100000 (see fishsim bench --help)"},
    {"BenchAbsurdSchool", "bench --fish 1000000000",
     "fishsim bench: --fish: Value 1000000000 not in range 1 to 100000 (see fishsim bench --help)"},
    {"BenchThreadsNegative", "bench --threads -1",
     "fishsim bench: --threads: Value -1 not in range 0 to 1024 (see fishsim bench --help)"},
    {"BenchSecondsNegative", "bench --seconds -1",
     "fishsim bench: --seconds: Value -1 not in range 0.000000 to 3600.000000 (see fishsim bench "
     "--help)"},
    {"BenchSecondsAbsurd", "bench --seconds 1e12",
     "fishsim bench: --seconds: Value 1e12 not in range 0.000000 to 3600.000000 (see fishsim bench "
     "--help)"},
    {"BenchUnknownIntegrator", "bench --integrator rk4",
     "fishsim bench: --integrator: rk4 not in "
     "{semi-implicit,symplectic,implicit-midpoint,rosenbrock-w} "
     "(see fishsim bench --help)"},
    {"BenchBadScenario", "bench malformed/unknown_key.yaml",
     "malformed/unknown_key.yaml:4:1: unknown key 'controler' in scenario (did you mean "
     "'controller'?)"},
    {"ViewBadScenario", "view malformed/duplicate_key.yaml",
     "malformed/duplicate_key.yaml:3:25: duplicate key 'viscosity' in water (first at line 3)"},
    {"ViewHugeWindow", "view malformed/good.yaml --size 100000x100000",
     "fishsim view: --size 100000x100000: expected WIDTHxHEIGHT in pixels, each 16 to 8192 (e.g. "
     "1280x720)"},
    {"SwimNegativeDt", "swim --dt -1",
     "fishsim swim: --dt: must be > 0 (got -1) (see fishsim swim --help)"},
    {"SwimAbsurdDuration", "swim --duration 1e12",
     "fishsim swim: --duration: must be <= 1e+07 (got 1e12) (see fishsim swim --help)"},
    {"SwimFishGarbage", "swim --fish malformed/garbage.yaml",
     "malformed/garbage.yaml:2:20: YAML syntax error: unknown escape character: \\x90"},
    // tune: tune files (their base scenario is malformed/good.yaml) and its options.
    {"TuneEmptyFile", "tune malformed/empty.yaml", "malformed/empty.yaml:1:1: the file is empty"},
    {"TuneBinaryGarbage", "tune malformed/garbage.yaml",
     "malformed/garbage.yaml:2:20: YAML syntax error: unknown escape character: \\x90"},
    {"TuneAScenarioFile", "tune malformed/good.yaml",
     "malformed/good.yaml:2:1: unknown key 'fish' in tune file; valid keys: scenario set "
     "parameters objective constraints optimizer budget seed failure_objective"},
    {"TuneUnknownKey", "tune malformed/tune_unknown_key.yaml",
     "malformed/tune_unknown_key.yaml:6:1: unknown key 'budgett' in tune file (did you mean "
     "'budget'?)"},
    {"TuneMinAboveMax", "tune malformed/tune_min_above_max.yaml",
     "malformed/tune_min_above_max.yaml:3:53: parameters[0].max (30) must be above min (180)"},
    {"TuneNaNBound", "tune malformed/tune_nan_bound.yaml",
     "malformed/tune_nan_bound.yaml:3:43: parameters[0].min must be finite (got .nan)"},
    {"TuneNoObjective", "tune malformed/tune_no_objective.yaml",
     "malformed/tune_no_objective.yaml:1:1: tune file: missing required key 'objective'"},
    {"TuneScenarioMissing", "tune malformed/tune_scenario_missing.yaml",
     "malformed/tune_scenario_missing.yaml:1:11: scenario file 'nowhere.yaml' not found (looked "
     "for malformed/nowhere.yaml)"},
    {"TuneAbsurdBudget", "tune malformed/tune_absurd_budget.yaml",
     "malformed/tune_absurd_budget.yaml:6:9: budget (simulations) must be in [2, 10000000] (got "
     "1000000000000)"},
    {"TuneUnknownMethod", "tune malformed/tune_unknown_method.yaml",
     "malformed/tune_unknown_method.yaml:6:21: optimizer.method must be one of cmaes, "
     "nelder-mead, sbplx (got 'simulated_annealing')"},
    {"TuneBudgetOne", "tune malformed/tune_ok.yaml --budget 1",
     "fishsim tune: --budget: Value 1 not in range 2 to 10000000 (see fishsim tune --help)"},
    {"TuneNegativeSeed", "tune malformed/tune_ok.yaml --seed -3",
     "fishsim tune: --seed: Value -3 is not a whole number >= 0 (see fishsim tune --help)"},
    {"TuneOutIsAFile", "tune malformed/tune_ok.yaml --out malformed/good.yaml",
     "fishsim tune: --out malformed/good.yaml: exists and is not a folder"},
    {"TuneOutUncreatable", "tune malformed/tune_ok.yaml --out /proc/fishsim/out --quiet",
     "fishsim tune: --out /proc/fishsim/out: cannot create the folder (No such file or "
     "directory)"},
    // sweep: its grid and outputs.
    {"SweepNoVary", "sweep malformed/good.yaml",
     "fishsim sweep: --vary is required (see fishsim sweep --help)"},
    {"SweepStepAway", "sweep malformed/good.yaml --vary controller.phase_lag_deg=30:10:5",
     "fishsim sweep: --vary controller.phase_lag_deg=30:10:5: STEP must be non-zero and lead "
     "from START to STOP"},
    {"SweepTooManyValues", "sweep malformed/good.yaml --vary controller.phase_lag_deg=0:1e9:1e-9",
     "fishsim sweep: --vary controller.phase_lag_deg=0:1e9:1e-9: more than 100000 values"},
    {"SweepNotANumber", "sweep malformed/good.yaml --vary controller.phase_lag_deg=a,b",
     "--vary controller.phase_lag_deg=a: controller.phase_lag_deg must be a number (got 'a')"},
    {"SweepUnknownFigure",
     "sweep malformed/good.yaml --vary controller.phase_lag_deg=30,60 --plot no_such_figure",
     "fishsim sweep: --plot no_such_figure: not a summary figure (a key of summary.json, dotted, "
     "or effort, activation_rate, activation_accel)"},
    {"SweepNaNDt", "sweep malformed/nan_dt.yaml --vary controller.phase_lag_deg=30,60",
     "malformed/nan_dt.yaml:2:18: simulation.dt (s) must be finite (got .nan)"},
    {"StableDtGrowthOne", "stable-dt --growth 1",
     "fishsim stable-dt: --growth: Value 1 not in range 1.010000 to 10.000000 (see fishsim "
     "stable-dt --help)"},
    {"StableDtUnknownIntegrator", "stable-dt --integrators rk4",
     "fishsim stable-dt: --integrators: rk4 not in "
     "{semi-implicit,symplectic,implicit-midpoint,rosenbrock-w} (see fishsim stable-dt --help)"},
};

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedInput, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<MalformedCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

TEST(MalformedInputCorpus, HasAtLeastSixtyCasesWithDistinctNames) {
  std::vector<std::string> names;
  for (const MalformedCase& c : kCases) names.emplace_back(c.name);
  std::sort(names.begin(), names.end());
  EXPECT_GE(names.size(), 60u);
  EXPECT_TRUE(std::adjacent_find(names.begin(), names.end()) == names.end());
}

}  // namespace
